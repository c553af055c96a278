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
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/Normal_coordinates.h>
#include <CGAL/Ricci_flow/internal/Symmetric_double.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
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

#ifndef DOXYGEN_RUNNING
namespace internal {

struct Subdivision_corner
{
  Intrinsic_triangulation::Index vertex;     // subdivision vertex
  std::array<double, 3> t_bary;              // in the T face
  Intrinsic_triangulation::Index t0_edge;    // crossing: T0 edge, else null
  Intrinsic_triangulation::Index t0_vertex;  // vertex: its index, else null
};



// what the Ptolemy (or Euclidean) part keeps for the Euclidean prefix: the strips of the crossings
struct Subdivision_extra
{
  std::vector<std::size_t> offset;                   // per edge of T: its first crossing
  std::vector<std::array<double, 4> > lambda;        // per crossing: lambda(k,L), lambda(k,R), lambda(l,L), lambda(l,R)
  std::vector<Intrinsic_triangulation::Index> strip; // per crossing: the halfedge of the reference from R to L
  std::vector<double> u;                             // per vertex: the scale factors
  std::vector<Intrinsic_triangulation::Index> shared;// per edge of T: the reference edge it is, or null
  std::vector<char> shared_same_direction;           // per edge of T
};

/// twice the signed area of the triangle (a, b, c) in a chart (positive: counterclockwise)
inline double orient2(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
{ return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); }

/// the apex of the triangle on the left of p->q whose sides from p and q have the lengths d_pa, d_qa
inline std::array<double, 2> apex_position(const std::array<double, 2>& p, const std::array<double, 2>& q, double d_pa, double d_qa)
{
  const double dx = q[0] - p[0], dy = q[1] - p[1], d = std::sqrt(dx * dx + dy * dy);
  const double x = (d_pa * d_pa - d_qa * d_qa + d * d) / (2 * d);
  const double y = std::sqrt((std::max)(0.0, d_pa * d_pa - x * x));
  return { { p[0] + (x * dx - y * dy) / d, p[1] + (x * dy + y * dx) / d } };
}

inline Status subdivision_impl(const Intrinsic_triangulation& t0, const Intrinsic_triangulation::Index* flip_sequence,
                               std::size_t n_flips, Flip_rule rule, const std::vector<double>* final_lengths_in,
                               Common_subdivision& out, std::string* message, Subdivision_extra* extra)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Vertex Vertex;
  typedef Common_subdivision::Polygon Polygon;
  auto fail = [&](const std::string& m) { if(message) *message = "compute_common_subdivision: " + m; return Status::INVALID_PARAMETER; };
  out = Common_subdivision();
  const std::size_t ne = t0.number_of_edges(), nv = t0.number_of_vertices(), nf = t0.number_of_faces();
  if(final_lengths_in) {
    const std::vector<double>& fl = *final_lengths_in;
    if(fl.size() != ne) return fail(std::to_string(fl.size()) + " final lengths for " + std::to_string(ne) + " edges");
    for(std::size_t e = 0; e < ne; ++e)
      if(!(fl[e] > 0) || !std::isfinite(fl[e])) return fail("final length of edge " + std::to_string(e) + " is not positive and finite");
  }
  // without final lengths (the Euclidean overlay), the final metric is the flipped one
  const std::vector<double>& final_lengths = final_lengths_in ? *final_lengths_in : out.ptolemy_lengths;

