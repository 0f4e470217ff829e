# Fuzzing: the harness library (one function per target that takes the fuzzer's bytes and
# aborts on anything wrong) and, with DF_BUILD_FUZZERS, one libFuzzer executable per target.
# The harness is built in every configuration so that tests/reliability can replay the inputs
# the fuzzers found through exactly the same code.
file(GLOB DF_FUZZ_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(fuzz_harness STATIC ${DF_FUZZ_HARNESS_SOURCES})
add_library(df::fuzz_harness ALIAS fuzz_harness)
target_include_directories(fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_link_libraries(fuzz_harness PUBLIC df::interpreter df::script)
df_set_warnings(fuzz_harness)

# Reads render fuzz inputs: what they decode to, and how long they take.
add_executable(describe_render targets/describe_render.cpp)
target_link_libraries(describe_render PRIVATE df::fuzz_harness)
df_set_warnings(describe_render)

if(DF_BUILD_FUZZERS)
  foreach(target png render script)
    add_executable(fuzz_${target} targets/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE df::fuzz_harness)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    df_set_warnings(fuzz_${target})
  endforeach()
endif()
