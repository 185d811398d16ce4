swarmbox_add_test(test_controllers SOURCES test_laws.cpp test_law_table.cpp test_supervisor.cpp
  test_avoidance.cpp
  LIBS swarmbox_controllers)