  // 1. replay the flips: connectivity, Ptolemy lengths of T0's metric, crossings
  Itr& t = out.t;
  t = t0;
  t.set_self_folded_triangles(true); // the sequence may make them (a flow with sharp cones)
  std::vector<double>& lambda = out.ptolemy_lengths;
  lambda = t0.lengths();
  internal::Normal_coordinates nc;
  nc.init(t0);
  for(std::size_t s = 0; s < n_flips; ++s) {
    const Index e = flip_sequence[s];
    if(e >= ne) return fail("flip " + std::to_string(s) + ": edge " + std::to_string(e) + " does not exist");
    const internal::Normal_coordinates::Edge_state saved = nc.state(e);
    if(!nc.flip(t, e)) return fail("flip " + std::to_string(s) + " of edge " + std::to_string(e) + " is refused or inconsistent");
    if(!flip_edge(t, lambda, e, rule)) {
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
  std::vector<std::array<double, 2> > pRL, pkl; // per crossing: (1 - t, t) along R->L, (1 - tau, tau) along k->l
  std::vector<Index> g;
  if(extra) {
    extra->offset = offset;
    extra->lambda.assign(offset[ne], std::array<double, 4>{ { 0, 0, 0, 0 } });
    extra->strip.assign(offset[ne], Itr::null());
  }
  for(Index e = 0; e < Index(ne); ++e) {
    const std::vector<internal::Normal_crossing>& S = nc.crossings(e);
    const std::size_t M = S.size();
    if(M == 0) continue;
    const Index hT = t.edge_halfedge(e), k = t.origin(hT), l = t.target(hT);
    g.resize(M); aL.resize(M); aR.resize(M); bL.resize(M); bR.resize(M); pRL.resize(M); pkl.resize(M);
    for(std::size_t m = 0; m < M; ++m) {
      const Index g0 = t0.edge_halfedge(S[m].e0);
      g[m] = S[m].r2l ? g0 : t0.twin(g0); // from the right of k->l to its left
      if(g[m] == Itr::null()) return fail("a boundary edge of T0 is crossed");
    }
    if(t0.apex(g[0]) != k) return fail("inconsistent strip (start) of edge " + std::to_string(e));
    for(std::size_t m = 0; m + 1 < M; ++m) {
      const Index tw = t0.twin(g[m]);
      if(g[m + 1] != Itr::next(tw) && g[m + 1] != Itr::prev(tw)) return fail("inconsistent strip of edge " + std::to_string(e));
    }
    if(t0.apex(t0.twin(g[M - 1])) != l) return fail("inconsistent strip (end) of edge " + std::to_string(e));
    if(rule == Flip_rule::EUCLIDEAN) {
      // the strip unfolded in the plane (T0's metric is flat around the edge): segment intersections
      typedef std::array<double, 2> P2;
      auto L = [&](Index h) { return t0.length(t0.edge(h)); };
      const auto apex_of = apex_position; // on the left of p->q
      const auto orient = orient2;
      std::vector<P2> R(M), Lp(M);
      R[0] = P2{ 0, 0 }; Lp[0] = P2{ L(g[0]), 0 };
      const P2 pk = apex_of(R[0], Lp[0], L(Itr::prev(g[0])), L(Itr::next(g[0])));
      for(std::size_t m = 0; m + 1 < M; ++m) {
        const Index tw = t0.twin(g[m]); // L_m -> R_m, apex x on its left
        const P2 x = apex_of(Lp[m], R[m], L(Itr::prev(tw)), L(Itr::next(tw)));
        if(g[m + 1] == Itr::next(tw)) { R[m + 1] = R[m]; Lp[m + 1] = x; }
        else { R[m + 1] = x; Lp[m + 1] = Lp[m]; }
      }
      const Index twl = t0.twin(g[M - 1]);
      const P2 pl = apex_of(Lp[M - 1], R[M - 1], L(Itr::prev(twl)), L(Itr::next(twl)));
      const double lkl = std::hypot(pl[0] - pk[0], pl[1] - pk[1]);
      out.max_strip_length_error = (std::max)(out.max_strip_length_error, std::fabs(lkl / lambda[e] - 1));
      for(std::size_t m = 0; m < M; ++m) {
        const double oR = orient(pk, pl, R[m]), oL = orient(pk, pl, Lp[m]); // oR < 0 < oL
        const double ok = orient(R[m], Lp[m], pk), ol = orient(R[m], Lp[m], pl); // ok > 0 > ol
        const double tt = oR / (oR - oL), tau = ok / (ok - ol);
        pRL[m] = { 1 - tt, tt };
        pkl[m] = { 1 - tau, tau };
      }
    } else {
    // forward sweep: lambda(k, L_m), lambda(k, R_m)
    aL[0] = t0.length(t0.edge(Itr::next(g[0])));
    aR[0] = t0.length(t0.edge(Itr::prev(g[0])));
    for(std::size_t m = 0; m + 1 < M; ++m) {
      const Index tw = t0.twin(g[m]);
      const double l_Rx = t0.length(t0.edge(Itr::next(tw))), l_xL = t0.length(t0.edge(Itr::prev(tw)));
      const double l_kx = (aL[m] * l_Rx + aR[m] * l_xL) / t0.length(S[m].e0);
      if(g[m + 1] == Itr::next(tw)) { aR[m + 1] = aR[m]; aL[m + 1] = l_kx; }
      else { aR[m + 1] = l_kx; aL[m + 1] = aL[m]; }
    }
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
      pRL[m] = { 1 / (1 + rho0), rho0 / (1 + rho0) };
      pkl[m] = { 1 / (1 + rho), rho / (1 + rho) };
      if(extra) {
        extra->lambda[offset[e] + m] = { { aL[m], aR[m], bL[m], bR[m] } };
        extra->strip[offset[e] + m] = g[m];
      }
    }
    }
    for(std::size_t m = 0; m < M; ++m) {
      const std::size_t id = offset[e] + m;
      const std::array<double, 2> pR = pRL[m];
      t0_param[id] = S[m].r2l ? pR : std::array<double, 2>{ pR[1], pR[0] };
      t_param[id] = pkl[m];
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
  if(extra) {
    extra->u = u;
    extra->shared.resize(ne);
    extra->shared_same_direction.resize(ne);
    for(Index e = 0; e < Index(ne); ++e) {
      extra->shared[e] = nc.shared_edge(e);
      extra->shared_same_direction[e] = nc.shared_same_direction(e) ? 1 : 0;
    }
  }
  if(message) message->clear();
  return Status::OK;
}


// a corner of a cell in a face f' of T0'
struct Overlay_point
{
  Intrinsic_triangulation::Index v;  // subdivision vertex
  std::array<double, 3> b;           // barycentric coordinates in f' (T0' metric)
  double pos;                        // on the boundary of f': side s at parameter t is s + t, corner k is k; inside: -1
  int alpha, beta;                   // inside: the T0 arc and the T arc through it
};

// a chord of f': a piece of a T0 edge (T0 arc) or of a T edge (T arc)
struct Overlay_arc
{
  bool t0_arc;
  Intrinsic_triangulation::Index v[2];
  double pos[2];
  std::array<double, 3> b[2];
  Intrinsic_triangulation::Index edge; // the T0 edge or the T edge
  double param[2];                     // T0 arcs: parameter of each end point along T0.edge_halfedge(edge)
  int piece[2];                        // T0 arcs: the overlay piece on the side containing (pos min, pos max), on the other
};

inline Overlay_point overlay_point(Intrinsic_triangulation::Index v, const std::array<double, 3>& b)
{
  Overlay_point p;
  p.v = v; p.b = b; p.alpha = p.beta = -1; p.pos = -1;
  int zeros = 0, z = -1;
  for(int k = 0; k < 3; ++k) if(b[k] == 0) { ++zeros; z = k; }
  if(zeros >= 2) { for(int k = 0; k < 3; ++k) if(b[k] != 0) p.pos = k; }
  else if(zeros == 1) { const int s = (z + 1) % 3; p.pos = s + b[(s + 1) % 3]; }
  return p;
}
// the side of f' that p and q both lie on, or -1
inline int common_side(const Overlay_point& p, const Overlay_point& q)
{
  if(p.pos < 0 || q.pos < 0) return -1;
  for(int z = 0; z < 3; ++z) if(p.b[z] == 0 && q.b[z] == 0) return (z + 1) % 3;
  return -1;
}
// parameter along side s of f' (from corner s) of a boundary point on it
inline double side_parameter(const Overlay_point& p, int s)
{
  if(p.b[s] == 1) return 0;
  if(p.b[(s + 1) % 3] == 1) return 1;
  return p.b[(s + 1) % 3];
}

inline std::array<std::array<double, 2>, 3> face_chart(const Intrinsic_triangulation& t, Intrinsic_triangulation::Index f)
{
  const double a = t.length(t.edge(3 * f)), b = t.length(t.edge(3 * f + 1)), c = t.length(t.edge(3 * f + 2));
  const double x = (a * a + c * c - b * b) / (2 * a);
  const double y = std::sqrt((std::max)(0.0, c * c - x * x));
  return { { { { 0, 0 } }, { { a, 0 } }, { { x, y } } } };
}
inline std::array<double, 2> chart_point(const std::array<std::array<double, 2>, 3>& q, const std::array<double, 3>& b)
{ return { { b[0] * q[0][0] + b[1] * q[1][0] + b[2] * q[2][0], b[0] * q[0][1] + b[1] * q[1][1] + b[2] * q[2][1] } }; }

/// 3 x 3 matrices, row-major: the projective maps between barycentric coordinates (homogeneous)
typedef std::array<double, 9> Mat3;
inline Mat3 mat3_mul(const Mat3& a, const Mat3& b)
{
  Mat3 r;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return r;
}
/// the adjugate: the inverse up to a factor (enough for a projective map)
inline Mat3 mat3_adjugate(const Mat3& m)
{
  return { { m[4] * m[8] - m[5] * m[7], m[2] * m[7] - m[1] * m[8], m[1] * m[5] - m[2] * m[4],
             m[5] * m[6] - m[3] * m[8], m[0] * m[8] - m[2] * m[6], m[2] * m[3] - m[0] * m[5],
             m[3] * m[7] - m[4] * m[6], m[1] * m[6] - m[0] * m[7], m[0] * m[4] - m[1] * m[3] } };
}
/// the barycentric coordinates m b, normalised to sum 1
inline std::array<double, 3> apply_projective(const Mat3& m, const std::array<double, 3>& b)
{
  std::array<double, 3> r;
  double s = 0;
  for(int j = 0; j < 3; ++j) { r[j] = m[3 * j] * b[0] + m[3 * j + 1] * b[1] + m[3 * j + 2] * b[2]; s += r[j]; }
  for(int j = 0; j < 3; ++j) r[j] /= s;
  return r;
}
/// barycentric coordinates -> homogeneous chart coordinates (x, y, 1) of a triangle's corners q
inline Mat3 chart_matrix(const std::array<std::array<double, 2>, 3>& q)
{ return { { q[0][0], q[1][0], q[2][0], q[0][1], q[1][1], q[2][1], 1, 1, 1 } }; }

/// the projective map of every polygon P of `cs` (the Ptolemy part: T0' = `tp` with its lengths,
/// T = `cs.t` with its final lengths): final T-barycentric ~ K[P] (T0'-barycentric), homogeneous,
/// 3 x 3 row-major; from the light-cone vectors of T's corners in the frame of P's face of T0'
inline bool ptolemy_polygon_maps(const Intrinsic_triangulation& tp, const Common_subdivision& cs, const Subdivision_extra& xs,
                                 std::vector<Mat3>& K, std::string& why)
{
  typedef Intrinsic_triangulation Itr;
  typedef Common_subdivision::Polygon Polygon;
  typedef Itr::Index Index;
  auto nope = [&](const std::string& m) { why = m; return false; };
  const Itr& t = cs.t;
  const std::size_t nv = tp.number_of_vertices();
  const std::vector<Polygon>& PP = cs.polygons;
  K.assign(PP.size(), Mat3());
  for(std::size_t pi = 0; pi < PP.size(); ++pi) {
    const Polygon& P = PP[pi];
    const Index f = P.t_face, fp = P.t0_face;
    const std::size_t n = P.vertices.size();
    double C[3][3];
    bool have[3] = { false, false, false };
    for(std::size_t c = 0; c < n; ++c) {
      if(P.vertices[c] >= nv) continue;
      for(int j = 0; j < 3; ++j)
        if(P.t_barycentric[c][j] == 1)
          for(int a = 0; a < 3; ++a) if(P.t0_barycentric[c][a] == 1) { have[j] = true; for(int k = 0; k < 3; ++k) C[j][k] = (k == a); }
    }
    const double l01 = tp.length(tp.edge(3 * fp)), l12 = tp.length(tp.edge(3 * fp + 1)), l20 = tp.length(tp.edge(3 * fp + 2));
    const double z = l01 * l01, x = l12 * l12, y = l20 * l20;
    const double Gi[3][3] = { { -x * x, x * y, x * z }, { x * y, -y * y, y * z }, { x * z, y * z, -z * z } };
    const double Gs = 1 / (2 * x * y * z);
    for(std::size_t c = 0; c < n && !(have[0] && have[1] && have[2]); ++c) {
      const std::size_t d = (c + 1) % n;
      int s = -1;
      for(int zz = 0; zz < 3; ++zz) if(P.t_barycentric[c][zz] == 0 && P.t_barycentric[d][zz] == 0) s = (zz + 1) % 3;
      if(s < 0) continue;
      std::size_t cx = c, cy = d; // cx: a crossing on the side
      if(P.vertices[cx] < nv) std::swap(cx, cy);
      if(P.vertices[cx] < nv) continue; // a side of f that is a side of f'
      const Index e = cs.vertices[P.vertices[cx]].t_edge, hT = t.edge_halfedge(e);
      if(t.edge(Itr::halfedge(f, s)) != e) return nope("inconsistent polygon side (Euclidean prefix)");
      const int jk = (Itr::halfedge(f, s) == hT) ? s : (s + 1) % 3, jl = (jk == s) ? (s + 1) % 3 : s; // the corners k, l of f
      const std::size_t m = P.vertices[cx] - nv - xs.offset[e], M = xs.offset[e + 1] - xs.offset[e];
      bool towards_k;
      if(P.vertices[cy] >= nv) towards_k = P.vertices[cy] - nv - xs.offset[e] < m;
      else towards_k = P.t_barycentric[cy][jk] == 1;
      const std::size_t id = xs.offset[e] + m;
      const std::array<double, 4>& lm = xs.lambda[id]; // kL, kR, lL, lR
      const double lkl = cs.ptolemy_lengths[e];
      Index H;
      double lk[3], ll[3];
      if(towards_k) {
        H = xs.strip[id]; // R -> L, apex on k's side
        lk[H % 3] = lm[1]; ll[H % 3] = lm[3]; lk[(H + 1) % 3] = lm[0]; ll[(H + 1) % 3] = lm[2];
        double ak, al;
        if(m == 0) { ak = 0; al = lkl; }
        else {
          const Index tw = tp.twin(xs.strip[id - 1]);
          const std::array<double, 4>& lq = xs.lambda[id - 1];
          if(H == Itr::next(tw)) { ak = lq[0]; al = lq[2]; } else { ak = lq[1]; al = lq[3]; }
        }
        lk[(H + 2) % 3] = ak; ll[(H + 2) % 3] = al;
      } else {
        H = tp.twin(xs.strip[id]); // L -> R, apex on l's side
        lk[H % 3] = lm[0]; ll[H % 3] = lm[2]; lk[(H + 1) % 3] = lm[1]; ll[(H + 1) % 3] = lm[3];
        double ak, al;
        if(m + 1 == M) { ak = lkl; al = 0; }
        else {
          const std::array<double, 4>& lq = xs.lambda[id + 1];
          if(xs.strip[id + 1] == Itr::next(H)) { ak = lq[0]; al = lq[2]; } else { ak = lq[1]; al = lq[3]; }
        }
        lk[(H + 2) % 3] = ak; ll[(H + 2) % 3] = al;
      }
      if(Itr::face(H) != fp) return nope("inconsistent strip face (Euclidean prefix)");
      for(int w = 0; w < 2; ++w) {
        const int j = w ? jl : jk;
        if(have[j]) continue;
        const double* lv = w ? ll : lk;
        const double L2[3] = { lv[0] * lv[0], lv[1] * lv[1], lv[2] * lv[2] };
        for(int a = 0; a < 3; ++a) C[j][a] = Gs * (Gi[a][0] * L2[0] + Gi[a][1] * L2[1] + Gi[a][2] * L2[2]);
        have[j] = true;
      }
    }
    if(!(have[0] && have[1] && have[2])) return nope("a polygon without enough sides on T (Euclidean prefix)");
    // beta = C^T gamma: gamma = (C^T)^{-1} beta; K = diag(e^{-u}) (C^T)^{-1}
    const double a00 = C[0][0], a01 = C[1][0], a02 = C[2][0], a10 = C[0][1], a11 = C[1][1], a12 = C[2][1], a20 = C[0][2], a21 = C[1][2], a22 = C[2][2];
    const double inv[9] = { a11 * a22 - a12 * a21, a02 * a21 - a01 * a22, a01 * a12 - a02 * a11,
                            a12 * a20 - a10 * a22, a00 * a22 - a02 * a20, a02 * a10 - a00 * a12,
                            a10 * a21 - a11 * a20, a01 * a20 - a00 * a21, a00 * a11 - a01 * a10 };
    const double det = a00 * inv[0] + a01 * inv[3] + a02 * inv[6];
    for(int j = 0; j < 3; ++j) {
      const double w = std::exp(-xs.u[t.origin(Itr::halfedge(f, j))]) / det;
      for(int k = 0; k < 3; ++k) K[pi][3 * j + k] = w * inv[3 * j + k];
    }
  }
  return true;
}

/*
The Euclidean prefix: `ov` is the subdivision of T0 and T0' (Euclidean overlay, ov.t = T0'), `tp`
is T0' with its (Euclidean) lengths, `cs` the subdivision of T0' and T (Ptolemy part) with its
strips `xs`, `xo` those of the overlay. Every cell of the output is a piece of a polygon P of `cs`
(in a face f' of T0', a face f of T) cut by the T0 arcs in f' (the chords that bound the overlay
pieces Q of f'): all chords are straight in the Euclidean chart of f', which is also its Klein
chart. Which side of a chord a point lies on is decided by the order of the end points along the
boundary of f'; positions are chord intersections in the chart of f'. The chart of f' maps to
T0's face of Q by the isometry of Q, and to T's face f by the projective map of P.
*/
inline Status refine_by_euclidean_overlay(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& tp,
                                          const Common_subdivision& ov, const Subdivision_extra& xo,
                                          const Common_subdivision& cs, const Subdivision_extra& xs,
                                          Common_subdivision& out, std::string* message,
                                          std::vector<Mat3>* maps = nullptr)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 3> B3;
  typedef std::array<double, 2> P2;
  typedef Common_subdivision::Vertex Vertex;
  typedef Common_subdivision::Polygon Polygon;
  auto fail = [&](const std::string& m) { if(message) *message = "compute_common_subdivision: " + m; return Status::INVALID_PARAMETER; };
  const Itr& t = cs.t;
  const std::size_t nv = t0.number_of_vertices(), nf = t0.number_of_faces(), ne = t0.number_of_edges();
  const std::size_t nA = ov.vertices.size() - nv, nB = cs.vertices.size() - nv;
  const Index null = Itr::null();

  // T0' edge -> the T edge that is it (shared in the Ptolemy part)
  std::vector<Index> tp_to_t(ne, null);
  std::vector<char> tp_to_t_same(ne, 1);
  for(Index e = 0; e < Index(ne); ++e)
    if(xs.shared[e] != null) { tp_to_t[xs.shared[e]] = e; tp_to_t_same[xs.shared[e]] = xs.shared_same_direction[e]; }

  // vertices: T0's, then the crossings of T0 and T0' edges, then those of T0' and T edges, then T0 x T
  std::vector<Vertex>& V = out.vertices;
  V.assign(nv + nA + nB, Vertex());
  std::vector<Index> vt0e(V.size(), null), vte(V.size(), null); // the T0 edge, the T edge a vertex lies on
  std::vector<double> vt0p(V.size(), 0), vtp(V.size(), 0);       // its parameters along their reference halfedges
  std::vector<char> vt_known(V.size(), 1), vrec0(V.size(), 1), vrec1(V.size(), 1);
  for(Index v = 0; v < Index(nv); ++v) { V[v] = cs.vertices[v]; V[v].t0_face = ov.vertices[v].t0_face; V[v].t0_barycentric = ov.vertices[v].t0_barycentric; V[v].intermediate_edge = null; }
  for(std::size_t i = 0; i < nA; ++i) {
    const Vertex& a = ov.vertices[nv + i];
    Vertex& x = V[nv + i];
    x = a;
    x.intermediate_edge = a.t_edge; x.t_edge = null;
    const Index g0 = t0.edge_halfedge(a.t0_edge);
    vt0e[nv + i] = a.t0_edge; vt0p[nv + i] = a.t0_barycentric[(g0 + 1) % 3];
    const Index et = tp_to_t[a.t_edge];
    if(et != null) { // on a T edge
      const Index hp = tp.edge_halfedge(a.t_edge), h = t.edge_halfedge(et);
      const double s0 = a.t_barycentric[(hp + 1) % 3], s = tp_to_t_same[a.t_edge] ? s0 : 1 - s0; // from T's k, T0' chart
      // the face maps b' ~ e^{-u} b agree on the edge
      const double wk = std::exp(-xs.u[t.origin(h)]) * (1 - s), wl = std::exp(-xs.u[t.target(h)]) * s;
      const double tau = wl / (wk + wl);
      x.t_edge = et; x.t_face = Itr::face(h); x.t_barycentric = { 0, 0, 0 };
      x.t_barycentric[h % 3] = 1 - tau; x.t_barycentric[(h + 1) % 3] = tau;
      vte[nv + i] = et; vtp[nv + i] = tau;
    } else { vrec1[nv + i] = 0; x.t_face = null; }
  }
  for(std::size_t j = 0; j < nB; ++j) {
    const Vertex& c = cs.vertices[nv + j];
    Vertex& x = V[nv + nA + j];
    x = c;
    x.intermediate_edge = c.t0_edge; x.t0_edge = null;
    const Index h = t.edge_halfedge(c.t_edge);
    vte[nv + nA + j] = c.t_edge; vtp[nv + nA + j] = c.t_barycentric[(h + 1) % 3];
    const Index e0 = xo.shared[c.t0_edge];
    if(e0 != null) { // on a T0 edge
      const Index hp = tp.edge_halfedge(c.t0_edge), g0 = t0.edge_halfedge(e0);
      const double s = c.t0_barycentric[(hp + 1) % 3];
      const double tt = xo.shared_same_direction[c.t0_edge] ? s : 1 - s;
      x.t0_edge = e0; x.t0_face = Itr::face(g0); x.t0_barycentric = { 0, 0, 0 };
      x.t0_barycentric[g0 % 3] = 1 - tt; x.t0_barycentric[(g0 + 1) % 3] = tt;
      vt0e[nv + nA + j] = e0; vt0p[nv + nA + j] = tt;
    } else { vrec0[nv + nA + j] = 0; x.t0_face = null; }
  }
  auto id_ov = [&](Index v) { return v; };                                   // overlay vertex -> output
  auto id_cs = [&](Index v) { return v < nv ? v : Index(v + nA); };          // Ptolemy-part vertex -> output

  // the projective map of every polygon P of cs: final T-barycentric ~ K (T0'-barycentric)
  const std::vector<Polygon>& PP = cs.polygons;
  std::vector<Mat3> K;
  {
    std::string why;
    if(!ptolemy_polygon_maps(tp, cs, xs, K, why)) return fail(why);
  }

  // the isometry of every overlay piece Q: chart of f' -> chart of its T0 face
  const std::vector<Polygon>& QQ = ov.polygons;
  struct Iso { P2 c0, c1; double cr, sr; };
  std::vector<Iso> iso(QQ.size());
  for(std::size_t qi = 0; qi < QQ.size(); ++qi) {
    const Polygon& Q = QQ[qi];
    const auto ch1 = face_chart(tp, Q.t_face), ch0 = face_chart(t0, Q.t0_face);
    const std::size_t n = Q.vertices.size();
    std::vector<P2> a(n), b(n);
    P2 ca = { 0, 0 }, cb = { 0, 0 };
    for(std::size_t c = 0; c < n; ++c) {
      a[c] = chart_point(ch1, Q.t_barycentric[c]); b[c] = chart_point(ch0, Q.t0_barycentric[c]);
      for(int d = 0; d < 2; ++d) { ca[d] += a[c][d] / double(n); cb[d] += b[c][d] / double(n); }
    }
    double re = 0, im = 0; // sum (b - cb) conj(a - ca)
    for(std::size_t c = 0; c < n; ++c) {
      const double ax = a[c][0] - ca[0], ay = a[c][1] - ca[1], bx = b[c][0] - cb[0], by = b[c][1] - cb[1];
      re += bx * ax + by * ay; im += by * ax - bx * ay;
    }
    const double r = std::hypot(re, im);
    iso[qi] = Iso{ ca, cb, re / r, im / r };
  }

  // polygons and pieces by face of T0'
  std::vector<std::vector<std::size_t> > P_of(nf), Q_of(nf);
  for(std::size_t pi = 0; pi < PP.size(); ++pi) P_of[PP[pi].t0_face].push_back(pi);
  for(std::size_t qi = 0; qi < QQ.size(); ++qi) Q_of[QQ[qi].t_face].push_back(qi);

  struct Cell { std::vector<Overlay_point> c; std::size_t P; int arc; int side; };
  std::vector<Overlay_arc> arcs;
  std::map<std::pair<Index, Index>, int> arc_of;
  std::map<std::pair<int, int>, Index> cut_vertex;
  std::vector<Cell> cells, next;
  for(Index fp = 0; fp < Index(nf); ++fp) {
    const auto chp = face_chart(tp, fp);
    arcs.clear(); arc_of.clear(); cut_vertex.clear(); cells.clear();
    auto on = [&](const Overlay_point& p, int a) {
      if(p.pos < 0) return p.alpha == a || p.beta == a;
      return p.v == arcs[std::size_t(a)].v[0] || p.v == arcs[std::size_t(a)].v[1];
    };
    auto inside = [&](double x, const Overlay_arc& a) {
      const double lo = (std::min)(a.pos[0], a.pos[1]), hi = (std::max)(a.pos[0], a.pos[1]);
      return x > lo && x < hi;
    };
    auto side_of = [&](const Overlay_point& p, int ai) -> int {
      if(on(p, ai)) return 0;
      const Overlay_arc& a = arcs[std::size_t(ai)];
      if(p.pos >= 0) { // (an equal position: a T edge through the end point of a T0 arc, i.e. the same curve)
        if(p.pos == a.pos[0] || p.pos == a.pos[1]) return 0;
        return inside(p.pos, a) ? 1 : -1;
      }
      const Overlay_arc& b = arcs[std::size_t(p.alpha)];
      for(int k = 0; k < 2; ++k)
        if(b.v[k] != a.v[0] && b.v[k] != a.v[1]) return inside(b.pos[k], a) ? 1 : -1;
      return 0;
    };
    auto key = [](Index a, Index b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
    // the T0 arcs (chords of the overlay pieces)
    for(std::size_t qi : Q_of[fp]) {
      const Polygon& Q = QQ[qi];
      const std::size_t n = Q.vertices.size();
      for(std::size_t c = 0; c < n; ++c) {
        const std::size_t d = (c + 1) % n;
        const Overlay_point p = overlay_point(id_ov(Q.vertices[c]), Q.t_barycentric[c]), q = overlay_point(id_ov(Q.vertices[d]), Q.t_barycentric[d]);
        if(p.pos < 0 || q.pos < 0) return fail("an overlay vertex is not on its face of T0'");
        if(common_side(p, q) >= 0) continue;
        auto it = arc_of.find(key(p.v, q.v));
        int ai;
        if(it == arc_of.end()) {
          Overlay_arc a;
          a.t0_arc = true; a.v[0] = p.v; a.v[1] = q.v; a.pos[0] = p.pos; a.pos[1] = q.pos; a.b[0] = p.b; a.b[1] = q.b;
          a.piece[0] = a.piece[1] = -1;
          a.edge = vt0e[p.v >= nv ? p.v : q.v];
          if(a.edge == null) return fail("a T0 arc between two corners (Euclidean prefix)");
          const Index g0 = t0.edge_halfedge(a.edge);
          for(int k = 0; k < 2; ++k) {
            const Index w = a.v[k];
            if(w >= nv) a.param[k] = vt0p[w];
            else a.param[k] = (t0.origin(g0) == w && !(t0.target(g0) == w && vt0p[a.v[1 - k]] > 0.5)) ? 0 : 1;
          }
          ai = int(arcs.size());
          arcs.push_back(a);
          arc_of[key(p.v, q.v)] = ai;
        } else ai = it->second;
        // the side of Q: a corner of Q not on the arc
        for(std::size_t e = 0; e < n; ++e) {
          const Overlay_point r = overlay_point(id_ov(Q.vertices[e]), Q.t_barycentric[e]);
          if(r.v == arcs[std::size_t(ai)].v[0] || r.v == arcs[std::size_t(ai)].v[1]) continue;
          arcs[std::size_t(ai)].piece[inside(r.pos, arcs[std::size_t(ai)]) ? 0 : 1] = int(qi);
          break;
        }
      }
    }
    const std::size_t n_t0_arcs = arcs.size();
    // the cells: the polygons of cs in fp, with their T arcs
    for(std::size_t pi : P_of[fp]) {
      const Polygon& P = PP[pi];
      Cell cell;
      cell.P = pi; cell.arc = -1; cell.side = 0;
      const std::size_t n = P.vertices.size();
      for(std::size_t c = 0; c < n; ++c) {
        cell.c.push_back(overlay_point(id_cs(P.vertices[c]), P.t0_barycentric[c]));
        if(cell.c.back().pos < 0) return fail("a vertex of the Ptolemy part is not on its face of T0'");
      }
      for(std::size_t c = 0; c < n; ++c) {
        const Overlay_point &p = cell.c[c], &q = cell.c[(c + 1) % n];
        if(common_side(p, q) >= 0 || arc_of.count(key(p.v, q.v))) continue;
        Overlay_arc a;
        a.t0_arc = false; a.v[0] = p.v; a.v[1] = q.v; a.pos[0] = p.pos; a.pos[1] = q.pos; a.b[0] = p.b; a.b[1] = q.b;
        a.piece[0] = a.piece[1] = -1; a.param[0] = a.param[1] = 0;
        a.edge = vte[p.v >= nv ? p.v : q.v];
        arc_of[key(p.v, q.v)] = int(arcs.size());
        arcs.push_back(a);
      }
      cells.push_back(cell);
    }
    // the chord of the cell side p -> q
    auto chord = [&](const Overlay_point& p, const Overlay_point& q) -> int {
      if(p.pos < 0 || q.pos < 0) {
        const Overlay_point& r = p.pos < 0 ? p : q;
        for(int a : { r.alpha, r.beta }) if(a >= 0 && on(p, a) && on(q, a)) return a;
        return -1;
      }
      auto it = arc_of.find(key(p.v, q.v));
      return it == arc_of.end() ? -1 : it->second;
    };
    // cut every cell by every T0 arc
    for(std::size_t ai = 0; ai < n_t0_arcs; ++ai) {
      const Overlay_arc& A = arcs[ai];
      next.clear();
      for(Cell& cell : cells) {
        const std::size_t n = cell.c.size();
        std::vector<int> sd(n);
        bool plus = false, minus = false;
        for(std::size_t c = 0; c < n; ++c) { sd[c] = side_of(cell.c[c], int(ai)); plus |= sd[c] > 0; minus |= sd[c] < 0; }
        if(!(plus && minus)) { next.push_back(std::move(cell)); continue; }
        Cell cp, cm;
        cp.P = cm.P = cell.P; cp.arc = cm.arc = int(ai); cp.side = 0; cm.side = 1;
        for(std::size_t c = 0; c < n; ++c) {
          const std::size_t d = (c + 1) % n;
          if(sd[c] >= 0) cp.c.push_back(cell.c[c]);
          if(sd[c] <= 0) cm.c.push_back(cell.c[c]);
          if(sd[c] * sd[d] >= 0) continue;
          const Overlay_point &p = cell.c[c], &q = cell.c[d];
          Overlay_point X;
          if(common_side(p, q) >= 0) { // the arc's end point on this piece of the boundary
            int k = -1;
            for(int w = 0; w < 2; ++w) {
              const double x = A.pos[w];
              const bool between = p.pos < q.pos ? (x > p.pos && x < q.pos) : (x > p.pos || x < q.pos);
              if(between) k = w;
            }
            if(k < 0) return fail("a T0 arc leaves a cell through no end point (Euclidean prefix)");
            X = overlay_point(A.v[k], A.b[k]);
          } else {
            const int bi = chord(p, q);
            if(bi < 0 || arcs[std::size_t(bi)].t0_arc) return fail("two T0 arcs cross, or a cell side is not a chord (Euclidean prefix)");
            const Overlay_arc& Bc = arcs[std::size_t(bi)];
            auto it = cut_vertex.find(std::make_pair(int(ai), bi));
            Index vid;
            double sigma;
            const P2 p1 = chart_point(chp, A.b[0]), p2 = chart_point(chp, A.b[1]);
            const P2 q1 = chart_point(chp, Bc.b[0]), q2 = chart_point(chp, Bc.b[1]);
            const double o1 = orient2(q1, q2, p1), o2 = orient2(q1, q2, p2);
            sigma = o1 / (o1 - o2);
            if(!(sigma > 0 && sigma < 1)) sigma = (std::min)(1.0, (std::max)(0.0, sigma));
            if(it == cut_vertex.end()) {
              vid = Index(V.size());
              cut_vertex[std::make_pair(int(ai), bi)] = vid;
              Vertex x;
              x.t0_vertex = null; x.t0_edge = A.edge; x.t_edge = Bc.edge; x.intermediate_edge = null;
              const double tt = (1 - sigma) * A.param[0] + sigma * A.param[1];
              const Index g0 = t0.edge_halfedge(A.edge);
              x.t0_face = Itr::face(g0); x.t0_barycentric = { 0, 0, 0 };
              x.t0_barycentric[g0 % 3] = 1 - tt; x.t0_barycentric[(g0 + 1) % 3] = tt;
              x.t_face = null; x.t_barycentric = { 0, 0, 0 };
              V.push_back(x);
              vt0e.push_back(A.edge); vt0p.push_back(tt); vte.push_back(Bc.edge); vtp.push_back(0);
              vt_known.push_back(0); vrec0.push_back(1); vrec1.push_back(1);
            } else vid = it->second;
            X.v = vid; X.pos = -1; X.alpha = int(ai); X.beta = bi;
            for(int k = 0; k < 3; ++k) X.b[k] = (1 - sigma) * A.b[0][k] + sigma * A.b[1][k];
          }
          cp.c.push_back(X); cm.c.push_back(X);
        }
        next.push_back(std::move(cp)); next.push_back(std::move(cm));
      }
      cells.swap(next);
    }
    // output
    for(const Cell& cell : cells) {
      const Polygon& P = PP[cell.P];
      int qi = -1;
      if(cell.arc >= 0) qi = arcs[std::size_t(cell.arc)].piece[cell.side];
      else {
        const std::size_t n = cell.c.size();
        for(std::size_t c = 0; c < n && qi < 0; ++c) {
          const Overlay_point &p = cell.c[c], &q = cell.c[(c + 1) % n];
          const int s = common_side(p, q);
          if(s < 0) continue;
          const double mid = 0.5 * (side_parameter(p, s) + side_parameter(q, s));
          for(std::size_t qj : Q_of[fp]) {
            const Polygon& Q = QQ[qj];
            const std::size_t m = Q.vertices.size();
            for(std::size_t e = 0; e < m && qi < 0; ++e) {
              const Overlay_point a = overlay_point(Q.vertices[e], Q.t_barycentric[e]), b = overlay_point(Q.vertices[(e + 1) % m], Q.t_barycentric[(e + 1) % m]);
              if(common_side(a, b) != s) continue;
              const double ta = side_parameter(a, s), tb = side_parameter(b, s);
              if(mid > (std::min)(ta, tb) && mid < (std::max)(ta, tb)) qi = int(qj);
            }
            if(qi >= 0) break;
          }
        }
      }
      if(qi < 0) return fail("a cell in no overlay piece (Euclidean prefix)");
      const Polygon& Q = QQ[std::size_t(qi)];
      const Iso& I = iso[std::size_t(qi)];
      const Index g = Q.t0_face, f = P.t_face;
      const auto ch0 = face_chart(t0, g);
      const double A0 = orient2(ch0[0], ch0[1], ch0[2]);
      Polygon out_p;
      out_p.t0_face = g; out_p.t_face = f;
      for(const Overlay_point& x : cell.c) {
        const Index v = x.v;
        // T0 side
        const P2 pf = chart_point(chp, x.b);
        const double dx = pf[0] - I.c0[0], dy = pf[1] - I.c0[1];
        const P2 pg = { I.c1[0] + I.cr * dx - I.sr * dy, I.c1[1] + I.sr * dx + I.cr * dy };
        B3 b0 = { orient2(pg, ch0[1], ch0[2]) / A0, orient2(ch0[0], pg, ch0[2]) / A0, orient2(ch0[0], ch0[1], pg) / A0 };
        B3 e0b = { 0, 0, 0 };
        if(v < nv) {
          int best = -1;
          for(int k = 0; k < 3; ++k) if(t0.origin(Itr::halfedge(g, k)) == v && (best < 0 || b0[k] > b0[best])) best = k;
          if(best < 0) return fail("a vertex is not a corner of its T0 face (Euclidean prefix)");
          e0b[best] = 1;
        } else if(vt0e[v] != null) {
          int best = -1;
          for(int k = 0; k < 3; ++k) if(t0.edge(Itr::halfedge(g, k)) == vt0e[v] && (best < 0 || b0[(k + 2) % 3] < b0[(best + 2) % 3])) best = k;
          if(best < 0) return fail("a vertex is not on its T0 edge (Euclidean prefix)");
          const Index H = Itr::halfedge(g, best);
          const double tt = vt0p[v];
          const bool ref = t0.edge_halfedge(vt0e[v]) == H;
          e0b[H % 3] = ref ? 1 - tt : tt; e0b[(H + 1) % 3] = ref ? tt : 1 - tt;
        } else if(vrec0[v]) e0b = V[v].t0_barycentric;
        else { V[v].t0_face = g; V[v].t0_barycentric = b0; vrec0[v] = 1; e0b = b0; }
        for(int k = 0; k < 3; ++k) out.max_correspondence_error = (std::max)(out.max_correspondence_error, std::fabs(e0b[k] - b0[k]));
        // T side
        const B3 b1 = apply_projective(K[cell.P], x.b);
        B3 e1b = { 0, 0, 0 };
        if(v < nv) {
          int best = -1;
          for(int k = 0; k < 3; ++k) if(t.origin(Itr::halfedge(f, k)) == v && (best < 0 || b1[k] > b1[best])) best = k;
          if(best < 0) return fail("a vertex is not a corner of its T face (Euclidean prefix)");
          e1b[best] = 1;
        } else if(vte[v] != null) {
          int best = -1;
          for(int k = 0; k < 3; ++k) if(t.edge(Itr::halfedge(f, k)) == vte[v] && (best < 0 || b1[(k + 2) % 3] < b1[(best + 2) % 3])) best = k;
          if(best < 0) return fail("a vertex is not on its T edge (Euclidean prefix)");
          const Index H = Itr::halfedge(f, best);
          const bool ref = t.edge_halfedge(vte[v]) == H;
          if(!vt_known[v]) {
            const double s = b1[(H + 1) % 3] / (b1[H % 3] + b1[(H + 1) % 3]);
            vtp[v] = ref ? s : 1 - s;
            vt_known[v] = 1;
            const Index h = t.edge_halfedge(vte[v]);
            V[v].t_face = Itr::face(h); V[v].t_barycentric = { 0, 0, 0 };
            V[v].t_barycentric[h % 3] = 1 - vtp[v]; V[v].t_barycentric[(h + 1) % 3] = vtp[v];
          }
          const double tau = vtp[v];
          e1b[H % 3] = ref ? 1 - tau : tau; e1b[(H + 1) % 3] = ref ? tau : 1 - tau;
        } else if(vrec1[v]) e1b = V[v].t_barycentric;
        else { V[v].t_face = f; V[v].t_barycentric = b1; vrec1[v] = 1; e1b = b1; }
        for(int k = 0; k < 3; ++k) out.max_projective_map_error = (std::max)(out.max_projective_map_error, std::fabs(e1b[k] - b1[k]));
        out_p.vertices.push_back(v);
        out_p.t0_barycentric.push_back(e0b);
        out_p.t_barycentric.push_back(e1b);
      }
      out.polygons.push_back(std::move(out_p));
      if(maps) { // T-barycentric -> T0'-barycentric (K^-1) -> chart of f' -> isometry -> chart of g -> T0-barycentric
        const Mat3 iso_m = { { I.cr, -I.sr, I.c1[0] - (I.cr * I.c0[0] - I.sr * I.c0[1]),
                               I.sr, I.cr, I.c1[1] - (I.sr * I.c0[0] + I.cr * I.c0[1]), 0, 0, 1 } };
        maps->push_back(mat3_mul(mat3_adjugate(chart_matrix(ch0)),
                                 mat3_mul(iso_m, mat3_mul(chart_matrix(chp), mat3_adjugate(K[cell.P])))));
      }
    }
  }
  for(std::size_t v = 0; v < V.size(); ++v)
    if(!vrec0[v] || !vrec1[v] || !vt_known[v]) return fail("vertex " + std::to_string(v) + " is in no polygon (Euclidean prefix)");
  return Status::OK;
}

/// the coordinates `b` in face `f` of `tr` of a point of edge `e` (a side of f), rewritten in
/// face(tr.edge_halfedge(e)) exactly on e (the side's opposite coordinate 0); false if e is not a side of f
inline bool onto_edge(const Intrinsic_triangulation& tr, Intrinsic_triangulation::Index& f, std::array<double, 3>& b,
                      Intrinsic_triangulation::Index e)
{
  typedef Intrinsic_triangulation Itr;
  int side = -1;
  for(int k = 0; k < 3; ++k)
    if(tr.edge(Itr::halfedge(f, k)) == e && (side < 0 || b[(k + 2) % 3] < b[(side + 2) % 3])) side = k;
  if(side < 0) return false;
  const Itr::Index S = Itr::halfedge(f, side), H = tr.edge_halfedge(e);
  double wo = (std::max)(0.0, b[S % 3]), wt = (std::max)(0.0, b[(S + 1) % 3]); // origin(S), target(S)
  const double sum = wo + wt;
  wo /= sum; wt /= sum;
  b = { { 0, 0, 0 } };
  if(S == H) { b[H % 3] = wo; b[(H + 1) % 3] = wt; }
  else { b[H % 3] = wt; b[(H + 1) % 3] = wo; } // S = twin(H) runs backwards
  f = Itr::face(H);
  return true;
}

/*
The Euclidean suffix: `cs` is a common subdivision of T0 and T_D (its polygons in T_D's faces with
the final metric `lengths`, `maps[P]` the projective map of polygon P from its T-barycentric to its
T0-barycentric coordinates), and the `n` flips `seq` are Euclidean flips of the final metric. They
keep the metric, so the correspondence from T0 is unchanged: every polygon is cut by the new
diagonals, straight segments in the Euclidean chart of the flipped quad. The T0 edges bend where
they crossed the removed diagonals (in the quad's chart: the two faces are different Klein charts),
so those crossings stay vertices, and the polygons are pieces of (face of T0) x (face of T_D) x
(face of T). A new vertex is the crossing of a new diagonal with a polygon side; its T0 coordinates
come from the projective map of the polygon (both polygons on a side give them: the deviation is
`max_suffix_map_error`). A run of flips of one edge is one Euclidean flip if its length is odd (an
undo is three flips), a relabelling if it is even. Side tests are made once per vertex and flip
(consistent between the polygons that share it); a vertex within 1e-10 (relative to the
diagonal) of the new diagonal is put on it (e.g. the mirror of a symmetric double, where the
diagonal restores a mirror edge).
*/
inline Status euclidean_suffix(const Intrinsic_triangulation& t0, Common_subdivision& cs, std::vector<Mat3>& maps,
                               std::vector<double>& lengths, const Intrinsic_triangulation::Index* seq, std::size_t n,
                               std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  typedef std::array<double, 3> B3;
  typedef Common_subdivision::Vertex Vertex;
  typedef Common_subdivision::Polygon Polygon;
  auto fail = [&](const std::string& m) { if(message) *message = "compute_common_subdivision: " + m + " (Euclidean suffix)"; return Status::INVALID_PARAMETER; };
  Itr& T = cs.t;
  const Index null = Itr::null();
  const std::size_t nv = t0.number_of_vertices(), ne = T.number_of_edges();
  std::vector<Polygon>& PP = cs.polygons;
  std::vector<Vertex>& V = cs.vertices;
  if(maps.size() != PP.size()) return fail("the polygons have no projective maps");
  std::vector<std::vector<std::size_t> > of_face(T.number_of_faces());
  for(std::size_t p = 0; p < PP.size(); ++p) of_face[PP[p].t_face].push_back(p);
  std::vector<char> flipped(ne, 0);
  std::vector<int> stamp(V.size(), -1), vside(V.size(), 0);
  std::vector<double> vorient(V.size(), 0);
  // the parameter of a point of T0 edge e0 (barycentric b in face g) along t0.edge_halfedge(e0)
  auto t0_param = [&](Index g, const B3& b, Index e0) {
    Index f = g;
    B3 c = b;
    if(!onto_edge(t0, f, c, e0)) return -1.0;
    return c[(t0.edge_halfedge(e0) + 1) % 3];
  };
  int step = 0;
  for(std::size_t s = 0; s < n; ++step) {
    const Index e = seq[s];
    if(e >= Index(ne)) return fail("edge " + std::to_string(e) + " does not exist");
    std::size_t run = 1;
    while(s + run < n && seq[s + run] == e) ++run;
    s += run;
    const bool geometric = run % 2 == 1;
    if(T.is_boundary_edge(e)) return fail("boundary edge " + std::to_string(e) + " cannot flip");
    const Index h = T.edge_halfedge(e), w = T.twin(h);
    const Index f[2] = { Itr::face(h), Itr::face(w) };
    if(f[0] == f[1]) return fail("edge " + std::to_string(e) + " has one face on both sides");
    // the quad's corners i, j, k, l (labels 0..3) in its chart; per halfedge of the two faces, the label of its origin
    const Index slot[6] = { h, Itr::next(h), Itr::prev(h), w, Itr::next(w), Itr::prev(w) };
    int label[6] = { 0, 1, 2, 1, 0, 3 };
    auto label_of = [&](Index g) { for(int q = 0; q < 6; ++q) if(slot[q] == g) return q; return -1; };
    const Index vertex_of[4] = { T.origin(h), T.origin(w), T.origin(Itr::prev(h)), T.origin(Itr::prev(w)) };
    double q5[5];
    quad_lengths(T, lengths, e, q5); // ik, jk, il, jl, ij
    P2 P[4];
    P[0] = P2{ { 0, 0 } }; P[1] = P2{ { q5[4], 0 } };
    P[2] = apex_position(P[0], P[1], q5[0], q5[1]);
    P[3] = apex_position(P[1], P[0], q5[3], q5[2]);
    const Index side_edge[4] = { T.edge(Itr::prev(h)), T.edge(Itr::next(h)), T.edge(Itr::next(w)), T.edge(Itr::prev(w)) }; // ik, jk, il, jl
    double new_length = lengths[e];
    if(geometric) {
      new_length = euclidean_flip_length(q5);
      const double oi = orient2(P[2], P[3], P[0]), oj = orient2(P[2], P[3], P[1]);
      if(!(new_length > 0) || !(oi * oj < 0) || !(orient2(P[0], P[1], P[2]) > 0) || !(orient2(P[1], P[0], P[3]) > 0))
        return fail("the quad of edge " + std::to_string(e) + " is not convex in the final metric");
    }
    // old faces: per face, per corner, the label
    int old_label[2][3];
    for(int a = 0; a < 2; ++a) for(int c = 0; c < 3; ++c) old_label[a][c] = label[label_of(Itr::halfedge(f[a], c))];
    // the flips, with the labels they move
    for(std::size_t r = 0; r < run; ++r) {
      const Index hh = T.edge_halfedge(e), ww = T.twin(hh);
      const int qi = label_of(hh), qj = label_of(ww), qk = label_of(Itr::prev(hh)), ql = label_of(Itr::prev(ww));
      const int qn = label_of(Itr::next(hh)), qm = label_of(Itr::next(ww));
      if(qi < 0 || qj < 0 || qk < 0 || ql < 0 || qn < 0 || qm < 0) return fail("flip of edge " + std::to_string(e) + " left its quad");
      const int li = label[qi], lj = label[qj], lk = label[qk], ll = label[ql];
      if(!T.flip_edge(e)) return fail("flip of edge " + std::to_string(e) + " is refused");
      label[qi] = lk; label[qn] = ll; label[qk] = lj; label[qj] = ll; label[qm] = lk; label[ql] = li;
    }
    for(int q = 0; q < 6; ++q)
      if(T.origin(slot[q]) != vertex_of[label[q]]) return fail("flip of edge " + std::to_string(e) + ": inconsistent relabelling");
    int new_label[2][3];
    for(int a = 0; a < 2; ++a) for(int c = 0; c < 3; ++c) new_label[a][c] = label[label_of(Itr::halfedge(f[a], c))];
    if(geometric) {
      lengths[e] = new_length;
      const std::vector<double>& lp = cs.ptolemy_lengths;
      cs.ptolemy_lengths[e] = (lp[side_edge[0]] * lp[side_edge[3]] + lp[side_edge[1]] * lp[side_edge[2]]) / lp[e];
      flipped[e] = 1;
    }
    // the new faces: which one holds label 0 (i), which label 1 (j)
    auto has = [&](const int* lab, int x) { return lab[0] == x || lab[1] == x || lab[2] == x; };
    int face_of_i = has(new_label[0], 0) ? 0 : 1, face_of_j = has(new_label[0], 1) ? 0 : 1;
    if(geometric ? face_of_i == face_of_j : false) return fail("flip of edge " + std::to_string(e) + ": i and j in one face");
    for(int a = 0; a < 2; ++a)
      if(orient2(P[new_label[a][0]], P[new_label[a][1]], P[new_label[a][2]]) <= 0)
        return fail("flip of edge " + std::to_string(e) + ": a new face is not positively oriented");
    // the diagonal's pair of labels, after
    const int d0 = geometric ? 2 : 0, d1 = geometric ? 3 : 1;
    const double dlen = std::hypot(P[d1][0] - P[d0][0], P[d1][1] - P[d0][1]);
    const double sign_i = orient2(P[2], P[3], P[0]) > 0 ? 1 : -1;
    // the old polygons
    std::vector<std::size_t> polys = of_face[f[0]];
    polys.insert(polys.end(), of_face[f[1]].begin(), of_face[f[1]].end());
    of_face[f[0]].clear(); of_face[f[1]].clear();
    struct Corner { Index v; P2 x; B3 b_old; B3 b0; int zero_pair_a, zero_pair_b; bool on_diagonal; };
    // a corner's chart point and the label pairs of the quad sides it lies on
    auto make_corner = [&](int a, Index v, const B3& b, const B3& b0) {
      Corner c;
      c.v = v; c.b_old = b; c.b0 = b0; c.on_diagonal = false;
      c.x = P2{ { 0, 0 } };
      for(int k = 0; k < 3; ++k) { c.x[0] += b[k] * P[old_label[a][k]][0]; c.x[1] += b[k] * P[old_label[a][k]][1]; }
      c.zero_pair_a = c.zero_pair_b = -1; // bit masks of labels of the sides it is on (up to two)
      for(int k = 0; k < 3; ++k)
        if(b[k] == 0) {
          const int mask = (1 << old_label[a][(k + 1) % 3]) | (1 << old_label[a][(k + 2) % 3]);
          if(c.zero_pair_a < 0) c.zero_pair_a = mask; else c.zero_pair_b = mask;
        }
      return c;
    };
    // coordinates in new face a2 of a corner, exact on the sides it is on
    auto new_bary = [&](int a2, const Corner& c, int hot_label) {
      B3 b;
      const int* L = new_label[a2];
      if(hot_label >= 0) {
        b = { { 0, 0, 0 } };
        for(int k = 0; k < 3; ++k) if(L[k] == hot_label) b[k] = 1;
        return b;
      }
      const double A = orient2(P[L[0]], P[L[1]], P[L[2]]);
      b = { { orient2(c.x, P[L[1]], P[L[2]]) / A, orient2(P[L[0]], c.x, P[L[2]]) / A, orient2(P[L[0]], P[L[1]], c.x) / A } };
      const int dmask = (1 << d0) | (1 << d1);
      for(int k = 0; k < 3; ++k) {
        const int mask = (1 << L[(k + 1) % 3]) | (1 << L[(k + 2) % 3]);
        const bool diagonal_side = mask == dmask;
        const bool on_old = (c.zero_pair_a == mask || c.zero_pair_b == mask) && (!geometric || mask != 3); // not the removed ij
        if((diagonal_side && c.on_diagonal) || on_old) b[k] = 0;
      }
      double sum = 0;
      for(int k = 0; k < 3; ++k) { b[k] = (std::max)(0.0, b[k]); sum += b[k]; }
      for(int k = 0; k < 3; ++k) b[k] /= sum;
      return b;
    };
    // the map from new-face coordinates to old-face coordinates (the columns: the new corners in the old face)
    auto change_of_face = [&](int a, int a2) {
      Mat3 B;
      const int* Lo = old_label[a];
      const double A = orient2(P[Lo[0]], P[Lo[1]], P[Lo[2]]);
      for(int c = 0; c < 3; ++c) {
        const P2& x = P[new_label[a2][c]];
        const B3 b = { { orient2(x, P[Lo[1]], P[Lo[2]]) / A, orient2(P[Lo[0]], x, P[Lo[2]]) / A, orient2(P[Lo[0]], P[Lo[1]], x) / A } };
        for(int k = 0; k < 3; ++k) B[3 * k + c] = (Lo[k] == new_label[a2][c]) ? 1.0 : (has(Lo, new_label[a2][c]) ? 0.0 : b[k]);
      }
      return B;
    };
    struct Cut { Index v; P2 x; Index t0_face; B3 b0; Index e0; };
    std::map<std::pair<Index, Index>, std::vector<Cut> > cut_of; // polygon side (vertex pair) -> the new vertices on it
    for(std::size_t p : polys) {
      const Polygon Pg = PP[p];
      const Mat3 map_p = maps[p];
      const int a = Pg.t_face == f[0] ? 0 : 1;
      const std::size_t m = Pg.vertices.size();
      std::vector<Corner> C(m);
      std::vector<int> hot(m, -1), sd(m, 1);
      std::vector<double> od(m, 0);
      for(std::size_t c = 0; c < m; ++c) {
        const Index v = Pg.vertices[c];
        C[c] = make_corner(a, v, Pg.t_barycentric[c], Pg.t0_barycentric[c]);
        if(v < Index(nv)) {
          for(int k = 0; k < 3; ++k) if(Pg.t_barycentric[c][k] == 1) hot[c] = old_label[a][k];
          if(hot[c] < 0) return fail("a vertex of T is not a corner of its face");
          if(geometric) {
            sd[c] = hot[c] >= 2 ? 0 : (hot[c] == 0 ? int(sign_i) : -int(sign_i));
            od[c] = hot[c] >= 2 ? 0.0 : orient2(P[2], P[3], P[hot[c]]);
          }
          continue;
        }
        if(!geometric) continue;
        if(stamp[v] != step) {
          stamp[v] = step;
          const double o = orient2(P[2], P[3], C[c].x);
          vorient[v] = o;
          vside[v] = std::fabs(o) <= Tolerances::subdivision_on_diagonal * dlen * dlen ? 0 : (o > 0 ? 1 : -1);
          if(V[v].t_edge == e) V[v].t_edge = null; // on the removed diagonal: now inside a face
          if(vside[v] == 0) V[v].t_edge = e;       // on the new one
        }
        sd[c] = vside[v];
        od[c] = vorient[v];
        C[c].on_diagonal = sd[c] == 0;
      }
      bool plus = false, minus = false;
      for(std::size_t c = 0; c < m; ++c) { plus |= sd[c] > 0; minus |= sd[c] < 0; }
      if(!plus && !minus) return fail("a polygon lies on the new diagonal of edge " + std::to_string(e));
      std::vector<Corner> piece[2];
      std::vector<int> piece_hot[2];
      int piece_face[2] = { -1, -1 };
      if(!geometric) { // a relabelling: the face with the same corners
        piece[0] = C; piece_hot[0] = hot;
        for(int a2 = 0; a2 < 2; ++a2)
          if(has(new_label[a2], old_label[a][0]) && has(new_label[a2], old_label[a][1]) && has(new_label[a2], old_label[a][2])) piece_face[0] = a2;
        if(piece_face[0] < 0) return fail("flip of edge " + std::to_string(e) + ": an even run changed the faces");
      } else if(!(plus && minus)) {
        piece[0] = C; piece_hot[0] = hot;
        piece_face[0] = (plus ? 1 : -1) == int(sign_i) ? face_of_i : face_of_j;
      } else {
        piece_face[0] = int(sign_i) == 1 ? face_of_i : face_of_j;  // side > 0
        piece_face[1] = int(sign_i) == 1 ? face_of_j : face_of_i;  // side < 0
        for(std::size_t c = 0; c < m; ++c) {
          const std::size_t d = (c + 1) % m;
          if(sd[c] >= 0) { piece[0].push_back(C[c]); piece_hot[0].push_back(hot[c]); }
          if(sd[c] <= 0) { piece[1].push_back(C[c]); piece_hot[1].push_back(hot[c]); }
          if(sd[c] * sd[d] >= 0) continue;
          const double sigma = od[c] / (od[c] - od[d]);
          Corner X;
          X.x = P2{ { C[c].x[0] + sigma * (C[d].x[0] - C[c].x[0]), C[c].x[1] + sigma * (C[d].x[1] - C[c].x[1]) } };
          X.zero_pair_a = X.zero_pair_b = -1;
          for(int k = 0; k < 3; ++k) {
            const bool z = C[c].b_old[k] == 0 && C[d].b_old[k] == 0;
            X.b_old[k] = z ? 0.0 : (1 - sigma) * C[c].b_old[k] + sigma * C[d].b_old[k];
            if(z) X.zero_pair_a = (1 << old_label[a][(k + 1) % 3]) | (1 << old_label[a][(k + 2) % 3]);
          }
          X.on_diagonal = true;
          // its T0 coordinates by the polygon's projective map, exact on the T0 side the polygon side is on
          B3 b0 = apply_projective(map_p, X.b_old);
          int zero = -1;
          for(int k = 0; k < 3; ++k) if(C[c].b0[k] == 0 && C[d].b0[k] == 0) { b0[k] = 0; zero = k; }
          double sum = 0;
          for(int k = 0; k < 3; ++k) { b0[k] = (std::max)(0.0, b0[k]); sum += b0[k]; }
          if(!(sum > 0)) return fail("a new vertex has no input coordinates (" + std::to_string(b0[0]) + ", " + std::to_string(b0[1]) + ", " + std::to_string(b0[2]) + ")");
          for(int k = 0; k < 3; ++k) b0[k] /= sum;
          X.b0 = b0;
          const Index e0 = zero >= 0 ? t0.edge(Itr::halfedge(Pg.t0_face, (zero + 1) % 3)) : null;
          const Index vc = C[c].v, vd = C[d].v;
          std::vector<Cut>& found = cut_of[std::make_pair((std::min)(vc, vd), (std::max)(vc, vd))];
          Index id = null;
          for(const Cut& k : found) {
            if(std::hypot(k.x[0] - X.x[0], k.x[1] - X.x[1]) > Tolerances::subdivision_same_point * dlen) continue;
            id = k.v;
            double dev = -1;
            if(k.t0_face == Pg.t0_face) { dev = 0; for(int j = 0; j < 3; ++j) dev = (std::max)(dev, std::fabs(k.b0[j] - b0[j])); }
            else if(e0 != null && k.e0 == e0) dev = std::fabs(t0_param(k.t0_face, k.b0, e0) - t0_param(Pg.t0_face, b0, e0));
            if(dev >= 0) cs.max_suffix_map_error = (std::max)(cs.max_suffix_map_error, dev);
            break;
          }
          if(id == null) {
            id = Index(V.size());
            Vertex x;
            x.t0_vertex = null; x.t0_edge = e0; x.t_edge = e;
            x.t0_face = Pg.t0_face; x.t0_barycentric = b0;
            if(e0 != null && !onto_edge(t0, x.t0_face, x.t0_barycentric, e0)) return fail("a new vertex is not on its input edge");
            x.t_face = null; x.t_barycentric = { { 0, 0, 0 } };
            x.intermediate_edge = V[vc].intermediate_edge == V[vd].intermediate_edge ? V[vc].intermediate_edge : null;
            V.push_back(x);
            stamp.push_back(step); vside.push_back(0); vorient.push_back(0);
            found.push_back(Cut{ id, X.x, Pg.t0_face, b0, e0 });
          }
          X.v = id;
          piece[0].push_back(X); piece[1].push_back(X);
          piece_hot[0].push_back(-1); piece_hot[1].push_back(-1);
        }
      }
      for(int pc = 0; pc < 2; ++pc) {
        if(piece_face[pc] < 0) continue;
        if(piece[pc].size() < 3) return fail("a degenerate piece of a polygon cut by edge " + std::to_string(e));
        const int a2 = piece_face[pc];
        Polygon Q;
        Q.t0_face = Pg.t0_face; Q.t_face = f[a2];
        for(std::size_t c = 0; c < piece[pc].size(); ++c) {
          Q.vertices.push_back(piece[pc][c].v);
          Q.t0_barycentric.push_back(piece[pc][c].b0);
          Q.t_barycentric.push_back(new_bary(a2, piece[pc][c], piece_hot[pc][c]));
          const B3& b = Q.t_barycentric.back();
          if(!(std::fabs(b[0] + b[1] + b[2] - 1) < Tolerances::subdivision_barycentric)) return fail("a corner of a piece is not in its new face (edge " + std::to_string(e) + ")");
        }
        const Mat3 M = mat3_mul(map_p, change_of_face(a, a2));
        std::size_t id = p;
        if(pc == 1 && piece_face[0] >= 0) { id = PP.size(); PP.push_back(Polygon()); maps.push_back(Mat3()); }
        PP[id] = std::move(Q);
        maps[id] = M;
        of_face[f[a2]].push_back(id);
      }
    }
  }
  // the vertices' coordinates in T (a face of T that contains them; on their edge of T exactly)
  std::vector<char> seen(V.size(), 0);
  for(const Polygon& Q : PP)
    for(std::size_t c = 0; c < Q.vertices.size(); ++c) {
      const Index v = Q.vertices[c];
      if(seen[v]) continue;
      seen[v] = 1;
      V[v].t_face = Q.t_face; V[v].t_barycentric = Q.t_barycentric[c];
      if(V[v].t_edge != null && !onto_edge(T, V[v].t_face, V[v].t_barycentric, V[v].t_edge))
        return fail("vertex " + std::to_string(v) + " is not on its edge of T");
    }
  for(std::size_t v = 0; v < V.size(); ++v) if(!seen[v]) return fail("vertex " + std::to_string(v) + " is in no polygon");
  for(Index e = 0; e < Index(ne); ++e) if(!(cs.normal_coordinates[e] < 0 && !flipped[e])) cs.normal_coordinates[e] = 0;
  for(const Vertex& x : V)
    if(x.t0_vertex == null && x.t0_edge != null && x.t_edge != null && cs.normal_coordinates[x.t_edge] >= 0) ++cs.normal_coordinates[x.t_edge];
  cs.lengths = lengths;
  cs.euclidean_suffix = n;
  if(message) message->clear();
  return Status::OK;
}

/// `compute_common_subdivision()` without a suffix; with `maps`, the projective map of every
/// polygon from its T-barycentric to its T0-barycentric coordinates
inline Status common_subdivision_prefix(const Intrinsic_triangulation& t0,
                                        const std::vector<Intrinsic_triangulation::Index>& flip_sequence,
                                        const std::vector<double>& final_lengths,
                                        Common_subdivision& out, std::string* message,
                                        std::size_t euclidean_prefix, std::vector<Mat3>* maps)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index* seq = flip_sequence.data();
  if(maps) maps->clear();
  if(euclidean_prefix == 0) {
    Subdivision_extra x;
    const Status s = internal::subdivision_impl(t0, seq, flip_sequence.size(), Flip_rule::PTOLEMY, &final_lengths, out, message,
                                                maps ? &x : nullptr);
    if(s != Status::OK) return s;
    out.lengths = final_lengths;
    if(maps) {
      std::vector<Mat3> K;
      std::string why;
      if(!ptolemy_polygon_maps(t0, out, x, K, why)) {
        out = Common_subdivision();
        if(message) *message = "compute_common_subdivision: " + why;
        return Status::INVALID_PARAMETER;
      }
      for(const Mat3& k : K) maps->push_back(mat3_adjugate(k));
    }
    return s;
  }
  out = Common_subdivision();
  if(euclidean_prefix > flip_sequence.size()) {
    if(message) *message = "compute_common_subdivision: a Euclidean prefix of " + std::to_string(euclidean_prefix) + " flips in a sequence of " +
                           std::to_string(flip_sequence.size());
    return Status::INVALID_PARAMETER;
  }
  if(final_lengths.size() != t0.number_of_edges())
    return internal::subdivision_impl(t0, seq, 0, Flip_rule::PTOLEMY, &final_lengths, out, message, nullptr); // reports the size
  // T0 x T0' (Euclidean), then T0' x T (Ptolemy)
  Common_subdivision ov, cs;
  internal::Subdivision_extra xo, xs;
  Status s = internal::subdivision_impl(t0, seq, euclidean_prefix, Flip_rule::EUCLIDEAN, nullptr, ov, message, &xo);
  if(s != Status::OK) return s;
  Itr tp = ov.t;
  for(Index e = 0; e < Index(tp.number_of_edges()); ++e) tp.set_length(e, ov.ptolemy_lengths[e]);
  std::vector<Index> rest(flip_sequence.begin() + std::ptrdiff_t(euclidean_prefix), flip_sequence.end());
  s = internal::subdivision_impl(tp, rest.data(), rest.size(), Flip_rule::PTOLEMY, &final_lengths, cs, message, &xs);
  if(s != Status::OK) {
    if(message) *message += " (after the Euclidean prefix)";
    return s;
  }
  s = internal::refine_by_euclidean_overlay(t0, tp, ov, xo, cs, xs, out, message, maps);
  if(s != Status::OK) { out = Common_subdivision(); return s; }
  out.lengths = final_lengths;
  out.t = cs.t;
  out.ptolemy_lengths = cs.ptolemy_lengths;
  out.intermediate = tp;
  out.euclidean_prefix = euclidean_prefix;
  out.max_strip_length_error = (std::max)(ov.max_strip_length_error, cs.max_strip_length_error);
  out.max_scale_factor_spread = cs.max_scale_factor_spread;
  const std::size_t nv = t0.number_of_vertices(), ne = t0.number_of_edges();
  out.t0_vertex_map.resize(nv);
  for(Index v = 0; v < Index(nv); ++v) out.t0_vertex_map[v] = v;
  out.normal_coordinates.assign(ne, 0);
  for(const Common_subdivision::Vertex& x : out.vertices)
    if(x.t0_edge != Itr::null() && x.t_edge != Itr::null()) ++out.normal_coordinates[x.t_edge];
  for(Index e = 0; e < Index(ne); ++e)
    if(xs.shared[e] != Itr::null() && xo.shared[xs.shared[e]] != Itr::null()) out.normal_coordinates[e] = -1;
  if(message) message->clear();
  return Status::OK;
}
} // namespace internal
#endif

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
the sequence, if a flip of the sequence is refused, if a flip of the suffix has a quad that is not
strictly convex in the final metric, or if the combinatorics turn out inconsistent (which happens only if
the sequence is not a flip sequence of t0).
*/
inline Status compute_common_subdivision(const Intrinsic_triangulation& t0,
                                         const std::vector<Intrinsic_triangulation::Index>& flip_sequence,
                                         const std::vector<double>& final_lengths,
                                         Common_subdivision& out, std::string* message = nullptr,
                                         std::size_t euclidean_prefix = 0, std::size_t euclidean_suffix = 0)
{
  typedef Intrinsic_triangulation::Index Index;
  if(euclidean_suffix == 0) return internal::common_subdivision_prefix(t0, flip_sequence, final_lengths, out, message, euclidean_prefix, nullptr);
  out = Common_subdivision();
  if(euclidean_prefix > flip_sequence.size() || euclidean_suffix > flip_sequence.size() - euclidean_prefix) {
    if(message) *message = "compute_common_subdivision: a Euclidean prefix of " + std::to_string(euclidean_prefix) + " and a suffix of " +
                           std::to_string(euclidean_suffix) + " flips in a sequence of " + std::to_string(flip_sequence.size());
    return Status::INVALID_PARAMETER;
  }
  const std::vector<Index> head(flip_sequence.begin(), flip_sequence.end() - std::ptrdiff_t(euclidean_suffix));
  std::vector<internal::Mat3> maps;
  Status s = internal::common_subdivision_prefix(t0, head, final_lengths, out, message, euclidean_prefix, &maps);
  if(s != Status::OK) return s;
  std::vector<double> l = final_lengths;
  s = internal::euclidean_suffix(t0, out, maps, l, flip_sequence.data() + head.size(), euclidean_suffix, message);
  if(s != Status::OK) out = Common_subdivision();
  return s;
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
flips (the scale factors of a vertex differ by more than 1e-6 between its corners).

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
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  typedef std::array<double, 3> B3;
  typedef Common_subdivision::Vertex Vertex;
  typedef Common_subdivision::Polygon Polygon;
  const Index null = Itr::null();
  out = Common_subdivision();
  auto fail = [&](const std::string& m) {
    out = Common_subdivision();
    if(message) *message = "compute_common_subdivision_of_double: " + m;
    return Status::INVALID_PARAMETER;
  };
  internal::Symmetric_double sd;
  if(internal::make_symmetric_double(t0, sd) != Status::OK) return fail("the surface has no boundary");
  const Itr& D0 = sd.D;
  const std::size_t n = t0.number_of_vertices(), F = t0.number_of_faces(), nde = D0.number_of_edges(), ndf = D0.number_of_faces();
  const std::size_t ns = double_flip_sequence.size();
  if(restoring_flips > ns || double_euclidean_flips > ns - restoring_flips || euclidean_suffix > ns - restoring_flips - double_euclidean_flips)
    return fail(std::to_string(double_euclidean_flips) + " Euclidean, " + std::to_string(euclidean_suffix) + " suffix and " +
                std::to_string(restoring_flips) + " restoring flips in a sequence of " + std::to_string(ns));
  if(euclidean_suffix > 0 && delaunay_lengths.size() != nde)
    return fail(std::to_string(delaunay_lengths.size()) + " Delaunay lengths for the " + std::to_string(nde) + " edges of the double");
  if(double_lengths.size() != nde) return fail(std::to_string(double_lengths.size()) + " lengths for the " + std::to_string(nde) + " edges of the double");
  if(t.number_of_vertices() != n || double_edge.size() != t.number_of_edges() || double_face.size() != t.number_of_faces() ||
     2 * t.number_of_faces() != ndf)
    return fail("the cut triangulation and its maps to the double do not match the double of the surface");

  // 1. D0 x T_P
  Common_subdivision cs;
  {
    const std::vector<Index> seq(double_flip_sequence.begin(), double_flip_sequence.end() - std::ptrdiff_t(restoring_flips));
    std::string m;
    const Status s = compute_common_subdivision(D0, seq, euclidean_suffix > 0 ? delaunay_lengths : double_lengths, cs, &m,
                                                double_euclidean_flips, euclidean_suffix);
    if(s != Status::OK) { out = Common_subdivision(); if(message) *message = m + " (on the symmetric double)"; return s; }
    // the metric before the suffix must be a vertex scaling of the replayed flips (it is not when a
    // Riemann map's double kept stuck edges and the suffix is not given: its Delaunay metric is put
    // on the symmetric triangulation by Euclidean flips after the Ptolemy ones)
    if(!(cs.max_scale_factor_spread <= internal::Tolerances::subdivision_scale_factor_spread))
      return fail("the final metric of the double is not a vertex scaling of its replayed flips (scale factors of a vertex differ by " +
                  std::to_string(cs.max_scale_factor_spread) + ")" +
                  (euclidean_suffix == 0 ? std::string(": a discrete Riemann map whose double kept stuck edges needs its Euclidean suffix and "
                                                       "Delaunay lengths (Flow_geometry::double_euclidean_suffix, double_delaunay_lengths)")
                                         : std::string()));
    // the suffix's Euclidean flips reproduce the final metric
    double dev = 0;
    for(Index e = 0; e < Index(nde); ++e) dev = (std::max)(dev, std::fabs(cs.lengths[e] / double_lengths[e] - 1));
    if(!(dev <= internal::Tolerances::subdivision_suffix_deviation)) return fail("the Euclidean suffix does not lead to the final metric (relative deviation " + std::to_string(dev) + ")");
  }
  const Itr& TP = cs.t;

  // 2. the restoring flips (connectivity) and the Euclidean charts of their kites (final metric)
  struct Kite
  {
    Index e, face[2], vtx[4];  // the edge kk', its faces (the same indices after the flip), k, k', i, j
    P2 pos[4];                 // their positions in the kite's chart
    Index mirror_d0, t_edge;   // the boundary edge ij: in D0, in t
  };
  const auto apex_of = internal::apex_position; // on the left of p->q
  const auto orient = internal::orient2;
  std::map<std::pair<Index, Index>, Index> boundary_edge; // of t0, by vertex pair
  for(Index h = 0; h < Index(t0.number_of_halfedges()); ++h)
    if(t0.is_boundary_halfedge(h)) {
      const Index a = t0.origin(h), b = t0.target(h);
      const std::pair<Index, Index> key((std::min)(a, b), (std::max)(a, b));
      if(boundary_edge.count(key)) boundary_edge[key] = null; // two boundary edges between the same vertices: ambiguous
      else boundary_edge[key] = t0.edge(h);
    }
  Itr TD = TP;
  std::vector<int> kite_of_edge(nde, -1), kite_of_face(ndf, -1);
  std::vector<Kite> kites;
  for(std::size_t r = ns - restoring_flips; r < ns; ++r) {
    const Index e = double_flip_sequence[r];
    if(e >= nde || kite_of_edge[e] >= 0) return fail("restoring flip " + std::to_string(r) + " of edge " + std::to_string(e) + " is out of range or repeated");
    const Index h = TP.edge_halfedge(e), w = TP.twin(h);
    Kite K;
    K.e = e; K.face[0] = Itr::face(h); K.face[1] = Itr::face(w);
    K.vtx[0] = TP.origin(h); K.vtx[1] = TP.target(h); K.vtx[2] = TP.apex(h); K.vtx[3] = TP.apex(w);
    if(kite_of_face[K.face[0]] >= 0 || kite_of_face[K.face[1]] >= 0 || K.face[0] == K.face[1])
      return fail("the kites of the restoring flips share a face");
    if(sd.mirror_vertex[K.vtx[0]] != K.vtx[1] || K.vtx[0] == K.vtx[1] || sd.mirror_vertex[K.vtx[2]] != K.vtx[2] ||
       sd.mirror_vertex[K.vtx[3]] != K.vtx[3] || K.vtx[2] == K.vtx[3])
      return fail("restored edge " + std::to_string(e) + " is not a diagonal kk' of a kite across the boundary");
    const double L = double_lengths[e];
    K.pos[0] = P2{ { 0, 0 } }; K.pos[1] = P2{ { L, 0 } };
    K.pos[2] = apex_of(K.pos[0], K.pos[1], double_lengths[TP.edge(Itr::prev(h))], double_lengths[TP.edge(Itr::next(h))]);
    K.pos[3] = apex_of(K.pos[1], K.pos[0], double_lengths[TP.edge(Itr::prev(w))], double_lengths[TP.edge(Itr::next(w))]);
    if(!(orient(K.pos[0], K.pos[1], K.pos[2]) > 0 && orient(K.pos[1], K.pos[0], K.pos[3]) > 0 &&
         orient(K.pos[2], K.pos[3], K.pos[1]) > 0 && orient(K.pos[3], K.pos[2], K.pos[0]) > 0))
      return fail("the kite of restored edge " + std::to_string(e) + " is not convex in the final metric");
    if(!TD.flip_edge(e)) return fail("restoring flip of edge " + std::to_string(e) + " is refused");
    const Index g = TD.edge_halfedge(e);
    const Index a = TD.origin(g), b = TD.target(g);
    if(!((a == K.vtx[2] && b == K.vtx[3]) || (a == K.vtx[3] && b == K.vtx[2]))) return fail("restoring flip of edge " + std::to_string(e) + " is inconsistent");
    auto it = boundary_edge.find(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    if(it == boundary_edge.end() || it->second == null) return fail("restored edge " + std::to_string(e) + " is not a boundary edge of the surface");
    K.mirror_d0 = sd.copy0[it->second];
    K.t_edge = null;
    kite_of_edge[e] = int(kites.size());
    kite_of_face[K.face[0]] = kite_of_face[K.face[1]] = int(kites.size());
    kites.push_back(K);
  }

  // 3. the faces and edges of the restored double that are t's
  std::vector<Index> t_of_face(ndf, null), t_of_edge(nde, null);
  for(Index g = 0; g < Index(t.number_of_faces()); ++g) {
    const Index d = double_face[g];
    if(d >= ndf || t_of_face[d] != null) return fail("double_face is not injective");
    for(int k = 0; k < 3; ++k)
      if(t.origin(Itr::halfedge(g, k)) != TD.origin(Itr::halfedge(d, k))) return fail("face " + std::to_string(g) + " of t is not its double_face");
    t_of_face[d] = g;
  }
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index d = double_edge[e];
    if(d >= nde || t_of_edge[d] != null) return fail("double_edge is not injective");
    const Index h = t.edge_halfedge(e), g = TD.edge_halfedge(d);
    if(!((t.origin(h) == TD.origin(g) && t.target(h) == TD.target(g)) || (t.origin(h) == TD.target(g) && t.target(h) == TD.origin(g))))
      return fail("edge " + std::to_string(e) + " of t is not its double_edge");
    t_of_edge[d] = e;
  }
  for(Kite& K : kites) {
    K.t_edge = t_of_edge[K.e];
    if(K.t_edge == null || !t.is_boundary_edge(K.t_edge)) return fail("restored edge " + std::to_string(K.e) + " is not a boundary edge of t");
  }

  // 4. the polygons of the surface's half (faces 0..F-1 of D0), in t's faces
  const std::size_t nd = D0.number_of_vertices();
  std::vector<Index> new_id(cs.vertices.size(), null);
  std::vector<std::pair<std::size_t, std::size_t> > use(cs.vertices.size(), std::make_pair(std::size_t(-1), std::size_t(0)));
  std::vector<Polygon>& PP = out.polygons;
  for(const Polygon& P : cs.polygons) {
    if(P.t0_face >= Index(F)) continue;
    Polygon Q;
    Q.t0_face = P.t0_face;
    Q.vertices = P.vertices;
    Q.t0_barycentric = P.t0_barycentric;
    Q.t_barycentric = P.t_barycentric;
    Index d = P.t_face;
    const int ki = kite_of_face[d];
    if(ki >= 0) {
      const Kite& K = kites[std::size_t(ki)];
      auto pos_of = [&](Index v) -> const P2* { for(int a = 0; a < 4; ++a) if(K.vtx[a] == v) return &K.pos[a]; return nullptr; };
      std::array<P2, 3> c0;
      for(int k = 0; k < 3; ++k) {
        const P2* p = pos_of(TP.origin(Itr::halfedge(d, k)));
        if(!p) return fail("a kite face has a corner outside its kite");
        c0[k] = *p;
      }
      const std::size_t m = P.vertices.size();
      std::vector<P2> x(m);
      for(std::size_t c = 0; c < m; ++c) x[c] = internal::chart_point(c0, P.t_barycentric[c]);
      Index best = null;
      double best_min = 0;
      std::vector<B3> best_b;
      for(Index cand : K.face) {
        std::array<P2, 3> c1;
        for(int k = 0; k < 3; ++k) c1[k] = *pos_of(TD.origin(Itr::halfedge(cand, k)));
        const double A = orient(c1[0], c1[1], c1[2]);
        if(!(A > 0)) return fail("a face of a restored kite is not positively oriented");
        std::vector<B3> b(m);
        double mn = 1;
        for(std::size_t c = 0; c < m; ++c) {
          b[c] = { { orient(x[c], c1[1], c1[2]) / A, orient(c1[0], x[c], c1[2]) / A, orient(c1[0], c1[1], x[c]) / A } };
          for(int k = 0; k < 3; ++k) mn = (std::min)(mn, b[c][k]);
        }
        if(best == null || mn > best_min) { best = cand; best_min = mn; best_b.swap(b); }
      }
      if(!(best_min > -internal::Tolerances::subdivision_barycentric)) return fail("a polygon of the surface's half crosses a restored boundary edge");
      // exact corners: the kite's vertices, and the points of the boundary edge ij on it
      int apex = -1;
      for(int k = 0; k < 3; ++k) {
        const Index v = TD.origin(Itr::halfedge(best, k));
        if(v != K.vtx[2] && v != K.vtx[3]) apex = k;
      }
      for(std::size_t c = 0; c < m; ++c) {
        const Index v = P.vertices[c];
        B3& b = best_b[c];
        if(v < Index(nd)) {
          int hit = -1;
          for(int k = 0; k < 3; ++k) if(TD.origin(Itr::halfedge(best, k)) == v) hit = k;
          if(hit < 0) return fail("a vertex is not a corner of its face in a restored kite");
          b = { { 0, 0, 0 } }; b[hit] = 1;
        } else if(cs.vertices[v].t0_edge == K.mirror_d0) {
          if(apex < 0) return fail("a restored kite face has no apex");
          b[apex] = 0;
          const int p = (apex + 1) % 3, q = (apex + 2) % 3;
          b[p] = (std::max)(0.0, b[p]); b[q] = (std::max)(0.0, b[q]);
          const double sum = b[p] + b[q];
          b[p] /= sum; b[q] /= sum;
        }
      }
      Q.t_barycentric.swap(best_b);
      d = best;
    }
    const Index g = t_of_face[d];
    if(g == null) return fail("a polygon of the surface's half lies in a face of the mirror's half");
    Q.t_face = g;
    for(std::size_t c = 0; c < Q.vertices.size(); ++c) {
      const Index v = Q.vertices[c];
      if(v >= Index(n) && v < Index(nd)) return fail("a mirror vertex is a corner of a polygon of the surface's half");
      if(use[v].first == std::size_t(-1)) use[v] = std::make_pair(PP.size(), c); // the first corner that uses it
    }
    PP.push_back(std::move(Q));
  }

  // 5. the vertices: t0's, then the crossings in use, in the double's order
  std::vector<Vertex>& V = out.vertices;
  V.resize(n);
  out.t0_vertex_map.resize(n);
  for(Index v = 0; v < Index(n); ++v) {
    Vertex& x = V[v];
    const Index g = t0.vertex_halfedge(v), h = t.vertex_halfedge(v);
    x.t0_face = Itr::face(g); x.t0_barycentric = { { 0, 0, 0 } }; x.t0_barycentric[g % 3] = 1;
    x.t_face = Itr::face(h); x.t_barycentric = { { 0, 0, 0 } }; x.t_barycentric[h % 3] = 1;
    x.t0_vertex = v; x.t0_edge = null; x.t_edge = null;
    x.intermediate_edge = null;
    new_id[v] = v;
    out.t0_vertex_map[v] = v;
  }
  std::vector<Index> input_edge_of(nde, null); // copy0^-1 (the boundary edges: copy0 = copy1)
  for(Index e = 0; e < Index(t0.number_of_edges()); ++e) input_edge_of[sd.copy0[e]] = e;
  const auto onto_edge = internal::onto_edge; // the coordinates of a point of edge e given in face f: in face(tr.edge_halfedge(e))
  for(Index v = Index(nd); v < Index(cs.vertices.size()); ++v) {
    if(use[v].first == std::size_t(-1)) continue;
    const Vertex& o = cs.vertices[v];
    const Polygon& Q = PP[use[v].first];
    const std::size_t c = use[v].second;
    Vertex x;
    x.t0_vertex = null;
    x.intermediate_edge = o.intermediate_edge;
    x.t0_face = Q.t0_face; x.t0_barycentric = Q.t0_barycentric[c];
    x.t_face = Q.t_face; x.t_barycentric = Q.t_barycentric[c];
    x.t0_edge = null;
    if(o.t0_edge != null) {
      x.t0_edge = input_edge_of[o.t0_edge];
      if(x.t0_edge == null) return fail("a crossing of the mirror's half is a corner of a polygon of the surface's half");
      if(!onto_edge(t0, x.t0_face, x.t0_barycentric, x.t0_edge)) return fail("a crossing is not on its edge of t0");
    }
    x.t_edge = null;
    if(o.t_edge != null) {
      const int ke = kite_of_edge[o.t_edge];
      if(ke >= 0) { if(o.t0_edge == kites[std::size_t(ke)].mirror_d0) x.t_edge = kites[std::size_t(ke)].t_edge; }
      else {
        x.t_edge = t_of_edge[o.t_edge];
        if(x.t_edge == null) return fail("a crossing of the surface's half is on an edge of the mirror's half");
      }
    }
    if(x.t_edge != null && !onto_edge(t, x.t_face, x.t_barycentric, x.t_edge)) return fail("a crossing is not on its edge of t");
    new_id[v] = Index(V.size());
    V.push_back(x);
  }
  for(Polygon& Q : PP)
    for(Index& v : Q.vertices) v = new_id[v];

  // 6. the rest
  out.t = t;
  out.intermediate = cs.intermediate;
  out.euclidean_prefix = cs.euclidean_prefix;
  out.max_strip_length_error = cs.max_strip_length_error;
  out.max_scale_factor_spread = cs.max_scale_factor_spread;
  out.max_correspondence_error = cs.max_correspondence_error;
  out.max_projective_map_error = cs.max_projective_map_error;
  out.max_suffix_map_error = cs.max_suffix_map_error;
  out.euclidean_suffix = cs.euclidean_suffix;
  const std::size_t ne = t.number_of_edges();
  out.lengths.resize(ne);
  for(Index e = 0; e < Index(ne); ++e) {
    const int ke = kite_of_edge[double_edge[e]];
    const Kite* K = ke >= 0 ? &kites[std::size_t(ke)] : nullptr;
    out.lengths[e] = K ? std::hypot(K->pos[2][0] - K->pos[3][0], K->pos[2][1] - K->pos[3][1]) : double_lengths[double_edge[e]];
  }
  out.ptolemy_lengths.resize(ne);
  out.normal_coordinates.assign(ne, 0);
  for(Index e = 0; e < Index(ne); ++e) {
    const Index d = double_edge[e];
    const int ke = kite_of_edge[d];
    if(ke < 0) {
      out.ptolemy_lengths[e] = cs.ptolemy_lengths[d];
      if(cs.normal_coordinates[d] < 0) out.normal_coordinates[e] = -1;
      continue;
    }
    // Ptolemy: lambda_ij lambda_kk' = lambda_ik lambda_jk' + lambda_jk lambda_ik' (the sides of the kite in T_P)
    const Index h = TP.edge_halfedge(d), w = TP.twin(h);
    const std::vector<double>& lp = cs.ptolemy_lengths;
    out.ptolemy_lengths[e] = (lp[TP.edge(Itr::prev(h))] * lp[TP.edge(Itr::prev(w))] + lp[TP.edge(Itr::next(h))] * lp[TP.edge(Itr::next(w))]) / lp[d];
    out.normal_coordinates[e] = -1;
  }
  for(const Vertex& x : V)
    if(x.t0_edge != null && x.t_edge != null && out.normal_coordinates[x.t_edge] >= 0) ++out.normal_coordinates[x.t_edge];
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
