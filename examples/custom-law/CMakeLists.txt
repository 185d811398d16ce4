# A program of one's own built on an installed swarmbox: the swarmbox command line plus one new
# control law, `pursuit` (pursuit.cpp). Configure against the install prefix P:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=P && cmake --build build
#   build/my-swarmbox run scenario.yaml -o out
cmake_minimum_required(VERSION 3.25)
project(custom_law LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(swarmbox CONFIG REQUIRED)

add_executable(my-swarmbox main.cpp pursuit.cpp)
target_link_libraries(my-swarmbox PRIVATE swarmbox::swarmbox)
