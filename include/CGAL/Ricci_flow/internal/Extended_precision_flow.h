// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_EXTENDED_PRECISION_FLOW_H
#define CGAL_RICCI_FLOW_INTERNAL_EXTENDED_PRECISION_FLOW_H

// The Euclidean vertex-scaling flow in an extended-precision number type FT (Quad,
// internal/extended_precision.h), for metrics that double precision cannot hold: the discrete
// Riemann map of a long thin disk puts whole faces within 1e-14 of each other on the unit
// circle, so that some face's triangle inequality has a relative margin near 1e-28 and its
// height in the disk is near 1e-29 (test_riemann_map, section 8). u, the lengths, the angles,
// the curvature, the Hessian and the Newton solve are all in FT; the predicates (triangle
// inequalities, the Delaunay test) are exact on the FT values.
//
// What it does is what Vertex_scaling_flow does for vertex scaling on the surface itself:
// Newton's method on k(u) = target (CURVATURE and SCALE vertices, the cyclic boundary of the
// Riemann map), intrinsic Delaunay flips at every evaluation with Flow_settings::flips (the
// input metric first flipped to its Delaunay triangulation by Euclidean flips, in double; then
// Ptolemy flips in FT with the exact lambda-length test, self-folded triangles as
// Flow_settings::self_folded_triangles says), and for the Riemann map the same warm start as
// compute_ricci_flow(): if Newton fails from the start, fixed-point rounds of convex maps with
// prescribed boundary curvature (first equal, then the cyclic rule measured at the previous
// round's solution), until the rule moves by at most 1e-3, and Newton again.
// The Newton matrix of the cyclic rule (internal/Cyclic_boundary.h) is the sparse
// M0 = H - 1/2 sum_e c_e b_e b_e^T plus the rank-one w w^T, w = C / sqrt(2 sum c_e): M0 is
// factored by a sparse LU in FT and the rank-one term is added by Sherman-Morrison. The line
// search halves the step until the metric is valid and the residual's norm decreases (Armijo,
// 1e-4), for every target.
// Not here (compute_ricci_flow() refuses them with Precision::QUAD): the symmetric double, the
// circle-packing schemes, the gradient flow, the mollification.

#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/Cyclic_boundary.h>
#include <CGAL/Ricci_flow/internal/Warm_start_rounds.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

template <class FT>
class Extended_precision_flow
{
public:
  typedef Intrinsic_triangulation::Index Index;
  typedef Eigen::Matrix<FT, Eigen::Dynamic, 1> Vector;
  typedef Eigen::SparseMatrix<FT> Matrix;

  Extended_precision_flow(const Intrinsic_triangulation& itr, const Flow_settings& settings, const Flow_callbacks& callbacks)
    : itr_(itr), settings_(settings), callbacks_(callbacks)
  {}

