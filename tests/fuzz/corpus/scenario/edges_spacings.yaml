# Explicit edges with per-edge spacings, a footprint, every angle form.
name: edges
duration: 2
dt: 0.01
seed: 3
physics: kinematic
robots:
  poses:
    - [0, 0, 0]
    - [2, 0, 90deg]
    - [0, 2, -1.5]
graph:
  edges: [[0, 1, 1.5], [1, 2], [2, 0, 2.0]]
controller: {law: formation, c: 4}
record: {every: 0.05}
