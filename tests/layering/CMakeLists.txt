swarmbox_add_test(test_layering SOURCES test_layering.cpp)
target_compile_definitions(test_layering PRIVATE SWARMBOX_BINARY_DIR="${PROJECT_BINARY_DIR}")
