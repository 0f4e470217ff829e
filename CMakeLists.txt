# The segmented display-file graphics system: libraries displayfile, interpreter and script, tools,
# tests.
cmake_minimum_required(VERSION 3.25)
project(displayfile VERSION 0.1.0 DESCRIPTION "Segmented display-file graphics system" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)
include(Sanitizers)
include(Fuzzing)
include(GNUInstallDirs)

option(DF_BUILD_TESTS "Build the tests" ON)
option(DF_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(DF_BUILD_VIEWER "Build the SDL2 viewer" ON)

find_package(fmt REQUIRED)
find_package(PNG REQUIRED)

add_subdirectory(displayfile)
add_subdirectory(interpreter)
add_subdirectory(script)
if(DF_BUILD_VIEWER)
  add_subdirectory(viewer) # after script/: dfview loads .dfs scenes through df::script
endif()
add_subdirectory(bgi) # Borland graphics.h on the display file (needs SDL2 for its window)

if(DF_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()

if(DF_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()

add_subdirectory(tools)
add_subdirectory(examples)
# The fuzz harness library is always built (tests/reliability replays crash inputs through
# it); the libFuzzer executables only with DF_BUILD_FUZZERS.
add_subdirectory(fuzz)
add_subdirectory(packaging)
