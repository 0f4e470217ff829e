# displayfile: the core library (instructions, segment table, transforms). Knows no pixels.
add_library(displayfile
  src/color_and_errors.cpp
  src/display_file.cpp
  src/instruction.cpp
  src/names.cpp
  src/print.cpp
  src/transform.cpp
)
add_library(df::displayfile ALIAS displayfile)
target_include_directories(displayfile PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(displayfile PUBLIC cxx_std_20)
target_link_libraries(displayfile PRIVATE fmt::fmt)
set_target_properties(displayfile PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME displayfile)
df_set_warnings(displayfile)

install(TARGETS displayfile EXPORT displayfileTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/df DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
