# SPDX-License-Identifier: MIT
# tessera_image: writing rendered frames to PNG / 16-bit TIFF / EXR (OpenImageIO) and PFM (our own writer and
# reader), and burning text into them (a built-in bitmap font).
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
endif()
add_library(tessera_image STATIC ImageWriter.cpp ImageWriter.h BitmapFont.cpp BitmapFont.h TextOverlay.cpp
            TextOverlay.h)
target_link_libraries(tessera_image PUBLIC tessera_core PRIVATE OpenImageIO::OpenImageIO)
