# One place for the warning list (Blend2D's habit): every project target calls df_set_warnings.
option(DF_WERROR "Treat warnings as errors" OFF)

function(df_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic
    -Wshadow                 # a local hiding a member is a classic raster-loop bug
    -Wnon-virtual-dtor
    -Wold-style-cast         # casts should be visible and named
    -Wcast-align
    -Woverloaded-virtual
    -Wnull-dereference
    -Wdouble-promotion       # float→double promotions hide precision choices
    -Wformat=2
    -Wimplicit-fallthrough
    -Wmissing-declarations   # file-local helpers belong in an anonymous namespace
    -Wundef
  )
  # -Wconversion is left off: the rasterizers convert double→int deliberately after clipping,
  # and each such place is an explicit static_cast; the warning would flag every int arithmetic.
  # Floating point as written: the paths that must agree to the last bit (the bounds walk and
  # the drawing walk, line art's SSE2 mapping and Transform2D::apply's products and sums) would
  # be fused into FMAs in some places and not in others by g++'s default -ffp-contract=fast
  # (clang's "on" within an expression) on a build for a CPU with FMA: with -march=native on
  # this machine 5 test cases of interpreter_tests failed without it, the golden lines among them.
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  if(DF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
