// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H
#define CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H

/// \file convex_cap_embedding.h
/// Isometric embedding of a disk with a convex polyhedral metric as a convex cap in R^3
/// (Alexandrov's convex cap theorem, by Izmestiev's variational method).

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h> // before layout_planar.h, which uses it without including it
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/Prism.h>
#include <CGAL/Ricci_flow/internal/Sparse_cholesky.h>
#include <CGAL/Ricci_flow/layout_planar.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <limits>
#include <new>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
How `convex_cap_embedding()` updates the heights.
*/
enum class Cap_method
{
  /// Newton's method on the concave functional S(h) with the exact Hessian, a line search on
  /// the directional derivative, and flips that keep the triangulation convex
  NEWTON,
  /// gradient ascent h <- h + t kappa (the paper's Algorithm 2), with a backtracking step t
  /// (halved until S increases and the heights stay in the domain, then grown by 1.5);
  /// slow, meant for animations (see `Cap_settings::visitor`)
  GRADIENT_ASCENT
};

/*!
\ingroup PkgRicciFlowRef
The shape of the starting heights h = c g of `convex_cap_embedding()` (the Hessian vanishes at
h = 0, so the iteration cannot start there). The start must lie in the domain of generalized
convex caps: the prisms exist and flips make every interior dihedral angle <= pi; for small c
this asks g to be concave across the edges of some triangulation of the metric.

The flips can get stuck at a reflex edge whose quad is not convex, as Lawson flips towards a
weighted Delaunay triangulation do: a vertex, typically left by the flips in a sliver with
three neighbours, lies below them. Such a vertex is then raised, by bisection, just enough that
its edges become convex while its prisms still exist, and the flips go on (the edges of its
link may now be flipped, which removes the sliver); at most 20 rounds, counted in
`Cap_result::start_raised_vertices`. Raising a vertex makes an edge at it more convex when the
edge's quad is non-convex at that vertex, but more reflex when it is non-convex at the other
end; the default start (`TORSION_ENVELOPE`) therefore raises for one edge at a time.
*/
enum class Cap_start
{
  /// g = the discrete torsion function: L g = -A, g = 0 on the boundary (L the cotangent
  /// Laplacian of the intrinsic Delaunay triangulation of the metric, A the vertex areas); smooth
  /// and close to concave on convex disks. Scaled so that |g_i - g_j| <= l_ij on every edge.
  TORSION,
  /// g = the edge-path distance to the boundary (Dijkstra), so |g_i - g_j| <= l_ij. Its kinks
  /// along the shortest-path tree are reflex edges that flips usually cannot remove (measured on
  /// paraboloid caps: about a third of the edges, the flips get stuck): kept as a fallback.
  BOUNDARY_DISTANCE,
  /// the default: the torsion shape raised to its concave envelope. The torsion function is not
  /// concave where the metric concentrates curvature in a small region (flowed metrics whose
  /// target follows the input's areas: igl_camelhead leaves about 875 reflex edges that flips
  /// cannot remove, at every scale c, since convexity at small c does not depend on c). So the
  /// shape is first taken at the scale 1e-6, where convexity is concavity of the interpolant in
  /// the flat unfoldings, and the reflex end of every edge that flips cannot make convex is
  /// raised just enough for that edge (one edge at a time: raising a vertex makes an edge more
  /// reflex when its quad is non-convex at the other end), flipping again, until no reflex edge
  /// is left; this builds the missing tips. The raised shape is then scaled as for `TORSION`
  /// (the same pass run on the actual prisms, at most 300 rounds). The raises are counted in
  /// `Cap_result::envelope_raises`. If it fails, `TORSION` and then `BOUNDARY_DISTANCE` are tried.
  TORSION_ENVELOPE
};

/*!
\ingroup PkgRicciFlowRef
The state passed to `Cap_settings::visitor` after the start and after every accepted step.
*/
struct Cap_progress
{
  std::size_t iteration = 0;                 ///< accepted steps so far (0: the starting heights)
  double max_defect = 0;                     ///< max over interior vertices of |kappa_i| (radians)
  double step = 0;                           ///< the accepted step length t (0 at the start)
  std::size_t flips = 0;                     ///< flips so far
  const std::vector<double>* heights = nullptr; ///< current heights per vertex (boundary: 0)
};

/*!
\ingroup PkgRicciFlowRef
The parameters of `convex_cap_embedding()`.
*/
struct Cap_settings
{
  Cap_method method = Cap_method::NEWTON; ///< how the heights are updated
  /// stop when max_i |kappa_i| <= accuracy over the interior vertices (radians)
  double accuracy = 1e-11;
  /// accepted steps at most (Newton steps, or gradient steps); the start-up is not counted
  std::size_t max_iterations = 100;
  /// the shape g of the start h = c g; if it fails (for every c) the other shapes are tried
  Cap_start start = Cap_start::TORSION_ENVELOPE;
  /// the factor c of the start h = c g, in (0, 1) (then |h_i - h_j| < l_ij on every edge). If the
  /// prisms at this start do not exist or flips and vertex raising (see `Cap_start`) cannot make
  /// the triangulation convex, c is halved (at most 30 times)
  double initial_height_factor = 0.5;
  /// optional warm start, one height per vertex of the triangulation (boundary entries are
  /// ignored and set to 0), for example the heights of a previous, nearby metric; used if it
  /// lies in the domain, else scaled by 0.95, 0.9 and 0.8 (the first of these in the domain is
  /// used), otherwise the shape start below is used (each try counts in `Cap_result::start_attempts`)
  std::vector<double> initial_heights;
  /// GRADIENT_ASCENT only: the first trial step t (h <- h + t kappa); 0 means the mean edge length
  double gradient_step = 0;
  /// an interior edge is flipped when its dihedral angle theta_ij exceeds pi + flip_angle_tolerance
  /// (radians); edges within the tolerance are kept (at theta = pi both diagonals give the same cap)
  double flip_angle_tolerance = 1e-12;
  /// input checks: an interior vertex with metric curvature K_i < -curvature_tolerance makes the
  /// metric non-convex; a boundary vertex with angle sum beta_v >= pi - curvature_tolerance makes
  /// the boundary not strictly convex (radians; the angles are rounded, so no exact test exists)
  double curvature_tolerance = 1e-12;
  /// stop with `Status::TIME_LIMIT_REACHED` after this many seconds (0: no limit)
  double maximum_running_time = 0;
  /// called after the start and after every accepted step; returning false stops with
  /// `Status::INTERRUPTED`
  std::function<bool(const Cap_progress&)> visitor;
};

