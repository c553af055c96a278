// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_STATE_H
#define CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_STATE_H

/// \file internal/cap/cap_state.h
/// The generalized convex cap of `convex_cap_embedding()` (`convex_cap_embedding.h`): a
/// triangulation of the metric with a height per vertex, its prisms, defects kappa and the
/// functional S; the flips that make it convex, and the raises of a vertex that free flips stuck
/// at non-convex quads.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/Prism.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

// The statuses of the refusals, in one place (the package may later give them their own values).
constexpr Status cap_status_metric_not_convex = Status::METRIC_NOT_CONVEX;
constexpr Status cap_status_boundary_not_strictly_convex = Status::BOUNDARY_NOT_STRICTLY_CONVEX;

/// a generalized convex cap: triangulation, metric and heights, with the derived quantities
struct Cap_state
{
  typedef Intrinsic_triangulation::Index Index;
  Intrinsic_triangulation tri;
  std::vector<double> len;    // per edge of tri
  std::vector<double> h;      // per vertex
  std::vector<Prism> prism;   // per face
  std::vector<double> kappa;  // per vertex: 2 pi - sum of prism angles (defect; boundary entries unused)
  double S = 0;               // the functional
  double S_scale = 0;         // sum of |terms| of S, for rounding tolerances
  std::size_t flips = 0;

  void face_data(Index f, double l[3], double hh[3]) const
  {
    for(int k = 0; k < 3; ++k) {
      const Index g = 3 * f + Index(k);
      l[k] = len[tri.edge(g)];
      hh[k] = h[tri.origin(g)];
    }
  }
  bool compute_prism(Index f)
  {
    double l[3], hh[3];
    face_data(f, l, hh);
    return internal::compute_prism(l, hh, prism[f]);
  }
  /// all prisms; false if one does not exist
  bool compute_prisms()
  {
    prism.resize(tri.number_of_faces());
    for(Index f = 0; f < Index(tri.number_of_faces()); ++f)
      if(!compute_prism(f)) return false;
    return true;
  }
  /// dihedral angle theta of interior edge e (sum of the two prisms' alpha)
  double theta(Index e) const
  {
    const Index g = tri.edge_halfedge(e), t = tri.twin(g);
    return prism[Intrinsic_triangulation::face(g)].alpha[g % 3] + prism[Intrinsic_triangulation::face(t)].alpha[t % 3];
  }
  /// kappa and S from the prisms
  void compute_curvatures()
  {
    const double pi = internal::pi_of<double>();
    const std::size_t nv = tri.number_of_vertices();
    std::vector<double> omega(nv, 0.0);
    for(Index f = 0; f < Index(tri.number_of_faces()); ++f)
      for(int k = 0; k < 3; ++k) omega[tri.origin(3 * f + Index(k))] += prism[f].omega[k];
    kappa.assign(nv, 0.0);
    S = 0; S_scale = 0;
    for(Index v = 0; v < Index(nv); ++v) {
      kappa[v] = 2 * pi - omega[v];
      if(!tri.is_boundary_vertex(v)) { S += h[v] * kappa[v]; S_scale += std::abs(h[v] * kappa[v]); }
    }
    for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
      const Index g = tri.edge_halfedge(e);
      const double a = prism[Intrinsic_triangulation::face(g)].alpha[g % 3];
      const double term = tri.is_boundary_edge(e) ? len[e] * (pi / 2 - a) : len[e] * (pi - theta(e));
      S += term;
      S_scale += len[e] * pi;
    }
  }
  double max_defect() const
  {
    double m = 0;
    for(Index v = 0; v < Index(kappa.size()); ++v)
      if(!tri.is_boundary_vertex(v)) m = (std::max)(m, std::abs(kappa[v]));
    return m;
  }
  double projected_length(Index e) const
  {
    const Index g = tri.edge_halfedge(e);
    return prism[Intrinsic_triangulation::face(g)].lbar[g % 3];
  }
};

/// the intrinsic length of the other diagonal kl of the quad of interior edge e (layout of its two
/// faces in the plane of M); a negative value if the quad is not strictly convex (the segment kl
/// would leave it) or a face is not a triangle
inline double cap_flip_length(const Cap_state& s, Intrinsic_triangulation::Index e)
{
  typedef Intrinsic_triangulation Itr;
  const Itr::Index g = s.tri.edge_halfedge(e), t = s.tri.twin(g);
  const double l_ik = s.len[s.tri.edge(Itr::prev(g))], l_jk = s.len[s.tri.edge(Itr::next(g))];
  const double l_il = s.len[s.tri.edge(Itr::next(t))], l_jl = s.len[s.tri.edge(Itr::prev(t))];
  const double l_ij = s.len[e];
  if(!is_valid_euclidean_triangle(l_ij, l_jk, l_ik) || !is_valid_euclidean_triangle(l_ij, l_jl, l_il)) return -1;
  const double xk = (l_ij * l_ij + l_ik * l_ik - l_jk * l_jk) / (2 * l_ij);
  const double yk = four_area(l_ij, l_jk, l_ik) / (2 * l_ij);
  const double xl = (l_ij * l_ij + l_il * l_il - l_jl * l_jl) / (2 * l_ij);
  const double yl = four_area(l_ij, l_jl, l_il) / (2 * l_ij);
  if(!(yk > 0 && yl > 0)) return -1;
  const double x_cross = xk + (xl - xk) * yk / (yk + yl); // where kl crosses the line of ij
  const double margin = 1e-9 * l_ij;
  if(!(x_cross > margin && x_cross < l_ij - margin)) return -1;
  return std::hypot(xk - xl, yk + yl);
}

