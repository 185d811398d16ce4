# swarmbox_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, its tests found by ctest.
function(swarmbox_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMBOX_SCENARIO_DIR="${SWARMBOX_SCENARIO_DIR}"
    SWARMBOX_EXE="$<TARGET_FILE:swarmbox>")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main swarmbox_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(layering)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(docs)
add_subdirectory(fuzz)
