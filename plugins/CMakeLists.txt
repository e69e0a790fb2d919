# SPDX-License-Identifier: MIT
# VTK modules, scanned and built with VTK's own module system (vtk_module_scan / vtk_module_build)
# against the system VTK (Debian 12: VTK 9.1).
# find_package(VTK ...) is in the top-level CMakeLists.txt (imported targets are directory-scoped).
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/RenderingTessera/vtk.module
  REQUEST_MODULES Tessera::RenderingTessera
  PROVIDES_MODULES TESSERA_VTK_MODULES
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${TESSERA_VTK_MODULES}
  INSTALL_EXPORT TesseraVTK
  PACKAGE TesseraVTK
  VERSION ${PROJECT_VERSION}
  HEADERS_DESTINATION include/tessera
  CMAKE_DESTINATION lib/cmake/TesseraVTK
  LICENSE_DESTINATION share/doc/tessera)

# A package configuration so that other projects can find_package(TesseraVTK) (plugins/README.md).
include(CMakePackageConfigHelpers)
configure_file(TesseraVTKConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/TesseraVTKConfig.cmake @ONLY)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TesseraVTKConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TesseraVTKConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/TesseraVTKConfigVersion.cmake
        DESTINATION lib/cmake/TesseraVTK)
