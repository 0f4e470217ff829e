# script: the .dfs display-file script (parser, executor, keyframe timeline, saving) and the
# dfrender command.
file(GLOB DF_SCRIPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dfscript ${DF_SCRIPT_SOURCES})
add_library(df::script ALIAS dfscript)
target_include_directories(dfscript
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(dfscript PUBLIC cxx_std_20)
target_link_libraries(dfscript PUBLIC interpreter PRIVATE fmt::fmt)
set_target_properties(dfscript PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME script)
df_set_warnings(dfscript)

install(TARGETS dfscript EXPORT displayfileTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/df DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
