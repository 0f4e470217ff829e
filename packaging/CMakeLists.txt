# Install rules for the CMake package (find_package(displayfile)) and the pkg-config file.
include(CMakePackageConfigHelpers)
set(DF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/displayfile)

install(EXPORT displayfileTargets NAMESPACE df:: DESTINATION ${DF_CMAKE_DIR})
if(TARGET dfviewer)
  install(EXPORT displayfileViewerTargets NAMESPACE df:: DESTINATION ${DF_CMAKE_DIR})
endif()
configure_package_config_file(displayfileConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/displayfileConfig.cmake INSTALL_DESTINATION ${DF_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/displayfileConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/displayfileConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/displayfileConfigVersion.cmake
        DESTINATION ${DF_CMAKE_DIR})

configure_file(displayfile.pc.in ${CMAKE_CURRENT_BINARY_DIR}/displayfile.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/displayfile.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
