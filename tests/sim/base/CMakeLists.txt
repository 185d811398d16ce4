swarmbox_add_test(test_base SOURCES test_base.cpp LIBS swarmbox_base)
