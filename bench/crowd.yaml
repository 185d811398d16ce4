# A crowd: 1,000 robots in a random disk gathering by the rendezvous law (6) over a 2-nearest
# graph, every robot scanning 36 rays, strategy cbf's avoidance (robots avoid robots), box2d,
# 10 s. The robots start at least 0.5 m apart (centres; a body is 0.4 m across; 1.2 m on
# average), so the crowd is dense from the first step: the measurement of issue 9's "no robot
# contacts in a crowd" (README, docs/reproduction.md #13). Counted over seeds (each another disk):
#   for s in 1 2 3 4 5 6 7 8; do
#     build/app/swarmbox run bench/crowd.yaml -o /tmp/crowd-$s --no-png -q --set seed=$s
#     grep -o '"robot_contacts": *[0-9]*' /tmp/crowd-$s/summary.json
#   done
# The 200-robot crowd: --set robots.generate.count=200 --set robots.generate.radius=10;
# formation travel instead: --set controller.law=formation_travel --set controller.c=9
# --set controller.u_d=0.5.
name: crowd
duration: 10.0
dt: 0.01
seed: 1
physics: box2d
robots:
  generate: {count: 1000, layout: random_disk, radius: 22, min_spacing: 0.5}
graph: {k_nearest: 2}
controller: {law: rendezvous}
avoidance: {}
sensor: {rays: 36}
