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

# `cmake --install` into a temporary prefix; the installed binary, the worked example
# (examples/custom-law) built against it, and the installed Python package.
add_test(NAME InstallAndCustomLaw
  COMMAND ${PROJECT_SOURCE_DIR}/tests/install/install_test.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(InstallAndCustomLaw PROPERTIES TIMEOUT 900)

if(SWARMBOX_BUILD_PYTHON)
  # The Python module (tests/python), with Debian's python3 and python3-pytest.
  add_test(NAME PythonModule
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(PythonModule PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SWARMBOX_EXE=$<TARGET_FILE:swarmbox>;SWARMBOX_SCENARIOS=${SWARMBOX_SCENARIO_DIR}")
endif()
add_subdirectory(fuzz)

# trajectory.h5 read in one call from Debian's Python (python3-h5py, numpy), without swarmbox.
add_test(NAME TrajectoryHdf5Python
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
          ${PROJECT_SOURCE_DIR}/tests/python_h5/test_trajectory_h5.py)
set_tests_properties(TrajectoryHdf5Python PROPERTIES TIMEOUT 300
  ENVIRONMENT "SWARMBOX_EXE=$<TARGET_FILE:swarmbox>")
