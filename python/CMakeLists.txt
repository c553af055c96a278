# The Python package `ricci_flow` (pybind11 + numpy): python/ricci_flow/__init__.py, the interface, and
# the extension _ricci_flow (ricci_flow_module.cpp), which runs the program's commands in memory
# (examples/Ricci_flow/ricci_flow/, the library ricci_flow_commands).
#   build:    <build>/python/ricci_flow/   (PYTHONPATH=<build>/python python3 -c 'import ricci_flow')
#   install:  <prefix>/lib/python3.X/site-packages/ricci_flow/ (the interpreter's posix_prefix layout)
# Needs Debian's pybind11-dev, python3-dev and python3-numpy. The interpreter is the first of
# RICCI_FLOW_PYTHON_EXECUTABLE, python3 on PATH and /usr/bin/python3 that imports numpy and has its
# C headers (a python3 of pyenv without numpy is passed over for Debian's). Where none is found, or
# pybind11 is missing, the module is not built and its test shows as skipped.

set(RICCI_FLOW_PYTHON_EXECUTABLE "" CACHE FILEPATH "the Python interpreter of the ricci_flow module (default: searched)")
set(RICCI_FLOW_PYTHON_FOUND FALSE PARENT_SCOPE)
set(RICCI_FLOW_PYTHON_MISSING "" PARENT_SCOPE)

set(_rf_candidates "")
if(RICCI_FLOW_PYTHON_EXECUTABLE)
  list(APPEND _rf_candidates "${RICCI_FLOW_PYTHON_EXECUTABLE}")
endif()
find_program(_rf_path_python3 python3)
if(_rf_path_python3)
  list(APPEND _rf_candidates "${_rf_path_python3}")
endif()
unset(_rf_path_python3 CACHE)
list(APPEND _rf_candidates /usr/bin/python3)
set(_rf_python "")
foreach(c ${_rf_candidates})
  if(NOT _rf_python AND EXISTS "${c}")
    execute_process(COMMAND "${c}" -c "import numpy, sysconfig; print(sysconfig.get_paths()['include'])"
                    RESULT_VARIABLE _rf_result OUTPUT_VARIABLE _rf_include ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(_rf_result EQUAL 0 AND EXISTS "${_rf_include}/Python.h")
      set(_rf_python "${c}")
    endif()
  endif()
endforeach()
if(NOT _rf_python)
  message(STATUS "Ricci_flow: no python3 with numpy and its C headers (Debian: python3-dev python3-numpy): the Python module is not built")
  set(RICCI_FLOW_PYTHON_MISSING "python3 with numpy and python3-dev" PARENT_SCOPE)
  return()
endif()

set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE "${_rf_python}")
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Ricci_flow: pybind11 not found (Debian: pybind11-dev): the Python module is not built")
  set(RICCI_FLOW_PYTHON_MISSING "pybind11 (Debian: pybind11-dev)" PARENT_SCOPE)
  return()
endif()
message(STATUS "Ricci_flow: Python module for ${_rf_python} (pybind11 ${pybind11_VERSION})")

set(RICCI_FLOW_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
pybind11_add_module(_ricci_flow MODULE ricci_flow_module.cpp)
target_link_libraries(_ricci_flow PRIVATE ricci_flow_commands)
set_target_properties(_ricci_flow PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RICCI_FLOW_PYTHON_DIR}/ricci_flow)
# (the pure-Python interface beside it; configure_file reconfigures when it changes)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ricci_flow/__init__.py ${RICCI_FLOW_PYTHON_DIR}/ricci_flow/__init__.py COPYONLY)

execute_process(COMMAND "${_rf_python}" -c
                "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
                OUTPUT_VARIABLE _rf_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RICCI_FLOW_PYTHON_INSTALL_DIR "${_rf_site}" CACHE STRING "where cmake --install puts the ricci_flow package, under the prefix")
install(TARGETS _ricci_flow LIBRARY DESTINATION ${RICCI_FLOW_PYTHON_INSTALL_DIR}/ricci_flow)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/ricci_flow/__init__.py DESTINATION ${RICCI_FLOW_PYTHON_INSTALL_DIR}/ricci_flow)

set(RICCI_FLOW_PYTHON_FOUND TRUE PARENT_SCOPE)
set(RICCI_FLOW_MODULE_PYTHON "${_rf_python}" PARENT_SCOPE)
set(RICCI_FLOW_PYTHON_DIR "${RICCI_FLOW_PYTHON_DIR}" PARENT_SCOPE)
