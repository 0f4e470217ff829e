# The dfbgi tests (ctest label bgi): the source preparation, the driver's messages, and the lab
# programs of tests/bgi/programs built with dfbgi, run headless and compared with the goldens
# in tests/bgi/golden. Run at the end of the top-level CMakeLists.txt (Catch2 is found there).
file(GLOB DF_DFBGI_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bgi/driver/*_test.cpp)
add_executable(dfbgi_tests ${DF_DFBGI_TEST_SOURCES})
target_link_libraries(dfbgi_tests PRIVATE dfbgi_source df::interpreter PNG::PNG
                                          Catch2::Catch2WithMain fmt::fmt)
target_include_directories(dfbgi_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(dfbgi_tests PRIVATE
  DF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DF_BINARY_DIR="${PROJECT_BINARY_DIR}"
  DF_DFBGI="$<TARGET_FILE:dfbgi>")
df_set_warnings(dfbgi_tests)
add_dependencies(dfbgi_tests dfbgi)
catch_discover_tests(dfbgi_tests TEST_PREFIX "dfbgi_tests: " PROPERTIES LABELS bgi)

add_test(NAME "dfbgi: installed, it builds and runs a lab program from its prefix"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DPROGRAM=${PROJECT_SOURCE_DIR}/tests/bgi/programs/koch_curve.c
          -DWORK_DIR=${PROJECT_BINARY_DIR}/dfbgi-install-check
          -P ${PROJECT_SOURCE_DIR}/bgi/tools/dfbgi_install_check.cmake)
set_tests_properties("dfbgi: installed, it builds and runs a lab program from its prefix"
  PROPERTIES LABELS bgi)
