// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_CONFORMAL_SCHEME_H
#define CGAL_RICCI_FLOW_CONFORMAL_SCHEME_H

/// \file Conformal_scheme.h
/// The discrete conformal schemes of the unified Euclidean Ricci flow.

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

The discrete conformal scheme of a Euclidean flow: how the edge lengths depend on the
conformal factors u (Zhang, Guo, Zeng, Luo, Yau, Gu, <i>The unified discrete surface Ricci
flow</i>, 2014). With a radius r_i = r0_i exp(u_i) per vertex, every scheme but vertex scaling
has the lengths l_ij^2 = eps r_i^2 + eps r_j^2 + 2 eta_ij r_i r_j with a fixed eta_ij per edge
(the conformal structure: the flow changes only u). u = 0 is the initial metric.

The circle-packing schemes have one radius per vertex, which cannot reproduce the lengths of an
irregular mesh in general: Thurston's and the tangential packing start from lengths near the
input's (`Flow_result::initial_length_deviation`), and the flow uniformizes that nearby conformal
structure. Inversive distance and virtual radius reproduce the input exactly at u = 0.
*/
enum class Conformal_scheme
{
  /// l_ij = exp((u_i + u_j)/2) l0_ij (the discrete Yamabe flow; the default). The only scheme
  /// with intrinsic Delaunay (Ptolemy) flips and the discrete Riemann map.
  VERTEX_SCALING,
  /// Thurston's circle packing: eps = 1, eta_ij = cos Phi_ij with the intersection angle Phi_ij in
  /// [0, pi/2]. r0_i = s times the smallest tangency radius (l_ij + l_ik - l_jk)/2 over the faces
  /// (i, j, k) at i, s = `Flow_settings::thurston_radius_factor` in [1, sqrt 2]; Phi_ij from the
  /// cosine law of r0_i, r0_j, l0_ij, clamped into [0, pi/2] (`Flow_result::clamped_edges`).
  /// Every u gives valid triangles and a strictly convex energy (Thurston; Chow and Luo 2003).
  THURSTON,
  /// the tangential circle packing: eps = 1, eta = 1 (neighbouring circles touch); r0_i is the
  /// smallest tangency radius at i (Thurston's formula with s = 1).
  TANGENTIAL,
  /// the inversive distance circle packing: eps = 1, r0_i = one third of the shortest edge at i
  /// (disjoint circles), eta_ij = (l0_ij^2 - r0_i^2 - r0_j^2)/(2 r0_i r0_j) (the inversive
  /// distance, > 1): u = 0 reproduces the input. Faces can become invalid during the flow.
  INVERSIVE_DISTANCE,
  /// the virtual radius circle packing: eps = -1 (imaginary circles), r0_i = the mean edge length
  /// of the triangulation at every vertex, eta_ij = (l0_ij^2 + r0_i^2 + r0_j^2)/(2 r0_i r0_j)
  /// (>= 1): u = 0 reproduces the input. Faces can become invalid, and the Hessian need not be
  /// positive definite away from u = 0 (Newton then fails with `Status::SOLVER_FAILED`).
  VIRTUAL_RADIUS
};

/*!
\ingroup PkgRicciFlowRef
The scheme's name in the reports of the programs: `"vertex_scaling"`, `"thurston"`,
`"tangential"`, `"inversive"` or `"virtual"`.
*/
inline const char* conformal_scheme_name(Conformal_scheme s)
{
  switch(s)
  {
    case Conformal_scheme::VERTEX_SCALING: return "vertex_scaling";
    case Conformal_scheme::THURSTON: return "thurston";
    case Conformal_scheme::TANGENTIAL: return "tangential";
    case Conformal_scheme::INVERSIVE_DISTANCE: return "inversive";
    case Conformal_scheme::VIRTUAL_RADIUS: return "virtual";
  }
  return "unknown"; // not reached for valid enumerators
}

/*!
\ingroup PkgRicciFlowRef
true for Thurston's and the tangential circle packing: intersection angles in [0, pi/2], every u
valid, strictly convex energy, and Thurston's feasibility conditions on the targets.
*/
inline bool is_thurston_type(Conformal_scheme s)
{ return s == Conformal_scheme::THURSTON || s == Conformal_scheme::TANGENTIAL; }

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_CONFORMAL_SCHEME_H
