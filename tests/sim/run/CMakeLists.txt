swarmbox_add_test(test_sim_core SOURCES test_kinematic_paper.cpp test_formation_metrics.cpp
  LIBS swarmbox_run)
swarmbox_add_test(test_paper_box2d SOURCES test_paper_box2d.cpp LIBS swarmbox_run)
