// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_NEWTON_H
#define CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_NEWTON_H

/// \file internal/cap/cap_newton.h
/// Part of `convex_cap_embedding.h` (which includes it after `Cap_settings` and `Cap_result`): the
/// iteration of `convex_cap_embedding()` from its start: the vertices held at vertical walls, the
/// Newton direction on the exact Hessian (or the gradient), the line search in the domain of
/// generalized convex caps, and the planar layout of the projected metric.

#ifndef CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H
#error "internal/cap/cap_newton.h is a part of <CGAL/Ricci_flow/convex_cap_embedding.h>: include that header"
#endif

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h> // before layout_planar.h, which uses it without including it
#include <CGAL/Ricci_flow/internal/cap/cap_start.h>
#include <CGAL/Ricci_flow/internal/cap/cap_state.h>
#include <CGAL/Ricci_flow/internal/Sparse_cholesky.h>
#include <CGAL/Ricci_flow/layout_planar.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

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

/// the interior vertices of one step: the free ones (with their unknowns) and those held at a
/// vertical wall
struct Cap_free_set
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<Index> free_unknown;  // per vertex: its unknown, or null
  std::vector<Index> free_vertices; // per unknown: its vertex
  std::vector<Index> held;
  std::vector<Index> wall_face;     // per vertex: a vertical face with one boundary corner at it, or null
  double free_defect = 0;           // max |kappa| over the free vertices
};

/// Vertical walls: an interior vertex whose boundary face (two corners on the boundary) is
/// vertical cannot rise further (its prism ends there). Such a vertex that still pushes upwards
/// (kappa > 0) is held at its bound and the Newton step is taken for the others (projected Newton
/// for the bounds h_v <= bound_v); trial steps are clipped just below the bounds. If only held
/// vertices keep a defect, the maximum of S over the caps is at the vertical: the cap of the
/// metric leans outward there (Status::CAP_OVERHANGS).
inline void cap_free_vertices(const Cap_state& cur, const std::vector<Intrinsic_triangulation::Index>& interior, double held_margin,
                              std::vector<double>& bound, std::vector<Intrinsic_triangulation::Index>& bound_face, Cap_free_set& fs)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t nv = cur.tri.number_of_vertices();
  internal::cap_rim_bounds(cur, bound, bound_face);
  // a face with one boundary corner whose projection is flat (relative 16 A^2 below 1e-9) is
  // vertical too: its interior corners that push upwards are held as well
  std::vector<char> wall(nv, 0);
  fs.wall_face.assign(nv, Itr::null());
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
        if(fs.wall_face[v] == Itr::null()) fs.wall_face[v] = f;
      }
  }
  fs.free_unknown.assign(nv, Itr::null());
  for(Index v : interior) {
    if(((bound[v] < std::numeric_limits<double>::infinity() && cur.h[v] >= (1 - held_margin) * bound[v]) || wall[v]) && cur.kappa[v] > 0) {
      fs.held.push_back(v);
    } else {
      fs.free_unknown[v] = Index(fs.free_vertices.size());
      fs.free_vertices.push_back(v);
      fs.free_defect = (std::max)(fs.free_defect, std::abs(cur.kappa[v]));
    }
  }
}

/// stops with `Status::CAP_OVERHANGS`: every free defect is below the accuracy and the held
/// vertices keep pushing upwards; the held vertices are listed, the worst one named with its face
inline Status cap_overhangs(Cap_run& run, const Cap_free_set& fs, const std::vector<double>& bound,
                            const std::vector<Intrinsic_triangulation::Index>& bound_face, double held_margin)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Cap_state& cur = run.cur;
  const std::vector<Index>& held = fs.held;
  Index worst = held.front();
  for(Index v : held) if(cur.kappa[v] > cur.kappa[worst]) worst = v;
  for(Index v : held) run.r.overhang_vertices.push_back(std::size_t(v));
  const bool rim = bound_face[worst] != Itr::null() && cur.h[worst] >= (1 - held_margin) * bound[worst];
  const Index f = rim ? bound_face[worst] : fs.wall_face[worst];
  std::string corners;
  for(int k = 0; k < 3; ++k) corners += (k ? ", " : "") + std::to_string(cur.tri.origin(3 * f + Index(k)));
  return run.stop(Status::CAP_OVERHANGS,
                  std::to_string(held.size()) + (held.size() == 1 ? " interior vertex" : " interior vertices") +
                  " on vertical faces at the boundary still pushing upwards (kappa > 0), e.g. vertex " +
                  std::to_string(worst) + " (kappa = " + std::to_string(cur.kappa[worst]) + ") on the vertical face (" + corners + ")" +
                  (rim ? ", at a height equal to its distance to the opposite side, whose ends are on the boundary" : "") +
                  "; every other defect is below the accuracy");
}

