// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_PARAMETERS_H
#define CGAL_RICCI_FLOW_PARAMETERS_H

/// \file parameters.h
/// Named parameters of the package: CGAL's own names where they fit, package-local names
/// for the rest, all chainable in one expression:
/// \code
/// namespace RF = CGAL::Ricci_flow;
/// RF::ricci_flow_parameterization(mesh,
///     RF::parameters::vertex_uv_map(uv).accuracy(1e-12).vertex_conformal_factor_map(u));
/// \endcode
/// CGAL 5.5 cannot register new names in its own `Named_function_parameters`, so the package
/// derives its own chainable pack from it; CGAL's lookup functions (`get_parameter`,
/// `choose_parameter`, `is_default_parameter`) work on it unchanged, and a plain CGAL pack
/// (`CGAL::parameters::vertex_point_map(vpm)`) is accepted as well.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Ricci_flow {

/// \ingroup PkgRicciFlowRef
/// how the boundary is treated by the mesh-level functions (named parameter `boundary_condition`)
enum class Boundary_condition
{
  FREE,                 ///< u = 0 on the boundary: boundary lengths are kept, the boundary shape is free (default)
  PRESCRIBED_CURVATURE, ///< the target curvature map gives the boundary geodesic curvature too
  /// the discrete Riemann map: boundary vertices concyclic (their curvature follows the final
  /// boundary lengths, see `make_riemann_map_target()`), solved as one Newton system
  CIRCLE,
  /// per vertex, either the scale u (where `scale_constraint_map` is `true`, value from
  /// `target_scale_map`, default 0) or the curvature (`target_curvature_map`, default 0)
  MIXED
};

/// \cond SKIP_IN_MANUAL
namespace internal_np {
enum target_curvature_map_t { target_curvature_map };
enum boundary_condition_t { boundary_condition };
enum flow_method_t { flow_method };
enum time_step_t { time_step };
enum vertex_conformal_factor_map_t { vertex_conformal_factor_map };
enum edge_length_map_t { edge_length_map };
enum vertex_uv_map_t { vertex_uv_map };
enum halfedge_uv_map_t { halfedge_uv_map };
enum allow_isolated_vertices_t { allow_isolated_vertices };
enum scale_constraint_map_t { scale_constraint_map };
enum target_scale_map_t { target_scale_map };
enum center_vertex_t { center_vertex };
enum anchor_vertex_t { anchor_vertex };
enum sparse_solver_t { sparse_solver };
enum edge_flips_t { edge_flips };
enum mollification_t { mollification };
enum symmetric_double_t { symmetric_double };
enum conformal_scheme_t { conformal_scheme };
enum thurston_radius_factor_t { thurston_radius_factor };
enum dynamic_flips_t { dynamic_flips };
enum record_flips_t { record_flips };
enum self_folded_triangles_t { self_folded_triangles };
enum precision_t { precision };
enum background_geometry_t { background_geometry };
} // namespace internal_np
/// \endcond

/*!
\ingroup PkgRicciFlowRef
The chainable named-parameter pack of the package. Users build it with the free functions of
`CGAL::Ricci_flow::parameters` and chain further names with member calls.

Each name below is both a free function of `CGAL::Ricci_flow::parameters` and a member function
of this pack, taking the value by const reference and returning the extended pack: CGAL's own
names `vertex_point_map`, `vertex_index_map`, `number_of_iterations`, `accuracy`,
`maximum_running_time` and `visitor` (the same tags as CGAL's, so that plain CGAL packs work
too), and the package's names `target_curvature_map`, `boundary_condition`, `flow_method`,
`time_step`, `vertex_conformal_factor_map`, `edge_length_map`, `vertex_uv_map`,
`halfedge_uv_map` and `allow_isolated_vertices`. Which function reads which name, with the types,
defaults and units, is documented with each function.
*/
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_base; ///< the CGAL pack this one extends
  typedef Named_parameters<T, Tag, Base> self;                      ///< this type
  Named_parameters() : Cgal_base() {}                                ///< an empty pack
  Named_parameters(const T& v) : Cgal_base(v) {}                     ///< a pack holding `v` under `Tag`
  Named_parameters(const T& v, const Base& b) : Cgal_base(v, b) {}   ///< `v` under `Tag`, chained in front of `b`

  /// \cond SKIP_IN_MANUAL

#define CGAL_RICCI_FLOW_PARAMETER(TAGNS, TAG, NAME)                         \
  template <typename K>                                                     \
  Named_parameters<K, TAGNS::TAG, self> NAME(const K& k) const              \
  { return Named_parameters<K, TAGNS::TAG, self>(k, *this); }
#include <CGAL/Ricci_flow/internal/parameters_list.h>
#undef CGAL_RICCI_FLOW_PARAMETER
  /// \endcond
};

/// The free functions that start a pack of named parameters, one per name listed with
/// `Named_parameters`, and `default_values()`.
namespace parameters {

/// the type of an empty pack (CGAL's)
typedef CGAL::parameters::Default_named_parameters Default_named_parameters;

/// the empty pack
inline Named_parameters<bool, CGAL::internal_np::all_default_t> default_values()
{ return Named_parameters<bool, CGAL::internal_np::all_default_t>(); }

/// \cond SKIP_IN_MANUAL
#define CGAL_RICCI_FLOW_PARAMETER(TAGNS, TAG, NAME)                         \
  template <typename K>                                                     \
  Named_parameters<K, TAGNS::TAG> NAME(const K& k)                          \
  { return Named_parameters<K, TAGNS::TAG>(k); }
#include <CGAL/Ricci_flow/internal/parameters_list.h>
#undef CGAL_RICCI_FLOW_PARAMETER
/// \endcond

} // namespace parameters
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_PARAMETERS_H
