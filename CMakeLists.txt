cmake_minimum_required(VERSION 3.22)
project(limbic VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The closed-loop simulation is the hot path; -O3 is what the speed targets assume.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(LIMBIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LIMBIC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(LimbicDependencies)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(control)
add_subdirectory(geometry)
add_subdirectory(planning)
add_subdirectory(apps)

if(LIMBIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
