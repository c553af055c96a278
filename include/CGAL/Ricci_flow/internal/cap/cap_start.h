// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_START_H
#define CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_START_H

/// \file internal/cap/cap_start.h
/// Part of `convex_cap_embedding.h` (which includes it after `Cap_settings` and `Cap_result`): the
/// input checks of `convex_cap_embedding()` and its starting heights: the shapes g of the start
/// h = c g (the discrete torsion function, the boundary distance, the torsion shape raised to its
/// concave envelope), the warm start, and the tries that accept the first start in the domain of
/// generalized convex caps.

#ifndef CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H
#error "internal/cap/cap_start.h is a part of <CGAL/Ricci_flow/convex_cap_embedding.h>: include that header"
#endif

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/cap/cap_state.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/Sparse_cholesky.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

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

/// one run of `convex_cap_embedding_impl()`: its arguments, its clock, the result so far and the
/// current generalized convex cap
struct Cap_run
{
  const Intrinsic_triangulation& itr;
  const std::vector<double>& lengths;
  const Cap_settings& settings;
  std::chrono::steady_clock::time_point t_start;
  Cap_result r;
  Cap_state cur;

  Cap_run(const Intrinsic_triangulation& itr_, const std::vector<double>& lengths_, const Cap_settings& settings_)
    : itr(itr_), lengths(lengths_), settings(settings_), t_start(std::chrono::steady_clock::now()) {}
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); }
  /// the failure `s` in `r`, with `detail`; returns `s`
  Status fail(Status s, const std::string& detail)
  {
    r.status = s;
    r.message = std::string(status_message(s)) + (detail.empty() ? "" : " (" + detail + ")");
    r.seconds = elapsed();
    return s;
  }
  /// the last accepted heights in `r` (a failure after the start keeps them)
  void fill_partial()
  {
    r.heights = cur.h;
    r.max_defect = cur.max_defect();
    r.flips += cur.flips;
    cur.flips = 0;
    r.triangulation = cur.tri;
    r.lengths = cur.len;
  }
  Status stop(Status s, const std::string& detail) { fill_partial(); return fail(s, detail); }
  /// `Cap_settings::visitor` after the start (step 0) and after every accepted step
  bool visit(double step)
  {
    if(!settings.visitor) return true;
    Cap_progress p;
    p.iteration = r.iterations; p.max_defect = cur.max_defect(); p.step = step;
    p.flips = r.flips + cur.flips; p.heights = &cur.h;
    return settings.visitor(p);
  }
};

/// the input checks: a non-empty disk with one positive finite length per edge, settings in
/// range, every face a Euclidean triangle, the metric convex (K_i >= -tolerance at the interior
/// vertices) and its boundary strictly convex (beta_v < pi - tolerance); `interior` receives the
/// interior vertices
inline Status cap_check_input(Cap_run& run, std::vector<Intrinsic_triangulation::Index>& interior)
{
  typedef Intrinsic_triangulation::Index Index;
  const Intrinsic_triangulation& itr = run.itr;
  const std::vector<double>& lengths = run.lengths;
  const Cap_settings& settings = run.settings;
  const double pi = internal::pi_of<double>();
  const std::size_t nv = itr.number_of_vertices(), ne = itr.number_of_edges(), nf = itr.number_of_faces();
  if(nf == 0) return run.fail(Status::EMPTY_MESH, "");
  if(lengths.size() != ne)
    return run.fail(Status::INVALID_PARAMETER, std::to_string(lengths.size()) + " lengths for " + std::to_string(ne) + " edges");
  for(std::size_t e = 0; e < ne; ++e)
    if(!(lengths[e] > 0) || !std::isfinite(lengths[e]))
      return run.fail(Status::INVALID_PARAMETER, "the length of edge " + std::to_string(e) + " is not positive and finite");
  if(!(settings.initial_height_factor > 0 && settings.initial_height_factor < 1) ||
     !(settings.accuracy > 0) || !(settings.flip_angle_tolerance >= 0) || !(settings.curvature_tolerance >= 0) ||
     !(settings.gradient_step >= 0) || !(settings.maximum_running_time >= 0) ||
     !std::isfinite(settings.gradient_step))
    return run.fail(Status::INVALID_PARAMETER, "a Cap_settings value is out of range");
  if(!settings.initial_heights.empty() && settings.initial_heights.size() != nv)
    return run.fail(Status::INVALID_PARAMETER, "initial_heights must have one entry per vertex");
  if(itr.euler_characteristic() != 1 || itr.number_of_boundary_loops() != 1)
    return run.fail(Status::WRONG_TOPOLOGY, "a convex cap needs a topological disk");
  std::vector<double> angle_sum(nv, 0.0);
  for(Index f = 0; f < Index(nf); ++f) {
    double l[3];
    for(int k = 0; k < 3; ++k) l[k] = lengths[itr.edge(3 * f + Index(k))];
    internal::Euclidean_triangle_angles t;
    if(!internal::is_valid_euclidean_triangle(l[0], l[1], l[2]) || !internal::euclidean_triangle_angles(l, t))
      return run.fail(Status::TRIANGLE_INEQUALITY_VIOLATED, "face " + std::to_string(f));
    for(int k = 0; k < 3; ++k) angle_sum[itr.origin(3 * f + Index(k))] += t.angle[(k + 1) % 3];
  }
  for(Index v = 0; v < Index(nv); ++v) {
    if(itr.is_boundary_vertex(v)) {
      if(!(angle_sum[v] < pi - settings.curvature_tolerance))
        return run.fail(internal::cap_status_boundary_not_strictly_convex,
                        "boundary not strictly convex: angle sum " + std::to_string(angle_sum[v]) +
                        " >= pi at boundary vertex " + std::to_string(v) + "; a convex cap would need vertical walls");
    } else if(!(2 * pi - angle_sum[v] >= -settings.curvature_tolerance)) {
      return run.fail(internal::cap_status_metric_not_convex,
                      "metric not convex: curvature " + std::to_string(2 * pi - angle_sum[v]) +
                      " < 0 at interior vertex " + std::to_string(v));
    }
  }
  for(Index v = 0; v < Index(nv); ++v)
    if(!itr.is_boundary_vertex(v)) interior.push_back(v);
  return Status::OK;
}

