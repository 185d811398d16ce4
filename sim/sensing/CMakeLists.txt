# What robots sense: the communication graph (static or k-nearest/disk) and the ray sensor.
swarmbox_layer(sensing FOLDER sim/sensing SOURCES graph.cpp ray_sensor.cpp
  LAYERS physics scenario geometry base PRIVATE Threads::Threads)