/*!
\ingroup PkgRicciFlowRef
The outcome of `convex_cap_embedding()`.

On success the cap is the polyhedral surface over `triangulation` with vertex positions
`positions`: the boundary vertices lie in the plane z = 0, the interior vertices above it, and
the faces of `triangulation` (the convex triangulation found by the flips, which may differ from
the input's) are the planar pieces of the cap (up to edges with dihedral angle pi).

On failure after the start, `heights`, `triangulation`, `lengths` and `max_defect` describe the
last accepted heights consistently (a generalized convex cap: its prisms exist and all interior
dihedral angles are <= pi + `flip_angle_tolerance`, but its defects kappa are not all zero);
`positions` is then empty. On an input refusal everything but `status`/`message` is empty.
*/
struct Cap_result
{
  /// `OK`, or: `WRONG_TOPOLOGY` (not a disk), `INVALID_PARAMETER` (lengths or settings),
  /// `TRIANGLE_INEQUALITY_VIOLATED` (an input face), `METRIC_NOT_CONVEX`,
  /// `BOUNDARY_NOT_STRICTLY_CONVEX`, `CAP_OVERHANGS` (see `convex_cap_embedding()`), `NOT_CONVERGED`, `LINE_SEARCH_FAILED`, `SOLVER_FAILED`,
  /// `TIME_LIMIT_REACHED`, `INTERRUPTED`, `OUT_OF_MEMORY`, or a status of `layout_planar()` for
  /// the final planar layout
  Status status = Status::OK;
  std::string message;                     ///< `status_message(status)` with details
  std::size_t iterations = 0;              ///< accepted Newton (or gradient) steps, start-up excluded
  std::size_t start_attempts = 0;          ///< starting heights tried (1 if the first start was in the domain)
  /// vertices raised during the start-up to free flips stuck at non-convex quads (see `Cap_start`)
  std::size_t start_raised_vertices = 0;
  /// raises of single vertices by the concave-envelope start (`Cap_start::TORSION_ENVELOPE`)
  std::size_t envelope_raises = 0;
  double max_defect = 0;                   ///< max over interior vertices of |kappa_i| at `heights`
  std::size_t flips = 0;                   ///< edge flips done (start-up included)
  double seconds = 0;                      ///< wall-clock time of the call
  double max_relative_length_error = 0;    ///< max over edges of `triangulation` of | |p_i - p_j| - l_ij | / l_ij
  std::vector<double> heights;             ///< per vertex of the input triangulation (intrinsic index)
  std::vector<std::array<double, 3> > positions; ///< per vertex: (x, y, h); empty unless `OK`
  Intrinsic_triangulation triangulation;   ///< the convex triangulation at `heights` (same vertex indices)
  std::vector<double> lengths;             ///< the lengths of the edges of `triangulation` (the metric)
  /// with `Status::CAP_OVERHANGS`: the interior vertices held at a vertical boundary face whose
  /// defect kappa_i is still positive (they would have to rise past the vertical); else empty
  std::vector<std::size_t> overhang_vertices;
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

#ifndef DOXYGEN_RUNNING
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

/// The concave-envelope pass: flips to convexity, then for every reflex edge left (its quad is
/// not convex, so it cannot be flipped) raises its reflex end just enough that this edge gets
/// theta <= pi - margin (`cap_raise_for_edge()`), and repeats. Heights only grow, so the pass
/// climbs towards the smallest function above the start that is concave across the edges of a
/// flip-reachable triangulation. True when no reflex edge is left (within `max_rounds`, and
/// before `expired()`, if given, returns true).
inline bool cap_envelope_pass(Cap_state& s, double margin, int max_rounds, std::size_t* raises = nullptr,
                              const std::function<bool()>* expired = nullptr)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const double pi = internal::pi_of<double>();
  std::vector<Index> stuck;
  for(int round = 0; round < max_rounds; ++round) {
    if(expired && *expired && (*expired)()) return false;
    if(!cap_make_convex(s, 1e-12, stuck)) return false;
    if(stuck.empty()) return true;
    for(Index e : stuck) {
      if(!(s.theta(e) > pi + 1e-12)) continue; // fixed by an earlier raise of this round
      const Index v = cap_reflex_end(s, e);
      if(v == Itr::null() || s.tri.is_boundary_vertex(v)) continue;
      if(cap_raise_for_edge(s, v, e, margin) && raises) ++*raises;
    }
  }
  return false;
}

/// The vertical-wall bounds: per vertex, the largest height at which every face of `s.tri` whose
/// two other corners are boundary vertices (height 0) keeps its prism, the altitude of the vertex
/// over the opposite side in the metric (at that height the face is vertical); +infinity for
/// vertices without such a face. `face` receives the face giving the bound (or null). A graph cap
/// satisfies h_v < bound_v (any isometric embedding with the boundary at height 0 has h_v at
/// most the distance from v to the boundary, equality only along a vertical segment).
inline void cap_rim_bounds(const Cap_state& s, std::vector<double>& bound, std::vector<Intrinsic_triangulation::Index>& face)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  bound.assign(s.tri.number_of_vertices(), std::numeric_limits<double>::infinity());
  face.assign(s.tri.number_of_vertices(), Itr::null());
  for(Index f = 0; f < Index(s.tri.number_of_faces()); ++f) {
    int apex = -1, on_boundary = 0;
    for(int k = 0; k < 3; ++k) {
      if(s.tri.is_boundary_vertex(s.tri.origin(3 * f + Index(k)))) ++on_boundary; else apex = k;
    }
    if(on_boundary != 2) continue;
    double l[3];
    for(int k = 0; k < 3; ++k) l[k] = s.len[s.tri.edge(3 * f + Index(k))];
    const double altitude = four_area(l[0], l[1], l[2]) / (2 * l[(apex + 1) % 3]); // corner k is opposite edge k+1
    const Index v = s.tri.origin(3 * f + Index(apex));
    if(altitude < bound[v]) { bound[v] = altitude; face[v] = f; }
  }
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