  /// runs the flow to `target` from `u` (resized to the vertices, 0 if it was not); `u` is the
  /// last accepted iterate on return
  Flow_result run(const Flow_target& target, std::vector<FT>& u)
  {
    start_ = std::chrono::steady_clock::now();
    Flow_result r;
    const std::size_t nv = itr_.number_of_vertices();
    if(u.size() != nv) u.assign(nv, FT(0));
    W_ = itr_;
    ever_flipped_.assign(W_.number_of_edges(), 0);
    flips_on_ = settings_.edge_flips;
    W_.set_self_folded_triangles(flips_on_ && settings_.self_folded_triangles);
    if(flips_on_) {
      // the input metric's own Delaunay triangulation (Euclidean flips keep the metric)
      std::vector<double> l = W_.lengths();
      const Flip_result fr = internal::flip_to_delaunay_impl(W_, l, 0, Flip_rule::EUCLIDEAN,
                                                             [](Index) { return false; },
                                                             [&](Index e) { note_flip(e, true); });
      if(fr.status != Status::OK) return finish(r, Status::NOT_CONVERGED, " (intrinsic Delaunay flips of the input metric: " + fr.message + ")");
      for(Index e = 0; e < Index(l.size()); ++e) W_.set_length(e, l[e]);
    }
    base_.resize(W_.number_of_edges());
    for(Index e = 0; e < Index(base_.size()); ++e) base_[e] = FT(W_.length(e));
    length_.resize(base_.size());
    angle_.resize(W_.number_of_halfedges());
    cot_.resize(W_.number_of_halfedges());
    k_.resize(nv);
    cyclic_ = target.has_cyclic_boundary();
    if(cyclic_) cyc_.init(W_);
    for(std::size_t v = 0; v < nv; ++v)
      if(target.kind[v] == Flow_target::Kind::SCALE) u[v] = FT(target.value[v]);
    started_ = true;
    if(!cyclic_) return newton(r, target, u, settings_.accuracy, true);
    const std::vector<FT> u0 = u;
    Flow_result first = newton(r, target, u, settings_.accuracy, true);
    if(first.status == Status::OK || !newton_failed(first.status)) return first;
    // warm start (compute_ricci_flow()): rounds of convex maps with prescribed boundary curvature
    Warm_start_rounds w(target);
    std::vector<FT> ue = u0;
    std::size_t warm_iterations = first.iterations;
    Flow_result last;
    auto one_round = [&](double accuracy) -> bool {
      Flow_result rr;
      rr = newton(rr, w.fixed, ue, accuracy, false);
      warm_iterations += rr.iterations;
      ++w.rounds;
      if(rr.status != Status::OK) { last = rr; return false; }
      // the cyclic rule at the round's solution
      std::vector<FT> segment(cyc_.size());
      for(std::size_t j = 0; j < cyc_.size(); ++j) segment[j] = length_[cyc_.edge(j)];
      if(!cyc_.update(segment)) { last.message = "the boundary polygon has no circumscribed circle with its centre inside"; return false; }
      w.prescribe(cyc_);
      return true;
    };
    auto rounds_until = [&](double until, double accuracy) -> bool {
      return w.run_until(until, [&] { return one_round(accuracy); }, last.message);
    };
    auto warm_failure = [&]() {
      first.message += " (the warm start failed too, in round " + std::to_string(w.rounds) + ": " + last.message + ")";
      if(last.status == Status::INTERRUPTED || last.status == Status::TIME_LIMIT_REACHED) { // (as in compute_ricci_flow())
        first.message = std::string(status_message(last.status)) + " (in the warm start of the Riemann map, after: " + first.message + ")";
        first.status = last.status;
      }
      first.warm_start = true;
      first.warm_start_iterations = warm_iterations;
      first.warm_start_rounds = w.rounds;
      first.seconds = seconds();
      return first;
    };
    if(!rounds_until(Tolerances::warm_start_gap, settings_.accuracy)) return warm_failure();
    std::vector<FT> uc = ue;
    Flow_result rc;
    rc = newton(rc, target, uc, settings_.accuracy, true); // (the visitor sees the Riemann map start again)
    if(newton_failed(rc.status)) {
      warm_iterations += rc.iterations;
      if(!rounds_until(Tolerances::warm_start_final_fraction * settings_.accuracy, Tolerances::warm_start_final_fraction * settings_.accuracy))
        return warm_failure();
      uc = ue;
      rc = Flow_result();
      rc = newton(rc, target, uc, settings_.accuracy, false);
    }
    rc.warm_start = true;
    rc.warm_start_iterations = warm_iterations;
    rc.warm_start_rounds = w.rounds;
    rc.seconds = seconds();
    u = uc;
    return rc;
  }

