# The paper's laws and the switching supervisor: Eigen only (no Box2D, no GL, no I/O).
swarmbox_layer(controllers FOLDER controllers SOURCES laws.cpp supervisor.cpp
  PUBLIC Eigen3::Eigen)
