# Recording: plain data + its file forms (trajectory.csv, trajectory.h5: the only HDF5 user),
# linked by render/ without the physics.
swarmbox_layer(recording FOLDER sim/recording SOURCES recording.cpp recording_sink.cpp LAYERS base
  PRIVATE PkgConfig::HDF5)
