# SPDX-License-Identifier: MIT
# tessera_loaders: volume loaders that need libraries core/ may not link (zlib now; VTK readers and a
# DICOM toolkit with issue 4). They hand over core volumes.
find_package(ZLIB REQUIRED)
add_library(tessera_loaders STATIC Inflate.cpp Inflate.h NrrdGzipReader.cpp NiftiReader.cpp MetaImageReader.cpp RawReader.cpp ImageStackReader.cpp VolumeLoader.cpp
            VolumeLoader.h)
target_include_directories(tessera_loaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_loaders PUBLIC tessera_core PRIVATE ZLIB::ZLIB Tessera::RenderingTessera VTK::IOImage
                      OpenImageIO::OpenImageIO)