  bool started() const { return started_; }                                  ///< false if it stopped before the flow
  const std::vector<FT>& lengths() const { return length_; }                 ///< per edge, at the last evaluated u
  /// the final triangulation with its lengths rounded to double, the input edges it kept, and
  /// (with Flow_settings::record_flips) its flips
  Flow_geometry geometry() const
  {
    Flow_geometry g;
    g.triangulation = W_;
    g.lengths.resize(length_.size());
    for(std::size_t e = 0; e < length_.size(); ++e) g.lengths[e] = to_double(length_[e]);
    g.input_edge.resize(W_.number_of_edges());
    for(std::size_t e = 0; e < W_.number_of_edges(); ++e) g.input_edge[e] = ever_flipped_[e] ? Intrinsic_triangulation::null() : Index(e);
    if(settings_.record_flips) { g.flip_sequence = flip_log_; g.euclidean_flips = euclidean_flips_; }
    return g;
  }

private:
  enum class Eval { OK, INVALID_FACE, NO_CIRCLE, FLIPS_FAILED };

  static bool newton_failed(Status s)
  {
    return s == Status::LINE_SEARCH_FAILED || s == Status::TRIANGLE_INEQUALITY_VIOLATED || s == Status::SOLVER_FAILED ||
           s == Status::NOT_CONVERGED;
  }

  double seconds() const
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  static FT pi() { return pi_of<FT>(); }

  void note_flip(Index e, bool euclidean)
  {
    ++flips_;
    ever_flipped_[e] = 1;
    if(settings_.record_flips) { flip_log_.push_back(e); if(euclidean) ++euclidean_flips_; }
    const Index h = W_.edge_halfedge(e);
    if(W_.is_self_folded_face(Intrinsic_triangulation::face(h)) || W_.is_self_folded_face(Intrinsic_triangulation::face(W_.twin(h))))
      ++self_folded_flips_;
    if(callbacks_.on_flip) {
      Flip_event ev;
      ev.edge = std::size_t(e);
      ev.from = W_.input_vertex(W_.origin(h));
      ev.to = W_.input_vertex(W_.target(h));
      ev.evaluation = evaluation_;
      ev.euclidean = euclidean;
      callbacks_.on_flip(ev);
    }
  }

  /// Ptolemy flips of W to the Delaunay triangulation of the lengths at u (flip_to_delaunay_impl()
  /// on the binary128 lengths: the exact lambda test); a flipped edge's base length follows from
  /// its Ptolemy length
  bool delaunay_flips(const std::vector<FT>& u)
  {
    using std::exp;
    const Flip_result fr = flip_to_delaunay_impl(W_, length_, 0, Flip_rule::PTOLEMY, [](Index) { return false; }, [&](Index e) {
      const Index h = W_.edge_halfedge(e);
      base_[e] = length_[e] * exp(-FT(0.5) * (u[W_.origin(h)] + u[W_.target(h)]));
      W_.set_length(e, to_double(base_[e]));
      note_flip(e, false);
    });
    if(fr.status != Status::OK) flip_message_ = fr.message;
    return fr.status == Status::OK;
  }

  /// flips (with flips on), lengths, exact validity, angles, curvature and the cyclic rule at u
  Eval evaluate(const std::vector<FT>& u)
  {
    using std::exp;
    ++evaluation_;
    bad_face_ = Intrinsic_triangulation::null();
    for(Index e = 0; e < Index(base_.size()); ++e) {
      const Index h = W_.edge_halfedge(e);
      length_[e] = exp(FT(0.5) * (u[W_.origin(h)] + u[W_.target(h)])) * base_[e];
      if(!in_exact_range(length_[e])) return Eval::INVALID_FACE;
    }
    if(flips_on_ && !delaunay_flips(u)) return Eval::FLIPS_FAILED;
    const std::size_t nf = W_.number_of_faces();
    for(Index f = 0; f < Index(nf); ++f) {
      FT l[3];
      for(int c = 0; c < 3; ++c) l[c] = length_[W_.edge(Intrinsic_triangulation::next(3 * f + Index(c)))];
      Euclidean_triangle_angles_t<FT> t;
      if(!is_valid_euclidean_triangle(l[0], l[1], l[2]) || !euclidean_triangle_angles(l, t)) { bad_face_ = f; return Eval::INVALID_FACE; }
      for(int c = 0; c < 3; ++c) { angle_[3 * f + Index(c)] = t.angle[c]; cot_[3 * f + Index(c)] = t.cot[c]; }
    }
    for(Index v = 0; v < Index(k_.size()); ++v) k_[v] = W_.is_boundary_vertex(v) ? pi() : 2 * pi();
    for(Index c = 0; c < Index(angle_.size()); ++c) k_[W_.origin(c)] -= angle_[c];
    if(cyclic_) {
      std::vector<FT> segment(cyc_.size());
      for(std::size_t j = 0; j < cyc_.size(); ++j) segment[j] = length_[cyc_.edge(j)];
      if(!cyc_.update(segment)) return Eval::NO_CIRCLE;
    }
    return Eval::OK;
  }

