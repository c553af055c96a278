// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_DOUBLE_H
#define CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_DOUBLE_H

/// \file internal/subdivision/double.h
/// Part of `common_subdivision.h` (which includes it after `Common_subdivision`): the common
/// subdivision of a surface with boundary and of the triangulation that a flow on its symmetric
/// double cut back to it (`compute_common_subdivision_of_double()`): the subdivision of the double
/// D0 x T_P, the restoring flips in their kites, the polygons of the surface's half in the faces of
/// the cut triangulation, and its vertices in the surface's numbering.

#ifndef CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
#error "internal/subdivision/double.h is a part of <CGAL/Ricci_flow/common_subdivision.h>: include that header"
#endif

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/Symmetric_double.h>
#include <CGAL/Ricci_flow/internal/subdivision/charts.h>
#include <CGAL/Ricci_flow/internal/subdivision/euclidean_suffix.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the failures of `compute_common_subdivision_of_double()`: arguments that do not describe a cut
/// of the double (`Status::INVALID_PARAMETER`), and internal consistency checks
/// (`Status::CONSISTENCY_CHECK_FAILED`: a bug); `out` is reset
inline Status double_refusal(Common_subdivision& out, std::string* message, const std::string& m)
{
  out = Common_subdivision();
  if(message) *message = "compute_common_subdivision_of_double: " + m;
  return Status::INVALID_PARAMETER;
}
inline Status double_inconsistency(Common_subdivision& out, std::string* message, const std::string& m)
{
  out = Common_subdivision();
  if(message) *message = "compute_common_subdivision_of_double: " + m;
  return Status::CONSISTENCY_CHECK_FAILED;
}

/// the kite (k, k', i, j) of a restoring flip of the edge kk' to the mirror edge ij
struct Restoring_kite
{
  typedef Intrinsic_triangulation::Index Index;
  Index e, face[2], vtx[4];  // the edge kk', its faces (the same indices after the flip), k, k', i, j
  std::array<double, 2> pos[4]; // their positions in the kite's chart
  Index mirror_d0, t_edge;   // the boundary edge ij: in D0, in t
};

