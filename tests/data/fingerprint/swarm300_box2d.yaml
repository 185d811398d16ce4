# 300 generated robots on box2d among obstacles inside an arena: formation travel (11) over a
# 3-nearest graph with the Section V avoidance (strategy paper) and a 36-ray scan. Used by
# scripts/fingerprint.sh.
name: swarm300-box2d
duration: 8.0
dt: 0.01
seed: 5
physics: box2d
robots:
  generate: {count: 300, layout: random_disk, radius: 22, min_spacing: 1.2}
graph: {k_nearest: 3}
controller: {law: formation_travel, c: 4.0, u_d: 0.3, theta_d: 30deg}
avoidance: {strategy: paper, r_detection: 1.0, k_u: 0.4}
sensor: {rays: 36, range: 3.0, noise_std: 0.01}
obstacles:
  - {circle: {center: [5, 5], radius: 1.5}}
  - {box: {center: [-8, 4], size: [3, 1], angle: 20deg}}
  - {polygon: [[0, -12], [3, -11], [2, -8], [-1, -9]]}
arena: {min: [-30, -30], max: [30, 30]}
record: {every: 0.1}
