# Fig. 7: the Fig. 3 formation meets a circle, a box and a polygon on box2d; every robot avoids (law 14), then re-forms.
# Same robots, poses, ring graph, c = 8, u_d = 0.5 and theta_d = 45deg as paper/fig3 (Section IV-A).
# The box2d group has closed its formation by t = 19 s and travels along y = x + 6.9.
# The circle sits on that centre line (the front robot 2, then the rear robot 0 avoid it), the
# box 2.3 m to the left (robot 1, then 0), and the polygon on the centre line the re-formed group
# takes after the box (robots 1, 3 and 2). The group re-forms at t = 122 s.
# avoidance.alpha is the default obstacle_to_heading (robots drive forwards around obstacles);
# r_detection 0.8 keeps the flank robots from reacting to the centre circle (scenarios/README.md).
name: fig7-obstacles
duration: 160.0
dt: 0.01
seed: 1
physics: box2d
robots:
  model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0, saturation: curvature, traction: independent}
  poses:
    - [-10, 12, 45deg]
    - [12, -12, -90deg]
    - [10, 8, 120deg]
    - [-1, -15, 180deg]
graph: ring
controller:
  law: formation_travel
  form: printed           # the paper's angles, frame-dependent (docs/reproduction.md #9)
  c: 8.0
  u_d: 0.5
  theta_d: 45deg
  bearing: atan2
  theta_d_sign: corrected
avoidance:
  strategy: paper        # Section V's switch (14), as printed; the default is cbf (docs/avoidance.md)
  r_detection: 0.8       # m; the default 2.0 stalls the group in front of the circle
  k_u: 0.5
sensor: {rays: 36, range: 3.0}
obstacles:
  - {circle: {center: [11.52, 18.42], radius: 0.6}}
  - {box: {center: [16.97, 27.12], size: [1.2, 1.2], angle: 45deg}}
  - {polygon: [[29.07, 39.17], [29.94, 39.03], [30.34, 39.82], [29.72, 40.44], [28.93, 40.04]]}
record: {every: 0.05}
