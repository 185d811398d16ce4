swarmbox_add_test(test_sim_core
  SOURCES test_kinematic_paper.cpp test_graph.cpp test_formation_metrics.cpp test_recording.cpp
  LIBS swarmbox_sim)
swarmbox_add_test(test_scenario_yaml SOURCES test_scenario_yaml.cpp LIBS swarmbox_sim yaml-cpp)
swarmbox_add_test(test_box2d SOURCES test_box2d.cpp LIBS swarmbox_sim box2d::box2d)
swarmbox_add_test(test_box2d_geometry SOURCES test_box2d_geometry.cpp LIBS swarmbox_sim)
swarmbox_add_test(test_ray_sensor SOURCES test_ray_sensor.cpp LIBS swarmbox_sim box2d::box2d)
swarmbox_add_test(test_sweep SOURCES test_sweep.cpp LIBS swarmbox_sim)
swarmbox_add_test(test_paper_box2d SOURCES test_paper_box2d.cpp LIBS swarmbox_sim)
