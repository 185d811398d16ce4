# 2-D geometry in doubles: convex pieces, polygon splitting, ray casts, separations, grids.
swarmbox_layer(geometry FOLDER sim/geometry SOURCES geometry.cpp spatial_grid.cpp
  LAYERS base PUBLIC Eigen3::Eigen)
