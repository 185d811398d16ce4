# Fig. 5: invariant local law (13), cyclic sensing (robot i senses robot i+1), c = 1 m^2.
# The four robots close a polygon of side 1 m around a common point.
# With `controller.sensing: nearest` (the paper's text) they pair off instead (docs/reproduction.md #5).
name: fig5-invariant
duration: 60.0
dt: 0.01
seed: 1
physics: kinematic
robots:
  # 3 m/s wheels: with 2 m/s the box2d run of this group settles in another equilibrium
  # of the law (see README, "Choices made, and why").
  model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0, saturation: curvature, traction: independent}
  poses:
    - [-10, 12, 45deg]
    - [12, -12, -90deg]
    - [10, 8, 120deg]
    - [-1, -15, 180deg]
graph: ring
controller:
  law: invariant
  c: 1.0
  sensing: graph
record: {every: 0.05}
