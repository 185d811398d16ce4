# Six robots gather round their mean position with the law of pursuit.cpp; their ray scans
# (which see robots too) slow them before they touch, and avoidance (14) steers them round the
# obstacle in the way.
name: custom-pursuit
duration: 20.0
dt: 0.01
seed: 1
physics: kinematic
robots:
  model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0}
  poses:
    - [-8, 6, 0deg]
    - [8, 6, 180deg]
    - [-8, -6, 45deg]
    - [8, -6, 90deg]
    - [0, 9, -90deg]
    - [0, -9, 90deg]
graph: complete
controller:
  law: pursuit
  speed: 1.5
  turn_gain: 2.0
  gather_radius: 1.0
  stop_distance: 1.0
avoidance: {strategy: paper, r_detection: 0.5, k_u: 0.3}
sensor: {rays: 36, range: 3.0, detect_robots: true}
obstacles:
  - {circle: {center: [3, 0], radius: 1.0}}
metrics: {tolerance: 2.5}  # the group diameter once gathered (2 x gather_radius + robots)
record: {every: 0.05}
