// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLOW_TARGET_H
#define CGAL_RICCI_FLOW_FLOW_TARGET_H

/// \file Flow_target.h
/// Per-vertex targets of a flow: a curvature to reach, or a conformal factor to keep.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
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
  enum class Kind : unsigned char
  {
    CURVATURE, ///< the curvature `value[v]`
    SCALE,     ///< the conformal factor: u_v stays at `value[v]`
    /// boundary vertex of the discrete Riemann map: its curvature follows the current lengths,
    /// arcsin(l_{v-1,v}/2R) + arcsin(l_{v,v+1}/2R) with R the radius of the circle through the
    /// boundary (sum over the boundary edges of 2 arcsin(l_e/2R) = 2 pi); `value[v]` is unused
    CYCLIC
  };
  std::vector<Kind> kind;     ///< per intrinsic vertex
  std::vector<double> value;  ///< curvature or conformal factor, per intrinsic vertex
  /// Riemann map normalisation: the vertex sent to the centre of the unit disk (`null()`: the
  /// interior vertex farthest from the boundary in edge hops, the smallest index on ties)
  Intrinsic_triangulation::Index center_vertex = Intrinsic_triangulation::null();
  /// Riemann map normalisation: the boundary vertex sent to angle 0 (`null()`: the boundary vertex
  /// with the smallest input index)
  Intrinsic_triangulation::Index anchor_vertex = Intrinsic_triangulation::null();
  /// true if some vertex is `CYCLIC`
  bool has_cyclic_boundary() const
  { for(Kind k : kind) if(k == Kind::CYCLIC) return true; return false; }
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
The discrete Riemann map of a disk: `interior_curvature[v]` (0 if empty: flat) inside, `CYCLIC`
on the boundary. The map is unique up to scale and the automorphisms of the disk; the
parameterization normalises it (unit circle, `center_vertex` at 0, `anchor_vertex` at angle 0).
*/
inline Flow_target make_riemann_map_target(const Intrinsic_triangulation& itr,
                                           const std::vector<double>& interior_curvature = std::vector<double>())
{
  Flow_target t = make_free_boundary_target(itr, interior_curvature);
  for(std::size_t v = 0; v < t.kind.size(); ++v)
    if(itr.is_boundary_vertex(Intrinsic_triangulation::Index(v))) { t.kind[v] = Flow_target::Kind::CYCLIC; t.value[v] = 0; }
  return t;
}

/*!
\ingroup PkgRicciFlowRef
A map onto a polygon: every vertex has a curvature target. At the boundary vertices of `corners`
(pairs of an intrinsic vertex and its interior corner angle in radians) the boundary curvature is
pi - angle, at the other boundary vertices 0 (straight sides), and `interior_curvature[v]` (0 if
the vector is empty: flat) inside. The layout of the flat result is a polygon with these corner
angles, unique up to similarity; its side lengths follow from the conformal structure (for a
rectangle, the ratio of its sides is the conformal modulus of the disk with the four corners).

The angles must satisfy Gauss-Bonnet, sum over the corners of (pi - angle) plus the interior
targets = 2 pi (for a polygon without cones: the angle sum of a Euclidean polygon, (n - 2) pi),
else `check_target()` answers `Status::GAUSS_BONNET_VIOLATED`; and each angle must be in
(0, 2 pi). Corners this function cannot honour are marked so that `check_target()` refuses the
target: a corner angle outside (0, 2 pi) or not finite, a corner that is not a boundary vertex,
or a vertex given twice gets a NaN target (`Status::TARGET_CURVATURE_OUT_OF_BOUNDS`); a vertex
index out of range empties the target (`Status::INVALID_PARAMETER`).
*/
inline Flow_target make_polygon_target(const Intrinsic_triangulation& itr,
                                       const std::vector<std::pair<Intrinsic_triangulation::Index, double> >& corners,
                                       const std::vector<double>& interior_curvature = std::vector<double>())
{
  const double pi = internal::pi_of<double>();
  const std::size_t n = itr.number_of_vertices();
  std::vector<double> k(n, 0.0);
  for(std::size_t v = 0; v < n; ++v)
    if(!itr.is_boundary_vertex(Intrinsic_triangulation::Index(v)) && !interior_curvature.empty()) k[v] = interior_curvature[v];
  std::vector<char> seen(n, 0);
  for(const auto& c : corners) {
    if(c.first >= n) return Flow_target();
    const bool ok = itr.is_boundary_vertex(c.first) && !seen[c.first] && std::isfinite(c.second) &&
                    c.second > 0 && c.second < 2 * pi;
    k[c.first] = ok ? pi - c.second : std::numeric_limits<double>::quiet_NaN();
    seen[c.first] = 1;
  }
  return make_curvature_target(itr, k);
}

