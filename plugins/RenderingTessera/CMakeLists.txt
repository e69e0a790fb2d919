# SPDX-License-Identifier: MIT
# The VTK module Tessera::RenderingTessera (library tesseraVTK): the mapper and the mapper selector.
# The engine comes from core/ as a static library linked into the module (build tree only: installed
# consumers get it inside libtesseraVTK).
vtk_module_add_module(Tessera::RenderingTessera
  CLASSES
    vtkTesseraVolumeMapper
    vtkTesseraVolumeMapperSelector
  SOURCES
    TesseraEngineToVtk.cxx
    TesseraImageDisplay.cxx
    TesseraVtkToEngine.cxx
  # TesseraVtkBridge.h: the bridge both ways for Tessera's own code (app/); not installed (it speaks
  # core/'s types).
  PRIVATE_HEADERS
    TesseraImageDisplay.h
    TesseraVtkBridge.h)
vtk_module_link(Tessera::RenderingTessera PRIVATE $<BUILD_INTERFACE:tessera_core>)
vtk_module_include(Tessera::RenderingTessera PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
