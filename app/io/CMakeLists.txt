# SPDX-License-Identifier: MIT
# tessera_loaders: volume loaders that need libraries core/ may not link (zlib now; VTK readers and a
# DICOM toolkit: GDCM, found in app/CMakeLists.txt). They hand over core volumes.
find_package(ZLIB REQUIRED)
add_library(tessera_loaders STATIC Inflate.cpp Inflate.h NrrdGzipReader.cpp NiftiReader.cpp MetaImageReader.cpp RawReader.cpp ImageStackReader.cpp VolumeLoader.cpp
            Dicom.h DicomPrecheck.h DicomPrecheck.cpp DicomTags.h DicomTags.cpp DicomScanner.cpp DicomStack.h DicomStack.cpp DicomReader.cpp
            VolumeLoader.h)
target_include_directories(tessera_loaders PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(tessera_loaders PUBLIC tessera_core PRIVATE ZLIB::ZLIB Tessera::RenderingTessera VTK::IOImage
                      OpenImageIO::OpenImageIO gdcmMSFF)