/// the restoring flips on TD = T_P (connectivity) with the Euclidean charts of their kites (final
/// metric `double_lengths`): each a face-disjoint convex kite across the mirror whose flip
/// restores a boundary edge of the surface
inline Status restoring_kites(const Intrinsic_triangulation& t0, const Symmetric_double& sd, const Intrinsic_triangulation& TP,
                              const std::vector<Intrinsic_triangulation::Index>& double_flip_sequence, std::size_t restoring_flips,
                              const std::vector<double>& double_lengths, Intrinsic_triangulation& TD,
                              std::vector<Restoring_kite>& kites, std::vector<int>& kite_of_edge, std::vector<int>& kite_of_face,
                              Common_subdivision& out, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  const Index null = Itr::null();
  const std::size_t nde = sd.D.number_of_edges(), ns = double_flip_sequence.size();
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
  TD = TP;
  kite_of_edge.assign(nde, -1); kite_of_face.assign(sd.D.number_of_faces(), -1);
  for(std::size_t r = ns - restoring_flips; r < ns; ++r) {
    const Index e = double_flip_sequence[r];
    if(e >= nde || kite_of_edge[e] >= 0) return double_refusal(out, message, "restoring flip " + std::to_string(r) + " of edge " + std::to_string(e) + " is out of range or repeated");
    const Index h = TP.edge_halfedge(e), w = TP.twin(h);
    Restoring_kite K;
    K.e = e; K.face[0] = Itr::face(h); K.face[1] = Itr::face(w);
    K.vtx[0] = TP.origin(h); K.vtx[1] = TP.target(h); K.vtx[2] = TP.apex(h); K.vtx[3] = TP.apex(w);
    if(kite_of_face[K.face[0]] >= 0 || kite_of_face[K.face[1]] >= 0 || K.face[0] == K.face[1])
      return double_refusal(out, message, "the kites of the restoring flips share a face");
    if(sd.mirror_vertex[K.vtx[0]] != K.vtx[1] || K.vtx[0] == K.vtx[1] || sd.mirror_vertex[K.vtx[2]] != K.vtx[2] ||
       sd.mirror_vertex[K.vtx[3]] != K.vtx[3] || K.vtx[2] == K.vtx[3])
      return double_refusal(out, message, "restored edge " + std::to_string(e) + " is not a diagonal kk' of a kite across the boundary");
    const double L = double_lengths[e];
    K.pos[0] = P2{ { 0, 0 } }; K.pos[1] = P2{ { L, 0 } };
    K.pos[2] = apex_of(K.pos[0], K.pos[1], double_lengths[TP.edge(Itr::prev(h))], double_lengths[TP.edge(Itr::next(h))]);
    K.pos[3] = apex_of(K.pos[1], K.pos[0], double_lengths[TP.edge(Itr::prev(w))], double_lengths[TP.edge(Itr::next(w))]);
    if(!(orient(K.pos[0], K.pos[1], K.pos[2]) > 0 && orient(K.pos[1], K.pos[0], K.pos[3]) > 0 &&
         orient(K.pos[2], K.pos[3], K.pos[1]) > 0 && orient(K.pos[3], K.pos[2], K.pos[0]) > 0))
      return double_refusal(out, message, "the kite of restored edge " + std::to_string(e) + " is not convex in the final metric");
    if(!TD.flip_edge(e)) return double_refusal(out, message, "restoring flip of edge " + std::to_string(e) + " is refused");
    const Index g = TD.edge_halfedge(e);
    const Index a = TD.origin(g), b = TD.target(g);
    if(!((a == K.vtx[2] && b == K.vtx[3]) || (a == K.vtx[3] && b == K.vtx[2])))
      return double_inconsistency(out, message, "restoring flip of edge " + std::to_string(e) + " is inconsistent");
    auto it = boundary_edge.find(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    if(it == boundary_edge.end() || it->second == null) return double_refusal(out, message, "restored edge " + std::to_string(e) + " is not a boundary edge of the surface");
    K.mirror_d0 = sd.copy0[it->second];
    K.t_edge = null;
    kite_of_edge[e] = int(kites.size());
    kite_of_face[K.face[0]] = kite_of_face[K.face[1]] = int(kites.size());
    kites.push_back(K);
  }
  return Status::OK;
}

/// the faces and edges of the restored double TD that are t's (`double_face`, `double_edge`,
/// checked to be injective and to match), and the edge of t that every kite restores
inline Status restored_double_maps(const Intrinsic_triangulation& t, const Intrinsic_triangulation& TD,
                                   const std::vector<Intrinsic_triangulation::Index>& double_edge,
                                   const std::vector<Intrinsic_triangulation::Index>& double_face,
                                   std::vector<Restoring_kite>& kites, std::vector<Intrinsic_triangulation::Index>& t_of_face,
                                   std::vector<Intrinsic_triangulation::Index>& t_of_edge, Common_subdivision& out, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index null = Itr::null();
  const std::size_t nde = TD.number_of_edges(), ndf = TD.number_of_faces();
  t_of_face.assign(ndf, null); t_of_edge.assign(nde, null);
  for(Index g = 0; g < Index(t.number_of_faces()); ++g) {
    const Index d = double_face[g];
    if(d >= ndf || t_of_face[d] != null) return double_refusal(out, message, "double_face is not injective");
    for(int k = 0; k < 3; ++k)
      if(t.origin(Itr::halfedge(g, k)) != TD.origin(Itr::halfedge(d, k))) return double_refusal(out, message, "face " + std::to_string(g) + " of t is not its double_face");
    t_of_face[d] = g;
  }
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index d = double_edge[e];
    if(d >= nde || t_of_edge[d] != null) return double_refusal(out, message, "double_edge is not injective");
    const Index h = t.edge_halfedge(e), g = TD.edge_halfedge(d);
    if(!((t.origin(h) == TD.origin(g) && t.target(h) == TD.target(g)) || (t.origin(h) == TD.target(g) && t.target(h) == TD.origin(g))))
      return double_refusal(out, message, "edge " + std::to_string(e) + " of t is not its double_edge");
    t_of_edge[d] = e;
  }
  for(Restoring_kite& K : kites) {
    K.t_edge = t_of_edge[K.e];
    if(K.t_edge == null || !t.is_boundary_edge(K.t_edge)) return double_refusal(out, message, "restored edge " + std::to_string(K.e) + " is not a boundary edge of t");
  }
  return Status::OK;
}

