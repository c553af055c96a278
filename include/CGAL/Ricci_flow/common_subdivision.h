// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
#define CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H

/// \file common_subdivision.h
/// The common subdivision of an input triangulation and of the triangulation that flips made of
/// it (Euclidean flips, then Ptolemy flips), with the exact correspondence of the two metrics.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

The common subdivision of two triangulations of the same surface with the same vertices: the input
T0 and the triangulation T that `Intrinsic_triangulation::flip_edge()` made of it. Its polygons are
the connected pieces of (face of T0) ∩ (face of T); its vertices are the vertices of T0 (which are
those of T) and the crossing points of T0's edges with T's edges.

<b>Geometry.</b> The flips are Ptolemy flips and the final metric is a vertex scaling, so the
correspondence is the discrete conformal map of Bobenko, Pinkall and Springborn: every Euclidean
triangle (of T0 with T0's lengths, of T with its final lengths) is the Klein model of an ideal
hyperbolic triangle inscribed in its circumcircle, glued to its neighbours by the identity of the
shared segments; the edges of T and of T0 are hyperbolic geodesics, straight in every such chart.
The map from T0 to T is projective on every polygon, so the polygons are convex in both charts and
are given by their vertices. A crossing of the T0 edge from R to L (R on the right of the T edge)
with the T edge from k to l lies at the parameters
  t/(1-t) = (lambda_Rk lambda_Rl) / (lambda_Lk lambda_Ll)   (along RL from R, T0's chart),
  tau/(1-tau) = (lambda_kR lambda_kL) / (lambda_lR lambda_lL) e^{u_k - u_l}   (along kl from k, T's final chart),
where the lambda are T0's Penner lengths between the vertices of the strip of T0 triangles that kl
crosses (computed by Ptolemy's relation along the strip, no cancellation) and e^{u_v} is the scale
factor of vertex v (final length / Ptolemy length of T0's metric = e^{(u_i+u_j)/2}).

<b>Barycentric coordinates.</b> `t0_barycentric[k]` is the weight of corner k (vertex
`T0.origin(3 f + k)`) of the T0 face f; `t_barycentric[k]` that of corner k of the T face. They
are linear in the face's Euclidean chart (T0's lengths, resp. T's final lengths), so interpolating
the input's 3D positions with `t0_barycentric` and a planar layout of T with `t_barycentric` gives
the exact images of every subdivision vertex. Inside a polygon the exact map is projective; linear
interpolation over a triangulated polygon is an approximation of it.

<b>Euclidean prefix.</b> When the first flips are Euclidean (`compute_common_subdivision()` with
`euclidean_prefix` > 0, as the flow records them: T0' = the intrinsic Delaunay triangulation of
T0's metric, then Ptolemy flips of T0''s lengths), the correspondence is the identity of the flat
surface from T0 to T0' (T0's edges are straight in T0''s Euclidean charts), then the map above
from T0' to T. It is projective on every piece of (face of T0) ∩ (face of T0') ∩ (face of T):
the polygons are these pieces, convex in both charts. T0's edges bend where they cross an edge
of T0' (in T's chart) and T's edges where they cross an edge of T0' (in T0's chart), so these
crossings are vertices too: a vertex is then a vertex of T0, a crossing of a T0 edge and a T edge
(inside a face of T0'), of a T0 edge and a T0' edge (`t_edge` is `null()` unless that T0' edge is
an edge of T), or of a T0' edge and a T edge (`t0_edge` is `null()` unless that T0' edge is an
edge of T0); `intermediate_edge` is the T0' edge of the last two kinds.
*/
struct Common_subdivision
{
  typedef Intrinsic_triangulation::Index Index; ///< index type

  /// a vertex of the subdivision
  struct Vertex
  {
    Index t0_face;                        ///< a face of T0 containing the vertex
    std::array<double, 3> t0_barycentric; ///< its barycentric coordinates there (T0's metric)
    Index t_face;                         ///< a face of T containing the vertex
    std::array<double, 3> t_barycentric;  ///< its barycentric coordinates there (final metric)
    Index t0_vertex;                      ///< the vertex of T0 (= of T), or `null()` for a crossing
    Index t0_edge;                        ///< for a crossing: the edge of T0, else `null()`
    Index t_edge;                         ///< for a crossing: the edge of T, else `null()`
    /// with a Euclidean prefix: the edge of T0' the vertex lies on (a crossing with a T0 or a T edge), else `null()`
    Index intermediate_edge = Intrinsic_triangulation::null();
  };

  /// a polygon: a convex piece of one face of T0 and one face of T
  struct Polygon
  {
    Index t0_face;                                      ///< the face of T0 containing it
    Index t_face;                                       ///< the face of T containing it
    std::vector<Index> vertices;                        ///< its vertices, counter-clockwise
    std::vector<std::array<double, 3> > t0_barycentric; ///< per corner, in `t0_face`
    std::vector<std::array<double, 3> > t_barycentric;  ///< per corner, in `t_face`
  };

  std::vector<Vertex> vertices;       ///< the T0 vertices first (in T0's order), then the crossings, edge of T by edge of T
  std::vector<Polygon> polygons;      ///< grouped by face of T (by face of T0' with a Euclidean prefix)
  std::vector<Index> t0_vertex_map;   ///< T0 vertex -> subdivision vertex (the identity, by the order above)
  Intrinsic_triangulation t;          ///< T: T0 after the flips
  /// T's edge lengths in T0's conformal metric (Ptolemy flips of T0's lengths); with a Euclidean
  /// prefix, in the conformal metric of T0' (Ptolemy flips of the lengths of `intermediate`)
  std::vector<double> ptolemy_lengths;
  std::vector<int> normal_coordinates;///< per edge of T: crossings with T0's edges, -1 for an edge of T0
  /// with a Euclidean prefix: T0', T0 after the Euclidean flips, with its (Euclidean) lengths; else empty
  Intrinsic_triangulation intermediate;
  std::size_t euclidean_prefix = 0;   ///< the number of Euclidean flips the subdivision was computed with
  /// diagnostics: max relative deviation of a T edge's Ptolemy length recomputed across its strip
  double max_strip_length_error = 0;
  /// diagnostics: max deviation |u(corner) - u(vertex)| of the scale factors: 0 iff the final
  /// lengths are exactly a vertex scaling of `ptolemy_lengths`
  double max_scale_factor_spread = 0;
  /// diagnostics, with a Euclidean prefix: max deviation of T0-barycentric coordinates recomputed by
  /// the isometries of the pieces of T0 ∩ T0' from those the vertices get on their edges
  double max_correspondence_error = 0;
  /// diagnostics, with a Euclidean prefix: max deviation of T-barycentric coordinates recomputed by
  /// the projective maps of the pieces of T0' ∩ T (from the light-cone vectors of the vertices)
  /// from those of the Ptolemy part's crossings and vertices
  double max_projective_map_error = 0;
  /// T's lengths in the final metric: `final_lengths`, or with a Euclidean suffix those its flips give
  std::vector<double> lengths;
  std::size_t euclidean_suffix = 0;   ///< the number of Euclidean flips of the final metric the subdivision ended with
  /// diagnostics, with a Euclidean suffix: max deviation of the T0 coordinates that the projective
  /// maps of the two polygons on either side of a cut polygon side give its new vertex (in the same
  /// face of T0: its barycentric coordinates; across an edge of T0: its parameter along it)
  double max_suffix_map_error = 0;
};

} // namespace Ricci_flow
} // namespace CGAL

// the parts of the implementation (they use Common_subdivision)
#include <CGAL/Ricci_flow/internal/subdivision/charts.h>
#include <CGAL/Ricci_flow/internal/subdivision/ptolemy_core.h>
#include <CGAL/Ricci_flow/internal/subdivision/euclidean_prefix.h>
#include <CGAL/Ricci_flow/internal/subdivision/euclidean_suffix.h>
#include <CGAL/Ricci_flow/internal/subdivision/double.h>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
computes the common subdivision of `t0` and of T = `t0` after the flips `flip_sequence` (edge
indices, in order, each a successful `Intrinsic_triangulation::flip_edge()`), for the final metric
`final_lengths` on T (per edge of T). T0's metric is `t0.length()`. Closed triangulations and
triangulations with boundary are accepted.

The first `euclidean_prefix` flips are Euclidean (`Flip_rule::EUCLIDEAN` of T0's metric, which
they keep: they lead to T0'), the others Ptolemy flips of T0''s lengths; `final_lengths` is a
vertex scaling of the lengths these give. The default, 0, is a sequence of Ptolemy flips of T0's
lengths. The last `euclidean_suffix` flips (default 0) are Euclidean flips of the final metric:
`final_lengths` is then the final metric on the triangulation T_D before them, they keep it and
lead to T, whose lengths are `out.lengths`. A run of flips of one edge counts as one Euclidean
flip if its length is odd (an undo of a flip is three more flips), as a relabelling if it is even.
The correspondence is the one above from T0 to T_D, then the identity of the flat surface: T's
new edges are straight in the charts of T_D's faces, T0's edges bend on T_D's edges, and the
polygons are the pieces of (face of T0) ∩ (face of T_D) ∩ (face of T) (with a prefix, of T0' too).
A vertex can then also be a crossing of a T0 edge or of a T edge with an edge of T_D that T does
not have (`t0_edge` resp. `t_edge` set, the other `null()`; T_D's edges are not recorded), and
`normal_coordinates` counts the crossings of T's edges with T0's; `ptolemy_lengths` of a flipped
edge is the Ptolemy length of the flip. A flow run with `Flow_settings::flips` and `record_flips` gives such a sequence:
`Flow_geometry::flip_sequence`, `Flow_geometry::euclidean_flips` and `Flow_geometry::lengths`.

\return `Status::OK`; `Status::INVALID_PARAMETER` (and `*message` says why) if `final_lengths`
has the wrong size or a non-positive length, if `euclidean_prefix` and `euclidean_suffix` exceed
the sequence, if a flip of the sequence is refused (an edge that does not exist, a boundary edge
of the suffix, a flip that `flip_edge()` refuses), or if a flip of the suffix has a quad that is
not strictly convex in the final metric; `Status::CONSISTENCY_CHECK_FAILED` (and `*message` says
which) if an internal consistency check fails: a result that the invariants of the construction
exclude once the flips replayed (a bug: please report it with the input).
*/
inline Status compute_common_subdivision(const Intrinsic_triangulation& t0,
                                         const std::vector<Intrinsic_triangulation::Index>& flip_sequence,
                                         const std::vector<double>& final_lengths,
                                         Common_subdivision& out, std::string* message = nullptr,
                                         std::size_t euclidean_prefix = 0, std::size_t euclidean_suffix = 0)
{
  return internal::common_subdivision_with_suffix(t0, flip_sequence, final_lengths, out, message, euclidean_prefix, euclidean_suffix);
}

/*!
\ingroup PkgRicciFlowRef
computes the common subdivision of the surface with boundary `t0` and of the triangulation `t`
that a flow on its symmetric double cut back to the surface (`Flow_settings::symmetric_double`;
`Flow_geometry::symmetric_double` is then set). The other arguments are those of
`Flow_geometry` (or of `Parameterization_result`), recorded with `Flow_settings::record_flips`:
`t` = `Flow_geometry::triangulation`, `double_flip_sequence`, `double_euclidean_flips`,
`restoring_flips`, `double_lengths`, `double_edge` and `double_face`. The guarantees are those of
`compute_common_subdivision()`: the polygons tile every face of `t0` and of `t`, the vertices of
`t0` are the vertices of `t` (one-hot barycentric coordinates), the crossings are exact in the
projective correspondence.

<b>How.</b> D0 is the double of `t0` (`internal::make_symmetric_double()`: faces 0..F-1 are
`t0`'s, with the same corners), T_P the triangulation of the double after its flips without the
`restoring_flips` last ones, with the final metric `double_lengths`: their common subdivision is
that of `compute_common_subdivision()` (Euclidean prefix, then Ptolemy flips). The correspondence
commutes with the mirror symmetry of the double, so it maps the boundary of `t0` (the mirror of
D0) onto the mirror of the final metric, a geodesic: the boundary is a union of subdivision edges.
The restoring flips are Euclidean flips (the final metric is kept) of edges kk' that cross the
mirror (k' the image of k) in face-disjoint convex kites (i, k, j, k'); the restored edge ij is the
mirror. So every polygon of the surface's half lies in one face of the restored double: in a kite
its coordinates are those of its corners in the kite's Euclidean chart with respect to the new
face (a change of chart, no cut), and the corners on the mirror are put on the edge ij exactly.
The result keeps the polygons of `t0`'s faces, in the numbering of `t0` and `t`:
 - `vertices`: `t0`'s, then the crossings of the surface's half (those on the boundary once), in
   the order of the double's subdivision; a crossing of a boundary edge of `t0` with an edge kk'
   of T_P lies on the restored edge: its `t_edge` is that boundary edge of `t`. A crossing of a
   `t0` edge with an edge kk' that a restoring flip removed lies inside a face of `t` (`t_edge` is
   `null()`);
 - `t` = `t`, `intermediate` = T0' of the double and `intermediate_edge` in its numbering;
 - `ptolemy_lengths` per edge of `t`: its T_P Ptolemy length, for a restored edge ij the Ptolemy
   length of its kite's other diagonal (Ptolemy's relation); `normal_coordinates` per edge of `t`
   (-1 for an edge of `t0`, the restored edges included);
 - the diagnostics are those of the double's subdivision.

\return `Status::OK`; `Status::INVALID_PARAMETER` (and `*message` says why) if `t0` has no
boundary, if the sizes do not match, if a flip is refused or the data do not describe a cut of
the double (a restored edge that is not a kite diagonal across the mirror, a polygon of the
surface's half on the mirror's side), or if the metric is not a vertex scaling of the replayed
flips (the scale factors of a vertex differ by more than 1e-6 between its corners);
`Status::CONSISTENCY_CHECK_FAILED` if an internal consistency check fails (a bug); a failure of
`compute_common_subdivision()` on the double is returned with its status.

<b>Euclidean suffix.</b> A discrete Riemann map whose double had stuck edges at the end has its
Delaunay metric put on the symmetric triangulation by Euclidean flips after the Ptolemy ones (see
`Flow_geometry::stuck_edges`): pass `euclidean_suffix` = `Flow_geometry::double_euclidean_suffix`
(those flips, the last of `double_flip_sequence` before the restoring ones) and
`delaunay_lengths` = `Flow_geometry::double_delaunay_lengths` (the metric before them, a vertex
scaling of the replayed flips); the subdivision of the double is then the one of
`compute_common_subdivision()` with that suffix, whose lengths must reproduce `double_lengths`
(relative deviation 1e-9). Without them such a result is refused (its `double_lengths` is not a
vertex scaling).
*/
inline Status compute_common_subdivision_of_double(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& t,
                                                   const std::vector<Intrinsic_triangulation::Index>& double_flip_sequence,
                                                   std::size_t double_euclidean_flips, std::size_t restoring_flips,
                                                   const std::vector<double>& double_lengths,
                                                   const std::vector<Intrinsic_triangulation::Index>& double_edge,
                                                   const std::vector<Intrinsic_triangulation::Index>& double_face,
                                                   Common_subdivision& out, std::string* message = nullptr,
                                                   std::size_t euclidean_suffix = 0,
                                                   const std::vector<double>& delaunay_lengths = std::vector<double>())
{
  return internal::common_subdivision_of_double(t0, t, double_flip_sequence, double_euclidean_flips, restoring_flips, double_lengths,
                                                double_edge, double_face, out, message, euclidean_suffix, delaunay_lengths);
}

/*!
\ingroup PkgRicciFlowRef
the position of every subdivision vertex in a layout of T given per corner (`corner_uv[h]` is the
position of `T.origin(h)` in face `h/3`, as `layout_planar()` returns it), by the vertex's
`t_face` and `t_barycentric`. On a cut (seam) edge a vertex has one position per side; use
`subdivision_polygon_uv()` to get each polygon's own.
*/
inline std::vector<std::array<double, 2> >
subdivision_vertex_uv(const Common_subdivision& cs, const std::vector<std::array<double, 2> >& corner_uv)
{
  std::vector<std::array<double, 2> > uv(cs.vertices.size());
  for(std::size_t i = 0; i < cs.vertices.size(); ++i) {
    const Common_subdivision::Vertex& v = cs.vertices[i];
    uv[i] = { 0, 0 };
    for(int k = 0; k < 3; ++k)
      for(int d = 0; d < 2; ++d) uv[i][d] += v.t_barycentric[k] * corner_uv[3 * v.t_face + k][d];
  }
  return uv;
}

/// \ingroup PkgRicciFlowRef
/// the position of every corner of every polygon in a layout of T given per corner (as
/// `subdivision_vertex_uv()`), in the polygon's own T face (consistent across seams)
inline std::vector<std::vector<std::array<double, 2> > >
subdivision_polygon_uv(const Common_subdivision& cs, const std::vector<std::array<double, 2> >& corner_uv)
{
  std::vector<std::vector<std::array<double, 2> > > uv(cs.polygons.size());
  for(std::size_t p = 0; p < cs.polygons.size(); ++p) {
    const Common_subdivision::Polygon& P = cs.polygons[p];
    uv[p].resize(P.vertices.size());
    for(std::size_t c = 0; c < P.vertices.size(); ++c) {
      uv[p][c] = { 0, 0 };
      for(int k = 0; k < 3; ++k)
        for(int d = 0; d < 2; ++d) uv[p][c][d] += P.t_barycentric[c][k] * corner_uv[3 * P.t_face + k][d];
    }
  }
  return uv;
}

/// \ingroup PkgRicciFlowRef
/// the 3D position of every subdivision vertex, from `points` indexed by input vertex
/// (`T0.input_vertex()`), by the vertex's `t0_face` and `t0_barycentric`
inline std::vector<std::array<double, 3> >
subdivision_vertex_points(const Intrinsic_triangulation& t0, const Common_subdivision& cs,
                          const std::vector<std::array<double, 3> >& points)
{
  std::vector<std::array<double, 3> > x(cs.vertices.size());
  for(std::size_t i = 0; i < cs.vertices.size(); ++i) {
    const Common_subdivision::Vertex& v = cs.vertices[i];
    x[i] = { 0, 0, 0 };
    for(int k = 0; k < 3; ++k) {
      const std::array<double, 3>& p = points[t0.input_vertex(t0.origin(Intrinsic_triangulation::halfedge(v.t0_face, k)))];
      for(int d = 0; d < 3; ++d) x[i][d] += v.t0_barycentric[k] * p[d];
    }
  }
  return x;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
