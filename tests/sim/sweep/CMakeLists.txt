swarmbox_add_test(test_sweep SOURCES test_sweep.cpp LIBS swarmbox_sweep)
