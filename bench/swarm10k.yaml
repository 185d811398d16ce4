# Issue 13's 10,000-robot benchmark: a random disk, formation law (9) over a time-varying
# 4-nearest graph, 36-ray sensors with Section V's avoidance (14, `strategy: paper`, the pipeline
# issue 13 measured), 24 obstacles, 5 s at dt 0.01, box2d.
#   swarmbox run bench/swarm10k.yaml --no-png -q                      # box2d
#   swarmbox run bench/swarm10k.yaml --no-png -q --physics kinematic  # the ideal model
#   swarmbox run bench/swarm10k.yaml --no-png -q --set robots.generate.count=1000 --set robots.generate.radius=27
# (README "Performance" gives the figures; --profile prints each stage's share.)
name: swarm10k
duration: 5.0
dt: 0.01
seed: 5
physics: box2d
robots:
  generate: {count: 10000, layout: random_disk, radius: 85, min_spacing: 1.0}
graph: {k_nearest: 4}
controller: {law: formation, c: 2.25}
avoidance: {strategy: paper, r_detection: 1.0}
sensor: {rays: 36, range: 2.0}
record: {every: 0.1}
obstacles:
  - {circle: {center: [11.66, 0.00], radius: 1.0}}
  - {box: {center: [-14.89, 13.64], size: [2.0, 1.2], angle: 137deg}}
  - {polygon: [[3.23, -25.67], [2.29, -24.96], [1.33, -25.64], [1.68, -26.76], [2.85, -26.78]]}
  - {circle: {center: [18.76, 24.47], radius: 1.0}}
  - {box: {center: [-34.43, -6.09], size: [2.0, 1.2], angle: 10deg}}
  - {polygon: [[33.57, -20.45], [32.63, -19.75], [31.67, -20.43], [32.02, -21.55], [33.19, -21.57]]}
  - {circle: {center: [-10.91, 40.58], radius: 1.0}}
  - {box: {center: [-20.81, -40.06], size: [2.0, 1.2], angle: 62deg}}
  - {polygon: [[46.10, 16.78], [45.15, 17.48], [44.19, 16.81], [44.54, 15.68], [45.72, 15.67]]}
  - {circle: {center: [-46.96, 19.38], radius: 1.0}}
  - {box: {center: [22.64, -48.38], size: [2.0, 1.2], angle: 115deg}}
  - {polygon: [[17.68, 53.63], [16.74, 54.33], [15.78, 53.66], [16.13, 52.53], [17.31, 52.52]]}
  - {circle: {center: [-50.42, -29.22], radius: 1.0}}
  - {box: {center: [59.15, -13.00], size: [2.0, 1.2], angle: 167deg}}
  - {polygon: [[-35.14, 51.64], [-36.08, 52.35], [-37.04, 51.67], [-36.70, 50.55], [-35.52, 50.53]]}
  - {circle: {center: [-8.34, -64.36], radius: 1.0}}
  - {box: {center: [51.20, 43.15], size: [2.0, 1.2], angle: 40deg}}
  - {polygon: [[-67.94, 3.14], [-68.88, 3.85], [-69.84, 3.17], [-69.49, 2.05], [-68.32, 2.03]]}
  - {circle: {center: [50.25, -50.01], radius: 1.0}}
  - {box: {center: [-3.36, 72.71], size: [2.0, 1.2], angle: 92deg}}
  - {polygon: [[-46.86, -57.00], [-47.80, -56.30], [-48.76, -56.98], [-48.42, -58.10], [-47.24, -58.12]]}
  - {circle: {center: [75.75, 10.19], radius: 1.0}}
  - {box: {center: [-64.18, 44.65], size: [2.0, 1.2], angle: 145deg}}
  - {polygon: [[18.49, -77.66], [17.55, -76.96], [16.59, -77.63], [16.94, -78.76], [18.11, -78.77]]}
