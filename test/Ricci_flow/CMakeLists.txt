# Test suite: a few executables (CGAL templates compile slowly), each a list of sections run by
# ricci_flow_test::run_sections() (include/ricci_flow_test.h). Tests run from the repository root,
# so the shared corpus is found at ../shared/meshes when it exists. Each program is registered
# twice: `<name>` runs the sections that need nothing (`--part core`), `<name>_corpus` those that
# need the shared corpus (`--part corpus`); a program exits with 77 when it skipped something (the
# corpus is absent), which ctest shows as *Skipped* (SKIP_RETURN_CODE), never as *Passed*.
# Labels: `fast` (the developer loop: `ctest -L fast`, under five minutes on two cores), `slow`,
# `corpus` (needs ../shared/meshes), `program` (runs the command-line program).
set(RICCI_FLOW_TESTS test_io test_input_checks test_flow test_geometries test_layout test_riemann_map test_flips test_convex_cap test_common_subdivision test_symmetric_double test_schemes test_closed_surfaces)
# the core parts that take more than about a minute on two cores (label `slow`, not `fast`);
# none since every core part was measured under 10 s (the corpus parts are `slow`)
set(RICCI_FLOW_SLOW_CORE_PARTS "")

# registers the two parts of the test program `t` (see above); extra arguments are labels of both
function(ricci_flow_register_test t)
  if(t IN_LIST RICCI_FLOW_SLOW_CORE_PARTS)
    set(speed slow)
  else()
    set(speed fast)
  endif()
  add_test(NAME ${t} COMMAND ${t} --part core WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77 LABELS "core;${speed};${ARGN}")
  add_test(NAME ${t}_corpus COMMAND ${t} --part corpus WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${t}_corpus PROPERTIES SKIP_RETURN_CODE 77 LABELS "corpus;slow;${ARGN}")
endfunction()

foreach(t ${RICCI_FLOW_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE Ricci_flow_programs)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(${t} PRIVATE RICCI_FLOW_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/Ricci_flow/data")
  ricci_flow_register_test(${t})
endforeach()

# One target for the sanitizer stage of CI (.ci/run): CMake's top-level Makefile builds the goals
# of one `cmake --build --target a b c` call one after the other, so separate targets of one
# source file each would compile one at a time; the dependencies of a single target build in
# parallel with -j.
set(RICCI_FLOW_SANITIZER_TESTS "test_input_checks;test_flow;test_flips;test_symmetric_double;test_schemes"
    CACHE STRING "the test executables of the sanitizer_tests target")
add_custom_target(sanitizer_tests)
add_dependencies(sanitizer_tests ${RICCI_FLOW_SANITIZER_TESTS})

# The command-line program, end to end (exit codes, OBJ and REPORT.json contracts). The tests read
# the reports with nlohmann-json (include/report_checks.h; its imported target is found in
# examples/Ricci_flow/, a sibling directory, so it is found here again) and validate every report
# they make against doc/Ricci_flow/schema/ with scripts/validate_reports.py (python3 with
# jsonschema; a visible skip where absent).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(TARGET ricci_flow)
  if(NOT TARGET nlohmann_json::nlohmann_json)
    find_package(nlohmann_json 3.2 REQUIRED CONFIG)
  endif()
  if(Python3_Interpreter_FOUND)
    set(RICCI_FLOW_TEST_PYTHON "${Python3_EXECUTABLE}")
  else()
    set(RICCI_FLOW_TEST_PYTHON "python3")
  endif()
  foreach(t test_cli test_cap_commands)
    add_executable(${t} ${t}.cpp)
    target_link_libraries(${t} PRIVATE Ricci_flow_programs nlohmann_json::nlohmann_json)
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_compile_definitions(${t} PRIVATE
      RICCI_FLOW_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/Ricci_flow/data"
      RICCI_FLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      RICCI_FLOW_PYTHON="${RICCI_FLOW_TEST_PYTHON}"
      RICCI_FLOW_PROGRAM="$<TARGET_FILE:ricci_flow>")
    ricci_flow_register_test(${t} program)
  endforeach()
endif()

# The analysis behind the manual's limit on thin strips (scripts/analysis): standard-library Python,
# a few seconds; it asserts the manual's figures and the counts test_flips compares with (and is
# not registered where Python is absent). Labels `analysis` and `fast` (7 s and 1 s on two cores:
# the oracles of the fast tests run with them)
if(Python3_Interpreter_FOUND)
  add_test(NAME analysis_zigzag_strip_crowding
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/analysis/zigzag_strip_crowding.py --check)
  # the hyperbolic Delaunay test of flip_to_delaunay.h against Leibon's angle condition and the
  # hyperboloid side test (test_flips' oracle of the hyperbolic flips)
  add_test(NAME analysis_hyperbolic_delaunay_tests
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/analysis/hyperbolic_delaunay_tests.py --check)
  set_tests_properties(analysis_zigzag_strip_crowding analysis_hyperbolic_delaunay_tests PROPERTIES LABELS "analysis;fast")
endif()

# The reports' JSON Schemas (doc/Ricci_flow/schema/) are what scripts/make_report_schemas.py
# writes, and the README's key tables are generated from them (standard-library Python)
if(Python3_Interpreter_FOUND)
  add_test(NAME doc_report_schemas COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make_report_schemas.py --check)
  add_test(NAME doc_report_key_tables
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/report_key_tables.py --check ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(doc_report_schemas doc_report_key_tables PROPERTIES LABELS "doc;fast")
endif()

# The package as a user's project sees it: find_package after cmake --install, and add_subdirectory
foreach(mode find_package add_subdirectory)
  add_test(NAME test_consumer_${mode}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
            -DMESH=${PROJECT_SOURCE_DIR}/examples/Ricci_flow/data/nefertiti.off
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
endforeach()
