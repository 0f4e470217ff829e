# Installs the build into a scratch prefix, then configures, builds and runs a consumer project
# with find_package(displayfile), and checks the pkg-config file. Run by ctest with
# -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=….
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/packaging/consumer
                        -B ${WORK_DIR}/consumer -G Ninja -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                        # a sanitized build's libraries need the same flags in the consumer
                        "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
                        "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}"
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "find_package(displayfile) from a consumer project failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/consumer/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer failed: ${rc}")
endif()
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} ${WORK_DIR}/prefix/lib/pkgconfig)
  execute_process(COMMAND ${PKG_CONFIG} --libs --cflags displayfile RESULT_VARIABLE rc
                  OUTPUT_VARIABLE flags)
  if(rc OR NOT flags MATCHES "-ldisplayfile")
    message(FATAL_ERROR "pkg-config displayfile failed: ${rc} ${flags}")
  endif()
endif()
# The viewer component, when the build has the viewer: a consumer animation run headless.
if(EXISTS ${WORK_DIR}/prefix/lib/cmake/displayfile/displayfileViewerTargets.cmake)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/packaging/viewer_consumer
                          -B ${WORK_DIR}/viewer_consumer -G Ninja
                          -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                          "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
                          "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}"
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "find_package(displayfile COMPONENTS viewer) failed: ${rc}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/viewer_consumer RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "building the viewer consumer failed: ${rc}")
  endif()
  execute_process(COMMAND ${WORK_DIR}/viewer_consumer/viewer_consumer --headless --frames 3
                          -o ${WORK_DIR}/frames RESULT_VARIABLE rc)
  if(rc OR NOT EXISTS ${WORK_DIR}/frames/frame_0002.png)
    message(FATAL_ERROR "the viewer consumer did not write its frames: ${rc}")
  endif()
else()
  message(STATUS "no viewer in this build: the viewer component is not checked")
endif()
