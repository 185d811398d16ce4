# The paper's laws and the switching supervisor: Eigen only (no Box2D, no GL, no I/O).
add_library(swarmbox_controllers STATIC laws.cpp supervisor.cpp)
target_include_directories(swarmbox_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmbox_controllers PUBLIC Eigen3::Eigen PRIVATE swarmbox_warnings)