/// the trial heights h + t p on the free vertices, clipped `clip_margin` below their wall bounds,
/// evaluated (`cap_evaluate()`) into `trial`
inline bool cap_make_trial(const Cap_state& cur, const std::vector<Intrinsic_triangulation::Index>& free_vertices,
                           const Eigen::VectorXd& p, double t, const std::vector<double>& bound, double clip_margin,
                           double flip_tol, Cap_state& trial)
{
  typedef Intrinsic_triangulation::Index Index;
  trial = cur;
  for(std::size_t i = 0; i < free_vertices.size(); ++i) {
    const Index v = free_vertices[i];
    const double step = t * p[Eigen::Index(i)];
    double hv = cur.h[v] + step;
    if(step > 0 && bound[v] < std::numeric_limits<double>::infinity()) {
      const double top = (1 - clip_margin) * bound[v];
      if(hv > top) hv = (std::max)(cur.h[v], top);
    }
    trial.h[v] = hv;
  }
  return internal::cap_evaluate(trial, flip_tol);
}

/// the Newton direction p = (-H)^{-1} kappa on the free vertices; a diagonal shift if -H is not
/// positive definite (1e-10 of its largest diagonal entry, times 100 per try, 12 tries)
inline bool cap_newton_direction(const Cap_state& cur, const Cap_free_set& fs, const Eigen::VectorXd& g, Eigen::VectorXd& p,
                                 Sparse_cholesky& solver, bool& analysed)
{
  const std::size_t m = fs.free_vertices.size();
  Eigen::SparseMatrix<double> A;
  bool solved = false;
  double diag_max = 0;
  for(double shift = 0, tries = 0; tries < 12 && !solved; ++tries) {
    internal::cap_negative_hessian(cur, fs.free_unknown, m, shift, A);
    if(tries == 0)
      for(Eigen::Index i = 0; i < A.outerSize(); ++i) diag_max = (std::max)(diag_max, std::abs(A.coeff(i, i)));
    if(!analysed) { solver.analyze(A); analysed = true; }
    if(solver.factorize(A) && solver.solve(g, p)) solved = p.dot(g) > 0;
    if(!solved) {
      shift = (shift == 0) ? 1e-10 * (diag_max > 0 ? diag_max : 1.0) : 100 * shift;
      analysed = false; // the pattern may change after flips anyway; redo the analysis
    }
  }
  return solved;
}