/// a polygon `P` of the surface's half in a face of kite K: its T coordinates in the face `d` of the
/// restored kite that contains it (the one where its smallest coordinate is largest), from its
/// corners' positions in the kite's chart, with the kite's vertices and the points of the
/// restored edge ij exactly on them
inline Status polygon_in_restored_kite(const Restoring_kite& K, const Intrinsic_triangulation& TP, const Intrinsic_triangulation& TD,
                                       const Common_subdivision& cs, std::size_t nd, const Common_subdivision::Polygon& P,
                                       Common_subdivision::Polygon& Q, Intrinsic_triangulation::Index& d,
                                       Common_subdivision& out, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  typedef std::array<double, 3> B3;
  const Index null = Itr::null();
  const auto orient = internal::orient2;
  auto pos_of = [&](Index v) -> const P2* { for(int a = 0; a < 4; ++a) if(K.vtx[a] == v) return &K.pos[a]; return nullptr; };
  std::array<P2, 3> c0;
  for(int k = 0; k < 3; ++k) {
    const P2* p = pos_of(TP.origin(Itr::halfedge(d, k)));
    if(!p) return double_inconsistency(out, message, "a kite face has a corner outside its kite");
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
    if(!(A > 0)) return double_inconsistency(out, message, "a face of a restored kite is not positively oriented");
    std::vector<B3> b(m);
    double mn = 1;
    for(std::size_t c = 0; c < m; ++c) {
      b[c] = { { orient(x[c], c1[1], c1[2]) / A, orient(c1[0], x[c], c1[2]) / A, orient(c1[0], c1[1], x[c]) / A } };
      for(int k = 0; k < 3; ++k) mn = (std::min)(mn, b[c][k]);
    }
    if(best == null || mn > best_min) { best = cand; best_min = mn; best_b.swap(b); }
  }
  if(!(best_min > -internal::Tolerances::subdivision_barycentric)) return double_inconsistency(out, message, "a polygon of the surface's half crosses a restored boundary edge");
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
      if(hit < 0) return double_inconsistency(out, message, "a vertex is not a corner of its face in a restored kite");
      b = { { 0, 0, 0 } }; b[hit] = 1;
    } else if(cs.vertices[v].t0_edge == K.mirror_d0) {
      if(apex < 0) return double_inconsistency(out, message, "a restored kite face has no apex");
      b[apex] = 0;
      const int p = (apex + 1) % 3, q = (apex + 2) % 3;
      b[p] = (std::max)(0.0, b[p]); b[q] = (std::max)(0.0, b[q]);
      const double sum = b[p] + b[q];
      b[p] /= sum; b[q] /= sum;
    }
  }
  Q.t_barycentric.swap(best_b);
  d = best;
  return Status::OK;
}

/// the polygons of the surface's half (faces 0..F-1 of D0) in t's faces; `use[v]` the first
/// polygon corner that uses the double's vertex v
inline Status double_surface_polygons(const Intrinsic_triangulation& t0, const Symmetric_double& sd, const Common_subdivision& cs,
                                      const Intrinsic_triangulation& TD, const std::vector<Restoring_kite>& kites,
                                      const std::vector<int>& kite_of_face, const std::vector<Intrinsic_triangulation::Index>& t_of_face,
                                      std::vector<std::pair<std::size_t, std::size_t> >& use, Common_subdivision& out, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Polygon Polygon;
  const Index null = Itr::null();
  const std::size_t n = t0.number_of_vertices(), F = t0.number_of_faces(), nd = sd.D.number_of_vertices();
  const Itr& TP = cs.t;
  use.assign(cs.vertices.size(), std::make_pair(std::size_t(-1), std::size_t(0)));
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
      const Status s = polygon_in_restored_kite(kites[std::size_t(ki)], TP, TD, cs, nd, P, Q, d, out, message);
      if(s != Status::OK) return s;
    }
    const Index g = t_of_face[d];
    if(g == null) return double_refusal(out, message, "a polygon of the surface's half lies in a face of the mirror's half");
    Q.t_face = g;
    for(std::size_t c = 0; c < Q.vertices.size(); ++c) {
      const Index v = Q.vertices[c];
      if(v >= Index(n) && v < Index(nd)) return double_inconsistency(out, message, "a mirror vertex is a corner of a polygon of the surface's half");
      if(use[v].first == std::size_t(-1)) use[v] = std::make_pair(PP.size(), c); // the first corner that uses it
    }
    PP.push_back(std::move(Q));
  }
  return Status::OK;
}

