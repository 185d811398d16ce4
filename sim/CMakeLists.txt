# Recording is plain data + CSV, linked by render/ without the physics.
add_library(swarmbox_recording STATIC recording.cpp)
target_include_directories(swarmbox_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmbox_recording PRIVATE swarmbox_warnings)

# The simulator: scenario model and loading, graph, backends, sensors, metrics, outputs.
# Only this library includes <box2d/...>.
add_library(swarmbox_sim STATIC
  scenario.cpp
  scenario_yaml.cpp
  scenario_yaml_writer.cpp
  yaml_reader.cpp
  layout.cpp
  obstacle_geometry.cpp
  metrics.cpp
  json.cpp
  spatial_grid.cpp
  graph.cpp
  formation_metrics.cpp
  kinematic_backend.cpp
  simulation.cpp
  output.cpp
  geometry.cpp
  box2d_world.cpp
  box2d_backend.cpp
  diff_drive.cpp
  ray_sensor.cpp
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
