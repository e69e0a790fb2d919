# SPDX-License-Identifier: MIT
# tessera: the Qt application. tessera_gui holds every window and widget (so that the GUI tests link
# them); main.cpp only starts it. AUTOMOC for the QObject classes.
set(CMAKE_AUTOMOC ON)
file(GLOB TESSERA_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER TESSERA_GUI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(tessera_gui STATIC ${TESSERA_GUI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/tessera.qrc)
set_target_properties(tessera_gui PROPERTIES AUTORCC ON)
target_include_directories(tessera_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_gui PUBLIC tessera_core tessera_loaders tessera_image tessera_export Tessera::RenderingTessera
                      Qt5::Widgets Qt5::OpenGL Qt5::Concurrent
                      VTK::GUISupportQt VTK::InteractionWidgets VTK::InteractionImage VTK::InteractionStyle
                      VTK::ImagingCore VTK::RenderingImage VTK::RenderingAnnotation VTK::RenderingVolumeOpenGL2
                      VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingUI VTK::FiltersGeneral
                      VTK::FiltersSources OpenImageIO::OpenImageIO)
target_compile_definitions(tessera_gui PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/presets DESTINATION ${CMAKE_INSTALL_DATADIR}/tessera)
vtk_module_autoinit(TARGETS tessera_gui MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
                    VTK::RenderingFreeType VTK::RenderingUI)

add_executable(tessera main.cpp)
target_link_libraries(tessera PRIVATE tessera_gui)
target_compile_definitions(tessera PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
install(TARGETS tessera RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TESSERA_BUILD_TESTS)
  # One Qt Test program per tests/app/gui/*Test.cpp, each on its own private Xvfb display.
  file(GLOB TESSERA_GUI_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/app/gui/*Test.cpp)
  foreach(src ${TESSERA_GUI_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(gui_${name} ${src})
    target_link_libraries(gui_${name} PRIVATE tessera_gui Qt5::Test)
    target_compile_definitions(gui_${name} PRIVATE TESSERA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                               TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               TESSERA_DICOM_FIXTURES="${CMAKE_BINARY_DIR}/test-data/dicom-fixtures"
                               TESSERA_GUI_BINARY="$<TARGET_FILE:tessera>")
    add_dependencies(gui_${name} tessera_dicom_fixtures tessera)  # app/CMakeLists.txt; the program itself
    add_test(NAME Gui.${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/plugins/with-xvfb.sh $<TARGET_FILE:gui_${name}>)
    set_tests_properties(Gui.${name} PROPERTIES LABELS gui TIMEOUT 300
                         ENVIRONMENT "QT_QPA_PLATFORM=xcb;TESSERA_TEST_IMAGES=${CMAKE_BINARY_DIR}/gui-test-images")
  endforeach()
endif()
