# SPDX-License-Identifier: MIT
# tessera-bench: the engine's frame-level benchmark (docs/benchmarks.md). A plain harness (std::chrono,
# medians over many views), not Google Benchmark: one measurement is a whole frame of a whole scene.
# It shares the test presets (tests/support/TestScenes) and links the reference renderer for the
# accuracy column.
# The commit the benchmark was built from, refreshed at every build (the summary also reads HEAD at run
# time: the two differ when the tree moved on after the build).
set(TESSERA_BENCH_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/BenchBuildInfo.h)
add_custom_target(tessera-bench-build-info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${TESSERA_BENCH_BUILD_INFO}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/BenchBuildInfo.cmake
  BYPRODUCTS ${TESSERA_BENCH_BUILD_INFO}
  COMMENT "Recording the git commit of tessera-bench"
  VERBATIM)

add_executable(tessera-bench
  BenchMain.cpp
  BenchExperiments.cpp
  BenchMachine.cpp
  BenchScenes.cpp
  BenchReport.cpp
  BenchRoofline.cpp
  BenchSharedData.cpp
  BenchSsim.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/TestScenes.cpp)
target_include_directories(tessera-bench PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(tessera-bench tessera-bench-build-info)
# The chest series comes through the application's DICOM loader (app/io, GDCM): core stays free of it.
# SSIM of the accuracy table through OpenCV (BenchSsim.h), as in tessera-vtk-bench.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_include_directories(tessera-bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tessera-bench PRIVATE tessera_core tessera_reference tessera_loaders opencv_core
                      opencv_imgproc)
target_compile_definitions(tessera-bench PRIVATE
  TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TESSERA_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data-cache"
  TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  TESSERA_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  TESSERA_VERSION="${PROJECT_VERSION}")
# Packaged with the programs (packaging/); installed, it finds the sample data through --data.
install(TARGETS tessera-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TESSERA_BUILD_TESTS)
  # Smoke test: the quick mode at a tiny size must run through and write well-formed CSV (the bench
  # re-reads its own files with --check-output and exits 3 if one is malformed). Never asserts speed.
  add_test(NAME Bench_quickSmoke
           COMMAND tessera-bench --quick --views 2 --size 64 --first-frame-repeats 1
                   --out ${CMAKE_BINARY_DIR}/bench-smoke --check-output)
  set_tests_properties(Bench_quickSmoke PROPERTIES TIMEOUT 600 LABELS bench FIXTURES_SETUP bench_engine_smoke)
endif()

# tessera-vtk-bench: the VTK mappers side by side (vtk/CMakeLists.txt).
add_subdirectory(vtk)
