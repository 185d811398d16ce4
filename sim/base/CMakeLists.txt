# Errors, counter-based random numbers, number and JSON text: no project dependencies.
swarmbox_layer(base FOLDER sim/base SOURCES json.cpp)
