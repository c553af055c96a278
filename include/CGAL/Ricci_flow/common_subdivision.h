// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
#define CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H

/// \file common_subdivision.h
/// The common subdivision of an input triangulation and of the triangulation that Ptolemy flips
/// made of it, with the exact (piecewise projective) correspondence of the two metrics.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/Normal_coordinates.h>

#include <array>
#include <cmath>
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
  std::vector<Polygon> polygons;      ///< grouped by face of T
  std::vector<Index> t0_vertex_map;   ///< T0 vertex -> subdivision vertex (the identity, by the order above)
  Intrinsic_triangulation t;          ///< T: T0 after the flips
  std::vector<double> ptolemy_lengths;///< T's edge lengths in T0's conformal metric (Ptolemy flips of T0's lengths)
  std::vector<int> normal_coordinates;///< per edge of T: crossings with T0's edges, -1 for an edge of T0
  /// diagnostics: max relative deviation of a T edge's Ptolemy length recomputed across its strip
  double max_strip_length_error = 0;
  /// diagnostics: max deviation |u(corner) - u(vertex)| of the scale factors: 0 iff the final
  /// lengths are exactly a vertex scaling of `ptolemy_lengths`
  double max_scale_factor_spread = 0;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

struct Subdivision_corner
{
  Intrinsic_triangulation::Index vertex;     // subdivision vertex
  std::array<double, 3> t_bary;              // in the T face
  Intrinsic_triangulation::Index t0_edge;    // crossing: T0 edge, else null
  Intrinsic_triangulation::Index t0_vertex;  // vertex: its index, else null
};

} // namespace internal
#endif

