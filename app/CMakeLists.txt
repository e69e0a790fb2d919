# SPDX-License-Identifier: MIT
# The programs. For now the headless renderer; the Qt GUI arrives with its own issue.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
