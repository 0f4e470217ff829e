# AddressSanitizer + UndefinedBehaviorSanitizer for the asan preset, applied to every target.
option(DF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ThreadSanitizer for the tsan preset: the Renderer's worker threads (it cannot be combined
# with ASan).
option(DF_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
if(DF_SANITIZE_THREAD)
  if(DF_SANITIZE)
    message(FATAL_ERROR "DF_SANITIZE_THREAD cannot be combined with DF_SANITIZE")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
