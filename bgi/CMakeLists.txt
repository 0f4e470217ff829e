# bgi: Borland's graphics.h (and the WinBGIm / libgraph extensions) on the display file, the
# interpreter and an SDL2 window. A static library whose public entry points are all weak
# symbols, so that a program defining its own circle, line or random still links.
find_package(SDL2 REQUIRED)

file(GLOB DF_BGI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bgi STATIC ${DF_BGI_SOURCES})
add_library(df::bgi ALIAS bgi)
target_include_directories(bgi
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/include/dos
  # The text extent comes from the interpreter's 8x8 font (an internal header).
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/interpreter/src)
target_compile_features(bgi PUBLIC cxx_std_20)
target_link_libraries(bgi PUBLIC df::interpreter PRIVATE SDL2::SDL2)
set_target_properties(bgi PROPERTIES POSITION_INDEPENDENT_CODE ON)
df_set_warnings(bgi)

# bgi-driver: the DOS shims' sources (src/dos) in this library, and the dfbgi driver (tools/).
include(src/dos/shims.cmake)
