# interpreter: viewing pipeline, clipping, rasterization, frames and PNG files.
# Sources are globbed per algorithm folder so that a new algorithm file needs no CMake edit.
file(GLOB_RECURSE DF_INTERPRETER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(interpreter ${DF_INTERPRETER_SOURCES})
add_library(df::interpreter ALIAS interpreter)
target_include_directories(interpreter
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(interpreter PUBLIC cxx_std_20)
target_link_libraries(interpreter PUBLIC displayfile PRIVATE PNG::PNG fmt::fmt)
set_target_properties(interpreter PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME interpreter)
df_set_warnings(interpreter)

install(TARGETS interpreter EXPORT displayfileTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/df DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