/// one Newton step with its line search, or one gradient step (`Cap_method::GRADIENT_ASCENT`, its
/// step `grad_t` grown by 1.5 from the accepted one); true if a step t was accepted (`t_acc`), the
/// accepted heights in `trial`; SOLVER_FAILED through `status`
inline bool cap_step(Cap_run& run, const Cap_free_set& fs, const std::vector<double>& bound, double clip_margin,
                     Sparse_cholesky& solver, bool& analysed, double& grad_t, Cap_state& trial, double& t_acc, Status& status)
{
  const Cap_state& cur = run.cur;
  const Cap_settings& settings = run.settings;
  const std::size_t m = fs.free_vertices.size();
  Eigen::VectorXd g(m), p(m);
  for(std::size_t i = 0; i < m; ++i) g[Eigen::Index(i)] = cur.kappa[fs.free_vertices[i]];
  const double S0 = cur.S, tolS = 1e-13 * cur.S_scale;
  bool accepted = false;
  auto make_trial = [&](double t) {
    return cap_make_trial(cur, fs.free_vertices, p, t, bound, clip_margin, settings.flip_angle_tolerance, trial);
  };
  status = Status::OK;
  if(settings.method == Cap_method::NEWTON) {
    if(!cap_newton_direction(cur, fs, g, p, solver, analysed)) {
      status = run.stop(Status::SOLVER_FAILED, "the Hessian could not be factored");
      return false;
    }
    analysed = false; // flips change the pattern of the next Hessian
    const double g0 = p.dot(g);
    double t = 1;
    for(int ls = 0; ls < 60 && !accepted; ++ls) {
      if(!make_trial(t)) { t *= 0.5; continue; }
      double gt = 0;
      for(std::size_t i = 0; i < m; ++i) gt += trial.kappa[fs.free_vertices[i]] * p[Eigen::Index(i)];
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
  return accepted;
}

/// the iteration from the start until max |kappa| <= accuracy (or a stop)
inline Status cap_iterate(Cap_run& run, const std::vector<Intrinsic_triangulation::Index>& interior)
{
  typedef Intrinsic_triangulation::Index Index;
  const Cap_settings& settings = run.settings;
  Cap_result& r = run.r;
  const std::size_t n = interior.size(), ne = run.itr.number_of_edges();
  internal::Sparse_cholesky solver;
  bool analysed = false;
  double mean_length = 0;
  for(double l : run.lengths) mean_length += l;
  mean_length /= double(ne);
  double grad_t = settings.gradient_step > 0 ? settings.gradient_step : mean_length;
  // a vertex within held_margin (relative) of its vertical-wall bound that pushes upwards is
  // held; steps stop clip_margin below the bound (the prism still exists there, decided exactly)
  const double held_margin = 1e-7, clip_margin = 1e-9;
  std::vector<double> bound;
  std::vector<Index> bound_face;
  while(n > 0 && run.cur.max_defect() > settings.accuracy) {
    if(r.iterations >= settings.max_iterations)
      return run.stop(Status::NOT_CONVERGED, std::to_string(r.iterations) + " steps, max |kappa| = " +
                                                 std::to_string(run.cur.max_defect()));
    if(settings.maximum_running_time > 0 && run.elapsed() > settings.maximum_running_time)
      return run.stop(Status::TIME_LIMIT_REACHED, "");
    Cap_free_set fs;
    cap_free_vertices(run.cur, interior, held_margin, bound, bound_face, fs);
    if(fs.free_defect <= settings.accuracy) return cap_overhangs(run, fs, bound, bound_face, held_margin);
    internal::Cap_state trial;
    double t_acc = 0;
    Status status;
    const bool accepted = cap_step(run, fs, bound, clip_margin, solver, analysed, grad_t, trial, t_acc, status);
    if(status != Status::OK) return status;
    if(!accepted)
      return run.stop(Status::LINE_SEARCH_FAILED, "after " + std::to_string(r.iterations) + " steps, max |kappa| = " +
                                                      std::to_string(run.cur.max_defect()));
    run.cur = std::move(trial);
    ++r.iterations;
    if(!run.visit(t_acc)) return run.stop(Status::INTERRUPTED, "");
  }
  return Status::OK;
}

/// the cap: the projected metric lbar laid out in the plane (`layout_planar()`), positions
/// (x, y, h), and the relative length error of the result
inline Status cap_layout(Cap_run& run)
{
  typedef Intrinsic_triangulation::Index Index;
  Cap_result& r = run.r;
  const Cap_state& cur = run.cur;
  const std::size_t nv = run.itr.number_of_vertices(), ne = run.itr.number_of_edges();
  run.fill_partial();
  std::vector<double> lbar(ne);
  for(Index e = 0; e < Index(ne); ++e) lbar[e] = cur.projected_length(e);
  std::vector<std::array<double, 2> > uv;
  const Layout_result lr = layout_planar(cur.tri, lbar, uv);
  if(!lr) return run.fail(lr.status, "planar layout of the projected metric: " + lr.message);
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
  r.seconds = run.elapsed();
  return Status::OK;
}

/// `convex_cap_embedding()` on a triangulation without self-folded faces: the input checks, the
/// start, the iteration, the layout
inline Cap_result convex_cap_embedding_impl(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                            const Cap_settings& settings)
{
  Cap_run run(itr, lengths, settings);
  try {
    std::vector<Intrinsic_triangulation::Index> interior;
    if(cap_check_input(run, interior) != Status::OK) return run.r;
    if(cap_find_start(run) != Status::OK) return run.r;
    if(!run.visit(0)) { run.stop(Status::INTERRUPTED, ""); return run.r; }
    if(cap_iterate(run, interior) != Status::OK) return run.r;
    cap_layout(run);
    return run.r;
  } catch(const std::bad_alloc&) {
    run.fail(Status::OUT_OF_MEMORY, "");
    return run.r;
  }
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_CAP_CAP_NEWTON_H
