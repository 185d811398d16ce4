# Law (9) on box2d (the law evaluated once per control period, at its start), for the test that
# drives Simulation.step with a Python re-implementation of the law.
name: py-formation
duration: 6.0
dt: 0.01
seed: 1
physics: box2d
robots:
  model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0}
  poses:
    - [-4, 3, 45deg]
    - [4, -3, -90deg]
    - [3, 2, 120deg]
    - [-1, -4, 180deg]
graph: complete
controller: {law: formation, c: 8.0}
record: {every: 0.05}