  FT goal(const Flow_target& target, Index v) const
  {
    if(target.kind[v] == Flow_target::Kind::CYCLIC) return cyc_.psi(std::size_t(cyc_.position(v)));
    return FT(target.value[v]);
  }

  /// max |k - goal| over the vertices with a curvature target
  FT error(const Flow_target& target) const
  {
    FT e = 0;
    for(Index v = 0; v < Index(k_.size()); ++v)
      if(target.kind[v] != Flow_target::Kind::SCALE) {
        using std::abs;
        const FT d = abs(k_[v] - goal(target, v));
        if(!(d <= e)) e = d;
      }
    return e;
  }

  /// goal - k on the free vertices
  void residual(const Flow_target& target, Vector& b) const
  {
    b.setZero(n_free_);
    for(Index v = 0; v < Index(k_.size()); ++v)
      if(free_[v] >= 0) b[free_[v]] = goal(target, v) - k_[v];
  }

  /// out = u + t d on the free vertices
  void add_step(const std::vector<FT>& u, const Vector& d, const FT& t, std::vector<FT>& out) const
  {
    out = u;
    for(std::size_t v = 0; v < u.size(); ++v)
      if(free_[v] >= 0) out[v] += t * d[free_[v]];
  }

  /// the free vertices: all but SCALE vertices and the gauge (the first curvature vertex without
  /// SCALE vertices; three boundary vertices, evenly spaced along the boundary, for the cyclic rule)
  void choose_free(const Flow_target& target)
  {
    const std::size_t nv = k_.size();
    std::vector<char> pin(nv, 0);
    bool pinned = false;
    for(std::size_t v = 0; v < nv; ++v) pinned = pinned || target.kind[v] == Flow_target::Kind::SCALE;
    if(target.has_cyclic_boundary()) {
      FT total = 0, s = 0;
      for(std::size_t j = 0; j < cyc_.size(); ++j) total += base_[cyc_.edge(j)];
      std::size_t next = 0;
      for(std::size_t j = 0; j < cyc_.size() && next < 3; ++j) {
        if(s >= total * FT(double(next)) / 3) { pin[cyc_.vertex(j)] = 1; ++next; }
        s += base_[cyc_.edge(j)];
      }
      pinned = true;
    }
    free_.assign(nv, -1);
    n_free_ = 0;
    for(std::size_t v = 0; v < nv; ++v) {
      if(target.kind[v] == Flow_target::Kind::SCALE || pin[v]) continue;
      if(!pinned) { pinned = true; continue; }
      free_[v] = n_free_++;
    }
  }

