# `cmake --install build [--prefix P]`: the swarmbox executable, the shipped scenarios, the docs,
# the public headers, libswarmbox.so and the CMake package (find_package(swarmbox CONFIG) gives
# swarmbox::swarmbox). Layout under P (GNUInstallDirs):
#   bin/swarmbox                      finds share/swarmbox/scenarios from its own location
#   lib/libswarmbox.so                every layer (PIC static libraries, whole) in one library
#   lib/cmake/swarmbox/               swarmbox-config.cmake, -config-version.cmake, -targets.cmake
#   include/swarmbox/{controllers,sim,app}/...   the headers, included as "controllers/x.hpp"
#   share/swarmbox/scenarios/         the shipped scenarios (`swarmbox list`)
#   share/doc/swarmbox/               README.md and docs/
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# One shared library made of every layer, so that a user's program links one target and none of
# the third-party libraries the layers use privately (Box2D, yaml-cpp, OSMesa, libav ... stay
# inside it). The layers have no static initialisers (the law table fills itself on first use),
# but a user may call any public function, so every object of every layer goes in
# (--whole-archive), not only those the library itself references.
set(swarmbox_library_layers app sweep run render sensing physics recording scenario geometry
    controllers base)
add_library(swarmbox_library SHARED ${PROJECT_SOURCE_DIR}/app/library.cpp)
add_library(swarmbox::swarmbox ALIAS swarmbox_library)
set(archives "")
foreach(layer IN LISTS swarmbox_library_layers)
  string(APPEND archives " $<TARGET_FILE:swarmbox_${layer}>")
endforeach()
target_link_options(swarmbox_library PRIVATE
  "SHELL:-Wl,--whole-archive${archives} -Wl,--no-whole-archive")
foreach(layer IN LISTS swarmbox_library_layers)
  # Their third-party libraries and link order; their include folders for app/library.cpp.
  target_link_libraries(swarmbox_library PRIVATE swarmbox_${layer})
endforeach()
target_link_libraries(swarmbox_library PUBLIC Eigen3::Eigen PRIVATE swarmbox_warnings)
target_include_directories(swarmbox_library PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/swarmbox>)
set_target_properties(swarmbox_library PROPERTIES OUTPUT_NAME swarmbox EXPORT_NAME swarmbox
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS swarmbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS swarmbox_library EXPORT swarmboxTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbox)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmbox/scenarios)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The headers of the library's API: the law table, the simulator, and swarmbox::main.
foreach(folder controllers sim)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbox/${folder} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/app/swarmbox.hpp ${PROJECT_SOURCE_DIR}/app/scenario_lookup.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbox/app)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbox)
install(EXPORT swarmboxTargets NAMESPACE swarmbox:: FILE swarmbox-targets.cmake
  DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/swarmbox-config.cmake.in
  ${PROJECT_BINARY_DIR}/swarmbox-config.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmbox-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/swarmbox-config.cmake
  ${PROJECT_BINARY_DIR}/swarmbox-config-version.cmake DESTINATION ${config_dir})