/*!
\ingroup PkgRicciFlowRef
A map onto a rectangle: `make_polygon_target()` with the four boundary vertices `corners` (in
any order) at angle pi/2 and a flat interior. Along the boundary loop, the sides between
consecutive corners become the four sides of the rectangle.
*/
inline Flow_target make_rectangle_target(const Intrinsic_triangulation& itr,
                                         const std::array<Intrinsic_triangulation::Index, 4>& corners)
{
  const double half_pi = internal::half_pi_of<double>();
  std::vector<std::pair<Intrinsic_triangulation::Index, double> > c;
  for(Intrinsic_triangulation::Index v : corners) c.emplace_back(v, half_pi);
  return make_polygon_target(itr, c);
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
  const double pi = internal::pi_of<double>();
  std::size_t cyclic = 0;
  for(std::size_t v = 0; v < n; ++v) {
    if(target.kind[v] != Flow_target::Kind::CYCLIC) continue;
    if(!itr.is_boundary_vertex(Intrinsic_triangulation::Index(v)))
      return say(Status::INVALID_PARAMETER, " (vertex " + std::to_string(v) + ": a CYCLIC target needs a boundary vertex)");
    ++cyclic;
  }
  if(cyclic > 0) {
    // the cyclic rule is for one whole boundary loop of a disk, with curvature targets inside
    const std::vector<std::vector<Intrinsic_triangulation::Index> > loops = itr.boundary_loops();
    if(loops.size() != 1 || itr.euler_characteristic() != 1)
      return say(Status::WRONG_TOPOLOGY, " (the discrete Riemann map needs a topological disk)");
    if(cyclic != loops[0].size())
      return say(Status::INVALID_PARAMETER, " (a CYCLIC target must cover the whole boundary loop)");
    if(loops[0].size() < 3)
      return say(Status::WRONG_TOPOLOGY, " (the boundary needs at least 3 vertices)");
    for(std::size_t v = 0; v < n; ++v)
      if(target.kind[v] == Flow_target::Kind::SCALE)
        return say(Status::INVALID_PARAMETER, " (a CYCLIC boundary cannot be combined with SCALE targets)");
    const Intrinsic_triangulation::Index cv = target.center_vertex, av = target.anchor_vertex;
    if(cv != Intrinsic_triangulation::null() && (cv >= n || itr.is_boundary_vertex(cv)))
      return say(Status::INVALID_PARAMETER, " (the centre vertex must be an interior vertex)");
    if(av != Intrinsic_triangulation::null() && (av >= n || !itr.is_boundary_vertex(av)))
      return say(Status::INVALID_PARAMETER, " (the anchor vertex must be a boundary vertex)");
  }
  for(std::size_t v = 0; v < n; ++v) {
    const double k = target.value[v];
    if(!std::isfinite(k)) return say(Status::TARGET_CURVATURE_OUT_OF_BOUNDS, " (vertex " + std::to_string(v) + ": not finite)");
    if(target.kind[v] == Flow_target::Kind::SCALE) { all_curvature = false; continue; }
    if(target.kind[v] == Flow_target::Kind::CYCLIC) { sum += 2 * pi / double(cyclic); continue; } // they sum to 2 pi
    const bool boundary = itr.is_boundary_vertex(Intrinsic_triangulation::Index(v));
    if(!(k < (boundary ? pi : 2 * pi)))
      return say(Status::TARGET_CURVATURE_OUT_OF_BOUNDS,
                 " (vertex " + std::to_string(v) + (boundary ? ": boundary target must be below pi)" : ": interior target must be below 2 pi)"));
    sum += k; sum_abs += std::abs(k);
  }
  if(all_curvature) {
    const double expected = 2 * pi * double(itr.euler_characteristic());
    const double slack = tolerance + internal::Tolerances::target_slack_ulps * std::numeric_limits<double>::epsilon() * (sum_abs + std::abs(expected));
    if(!(std::abs(sum - expected) <= slack))
      return say(Status::GAUSS_BONNET_VIOLATED, " (sum of targets " + std::to_string(sum) + ", 2 pi chi = " + std::to_string(expected) + ")");
  }
  if(message) *message = status_message(Status::OK);
  return Status::OK;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_TARGET_H
