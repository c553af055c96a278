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
  hyperbolic_flips)
foreach(ex ${RICCI_FLOW_EXAMPLES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    add_executable(${ex} ${ex}.cpp)
    target_link_libraries(${ex} PRIVATE Ricci_flow_programs)
    target_compile_definitions(${ex} PRIVATE RICCI_FLOW_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endif()
endforeach()

add_executable(ricci_flow ricci_flow.cpp)
target_link_libraries(ricci_flow PRIVATE Ricci_flow_programs)
