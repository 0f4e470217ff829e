# AddressSanitizer + UndefinedBehaviorSanitizer for the asan preset, applied to every target.
option(DF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
