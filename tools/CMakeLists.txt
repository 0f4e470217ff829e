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
# The script tests run the built tool end to end.
if(TARGET script_tests)
  target_compile_definitions(script_tests PRIVATE DF_DFRENDER="$<TARGET_FILE:dfrender>")
  add_dependencies(script_tests dfrender)
endif()
