# Benchmarks. Each bench_*.cpp is its own Google Benchmark executable, except bench_race, the
# side-by-side race against Cairo and SDL2 (its own timing loop), built only when both are found.

# The standard workloads W1…W7 (shared/bench/workloads.md) and their display-file builders.
add_library(df_bench_workloads STATIC workloads/workloads.cpp)
target_link_libraries(df_bench_workloads PUBLIC df::displayfile)
target_include_directories(df_bench_workloads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
df_set_warnings(df_bench_workloads)

file(GLOB DF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(REMOVE_ITEM DF_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_race.cpp)
foreach(source ${DF_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE df::interpreter df_bench_workloads benchmark::benchmark fmt::fmt)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/src)
  df_set_warnings(${name})
endforeach()

# Cairo and SDL2 are benchmark-only dependencies: the libraries and tools never link them.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
endif()
find_package(SDL2 CONFIG QUIET)
if(CAIRO_FOUND AND TARGET SDL2::SDL2)
  add_executable(bench_race bench_race.cpp
    race/our_painter.cpp race/textbook_painter.cpp race/cairo_painter.cpp race/sdl_painter.cpp
    race/pixel_scene.cpp)
  target_link_libraries(bench_race PRIVATE df::interpreter df_bench_workloads PkgConfig::CAIRO
                                           SDL2::SDL2 fmt::fmt)
  target_include_directories(bench_race PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/src)
  df_set_warnings(bench_race)
  # --check makes the smoke test a differential test of the whole pipeline: identical pixels to
  # the textbook baseline, within 0.5 % of Cairo's aliased fills, incremental W7 exact.
  add_test(NAME "bench: bench_race --quick draws every workload, ours as textbook and Cairo do"
           COMMAND bench_race --quick --runs 1 --check)
  set_tests_properties("bench: bench_race --quick draws every workload, ours as textbook and Cairo do"
                       PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=dummy" TIMEOUT 120)
else()
  message(STATUS "Cairo or SDL2 not found: bench_race is not built")
endif()

# The workloads' own tests (here rather than in tests/: the library exists only with bench/).
if(DF_BUILD_TESTS)
  add_executable(bench_workloads_tests ${PROJECT_SOURCE_DIR}/tests/bench/workloads_test.cpp)
  target_link_libraries(bench_workloads_tests PRIVATE df_bench_workloads Catch2::Catch2WithMain)
  df_set_warnings(bench_workloads_tests)
  catch_discover_tests(bench_workloads_tests TEST_PREFIX "bench_workloads_tests: ")
endif()

# bench_bgi drives the BGI library (graphics.h) as a lab program would.
if(TARGET bench_bgi)
  target_link_libraries(bench_bgi PRIVATE df::bgi)
endif()
