# Example scenes: the generators that write the fractal scenes (examples/scenes/*.dfs, committed;
# a test checks they are what the generators write).
foreach(generator koch_snowflake hilbert_curve bouncing_ball)
  add_executable(${generator} generators/${generator}.cpp)
  target_link_libraries(${generator} PRIVATE df::script fmt::fmt)
  df_set_warnings(${generator})
endforeach()

# The example programs on the viewer's animation API; each runs headless as a test.
if(DF_BUILD_VIEWER)
  add_subdirectory(programs)
endif()
