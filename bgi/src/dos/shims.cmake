# The DOS shims (conio.h, dos.h, bios.h ... in include/dos) are part of the bgi library, and the
# dfbgi driver is built with it. Included from bgi/CMakeLists.txt (bgi-driver's one line there).
file(GLOB DF_BGI_DOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
target_sources(bgi PRIVATE ${DF_BGI_DOS_SOURCES})

add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/../../tools ${CMAKE_CURRENT_BINARY_DIR}/tools)
