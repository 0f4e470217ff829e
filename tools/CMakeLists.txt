# Command-line tools.
add_executable(dfinfo dfinfo.cpp)
target_link_libraries(dfinfo PRIVATE df::displayfile fmt::fmt)
df_set_warnings(dfinfo)
install(TARGETS dfinfo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# dfrender: .dfs scenes to PNG files. CLI11 parses its options (Debian: libcli11-dev).
find_package(CLI11 CONFIG REQUIRED)
# Until the interpreter defines df::render the tool cannot link; it is built once it does.
# (Temporary: remove this check when render lands in main.)
file(GLOB_RECURSE DF_INTERPRETER_CPP ${PROJECT_SOURCE_DIR}/interpreter/src/*.cpp)
set(DF_HAVE_RENDER OFF)
foreach(source ${DF_INTERPRETER_CPP})
  file(STRINGS ${source} definitions REGEX "^void render\\(const DisplayFile")
  if(definitions)
    set(DF_HAVE_RENDER ON)
  endif()
endforeach()
add_library(dfrender_main OBJECT dfrender.cpp)
target_link_libraries(dfrender_main PRIVATE df::script df::interpreter fmt::fmt CLI11::CLI11)
df_set_warnings(dfrender_main)
if(DF_HAVE_RENDER)
  add_executable(dfrender $<TARGET_OBJECTS:dfrender_main>)
  target_link_libraries(dfrender PRIVATE df::script df::interpreter fmt::fmt)
  install(TARGETS dfrender RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "df::render is not defined yet: dfrender is compiled but not linked")
endif()
# The script tests run the built tool end to end.
if(TARGET dfrender AND TARGET script_tests)
  target_compile_definitions(script_tests PRIVATE DF_DFRENDER="$<TARGET_FILE:dfrender>"
                                                  DF_HAVE_RENDER=1)
  add_dependencies(script_tests dfrender)
endif()
