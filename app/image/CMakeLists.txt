# SPDX-License-Identifier: MIT
# tessera_image: writing rendered frames to PNG / EXR (OpenImageIO) and PFM (our own writer and reader).
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
endif()
add_library(tessera_image STATIC ImageWriter.cpp ImageWriter.h)
target_link_libraries(tessera_image PUBLIC tessera_core PRIVATE OpenImageIO::OpenImageIO)