/// flips interior edges with theta > pi + tol until none is left (prisms must be computed).
/// A reflex edge whose quad is not strictly convex in the metric cannot be flipped (the low
/// vertex would have to leave the triangulation, as in Lawson flips for weighted Delaunay
/// triangulations): it is kept, and listed in `stuck` (the reflex edges left at the end). So is
/// an edge whose flip the data structure refuses (degree-2 vertex, self-folded quad) or whose
/// flip would create a prism that does not exist (the flip is undone). Returns false only at
/// the flip cap (10 flips per edge).
inline bool cap_make_convex(Cap_state& s, double tol, std::vector<Intrinsic_triangulation::Index>& stuck)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const double pi = internal::pi_of<double>();
  const std::size_t ne = s.tri.number_of_edges();
  std::vector<char> queued(ne, 0);
  std::deque<Index> queue;
  auto push = [&](Index e) { if(!queued[e] && !s.tri.is_boundary_edge(e)) { queued[e] = 1; queue.push_back(e); } };
  for(Index e = 0; e < Index(ne); ++e) push(e);
  const std::size_t cap = 10 * ne + 100;
  std::size_t done = 0;
  stuck.clear();
  while(!queue.empty()) {
    const Index e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if(!(s.theta(e) > pi + tol)) continue;
    if(done == cap) return false;
    const Index g = s.tri.edge_halfedge(e), t = s.tri.twin(g);
    if(Itr::face(g) == Itr::face(t)) continue; // self-folded quad: kept
    const double l_kl = cap_flip_length(s, e);
    if(!(l_kl > 0) || !std::isfinite(l_kl)) continue; // non-convex quad: kept (re-examined when a neighbour flips)
    const double l_old = s.len[e];
    if(!s.tri.flip_edge(e)) continue; // refused by the data structure (degree-2 vertex): kept
    s.len[e] = l_kl;
    const Index g2 = s.tri.edge_halfedge(e), t2 = s.tri.twin(g2);
    if(!s.compute_prism(Itr::face(g2)) || !s.compute_prism(Itr::face(t2))) {
      // a new prism would not exist: the flip is undone (the same quad, so the flip back is
      // always accepted; if not, the state would be inconsistent: a hard failure) and the edge kept
      if(!s.tri.flip_edge(e)) return false;
      s.len[e] = l_old;
      const Index g3 = s.tri.edge_halfedge(e), t3 = s.tri.twin(g3);
      s.compute_prism(Itr::face(g3));
      s.compute_prism(Itr::face(t3));
      continue;
    }
    ++done; ++s.flips;
    push(e);
    push(s.tri.edge(Itr::next(g2))); push(s.tri.edge(Itr::prev(g2)));
    push(s.tri.edge(Itr::next(t2))); push(s.tri.edge(Itr::prev(t2)));
  }
  for(Index e = 0; e < Index(ne); ++e)
    if(!s.tri.is_boundary_edge(e) && s.theta(e) > pi + tol) stuck.push_back(e);
  return true;
}

/// the end point of interior edge e at which its quad is not convex (the angle sum of the two
/// faces there is >= pi in the metric), or null() if the quad is convex at both ends
inline Intrinsic_triangulation::Index cap_reflex_end(const Cap_state& s, Intrinsic_triangulation::Index e)
{
  typedef Intrinsic_triangulation Itr;
  const Itr::Index g = s.tri.edge_halfedge(e), t = s.tri.twin(g);
  double a[3], b[3];
  a[0] = s.len[s.tri.edge(g)]; a[1] = s.len[s.tri.edge(Itr::next(g))]; a[2] = s.len[s.tri.edge(Itr::prev(g))];
  b[0] = s.len[s.tri.edge(t)]; b[1] = s.len[s.tri.edge(Itr::next(t))]; b[2] = s.len[s.tri.edge(Itr::prev(t))];
  Euclidean_triangle_angles ta, tb;
  if(!euclidean_triangle_angles(a, ta) || !euclidean_triangle_angles(b, tb)) return Itr::null();
  // in face (i, j, k) of g: angle at i is opposite side a[1], at j opposite a[2];
  // in face (j, i, l) of t: angle at j opposite b[1], at i opposite b[2]
  const double pi = internal::pi_of<double>();
  if(ta.angle[1] + tb.angle[2] >= pi - 1e-9) return s.tri.origin(g);
  if(ta.angle[2] + tb.angle[1] >= pi - 1e-9) return s.tri.target(g);
  return Itr::null();
}