/// the Hessian d kappa_i / d h_j restricted to the unknowns (interior vertices), negated, lower
/// triangle, with `shift` added to the diagonal. -H is the weighted Laplacian with the edge
/// weights w_ij = l_ij (cot alpha_ij + cot alpha'_ij) / lbar_ij^2 (boundary edges: one prism;
/// their boundary ends are not unknowns), positive exactly on the edges with theta_ij < pi: so
/// -H is positive semidefinite on convex caps.
inline void cap_negative_hessian(const Cap_state& s, const std::vector<Intrinsic_triangulation::Index>& unknown,
                                 std::size_t n, double shift, Eigen::SparseMatrix<double>& A)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index none = Intrinsic_triangulation::null();
  // per edge: q = d omega_a / d h_b summed over its prisms (= -w)
  std::vector<double> q(s.tri.number_of_edges(), 0.0);
  for(Index f = 0; f < Index(s.tri.number_of_faces()); ++f)
    for(int k = 0; k < 3; ++k) q[s.tri.edge(3 * f + Index(k))] += s.prism[f].d_omega[k];
  std::vector<Eigen::Triplet<double> > trip;
  trip.reserve(3 * s.tri.number_of_edges() + n);
  for(Index e = 0; e < Index(s.tri.number_of_edges()); ++e) {
    // kappa = 2 pi - omega, so -H collects +d omega: -H += w (e_a - e_b)(e_a - e_b)^T, w = -q
    const Index g = s.tri.edge_halfedge(e);
    const Index a = unknown[s.tri.origin(g)], b = unknown[s.tri.target(g)];
    const double w = q[e];
    if(a == b) continue; // a loop: (e_a - e_a) = 0 (and boundary-boundary edges have no unknown)
    if(a != none) trip.emplace_back(int(a), int(a), -w);
    if(b != none) trip.emplace_back(int(b), int(b), -w);
    if(a != none && b != none) trip.emplace_back(int((std::max)(a, b)), int((std::min)(a, b)), w);
  }
  for(std::size_t i = 0; i < n; ++i) trip.emplace_back(int(i), int(i), shift);
  A.resize(Eigen::Index(n), Eigen::Index(n));
  A.setFromTriplets(trip.begin(), trip.end());
}

/// edge-path distances (Dijkstra on lengths) from every vertex to the boundary
inline std::vector<double> cap_boundary_distance(const Intrinsic_triangulation& tri, const std::vector<double>& len)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t nv = tri.number_of_vertices();
  std::vector<std::vector<std::pair<Index, double> > > adj(nv);
  for(Index g = 0; g < Index(tri.number_of_halfedges()); ++g) {
    const Index a = tri.origin(g), b = tri.target(g);
    adj[a].emplace_back(b, len[tri.edge(g)]);
    if(tri.is_boundary_halfedge(g)) adj[b].emplace_back(a, len[tri.edge(g)]);
  }
  std::vector<double> d(nv, std::numeric_limits<double>::infinity());
  typedef std::pair<double, Index> QE;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE> > q;
  for(Index v = 0; v < Index(nv); ++v) if(tri.is_boundary_vertex(v)) { d[v] = 0; q.emplace(0.0, v); }
  while(!q.empty()) {
    const QE top = q.top(); q.pop();
    if(top.first > d[top.second]) continue;
    for(const auto& w : adj[top.second]) {
      const double c = top.first + w.second;
      if(c < d[w.first]) { d[w.first] = c; q.emplace(c, w.first); }
    }
  }
  return d;
}

/// the discrete torsion function g (L g = -A on the interior, g = 0 on the boundary; cotangent
/// Laplacian of the intrinsic Delaunay triangulation, barycentric vertex areas), scaled so that
/// max over edges of |g_i - g_j| / l_ij = 1; empty if the solve fails
inline std::vector<double> cap_torsion_shape(const Intrinsic_triangulation& itr0, const std::vector<double>& len0)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index none = Intrinsic_triangulation::null();
  Intrinsic_triangulation itr = itr0;
  std::vector<double> len = len0;
  flip_to_delaunay(itr, len, 0, Flip_rule::EUCLIDEAN); // not Delaunay at a flip cap: still usable
  const std::size_t nv = itr.number_of_vertices();
  std::vector<Index> unknown(nv, none);
  std::size_t n = 0;
  for(Index v = 0; v < Index(nv); ++v) if(!itr.is_boundary_vertex(v)) unknown[v] = Index(n++);
  std::vector<double> g(nv, 0.0);
  if(n == 0) return g;
  std::vector<Eigen::Triplet<double> > trip;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(n)), x;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double l[3];
    for(int k = 0; k < 3; ++k) l[k] = len[itr.edge(3 * f + Index(k))];
    Euclidean_triangle_angles t;
    if(!euclidean_triangle_angles(l, t)) return std::vector<double>();
    for(int k = 0; k < 3; ++k) {
      // edge k (corner k to k+1) is opposite corner k+2, whose angle is t.angle[k]
      const Index a = unknown[itr.origin(3 * f + Index(k))], c = unknown[itr.origin(3 * f + Index((k + 1) % 3))];
      const double w = 0.5 * t.cot[k];
      if(a != none) { trip.emplace_back(int(a), int(a), w); b[Eigen::Index(a)] += t.four_area / 12; }
      if(c != none) trip.emplace_back(int(c), int(c), w);
      if(a != none && c != none && a != c) trip.emplace_back(int((std::max)(a, c)), int((std::min)(a, c)), -w);
    }
  }
  Eigen::SparseMatrix<double> A;
  A.resize(Eigen::Index(n), Eigen::Index(n));
  A.setFromTriplets(trip.begin(), trip.end());
  Sparse_cholesky solver;
  if(!solver.analyze(A) || !solver.factorize(A) || !solver.solve(b, x)) return std::vector<double>();
  for(Index v = 0; v < Index(nv); ++v) if(unknown[v] != none) g[v] = x[Eigen::Index(unknown[v])];
  double slope = 0;
  for(Index h = 0; h < Index(itr0.number_of_halfedges()); ++h)
    slope = (std::max)(slope, std::abs(g[itr0.origin(h)] - g[itr0.target(h)]) / len0[itr0.edge(h)]);
  if(!(slope > 0) || !std::isfinite(slope)) return std::vector<double>();
  for(double& y : g) y /= slope;
  return g;
}

