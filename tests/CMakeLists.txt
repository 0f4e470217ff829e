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
# Hostile input, the strong guarantee, and the inputs the fuzzers found, replayed through the
# fuzz harness (fuzz/harness) built with the normal compiler.
add_unit_test(reliability_tests reliability df::interpreter df::fuzz_harness)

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

# valgrind memcheck, once per CI run, over a small subset (the dev preset turns it on; ASan
# and valgrind cannot share a process). libpng's longjmp error path and the display file's
# copy-heavy operations are where a leak or an uninitialised read would hide.
option(DF_VALGRIND "Run a subset of the tests under valgrind memcheck (ctest label valgrind)" OFF)
if(DF_VALGRIND)
  if(DF_SANITIZE OR DF_BUILD_FUZZERS)
    message(FATAL_ERROR "DF_VALGRIND cannot be combined with DF_SANITIZE or DF_BUILD_FUZZERS")
  endif()
  find_program(DF_VALGRIND_PROGRAM valgrind)
  if(NOT DF_VALGRIND_PROGRAM)
    message(WARNING "valgrind not found (apt-get install valgrind): the valgrind tests are left out")
  else()
    function(add_valgrind_test name target)
      add_test(NAME "valgrind: ${name}"
        COMMAND ${DF_VALGRIND_PROGRAM} --error-exitcode=1 --leak-check=full --num-callers=30
                $<TARGET_FILE:${target}> ${ARGN})
      set_tests_properties("valgrind: ${name}" PROPERTIES LABELS valgrind TIMEOUT 900)
    endfunction()
    add_valgrind_test("displayfile_tests but the long random walk" displayfile_tests
                      "~Random operation sequences*")
    add_valgrind_test("interpreter_tests [png]" interpreter_tests "[png]")
    add_valgrind_test("reliability_tests [hostile] and [png]" reliability_tests
                      "[hostile]~[render]~[large],[png]~[large],Hostile input: huge line widths*")
  endif()
endif()

# ThreadSanitizer (the tsan preset) over the tests of the one component with threads, the
# Renderer's banded frames.
if(DF_SANITIZE_THREAD)
  add_test(NAME "tsan: the Renderer threads (tests/interpreter/renderer_test.cpp)"
    COMMAND interpreter_tests "-#" "[#renderer_test]")
  set_tests_properties("tsan: the Renderer threads (tests/interpreter/renderer_test.cpp)"
    PROPERTIES LABELS tsan)
endif()
