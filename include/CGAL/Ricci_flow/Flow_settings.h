// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLOW_SETTINGS_H
#define CGAL_RICCI_FLOW_FLOW_SETTINGS_H

/// \file Flow_settings.h
/// The numerical settings of a flow, as the mesh-independent functions take them.

#include <CGAL/Ricci_flow/Conformal_scheme.h>
#include <CGAL/Ricci_flow/Deprecated_setting.h>
#include <CGAL/Ricci_flow/Sparse_symmetric_solver.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>

#include <CGAL/Ricci_flow/Flow_result.h>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The method that drives u to the target.
*/
enum class Flow_method
{
  NEWTON,        ///< Newton's method on the convex Ricci energy with the exact Hessian (default)
  GRADIENT_FLOW  ///< the paper's flow du/dt = k_target - k, linearly implicit time steps (for animation)
};

/*!
\ingroup PkgRicciFlowRef
The number type of a flow: u, the lengths, the angles, the curvature, the Newton solve and the
layout.
*/
enum class Precision
{
  DOUBLE, ///< IEEE double (default)
  /// IEEE binary128 in software (113-bit significand, machine epsilon 1.9e-34;
  /// `boost::multiprecision::cpp_bin_float_quad`), with exact predicates on its values: for maps
  /// that double precision cannot hold, such as the discrete Riemann map of a long thin disk, whose
  /// boundary crowds whole faces within 1e-14 of each other on the circle. Vertex scaling on the
  /// surface only (Newton, flips, cones, free, prescribed or cyclic boundary); about 200 times
  /// slower than `DOUBLE`
  QUAD
};

// (the implicit copy and assignment of Flow_settings touch the deprecated aliases: only a user's
// own use of an alias should warn)
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif

