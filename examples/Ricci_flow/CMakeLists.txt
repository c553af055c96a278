# Example programs: one per task, plus the main command-line program `ricci_flow`.
set(RICCI_FLOW_EXAMPLES
  flatten_surface_mesh
  flatten_polyhedron
  flatten_with_external_point_map
  flatten_with_cones
  record_gradient_flow
  riemann_map
  convex_cap
  circle_packing
  deformation_sequence
  hyperbolic_flips
  closed_surfaces)
foreach(ex ${RICCI_FLOW_EXAMPLES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    add_executable(${ex} ${ex}.cpp)
    target_link_libraries(${ex} PRIVATE Ricci_flow_programs)
    target_compile_definitions(${ex} PRIVATE RICCI_FLOW_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endif()
endforeach()

# The command-line program: one source file per command (ricci_flow/), CLI11 for the command line,
# nlohmann-json for the reports; the version comes from project() through a configured header.
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
configure_file(${PROJECT_SOURCE_DIR}/cmake/ricci_flow_version.h.in ${PROJECT_BINARY_DIR}/generated/ricci_flow_version.h @ONLY)
# the commands, built once for the program and the Python module (python/, which runs them in
# memory): a static library of position-independent code
add_library(ricci_flow_commands STATIC
  ricci_flow/program.cpp ricci_flow/disk.cpp ricci_flow/cap.cpp ricci_flow/deform.cpp
  ricci_flow/uniformize.cpp ricci_flow/batch.cpp ricci_flow/visual_outputs.cpp ricci_flow/gallery.cpp)
set_target_properties(ricci_flow_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)
# the gallery finds the bundled meshes and node_modules/three of the source tree (or --data, --three)
set_source_files_properties(ricci_flow/gallery.cpp PROPERTIES COMPILE_DEFINITIONS RICCI_FLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ricci_flow_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ricci_flow ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(ricci_flow_commands PUBLIC Ricci_flow_programs CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(ricci_flow ricci_flow/main.cpp)
target_link_libraries(ricci_flow PRIVATE ricci_flow_commands)
install(TARGETS ricci_flow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
