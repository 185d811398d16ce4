swarmbox_add_test(test_box2d SOURCES test_box2d.cpp LIBS swarmbox_run box2d::box2d)
# kinematic.integrator hold: the exact arc, the integrator a team gets, its error vs adaptive.
swarmbox_add_test(test_kinematic SOURCES test_kinematic.cpp LIBS swarmbox_run)
