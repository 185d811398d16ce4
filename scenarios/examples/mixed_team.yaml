# A mixed team (robots.groups): two heavy, slow carriers, three light scouts and a generated
# ring of four mid-size robots close a formation and travel, law (11), each robot with its own
# model. Ids run in group order: carriers 0-1, scouts 2-4, the ring 5-8. summary.json lists
# each robot's model (robot_models) and the closest surface gap by each pair's radii
# (metrics.min_clearance); scenario.yaml writes every group's model out in full.
name: mixed-team
duration: 60.0
dt: 0.01
seed: 1
physics: box2d
robots:
  model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0, saturation: curvature}
  groups:
    - model: {radius: 0.45, wheel_base: 0.6, mass: 20.0, max_wheel_speed: 1.0, max_wheel_force: 60}
      poses:
        - [-8, 6, 0deg]
        - [8, -6, 180deg]
    - model: {radius: 0.12, wheel_base: 0.18, mass: 1.5}
      poses:
        - [-6, -7, 90deg]
        - [6, 7, -90deg]
        - [0, 9, 0deg]
    - generate: {count: 4, layout: circle, radius: 12, heading: 0}
graph: ring
controller:
  law: formation_travel
  c: 8.0
  u_d: 0.4
  theta_d: 30deg
record: {every: 0.05}
