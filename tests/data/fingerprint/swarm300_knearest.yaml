# 300 generated robots on a random disk, formation law (9) over a time-varying 4-nearest graph,
# kinematic backend. Used by scripts/fingerprint.sh to show a refactor changes no output.
name: swarm300-knearest
duration: 8.0
dt: 0.01
seed: 3
physics: kinematic
robots:
  generate: {count: 300, layout: random_disk, radius: 20, min_spacing: 1.0}
graph: {k_nearest: 4}
controller: {law: formation, c: 4.0}
record: {every: 0.1}
