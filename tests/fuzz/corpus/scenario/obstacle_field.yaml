# Generated obstacle fields (obstacles: - generate) between explicit obstacles, in an arena.
name: "obstacle field"
duration: 1.0
dt: 0.02
seed: 3
physics: box2d
robots:
  generate: {count: 6, layout: circle, radius: 2.5, heading: 45deg}
graph: ring
controller: {law: formation_travel, spacing: 2.0, u_d: 0.5, theta_d: 45deg}
avoidance: {}
arena: {min: [-10, -10], max: [30, 30]}
obstacles:
  - {circle: {center: [-6, 8], radius: 0.5}}
  - generate: {count: 5, kinds: [circle, box, polygon], size: [0.4, 2.5], region: [4, 4, 14, 14], clearance: 1.0, spacing: 0.5}
  - {box: {center: [20, 20], size: [2, 1], angle: 30deg}}
  - generate: {count: 3, kinds: [polygon], region: [16, 4, 26, 14], spacing: 0}
