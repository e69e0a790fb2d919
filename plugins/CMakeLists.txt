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

# Python: the module wrapped for Debian's python3-vtk9 (import tessera_vtk after vtkmodules).
# (TESSERA_WRAP_PYTHON and the Python / VTK packages it needs are in the top-level CMakeLists.txt.)
if(TESSERA_WRAP_PYTHON)
  set(TESSERA_PYTHON_DIR lib/python3/dist-packages)
  vtk_module_wrap_python(
    MODULES ${TESSERA_VTK_MODULES}
    TARGET Tessera::PythonModules
    PYTHON_PACKAGE tessera_vtk
    MODULE_DESTINATION ${TESSERA_PYTHON_DIR}
    INSTALL_EXPORT TesseraVTKPython
    CMAKE_DESTINATION lib/cmake/TesseraVTK
    BUILD_STATIC OFF
    DEPENDS VTK::RenderingVolume)
  # Installed, the extension finds libtesseraVTK in the library folder above it (an unpacked package too).
  file(RELATIVE_PATH _python_to_lib /${TESSERA_PYTHON_DIR}/tessera_vtk /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(tesseraVTKPython PROPERTIES INSTALL_RPATH "$ORIGIN/${_python_to_lib}")
  # The package's __init__.py: import VTK first (its modules are the wrapped base classes).
  file(WRITE ${CMAKE_BINARY_DIR}/${TESSERA_PYTHON_DIR}/tessera_vtk/__init__.py
       "import vtkmodules.vtkRenderingVolume  # base classes first\nfrom .tesseraVTK import *\n")
  install(FILES ${CMAKE_BINARY_DIR}/${TESSERA_PYTHON_DIR}/tessera_vtk/__init__.py
          DESTINATION ${TESSERA_PYTHON_DIR}/tessera_vtk)
endif()
