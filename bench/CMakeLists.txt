# Benchmarks: performance is measured here, never asserted in tests.
add_executable(swarmbox_kinematic_bench kinematic_bench.cpp)
target_link_libraries(swarmbox_kinematic_bench PRIVATE swarmbox_run swarmbox_warnings)

# Box2D backend and RaySensor throughput: `build/bench/swarmbox_box2d_bench [steps_scale]`.
add_executable(swarmbox_box2d_bench box2d_bench.cpp)
target_include_directories(swarmbox_box2d_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmbox_box2d_bench PRIVATE swarmbox_run box2d::box2d swarmbox_warnings)

# Render time and memory of a 10,000-robot, 60 s run (a plain program: run it under
# `/usr/bin/time -v` for the peak RSS).
add_executable(swarmbox_render_bench render_bench.cpp)
target_link_libraries(swarmbox_render_bench PRIVATE swarmbox_render swarmbox_warnings)

# Obstacle-field generation time: `build/bench/swarmbox_obstacle_field_bench [--repeats N]`.
add_executable(swarmbox_obstacle_field_bench obstacle_field_bench.cpp)
target_link_libraries(swarmbox_obstacle_field_bench PRIVATE swarmbox_scenario swarmbox_warnings)
