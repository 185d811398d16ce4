# Recording is plain data + CSV, linked by render/ without the physics.
add_library(swarmbox_recording STATIC recording.cpp)
target_include_directories(swarmbox_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmbox_recording PRIVATE swarmbox_warnings)

# The simulator: scenario model and loading, graph, backends, sensors, metrics, outputs.
# Only this library includes <box2d/...>.
add_library(swarmbox_sim STATIC
  scenario.cpp
  metrics.cpp
)
target_include_directories(swarmbox_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmbox_sim
  PUBLIC swarmbox_controllers swarmbox_recording Eigen3::Eigen
  PRIVATE box2d::box2d yaml-cpp Threads::Threads swarmbox_warnings)

# Parameter sweeps (plan, results.csv, workers, shards, merge): sweep*.cpp.
target_sources(swarmbox_sim PRIVATE
  sweep.cpp
  sweep_plan.cpp
  sweep_results.cpp
  sweep_runner.cpp
  sweep_summary.cpp
  sweep_text.cpp
)
# TODO(lead): remove once merged (sweep_runner.cpp calls the core and box2d_warm_up() plainly then).
set(sweep_runner_definitions "")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/simulation.cpp)
  list(APPEND sweep_runner_definitions SWARMBOX_SWEEP_HAS_CORE=1)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/box2d_world.cpp)
  list(APPEND sweep_runner_definitions SWARMBOX_SWEEP_HAS_BOX2D=1)
endif()
set_source_files_properties(sweep_runner.cpp PROPERTIES COMPILE_DEFINITIONS "${sweep_runner_definitions}")
