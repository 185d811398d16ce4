swarmbox_add_test(test_sim_core
  SOURCES test_kinematic_paper.cpp test_graph.cpp test_formation_metrics.cpp test_recording.cpp
  LIBS swarmbox_sim)
swarmbox_add_test(test_scenario_yaml SOURCES test_scenario_yaml.cpp LIBS swarmbox_sim yaml-cpp)