  /// the Newton step d of (H - D psi) d = b on the free vertices (H d = b in a warm-start round);
  /// false if the solve failed
  bool newton_step(const Vector& b, Vector& d, Flow_result& r)
  {
    std::vector<Eigen::Triplet<FT> > trip;
    trip.reserve(4 * angle_.size());
    auto add = [&](Index a, Index c, const FT& w) { // w (1_a - 1_c)(1_a - 1_c)^T, or (1_a + 1_c) with w < 0 below
      const int i = free_[a], j = free_[c];
      if(i >= 0) trip.emplace_back(i, i, w);
      if(j >= 0) trip.emplace_back(j, j, w);
      if(i >= 0 && j >= 0) { trip.emplace_back(i, j, -w); trip.emplace_back(j, i, -w); }
    };
    for(Index h = 0; h < Index(angle_.size()); ++h) // the cotangent Laplacian, dk/du
      add(W_.origin(h), W_.target(h), FT(0.5) * cot_[Intrinsic_triangulation::prev(h)]);
    Vector w = Vector::Zero(n_free_);
    if(rule_) {
      // - 1/2 sum_e c_e b_e b_e^T, b_e = 1_a + 1_b over the boundary edges ab
      for(std::size_t j = 0; j < cyc_.size(); ++j) {
        const Index a = cyc_.vertex(j), c = cyc_.vertex((j + 1) % cyc_.size());
        const FT cw = -FT(0.5) * cyc_.c(j);
        const int i = free_[a], k = free_[c];
        if(i >= 0) trip.emplace_back(i, i, cw);
        if(k >= 0) trip.emplace_back(k, k, cw);
        if(i >= 0 && k >= 0) { trip.emplace_back(i, k, cw); trip.emplace_back(k, i, cw); }
      }
      using std::sqrt;
      const FT s = sqrt(FT(2) * cyc_.sum_c());
      for(std::size_t j = 0; j < cyc_.size(); ++j) {
        const int i = free_[cyc_.vertex(j)];
        if(i >= 0) w[i] = cyc_.C(j) / s;
      }
    }
    Matrix M(n_free_, n_free_);
    M.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Matrix> lu;
    lu.compute(M);
    ++r.factorizations;
    if(lu.info() != Eigen::Success) return false;
    d = lu.solve(b);
    ++r.linear_solves;
    if(rule_) {
      const Vector z = lu.solve(w);
      ++r.linear_solves;
      const FT den = FT(1) + w.dot(z);
      if(!(den != 0)) return false;
      d -= z * (w.dot(d) / den);
    }
    for(int i = 0; i < n_free_; ++i) {
      using std::isfinite;
      if(!isfinite(d[i])) return false;
    }
    return true;
  }

  Flow_state state(std::size_t it, double step, double err, const std::vector<FT>& u)
  {
    u_d_.resize(u.size()); l_d_.resize(length_.size()); k_d_.resize(k_.size());
    for(std::size_t i = 0; i < u.size(); ++i) u_d_[i] = to_double(u[i]);
    for(std::size_t i = 0; i < length_.size(); ++i) l_d_[i] = to_double(length_[i]);
    for(std::size_t i = 0; i < k_.size(); ++i) k_d_[i] = to_double(k_[i]);
    Flow_state s;
    s.iteration = it; s.step = step; s.max_curvature_error = err;
    s.triangulation = &W_;
    s.u = &u_d_; s.lengths = &l_d_; s.curvature = &k_d_;
    return s;
  }

  Flow_result finish(Flow_result& r, Status s, const std::string& detail)
  {
    r.status = s;
    r.message = std::string(status_message(s)) + detail;
    r.flips = flips_;
    r.self_folded_flips = self_folded_flips_;
    r.seconds = seconds();
    return r;
  }

