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
add_unit_test(script_tests script df::script)
# Hostile input, the strong guarantee, and the inputs the fuzzers found, replayed through the
# fuzz harness (fuzz/harness) built with the normal compiler.
add_unit_test(reliability_tests reliability df::interpreter df::script df::fuzz_harness)

# The usage example in docs/displayfile.md is compiled and run as a test.
add_executable(doc_example_displayfile ${PROJECT_SOURCE_DIR}/docs/examples/displayfile_example.cpp)
target_link_libraries(doc_example_displayfile PRIVATE df::displayfile)
df_set_warnings(doc_example_displayfile)
add_test(NAME "docs: the displayfile usage example runs" COMMAND doc_example_displayfile)

# Packaging: install, then find_package(displayfile) from a consumer project (fmt's habit).
add_test(NAME "packaging: find_package(displayfile) works for a user's own project"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/packaging-check
          "-DCONSUMER_FLAGS=$<$<BOOL:${DF_SANITIZE}>:-fsanitize=address,undefined>"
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

if(DF_BUILD_VIEWER)
  add_unit_test(viewer_tests viewer df::viewer)
  target_include_directories(viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)

  add_test(NAME "viewer: dfview without a display names the headless command and fails"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/no_display_test.sh $<TARGET_FILE:dfview>)
  add_test(NAME "viewer: dfview --help lists the controls" COMMAND dfview --help)
  set_tests_properties("viewer: dfview --help lists the controls" PROPERTIES
    PASS_REGULAR_EXPRESSION "space +pause / resume.*1 \\.\\.\\. 9 +toggle the visibility.*Esc +quit")
  add_test(NAME "viewer: dfview --headless writes the demo's frames"
           COMMAND dfview --headless --frames 3 -o ${CMAKE_CURRENT_BINARY_DIR}/dfview_headless)

  # dfview plays scenes frame for frame as dfrender renders them.
  foreach(scene tests/viewer/scenes/frames_and_keys tests/viewer/scenes/keys examples/scenes/clipping)
    get_filename_component(scene_name ${scene} NAME)
    add_test(NAME "viewer: dfview --headless ${scene_name}.dfs gives dfrender's frames"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/dfview_matches_dfrender.sh
                     $<TARGET_FILE:dfview> $<TARGET_FILE:dfrender> ${PROJECT_SOURCE_DIR}/${scene}.dfs
                     ${CMAKE_CURRENT_BINARY_DIR}/dfview_matches_dfrender/${scene_name})
  endforeach()

  # The complete program in docs/viewer.md is compiled, run headless, and shown as it is.
  add_executable(doc_example_viewer ${PROJECT_SOURCE_DIR}/docs/examples/viewer_example.cpp)
  target_link_libraries(doc_example_viewer PRIVATE df::viewer)
  df_set_warnings(doc_example_viewer)
  add_test(NAME "docs: the viewer example runs headless"
           COMMAND doc_example_viewer --headless --frames 3 -o ${CMAKE_CURRENT_BINARY_DIR}/doc_example_viewer_frames)
  add_test(NAME "docs: viewer.md shows docs/examples/viewer_example.cpp as it is"
           COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/viewer.md
                   -DPROGRAM=${PROJECT_SOURCE_DIR}/docs/examples/viewer_example.cpp
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/doc_matches_program.cmake)

  # The real window under Xvfb, compared with a screenshot taken from the X server.
  find_package(X11)
  if(X11_FOUND)
    add_executable(x11_window_shot viewer/tools/x11_window_shot.cpp)
    target_link_libraries(x11_window_shot PRIVATE df::interpreter X11::X11 fmt::fmt)
    df_set_warnings(x11_window_shot)
    add_test(NAME "viewer: the real window under Xvfb shows the headless frame"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/xvfb_window_test.sh
                     $<TARGET_FILE:dfview> $<TARGET_FILE:x11_window_shot>
                     ${CMAKE_CURRENT_BINARY_DIR}/xvfb_window_test)
    set_tests_properties("viewer: the real window under Xvfb shows the headless frame"
                         PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  else()
    message(STATUS "Xlib not found: the viewer's real-window test is not built")
  endif()
endif()

# BGI (bgi/): the unit tests per BGI function, headless (label bgi); every tests/bgi/*_test.cpp
# belongs to bgi_tests.
file(GLOB bgi_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bgi/*_test.cpp)
add_executable(bgi_tests ${bgi_test_sources})
target_link_libraries(bgi_tests PRIVATE df::bgi Catch2::Catch2WithMain fmt::fmt)
target_include_directories(bgi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
  ${PROJECT_SOURCE_DIR}/interpreter/src ${PROJECT_SOURCE_DIR}/bgi/src)
target_compile_definitions(bgi_tests PRIVATE
  DF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DF_BINARY_DIR="${PROJECT_BINARY_DIR}")
df_set_warnings(bgi_tests)
catch_discover_tests(bgi_tests TEST_PREFIX "bgi_tests: "
  PROPERTIES LABELS bgi ENVIRONMENT "DFBGI_HEADLESS=1")

# BGI programs in C: one defining its own circle and random links and runs; caps and the end
# of the scripted keys end a program that would run forever, with its last frame written; with
# no display and not headless a program says to set DFBGI_HEADLESS and exits with status 3.
enable_language(C)
foreach(program override_program forever_program window_program mouse_handler_program
                every_function)
  add_executable(bgi_${program} bgi/link/${program}.c)
  target_link_libraries(bgi_${program} PRIVATE df::bgi)
  set_target_properties(bgi_${program} PROPERTIES C_STANDARD 11 C_EXTENSIONS ON)
endforeach()
add_test(NAME "bgi: a program defining its own circle and random links and runs"
         COMMAND bgi_override_program)
add_test(NAME "bgi: the time cap ends an endless animation with its last frame written"
         COMMAND sh -c "rm -f bgi_time_cap.png && \"$0\" && test -s bgi_time_cap.png"
                 $<TARGET_FILE:bgi_forever_program>)
add_test(NAME "bgi: the frame cap ends an endless animation"
         COMMAND bgi_forever_program)
add_test(NAME "bgi: getch with no scripted key left ends the run with its last frame written"
         COMMAND sh -c "rm -f bgi_keys_end.png && \"$0\" key && test -s bgi_keys_end.png"
                 $<TARGET_FILE:bgi_forever_program>)
add_test(NAME "bgi: a busy loop on ismouseclick reaches the time cap on the program clock"
         COMMAND sh -c "rm -f bgi_click_cap.png && \"$0\" click && test -s bgi_click_cap.png"
                 $<TARGET_FILE:bgi_forever_program>)
add_test(NAME "bgi: without a display and not headless a program names DFBGI_HEADLESS and exits 3"
         COMMAND sh -c "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER -u DFBGI_HEADLESS \"$0\"; test $? -eq 3"
                 $<TARGET_FILE:bgi_forever_program>)
add_test(NAME "bgi: DFBGI_FRAMES writes every presented frame"
         COMMAND sh -c "rm -rf bgi_frames && mkdir bgi_frames && \"$0\" && test -s bgi_frames/frame-0004.png && test ! -e bgi_frames/frame-0005.png"
                 $<TARGET_FILE:bgi_forever_program>)
set_tests_properties(
  "bgi: a program defining its own circle and random links and runs"
  "bgi: the time cap ends an endless animation with its last frame written"
  "bgi: the frame cap ends an endless animation"
  "bgi: getch with no scripted key left ends the run with its last frame written"
  "bgi: DFBGI_FRAMES writes every presented frame"
  PROPERTIES LABELS bgi ENVIRONMENT "DFBGI_HEADLESS=1")
set_tests_properties("bgi: the time cap ends an endless animation with its last frame written"
  PROPERTIES ENVIRONMENT "DFBGI_HEADLESS=1;DFBGI_MAX_MS=2000;DFBGI_OUTPUT=bgi_time_cap.png"
             PASS_REGULAR_EXPRESSION "time cap is reached")
set_tests_properties("bgi: a busy loop on ismouseclick reaches the time cap on the program clock"
  PROPERTIES LABELS bgi TIMEOUT 60
             ENVIRONMENT "DFBGI_HEADLESS=1;DFBGI_MAX_MS=5000;DFBGI_OUTPUT=bgi_click_cap.png"
             PASS_REGULAR_EXPRESSION "time cap is reached \\(5000 ms of program clock")
set_tests_properties("bgi: the frame cap ends an endless animation"
  PROPERTIES ENVIRONMENT "DFBGI_HEADLESS=1;DFBGI_MAX_FRAMES=30"
             PASS_REGULAR_EXPRESSION "frame cap is reached")
set_tests_properties("bgi: getch with no scripted key left ends the run with its last frame written"
  PROPERTIES ENVIRONMENT "DFBGI_HEADLESS=1;DFBGI_KEYS=ab{WAIT:100}c;DFBGI_OUTPUT=bgi_keys_end.png"
             PASS_REGULAR_EXPRESSION "no scripted key is left")
set_tests_properties("bgi: DFBGI_FRAMES writes every presented frame"
  PROPERTIES ENVIRONMENT "DFBGI_HEADLESS=1;DFBGI_MAX_FRAMES=5;DFBGI_FRAMES=bgi_frames/frame-%04d.png")
add_executable(bgi_every_function_cpp bgi/link/every_function_cpp.cpp)
target_link_libraries(bgi_every_function_cpp PRIVATE df::bgi)
foreach(program every_function every_function_cpp)
  add_test(NAME "bgi: every graphics.h function links and runs (${program})"
           COMMAND bgi_${program})
  set_tests_properties("bgi: every graphics.h function links and runs (${program})" PROPERTIES
    LABELS bgi ENVIRONMENT "DFBGI_HEADLESS=1" PASS_REGULAR_EXPRESSION "every function ran")
endforeach()
add_test(NAME "bgi: registermousehandler's handler sees the scripted clicks, one a delay, from C"
         COMMAND sh -c "rm -f bgi_mouse_handler.bmp && DFBGI_MOUSE='10,20,1;30,40,2;50,60,1;70,80,1' \"$0\" && test -s bgi_mouse_handler.bmp"
                 $<TARGET_FILE:bgi_mouse_handler_program>)
set_tests_properties("bgi: registermousehandler's handler sees the scripted clicks, one a delay, from C"
  PROPERTIES LABELS bgi
  ENVIRONMENT "DFBGI_HEADLESS=1"
  PASS_REGULAR_EXPRESSION "click 1 at 10,20 after 1 loops\nclick 2 at 50,60 after 3 loops\nclick 3 at 70,80 after 4 loops\nsaved, graphresult 0")
set_tests_properties("bgi: without a display and not headless a program names DFBGI_HEADLESS and exits 3"
  PROPERTIES LABELS bgi PASS_REGULAR_EXPRESSION "DFBGI_HEADLESS=1")

# The BGI window under Xvfb (with the viewer's X11 screenshot tool): the frame a windowed run
# writes at the time cap, and the window itself, equal the headless frame of the same program.
if(TARGET x11_window_shot)
  add_test(NAME "bgi: a program in a real window under Xvfb shows and writes its headless frame"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bgi/xvfb_window_test.sh
                   $<TARGET_FILE:bgi_window_program> $<TARGET_FILE:x11_window_shot>
                   ${CMAKE_CURRENT_BINARY_DIR}/bgi_xvfb_window_test)
  set_tests_properties("bgi: a program in a real window under Xvfb shows and writes its headless frame"
                       PROPERTIES LABELS bgi SKIP_RETURN_CODE 77 TIMEOUT 120)
else()
  message(STATUS "Xlib or the viewer not built: the BGI real-window test is left out")
endif()

# The named-segment animation in docs/bgi.md is compiled, run headless, and shown as it is.
add_executable(doc_example_bgi ${PROJECT_SOURCE_DIR}/docs/examples/bgi_segments_example.c)
target_link_libraries(doc_example_bgi PRIVATE df::bgi)
add_test(NAME "docs: the BGI named-segment example runs headless"
         COMMAND sh -c "rm -f bgi_doc_example.png && \"$0\" && test -s bgi_doc_example.png"
                 $<TARGET_FILE:doc_example_bgi>)
set_tests_properties("docs: the BGI named-segment example runs headless" PROPERTIES LABELS bgi
  ENVIRONMENT "DFBGI_HEADLESS=1;DFBGI_OUTPUT=bgi_doc_example.png")
add_test(NAME "docs: bgi.md shows docs/examples/bgi_segments_example.c as it is"
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/bgi.md
                 -DPROGRAM=${PROJECT_SOURCE_DIR}/docs/examples/bgi_segments_example.c
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bgi/doc_example.cmake)
set_tests_properties("docs: bgi.md shows docs/examples/bgi_segments_example.c as it is"
  PROPERTIES LABELS bgi)
