# An OMPL application of its own that plans with burstar, built against the installed package:
#   cmake -S examples/point_among_discs -B build-example -DCMAKE_PREFIX_PATH=<burstar's install prefix>
#   cmake --build build-example && build-example/point_among_discs
cmake_minimum_required(VERSION 3.16)
project(point_among_discs LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Brings OMPL, FCL, Eigen and Boost along: burstar::burstar carries their include directories and libraries.
find_package(burstar REQUIRED)

add_executable(point_among_discs point_among_discs.cpp)
target_link_libraries(point_among_discs PRIVATE burstar::burstar)
target_compile_options(point_among_discs PRIVATE -Wall -Wextra)
