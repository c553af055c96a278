// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLOW_TARGET_H
#define CGAL_RICCI_FLOW_FLOW_TARGET_H

/// \file Flow_target.h
/// Per-vertex targets of a flow: a curvature to reach, or a conformal factor to keep.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

What the flow prescribes at each vertex of an intrinsic triangulation: either its curvature
(`Kind::CURVATURE`: 2 pi minus the angle sum inside, pi minus the angle sum on the boundary) or its
conformal factor (`Kind::SCALE`, a Dirichlet condition: u_v stays at `value[v]`).

Common targets:
- free boundary: `SCALE` 0 on the boundary (its lengths are kept), `CURVATURE` 0 (flat) or a cone
  angle inside: `make_free_boundary_target()`;
- prescribed curvature everywhere (cones, boundary geodesic curvature, closed surfaces):
  `make_curvature_target()`; the values must then satisfy Gauss-Bonnet.
*/
struct Flow_target
{
  /// what is prescribed at a vertex
  enum class Kind : unsigned char { CURVATURE, SCALE };
  std::vector<Kind> kind;     ///< per intrinsic vertex
  std::vector<double> value;  ///< curvature or conformal factor, per intrinsic vertex
  /// number of vertices with a curvature target
  std::size_t number_of_curvature_targets() const
  { std::size_t n = 0; for(Kind k : kind) n += (k == Kind::CURVATURE); return n; }
};

/*!
\ingroup PkgRicciFlowRef
Free boundary: u = 0 on every boundary vertex, and `interior_curvature[v]` (0 if the vector is
empty: flat) at every interior vertex. `interior_curvature` is indexed by intrinsic vertex.
*/
inline Flow_target make_free_boundary_target(const Intrinsic_triangulation& itr,
                                             const std::vector<double>& interior_curvature = std::vector<double>())
{
  Flow_target t;
  const std::size_t n = itr.number_of_vertices();
  t.kind.resize(n); t.value.resize(n);
  for(std::size_t v = 0; v < n; ++v) {
    if(itr.is_boundary_vertex(Intrinsic_triangulation::Index(v))) { t.kind[v] = Flow_target::Kind::SCALE; t.value[v] = 0; }
    else { t.kind[v] = Flow_target::Kind::CURVATURE; t.value[v] = interior_curvature.empty() ? 0.0 : interior_curvature[v]; }
  }
  return t;
}

/*!
\ingroup PkgRicciFlowRef
Curvature prescribed at every vertex (boundary vertices included), indexed by intrinsic vertex.
*/
inline Flow_target make_curvature_target(const Intrinsic_triangulation& itr, const std::vector<double>& curvature)
{
  Flow_target t;
  t.kind.assign(itr.number_of_vertices(), Flow_target::Kind::CURVATURE);
  t.value = curvature;
  t.value.resize(itr.number_of_vertices(), 0.0);
  return t;
}

/*!
\ingroup PkgRicciFlowRef

checks a target before any flow: one entry per vertex; finite values; curvature targets below
2 pi at interior vertices and below pi at boundary vertices (the single-vertex existence bounds);
and, when no vertex has a `SCALE` condition, Gauss-Bonnet: |sum k - 2 pi chi| <= `tolerance`
(plus 64 ulps of sum |k|).

\return `Status::OK`, `Status::INVALID_PARAMETER` (wrong size), `Status::TARGET_CURVATURE_OUT_OF_BOUNDS`
or `Status::GAUSS_BONNET_VIOLATED`; `message` names the first offending vertex (intrinsic index).
*/
inline Status check_target(const Intrinsic_triangulation& itr, const Flow_target& target,
                           double tolerance, std::string* message = nullptr)
{
  const std::size_t n = itr.number_of_vertices();
  auto say = [&](Status s, const std::string& detail) { if(message) *message = std::string(status_message(s)) + detail; return s; };
  if(target.kind.size() != n || target.value.size() != n)
    return say(Status::INVALID_PARAMETER, " (the target has the wrong number of vertices)");
  bool all_curvature = true;
  double sum = 0, sum_abs = 0;
  const double pi = 3.14159265358979323846;
  for(std::size_t v = 0; v < n; ++v) {
    const double k = target.value[v];
    if(!std::isfinite(k)) return say(Status::TARGET_CURVATURE_OUT_OF_BOUNDS, " (vertex " + std::to_string(v) + ": not finite)");
    if(target.kind[v] == Flow_target::Kind::SCALE) { all_curvature = false; continue; }
    const bool boundary = itr.is_boundary_vertex(Intrinsic_triangulation::Index(v));
    if(!(k < (boundary ? pi : 2 * pi)))
      return say(Status::TARGET_CURVATURE_OUT_OF_BOUNDS,
                 " (vertex " + std::to_string(v) + (boundary ? ": boundary target must be below pi)" : ": interior target must be below 2 pi)"));
    sum += k; sum_abs += std::abs(k);
  }
  if(all_curvature) {
    const double expected = 2 * pi * double(itr.euler_characteristic());
    const double slack = tolerance + 64 * 2.220446049250313e-16 * (sum_abs + std::abs(expected));
    if(!(std::abs(sum - expected) <= slack))
      return say(Status::GAUSS_BONNET_VIOLATED, " (sum of targets " + std::to_string(sum) + ", 2 pi chi = " + std::to_string(expected) + ")");
  }
  if(message) *message = status_message(Status::OK);
  return Status::OK;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_TARGET_H
