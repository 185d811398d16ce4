# 300 generated robots on a grid, invariant law (13) with nearest sensing, kinematic backend.
name: swarm300-invariant
duration: 6.0
dt: 0.01
seed: 9
physics: kinematic
robots:
  generate: {count: 300, layout: grid, radius: 15, min_spacing: 1.0}
graph: {disk: 2.5}
controller: {law: invariant, c: 1.0, sensing: nearest}
record: {every: 0.1}
