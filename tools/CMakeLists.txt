# Command-line tools.
add_executable(dfinfo dfinfo.cpp)
target_link_libraries(dfinfo PRIVATE df::displayfile fmt::fmt)
df_set_warnings(dfinfo)
install(TARGETS dfinfo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# dfrender: .dfs scenes to PNG files. CLI11 parses its options (Debian: libcli11-dev).
find_package(CLI11 CONFIG REQUIRED)
add_executable(dfrender dfrender.cpp)
target_link_libraries(dfrender PRIVATE df::script df::interpreter fmt::fmt CLI11::CLI11)
df_set_warnings(dfrender)
install(TARGETS dfrender RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# dfstrip: PNG frames side by side, for the pictures of animations (docs/make_gallery.sh,
# docs/images/make_demo_strip.sh). Plain C++ (no SDL), so the gallery needs no viewer.
add_executable(dfstrip dfstrip.cpp)
target_link_libraries(dfstrip PRIVATE df::interpreter CLI11::CLI11 fmt::fmt)
df_set_warnings(dfstrip)

# The script tests run the built tools end to end (dfrender; the gallery script, which runs
# dfrender and dfstrip from the build folder).
if(TARGET script_tests)
  target_compile_definitions(script_tests PRIVATE DF_DFRENDER="$<TARGET_FILE:dfrender>")
  add_dependencies(script_tests dfrender dfstrip)
endif()
