# Benchmarks: `swarmbox_bench` (performance is measured here, never asserted in tests).

# Render time and memory of a 10,000-robot, 60 s run (a plain program: run it under
# `/usr/bin/time -v` for the peak RSS).
add_executable(swarmbox_render_bench render_bench.cpp)
target_link_libraries(swarmbox_render_bench PRIVATE swarmbox_render swarmbox_warnings)