/// tries the starting heights h0 (boundary entries set to 0): accepted, as `run.cur`, when its
/// prisms exist and flips make it convex. Flipping can get stuck at reflex edges whose quads are
/// not convex (as Lawson flips for weighted Delaunay triangulations do: a vertex sits below its
/// neighbours, typically in a sliver made by the flips, and would have to leave the
/// triangulation). Then that vertex is raised just enough that its edges become convex, if its
/// prisms allow (cap_raise_vertex), and the flips go on (at most 20 rounds).
inline bool cap_try_start(Cap_run& run, const std::vector<double>& h0)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Itr& itr = run.itr;
  const Cap_settings& settings = run.settings;
  Cap_result& r = run.r;
  const double pi = internal::pi_of<double>();
  const std::size_t nv = itr.number_of_vertices();
  internal::Cap_state s;
  s.tri = itr; s.len = run.lengths; s.h = h0;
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
  if(ok) { s.flips = 0; run.cur = std::move(s); r.start_raised_vertices = raised; }
  return ok;
}

/// the start: the warm start `Cap_settings::initial_heights` (scaled by 1, 0.95, 0.9, 0.8), then
/// the shape of `Cap_settings::start` and the others (c halved at most 30 times), the first
/// accepted by `cap_try_start()`
inline Status cap_find_start(Cap_run& run)
{
  typedef Intrinsic_triangulation::Index Index;
  const Intrinsic_triangulation& itr = run.itr;
  const std::vector<double>& lengths = run.lengths;
  const Cap_settings& settings = run.settings;
  const std::size_t nv = itr.number_of_vertices();
  run.cur.tri = itr;
  run.cur.len = lengths;
  bool started = false;
  // a warm start just outside the domain (typically the cap of a nearby metric, whose steepest
  // faces lose their prisms in this metric's triangulation) is retried scaled down a little
  for(double scale : {1.0, 0.95, 0.9, 0.8}) {
    if(started || settings.initial_heights.empty()) break;
    std::vector<double> h0 = settings.initial_heights;
    for(double& y : h0) y *= scale;
    started = cap_try_start(run, h0);
  }
  if(!started && settings.start == Cap_start::TORSION_ENVELOPE) {
    const std::function<bool()> expired = [&]() {
      return settings.maximum_running_time > 0 && run.elapsed() > settings.maximum_running_time;
    };
    const std::vector<double> h0 = internal::cap_envelope_start(itr, lengths, &run.r.envelope_raises, &expired);
    if(h0.size() == nv) started = cap_try_start(run, h0);
    if(!started && expired()) return run.fail(Status::TIME_LIMIT_REACHED, "during the start-up");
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
      started = cap_try_start(run, h0);
    }
  }
  if(!started)
    return run.fail(Status::NOT_CONVERGED, "no starting heights h = c g in the domain of generalized convex caps "
                                           "(torsion envelope, torsion and boundary-distance shapes, c halved 30 times)");
  return Status::OK;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_START_H