/// the vertices: t0's, then the crossings of the double in use, in the double's order (on their
/// edges of t0 and of t exactly); the polygons renumbered
inline Status double_surface_vertices(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& t, const Symmetric_double& sd,
                                      const Common_subdivision& cs, const std::vector<Restoring_kite>& kites,
                                      const std::vector<int>& kite_of_edge, const std::vector<Intrinsic_triangulation::Index>& t_of_edge,
                                      const std::vector<std::pair<std::size_t, std::size_t> >& use, Common_subdivision& out,
                                      std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Vertex Vertex;
  typedef Common_subdivision::Polygon Polygon;
  const Index null = Itr::null();
  const std::size_t n = t0.number_of_vertices(), nd = sd.D.number_of_vertices(), nde = sd.D.number_of_edges();
  std::vector<Index> new_id(cs.vertices.size(), null);
  std::vector<Vertex>& V = out.vertices;
  std::vector<Polygon>& PP = out.polygons;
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
      if(x.t0_edge == null) return double_inconsistency(out, message, "a crossing of the mirror's half is a corner of a polygon of the surface's half");
      if(!onto_edge(t0, x.t0_face, x.t0_barycentric, x.t0_edge)) return double_inconsistency(out, message, "a crossing is not on its edge of t0");
    }
    x.t_edge = null;
    if(o.t_edge != null) {
      const int ke = kite_of_edge[o.t_edge];
      if(ke >= 0) { if(o.t0_edge == kites[std::size_t(ke)].mirror_d0) x.t_edge = kites[std::size_t(ke)].t_edge; }
      else {
        x.t_edge = t_of_edge[o.t_edge];
        if(x.t_edge == null) return double_refusal(out, message, "a crossing of the surface's half is on an edge of the mirror's half");
      }
    }
    if(x.t_edge != null && !onto_edge(t, x.t_face, x.t_barycentric, x.t_edge)) return double_inconsistency(out, message, "a crossing is not on its edge of t");
    new_id[v] = Index(V.size());
    V.push_back(x);
  }
  for(Polygon& Q : PP)
    for(Index& v : Q.vertices) v = new_id[v];
  return Status::OK;
}

/// the rest of the result: t, T0' of the double, the diagnostics, and per edge of t its final
/// length (a restored edge: its kite's other diagonal), its Ptolemy length and its normal coordinate
inline void double_edges_and_diagnostics(const Intrinsic_triangulation& t, const Common_subdivision& cs,
                                         const std::vector<double>& double_lengths,
                                         const std::vector<Intrinsic_triangulation::Index>& double_edge,
                                         const std::vector<Restoring_kite>& kites, const std::vector<int>& kite_of_edge,
                                         Common_subdivision& out)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index null = Itr::null();
  const Itr& TP = cs.t;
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
    const Restoring_kite* K = ke >= 0 ? &kites[std::size_t(ke)] : nullptr;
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
  for(const Common_subdivision::Vertex& x : out.vertices)
    if(x.t0_edge != null && x.t_edge != null && out.normal_coordinates[x.t_edge] >= 0) ++out.normal_coordinates[x.t_edge];
}

