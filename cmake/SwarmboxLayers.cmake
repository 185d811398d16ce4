# The layers of swarmbox and the direction of their dependencies, declared once.
#
#   swarmbox_layer(NAME FOLDER SOURCES... [LAYERS lower layers...] [PUBLIC libs] [PRIVATE libs])
#
# makes the static library swarmbox_<NAME> from the sources of FOLDER, links it to the lower
# layers it names (PUBLIC) and to third-party libraries, and records "FOLDER may include the
# folders of these layers" (and no others: naming a layer does not pass on what that layer
# uses). cmake/check_layers.cmake reads that record and fails the build when a
# file includes a folder its layer does not depend on (tests/layering runs the same check).
function(swarmbox_layer name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;LAYERS;PUBLIC;PRIVATE" ${ARGN})
  set(target swarmbox_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(swarmbox::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/swarmbox>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(lower "")
  foreach(layer IN LISTS ARG_LAYERS)
    list(APPEND lower swarmbox_${layer})
  endforeach()
  target_link_libraries(${target} PUBLIC ${lower} ${ARG_PUBLIC}
    PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:swarmbox_warnings>)
  add_dependencies(${target} swarmbox_check_layers)
  # A file may include its own layer and the layers named here, not what those reach in turn:
  # every layer says in its CMakeLists.txt exactly which layers it uses.
  set_property(GLOBAL PROPERTY SWARMBOX_LAYER_CLOSURE_${name} ${name} ${ARG_LAYERS})
  set_property(GLOBAL PROPERTY SWARMBOX_LAYER_FOLDER_${name} ${ARG_FOLDER})
  set_property(GLOBAL APPEND PROPERTY SWARMBOX_LAYERS ${name})
endfunction()

# Writes build/layers.txt, one line per layer: "layer folder allowed-folder allowed-folder ...".
function(swarmbox_write_layer_table path)
  get_property(layers GLOBAL PROPERTY SWARMBOX_LAYERS)
  set(text "")
  foreach(layer IN LISTS layers)
    get_property(folder GLOBAL PROPERTY SWARMBOX_LAYER_FOLDER_${layer})
    get_property(closure GLOBAL PROPERTY SWARMBOX_LAYER_CLOSURE_${layer})
    set(line "${layer} ${folder}")
    foreach(allowed IN LISTS closure)
      get_property(allowed_folder GLOBAL PROPERTY SWARMBOX_LAYER_FOLDER_${allowed})
      string(APPEND line " ${allowed_folder}")
    endforeach()
    string(APPEND text "${line}\n")
  endforeach()
  file(GENERATE OUTPUT ${path} CONTENT "${text}")
endfunction()
