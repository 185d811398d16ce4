swarmbox_add_test(test_graph SOURCES test_graph.cpp LIBS swarmbox_sensing)
swarmbox_add_test(test_ray_sensor SOURCES test_ray_sensor.cpp LIBS swarmbox_sensing box2d::box2d)
