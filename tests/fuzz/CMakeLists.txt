# SPDX-License-Identifier: MIT
# libFuzzer targets for every parser of untrusted input (docs/fuzzing.md): clang, with AddressSanitizer
# and UndefinedBehaviorSanitizer.
#
# A project of its own, which scripts/fuzz.sh configures:
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja
# It builds only what the fuzzers link - core/ (tessera_core), the VTK module in plugins/
# (Tessera::RenderingTessera, linked by tessera_loaders) and app/io/ (tessera_loaders) - with every file
# instrumented for coverage (-fsanitize=fuzzer-no-link) and the sanitizers, so the main build stays as
# it is.
#
# Adding a target: one <Name>Fuzzer.cpp (LLVMFuzzerTestOneInput, built on FuzzChecks.h and
# ScratchFolder.h; DicomFuzzer.cpp is the shortest) and one tessera_add_fuzzer line at the end of this
# file. scripts/fuzz.sh finds the target, its seeds, dictionary and input size limit in the manifest
# this file writes, and tests/fuzz/regressions/<name>/ if that folder exists.
cmake_minimum_required(VERSION 3.20)

if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  message(FATAL_ERROR "tests/fuzz is configured on its own (scripts/fuzz.sh), not from the top level: "
                      "it needs clang and instruments every library it builds")
endif()
project(TesseraFuzz LANGUAGES C CXX DESCRIPTION "Fuzz targets for Tessera's parsers")
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "The fuzz targets need clang and its libFuzzer: configure with CC=clang CXX=clang++ "
                      "(Debian 12: apt-get install clang libclang-rt-14-dev), found ${CMAKE_CXX_COMPILER_ID}.")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every object, the project's libraries included: coverage feedback for libFuzzer, ASan and UBSan.
# -fno-sanitize-recover: a UBSan report aborts, so libFuzzer keeps the input (by default it would
# print and go on).
set(TESSERA_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers for the fuzz build")
add_compile_options(-fsanitize=fuzzer-no-link,${TESSERA_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -Wall -Wextra)
add_link_options(-fsanitize=${TESSERA_FUZZ_SANITIZERS})

# The project's own subdirectories, as the top-level CMakeLists.txt adds them: they take their
# include root (and the VTK module its version) from PROJECT_SOURCE_DIR / PROJECT_VERSION.
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _tests_dir)
cmake_path(GET _tests_dir PARENT_PATH TESSERA_ROOT)
set(PROJECT_SOURCE_DIR ${TESSERA_ROOT})
file(STRINGS ${TESSERA_ROOT}/CMakeLists.txt _project_line REGEX "^project\\(Tessera VERSION")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" PROJECT_VERSION "${_project_line}")

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(ZLIB REQUIRED)
# app/CMakeLists.txt finds these two for app/io (imported targets are directory-scoped): keep in step.
find_package(OpenImageIO CONFIG REQUIRED)
find_package(GDCM CONFIG REQUIRED)
# The components the VTK module and the loaders need (the top level also finds those of the
# programs and tests).
include(GNUInstallDirs)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath IOImage
  RenderingCore RenderingVolume RenderingOpenGL2 RenderingVolumeOpenGL2)
add_subdirectory(${TESSERA_ROOT}/core core)
add_subdirectory(${TESSERA_ROOT}/plugins plugins)
add_subdirectory(${TESSERA_ROOT}/app/io app/io)

set(TESSERA_SHARED_DATA_DIR ${TESSERA_ROOT}/../shared/data CACHE PATH "The shared test data (seed files)")

# What the targets share: the checks, the scratch folder, the raw-spec prefix.
add_library(tessera_fuzz_support STATIC FuzzChecks.cpp FuzzChecks.h ScratchFolder.cpp ScratchFolder.h
            RawSpecPrefix.cpp RawSpecPrefix.h)
target_include_directories(tessera_fuzz_support PUBLIC ${TESSERA_ROOT})
target_link_libraries(tessera_fuzz_support PUBLIC tessera_loaders tessera_core)

# The seed writer (a normal program: its own main, no libFuzzer).
add_executable(tessera-fuzz-seeds FuzzSeeds.cpp)
target_link_libraries(tessera-fuzz-seeds PRIVATE tessera_fuzz_support ZLIB::ZLIB VTK::IOImage VTK::CommonDataModel
                      OpenImageIO::OpenImageIO)

# The manifest scripts/fuzz.sh reads, fuzzers.tsv in this build folder: one line per target,
# tab-separated: name, binary, max_len, dictionary (or -), seed globs (;-separated, or -).
set_property(GLOBAL PROPERTY TESSERA_FUZZ_MANIFEST "")

# tessera_add_fuzzer(NAME SOURCE [MAX_LEN bytes] [DICT file] [SEEDS glob...] [LIBS target...])
# builds tessera-fuzz-NAME from SOURCE. MAX_LEN caps the inputs (default 65536); DICT is a libFuzzer
# dictionary in dict/; SEEDS are globs of shared files (scripts/fuzz.sh truncates them to MAX_LEN and adds
# what tessera-fuzz-seeds writes for NAME); LIBS are extra libraries to link.
function(tessera_add_fuzzer name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "MAX_LEN;DICT" "SEEDS;LIBS")
  if(NOT arg_MAX_LEN)
    set(arg_MAX_LEN 65536)
  endif()
  set(dict -)
  if(arg_DICT)
    set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${arg_DICT})
  endif()
  set(seeds -)
  if(arg_SEEDS)
    string(JOIN ";" seeds ${arg_SEEDS})
  endif()
  add_executable(tessera-fuzz-${name} ${source})
  target_link_libraries(tessera-fuzz-${name} PRIVATE tessera_fuzz_support ${arg_LIBS})
  target_link_options(tessera-fuzz-${name} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND_STRING PROPERTY TESSERA_FUZZ_MANIFEST
               "${name}\t$<TARGET_FILE:tessera-fuzz-${name}>\t${arg_MAX_LEN}\t${dict}\t${seeds}\n")
endfunction()

set(_data ${TESSERA_SHARED_DATA_DIR})
tessera_add_fuzzer(scene SceneFuzzer.cpp DICT scene.dict
                   SEEDS ${TESSERA_ROOT}/tests/scenes/*.json ${TESSERA_ROOT}/resources/scenes/*.json)
tessera_add_fuzzer(nrrd NrrdFuzzer.cpp DICT nrrd.dict SEEDS ${_data}/ct-lung-nrrd/*.nrrd)
tessera_add_fuzzer(nrrd-any NrrdAnyEncodingFuzzer.cpp DICT nrrd.dict SEEDS ${_data}/ct-lung-nrrd/*.nrrd)
tessera_add_fuzzer(metaimage MetaImageFuzzer.cpp DICT metaimage.dict)
tessera_add_fuzzer(nifti NiftiFuzzer.cpp SEEDS ${_data}/scivis/fuel.nii.gz LIBS VTK::CommonCore)
tessera_add_fuzzer(raw RawFileFuzzer.cpp)
tessera_add_fuzzer(stack ImageStackFuzzer.cpp)
tessera_add_fuzzer(dicom DicomFuzzer.cpp MAX_LEN 262144 DICT dicom.dict
                   SEEDS ${_data}/dicom-edge/*.dcm ${_data}/ct-chest-lidc0314/000001.dcm
                         ${_data}/ct-j2k-siemens20/*16573)

get_property(_manifest GLOBAL PROPERTY TESSERA_FUZZ_MANIFEST)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.tsv CONTENT "${_manifest}")
