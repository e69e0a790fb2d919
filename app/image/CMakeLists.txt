# SPDX-License-Identifier: MIT
# tessera_image: writing rendered frames to PNG / 16-bit TIFF / EXR (OpenImageIO) and PFM (our own writer and
# reader), and burning text into them (a TrueType face rasterised by FreeType; OpenImageIO's own render_text
# loses the lead byte of UTF-8 characters in 2.4, so accented names came out wrong).
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
endif()
add_library(tessera_image STATIC ImageWriter.cpp ImageWriter.h TextOverlay.cpp TextOverlay.h)
find_package(Freetype REQUIRED)
target_link_libraries(tessera_image PUBLIC tessera_core PRIVATE OpenImageIO::OpenImageIO Freetype::Freetype)