/*!
\ingroup PkgRicciFlowRef
Settings of a flow. The named parameters of `compute_ricci_flow()` fill this struct; the
mesh-independent overload takes it directly. Each field has the name of its named parameter, and
its default is written here only (`internal::flow_settings_from()` and the program start from
`Flow_settings()`). The fields of the old names (`method`, `max_iterations`, `max_seconds`,
`solver`, `flips`, `scheme`) are deprecated aliases (`Deprecated_setting`).
*/
struct Flow_settings
{
  Flow_method flow_method = Flow_method::NEWTON;  ///< Newton or the gradient flow (named parameter `flow_method`)
  double accuracy = 1e-10;                        ///< stop when max |k - k_target| <= accuracy (radians)
  std::size_t number_of_iterations = 0;           ///< the iteration cap; 0: 100 for Newton, 100000 for the gradient flow
  /// the wall-clock limit of the flow in seconds: 0 or +infinity for none (the default), otherwise
  /// positive; negative or NaN is `Status::INVALID_PARAMETER` (the convention of the cap and the
  /// deformation too)
  double maximum_running_time = std::numeric_limits<double>::infinity();
  /// time step of the gradient flow: each step solves (I + step H) du = step (k_target - k),
  /// the factor of (I + step H) being refreshed every 10 steps. Must be positive.
  double time_step = 0.5;
  /// the sparse solver (not owned); `nullptr`: a `Sparse_cholesky_solver` of the flow's own
  Sparse_symmetric_solver* sparse_solver = nullptr;
  /// `true`: intrinsic Delaunay flips inside the flow: the input metric is first flipped to its intrinsic
  /// Delaunay triangulation (Euclidean flips, which keep it), then every evaluation of k(u),
  /// line-search trial points included, flips the triangulation to the Delaunay triangulation of
  /// the metric at u (Ptolemy flips, exact Delaunay test; quads within 1e-12 of cocircular are
  /// ties and stay). Boundary edges are never flipped.
  /// `false` (the default for now): the triangulation is fixed, and a metric leaving it is
  /// `Status::TRIANGLE_INEQUALITY_VIOLATED`.
  bool edge_flips = false;
  /// with `edge_flips`, on a surface with boundary: `true` lets flips cross the boundary. The flow then
  /// runs on the symmetric double (the surface and its mirror glued along the boundary), from the
  /// first time a boundary edge ij of a face (i, j, k) is not Delaunay there (l_ik^2 + l_jk^2 <
  /// l_ij^2, the angle at k obtuse), with flips in mirror pairs, and the result is cut back to the
  /// surface (`Flow_geometry::symmetric_double`). A boundary triangle whose angle at k tends to pi
  /// then no longer stops the flow. With a cyclic boundary (the discrete Riemann map) the boundary
  /// rule measures each boundary segment in the double's metric: the mirror edge, or the segment
  /// through the kite of the one edge that crosses it; where the symmetry leaves stuck edges the
  /// flow evaluates the double's Delaunay metric (see `Flow_geometry::stuck_edges`). `false`
  /// (the default): boundary edges are never flipped.
  bool symmetric_double = false;
  /// keep the sequence of flips (`Flow_geometry::flip_sequence`; on the symmetric double
  /// `double_flip_sequence`, with its Euclidean suffix and Delaunay lengths where stuck edges
  /// remain), for the common subdivision (`compute_common_subdivision()`); named parameter `record_flips`
  bool record_flips = false;
  /// with `edge_flips`, on a surface whose flow never runs on the symmetric double (closed, or with
  /// boundary and without `symmetric_double`): `true` (the default) lets the flips make
  /// self-folded triangles (`Intrinsic_triangulation::is_self_folded_face()`), which the Delaunay
  /// triangulation of a metric with a sharp cone (angle below pi, one neighbour much closer than
  /// the others) needs; `false` refuses them, and such a metric stays on a non-Delaunay edge (the
  /// behaviour before this setting existed). The double never makes them: its mirror vertices
  /// would need a self-folded triangle that crosses the mirror, which its cut-back does not hold.
  /// Named parameter `self_folded_triangles`
  bool self_folded_triangles = true;
  /// intrinsic mollification (Sharp and Crane 2020) of inputs that are degenerate before any flow:
  /// with eps = `mollification` times the mean edge length, every edge length grows by
  /// delta = max(0, max over the corners of the faces of eps - (l_a + l_b - l_c)), the smallest
  /// common amount that makes every triangle inequality hold with margin eps. It changes the input
  /// metric (by delta, reported in `Flow_result::mollification_delta`, with the number of changed
  /// edges); 0 (the default) leaves the input alone.
  double mollification = 0.0;
  /// the discrete conformal scheme (`Conformal_scheme`; named parameter `conformal_scheme`).
  /// `VERTEX_SCALING` (the default) is the only one with `edge_flips` and with a cyclic boundary (the
  /// discrete Riemann map): the flow refuses both with a circle-packing scheme
  /// (`Status::INVALID_PARAMETER`). For Thurston's and the tangential packing every target is
  /// first checked against Thurston's single-vertex conditions (`Status::TARGET_NOT_FEASIBLE`).
  Conformal_scheme conformal_scheme = Conformal_scheme::VERTEX_SCALING;
  /// Thurston's packing only: r0_i = s times the smallest tangency radius (l_ij + l_ik - l_jk)/2
  /// over the faces (i, j, k) at i, with s = `thurston_radius_factor` in [1, sqrt 2] (1: nearly
  /// tangent circles, every Phi clamped to 0 on most meshes; sqrt 2: Phi = pi/2 on an equilateral
  /// mesh). Named parameter `thurston_radius_factor`.
  double thurston_radius_factor = 1.0;
  /// experimental, inversive distance and virtual radius only (`Status::INVALID_PARAMETER`
  /// otherwise): every evaluation of k(u) first flips the triangulation to the Delaunay
  /// triangulation of the current metric (Euclidean flips), and a new edge kl gets the coefficient
  /// eta'_kl = (l'^2 - eps r_k^2 - eps r_l^2) / (2 r_k r_l) from its current length l' and radii.
  /// This keeps the triangles from degenerating, but it changes the conformal structure (eta) as
  /// the flow goes, depending on the path (line-search trial points included): the result is not
  /// the packing of the input's conformal class. Named parameter `dynamic_flips`.
  bool dynamic_flips = false;
  /// the number type (`Precision`; named parameter `precision`). With `Precision::QUAD` the flow
  /// (internal/Extended_precision_flow.h) and the layout run in binary128; `compute_ricci_flow()`
  /// returns u and the lengths rounded to double, and `ricci_flow_parameterization()` the layout
  /// as pairs of doubles (`Parameterization_result::corner_uv_low`), whose exact sum is the
  /// layout that the injectivity checks test. Refused (`Status::INVALID_PARAMETER`) with the
  /// gradient flow, a circle-packing scheme, `symmetric_double`, `mollification` and `sparse_solver`.
  Precision precision = Precision::DOUBLE;
  /// the background geometry of the faces (named parameter `background_geometry`): `EUCLIDEAN`
  /// (default; everything above), `HYPERBOLIC` (vertex scaling sinh(l/2) = e^{(u_i+u_j)/2}
  /// sinh(l0/2), the input lengths read as hyperbolic lengths; Newton on the strictly convex
  /// energy or the gradient flow, hyperbolic Ptolemy flips with `edge_flips`; curvature and scale
  /// targets, Gauss-Bonnet with area, sum k = 2 pi chi + A); `SPHERICAL` is refused for now (its
  /// energy is not convex; genus 0 goes to the sphere by `uniformize_sphere()`). The hyperbolic
  /// flow runs vertex scaling in double precision, without symmetric double, mollification,
  /// recorded flips or cyclic boundary (`INVALID_PARAMETER` otherwise)
  Geometry geometry = Geometry::EUCLIDEAN;
  /// effective iteration cap
  std::size_t iteration_cap() const
  { return number_of_iterations != 0 ? number_of_iterations : (flow_method == Flow_method::NEWTON ? 100 : 100000); }
  /// the effective time limit: +infinity for none (`maximum_running_time` 0 or +infinity)
  double time_limit() const
  { return maximum_running_time == 0 ? std::numeric_limits<double>::infinity() : maximum_running_time; }

