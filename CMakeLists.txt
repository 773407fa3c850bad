cmake_minimum_required(VERSION 3.25)
project(sws VERSION 0.1.0 DESCRIPTION "Smart wheelchair sidewalk testbed" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Safe baseline for every target; never -march=native (PCL + Eigen alignment, DESIGN.md).
add_compile_options(-march=x86-64-v2)

include(SwsDependencies)
include(SwsTargets)

enable_testing()
include(GoogleTest)

add_subdirectory(stack)
add_subdirectory(worlds)
add_subdirectory(sim)
add_subdirectory(robot)
add_subdirectory(scenarios)
add_subdirectory(apps/sws)
add_subdirectory(tests)
add_subdirectory(bench)
