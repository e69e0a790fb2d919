# SPDX-License-Identifier: MIT
# Runs tessera-render once and checks what it did (cmake -P, from the CTest tests in CMakeLists.txt).
#   PROGRAM     the executable;  ARGS  its arguments, separated by '|'
#   EXIT        the exit code it must return
#   FILES       files it must write ('|'-separated; removed before the run)
#   NO_FILES    files it must not leave behind
#   STDOUT / STDERR   regular expressions the output must match
#   OUTPUT_DIR  created before the run
foreach(_var PROGRAM EXIT)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "RunRenderTest.cmake: ${_var} is not set")
  endif()
endforeach()
string(REPLACE "|" ";" _args "${ARGS}")
string(REPLACE "|" ";" _files "${FILES}")
string(REPLACE "|" ";" _no_files "${NO_FILES}")
if(OUTPUT_DIR)
  file(MAKE_DIRECTORY "${OUTPUT_DIR}")
endif()
foreach(_f IN LISTS _files _no_files)
  file(REMOVE "${_f}")
endforeach()

execute_process(COMMAND "${PROGRAM}" ${_args} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message(STATUS "exit code: ${_rc}\nstdout:\n${_out}\nstderr:\n${_err}")

if(NOT "${_rc}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "expected exit code ${EXIT}, got ${_rc}")
endif()
foreach(_f IN LISTS _files)
  if(NOT EXISTS "${_f}")
    message(FATAL_ERROR "expected the file ${_f}")
  endif()
  file(SIZE "${_f}" _size)
  if(_size EQUAL 0)
    message(FATAL_ERROR "the file ${_f} is empty")
  endif()
endforeach()
foreach(_f IN LISTS _no_files)
  if(EXISTS "${_f}")
    message(FATAL_ERROR "the file ${_f} must not exist after a failed run")
  endif()
endforeach()
if(DEFINED STDOUT AND NOT _out MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout does not match '${STDOUT}'")
endif()
if(DEFINED STDERR AND NOT _err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr does not match '${STDERR}'")
endif()
