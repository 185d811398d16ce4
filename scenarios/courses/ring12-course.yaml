# Obstacle course: a 12-robot ring (law (11)) through a seeded field of 6 obstacles.
# 12 robots on a circle (robots.generate layout circle, ring graph, spacing 2 m, so a 7.7 m
# wide group; law (11) in its default bounded form) travel along theta_d = 45deg through a
# seeded field of 6 circles, boxes and convex polygons 0.4 to 2.5 m across, placed across the
# path 8 to 24 m ahead. Each seed is another course:
#   scripts/course-pass.py build/app/swarmbox courses/ring12-course --seeds 100 -j 2
# Default model (box2d, 2 m/s wheels) and default avoidance (`avoidance: {}`, strategy cbf).
# Measured 2026-12-18 (main, lead): the defaults pass 90 of seeds 1-100, 90 of 1001-1100, 90 of
# 2001-2100, and 83, 90, 83, 85 of seeds 3001-3100 turned by 0/90/180/270 deg
# (scripts/rotate-course.py), with no run with a contact: 87 % over the 700, the 90 % aim missed on
# three families (docs/reproduction.md #13); `strategy: paper` (Section V's switch (14)) passes 0
# (robot contacts in all 100).
# Re-measured 2026-12-22 (main): with the law's separation from robots only (the sensor
# tells robot hits from obstacle hits, controller.separate_from: robots, the default) the defaults
# pass 97 of seeds 1-100, 93 of 1001-1100, 93 of 2001-2100, and 91, 93, 88, 85 of seeds 3001-3100
# turned by 0/90/180/270 deg, no run with a contact: 640 of 700 = 91.4 %, the 90 % aim missed on
# the 180 and 270 deg turns. The failures: a robot held at an obstacle (filter chatter), or a
# pinched ring still re-forming at 120 s (docs/reproduction.md #13, Robots told apart).
# Re-measured 2026-12-22 evening (main; the filter lets a turn on the spot through, and the
# law separates from non-adjacent robots named by the scan, separate_from: non_adjacent, the
# defaults): 97 of seeds 1-100, 97 of 1001-1100, 96 of 2001-2100, and 94, 95, 96, 95 of seeds
# 3001-3100 turned by 0/90/180/270 deg, no run with a contact: 670 of 700 = 95.7 %, the 90 % aim
# met on every family (docs/reproduction.md #13, Both together).
# Without the obstacles the ring passes.
name: ring12-course
duration: 120.0
dt: 0.01
seed: 1
robots:
  generate: {count: 12, layout: circle, radius: 3.9, center: [0, 0], heading: 45deg}
graph: ring
controller:
  law: formation_travel
  spacing: 2.0
  u_d: 0.5
  theta_d: 45deg
avoidance: {}
obstacles:
  - generate:
      count: 6
      size: [0.4, 2.5]
      region: [6, 6, 17, 17]    # centres within 5.5 m of the path's centre line y = x
      clearance: 1.0
      spacing: 0.5
record: {every: 0.05}
