# viewer: the animation API, .dfs scenes as animations, the viewer's logic (plain C++, tested
# without SDL), the SDL2 shell (src/sdl_shell.cpp, the only file that includes SDL) and dfview.
find_package(SDL2 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(dfviewer
  src/actions.cpp
  src/clock.cpp
  src/controller.cpp
  src/demo.cpp
  src/overlay.cpp
  src/run.cpp
  src/scene.cpp
  src/sdl_shell.cpp
)
add_library(df::viewer ALIAS dfviewer)
target_include_directories(dfviewer
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  # The overlays draw with the interpreter's Canvas and 8x8 text (internal headers).
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/interpreter/src)
target_compile_features(dfviewer PUBLIC cxx_std_20)
target_link_libraries(dfviewer PUBLIC df::interpreter df::script PRIVATE SDL2::SDL2 CLI11::CLI11 fmt::fmt)
set_target_properties(dfviewer PROPERTIES EXPORT_NAME viewer)
df_set_warnings(dfviewer)
# Its own export set, so that find_package(displayfile) needs SDL2 and CLI11 only for
# COMPONENTS viewer (a static dfviewer carries them as link dependencies).
install(TARGETS dfviewer EXPORT displayfileViewerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/df DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(dfview dfview.cpp)
target_include_directories(dfview PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dfview PRIVATE df::viewer CLI11::CLI11 fmt::fmt)
df_set_warnings(dfview)
install(TARGETS dfview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

