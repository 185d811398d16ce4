# A generated team among obstacles inside an arena, with avoidance and a ray sensor.
name: "gen obstacles"
duration: 1.5
dt: 0.02
physics: box2d
robots:
  generate: {count: 12, layout: random_disk, radius: 6, min_spacing: 1.0}
graph: {k_nearest: 3}
controller: {law: formation_travel, c: 4.0, u_d: 0.3, theta_d: 30deg}
avoidance: {r_detection: 1.0, k_u: 0.4}
obstacles:
  - {polygon: [[10, 10], [11, 10], [11, 11], [10, 11]]}
