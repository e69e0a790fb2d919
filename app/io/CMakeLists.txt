# SPDX-License-Identifier: MIT
# tessera_loaders: volume loaders that need libraries core/ may not link (zlib, VTK's NIfTI reader,
# OpenImageIO). They hand over core volumes. DICOM is read by GDCM in a worker process of its own
# (tessera-dicom-worker; Dicom.h says why): tessera_dicom_decoder holds the GDCM side and is linked into
# that program only; tessera_loaders starts it and reads its answer (DicomWorker.cpp). What both sides
# share - the messages and the series helpers - is tessera_dicom_common.
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(tessera_dicom_common STATIC Dicom.h DicomSeries.cpp DicomWire.h DicomWire.cpp)
target_include_directories(tessera_dicom_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_dicom_common PUBLIC tessera_core PRIVATE nlohmann_json::nlohmann_json)

add_library(tessera_dicom_decoder STATIC DicomDecoder.h DicomPrecheck.h DicomPrecheck.cpp DicomTags.h DicomTags.cpp
            DicomScanner.cpp DicomStack.h DicomStack.cpp DicomReader.cpp Jpeg2000Header.h Jpeg2000Header.cpp)
target_include_directories(tessera_dicom_decoder PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(tessera_dicom_decoder PUBLIC tessera_dicom_common PRIVATE gdcmMSFF)

add_executable(tessera-dicom-worker DicomWorkerMain.cpp)
target_link_libraries(tessera-dicom-worker PRIVATE tessera_dicom_decoder)
include(GNUInstallDirs)
install(TARGETS tessera-dicom-worker RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/tessera)

add_library(tessera_loaders STATIC Inflate.cpp Inflate.h NrrdGzipReader.cpp NiftiReader.cpp MetaImageReader.cpp RawReader.cpp ImageStackReader.cpp VolumeLoader.cpp
            DicomLoad.cpp DicomWorker.cpp VolumeLoader.h)
target_include_directories(tessera_loaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_loaders PUBLIC tessera_core tessera_dicom_common PRIVATE ZLIB::ZLIB Tessera::RenderingTessera VTK::IOImage
                      OpenImageIO::OpenImageIO)
# Found beside the program, in ../libexec/tessera when installed, else here in the build tree.
target_compile_definitions(tessera_loaders PRIVATE TESSERA_DICOM_WORKER_BUILD_PATH="$<TARGET_FILE:tessera-dicom-worker>")
add_dependencies(tessera_loaders tessera-dicom-worker)
