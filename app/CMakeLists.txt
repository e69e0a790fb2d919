# SPDX-License-Identifier: MIT
# The programs. For now the headless renderer; the Qt GUI arrives with its own issue.
# image/ first: tessera_image (the frame writers) is used by the programs.
# Imported targets are directory-scoped: OpenImageIO is found here so that the app tests below see it.
find_package(OpenImageIO CONFIG REQUIRED)
add_subdirectory(io)
add_subdirectory(image)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

if(TESSERA_BUILD_TESTS)
  # The app layer's unit tests (tests/app mirrors app/). Registered here because tests/CMakeLists.txt
  # builds the core layer's binary only.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE TESSERA_APP_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/*Test.cpp)
  add_executable(tessera_app_tests ${TESSERA_APP_TEST_SOURCES})
  target_include_directories(tessera_app_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(tessera_app_tests PRIVATE tessera_image tessera_loaders OpenImageIO::OpenImageIO ZLIB::ZLIB
                        VTK::IOImage VTK::CommonDataModel
                        GTest::gtest_main)
  target_compile_definitions(tessera_app_tests PRIVATE TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(tessera_app_tests DISCOVERY_TIMEOUT 120)
endif()
