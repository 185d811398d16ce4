# tests of sim/
swarmbox_add_test(test_scenario_yaml SOURCES test_scenario_yaml.cpp LIBS swarmbox_sim yaml-cpp)