/// raises interior vertex v just enough that the interior edges at v get theta <= pi (its
/// prisms recomputed); false (heights and prisms unchanged) if a prism around v would cease to
/// exist first. Raising v makes an edge vw more convex when its quad is non-convex at v (v lies
/// below the plane of the other three corners), but more reflex when the quad is non-convex at
/// w, so this can fail where `cap_raise_for_edge()` (one edge at a time) succeeds; the edges of
/// v's link become less convex and may then be flipped, which removes the sliver that held v
/// below its neighbours.
inline bool cap_raise_vertex(Cap_state& s, Intrinsic_triangulation::Index v)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const double pi = internal::pi_of<double>();
  std::vector<Index> out;
  s.tri.for_each_outgoing(v, [&](Index h) { out.push_back(h); });
  if(out.empty() || s.tri.is_boundary_vertex(v)) return false;
  double lmin = std::numeric_limits<double>::infinity();
  for(Index h : out) lmin = (std::min)(lmin, s.len[s.tri.edge(h)]);
  const double h0 = s.h[v];
  // max theta over the edges at v with h_v = h0 + d; +inf if a prism around v does not exist
  auto theta_max = [&](double d) {
    s.h[v] = h0 + d;
    double m = -std::numeric_limits<double>::infinity();
    for(Index h : out)
      if(!s.compute_prism(Itr::face(h))) return std::numeric_limits<double>::infinity();
    for(Index h : out) if(!s.tri.is_boundary_edge(s.tri.edge(h))) m = (std::max)(m, s.theta(s.tri.edge(h)));
    return m;
  };
  auto restore = [&]() { theta_max(0); s.h[v] = h0; return false; };
  double lo = 0, hi = 1e-9 * lmin, t = theta_max(hi);
  while(t >= pi) {
    if(t == std::numeric_limits<double>::infinity() || hi > lmin) return restore();
    lo = hi; hi *= 2; t = theta_max(hi);
  }
  for(int k = 0; k < 60 && hi - lo > 1e-3 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double tm = theta_max(mid);
    if(tm == std::numeric_limits<double>::infinity()) return restore(); // not monotone: give up
    if(tm < pi) hi = mid; else lo = mid;
  }
  return theta_max(hi) < pi || restore();
}

/// raises interior vertex v, the reflex end of the interior edge e, until e alone has
/// theta_e <= pi - margin (bisection to 1 %, from 1e-12 of the shortest edge at v up to that
/// edge's length); false (heights and prisms unchanged) if a prism around v ceases to exist first
inline bool cap_raise_for_edge(Cap_state& s, Intrinsic_triangulation::Index v, Intrinsic_triangulation::Index e, double margin)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const double pi = internal::pi_of<double>(), inf = std::numeric_limits<double>::infinity();
  std::vector<Index> out;
  s.tri.for_each_outgoing(v, [&](Index h) { out.push_back(h); });
  const double h0 = s.h[v];
  double lmin = inf;
  for(Index h : out) lmin = (std::min)(lmin, s.len[s.tri.edge(h)]);
  auto theta_at = [&](double d) {
    s.h[v] = h0 + d;
    for(Index h : out) if(!s.compute_prism(Itr::face(h))) return inf;
    return s.theta(e);
  };
  double lo = 0, hi = 1e-12 * lmin, t = theta_at(hi);
  while(t > pi - margin) {
    if(t == inf || hi > lmin) { theta_at(0); s.h[v] = h0; return false; }
    lo = hi; hi *= 2; t = theta_at(hi);
  }
  for(int k = 0; k < 60 && hi - lo > 1e-2 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    if(theta_at(mid) <= pi - margin) hi = mid; else lo = mid;
  }
  theta_at(hi);
  return true;
}

/// prisms, flips to convexity, curvatures: false if a prism does not exist, the flips fail or
/// reflex edges with non-convex quads remain (the heights are outside the domain of generalized
/// convex caps reachable by flips from the current triangulation)
inline bool cap_evaluate(Cap_state& s, double flip_tol)
{
  if(!s.compute_prisms()) return false;
  std::vector<Intrinsic_triangulation::Index> stuck;
  if(!cap_make_convex(s, flip_tol, stuck) || !stuck.empty()) return false;
  s.compute_curvatures();
  return std::isfinite(s.S);
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_STATE_H
