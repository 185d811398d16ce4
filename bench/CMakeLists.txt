# Benchmarks: performance is measured here, never asserted in tests.
add_executable(swarmbox_kinematic_bench kinematic_bench.cpp)
target_link_libraries(swarmbox_kinematic_bench PRIVATE swarmbox_sim swarmbox_warnings)
