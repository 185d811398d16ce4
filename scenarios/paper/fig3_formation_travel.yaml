# Fig. 3: four robots on a ring close a formation at spacing sqrt(c) and travel along theta_d, law (11).
# c is a SQUARED distance (docs/reproduction.md #2): c = 8 gives a spacing of 2.83 m.
# theta_d_sign: corrected is the sign that makes the figure true; `printed` (eq. 11 as printed)
# pulls headings towards -theta_d and the group does not travel (docs/reproduction.md #3).
name: fig3-formation-travel
duration: 40.0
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
graph: ring               # robot i hears robot (i + 1) mod 4
controller:
  law: formation_travel
  form: printed           # the paper's angles, frame-dependent (docs/reproduction.md #9)
  c: 8.0
  u_d: 0.5
  theta_d: 45deg
  bearing: atan2
  theta_d_sign: corrected
record: {every: 0.05}
