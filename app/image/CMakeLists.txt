# SPDX-License-Identifier: MIT
# tessera_image: writing rendered frames to PNG / EXR (OpenImageIO) and PFM (our own writer and reader).
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
endif()
add_library(tessera_image STATIC ImageWriter.cpp ImageWriter.h)
target_link_libraries(tessera_image PUBLIC tessera_core PRIVATE OpenImageIO::OpenImageIO)

if(TESSERA_BUILD_TESTS)
  # The app layer's unit tests (tests/app mirrors app/). Registered here because tests/CMakeLists.txt
  # builds the core layer's binary only.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE TESSERA_APP_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/*Test.cpp)
  add_executable(tessera_app_tests ${TESSERA_APP_TEST_SOURCES})
  target_include_directories(tessera_app_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(tessera_app_tests PRIVATE tessera_image OpenImageIO::OpenImageIO GTest::gtest_main)
  gtest_discover_tests(tessera_app_tests DISCOVERY_TIMEOUT 120)
endif()
