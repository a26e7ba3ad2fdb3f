cmake_minimum_required(VERSION 3.22)
project(limbic VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
option(LIMBIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LIMBIC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Sanitizer build of everything (gcc or clang): -fsanitize=address,undefined, UB is fatal.
# Without a build type it is a Debug build compiled -O1 -g, so asserts stay active.
option(LIMBIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Fuzz build (clang only): the geometry library and the libFuzzer targets of tests/fuzz,
# nothing else, with -fsanitize=fuzzer,address,undefined (see cmake/LimbicSanitizers.cmake).
option(LIMBIC_FUZZ "Build only geometry and the libFuzzer targets (requires clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  if(LIMBIC_SANITIZE OR LIMBIC_FUZZ)
    set(CMAKE_BUILD_TYPE Debug CACHE STRING "Build type" FORCE)
  else()
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
# The closed-loop simulation is the hot path; -O3 is what the speed targets assume.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(LimbicSanitizers)
include(LimbicDependencies)

add_compile_options(-Wall -Wextra -Wpedantic)

if(LIMBIC_FUZZ)
  add_subdirectory(geometry)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(control)
add_subdirectory(geometry)
add_subdirectory(planning)
add_subdirectory(apps)

if(LIMBIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
