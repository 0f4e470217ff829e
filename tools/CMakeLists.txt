# Command-line tools.
add_executable(dfinfo dfinfo.cpp)
target_link_libraries(dfinfo PRIVATE df::displayfile fmt::fmt)
df_set_warnings(dfinfo)
install(TARGETS dfinfo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
