cmake_minimum_required(VERSION 3.16)
project(Ricci_flow VERSION 0.1.0 LANGUAGES CXX)

# Header-only CGAL-style package: one INTERFACE target, examples/tests/benchmarks as options.
# Examples and tests are built by default only when this is the top-level project (not when a
# user's project pulls the package in with add_subdirectory).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RICCI_FLOW_TOP_LEVEL ON)
else()
  set(RICCI_FLOW_TOP_LEVEL OFF)
endif()
option(RICCI_FLOW_BUILD_EXAMPLES "Build the example programs and the ricci_flow program" ${RICCI_FLOW_TOP_LEVEL})
option(RICCI_FLOW_BUILD_TESTS "Build the test suite (ctest)" ${RICCI_FLOW_TOP_LEVEL})
option(RICCI_FLOW_BUILD_BENCHMARKS "Build the benchmark programs" OFF)
option(RICCI_FLOW_USE_CHOLMOD "Use CHOLMOD (SuiteSparse) when it is found" ON)
option(RICCI_FLOW_SANITIZE "Build the programs and tests with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RICCI_FLOW_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(RICCI_FLOW_USE_TBB "Multithread the programs with TBB when it is found" ON)
option(RICCI_FLOW_BUILD_PYTHON "Build the Python module ricci_flow (pybind11 + numpy) when they are found; needs the examples" ON)

if(RICCI_FLOW_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(RICCI_FLOW_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

include(GNUInstallDirs)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB)
# libpng (Debian: libpng-dev) for the PNG textures and pictures: the writer include/CGAL/Ricci_flow/IO/write_png.h
# is the only header that needs it; the programs and the tests link it
find_package(PNG)

add_library(CGAL_Ricci_flow INTERFACE)
add_library(Ricci_flow::Ricci_flow ALIAS CGAL_Ricci_flow)
target_include_directories(CGAL_Ricci_flow INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(CGAL_Ricci_flow INTERFACE cxx_std_17)
target_link_libraries(CGAL_Ricci_flow INTERFACE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(CGAL_Ricci_flow INTERFACE CGAL_EIGEN3_ENABLED)

# Optional: CHOLMOD supernodal Cholesky (Debian: libsuitesparse-dev)
if(RICCI_FLOW_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "Ricci_flow: CHOLMOD found (${CHOLMOD_LIBRARY})")
    add_library(Ricci_flow_cholmod INTERFACE)
    target_include_directories(Ricci_flow_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
    target_link_libraries(Ricci_flow_cholmod INTERFACE ${CHOLMOD_LIBRARY})
    target_compile_definitions(Ricci_flow_cholmod INTERFACE CGAL_RICCI_FLOW_USE_CHOLMOD)
    set(RICCI_FLOW_HAS_CHOLMOD TRUE)
  else()
    message(STATUS "Ricci_flow: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif()
endif()

# Optional: TBB (Debian: libtbb-dev). As in CGAL, the headers multithread when
# CGAL_LINKED_WITH_TBB is defined; the header-only target does not require it (a user's project
# opts in by linking TBB::tbb and defining CGAL_LINKED_WITH_TBB, or CGAL::TBB_support).
if(RICCI_FLOW_USE_TBB)
  find_package(TBB QUIET)
  if(TBB_FOUND AND TARGET TBB::tbb)
    message(STATUS "Ricci_flow: TBB found (${TBB_VERSION}), multithreading the programs")
    add_library(Ricci_flow_tbb INTERFACE)
    target_link_libraries(Ricci_flow_tbb INTERFACE TBB::tbb)
    target_compile_definitions(Ricci_flow_tbb INTERFACE CGAL_LINKED_WITH_TBB NOMINMAX)
    set(RICCI_FLOW_HAS_TBB TRUE)
  else()
    message(STATUS "Ricci_flow: TBB not found, the programs run single-threaded")
  endif()
endif()

# What the programs link: the package, zlib for .gz meshes, CHOLMOD and TBB if available.
add_library(Ricci_flow_programs INTERFACE)
target_link_libraries(Ricci_flow_programs INTERFACE CGAL_Ricci_flow)
if(ZLIB_FOUND)
  target_link_libraries(Ricci_flow_programs INTERFACE ZLIB::ZLIB)
  target_compile_definitions(Ricci_flow_programs INTERFACE CGAL_RICCI_FLOW_HAS_ZLIB)
else()
  # the IO reader then refuses .gz files with UNSUPPORTED_FILE_FORMAT
  target_compile_definitions(Ricci_flow_programs INTERFACE CGAL_RICCI_FLOW_NO_ZLIB)
endif()
if(PNG_FOUND)
  target_link_libraries(Ricci_flow_programs INTERFACE PNG::PNG)
elseif(RICCI_FLOW_BUILD_EXAMPLES OR RICCI_FLOW_BUILD_TESTS)
  message(FATAL_ERROR "Ricci_flow: libpng is needed by the programs and tests (Debian: libpng-dev; scripts/install_dependencies.sh)")
endif()
if(RICCI_FLOW_HAS_CHOLMOD)
  target_link_libraries(Ricci_flow_programs INTERFACE Ricci_flow_cholmod)
endif()
if(RICCI_FLOW_HAS_TBB)
  target_link_libraries(Ricci_flow_programs INTERFACE Ricci_flow_tbb)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(Ricci_flow_programs INTERFACE -Wall -Wextra)
endif()

if(RICCI_FLOW_SANITIZE)
  target_compile_options(Ricci_flow_programs INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(Ricci_flow_programs INTERFACE -fsanitize=address,undefined)
endif()

if(RICCI_FLOW_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RICCI_FLOW_BUILD_FUZZERS needs clang (configure with CXX=clang++)")
  endif()
  add_executable(fuzz_polygon_soup test/Ricci_flow/fuzz/fuzz_polygon_soup.cpp)
  target_link_libraries(fuzz_polygon_soup PRIVATE Ricci_flow_programs)
  target_compile_options(fuzz_polygon_soup PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_polygon_soup PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

if(RICCI_FLOW_BUILD_EXAMPLES)
  add_subdirectory(examples/Ricci_flow)
endif()
# the Python module (python/): the commands of the program in memory; not under the sanitizers
set(RICCI_FLOW_PYTHON_FOUND FALSE)
if(NOT RICCI_FLOW_BUILD_PYTHON)
  set(RICCI_FLOW_PYTHON_MISSING "RICCI_FLOW_BUILD_PYTHON=OFF")
elseif(NOT RICCI_FLOW_BUILD_EXAMPLES)
  set(RICCI_FLOW_PYTHON_MISSING "the programs (RICCI_FLOW_BUILD_EXAMPLES=OFF)")
elseif(RICCI_FLOW_SANITIZE)
  set(RICCI_FLOW_PYTHON_MISSING "a build without RICCI_FLOW_SANITIZE")
else()
  add_subdirectory(python)
endif()
if(RICCI_FLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Ricci_flow)
endif()
if(RICCI_FLOW_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Ricci_flow)
endif()

# The manual: doc/Ricci_flow/Doxyfile.in configured with the version of project() (the one place
# the version is written; the program gets it through cmake/ricci_flow_version.h.in)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/doc/Ricci_flow/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/doc/Doxyfile @ONLY)
find_program(RICCI_FLOW_DOXYGEN doxygen)
if(RICCI_FLOW_DOXYGEN AND RICCI_FLOW_TOP_LEVEL)
  add_custom_target(doc COMMAND ${RICCI_FLOW_DOXYGEN} ${CMAKE_CURRENT_BINARY_DIR}/doc/Doxyfile
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} COMMENT "doxygen: build/doc/Ricci_flow/html")
endif()

# Installation: headers + a CMake package config (find_package(Ricci_flow)), and bin/ricci_flow
# (examples/Ricci_flow/CMakeLists.txt)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Ricci_flow EXPORT Ricci_flowTargets)
install(EXPORT Ricci_flowTargets NAMESPACE Ricci_flow:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Ricci_flow)
configure_package_config_file(cmake/Ricci_flowConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Ricci_flowConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Ricci_flow)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Ricci_flowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Ricci_flowConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/Ricci_flowConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Ricci_flow)
