# SPDX-License-Identifier: MIT
# Tests mirror the sources: tests/core/<folder>/<Class>Test.cpp tests core/<folder>/<Class>.cpp and
# tests/reference/<Class>Test.cpp tests tests/reference/<Class>.cpp.
# tests/reference holds the plain reference renderer and the image metrics: the ground truth for accuracy,
# also linked by tessera-render (--renderer reference) and the benchmarks.
file(GLOB TESSERA_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
list(FILTER TESSERA_REFERENCE_SOURCES EXCLUDE REGEX "Test\\.cpp$")
add_library(tessera_reference STATIC ${TESSERA_REFERENCE_SOURCES})
target_link_libraries(tessera_reference PUBLIC tessera_core)

if(TESSERA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE TESSERA_CORE_TEST_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/core/*Test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*Test.cpp)
  file(GLOB TESSERA_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
  add_executable(tessera_core_tests ${TESSERA_CORE_TEST_SOURCES} ${TESSERA_TEST_SUPPORT})
  target_include_directories(tessera_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(tessera_core_tests PRIVATE tessera_reference GTest::gtest_main)
  target_compile_definitions(tessera_core_tests PRIVATE
    TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    TESSERA_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data-cache")
  gtest_discover_tests(tessera_core_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
  add_subdirectory(plugins)
endif()

if(TESSERA_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
