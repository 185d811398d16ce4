# The command line as a library (swarmbox::main, app/swarmbox.hpp: the only CLI11 user) and the
# swarmbox executable, which is nothing but main() -> swarmbox::main.
swarmbox_layer(app FOLDER app
  SOURCES cli.cpp cmd_run.cpp cmd_check.cpp cmd_list.cpp cmd_render.cpp cmd_sweep.cpp
          scenario_lookup.cpp progress.cpp figures.cpp sweep_figures.cpp motion_outputs.cpp
  LAYERS sweep run render sensing recording scenario controllers base
  PUBLIC CLI11::CLI11)
# Where the source tree's scenarios are: the last place scenario_dir() looks (a build tree).
target_compile_definitions(swarmbox_app PRIVATE SWARMBOX_SCENARIO_DIR="${SWARMBOX_SCENARIO_DIR}")

add_executable(swarmbox main.cpp)
target_link_libraries(swarmbox PRIVATE swarmbox_app swarmbox_warnings)
