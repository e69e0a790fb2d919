# SPDX-License-Identifier: MIT
# The programs. For now the headless renderer; the Qt GUI arrives with its own issue.
# image/ first: tessera_image (the frame writers) is used by the programs.
add_subdirectory(image)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
