# ctest driver: installs the package into a scratch prefix (find_package mode) or points at the
# source tree (add_subdirectory mode), configures and builds the consumer project, runs it; in
# find_package mode, the installed bin/ricci_flow --version prints the project's version.
# Variables: MODE (find_package|add_subdirectory), SOURCE_DIR, BINARY_DIR (the package build),
# WORK_DIR (scratch), MESH.
# The consumer's build folder is kept between runs, so that a rerun rebuilds only what changed
# (the installed headers keep the modification times of the sources); the install prefix is made
# afresh every time, so that a header the install rules miss is noticed.
file(REMOVE_RECURSE "${WORK_DIR}/prefix")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(args -S "${SOURCE_DIR}/test/Ricci_flow/consumer" -B "${WORK_DIR}/build" -DCMAKE_BUILD_TYPE=Release)
if(MODE STREQUAL "find_package")
  execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BINARY_DIR}" --prefix "${WORK_DIR}/prefix"
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed")
  endif()
  # the installed program runs and prints the version of project() in the top-level CMakeLists.txt
  file(READ "${SOURCE_DIR}/CMakeLists.txt" top_level)
  if(NOT top_level MATCHES "project\\([^)]*VERSION[ \t\r\n]+([0-9]+(\\.[0-9]+)*)")
    message(FATAL_ERROR "no project(... VERSION x.y.z) in ${SOURCE_DIR}/CMakeLists.txt")
  endif()
  set(version "${CMAKE_MATCH_1}")
  set(program "${WORK_DIR}/prefix/bin/ricci_flow")
  if(NOT EXISTS "${program}")
    message(FATAL_ERROR "cmake --install did not install bin/ricci_flow")
  endif()
  execute_process(COMMAND "${program}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "ricci_flow ${version} (CGAL Ricci_flow package)\n")
    message(FATAL_ERROR "${program} --version: exit ${rc}, printed '${out}' (expected 'ricci_flow ${version} ...'), stderr '${err}'")
  endif()
  message(STATUS "installed ${program}: ${out}")
  list(APPEND args "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
else()
  list(APPEND args "-DRICCI_FLOW_SOURCE_DIR=${SOURCE_DIR}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" ${args} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed (${MODE})")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed (${MODE})")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer" "${MESH}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer program failed (${MODE})")
endif()
