# SPDX-License-Identifier: MIT
# The programs. For now the headless renderer; the Qt GUI arrives with its own issue.
# image/ first: tessera_image (the frame writers) is used by the programs.
# Imported targets are directory-scoped: OpenImageIO is found here so that the app tests below see it.
find_package(OpenImageIO CONFIG REQUIRED)
# DICOM: GDCM (Debian's libgdcm-dev); why GDCM and not DCMTK or vtk-dicom is said in io/Dicom.h.
find_package(GDCM REQUIRED CONFIG)
add_subdirectory(io)
add_subdirectory(image)
add_subdirectory(export)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(TESSERA_BUILD_GUI)
  add_subdirectory(gui)
endif()

if(TESSERA_BUILD_TESTS)
  # The app layer's unit tests (tests/app mirrors app/). Registered here because tests/CMakeLists.txt
  # builds the core layer's binary only.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE TESSERA_APP_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/*Test.cpp)
  # The GUI's tests are Qt Test programs of their own (app/gui/CMakeLists.txt).
  list(FILTER TESSERA_APP_TEST_SOURCES EXCLUDE REGEX "/tests/app/gui/")
  file(GLOB_RECURSE TESSERA_APP_TEST_SUPPORT CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/*/support/*.cpp)
  add_executable(tessera_app_tests ${TESSERA_APP_TEST_SOURCES} ${TESSERA_APP_TEST_SUPPORT})
  # An independent reading of the shared DICOM files (pydicom), made at build time for DicomReaderTest.
  set(TESSERA_DICOM_REFERENCE ${CMAKE_BINARY_DIR}/test-data/dicom-reference.json)
  add_custom_command(OUTPUT ${TESSERA_DICOM_REFERENCE}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/test-data
                     COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/app/io/dicom-reference.py
                             ${PROJECT_SOURCE_DIR}/../shared/data ${TESSERA_DICOM_REFERENCE}
                     DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/io/dicom-reference.py
                     COMMENT "Reading the shared DICOM test data with pydicom (the tests' independent reference)")
  add_custom_target(tessera_dicom_reference ALL DEPENDS ${TESSERA_DICOM_REFERENCE})
  add_dependencies(tessera_app_tests tessera_dicom_reference)
  # Damaged and unusual DICOM files (issue 16's classes), written with pydicom from the shared files.
  set(TESSERA_DICOM_FIXTURES ${CMAKE_BINARY_DIR}/test-data/dicom-fixtures)
  add_custom_command(OUTPUT ${TESSERA_DICOM_FIXTURES}/stamp
                     COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/app/io/dicom-fixtures.py
                             ${PROJECT_SOURCE_DIR}/../shared/data ${TESSERA_DICOM_FIXTURES}
                     COMMAND ${CMAKE_COMMAND} -E touch ${TESSERA_DICOM_FIXTURES}/stamp
                     DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/io/dicom-fixtures.py
                     COMMENT "Writing the damaged DICOM fixtures (pydicom)")
  add_custom_target(tessera_dicom_fixtures ALL DEPENDS ${TESSERA_DICOM_FIXTURES}/stamp)
  add_dependencies(tessera_app_tests tessera_dicom_fixtures)
  target_include_directories(tessera_app_tests PRIVATE ${PROJECT_SOURCE_DIR} ${GDCM_INCLUDE_DIRS})
  target_link_libraries(tessera_app_tests PRIVATE tessera_render_arguments tessera_image tessera_export tessera_loaders tessera_dicom_decoder OpenImageIO::OpenImageIO ZLIB::ZLIB
                        VTK::IOImage VTK::CommonDataModel gdcmMSFF
                        GTest::gtest_main)
  target_compile_definitions(tessera_app_tests PRIVATE TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                             TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TESSERA_DICOM_REFERENCE="${TESSERA_DICOM_REFERENCE}"
                             TESSERA_DICOM_FIXTURES="${TESSERA_DICOM_FIXTURES}"
                             TESSERA_DICOM_WORKER="$<TARGET_FILE:tessera-dicom-worker>")
  gtest_discover_tests(tessera_app_tests DISCOVERY_TIMEOUT 120)
endif()