  /// Newton's method to `target` from u; the visitor hears of the start if `announce` (not in the
  /// warm start's rounds), and of every step
  Flow_result newton(Flow_result& r, const Flow_target& target, std::vector<FT>& u, double accuracy, bool announce)
  {
    const Eval e0 = evaluate(u);
    ++r.evaluations;
    if(e0 == Eval::FLIPS_FAILED) return finish(r, Status::NOT_CONVERGED, " (intrinsic Delaunay flips at the initial metric: " + flip_message_ + ")");
    if(e0 == Eval::INVALID_FACE) return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED, " (at the initial metric)" + face_detail());
    if(e0 == Eval::NO_CIRCLE)
      return finish(r, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, " (the concyclic boundary rule is not defined at the initial metric)");
    rule_ = target.has_cyclic_boundary();
    choose_free(target);
    FT err = error(target);
    if(target.has_cyclic_boundary()) r.circle_radius = to_double(cyc_.radius());
    if(announce && callbacks_.on_start) callbacks_.on_start(state(0, 0.0, to_double(err), u));
    const std::size_t cap = settings_.iteration_cap();
    Vector b, d, bt;
    std::vector<FT> trial(u.size());
    int blocked = 0; // consecutive steps cut below 1e-3
    for(std::size_t it = 1; ; ++it) {
      r.max_curvature_error = to_double(err);
      if(err <= FT(accuracy)) return finish(r, Status::OK, "");
      if(it > cap) return finish(r, Status::NOT_CONVERGED, " (the iteration limit was reached before the requested accuracy)");
      if(seconds() > settings_.time_limit()) return finish(r, Status::TIME_LIMIT_REACHED, "");
      residual(target, b);
      if(!newton_step(b, d, r)) return finish(r, Status::SOLVER_FAILED, " (the sparse LU of the Newton matrix, in extended precision)");
      // the merit is the residual |goal - k|^2 of the free vertices, halving the step (Armijo,
      // 1e-4). (Vertex_scaling_flow uses it for the cyclic rule, which is not convex away from
      // its solution; for the convex rounds it drives the energy's directional derivative, but
      // in binary128 on the thin strips the residual took fewer steps: 45 against 81 on the
      // sliver strip with interior flips.)
      FT t = 1;
      bool accepted = false, hit_invalid = false;
      const FT m0 = b.squaredNorm();
      for(int ls = 0; ls < Tolerances::merit_line_search_max_halvings && !accepted && seconds() <= settings_.time_limit(); ++ls) {
        if(ls > 0) t /= 2;
        add_step(u, d, t, trial);
        ++r.evaluations;
        if(evaluate(trial) != Eval::OK) { hit_invalid = true; continue; }
        residual(target, bt);
        accepted = bt.squaredNorm() <= (FT(1) - FT(Tolerances::line_search_armijo) * t) * m0;
      }
      if(!accepted) {
        evaluate(u); // back to the last iterate
        if(seconds() > settings_.time_limit()) return finish(r, Status::TIME_LIMIT_REACHED, "");
        return finish(r, hit_invalid ? Status::TRIANGLE_INEQUALITY_VIOLATED : Status::LINE_SEARCH_FAILED,
                      hit_invalid ? " (the Newton step leaves the valid metrics)" + face_detail()
                                  : " (no step of the extended-precision Newton method was accepted)");
      }
      // as in double: steps that stay short do not lead to the solution (faces about to
      // degenerate; for the Riemann map from far away, also without them: its warm start answers)
      blocked = ((hit_invalid || rule_) && t < FT(Tolerances::blocked_step)) ? blocked + 1 : 0;
      if(blocked == Tolerances::blocked_steps) {
        u = trial;
        r.iterations = it;
        r.max_curvature_error = to_double(error(target));
        return finish(r, hit_invalid ? Status::TRIANGLE_INEQUALITY_VIOLATED : Status::LINE_SEARCH_FAILED,
                      " (5 consecutive Newton steps were cut below 1e-3" + std::string(hit_invalid ? " by faces about to degenerate)" : ")"));
      }
      u = trial;
      err = error(target);
      r.iterations = it;
      if(target.has_cyclic_boundary()) r.circle_radius = to_double(cyc_.radius());
      if(callbacks_.on_iteration && !callbacks_.on_iteration(state(it, to_double(t), to_double(err), u)))
        return finish(r, Status::INTERRUPTED, "");
    }
  }

  std::string face_detail() const
  {
    if(bad_face_ == Intrinsic_triangulation::null()) return "";
    if(!W_.has_flips()) return " [input face " + std::to_string(W_.input_face(bad_face_)) + "]";
    return " [intrinsic face " + std::to_string(bad_face_) + " after " + std::to_string(flips_) + " flips]";
  }

  const Intrinsic_triangulation& itr_;
  const Flow_settings& settings_;
  const Flow_callbacks& callbacks_;
  Intrinsic_triangulation W_;
  std::vector<FT> base_, length_, angle_, cot_, k_;
  Cyclic_boundary_t<FT> cyc_;
  std::vector<int> free_;
  int n_free_ = 0;
  bool flips_on_ = false, cyclic_ = false, started_ = false;
  bool rule_ = false; // the target of the running Newton method has the cyclic rule (not a warm-start round)
  std::size_t flips_ = 0, self_folded_flips_ = 0, evaluation_ = 0, euclidean_flips_ = 0;
  std::vector<char> ever_flipped_;  // per edge
  std::vector<Index> flip_log_;     // with record_flips
  Index bad_face_ = Intrinsic_triangulation::null();
  std::string flip_message_;
  std::vector<double> u_d_, l_d_, k_d_; // the visitor's double copies
  std::chrono::steady_clock::time_point start_;
};

