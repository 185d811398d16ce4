# Fig. 2: rendezvous of four unicycles with law (6), complete graph, two-argument bearing.
# The paper's figures are simulations of the ideal model, so this runs on the kinematic
# backend; `--physics box2d` runs the same group as bodies with wheels.
# docs/reproduction.md #1: with `controller.bearing: arctan` (eq. 4 as printed) the robots end on a
# vertical line instead of at a point.
name: fig2-rendezvous
duration: 10.0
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
graph: complete
controller:
  law: rendezvous
  form: printed           # the paper's angles, frame-dependent (docs/reproduction.md #9)
  bearing: atan2
record: {every: 0.05}
