# Recording: plain data + trajectory.csv, linked by render/ without the physics.
swarmbox_layer(recording FOLDER sim/recording SOURCES recording.cpp LAYERS base)