/// u and the final lengths of an extended-precision flow, unrounded
template <class FT>
struct Extended_flow_output
{
  std::vector<FT> u;       ///< per vertex
  std::vector<FT> lengths; ///< per edge of the final triangulation
};

/// compute_ricci_flow() in double, without a visitor (defined with it)
inline Flow_result double_flow(const Intrinsic_triangulation& itr, const Flow_target& target, std::vector<double>& u,
                               const Flow_settings& settings);

/// compute_ricci_flow() with `settings.precision` = `Precision::QUAD` (the settings accepted by
/// check_flow_settings()): u and the lengths are returned rounded to double, and in
/// binary128 in `extended` (if given)
inline Flow_result compute_ricci_flow_extended(const Intrinsic_triangulation& itr, const Flow_target& target,
                                               std::vector<double>& u, const Flow_settings& settings,
                                               const Flow_callbacks& callbacks, std::vector<double>* final_lengths,
                                               Flow_geometry* geometry, Extended_flow_output<Quad>* extended)
{
  // first in double (no visitor): where it converges, binary128 starts from its solution and
  // needs a few quadratic steps. This matters for the Riemann map, whose Newton iteration the
  // double flow keeps in its basin by loose early inner solves (Vertex_scaling_flow::newton());
  // the exact LU steps of binary128 from far away drift along the near-kernel of the disk's
  // automorphisms on large face meshes (bff_face: no convergence in 300 s). Where double fails
  // (a map it cannot hold), binary128 starts from u.
  std::vector<double> ud = u;
  Flow_settings ds = settings;
  ds.precision = Precision::DOUBLE;
  ds.record_flips = false;
  const Flow_result rd = double_flow(itr, target, ud, ds);
  Flow_settings qs = settings; // what the double run left of the time limit
  qs.maximum_running_time = (std::max)(settings.time_limit() - rd.seconds, Tolerances::binary128_time_floor);
  Extended_precision_flow<Quad> flow(itr, qs, callbacks);
  std::vector<Quad> uq;
  const std::vector<double>& start = rd.status == Status::OK ? ud : u;
  if(start.size() == itr.number_of_vertices()) uq.assign(start.begin(), start.end());
  Flow_result r = flow.run(target, uq);
  if(rd.status == Status::OK) r.double_iterations = rd.iterations + rd.warm_start_iterations;
  r.seconds += rd.seconds;
  if(!flow.started()) return r;
  u.resize(uq.size());
  for(std::size_t v = 0; v < uq.size(); ++v) u[v] = to_double(uq[v]);
  if(extended) { extended->u = uq; extended->lengths = flow.lengths(); }
  if(geometry || final_lengths) {
    Flow_geometry g = flow.geometry();
    if(final_lengths) *final_lengths = g.lengths;
    if(geometry) *geometry = std::move(g);
  }
  if(callbacks.on_finish) callbacks.on_finish(r);
  return r;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_EXTENDED_PRECISION_FLOW_H
