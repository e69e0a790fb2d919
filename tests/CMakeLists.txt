# SPDX-License-Identifier: MIT
# Tests mirror the sources: tests/core/<folder>/<Class>Test.cpp tests core/<folder>/<Class>.cpp.
# tests/reference holds the plain reference renderer and the image metrics (ground truth for accuracy).
file(GLOB_RECURSE TESSERA_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(tessera_reference STATIC ${TESSERA_REFERENCE_SOURCES})
target_link_libraries(tessera_reference PUBLIC tessera_core)

if(TESSERA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE TESSERA_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
  add_executable(tessera_core_tests ${TESSERA_CORE_TEST_SOURCES})
  target_link_libraries(tessera_core_tests PRIVATE tessera_reference GTest::gtest_main)
  target_compile_definitions(tessera_core_tests PRIVATE
    TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    TESSERA_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data-cache")
  gtest_discover_tests(tessera_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

if(TESSERA_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
