// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// The list of named parameters of the package (X-macro, no include guard on purpose).
// CGAL's own names first (same tags as CGAL, so CGAL packs work too), then package-local ones.
CGAL_RICCI_FLOW_PARAMETER(CGAL::internal_np, vertex_point_t, vertex_point_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::internal_np, vertex_index_t, vertex_index_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::internal_np, number_of_iterations_t, number_of_iterations)
CGAL_RICCI_FLOW_PARAMETER(CGAL::internal_np, accuracy_t, accuracy)
CGAL_RICCI_FLOW_PARAMETER(CGAL::internal_np, maximum_running_time_t, maximum_running_time)
CGAL_RICCI_FLOW_PARAMETER(CGAL::internal_np, visitor_t, visitor)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, target_curvature_map_t, target_curvature_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, boundary_condition_t, boundary_condition)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, flow_method_t, flow_method)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, time_step_t, time_step)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, vertex_conformal_factor_map_t, vertex_conformal_factor_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, edge_length_map_t, edge_length_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, vertex_uv_map_t, vertex_uv_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, halfedge_uv_map_t, halfedge_uv_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, allow_isolated_vertices_t, allow_isolated_vertices)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, scale_constraint_map_t, scale_constraint_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, target_scale_map_t, target_scale_map)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, center_vertex_t, center_vertex)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, anchor_vertex_t, anchor_vertex)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, sparse_solver_t, sparse_solver)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, edge_flips_t, edge_flips)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, mollification_t, mollification)
CGAL_RICCI_FLOW_PARAMETER(CGAL::Ricci_flow::internal_np, symmetric_double_t, symmetric_double)
