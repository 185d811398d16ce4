# tests of app/
# Spawns the real binary, so it must exist before the test runs.
swarmbox_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS swarmbox_sim)
add_dependencies(test_sweep_cli swarmbox)
