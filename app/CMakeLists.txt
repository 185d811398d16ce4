add_executable(swarmbox main.cpp cmd_run.cpp cmd_check.cpp cmd_list.cpp cmd_render.cpp cmd_sweep.cpp
  scenario_lookup.cpp progress.cpp figures.cpp sweep_figures.cpp motion_outputs.cpp)
target_include_directories(swarmbox PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(swarmbox PRIVATE SWARMBOX_SCENARIO_DIR="${SWARMBOX_SCENARIO_DIR}")
target_link_libraries(swarmbox PRIVATE swarmbox_sweep swarmbox_run swarmbox_render CLI11::CLI11
  swarmbox_warnings)
