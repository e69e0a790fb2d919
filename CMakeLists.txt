# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(Tessera VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Direct volume rendering of CT scans with a bricked CPU raycaster")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# RelWithDebInfo defaults to -O2; the raycaster wants -O3 (vectorisation of the per-ray loops).
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

option(TESSERA_BUILD_TESTS "Build the test programs" ON)
option(TESSERA_BUILD_BENCH "Build the benchmark programs" ON)
option(TESSERA_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
# Sanitizer builds (scripts/sanitize.sh): e.g. "address,undefined" or "thread". Any finding aborts.
set(TESSERA_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if(TESSERA_SANITIZE)
  add_compile_options(-fsanitize=${TESSERA_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${TESSERA_SANITIZE})
endif()
if(TESSERA_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
# VTK 9.1 (Debian 12): the mapper plugin (plugins/), its tests and VTK's own mappers as peers.
include(GNUInstallDirs)
# Installed programs find the VTK module's library (ours) beside them, wherever the tree is unpacked.
file(RELATIVE_PATH TESSERA_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${TESSERA_BIN_TO_LIB}")
option(TESSERA_WRAP_PYTHON "Wrap the VTK module for Python (Debian's python3-vtk9)" ON)
set(TESSERA_VTK_PYTHON_COMPONENTS)
if(TESSERA_WRAP_PYTHON)
  # The Python that python3-vtk9 is built for (Debian 12: /usr/bin/python3, 3.11), not one on PATH.
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the VTK wrapping")
  find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development)
  set(TESSERA_VTK_PYTHON_COMPONENTS WrappingPythonCore Python)
endif()
# The Qt application (app/gui): Qt 5.15 and VTK's Qt widget, slice views and interaction widgets.
option(TESSERA_BUILD_GUI "Build the Qt application (tessera)" ON)
set(TESSERA_VTK_GUI_COMPONENTS)
if(TESSERA_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Concurrent Test)
  set(TESSERA_VTK_GUI_COMPONENTS GUISupportQt InteractionWidgets InteractionImage ImagingCore RenderingImage
      RenderingAnnotation RenderingFreeType RenderingUI FiltersGeneral)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath FiltersSources IOImage
  RenderingCore RenderingVolume RenderingOpenGL2 RenderingVolumeOpenGL2 InteractionStyle
  ${TESSERA_VTK_GUI_COMPONENTS} ${TESSERA_VTK_PYTHON_COMPONENTS})

# Before any add_subdirectory: enable_testing() is directory-scoped.
if(TESSERA_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
# tests/ always provides the reference renderer (tessera-render --renderer reference uses it).
add_subdirectory(tests)
# The .deb, the desktop entry, icons, MIME type and AppStream data (packaging/README.md).
add_subdirectory(packaging)