/// The start of `Cap_start::TORSION_ENVELOPE`: the torsion shape g0 at the tiny scale c0 = 1e-6
/// (where the convexity of the lift is, to first order, the concavity of the PL interpolant of
/// g0 across the edges in their flat unfoldings) raised by `cap_envelope_pass()` (margin 1e-3 c0)
/// until no reflex edge is left, which builds the tips that the curvature concentrated in small
/// regions needs; then g = h / c0 is scaled to c g with c = 1/2 over its largest slope |g_i -
/// g_j| / l_ij, halved until the prisms exist and the same pass on the actual prisms (margin 1e-3
/// c, at most 300 rounds) leaves no reflex edge. Empty if the torsion shape fails, the first
/// pass does not end (5000 rounds) or `expired()` returns true.
inline std::vector<double> cap_envelope_start(const Intrinsic_triangulation& tri, const std::vector<double>& len,
                                              std::size_t* raises = nullptr, const std::function<bool()>* expired = nullptr)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::vector<double> g0 = cap_torsion_shape(tri, len);
  const std::size_t nv = tri.number_of_vertices();
  if(g0.size() != nv) return std::vector<double>();
  const double c0 = 1e-6;
  Cap_state s;
  s.tri = tri; s.len = len; s.h.assign(nv, 0.0);
  for(Index v = 0; v < Index(nv); ++v) if(!tri.is_boundary_vertex(v)) s.h[v] = c0 * g0[v];
  if(!s.compute_prisms() || !cap_envelope_pass(s, 1e-3 * c0, 5000, raises, expired)) return std::vector<double>();
  std::vector<double> g(nv);
  for(Index v = 0; v < Index(nv); ++v) g[v] = s.h[v] / c0;
  double slope = 0;
  for(Index h = 0; h < Index(tri.number_of_halfedges()); ++h)
    slope = (std::max)(slope, std::abs(g[tri.origin(h)] - g[tri.target(h)]) / len[tri.edge(h)]);
  if(!(slope > 0) || !std::isfinite(slope)) return std::vector<double>();
  for(double c = 0.5 / slope; c > c0; c *= 0.5) {
    Cap_state t;
    t.tri = tri; t.len = len; t.h.resize(nv);
    for(Index v = 0; v < Index(nv); ++v) t.h[v] = c * g[v];
    if(t.compute_prisms() && cap_envelope_pass(t, 1e-3 * c, 300, raises, expired)) return t.h;
    if(expired && *expired && (*expired)()) return std::vector<double>();
  }
  return s.h;
}

} // namespace internal
#endif // DOXYGEN_RUNNING

/*!
\ingroup PkgRicciFlowRef

embeds the disk `itr` with the per-edge metric `lengths` (indexed like the edges of `itr`) as a
convex cap: a convex polyhedral surface in R^3, the graph of a concave piecewise linear
function over a convex polygon, zero on the polygon's boundary, isometric to the metric
(Alexandrov's convex cap theorem; the cap is unique up to rigid motions).

<b>Admissible metrics.</b> The metric must be convex: metric curvature K_i = 2 pi - (sum of the
angles at i) >= 0 at every interior vertex; and its boundary strictly convex: angle sum
beta_v < pi at every boundary vertex. A boundary angle sum equal to pi would need vertical walls
(degenerate prisms) and is refused. Both tests use `Cap_settings::curvature_tolerance`.

<b>Caps that overhang.</b> These conditions do not make the cap a graph over its base: the
convex polytope bounded by the cap and its base polygon may lean outward at a boundary face
(such a face has an obtuse dihedral angle with the base), and the metric of its upper surface is
still convex with a strictly convex boundary (test_convex_cap builds one). Heights over the base
cannot describe such a cap: an interior vertex v of a face whose two other corners are on the
boundary can rise at most to its altitude over their side (the face is then vertical; any
embedding with the boundary at height 0 has h_v at most the distance from v to the boundary).
The iteration holds such vertices at that bound while they push upwards (kappa_v > 0; projected
Newton), and likewise the interior corners of a vertical face with one boundary corner; when
every other defect is below the accuracy and held vertices keep kappa_v > 0, the maximum of S
lies on the vertical: the result is `Status::CAP_OVERHANGS`, the held vertices are listed in
`Cap_result::overhang_vertices`, and the partial state is kept as for the other failures.
Metrics flowed to nearly vertical walls (`convex_cap_curvature()` with a small eps on a coarse or
irregular mesh) often overhang; a larger eps gives a graph.

<b>Method</b> (Izmestiev, "A variational proof of Alexandrov's convex cap theorem", Geom.
Dedicata 2008; paper section 6, Algorithms 1 and 2). The unknowns are the heights h_i of the
interior vertices (boundary heights are 0). Every triangle with the heights of its vertices
spans a prism (`internal/Prism.h`); the projected lengths are lbar_ij = sqrt(l_ij^2 - (h_i - h_j)^2).
The defect of the generalized cap at vertex i is kappa_i = 2 pi - (sum of the projected angles
around i), not to be confused with the metric curvature K_i. The concave functional
  S(h) = sum_int h_i kappa_i + sum_int.edges l_ij (pi - theta_ij) + sum_bd.edges l_ij (pi/2 - eta_ij)
(theta: dihedral angle of the cap at an interior edge, eta: at a boundary edge, between the cap
and its vertical wall) has the gradient kappa and the Hessian
d kappa_i / d h_j = l_ij (cot alpha_ij + cot alpha'_ij) / lbar_ij^2 (i != j, the two prisms on ij),
d kappa_i / d h_i = -(sum over the other vertices); it is maximised where kappa = 0, which is the cap.
The Hessian vanishes at h = 0 (all prisms flat), so the iteration starts from h = c g (see
`Cap_start`, `Cap_settings::initial_height_factor`) or from `Cap_settings::initial_heights`;
the start-up is not counted in `Cap_result::iterations`. Newton steps are
damped by a line search that stays in the domain of generalized convex caps (all prisms exist,
decided exactly; theta_ij <= pi on every interior edge after flips) and accepts a step t when
the directional derivative kappa(h + t p) . p >= -1/2 kappa(h) . p and S did not decrease
(beyond rounding). After every trial step, interior edges with theta_ij > pi +
`Cap_settings::flip_angle_tolerance` are flipped (the new diagonal gets its intrinsic length in
the metric), which keeps the triangulation convex, i.e. the weighted Delaunay triangulation of
Bobenko and Izmestiev. Finally the projected metric lbar is laid out in the plane
(`layout_planar()`) and the positions are (x, y, h).

The input is not modified; the flips are done on a copy, returned in `Cap_result::triangulation`.

\param itr a topological disk (one boundary loop, Euler characteristic 1)
\param lengths one length per edge of `itr`, positive and finite
\param settings the parameters
*/
inline Cap_result convex_cap_embedding(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                       const Cap_settings& settings = Cap_settings());

