cmake_minimum_required(VERSION 3.25)
project(swarmbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWARMBOX_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(SWARMBOX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWARMBOX_BUILD_BENCH "Build the benchmarks" ON)
option(SWARMBOX_BUILD_PYTHON "Build the Python module (python3-pybind11, python3-numpy)" ON)
option(SWARMBOX_FUZZ "Also build the libFuzzer driver tests/fuzz (clang; scripts/sanitize.sh fuzz)" OFF)

# Every dependency is a Debian 12 package (scripts/install-deps.sh); nothing is downloaded.
find_package(box2d CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# PNG files (render/png.cpp).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# trajectory.h5 (record.format: hdf5), used only in sim/recording.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
# Video encoders (render --video): optional, see render/CMakeLists.txt and docs/render.md.
option(SWARMBOX_REQUIRE_VIDEO "Fail the configure step when libavcodec or giflib is missing" OFF)
pkg_check_modules(LIBAV IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(GIF 5)
foreach(encoder LIBAV GIF)
  if(NOT ${encoder}_FOUND)
    if(SWARMBOX_REQUIRE_VIDEO)
      message(FATAL_ERROR "SWARMBOX_REQUIRE_VIDEO: ${encoder} not found (scripts/install-deps.sh)")
    endif()
    message(WARNING "${encoder} not found: `swarmbox render --video` will not write "
                    "${encoder}-encoded files (install libavcodec-dev libavformat-dev "
                    "libswscale-dev libgif-dev)")
  endif()
endforeach()

add_library(swarmbox_warnings INTERFACE)
target_compile_options(swarmbox_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${SWARMBOX_WERROR}>:-Werror>)

include(cmake/SwarmboxLayers.cmake)
# Fails the build when a file includes a layer it may not depend on (cmake/check_layers.cmake).
add_custom_target(swarmbox_check_layers ALL
  COMMAND ${CMAKE_COMMAND} -DTABLE=${PROJECT_BINARY_DIR}/layers.txt
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the include direction of the layers"
  VERBATIM)

# Where shipped scenarios live, so `swarmbox run paper/fig3` works from any folder.
set(SWARMBOX_SCENARIO_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)
swarmbox_write_layer_table(${PROJECT_BINARY_DIR}/layers.txt)
include(cmake/SwarmboxInstall.cmake)
if(SWARMBOX_BUILD_PYTHON)
  # Debian's python3 (where python3-numpy and python3-pybind11 are), not one first on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

if(SWARMBOX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SWARMBOX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