  /// \name Deprecated aliases (one release; read by `check_flow_settings()` only)
  /// @{
  [[deprecated("use flow_method")]] Deprecated_setting<Flow_method> method{flow_method};                 ///< `flow_method`
  [[deprecated("use number_of_iterations")]] Deprecated_setting<std::size_t> max_iterations{number_of_iterations}; ///< `number_of_iterations`
  [[deprecated("use maximum_running_time")]] Deprecated_setting<double> max_seconds{maximum_running_time}; ///< `maximum_running_time`
  [[deprecated("use sparse_solver")]] Deprecated_setting<Sparse_symmetric_solver*> solver{sparse_solver}; ///< `sparse_solver`
  [[deprecated("use edge_flips")]] Deprecated_setting<bool> flips{edge_flips};                           ///< `edge_flips`
  [[deprecated("use conformal_scheme")]] Deprecated_setting<Conformal_scheme> scheme{conformal_scheme};  ///< `conformal_scheme`
  /// @}
};

namespace internal {

/// moves a set alias into its field; false on a conflict (the field differs from its default and
/// from the alias)
template <class T>
bool resolve_alias(const Deprecated_setting<T>& alias, T& field, const T& default_value)
{
  if(!alias.is_set()) return true;
  if(!(field == default_value) && !(field == alias.value())) return false;
  field = alias.value();
  return true;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef
The one checker of the settings of a flow, which every entry point runs on its own copy: resolves
the deprecated aliases into the fields of the new names, then checks the accuracy (positive,
finite), the time limit (0, +infinity or positive), the mollification ([0, 1)), the time step of
the gradient flow (positive, finite), what binary128 runs (`Precision::QUAD`: Newton, vertex
scaling, no symmetric double, mollification or user solver) and the dynamic flips (not with
vertex scaling). Returns `Status::OK`, or `Status::INVALID_PARAMETER` with the reason in
`detail` (" (...)", to append to the status message). The rules of each scheme are checked by
the flow.
*/
inline Status check_flow_settings(Flow_settings& s, std::string& detail)
{
  const Flow_settings d;
  bool ok = internal::resolve_alias(s.method, s.flow_method, d.flow_method) &&
            internal::resolve_alias(s.max_iterations, s.number_of_iterations, d.number_of_iterations) &&
            internal::resolve_alias(s.max_seconds, s.maximum_running_time, d.maximum_running_time) &&
            internal::resolve_alias(s.solver, s.sparse_solver, d.sparse_solver) &&
            internal::resolve_alias(s.flips, s.edge_flips, d.edge_flips) &&
            internal::resolve_alias(s.scheme, s.conformal_scheme, d.conformal_scheme);
  if(!ok) {
    detail = " (a deprecated setting and its new name were both set, to different values)";
    return Status::INVALID_PARAMETER;
  }
  if(!(s.accuracy > 0) || !std::isfinite(s.accuracy) || !(s.maximum_running_time >= 0)) {
    detail = " (the accuracy must be positive and finite, the time limit positive, or 0 for none)";
    return Status::INVALID_PARAMETER;
  }
  if(!(s.mollification >= 0) || !(s.mollification < 1)) {
    detail = " (the mollification must be in [0, 1))";
    return Status::INVALID_PARAMETER;
  }
  if(s.flow_method == Flow_method::GRADIENT_FLOW && !(s.time_step > 0 && std::isfinite(s.time_step))) {
    detail = " (the time step must be positive and finite)";
    return Status::INVALID_PARAMETER;
  }
  if(s.precision != Precision::DOUBLE) {
    if(s.precision != Precision::QUAD) detail = " (unknown precision)";
    else if(s.flow_method != Flow_method::NEWTON) detail = " (Precision::QUAD runs Newton's method only, not the gradient flow)";
    else if(s.conformal_scheme != Conformal_scheme::VERTEX_SCALING)
      detail = " (Precision::QUAD runs vertex scaling only, not the circle-packing schemes)";
    else if(s.symmetric_double)
      detail = " (Precision::QUAD flips on the surface itself: the symmetric double (flips across the boundary) runs in double only)";
    else if(s.mollification > 0) detail = " (Precision::QUAD has no mollification: it is for inputs that are valid but need more digits)";
    else if(s.sparse_solver)
      detail = " (Precision::QUAD solves with its own extended-precision sparse LU, not a Sparse_symmetric_solver)";
    if(!detail.empty()) return Status::INVALID_PARAMETER;
  }
  if(s.dynamic_flips && s.conformal_scheme == Conformal_scheme::VERTEX_SCALING) {
    detail = " (dynamic flips are for inversive distance and virtual radius; vertex scaling flips with Flow_settings::edge_flips)";
    return Status::INVALID_PARAMETER;
  }
  return Status::OK;
}

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

/*!
\ingroup PkgRicciFlowRef
The type-erased visitor of the mesh-independent flow: empty functions are not called.
*/
struct Flow_callbacks
{
  std::function<void(const Flow_state&)> on_start;      ///< initial state
  std::function<bool(const Flow_state&)> on_iteration;  ///< after each step; false stops the flow
  std::function<void(const Flow_result&)> on_finish;    ///< at the end, also on failure
  std::function<void(const Flip_event&)> on_flip;       ///< after every intrinsic edge flip
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_SETTINGS_H
