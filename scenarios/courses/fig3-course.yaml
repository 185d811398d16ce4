# Obstacle course: the Fig. 3 group (4 robots, ring, law (11)) through a seeded field of 4 obstacles.
# The four robots of paper/fig3 (ring graph, c = 8, so a 2.83 m square; law (11) in its default
# bounded form, u_d = 0.5 m/s, theta_d = 45deg) start near their square and travel along
# theta_d through a seeded field of 4 obstacles, circles, boxes and convex polygons 0.4 to 2.5 m
# across, placed across their path 6 to 17 m ahead. Each seed is another course:
#   scripts/course-pass.py build/app/swarmbox courses/fig3-course --seeds 100 -j 2
# counts a pass as no contact, `converged` at the end and the centroid past the field.
# Default model (box2d, 2 m/s wheels) and default avoidance (`avoidance: {}`, strategy cbf).
# Measured 2026-12-18 (main, lead): the defaults pass 100 of seeds 1-100, 99 of 1001-1100, 99 of
# 2001-2100 and 97-100 of seeds 3001-3100 turned by 0/90/180/270 deg (scripts/rotate-course.py),
# with no run with a contact; `strategy: paper` (Section V's switch (14)) passes 8 of seeds 1-100
# (91 with contacts). docs/reproduction.md #13 has the table. Without the obstacles the group passes.
# Re-measured 2026-12-22 (main, law's separation from robots only, controller.separate_from:
# robots): 100, 99, 99, and 99, 99, 100, 98 of seeds 3001-3100 turned by 0/90/180/270 deg, no
# run with a contact (694 of 700).
# Re-measured 2026-12-22 evening (main; the filter lets a turn on the spot through, and the
# law separates from non-adjacent robots named by the scan, separate_from: non_adjacent, the
# defaults): 100, 99, 100, and 98, 100, 98, 99 of seeds 3001-3100 turned by 0/90/180/270 deg,
# no run with a contact (694 of 700).
name: fig3-course
duration: 90.0
dt: 0.01
seed: 1
robots:
  poses:                  # the Fig. 3 square about the origin, slightly out of shape
    - [-2.0, -1.2, 40deg]
    - [-0.8, 1.6, 50deg]
    - [2.0, 1.0, 45deg]
    - [0.9, -1.4, 35deg]
graph: ring
controller:
  law: formation_travel
  c: 8.0
  u_d: 0.5
  theta_d: 45deg
avoidance: {}
obstacles:
  - generate:
      count: 4
      kinds: [circle, box, polygon]
      size: [0.4, 2.5]
      region: [4, 4, 12, 12]    # centres within 4 m of the path's centre line y = x
      clearance: 1.0
      spacing: 0.5
record: {every: 0.05}