/*!
\ingroup PkgRicciFlowRef
computes the common subdivision of `t0` and of T = `t0` after the flips `flip_sequence` (edge
indices, in order, each a successful `Intrinsic_triangulation::flip_edge()`), for the final metric
`final_lengths` on T (per edge of T; a vertex scaling of the Ptolemy-flipped lengths of `t0`).
T0's metric is `t0.length()`. Closed triangulations and triangulations with boundary are accepted.

\return `Status::OK`; `Status::INVALID_PARAMETER` (and `*message` says why) if `final_lengths`
has the wrong size or a non-positive length, if a flip of the sequence is refused, or if the
combinatorics turn out inconsistent (which happens only if the sequence is not a flip sequence of t0).
*/
inline Status compute_common_subdivision(const Intrinsic_triangulation& t0,
                                         const std::vector<Intrinsic_triangulation::Index>& flip_sequence,
                                         const std::vector<double>& final_lengths,
                                         Common_subdivision& out, std::string* message = nullptr)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Vertex Vertex;
  typedef Common_subdivision::Polygon Polygon;
  auto fail = [&](const std::string& m) { if(message) *message = "compute_common_subdivision: " + m; return Status::INVALID_PARAMETER; };
  out = Common_subdivision();
  const std::size_t ne = t0.number_of_edges(), nv = t0.number_of_vertices(), nf = t0.number_of_faces();
  if(final_lengths.size() != ne) return fail(std::to_string(final_lengths.size()) + " final lengths for " + std::to_string(ne) + " edges");
  for(std::size_t e = 0; e < ne; ++e)
    if(!(final_lengths[e] > 0) || !std::isfinite(final_lengths[e])) return fail("final length of edge " + std::to_string(e) + " is not positive and finite");

  // 1. replay the flips: connectivity, Ptolemy lengths of T0's metric, crossings
  Itr& t = out.t;
  t = t0;
  std::vector<double>& lambda = out.ptolemy_lengths;
  lambda = t0.lengths();
  internal::Normal_coordinates nc;
  nc.init(t0);
  for(std::size_t s = 0; s < flip_sequence.size(); ++s) {
    const Index e = flip_sequence[s];
    if(e >= ne) return fail("flip " + std::to_string(s) + ": edge " + std::to_string(e) + " does not exist");
    const internal::Normal_coordinates::Edge_state saved = nc.state(e);
    if(!nc.flip(t, e)) return fail("flip " + std::to_string(s) + " of edge " + std::to_string(e) + " is refused or inconsistent");
    if(!flip_edge(t, lambda, e, Flip_rule::PTOLEMY)) {
      nc.set_state(e, saved);
      return fail("flip " + std::to_string(s) + " of edge " + std::to_string(e) + " is refused");
    }
  }
  out.normal_coordinates.resize(ne);
  for(Index e = 0; e < Index(ne); ++e) out.normal_coordinates[e] = nc.normal_coordinate(e);

  // 2. scale factors u per vertex: e^{u_i} = (l'_ij l'_ik / l'_jk) / (lambda_ij lambda_ik / lambda_jk), averaged over corners
  std::vector<double> u(nv, 0.0), u_corner(3 * nf);
  std::vector<int> u_count(nv, 0);
  for(Index f = 0; f < Index(nf); ++f)
    for(int k = 0; k < 3; ++k) {
      const Index a = t.edge(Itr::halfedge(f, k)), o = t.edge(Itr::halfedge(f, (k + 1) % 3)), b = t.edge(Itr::halfedge(f, (k + 2) % 3));
      const double val = std::log(final_lengths[a] / lambda[a]) + std::log(final_lengths[b] / lambda[b]) -
                         std::log(final_lengths[o] / lambda[o]);
      u_corner[3 * f + k] = val;
      const Index v = t.origin(Itr::halfedge(f, k));
      u[v] += val; ++u_count[v];
    }
  for(std::size_t v = 0; v < nv; ++v) if(u_count[v] > 0) u[v] /= u_count[v];
  for(Index c = 0; c < Index(3 * nf); ++c)
    out.max_scale_factor_spread = (std::max)(out.max_scale_factor_spread, std::fabs(u_corner[c] - u[t.origin(c)]));

  // 3. vertices: T0's, then the crossings with their parameters
  std::vector<std::size_t> offset(ne + 1, 0);
  for(Index e = 0; e < Index(ne); ++e) offset[e + 1] = offset[e] + std::size_t(nc.crossing_count(e));
  std::vector<Vertex>& V = out.vertices;
  V.resize(nv + offset[ne]);
  out.t0_vertex_map.resize(nv);
  for(Index v = 0; v < Index(nv); ++v) {
    Vertex& x = V[v];
    const Index g = t0.vertex_halfedge(v), h = t.vertex_halfedge(v);
    x.t0_face = Itr::face(g); x.t0_barycentric = { 0, 0, 0 }; x.t0_barycentric[g % 3] = 1;
    x.t_face = Itr::face(h); x.t_barycentric = { 0, 0, 0 }; x.t_barycentric[h % 3] = 1;
    x.t0_vertex = v; x.t0_edge = Itr::null(); x.t_edge = Itr::null();
    out.t0_vertex_map[v] = v;
  }
  // along T edge e (from its reference halfedge's origin): (1 - tau, tau) of crossing j; along the T0 edge
  // (from T0.edge_halfedge(e0)'s origin): (1 - t, t)
  std::vector<std::array<double, 2> > t_param(offset[ne]), t0_param(offset[ne]);
  std::vector<double> aL, aR, bL, bR;
  std::vector<Index> g;
  for(Index e = 0; e < Index(ne); ++e) {
    const std::vector<internal::Normal_crossing>& S = nc.crossings(e);
    const std::size_t M = S.size();
    if(M == 0) continue;
    const Index hT = t.edge_halfedge(e), k = t.origin(hT), l = t.target(hT);
    g.resize(M); aL.resize(M); aR.resize(M); bL.resize(M); bR.resize(M);
    for(std::size_t m = 0; m < M; ++m) {
      const Index g0 = t0.edge_halfedge(S[m].e0);
      g[m] = S[m].r2l ? g0 : t0.twin(g0); // from the right of k->l to its left
      if(g[m] == Itr::null()) return fail("a boundary edge of T0 is crossed");
    }
    // forward sweep: lambda(k, L_m), lambda(k, R_m)
    if(t0.apex(g[0]) != k) return fail("inconsistent strip (start) of edge " + std::to_string(e));
    aL[0] = t0.length(t0.edge(Itr::next(g[0])));
    aR[0] = t0.length(t0.edge(Itr::prev(g[0])));
    for(std::size_t m = 0; m + 1 < M; ++m) {
      const Index tw = t0.twin(g[m]);
      const double l_Rx = t0.length(t0.edge(Itr::next(tw))), l_xL = t0.length(t0.edge(Itr::prev(tw)));
      const double l_kx = (aL[m] * l_Rx + aR[m] * l_xL) / t0.length(S[m].e0);
      if(g[m + 1] == Itr::next(tw)) { aR[m + 1] = aR[m]; aL[m + 1] = l_kx; }
      else if(g[m + 1] == Itr::prev(tw)) { aR[m + 1] = l_kx; aL[m + 1] = aL[m]; }
      else return fail("inconsistent strip of edge " + std::to_string(e));
    }
    if(t0.apex(t0.twin(g[M - 1])) != l) return fail("inconsistent strip (end) of edge " + std::to_string(e));
    // backward sweep: lambda(l, L_m), lambda(l, R_m)
    {
      const Index tw = t0.twin(g[M - 1]);
      bR[M - 1] = t0.length(t0.edge(Itr::next(tw)));
      bL[M - 1] = t0.length(t0.edge(Itr::prev(tw)));
    }
    for(std::size_t m = M - 1; m > 0; --m) {
      const double l_Ly = t0.length(t0.edge(Itr::next(g[m]))), l_yR = t0.length(t0.edge(Itr::prev(g[m])));
      const double l_ly = (bR[m] * l_Ly + bL[m] * l_yR) / t0.length(S[m].e0);
      const Index tw = t0.twin(g[m - 1]);
      if(tw == Itr::prev(g[m])) { bL[m - 1] = l_ly; bR[m - 1] = bR[m]; }
      else { bL[m - 1] = bL[m]; bR[m - 1] = l_ly; }
    }
    const double scale = std::exp(u[k] - u[l]);
    for(std::size_t m = 0; m < M; ++m) {
      const double lkl = (aR[m] * bL[m] + aL[m] * bR[m]) / t0.length(S[m].e0);
      out.max_strip_length_error = (std::max)(out.max_strip_length_error, std::fabs(lkl / lambda[e] - 1));
      const double rho0 = (aR[m] / aL[m]) * (bR[m] / bL[m]); // t/(1-t) along R->L
      const double rho = (aR[m] / bR[m]) * (aL[m] / bL[m]) * scale; // tau/(1-tau) along k->l
      const std::size_t id = offset[e] + m;
      const std::array<double, 2> pR = { 1 / (1 + rho0), rho0 / (1 + rho0) };
      t0_param[id] = S[m].r2l ? pR : std::array<double, 2>{ pR[1], pR[0] };
      t_param[id] = { 1 / (1 + rho), rho / (1 + rho) };
      Vertex& x = V[nv + id];
      x.t0_vertex = Itr::null(); x.t0_edge = S[m].e0; x.t_edge = e;
      const Index g0 = t0.edge_halfedge(S[m].e0);
      x.t0_face = Itr::face(g0); x.t0_barycentric = { 0, 0, 0 };
      x.t0_barycentric[g0 % 3] = t0_param[id][0]; x.t0_barycentric[(g0 + 1) % 3] = t0_param[id][1];
      x.t_face = Itr::face(hT); x.t_barycentric = { 0, 0, 0 };
      x.t_barycentric[hT % 3] = t_param[id][0]; x.t_barycentric[(hT + 1) % 3] = t_param[id][1];
    }
  }

  // 4. polygons, face of T by face of T, from the arcs of T0 in it
  typedef internal::Subdivision_corner Corner;
  auto X = [&](Index H, int idx) -> Corner { // crossing number idx along the T halfedge H
    const Index e = t.edge(H);
    const bool ref = t.edge_halfedge(e) == H;
    const int j = ref ? idx : nc.crossing_count(e) - 1 - idx;
    const std::size_t id = offset[e] + std::size_t(j);
    Corner c;
    c.vertex = Index(nv + id);
    c.t_bary = { 0, 0, 0 };
    c.t_bary[H % 3] = ref ? t_param[id][0] : t_param[id][1];
    c.t_bary[(H + 1) % 3] = ref ? t_param[id][1] : t_param[id][0];
    c.t0_edge = V[nv + id].t0_edge; c.t0_vertex = Itr::null();
    return c;
  };
  auto C = [&](Index f, int k) -> Corner { // corner k of the T face f
    Corner c;
    c.vertex = t.origin(Itr::halfedge(f, k));
    c.t_bary = { 0, 0, 0 }; c.t_bary[k] = 1;
    c.t0_edge = Itr::null(); c.t0_vertex = c.vertex;
    return c;
  };
  // the T0 face of the region on the origin side (or target side) of crossing idx along H
  auto T0_face = [&](Index H, int idx, bool origin_side) -> Index {
    const internal::Normal_crossing c = nc.crossing_along(t, H, idx);
    const Index g0 = t0.edge_halfedge(c.e0);
    return Itr::face(c.r2l == origin_side ? g0 : t0.twin(g0));
  };
  bool ok = true;
  auto emit = [&](Index f, Index f0, const std::vector<Corner>& cs) {
    Polygon p;
    p.t0_face = f0; p.t_face = f;
    for(const Corner& c : cs) {
      std::array<double, 3> b0 = { 0, 0, 0 };
      bool found = false;
      for(int k = 0; k < 3 && !found; ++k) {
        const Index g0 = Itr::halfedge(f0, k);
        if(c.t0_edge != Itr::null()) {
          if(t0.edge(g0) != c.t0_edge) continue;
          const std::size_t id = c.vertex - nv;
          const bool ref = t0.edge_halfedge(c.t0_edge) == g0;
          b0[k] = ref ? t0_param[id][0] : t0_param[id][1];
          b0[(k + 1) % 3] = ref ? t0_param[id][1] : t0_param[id][0];
          found = true;
        } else if(t0.origin(g0) == c.t0_vertex) { b0[k] = 1; found = true; }
      }
      if(!found) ok = false;
      p.vertices.push_back(c.vertex);
      p.t_barycentric.push_back(c.t_bary);
      p.t0_barycentric.push_back(b0);
    }
    out.polygons.push_back(std::move(p));
  };
  for(Index f = 0; f < Index(nf) && ok; ++f) {
    internal::Face_arcs a;
    if(!nc.face_arcs(t, f, a)) return fail("parity error in face " + std::to_string(f) + " of T");
    const Index H[3] = { Itr::halfedge(f, 0), Itr::halfedge(f, 1), Itr::halfedge(f, 2) };
    // corner caps and strips
    for(int k = 0; k < 3; ++k) {
      const int k2 = (k + 2) % 3, Nin = a.n[k2];
      if(a.c[k] == 0) continue;
      emit(f, T0_face(H[k], 0, true), { C(f, k), X(H[k], 0), X(H[k2], Nin - 1) });
      for(int d = 0; d + 1 < a.c[k]; ++d)
        emit(f, T0_face(H[k], d + 1, true), { X(H[k], d), X(H[k], d + 1), X(H[k2], Nin - 2 - d), X(H[k2], Nin - 1 - d) });
    }
    int ke = -1;
    for(int k = 0; k < 3; ++k) if(a.e[k] > 0) ke = k;
    if(ke >= 0) {
      const int k = ke, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const int first = a.c[k1], last = a.c[k1] + a.e[k] - 1;
      for(int q = first; q < last; ++q) emit(f, T0_face(H[k1], q + 1, true), { C(f, k), X(H[k1], q), X(H[k1], q + 1) });
      if(a.c[k1] > 0) emit(f, T0_face(H[k1], first, true), { C(f, k), X(H[k], 0), X(H[k1], first - 1), X(H[k1], first) });
      else emit(f, T0_face(H[k1], first, true), { C(f, k), C(f, k1), X(H[k1], first) });
      if(a.c[k2] > 0) emit(f, T0_face(H[k1], last, false), { C(f, k), X(H[k1], last), X(H[k1], last + 1), X(H[k2], a.c[k2] - 1) });
      else emit(f, T0_face(H[k1], last, false), { C(f, k), X(H[k1], last), C(f, k2) });
    } else {
      std::vector<Corner> cs;
      Index f0 = Itr::null();
      for(int k = 0; k < 3; ++k) {
        const int k2 = (k + 2) % 3;
        if(a.c[k] > 0) {
          cs.push_back(X(H[k2], a.n[k2] - a.c[k]));
          cs.push_back(X(H[k], a.c[k] - 1));
          if(f0 == Itr::null()) f0 = T0_face(H[k], a.c[k] - 1, false);
        } else cs.push_back(C(f, k));
      }
      if(f0 == Itr::null()) { // no arc in f: all sides are edges of T0, f is a face of T0
        const Index e = t.edge(H[0]);
        const Index e0 = nc.shared_edge(e);
        if(e0 == Itr::null()) return fail("face " + std::to_string(f) + " of T has an uncrossed side that is not in T0");
        const bool same = (t.edge_halfedge(e) == H[0]) == nc.shared_same_direction(e);
        const Index g0 = t0.edge_halfedge(e0);
        f0 = Itr::face(same ? g0 : t0.twin(g0));
      }
      emit(f, f0, cs);
    }
  }
  if(!ok) return fail("a polygon's vertex is not on its T0 face (inconsistent combinatorics)");
  if(message) message->clear();
  return Status::OK;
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
