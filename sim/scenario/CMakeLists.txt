# The Scenario model and its YAML file form (the only yaml-cpp user), overrides, layouts. It uses
# recording for record.format (the RecordFormat enum of the file forms).
swarmbox_layer(scenario FOLDER sim/scenario
  SOURCES scenario.cpp scenario_yaml.cpp scenario_yaml_writer.cpp yaml_reader.cpp layout.cpp
          scenario_geometry.cpp obstacle_field.cpp
  LAYERS geometry controllers recording base PRIVATE yaml-cpp)
