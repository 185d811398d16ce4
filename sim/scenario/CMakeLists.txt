# The Scenario model and its YAML file form (the only yaml-cpp user), overrides, layouts.
swarmbox_layer(scenario FOLDER sim/scenario
  SOURCES scenario.cpp scenario_yaml.cpp scenario_yaml_writer.cpp yaml_reader.cpp layout.cpp
          scenario_geometry.cpp obstacle_field.cpp
  LAYERS geometry controllers base PRIVATE yaml-cpp)
