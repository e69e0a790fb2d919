# SPDX-License-Identifier: MIT
# An outside VTK program using the installed plugin: what plugins/README.md describes. Built and run by
# the CTest test Plugin_externalConsumer against a fresh install of this project.
cmake_minimum_required(VERSION 3.20)
project(TesseraConsumer LANGUAGES C CXX)
find_package(TesseraVTK REQUIRED)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingVolumeOpenGL2 InteractionStyle ImagingCore)
add_executable(consumer main.cxx)
target_link_libraries(consumer PRIVATE Tessera::RenderingTessera VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
                      VTK::InteractionStyle
                      VTK::ImagingCore)
vtk_module_autoinit(TARGETS consumer MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