/// `compute_common_subdivision_of_double()`: the arguments' checks, D0 x T_P
/// (`common_subdivision_with_suffix()` on the double), then the steps above
inline Status common_subdivision_of_double(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& t,
                                           const std::vector<Intrinsic_triangulation::Index>& double_flip_sequence,
                                           std::size_t double_euclidean_flips, std::size_t restoring_flips,
                                           const std::vector<double>& double_lengths,
                                           const std::vector<Intrinsic_triangulation::Index>& double_edge,
                                           const std::vector<Intrinsic_triangulation::Index>& double_face,
                                           Common_subdivision& out, std::string* message,
                                           std::size_t euclidean_suffix, const std::vector<double>& delaunay_lengths)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  out = Common_subdivision();
  Symmetric_double sd;
  if(make_symmetric_double(t0, sd) != Status::OK) return double_refusal(out, message, "the surface has no boundary");
  const Itr& D0 = sd.D;
  const std::size_t n = t0.number_of_vertices(), nde = D0.number_of_edges(), ndf = D0.number_of_faces();
  const std::size_t ns = double_flip_sequence.size();
  if(restoring_flips > ns || double_euclidean_flips > ns - restoring_flips || euclidean_suffix > ns - restoring_flips - double_euclidean_flips)
    return double_refusal(out, message, std::to_string(double_euclidean_flips) + " Euclidean, " + std::to_string(euclidean_suffix) + " suffix and " +
                                        std::to_string(restoring_flips) + " restoring flips in a sequence of " + std::to_string(ns));
  if(euclidean_suffix > 0 && delaunay_lengths.size() != nde)
    return double_refusal(out, message, std::to_string(delaunay_lengths.size()) + " Delaunay lengths for the " + std::to_string(nde) + " edges of the double");
  if(double_lengths.size() != nde) return double_refusal(out, message, std::to_string(double_lengths.size()) + " lengths for the " + std::to_string(nde) + " edges of the double");
  if(t.number_of_vertices() != n || double_edge.size() != t.number_of_edges() || double_face.size() != t.number_of_faces() ||
     2 * t.number_of_faces() != ndf)
    return double_refusal(out, message, "the cut triangulation and its maps to the double do not match the double of the surface");

  // 1. D0 x T_P
  Common_subdivision cs;
  {
    const std::vector<Index> seq(double_flip_sequence.begin(), double_flip_sequence.end() - std::ptrdiff_t(restoring_flips));
    std::string m;
    const Status s = common_subdivision_with_suffix(D0, seq, euclidean_suffix > 0 ? delaunay_lengths : double_lengths, cs, &m,
                                                    double_euclidean_flips, euclidean_suffix);
    if(s != Status::OK) { out = Common_subdivision(); if(message) *message = m + " (on the symmetric double)"; return s; }
    // the metric before the suffix must be a vertex scaling of the replayed flips (it is not when a
    // Riemann map's double kept stuck edges and the suffix is not given: its Delaunay metric is put
    // on the symmetric triangulation by Euclidean flips after the Ptolemy ones)
    if(!(cs.max_scale_factor_spread <= internal::Tolerances::subdivision_scale_factor_spread))
      return double_refusal(out, message, "the final metric of the double is not a vertex scaling of its replayed flips (scale factors of a vertex differ by " +
                            std::to_string(cs.max_scale_factor_spread) + ")" +
                            (euclidean_suffix == 0 ? std::string(": a discrete Riemann map whose double kept stuck edges needs its Euclidean suffix and "
                                                                 "Delaunay lengths (Flow_geometry::double_euclidean_suffix, double_delaunay_lengths)")
                                                   : std::string()));
    // the suffix's Euclidean flips reproduce the final metric
    double dev = 0;
    for(Index e = 0; e < Index(nde); ++e) dev = (std::max)(dev, std::fabs(cs.lengths[e] / double_lengths[e] - 1));
    if(!(dev <= internal::Tolerances::subdivision_suffix_deviation)) return double_refusal(out, message, "the Euclidean suffix does not lead to the final metric (relative deviation " + std::to_string(dev) + ")");
  }
  // 2. the restoring flips (connectivity) and the Euclidean charts of their kites (final metric)
  Itr TD;
  std::vector<int> kite_of_edge, kite_of_face;
  std::vector<Restoring_kite> kites;
  Status s = restoring_kites(t0, sd, cs.t, double_flip_sequence, restoring_flips, double_lengths, TD, kites, kite_of_edge, kite_of_face, out, message);
  if(s != Status::OK) return s;
  // 3. the faces and edges of the restored double that are t's
  std::vector<Index> t_of_face, t_of_edge;
  s = restored_double_maps(t, TD, double_edge, double_face, kites, t_of_face, t_of_edge, out, message);
  if(s != Status::OK) return s;
  // 4. the polygons of the surface's half (faces 0..F-1 of D0), in t's faces
  std::vector<std::pair<std::size_t, std::size_t> > use;
  s = double_surface_polygons(t0, sd, cs, TD, kites, kite_of_face, t_of_face, use, out, message);
  if(s != Status::OK) return s;
  // 5. the vertices: t0's, then the crossings in use, in the double's order
  s = double_surface_vertices(t0, t, sd, cs, kites, kite_of_edge, t_of_edge, use, out, message);
  if(s != Status::OK) return s;
  // 6. the rest
  double_edges_and_diagnostics(t, cs, double_lengths, double_edge, kites, kite_of_edge, out);
  if(message) message->clear();
  return Status::OK;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_DOUBLE_H
