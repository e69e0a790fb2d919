# SPDX-License-Identifier: MIT
# tessera-vtk-bench: the same scenes through Tessera's mapper, vtkFixedPointVolumeRayCastMapper and
# vtkGPUVolumeRayCastMapper in real render windows (one child process per scene x preset x projection x
# mapper). It renders with the window support of the plugin tests (tests/plugins/support/VtkScene), which
# exists only with TESSERA_BUILD_TESTS; it shares tessera-bench's scenes (the 512x512x432 resampling),
# machine information and CSV / markdown writers by compiling those sources again (tessera-bench itself
# is left as it is).
if(NOT TARGET tessera_vtk_test_support)
  return()
endif()

add_executable(tessera-vtk-bench
  VtkBenchMain.cpp
  VtkBenchConfig.cpp
  VtkBenchOptions.cpp
  VtkBenchScenes.cpp
  VtkBenchMappers.cpp
  VtkBenchProcess.cpp
  VtkBenchImage.cpp
  VtkBenchTables.cpp
  VtkBenchJob.cpp
  VtkBenchResults.cpp
  VtkBenchReport.cpp
  VtkBenchDriver.cpp
  ${PROJECT_SOURCE_DIR}/tests/bench/BenchScenes.cpp
  ${PROJECT_SOURCE_DIR}/tests/bench/BenchMachine.cpp
  ${PROJECT_SOURCE_DIR}/tests/bench/BenchReport.cpp
  ${PROJECT_SOURCE_DIR}/tests/bench/BenchRoofline.cpp
  ${PROJECT_SOURCE_DIR}/tests/bench/BenchSharedData.cpp
  ${PROJECT_SOURCE_DIR}/tests/bench/BenchSsim.cpp)
# BenchMachine.cpp reads the commit from the header tessera-bench-build-info generates.
get_filename_component(TESSERA_BENCH_GENERATED_DIR ${TESSERA_BENCH_BUILD_INFO} DIRECTORY)
target_include_directories(tessera-vtk-bench PRIVATE ${PROJECT_SOURCE_DIR} ${TESSERA_BENCH_GENERATED_DIR})
target_include_directories(tessera-vtk-bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(tessera-vtk-bench tessera-bench-build-info)
# The chest series and the scivis volumes come through the application's loaders (GDCM, VTK's NIfTI
# reader); SSIM through OpenCV (tests/bench/BenchSsim.h; find_package in ../CMakeLists.txt).
target_link_libraries(tessera-vtk-bench PRIVATE tessera_vtk_test_support tessera_loaders opencv_core opencv_imgproc
                      Tessera::RenderingTessera
                      VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS tessera-vtk-bench
                    MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
target_compile_definitions(tessera-vtk-bench PRIVATE
  TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  TESSERA_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
# Tests run it on a private Xvfb display; the children it starts inherit the display.
set_target_properties(tessera-vtk-bench PROPERTIES
  CROSSCOMPILING_EMULATOR ${PROJECT_SOURCE_DIR}/tests/plugins/with-xvfb.sh)

# Smoke test: the quick mode must run through and write well-formed CSV (--check-output exits 3 when a
# file is malformed, 4 when a job failed). Never asserts speed.
add_test(NAME VtkBench_quickSmoke
         COMMAND tessera-vtk-bench --quick --out ${CMAKE_BINARY_DIR}/vtk-bench-smoke --check-output)
set_tests_properties(VtkBench_quickSmoke PROPERTIES TIMEOUT 300 LABELS bench FIXTURES_SETUP bench_vtk_smoke)

# The suite's plots and results page (scripts/bench.sh --report-only) over the two smoke outputs.
add_test(NAME Bench_reportSmoke
         COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/report-smoke.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Bench_reportSmoke PROPERTIES TIMEOUT 120 LABELS bench
                     FIXTURES_REQUIRED "bench_engine_smoke;bench_vtk_smoke")