namespace internal {

/// `convex_cap_embedding()` on a triangulation without self-folded faces
inline Cap_result convex_cap_embedding_impl(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                            const Cap_settings& settings)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const auto t_start = std::chrono::steady_clock::now();
  auto elapsed = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };
  const double pi = internal::pi_of<double>();
  Cap_result r;
  auto fail = [&](Status s, const std::string& detail) {
    r.status = s;
    r.message = std::string(status_message(s)) + (detail.empty() ? "" : " (" + detail + ")");
    r.seconds = elapsed();
    return r;
  };
  try {
    // ---------------------------------------------------------------- input checks
    const std::size_t nv = itr.number_of_vertices(), ne = itr.number_of_edges(), nf = itr.number_of_faces();
    if(nf == 0) return fail(Status::EMPTY_MESH, "");
    if(lengths.size() != ne)
      return fail(Status::INVALID_PARAMETER, std::to_string(lengths.size()) + " lengths for " + std::to_string(ne) + " edges");
    for(std::size_t e = 0; e < ne; ++e)
      if(!(lengths[e] > 0) || !std::isfinite(lengths[e]))
        return fail(Status::INVALID_PARAMETER, "the length of edge " + std::to_string(e) + " is not positive and finite");
    if(!(settings.initial_height_factor > 0 && settings.initial_height_factor < 1) ||
       !(settings.accuracy > 0) || !(settings.flip_angle_tolerance >= 0) || !(settings.curvature_tolerance >= 0) ||
       !(settings.gradient_step >= 0) || !(settings.maximum_running_time >= 0) ||
       !std::isfinite(settings.gradient_step))
      return fail(Status::INVALID_PARAMETER, "a Cap_settings value is out of range");
    if(!settings.initial_heights.empty() && settings.initial_heights.size() != nv)
      return fail(Status::INVALID_PARAMETER, "initial_heights must have one entry per vertex");
    if(itr.euler_characteristic() != 1 || itr.number_of_boundary_loops() != 1)
      return fail(Status::WRONG_TOPOLOGY, "a convex cap needs a topological disk");
    std::vector<double> angle_sum(nv, 0.0);
    for(Index f = 0; f < Index(nf); ++f) {
      double l[3];
      for(int k = 0; k < 3; ++k) l[k] = lengths[itr.edge(3 * f + Index(k))];
      internal::Euclidean_triangle_angles t;
      if(!internal::is_valid_euclidean_triangle(l[0], l[1], l[2]) || !internal::euclidean_triangle_angles(l, t))
        return fail(Status::TRIANGLE_INEQUALITY_VIOLATED, "face " + std::to_string(f));
      for(int k = 0; k < 3; ++k) angle_sum[itr.origin(3 * f + Index(k))] += t.angle[(k + 1) % 3];
    }
    for(Index v = 0; v < Index(nv); ++v) {
      if(itr.is_boundary_vertex(v)) {
        if(!(angle_sum[v] < pi - settings.curvature_tolerance))
          return fail(internal::cap_status_boundary_not_strictly_convex,
                      "boundary not strictly convex: angle sum " + std::to_string(angle_sum[v]) +
                      " >= pi at boundary vertex " + std::to_string(v) + "; a convex cap would need vertical walls");
      } else if(!(2 * pi - angle_sum[v] >= -settings.curvature_tolerance)) {
        return fail(internal::cap_status_metric_not_convex,
                    "metric not convex: curvature " + std::to_string(2 * pi - angle_sum[v]) +
                    " < 0 at interior vertex " + std::to_string(v));
      }
    }
    std::vector<Index> interior;
    for(Index v = 0; v < Index(nv); ++v)
      if(!itr.is_boundary_vertex(v)) interior.push_back(v);
    const std::size_t n = interior.size();

    // ---------------------------------------------------------------- start
    internal::Cap_state cur;
    cur.tri = itr;
    cur.len = lengths;
    bool started = false;
    // A start is accepted when its prisms exist and flips make it convex. Flipping can get stuck
    // at reflex edges whose quads are not convex (as Lawson flips for weighted Delaunay
    // triangulations do: a vertex sits below its neighbours, typically in a sliver made by the
    // flips, and would have to leave the triangulation). Then that vertex is raised just enough
    // that its edges become convex, if its prisms allow (cap_raise_vertex), and the flips go on
    // (at most 20 rounds).
    auto try_start = [&](const std::vector<double>& h0) {
      internal::Cap_state s;
      s.tri = itr; s.len = lengths; s.h = h0;
      for(Index v = 0; v < Index(nv); ++v) if(itr.is_boundary_vertex(v)) s.h[v] = 0;
      ++r.start_attempts;
      std::size_t raised = 0;
      bool ok = s.compute_prisms();
      std::vector<Index> stuck;
      for(int round = 0; ok; ++round) {
        if(!internal::cap_make_convex(s, settings.flip_angle_tolerance, stuck)) { ok = false; break; }
        if(stuck.empty()) break;
        if(round == 20) { ok = false; break; }
        for(Index e : stuck) {
          if(!(s.theta(e) > pi + settings.flip_angle_tolerance)) continue; // fixed by an earlier raise
          const Index v = internal::cap_reflex_end(s, e);
          if(v == Itr::null() || !internal::cap_raise_vertex(s, v)) { ok = false; break; }
          ++raised;
        }
      }
      if(ok) { s.compute_curvatures(); ok = std::isfinite(s.S); }
      r.flips += s.flips;
      if(ok) { s.flips = 0; cur = std::move(s); r.start_raised_vertices = raised; }
      return ok;
    };
    // a warm start just outside the domain (typically the cap of a nearby metric, whose steepest
    // faces lose their prisms in this metric's triangulation) is retried scaled down a little
    for(double scale : {1.0, 0.95, 0.9, 0.8}) {
      if(started || settings.initial_heights.empty()) break;
      std::vector<double> h0 = settings.initial_heights;
      for(double& y : h0) y *= scale;
      started = try_start(h0);
    }
    if(!started && settings.start == Cap_start::TORSION_ENVELOPE) {
      const std::function<bool()> expired = [&]() {
        return settings.maximum_running_time > 0 && elapsed() > settings.maximum_running_time;
      };
      const std::vector<double> h0 = internal::cap_envelope_start(itr, lengths, &r.envelope_raises, &expired);
      if(h0.size() == nv) started = try_start(h0);
      if(!started && expired()) return fail(Status::TIME_LIMIT_REACHED, "during the start-up");
    }
    for(int pass = 0; pass < 2 && !started; ++pass) {
      const bool torsion = (settings.start != Cap_start::BOUNDARY_DISTANCE) == (pass == 0);
      const std::vector<double> g = torsion ? internal::cap_torsion_shape(itr, lengths)
                                            : internal::cap_boundary_distance(itr, lengths);
      if(g.size() != nv) continue;
      double c = settings.initial_height_factor;
      for(int attempt = 0; attempt <= 30 && !started; ++attempt, c *= 0.5) {
        std::vector<double> h0(nv);
        for(Index v = 0; v < Index(nv); ++v) h0[v] = c * g[v];
        started = try_start(h0);
      }
    }
    if(!started)
      return fail(Status::NOT_CONVERGED, "no starting heights h = c g in the domain of generalized convex caps "
                                         "(torsion envelope, torsion and boundary-distance shapes, c halved 30 times)");
    auto fill_partial = [&]() {
      r.heights = cur.h;
      r.max_defect = cur.max_defect();
      r.flips += cur.flips;
      cur.flips = 0;
      r.triangulation = cur.tri;
      r.lengths = cur.len;
    };
    auto stop = [&](Status s, const std::string& detail) { fill_partial(); return fail(s, detail); };
    auto visit = [&](double step) {
      if(!settings.visitor) return true;
      Cap_progress p;
      p.iteration = r.iterations; p.max_defect = cur.max_defect(); p.step = step;
      p.flips = r.flips + cur.flips; p.heights = &cur.h;
      return settings.visitor(p);
    };
    if(!visit(0)) return stop(Status::INTERRUPTED, "");

    // ---------------------------------------------------------------- iteration
    internal::Sparse_cholesky solver;
    bool analysed = false;
    double mean_length = 0;
    for(double l : lengths) mean_length += l;
    mean_length /= double(ne);
    double grad_t = settings.gradient_step > 0 ? settings.gradient_step : mean_length;
    // a vertex within held_margin (relative) of its vertical-wall bound that pushes upwards is
    // held; steps stop clip_margin below the bound (the prism still exists there, decided exactly)
    const double held_margin = 1e-7, clip_margin = 1e-9;
    std::vector<double> bound;
    std::vector<Index> bound_face;
    while(n > 0 && cur.max_defect() > settings.accuracy) {
      if(r.iterations >= settings.max_iterations)
        return stop(Status::NOT_CONVERGED, std::to_string(r.iterations) + " steps, max |kappa| = " +
                                              std::to_string(cur.max_defect()));
      if(settings.maximum_running_time > 0 && elapsed() > settings.maximum_running_time)
        return stop(Status::TIME_LIMIT_REACHED, "");
      // Vertical walls: an interior vertex whose boundary face (two corners on the boundary) is
      // vertical cannot rise further (its prism ends there). Such a vertex that still pushes
      // upwards (kappa > 0) is held at its bound and the Newton step is taken for the others
      // (projected Newton for the bounds h_v <= bound_v); trial steps are clipped just below the
      // bounds. If only held vertices keep a defect, the maximum of S over the caps is at the
      // vertical: the cap of the metric leans outward there (Status::CAP_OVERHANGS).
      internal::cap_rim_bounds(cur, bound, bound_face);
      // a face with one boundary corner whose projection is flat (relative 16 A^2 below 1e-9) is
      // vertical too: its interior corners that push upwards are held as well
      std::vector<char> wall(nv, 0);
      std::vector<Index> wall_face(nv, Itr::null());
      for(Index f = 0; f < Index(cur.tri.number_of_faces()); ++f) {
        int nb = 0;
        for(int k = 0; k < 3; ++k) nb += cur.tri.is_boundary_vertex(cur.tri.origin(3 * f + Index(k)));
        if(nb != 1) continue;
        const internal::Prism& pr = cur.prism[f];
        const double ssum = pr.lbar2[0] + pr.lbar2[1] + pr.lbar2[2];
        if(pr.four_area * pr.four_area < 1e-9 * ssum * ssum)
          for(int k = 0; k < 3; ++k) {
            const Index v = cur.tri.origin(3 * f + Index(k));
            wall[v] = 1;
            if(wall_face[v] == Itr::null()) wall_face[v] = f;
          }
      }
      std::vector<Index> free_unknown(nv, Itr::null()), free_vertices, held;
      double free_defect = 0;
      for(Index v : interior) {
        if(((bound[v] < std::numeric_limits<double>::infinity() && cur.h[v] >= (1 - held_margin) * bound[v]) || wall[v]) && cur.kappa[v] > 0) {
          held.push_back(v);
        } else {
          free_unknown[v] = Index(free_vertices.size());
          free_vertices.push_back(v);
          free_defect = (std::max)(free_defect, std::abs(cur.kappa[v]));
        }
      }
      if(free_defect <= settings.accuracy) {
        Index worst = held.front();
        for(Index v : held) if(cur.kappa[v] > cur.kappa[worst]) worst = v;
        for(Index v : held) r.overhang_vertices.push_back(std::size_t(v));
        const bool rim = bound_face[worst] != Itr::null() && cur.h[worst] >= (1 - held_margin) * bound[worst];
        const Index f = rim ? bound_face[worst] : wall_face[worst];
        std::string corners;
        for(int k = 0; k < 3; ++k) corners += (k ? ", " : "") + std::to_string(cur.tri.origin(3 * f + Index(k)));
        return stop(Status::CAP_OVERHANGS,
                    std::to_string(held.size()) + (held.size() == 1 ? " interior vertex" : " interior vertices") +
                    " on vertical faces at the boundary still pushing upwards (kappa > 0), e.g. vertex " +
                    std::to_string(worst) + " (kappa = " + std::to_string(cur.kappa[worst]) + ") on the vertical face (" + corners + ")" +
                    (rim ? ", at a height equal to its distance to the opposite side, whose ends are on the boundary" : "") +
                    "; every other defect is below the accuracy");
      }
      const std::size_t m = free_vertices.size();
      Eigen::VectorXd g(m), p(m);
      for(std::size_t i = 0; i < m; ++i) g[Eigen::Index(i)] = cur.kappa[free_vertices[i]];
      const double S0 = cur.S, tolS = 1e-13 * cur.S_scale;
      bool accepted = false;
      double t_acc = 0;
      internal::Cap_state trial;
      auto make_trial = [&](double t) {
        trial = cur;
        for(std::size_t i = 0; i < m; ++i) {
          const Index v = free_vertices[i];
          const double step = t * p[Eigen::Index(i)];
          double hv = cur.h[v] + step;
          if(step > 0 && bound[v] < std::numeric_limits<double>::infinity()) {
            const double top = (1 - clip_margin) * bound[v];
            if(hv > top) hv = (std::max)(cur.h[v], top);
          }
          trial.h[v] = hv;
        }
        return internal::cap_evaluate(trial, settings.flip_angle_tolerance);
      };
      if(settings.method == Cap_method::NEWTON) {
        // Newton direction p = (-H)^{-1} kappa; a diagonal shift if -H is not positive definite
        Eigen::SparseMatrix<double> A;
        bool solved = false;
        double diag_max = 0;
        for(double shift = 0, tries = 0; tries < 12 && !solved; ++tries) {
          internal::cap_negative_hessian(cur, free_unknown, m, shift, A);
          if(tries == 0)
            for(Eigen::Index i = 0; i < A.outerSize(); ++i) diag_max = (std::max)(diag_max, std::abs(A.coeff(i, i)));
          if(!analysed) { solver.analyze(A); analysed = true; }
          if(solver.factorize(A) && solver.solve(g, p)) solved = p.dot(g) > 0;
          if(!solved) {
            shift = (shift == 0) ? 1e-10 * (diag_max > 0 ? diag_max : 1.0) : 100 * shift;
            analysed = false; // the pattern may change after flips anyway; redo the analysis
          }
        }
        if(!solved) return stop(Status::SOLVER_FAILED, "the Hessian could not be factored");
        analysed = false; // flips change the pattern of the next Hessian
        const double g0 = p.dot(g);
        double t = 1;
        for(int ls = 0; ls < 60 && !accepted; ++ls) {
          if(!make_trial(t)) { t *= 0.5; continue; }
          double gt = 0;
          for(std::size_t i = 0; i < m; ++i) gt += trial.kappa[free_vertices[i]] * p[Eigen::Index(i)];
          if(gt >= -0.5 * g0 && trial.S >= S0 - tolS) { accepted = true; t_acc = t; break; }
          // safeguarded secant step on the directional derivative
          const double ts = (gt < g0) ? t * g0 / (g0 - gt) : 0.5 * t;
          t = (std::min)(0.5 * t, (std::max)(0.1 * t, ts));
        }
      } else {
        p = g;
        const double g0 = p.dot(g);
        double t = grad_t;
        for(int ls = 0; ls < 60 && !accepted; ++ls) {
          if(make_trial(t) && trial.S >= S0 + 1e-4 * t * g0 - tolS) { accepted = true; t_acc = t; break; }
          t *= 0.5;
        }
        grad_t = 1.5 * t_acc;
      }
      if(!accepted)
        return stop(Status::LINE_SEARCH_FAILED, "after " + std::to_string(r.iterations) + " steps, max |kappa| = " +
                                                   std::to_string(cur.max_defect()));
      cur = std::move(trial);
      ++r.iterations;
      if(!visit(t_acc)) return stop(Status::INTERRUPTED, "");
    }

    // ---------------------------------------------------------------- layout of the projection
    fill_partial();
    std::vector<double> lbar(ne);
    for(Index e = 0; e < Index(ne); ++e) lbar[e] = cur.projected_length(e);
    std::vector<std::array<double, 2> > uv;
    const Layout_result lr = layout_planar(cur.tri, lbar, uv);
    if(!lr) return fail(lr.status, "planar layout of the projected metric: " + lr.message);
    r.positions.assign(nv, {{0.0, 0.0, 0.0}});
    for(Index c = 0; c < Index(cur.tri.number_of_halfedges()); ++c) {
      const Index v = cur.tri.origin(c);
      r.positions[v] = {{uv[c][0], uv[c][1], cur.h[v]}};
    }
    for(Index e = 0; e < Index(ne); ++e) {
      const Index g = cur.tri.edge_halfedge(e);
      const auto& a = r.positions[cur.tri.origin(g)];
      const auto& b = r.positions[cur.tri.target(g)];
      const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      r.max_relative_length_error = (std::max)(r.max_relative_length_error, std::abs(d - cur.len[e]) / cur.len[e]);
    }
    r.status = Status::OK;
    r.message = status_message(Status::OK);
    r.seconds = elapsed();
    return r;
  } catch(const std::bad_alloc&) {
    return fail(Status::OUT_OF_MEMORY, "");
  }
}

} // namespace internal

