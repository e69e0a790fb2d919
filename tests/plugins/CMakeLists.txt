# SPDX-License-Identifier: MIT
# Tests of the VTK module (tests/plugins/<Class>Test.cpp tests plugins/RenderingTessera/<Class>.cxx):
# real render windows on a private Xvfb display (with-xvfb.sh, also used for test discovery).
add_library(tessera_vtk_test_support STATIC support/VtkScene.cpp ${PROJECT_SOURCE_DIR}/tests/support/TestScenes.cpp)
target_include_directories(tessera_vtk_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_vtk_test_support PUBLIC tessera_reference Tessera::RenderingTessera VTK::RenderingCore VTK::RenderingVolume
                      VTK::CommonDataModel)
target_compile_definitions(tessera_vtk_test_support PUBLIC TESSERA_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data-cache")

file(GLOB TESSERA_PLUGIN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(tessera_plugin_tests ${TESSERA_PLUGIN_TEST_SOURCES})
target_link_libraries(tessera_plugin_tests PRIVATE tessera_vtk_test_support Tessera::RenderingTessera
                      VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::FiltersSources
                      VTK::RenderingCore GTest::gtest_main)
vtk_module_autoinit(TARGETS tessera_plugin_tests
                    MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
set_target_properties(tessera_plugin_tests PROPERTIES CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/with-xvfb.sh)
gtest_discover_tests(tessera_plugin_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 LABELS plugin)

# Another VTK program finds the installed module with find_package(TesseraVTK) and renders with it.
add_test(NAME Plugin_externalConsumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/external-consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/ExternalConsumer.cmake)
set_tests_properties(Plugin_externalConsumer PROPERTIES TIMEOUT 600 LABELS plugin)

# The wrapped module from Debian's python3-vtk9.
if(TESSERA_WRAP_PYTHON)
  add_test(NAME Plugin_python
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with-xvfb.sh ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/python_mapper_test.py)
  set_tests_properties(Plugin_python PROPERTIES LABELS plugin TIMEOUT 300 ENVIRONMENT
                       "PYTHONPATH=${CMAKE_BINARY_DIR}/lib/python3/dist-packages;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib")
endif()
