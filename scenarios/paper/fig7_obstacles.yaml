# Fig. 7: the Fig. 3 formation travels through a circle, a box and a polygon; every robot avoids (eq. 14), then re-forms.
# Same robots, ring graph, c = 8, u_d = 0.5 and theta_d = 45deg as paper/fig3 (Section IV-A).
# The obstacles sit on the box2d fig3 group's path (the 45 deg line y = x + 6.9 beyond
# (9.4, 16.3), where fig3 is at t = 40 s): a circle on the centre line, then a box on the
# left lane and a polygon on the right lane, so the front, rear and both flank robots all
# switch to avoidance at least once. See scenarios/README.md for the avoidance defaults.
name: fig7-obstacles
duration: 160.0
dt: 0.01
seed: 1
physics: box2d
robots:
  model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0}
  poses:
    - [-10, 12, 45deg]
    - [12, -12, -90deg]
    - [10, 8, 120deg]
    - [-1, -15, 180deg]
graph: ring
controller:
  law: formation_travel
  c: 8.0
  u_d: 0.5
  theta_d: 45deg
  bearing: atan2
  theta_d_sign: corrected
avoidance:
  r_detection: 0.8
  k_u: 0.5
sensor: {rays: 36, range: 3.0}
obstacles:
  - {circle: {center: [11.52, 18.42], radius: 0.6}}
  - {box: {center: [16.97, 27.12], size: [1.2, 1.2], angle: 45deg}}
  - {polygon: [[29.07, 39.17], [29.94, 39.03], [30.34, 39.82], [29.72, 40.44], [28.93, 40.04]]}
record: {every: 0.05}