/// A self-folded face (a vertex of degree 1 inside a loop, which a flow with
/// `Flow_settings::self_folded_triangles` may leave) is not a face of a cap. The embedding works on
/// a copy that refuses self-folded flips, so that its own flips make none, and first unfolds the
/// input's self-folded faces by Euclidean flips of their loops where the loop's quad is convex
/// (the metric is kept); a loop that cannot flip stays, for the embedding's flips to remove.
inline Cap_result convex_cap_embedding(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                       const Cap_settings& settings)
{
  typedef Intrinsic_triangulation::Index Index;
  // (invalid lengths are refused by the embedding; a flip never uses them: flip_edge() refuses a
  // quad whose faces are not triangles)
  if(lengths.size() != itr.number_of_edges() || (!itr.self_folded_triangles() && itr.number_of_self_folded_faces() == 0))
    return internal::convex_cap_embedding_impl(itr, lengths, settings);
  Intrinsic_triangulation tri = itr;
  tri.set_self_folded_triangles(false);
  std::vector<double> len = lengths;
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    if(!tri.is_self_folded_face(f)) continue;
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k), t = tri.twin(h);
      if(t != Intrinsic_triangulation::null() && Intrinsic_triangulation::face(t) != f) { // the loop
        flip_edge(tri, len, tri.edge(h), Flip_rule::EUCLIDEAN); // (refused, changing nothing, if its quad is not convex)
        break;
      }
    }
  }
  return internal::convex_cap_embedding_impl(tri, len, settings);
}

