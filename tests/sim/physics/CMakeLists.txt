swarmbox_add_test(test_box2d SOURCES test_box2d.cpp LIBS swarmbox_run box2d::box2d)
