# examples/programs: the seeds' animation exercises and interactive demos, each a small program on
# the public API (df::viewer). Each one runs headless for a few frames as a test.
set(DF_EXAMPLES
  rain_walk
  sunrise_sunset
  squash_and_stretch
  clock
  transform_playground
  cohen_sutherland
  curve_editor
  fractals
  double_buffering
)
foreach(example IN LISTS DF_EXAMPLES)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE df::viewer fmt::fmt)
  df_set_warnings(${example})
  if(DF_BUILD_TESTS)
    add_test(NAME "examples: ${example} runs headless"
             COMMAND ${example} --headless --frames 3 -o ${CMAKE_CURRENT_BINARY_DIR}/frames/${example})
  endif()
endforeach()
# The Cohen-Sutherland demo shows the interpreter's own region codes and clipping (an internal
# header of interpreter/src).
target_include_directories(cohen_sutherland PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/src)
