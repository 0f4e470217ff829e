# Benchmarks. Each bench_*.cpp is its own Google Benchmark executable.

# The standard workloads W1…W7 (shared/bench/workloads.md) and their display-file builders.
add_library(df_bench_workloads STATIC workloads/workloads.cpp)
target_link_libraries(df_bench_workloads PUBLIC df::displayfile)
target_include_directories(df_bench_workloads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
df_set_warnings(df_bench_workloads)

file(GLOB DF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${DF_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE df::interpreter df_bench_workloads benchmark::benchmark fmt::fmt)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/src)
  df_set_warnings(${name})
endforeach()

# The workloads' own tests (here rather than in tests/: the library exists only with bench/).
if(DF_BUILD_TESTS)
  add_executable(bench_workloads_tests ${PROJECT_SOURCE_DIR}/tests/bench/workloads_test.cpp)
  target_link_libraries(bench_workloads_tests PRIVATE df_bench_workloads Catch2::Catch2WithMain)
  df_set_warnings(bench_workloads_tests)
  catch_discover_tests(bench_workloads_tests TEST_PREFIX "bench_workloads_tests: ")
endif()
