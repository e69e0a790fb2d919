# SPDX-License-Identifier: MIT
# tessera-render: the headless renderer (scene file in, PNG / EXR / PFM out).
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
endif()
# The command line (one table of options), a library of its own for the unit tests (tests/app/cli).
add_library(tessera_render_arguments STATIC RenderArguments.cpp RenderArguments.h)
target_link_libraries(tessera_render_arguments PUBLIC tessera_core tessera_image)
add_executable(tessera-render RenderMain.cpp)
target_link_libraries(tessera-render PRIVATE tessera_render_arguments tessera_core tessera_reference tessera_image
                      tessera_loaders OpenImageIO::OpenImageIO)
target_compile_definitions(tessera-render PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
install(TARGETS tessera-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TESSERA_BUILD_TESTS)
  # End-to-end runs of the program. RunRenderTest.cmake checks the exit code, the files written and the
  # messages; arguments are separated by '|' (a ';' would split the add_test argument).
  set(_scenes ${PROJECT_SOURCE_DIR}/tests/scenes)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/test-output)
  set(_run ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tessera-render> -DOUTPUT_DIR=${_out})
  set(_script -P ${CMAKE_CURRENT_SOURCE_DIR}/RunRenderTest.cmake)

  add_test(NAME tessera_render.engine_png
           COMMAND ${_run} "-DARGS=${_scenes}/sphere-small.json|-o|${_out}/sphere-engine.png|--stats"
                   "-DFILES=${_out}/sphere-engine.png" -DEXIT=0 "-DSTDOUT=${_out}/sphere-engine\\.png" ${_script})
  # A gzip NRRD from ../shared/data through the application's loader.
  add_test(NAME tessera_render.gzip_nrrd
           COMMAND ${_run} "-DARGS=${_scenes}/lung-gzip-nrrd.json|-o|${_out}/lung.png|--stats"
                   "-DFILES=${_out}/lung.png" -DEXIT=0 "-DSTDOUT=512x512x48 int16" ${_script})
  # DICOM that ends GDCM (an assertion inside the library) ends the worker process, not tessera-render:
  # exit 1 with the file and the signal; a load that corrects something prints the warning.
  set(_fixtures ${CMAKE_BINARY_DIR}/test-data/dicom-fixtures)
  add_test(NAME tessera_render.dicom_gdcm_abort
           COMMAND ${_run} "-DARGS=${_fixtures}/abort-rtdose-no-number-of-frames.json|-o|${_out}/abort.png"
                   "-DNO_FILES=${_out}/abort.png" -DEXIT=1
                   "-DSTDERR=abort-rtdose-no-number-of-frames\\.dcm: the DICOM decoder process \\(GDCM\\) aborted \\(SIGABRT\\)" ${_script})
  add_test(NAME tessera_render.dicom_warnings
           COMMAND ${_run} "-DARGS=${_fixtures}/j2k-signed-codestream-unsigned-header.json|-o|${_out}/j2k-signed.png"
                   "-DFILES=${_out}/j2k-signed.png" -DEXIT=0 "-DSTDERR=warning: .*codestream is signed 14-bit" ${_script})
  # One CT slice renders as a slab of its slice thickness, with a warning (never a silent black image).
  add_test(NAME tessera_render.dicom_single_slice
           COMMAND ${_run} "-DARGS=${_scenes}/ct-single-slice.json|-o|${_out}/single-slice.png|--stats"
                   "-DFILES=${_out}/single-slice.png" -DEXIT=0 "-DSTDOUT=128x128x2 int16"
                   "-DSTDERR=a single slice: shown as a slab of 5 mm" ${_script})
  # Every loader's input through a scene file: a DICOM folder (JPEG 2000), NIfTI, MetaImage written by
  # a test, and a raw type only the application's reader takes.
  add_test(NAME tessera_render.dicom_folder
           COMMAND ${_run} "-DARGS=${_scenes}/ct-j2k-dicom.json|-o|${_out}/j2k.png|--stats"
                   "-DFILES=${_out}/j2k.png" -DEXIT=0 "-DSTDOUT=512x512x20 int16" ${_script})
  add_test(NAME tessera_render.convert_dicom_to_nrrd
           COMMAND ${_run} "-DARGS=${_scenes}/ct-j2k-dicom.json|--save-volume|${_out}/j2k.nhdr"
                   "-DFILES=${_out}/j2k.nhdr|${_out}/j2k.raw" -DEXIT=0 "-DSTDOUT=j2k.nhdr" ${_script})
  add_test(NAME tessera_render.nifti
           COMMAND ${_run} "-DARGS=${_scenes}/scivis-engine-nifti.json|-o|${_out}/engine.png|--stats"
                   "-DFILES=${_out}/engine.png" -DEXIT=0 "-DSTDOUT=256x256x128 uint8" ${_script})
  add_test(NAME tessera_render.engine_exr_depth
           COMMAND ${_run}
                   "-DARGS=${_scenes}/sphere-small.json|-o|${_out}/sphere-engine.exr|--depth|${_out}/sphere-depth.pfm"
                   "-DFILES=${_out}/sphere-engine.exr|${_out}/sphere-depth.pfm" -DEXIT=0 ${_script})
  add_test(NAME tessera_render.reference_pfm
           COMMAND ${_run}
                   "-DARGS=${_scenes}/sphere-small.json|-o|${_out}/sphere-reference.pfm|--renderer|reference|--size|40x24"
                   "-DFILES=${_out}/sphere-reference.pfm|${_out}/sphere-reference.alpha.pfm" -DEXIT=0 ${_script})
  add_test(NAME tessera_render.reference_png_alpha
           COMMAND ${_run}
                   "-DARGS=${_scenes}/sphere-small.json|-o|${_out}/sphere-reference.png|--renderer|reference|--alpha"
                   "-DFILES=${_out}/sphere-reference.png" -DEXIT=0 ${_script})
  add_test(NAME tessera_render.missing_volume
           COMMAND ${_run} "-DARGS=${_scenes}/missing-volume.json|-o|${_out}/missing.png"
                   "-DNO_FILES=${_out}/missing.png" -DEXIT=1 "-DSTDERR=no-such-volume\\.nrrd" ${_script})
  add_test(NAME tessera_render.missing_scene
           COMMAND ${_run} "-DARGS=${_out}/no-such-scene.json|-o|${_out}/none.png"
                   "-DNO_FILES=${_out}/none.png" -DEXIT=1 "-DSTDERR=no-such-scene\\.json" ${_script})
  add_test(NAME tessera_render.bad_arguments
           COMMAND ${_run} "-DARGS=${_scenes}/sphere-small.json|-o|${_out}/bad.jpg" -DEXIT=2 "-DSTDERR=Usage:"
                   ${_script})
  add_test(NAME tessera_render.version
           COMMAND ${_run} "-DARGS=--version" -DEXIT=0 "-DSTDOUT=tessera-render ${PROJECT_VERSION}" ${_script})
  set_tests_properties(tessera_render.engine_png tessera_render.engine_exr_depth tessera_render.reference_pfm
                       tessera_render.reference_png_alpha tessera_render.missing_volume
                       tessera_render.missing_scene tessera_render.bad_arguments tessera_render.version
                       PROPERTIES TIMEOUT 300 LABELS cli)
endif()
