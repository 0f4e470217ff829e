# Tests: one Catch2 executable per area; every *_test.cpp in the area's folder belongs to it.
# add_unit_test(NAME FOLDER LIBS…) is the one-line helper.
function(add_unit_test name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    message(WARNING "tests/${folder} has no *_test.cpp yet")
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} Catch2::Catch2WithMain fmt::fmt)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
                                             ${PROJECT_SOURCE_DIR}/interpreter/src)
  target_compile_definitions(${name} PRIVATE
    DF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  df_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

add_unit_test(displayfile_tests displayfile df::displayfile)
add_unit_test(interpreter_tests interpreter df::interpreter PNG::PNG)

# The usage example in docs/displayfile.md is compiled and run as a test.
add_executable(doc_example_displayfile ${PROJECT_SOURCE_DIR}/docs/examples/displayfile_example.cpp)
target_link_libraries(doc_example_displayfile PRIVATE df::displayfile)
df_set_warnings(doc_example_displayfile)
add_test(NAME "docs: the displayfile usage example runs" COMMAND doc_example_displayfile)

# Packaging: install, then find_package(displayfile) from a consumer project (fmt's habit).
add_test(NAME "packaging: find_package(displayfile) works for a user's own project"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/packaging-check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_install.cmake)
