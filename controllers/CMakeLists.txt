# The law table (controller.hpp, registry.cpp), the paper's laws as its rows (paper_laws.cpp),
# their equations (laws.cpp), the switching supervisor and the cbf safety filter (avoidance.cpp): Eigen only (no Box2D, no GL, no I/O).
swarmbox_layer(controllers FOLDER controllers
  SOURCES registry.cpp paper_laws.cpp laws.cpp supervisor.cpp avoidance.cpp
  PUBLIC Eigen3::Eigen)
