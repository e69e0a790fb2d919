# SPDX-License-Identifier: MIT
# tessera_export: the viewer's image export (screenshots, report figures, orbits): offscreen full-quality
# rendering in tiles, annotation, embedded scene metadata, atomic writes. Deliberately without Qt or VTK:
# core, app/image and OpenImageIO only, so the GUI, the command line and the tests share it.
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
endif()
add_library(tessera_export STATIC
            Annotation.cpp Annotation.h
            EmbeddedMetadata.cpp EmbeddedMetadata.h
            ExportRender.cpp ExportRender.h
            ImageExport.cpp ImageExport.h
            Orbit.cpp Orbit.h
            Privacy.cpp Privacy.h
            SceneRestore.cpp SceneRestore.h
            StagedFiles.cpp StagedFiles.h)
target_link_libraries(tessera_export PUBLIC tessera_core tessera_image PRIVATE OpenImageIO::OpenImageIO)
target_compile_definitions(tessera_export PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
