# tests of app/: end-to-end tests that run the real swarmbox binary (SWARMBOX_EXE).
swarmbox_add_test(test_cli SOURCES test_cli.cpp test_cli_bad_input.cpp LIBS util)
add_dependencies(test_cli swarmbox)
