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

# Every format reader compiles on its own, without zlib or CGAL (a user may include only
# IO/read_ply.h to parse a buffer): one object file per header, built with test_io
set(RICCI_FLOW_IO_ALONE_SOURCES "")
foreach(h read_off read_obj read_ply read_stl)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/io_alone_${h}.cpp)
  file(WRITE ${src}.in "#include <CGAL/Ricci_flow/IO/${h}.h>\n")
  configure_file(${src}.in ${src} COPYONLY) # (the source keeps its time unless it changes)
  list(APPEND RICCI_FLOW_IO_ALONE_SOURCES ${src})
endforeach()
add_library(test_io_headers_alone OBJECT ${RICCI_FLOW_IO_ALONE_SOURCES})
target_include_directories(test_io_headers_alone PRIVATE ${PROJECT_SOURCE_DIR}/include)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(test_io_headers_alone PRIVATE -Wall -Wextra)
endif()
add_dependencies(test_io test_io_headers_alone)

# The visualization quantities and writers (test_visualization.cpp): libpng through Ricci_flow_programs; the
# SVG files are parsed by python3's xml module and the .glb files validated by the Khronos glTF validator
# (node and npm gltf-validator, installed by the repository's package.json): a visible skip where absent
add_executable(test_visualization test_visualization.cpp)
target_link_libraries(test_visualization PRIVATE Ricci_flow_programs)
target_include_directories(test_visualization PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(test_visualization PRIVATE RICCI_FLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ricci_flow_register_test(test_visualization visualization)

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

# The gallery in a real browser (browser/gallery_test.mjs): `ricci_flow gallery --quick` served from a
# local HTTP server to headless Chromium (/usr/bin/chromium, driven by playwright-core from the
# repository's node_modules, WebGL by SwiftShader): no console error, every 3D figure loads, no
# screenshot blank. Label `browser` (CI runs it once); a visible skip (77) without node, Chromium or
# node_modules. scripts/make_gallery_snapshots.sh writes the same screenshots to doc/Ricci_flow/fig/.
if(TARGET ricci_flow)
  find_program(RICCI_FLOW_NODE node)
  if(RICCI_FLOW_NODE)
    add_test(NAME browser_gallery
             COMMAND ${RICCI_FLOW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/gallery_test.mjs
                     --program $<TARGET_FILE:ricci_flow> --source ${PROJECT_SOURCE_DIR}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME browser_gallery COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
  endif()
  set_tests_properties(browser_gallery PROPERTIES SKIP_RETURN_CODE 77 LABELS "browser;program" TIMEOUT 180)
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

# The Python module (python/, label `python`): test/Ricci_flow/python/test_python.py with unittest,
# run by the module's interpreter with PYTHONPATH=<build>/python; `test_python` the generated meshes
# and the comparisons with the program, `test_python_corpus` corpus meshes. A visible skip (77)
# where the module is not built (no pybind11, numpy or python3-dev; RICCI_FLOW_BUILD_PYTHON=OFF).
if(TARGET ricci_flow AND RICCI_FLOW_PYTHON_FOUND)
  foreach(part core corpus)
    if(part STREQUAL "core")
      set(name test_python)
      set(labels "core;fast;python;program")
    else()
      set(name test_python_corpus)
      set(labels "corpus;slow;python;program")
    endif()
    add_test(NAME ${name}
             COMMAND ${RICCI_FLOW_MODULE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_python.py
                     --program $<TARGET_FILE:ricci_flow> --source ${PROJECT_SOURCE_DIR} --part ${part}
                     --build ${PROJECT_BINARY_DIR} --site ${RICCI_FLOW_PYTHON_INSTALL_DIR}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "${labels}"
                         ENVIRONMENT "PYTHONPATH=${RICCI_FLOW_PYTHON_DIR}")
  endforeach()
else()
  if(NOT RICCI_FLOW_PYTHON_MISSING)
    set(RICCI_FLOW_PYTHON_MISSING "the program ricci_flow")
  endif()
  foreach(name test_python test_python_corpus)
    add_test(NAME ${name} COMMAND sh -c "echo 'SKIP: the Python module is not built: ${RICCI_FLOW_PYTHON_MISSING} missing'; exit 77")
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "python")
  endforeach()
endif()
