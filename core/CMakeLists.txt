# SPDX-License-Identifier: MIT
# The engine. The one dependency rule is a CMake fact here: tessera_core links the standard library,
# GLM, threads, Highway and (privately, header-only, in util/Json.cpp) nlohmann-json, nothing else, and
# its include path is the project root only.
file(GLOB_RECURSE TESSERA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE TESSERA_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tessera_core STATIC ${TESSERA_CORE_SOURCES} ${TESSERA_CORE_HEADERS})
target_include_directories(tessera_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(hwy REQUIRED)  # Google Highway: the packet kernels' run-time ISA dispatch
target_link_libraries(tessera_core PUBLIC glm::glm Threads::Threads hwy::hwy)
find_package(nlohmann_json 3 REQUIRED)  # the JSON reader under util::Json (header-only)
target_link_libraries(tessera_core PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(tessera_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Kernels must round the same way in every code path (determinism across threads and packets).
target_compile_options(tessera_core PRIVATE -ffp-contract=off)

# Guard: fail the configure if anything adds a link dependency beyond the allowed ones.
get_target_property(_core_links tessera_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_links)
  if(NOT _lib MATCHES "^(glm::glm|Threads::Threads|hwy::hwy|nlohmann_json::nlohmann_json)$")
    message(FATAL_ERROR "core/ may depend on GLM, threads, Highway and nlohmann-json only, found: ${_lib}")
  endif()
endforeach()
