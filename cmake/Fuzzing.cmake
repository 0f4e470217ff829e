# libFuzzer builds (the fuzz preset): clang only. The libraries get coverage instrumentation
# (fuzzer-no-link) and ASan+UBSan; the fuzz targets in fuzz/ link libFuzzer's main.
option(DF_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(DF_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DF_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset, "
                        "which sets CMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
