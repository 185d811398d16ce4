# 300 generated robots on a grid, rendezvous (6) over a time-varying disk graph, kinematic backend.
name: swarm300-rendezvous
duration: 6.0
dt: 0.01
seed: 9
physics: kinematic
robots:
  generate: {count: 300, layout: grid, radius: 15, min_spacing: 1.0}
graph: {disk: 2.5}
controller: {law: rendezvous}
record: {every: 0.1}
