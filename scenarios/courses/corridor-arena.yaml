# A 12-robot ring (law (11)) through a 10 m wide corridor in an arena, re-forming after it.
# 12 robots on a circle (robots.generate layout circle, ring graph, spacing 2 m, law (11) in its
# default bounded form, a 7.7 m wide group) travel along theta_d = 0 through a 10 m wide,
# 20 m long corridor of two walls (boxes) in a 90 m x 24 m arena, and re-form after it.
# Default model (box2d, 2 m/s wheels) and default avoidance (`avoidance: {}`, strategy cbf).
# Measured 2026-12-18: the defaults pass (no contact, converged, heading error 7.1e-5 rad);
# `strategy: paper` (Section V's switch (14)) fails (robot contacts, not converged).
name: corridor-arena
duration: 120.0
dt: 0.01
seed: 1
robots:
  generate: {count: 12, layout: circle, radius: 3.9, center: [0, 0], heading: 0}
graph: ring
controller:
  law: formation_travel
  spacing: 2.0
  u_d: 0.5
  theta_d: 0
avoidance: {}
arena: {min: [-15, -12], max: [75, 12]}
obstacles:                # the corridor: free from y = -5 to 5, x from 15 to 35
  - {box: {center: [25, 5.5], size: [20, 1]}}
  - {box: {center: [25, -5.5], size: [20, 1]}}
record: {every: 0.05}