/*!
\ingroup PkgRicciFlowRef

embeds the topological disk `tm`, with the metric of its edge lengths (measured between the
points of its vertex point map), as a convex cap (`convex_cap_embedding()` on its intrinsic
triangulation) and writes the cap position (x, y, h) of every vertex into `cap_point_map`: the
boundary in the plane z = 0, the interior above it. `tm` is never modified, and nothing is
written unless the status is `OK`. The input checks of `make_intrinsic_triangulation()` come
first (their statuses are returned as they are). `Cap_result` indexes the intrinsic vertices in
`vertices(tm)` order.

\tparam TriangleMesh a model of `FaceListGraph` (for example `CGAL::Surface_mesh` or
`CGAL::Polyhedron_3`)
\tparam VertexCapPointMap a writable property map from `vertex_descriptor` to a 3D point type
constructible from three doubles

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the input positions (only their distances are used)}
    \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map} \cgalParamDescription{an index map used to number the vertices}
    \cgalParamDefault{the mesh's own index, or an initialized dynamic map} \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations} \cgalParamDescription{`Cap_settings::max_iterations`}
    \cgalParamDefault{100} \cgalParamNEnd
  \cgalParamNBegin{accuracy} \cgalParamDescription{`Cap_settings::accuracy` (max |kappa|, radians)}
    \cgalParamDefault{1e-11} \cgalParamNEnd
  \cgalParamNBegin{maximum_running_time} \cgalParamDescription{`Cap_settings::maximum_running_time` (seconds, 0: none)}
    \cgalParamDefault{0} \cgalParamNEnd
\cgalNamedParamsEnd
*/
template <class TriangleMesh, class VertexCapPointMap, class NamedParameters = parameters::Default_named_parameters>
Cap_result convex_cap_embedding(const TriangleMesh& tm, VertexCapPointMap cap_point_map,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Intrinsic_triangulation::Index Index;
  Cap_result r;
  Intrinsic_triangulation itr;
  Mesh_correspondence<TriangleMesh> corr;
  const Input_report in = make_intrinsic_triangulation(tm, itr, corr, np);
  if(!in) { r.status = in.status; r.message = in.message; return r; }
  Cap_settings settings;
  settings.max_iterations = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), settings.max_iterations));
  settings.accuracy = choose_parameter(get_parameter(np, CGAL::internal_np::accuracy), settings.accuracy);
  settings.maximum_running_time = choose_parameter(get_parameter(np, CGAL::internal_np::maximum_running_time), settings.maximum_running_time);
  r = convex_cap_embedding(itr, itr.lengths(), settings);
  if(!r) return r;
  typedef typename boost::property_traits<VertexCapPointMap>::value_type Point_3;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    put(cap_point_map, corr.vertices[itr.input_vertex(v)], Point_3(r.positions[v][0], r.positions[v][1], r.positions[v][2]));
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H
