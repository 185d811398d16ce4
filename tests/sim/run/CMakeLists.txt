swarmbox_add_test(test_sim_core SOURCES test_kinematic_paper.cpp test_formation_metrics.cpp
  LIBS swarmbox_run)
swarmbox_add_test(test_paper_box2d SOURCES test_paper_box2d.cpp LIBS swarmbox_run)
# A law registered by the test itself, as a user's own project would: loaded, run, written back.
swarmbox_add_test(test_user_law SOURCES test_user_law.cpp LIBS swarmbox_run)
# noise and comm: statistics of each draw, zero = none, seeds, hand-computed delayed/lossy steps.
swarmbox_add_test(test_noise SOURCES test_noise.cpp LIBS swarmbox_run)
# The run one period at a time (what the Python module drives).
swarmbox_add_test(test_stepped_simulation SOURCES test_stepped_simulation.cpp LIBS swarmbox_run)
# docs/reproduction.md #9 and #10: turned scenes, wheel limits, what `converged` asks.
swarmbox_add_test(test_frame_rotation SOURCES test_frame_rotation.cpp LIBS swarmbox_run)
# docs/reproduction.md #14: law (11) from a disturbed start, invariant against bounded form.
swarmbox_add_test(test_travel_disturbed SOURCES test_travel_disturbed.cpp LIBS swarmbox_run)
# robots.groups: each backend, the ray sensor, min_clearance and summary.json per robot's model.
swarmbox_add_test(test_mixed_robots SOURCES test_mixed_robots.cpp LIBS swarmbox_run box2d::box2d)
# avoidance.strategy cbf (docs/avoidance.md): a small course without contacts, a crowd without any.
swarmbox_add_test(test_avoidance_course SOURCES test_avoidance_course.cpp LIBS swarmbox_run)
# The control stage's shortcuts (angles reused from jump_due, alpha_o only where read) against
# the plain evaluation.
swarmbox_add_test(test_control_stage SOURCES test_control_stage.cpp LIBS swarmbox_run)
