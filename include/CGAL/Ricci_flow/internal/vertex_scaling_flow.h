// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_FLOW_H
#define CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_FLOW_H

// Newton's method and the linearly implicit gradient flow for Euclidean vertex scaling, with
// intrinsic Delaunay (Ptolemy) flips at every evaluation of k(u).
// Instantiated once: it depends on neither the input mesh type nor the visitor type.
//
// The flow works on its own copy W of the input triangulation, with the same vertices. W's stored
// lengths are the Penner coordinates at u = 0: Ptolemy flips commute with vertex scaling, so a
// flipped edge's base length is its Ptolemy length at u times exp(-(u_k + u_l)/2). Boundary edges
// are never flipped (the flips of a surface with boundary are those of its interior), unless
// Flow_settings::symmetric_double is set: then a surface with boundary is replaced by its
// symmetric double (internal/Symmetric_double.h) the first time the Delaunay test of the double
// asks for a flip across the boundary (a boundary edge ij of face (i, j, k) with
// l_ik^2 + l_jk^2 < l_ij^2). The unknowns stay the input's vertices ("classes"): W's vertex v
// carries u[cls(v)], the class curvature is half the sum of its copies' curvatures (a boundary
// vertex has one copy, whose angle sum is twice the surface's), and the Hessian is half the
// double's, gathered into the class rows (0.5 P^T H P). The result is cut back to the surface.
//
// The discrete Riemann map (a cyclic boundary, internal/Cyclic_boundary.h) needs the Euclidean
// length of each boundary segment between consecutive boundary vertices i, j. On the double the
// segment is the mirror edge ij, or it is crossed by exactly one self-symmetric edge kk', whose
// faces (k, k', i) and (k', k, j) form a kite symmetric about the mirror (Symmetric_double.h):
// kk' crosses the mirror at its midpoint, at a right angle, so the segment's length is
//   s = p_i + p_j,   p_x = distance of x to kk' = 2 area(k, k', x) / l_kk' = sqrt(l_xk^2 - l_kk'^2 / 4)
// (k may be a mirror vertex itself, k = k': kk' is then a loop around the segment's midpoint,
// which happens when the surface has boundary faces without an interior vertex). Its gradient in
// u follows from the chain rule through the lengths of the kite (vertex scaling: d l_e = l_e / 2
// (du_a + du_b) for e = ab), e.g. for u_k = u_k', l_xk^2 ~ e^(u_x + u_k), l_kk'^2 ~ e^(2 u_k):
//   dp_x/du_x = l_xk^2 / (2 p_x),   dp_x/du_k = p_x - l_xk^2 / (2 p_x).
// A boundary edge of the input keeps its edge index through all flips (the self-symmetric edges
// of the double are its boundary edges, and a self-symmetric edge only flips between the mirror
// edge of a segment and the edge crossing the same segment), so segment j is found from the
// index of its input boundary edge. With a kite the Newton matrix is not symmetric: GMRES with
// the same preconditioner as MINRES solves it. Where the symmetric flips leave stuck edges, the
// flow evaluates the Delaunay metric (delaunay_metric_at_stuck_edges()) and the gradients of the
// kite lengths are carried through the Euclidean flips that put it on the symmetric triangulation.
//
// With a circle-packing scheme (Flow_settings::scheme, Conformal_scheme.h) the metric takes the
// scheme's lengths and power-centre Hessian weights (internal/Circle_packing.h), built from W's
// lengths after the mollification; flips and cyclic boundaries are refused before (by
// compute_ricci_flow()), so W stays the input triangulation.

#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/Circle_packing.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/Cyclic_boundary.h>
#include <CGAL/Ricci_flow/internal/Symmetric_double.h>
#include <CGAL/Ricci_flow/internal/Vertex_scaling_metric.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <utility>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

class Vertex_scaling_flow
{
public:
  typedef Intrinsic_triangulation::Index Index;
  typedef Eigen::VectorXd Vector;
  typedef std::vector<std::pair<Index, double> > Sparse_gradient; ///< (input vertex, coefficient)

  Vertex_scaling_flow(const Intrinsic_triangulation& itr, const Flow_target& target,
                      const Flow_settings& settings, const Flow_callbacks& callbacks)
    : itr_(itr), target_(target), settings_(settings), callbacks_(callbacks), W_(itr),
      metric_(new Vertex_scaling_metric(W_)), solver_(settings.sparse_solver ? *settings.sparse_solver : own_solver_)
  {}

  Flow_result run(std::vector<double>& u)
  {
    start_ = std::chrono::steady_clock::now();
    Flow_result r;
    r_ = &r;
    const std::size_t nv = itr_.number_of_vertices();
    if(u.size() != nv) u.assign(nv, 0.0);
    bool has_scale = false;
    for(std::size_t v = 0; v < nv; ++v)
      if(target_.kind[v] == Flow_target::Kind::SCALE) { u[v] = target_.value[v]; has_scale = true; }
    cyclic_ = target_.has_cyclic_boundary();
    if(cyclic_) cyc_.init(W_);
    ever_flipped_.assign(W_.number_of_edges(), 0);
    flips_on_ = settings_.edge_flips;
    may_double_ = false;
    if(flips_on_ && settings_.symmetric_double)
      for(Index v = 0; v < Index(nv) && !may_double_; ++v) may_double_ = W_.is_boundary_vertex(v);
    // self-folded triangles where the flow stays on W's own surface (the double is a new
    // triangulation, which refuses them)
    W_.set_self_folded_triangles(flips_on_ && settings_.self_folded_triangles && !may_double_);
    if(settings_.mollification > 0) mollify(r);
    if(settings_.conformal_scheme != Conformal_scheme::VERTEX_SCALING) {
      // the conformal structure of the packing, from the (mollified) input lengths
      if(!make_circle_packing(W_, settings_.conformal_scheme, settings_.thurston_radius_factor, packing_))
        return refuse(r, Status::TRIANGLE_INEQUALITY_VIOLATED, " (a circle radius of the scheme is not positive: a degenerate face)");
      r.clamped_edges = packing_.clamped_edges;
      r.initial_length_deviation = initial_length_deviation(W_, packing_);
      if(is_thurston_type(settings_.conformal_scheme)) {
        std::string msg;
        if(check_thurston_feasibility(W_, target_, packing_, msg) != Status::OK) return refuse(r, Status::TARGET_NOT_FEASIBLE, msg);
      }
      metric_->set_packing(&packing_);
      packing_on_ = true;
      dynamic_flips_ = settings_.dynamic_flips && !is_thurston_type(settings_.conformal_scheme);
    }
    started_ = true;
    if(flips_on_) delaunay_input();
    const Eval e0 = evaluate_metric(u);
    if(e0 == Eval::FLIPS_FAILED) return finish(r, Status::NOT_CONVERGED, " (intrinsic Delaunay flips at the initial metric: " + flip_message_ + ")", u);
    if(e0 == Eval::INVALID_FACE) return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED, " (at the initial metric)", u);
    if(e0 == Eval::NO_CIRCLE)
      return finish(r, Status::TARGET_CURVATURE_OUT_OF_BOUNDS,
                    " (the concyclic boundary rule is not defined at the initial metric: the circle through the boundary"
                    " would not contain its centre)", u);
    r.evaluations = 1;
    // free vertices: all but SCALE vertices and the gauge. The gauge: without SCALE vertices the
    // Hessian has the constants as kernel (Newton pins the first curvature vertex); the Riemann
    // map is unique up to scale and the automorphisms of the disk, a 3-dimensional family whose
    // tangent space is spanned by 1, x, y (positions): pinning 3 boundary vertices fixes it.
    std::vector<char> pin(nv, 0);
    if(cyclic_) choose_pins(pin);
    free_index_.assign(nv, -1);
    n_free_ = 0;
    bool pinned = cyclic_ || has_scale || settings_.flow_method == Flow_method::GRADIENT_FLOW;
    for(std::size_t v = 0; v < nv; ++v) {
      if(target_.kind[v] == Flow_target::Kind::SCALE || pin[v]) continue;
      if(!pinned) { pinned = true; continue; } // gauge: the first vertex keeps its u
      free_index_[v] = n_free_++;
    }
    double err = error();
    r.max_curvature_error = err;
    if(cyclic_) r.circle_radius = cyc_.radius();
    notify_start(0, 0.0, err, u);
    if(n_free_ == 0) return finish(r, err <= settings_.accuracy ? Status::OK : Status::NOT_CONVERGED, "", u);
    build_pattern();
    if(!solver_.analyze(A_, false)) return finish(r, Status::SOLVER_FAILED, " (symbolic analysis)", u);
    return settings_.flow_method == Flow_method::NEWTON ? newton(r, u, err) : gradient_flow(r, u, err);
  }

  /// false if `run()` refused the target before the flow started (nothing to write)
  bool started() const { return started_; }

private:
  /// a refusal before the flow starts: no geometry, no visitor call
  Flow_result refuse(Flow_result& r, Status s, const std::string& message)
  {
    r.status = s;
    r.message = message.compare(0, std::string(status_message(s)).size(), status_message(s)) == 0 ? message : std::string(status_message(s)) + message;
    r.seconds = seconds();
    return r;
  }

  // ---- targets and residuals ----

  /// the curvature vertex v must reach (the cyclic rule follows the current lengths)
  double goal(std::size_t v) const
  {
    return target_.kind[v] == Flow_target::Kind::CYCLIC ? cyc_.psi(std::size_t(cyc_.position(Index(v)))) : target_.value[v];
  }
  double error() const
  {
    double e = 0;
    const std::vector<double>& k = curvature();
    for(std::size_t v = 0; v < k.size(); ++v)
      if(target_.kind[v] != Flow_target::Kind::SCALE) {
        const double d = std::abs(k[v] - goal(v));
        if(!(d <= e)) e = d; // NaN propagates
      }
    return e;
  }
  double seconds() const
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  enum class Eval { OK, INVALID_FACE, NO_CIRCLE, FLIPS_FAILED };

  /// the curvature per input vertex: W's, or per class on the double
  const std::vector<double>& curvature() const { return doubled_ ? kc_ : metric_->curvature(); }
  /// u per vertex of W: `u` itself, or u of the class on the double
  const std::vector<double>& vertex_u(const std::vector<double>& u)
  {
    if(!doubled_) return u;
    uW_.resize(W_.number_of_vertices());
    for(std::size_t v = 0; v < uW_.size(); ++v) uW_[v] = u[cls_[v]];
    return uW_;
  }

  /// flips to the Delaunay triangulation of the metric at u (with flips), then lengths, angles,
  /// curvature (and the circle of a cyclic boundary) at u
  Eval evaluate_metric(const std::vector<double>& u)
  {
    ++evaluation_;
    restore_symmetric_connectivity();
    metric_->compute_lengths(vertex_u(u));
    if(flips_on_) {
      const std::size_t before = flips_;
      auto ptolemy = [&]() {
        const std::vector<double>& uw = vertex_u(u);
        std::vector<double>& l = metric_->mutable_lengths();
        return flip(l, Flip_rule::PTOLEMY, [&](Index e) {
          const Index h = W_.edge_halfedge(e);
          W_.set_length(e, l[e] * std::exp(-0.5 * (uw[W_.origin(h)] + uw[W_.target(h)])));
        });
      };
      Flip_result fr = ptolemy();
      if(fr.status == Status::OK && may_double_ && !doubled_ && needs_flip_across_boundary(metric_->lengths())) {
        if(!make_double()) return Eval::FLIPS_FAILED;
        metric_->compute_lengths(vertex_u(u));
        fr = ptolemy();
      }
      if(flips_ != before) { metric_->update_connectivity(); pattern_dirty_ = true; }
      if(fr.status != Status::OK) { flip_message_ = fr.message; return Eval::FLIPS_FAILED; }
      if(doubled_ && cyclic_ && !stuck_edges_.empty()) delaunay_metric_at_stuck_edges();
    }
    if(cyclic_ && !boundary_segments(stuck_flips_.empty() ? metric_->lengths() : symmetric_lengths_)) return Eval::INVALID_FACE;
    if(!stuck_flips_.empty()) {
      // the angles, curvature and Hessian on the Delaunay triangulation (exact derivative)
      for(Index e : stuck_flips_) W_.flip_edge(e);
      metric_->mutable_lengths() = delaunay_lengths_;
      metric_->update_connectivity();
      pattern_dirty_ = true;
    }
    if(dynamic_flips_) {
      // experimental (inversive distance, virtual radius): Euclidean flips to the Delaunay
      // triangulation of the current metric; the new edge takes eta from its current length
      const std::size_t before = flips_;
      std::vector<double>& l = metric_->mutable_lengths();
      const std::vector<double>& rad = metric_->radii();
      const Flip_result fr = flip(l, Flip_rule::EUCLIDEAN, [&](Index e) {
        const Index h = W_.edge_halfedge(e);
        const double ra = rad[W_.origin(h)], rb = rad[W_.target(h)];
        packing_.eta[e] = (l[e] * l[e] - packing_.epsilon * (ra * ra + rb * rb)) / (2 * ra * rb);
      });
      if(flips_ != before) { metric_->update_connectivity(); pattern_dirty_ = true; }
      if(fr.status != Status::OK) return Eval::INVALID_FACE; // a face is already invalid: no Euclidean flip
    }
    if(!metric_->evaluate_angles()) return Eval::INVALID_FACE;
    if(doubled_) class_curvature();
    if(cyclic_ && !cyc_.update(segment_length_)) return Eval::NO_CIRCLE;
    return Eval::OK;
  }
  bool evaluate(const std::vector<double>& u) { last_eval_ = evaluate_metric(u); return last_eval_ == Eval::OK; }

  /// A symmetric double whose flips left stuck edges (Symmetric_double.h: a Delaunay cell that the
  /// mirror crosses through two of its sides, e.g. an isosceles trapezoid (x, p, p', x'), has no
  /// symmetric triangulation) is not at its Delaunay metric there: the Ptolemy lengths of a
  /// non-Delaunay triangulation describe another PL metric, and which one depends on the path of
  /// the flips (k(u) would jump). The Delaunay metric at u is unique: plain Ptolemy flips of W
  /// reach it (`stuck_flips_`, lengths `delaunay_lengths_`), on which the angles, the curvature
  /// and the Hessian are then computed (the Delaunay cotangent Laplacian is the derivative of
  /// k). Euclidean flips, which keep the metric, undo them in reverse order to give the lengths of
  /// the same metric on the symmetric connectivity (`symmetric_lengths_`, made bitwise
  /// symmetric), from which the boundary segments are measured and the surface is cut. Each undo
  /// is one Euclidean and two combinatorial flips: four flips of an edge leave the triangulation
  /// as it was. W's base lengths are those of the symmetric connectivity, which W gets back at
  /// the next evaluation. If an undo is not a valid flip, the flow keeps the symmetric lengths.
  /// Only for a cyclic boundary (the Riemann map), whose Newton iteration stalls at the jumps; a
  /// free boundary keeps the vertex-scaling metric of its symmetric triangulation (Delaunay except
  /// at the stuck edges). The flip record of a cyclic run ends with these plain flips and their
  /// undo (`Flow_geometry::double_euclidean_suffix`, `double_delaunay_lengths`), which
  /// `compute_common_subdivision_of_double()` follows.
  void delaunay_metric_at_stuck_edges()
  {
    std::vector<double> l = metric_->lengths();
    std::vector<Index> done;
    // (the symmetric flips left W Delaunay, near-ties aside, except at the stuck edges: the plain
    // flips start from them)
    const Flip_result fr = flip_to_delaunay_impl(W_, l, 0, Flip_rule::PTOLEMY, [&](Index e) { return near_tie(l, e); },
                                                 [&](Index e) { done.push_back(e); }, &stuck_edges_);
    if(done.empty()) return;
    std::vector<double> d = l;
    bool ok = fr.status == Status::OK;
    std::size_t undone = 0;
    // forward-mode derivative of the undone lengths in u (the cyclic boundary measures its
    // segments on them): an edge not yet undone has its vertex-scaling gradient on the Delaunay
    // connectivity, and an undo flip's length is a function of its quad's five lengths
    undone_.assign(W_.number_of_edges(), 0);
    undone_gradient_.resize(W_.number_of_edges());
    Sparse_gradient gq[5];
    for(auto it = done.rbegin(); ok && it != done.rend(); ++it, ++undone) {
      typedef Intrinsic_triangulation Itr;
      const Index e = *it;
      const Index h = W_.edge_halfedge(e), t = W_.twin(h);
      const Index qe[5] = { W_.edge(Itr::prev(h)), W_.edge(Itr::next(h)), W_.edge(Itr::next(t)), W_.edge(Itr::prev(t)), e };
      double q[5], dq[5];
      for(int k = 0; k < 5; ++k) {
        q[k] = l[qe[k]];
        if(undone_[qe[k]]) gq[k] = undone_gradient_[qe[k]];
        else penner_gradient(l, qe[k], gq[k]);
      }
      euclidean_flip_partials(q, dq);
      if(!flip_edge(W_, l, e, Flip_rule::EUCLIDEAN)) { ok = false; break; }
      W_.flip_edge(e); W_.flip_edge(e); // with the Euclidean flip: the undo of the plain flip of e
      Sparse_gradient& g = undone_gradient_[e];
      g.clear();
      for(int k = 0; k < 5; ++k) add_gradient(g, dq[k], gq[k]);
      undone_[e] = 1;
    }
    if(!ok) {
      for(std::size_t k = undone; k < done.size(); ++k) undo_flip(W_, done[done.size() - 1 - k]);
      return;
    }
    symmetric_lengths_.resize(l.size());
    for(Index e = 0; e < Index(l.size()); ++e) symmetric_lengths_[e] = 0.5 * (l[e] + l[sd_.sigma_edge[e]]);
    stuck_flips_.swap(done);
    delaunay_lengths_.swap(d);
  }

  /// the partial derivatives of `euclidean_flip_length(q)` in its five arguments, by a complex step
  /// (exact to rounding) on the same layout of the quad written without its branches (Kahan's
  /// ordering and the validity tests of `euclidean_flip_length()` are not analytic)
  static void euclidean_flip_partials(const double q[5], double out[5])
  {
    typedef std::complex<double> C;
    const double step = Tolerances::complex_step;
    for(int k = 0; k < 5; ++k) {
      C c[5];
      for(int i = 0; i < 5; ++i) c[i] = C(q[i], i == k ? step * q[i] : 0.0);
      const C l_ik = c[0], l_jk = c[1], l_il = c[2], l_jl = c[3], l_ij = c[4];
      const C xk = (l_ij * l_ij + l_ik * l_ik - l_jk * l_jk) / (2.0 * l_ij), yk = std::sqrt(l_ik * l_ik - xk * xk);
      const C xl = (l_ij * l_ij + l_il * l_il - l_jl * l_jl) / (2.0 * l_ij), yl = std::sqrt(l_il * l_il - xl * xl);
      const C d = std::sqrt((xk - xl) * (xk - xl) + (yk + yl) * (yk + yl));
      out[k] = d.imag() / (step * q[k]);
    }
  }

  /// W back on its symmetric connectivity, with its lengths (after `delaunay_metric_at_stuck_edges()`)
  void restore_symmetric_connectivity()
  {
    if(stuck_flips_.empty()) return;
    for(auto it = stuck_flips_.rbegin(); it != stuck_flips_.rend(); ++it) undo_flip(W_, *it);
    stuck_flips_.clear();
    metric_->mutable_lengths() = symmetric_lengths_;
    metric_->update_connectivity();
    pattern_dirty_ = true;
  }

  /// near-ties are left alone: a quad within 1e-12 of cocircular (in the lambda-length Delaunay
  /// sum, which lies in [-4, 4]) contributes a cotangent weight of the same order either way, and
  /// the rounded lengths of a flipped near-tie can make it non-Delaunay again (a flip cycle)
  bool near_tie(const std::vector<double>& l, Index e) const
  {
    if(W_.is_boundary_edge(e)) return false;
    double q[5];
    quad_lengths(W_, l, e, q);
    const double d = (q[0] * q[0] + q[1] * q[1] - q[4] * q[4]) / (q[0] * q[1]) +
                     (q[2] * q[2] + q[3] * q[3] - q[4] * q[4]) / (q[2] * q[3]);
    return d > -Tolerances::delaunay_near_tie;
  }

  /// counts, records and reports the flip of W's edge e (done)
  void note_flip(Index e, bool euclidean)
  {
    ever_flipped_[e] = 1;
    ++flips_;
    if(W_.self_folded_triangles()) {
      const Index h = W_.edge_halfedge(e);
      if(W_.origin(h) == W_.target(h) && (W_.is_self_folded_face(Intrinsic_triangulation::face(h)) ||
                                          W_.is_self_folded_face(Intrinsic_triangulation::face(W_.twin(h)))))
        ++self_folded_flips_;
    }
    if(settings_.record_flips) (doubled_ ? double_log_ : flip_log_).push_back(e);
    if(may_double_ && !doubled_) disk_flips_.push_back(e);
    report_flip(W_, e, euclidean);
  }
  /// the visitor's event for the flip of edge e of T (done)
  void report_flip(const Intrinsic_triangulation& T, Index e, bool euclidean) const
  {
    if(!callbacks_.on_flip) return;
    const Index h = T.edge_halfedge(e);
    Flip_event ev;
    ev.edge = e; ev.from = T.input_vertex(T.origin(h)); ev.to = T.input_vertex(T.target(h));
    ev.evaluation = evaluation_;
    ev.euclidean = euclidean;
    callbacks_.on_flip(ev);
  }

  /// flips W to the Delaunay triangulation of `l` (per edge of W, updated) with `rule`;
  /// `set_base(e)` after each flip updates W's base length of e
  template <class Set_base>
  Flip_result flip(std::vector<double>& l, Flip_rule rule, const Set_base& set_base)
  {
    auto on_flip = [&](Index e) {
      set_base(e);
      note_flip(e, rule == Flip_rule::EUCLIDEAN);
    };
    auto tie = [&](Index e) { return near_tie(l, e); };
    if(doubled_) {
      const Symmetric_flip_result sr = flip_symmetric_to_delaunay(W_, l, sd_.sigma_edge, rule, tie, on_flip);
      resolutions_ += sr.resolutions;
      stuck_edges_ = sr.stuck_edges;
      if(r_) r_->flips = flips_;
      return sr.flip;
    }
    const Flip_result fr = flip_to_delaunay_impl(W_, l, 0, rule, tie, on_flip);
    if(r_) r_->flips = flips_;
    return fr;
  }

  /// intrinsic mollification: delta = max(0, max over corners of eps - (l_a + l_b - l_c)) added to
  /// every edge, eps = settings.mollification times the mean edge length
  void mollify(Flow_result& r)
  {
    const std::size_t ne = W_.number_of_edges(), nf = W_.number_of_faces();
    if(ne == 0) return;
    double mean = 0;
    for(std::size_t e = 0; e < ne; ++e) mean += W_.length(Index(e));
    mean /= double(ne);
    const double eps = settings_.mollification * mean;
    double delta = 0;
    for(Index f = 0; f < Index(nf); ++f) {
      double l[3];
      for(int k = 0; k < 3; ++k) l[k] = W_.length(W_.edge(Intrinsic_triangulation::halfedge(f, k)));
      for(int k = 0; k < 3; ++k) delta = (std::max)(delta, eps - (l[(k + 1) % 3] + l[(k + 2) % 3] - l[k]));
    }
    if(!(delta > 0)) return;
    for(std::size_t e = 0; e < ne; ++e) W_.set_length(Index(e), W_.length(Index(e)) + delta);
    r.mollified_edges = ne;
    r.mollification_delta = delta;
  }

  /// the input metric's intrinsic Delaunay triangulation by Euclidean flips (which keep the metric
  /// and so the conformal class the flow starts from: a planar mesh stays flat); an input that
  /// Euclidean flips cannot handle (a face that is not a triangle) is left to the Ptolemy flips of
  /// the flow
  void delaunay_input()
  {
    std::vector<double> l = W_.lengths();
    flip(l, Flip_rule::EUCLIDEAN, [&](Index e) { W_.set_length(e, l[e]); });
    if(may_double_ && needs_flip_across_boundary(l) && make_double()) {
      l = W_.lengths();
      flip(l, Flip_rule::EUCLIDEAN, [&](Index e) { W_.set_length(e, l[e]); });
    }
    euclidean_flips_ = flips_;
    double_euclidean_flips_ = double_log_.size();
    metric_->update_connectivity();
  }

  /// the curvature per class on the double: half the sum over the copies
  void class_curvature()
  {
    const std::vector<double>& k = metric_->curvature();
    kc_.assign(itr_.number_of_vertices(), 0.0);
    for(std::size_t v = 0; v < k.size(); ++v) kc_[cls_[v]] += 0.5 * k[v];
  }

  /// true if a boundary edge ij of face (i, j, k) has l_ik^2 + l_jk^2 < l_ij^2 (exact test): in
  /// the double, the kite (i, k, j, k') is not Delaunay
  bool needs_flip_across_boundary(const std::vector<double>& l) const
  {
    for(Index e = 0; e < Index(W_.number_of_edges()); ++e) {
      if(!W_.is_boundary_edge(e)) continue;
      const Index h = W_.edge_halfedge(e);
      const double a = l[W_.edge(Intrinsic_triangulation::prev(h))], b = l[W_.edge(Intrinsic_triangulation::next(h))];
      if(delaunay_sign(a, b, a, b, l[e]) == CGAL::NEGATIVE) return true;
    }
    return false;
  }

  /// replaces W by the symmetric double of the input, with W's flips replayed on both copies and
  /// W's base lengths; false (W unchanged) if that fails
  bool make_double()
  {
    if(make_symmetric_double(itr_, sd_) != Status::OK) { flip_message_ = "the symmetric double could not be built"; return false; }
    Intrinsic_triangulation& D = sd_.D;
    std::vector<Index> log;
    for(Index e : disk_flips_) {
      if(!D.flip_edge(sd_.copy0[e]) || !D.flip_edge(sd_.copy1[e])) { flip_message_ = "a flip could not be replayed on the double"; return false; }
      if(settings_.record_flips) { log.push_back(sd_.copy0[e]); log.push_back(sd_.copy1[e]); }
    }
    std::vector<char> ever(D.number_of_edges(), 0);
    for(Index e = 0; e < Index(W_.number_of_edges()); ++e) {
      D.set_length(sd_.copy0[e], W_.length(e)); D.set_length(sd_.copy1[e], W_.length(e));
      ever[sd_.copy0[e]] = ever[sd_.copy1[e]] = ever_flipped_[e];
    }
    W_ = D;
    sd_.D.clear();
    cls_ = sd_.vertex_class;
    ever_flipped_.swap(ever);
    double_log_.swap(log);
    // the Euclidean prefix of the double's log: the replayed Euclidean flips of the input (both
    // copies) when the flow doubles after delaunay_input(); delaunay_input() counts it itself
    // when it doubles (then euclidean_flips_ is still 0 here)
    double_euclidean_flips_ = settings_.record_flips ? 2 * euclidean_flips_ : 0;
    metric_.reset(new Vertex_scaling_metric(W_));
    pattern_origins_.clear(); // (the new metric has no slots yet)
    doubled_ = true;
    pattern_dirty_ = true;
    return true;
  }

  /// the pattern of the Newton matrix on W's current connectivity
  void build_pattern()
  {
    if(doubled_) {
      std::vector<int> fw(W_.number_of_vertices());
      for(std::size_t v = 0; v < fw.size(); ++v) fw[v] = free_index_[cls_[v]];
      metric_->build_pattern(fw, n_free_, A_);
    } else {
      metric_->build_pattern(free_index_, n_free_, A_);
    }
    pattern_origins_.resize(W_.number_of_halfedges());
    for(Index h = 0; h < Index(pattern_origins_.size()); ++h) pattern_origins_[h] = W_.origin(h);
    pattern_dirty_ = false;
  }
  /// true if W has the connectivity the pattern was built on (a flow with stuck edges goes from
  /// the symmetric to the Delaunay connectivity and back at every evaluation, mostly through the
  /// same flips): the halfedges' origins fix every face, hence the matrix slots of every halfedge
  bool pattern_is_current() const
  {
    if(pattern_origins_.size() != W_.number_of_halfedges()) return false;
    for(Index h = 0; h < Index(pattern_origins_.size()); ++h)
      if(pattern_origins_[h] != W_.origin(h)) return false;
    return true;
  }
  /// after flips: the new pattern; the solver analyses it at its next factorization, and its old
  /// factor (same dimension) preconditions the new matrix until then
  void refresh_pattern()
  {
    if(!pattern_dirty_) return;
    if(pattern_is_current()) { pattern_dirty_ = false; return; }
    build_pattern();
    solver_.pattern_changed();
  }

  void residual(Vector& b) const // goal - k on the free vertices
  {
    b.resize(n_free_);
    const std::vector<double>& k = curvature();
    for(std::size_t v = 0; v < free_index_.size(); ++v)
      if(free_index_[v] >= 0) b[free_index_[v]] = goal(v) - k[v];
  }
  double directional_derivative(const Vector& d) const // (k - goal) . d
  {
    double g = 0;
    const std::vector<double>& k = curvature();
    for(std::size_t v = 0; v < free_index_.size(); ++v)
      if(free_index_[v] >= 0) g += (k[v] - goal(v)) * d[free_index_[v]];
    return g;
  }
  void add_step(const std::vector<double>& u, const Vector& d, double t, std::vector<double>& out) const
  {
    out = u;
    for(std::size_t v = 0; v < free_index_.size(); ++v)
      if(free_index_[v] >= 0) out[v] += t * d[free_index_[v]];
  }

  /// three boundary vertices about a third of the boundary length apart (the Riemann map's gauge)
  void choose_pins(std::vector<char>& pin) const
  {
    const std::size_t m = cyc_.size();
    double total = 0;
    for(std::size_t j = 0; j < m; ++j) total += segment_length_[j];
    double s = 0;
    std::size_t next = 0;
    for(std::size_t j = 0; j < m && next < 3; ++j) {
      if(s >= total * double(next) / 3.0) { pin[cyc_.vertex(j)] = 1; ++next; }
      s += segment_length_[j];
    }
  }

  /// true if v (a vertex of W) is on the mirror of the double (always true on the surface)
  bool on_mirror(Index v) const { return !doubled_ || sd_.mirror_vertex[v] == v; }

  /// adds a * g to `out`
  static void add_gradient(Sparse_gradient& out, double a, const Sparse_gradient& g)
  {
    for(const auto& t : g) {
      bool found = false;
      for(auto& o : out) if(o.first == t.first) { o.second += a * t.second; found = true; break; }
      if(!found) out.emplace_back(t.first, a * t.second);
    }
  }
  /// d l_e / du for the length l_e of W's edge e (symmetric connectivity): vertex scaling
  /// (l_e / 2 at each end's class), or the gradient carried through the undo flips
  void length_gradient(const std::vector<double>& l, Index e, Sparse_gradient& g) const
  {
    g.clear();
    if(!stuck_flips_.empty() && undone_[e]) {
      add_gradient(g, 0.5, undone_gradient_[e]);
      const Index m = sd_.sigma_edge[e];
      if(undone_[m]) add_gradient(g, 0.5, undone_gradient_[m]);
      else { Sparse_gradient pm; penner_gradient(l, m, pm); add_gradient(g, 0.5, pm); }
      return;
    }
    penner_gradient(l, e, g);
  }
  void penner_gradient(const std::vector<double>& l, Index e, Sparse_gradient& g) const
  {
    g.clear();
    const Index h = W_.edge_halfedge(e);
    const Index a = doubled_ ? cls_[W_.origin(h)] : W_.origin(h), b = doubled_ ? cls_[W_.target(h)] : W_.target(h);
    if(a == b) g.emplace_back(a, l[e]);
    else { g.emplace_back(a, 0.5 * l[e]); g.emplace_back(b, 0.5 * l[e]); }
  }

  /// the Euclidean length of each boundary segment of a cyclic boundary and its gradient in u
  /// (see the file comment), from the lengths `l` of W's symmetric connectivity; false if a kite
  /// is not as the symmetry demands
  bool boundary_segments(const std::vector<double>& l)
  {
    typedef Intrinsic_triangulation Itr;
    const std::size_t m = cyc_.size();
    segment_length_.resize(m);
    segment_.resize(m);
    Sparse_gradient ge;
    for(std::size_t j = 0; j < m; ++j) {
      Segment& g = segment_[j];
      const Index e = doubled_ ? sd_.copy0[cyc_.edge(j)] : cyc_.edge(j);
      const Index h = W_.edge_halfedge(e);
      g.halfedge = h;
      g.end[0] = cyc_.vertex(j); g.end[1] = cyc_.vertex((j + 1) % m);
      g.gradient.clear();
      auto are_ends = [&](Index a, Index b) { return (a == g.end[0] && b == g.end[1]) || (a == g.end[1] && b == g.end[0]); };
      double s = 0;
      // the mirror edge joins the segment's ends; any other self-symmetric edge crosses the
      // segment: kk', or a loop at a mirror vertex x (the apex of a boundary face whose other
      // sides are interior edges: k = k' = x)
      if(!doubled_ || are_ends(W_.origin(h), W_.target(h))) {
        g.kite = false;
        s = l[e];
        length_gradient(l, e, ge);
        add_gradient(g.gradient, 1.0, ge);
      } else {
        // the edge kk' crossing the segment: its two faces have their third corner on the mirror;
        // p = 2 area / b is the distance of the corner to kk' (its sides l1 = l2 by symmetry)
        const Index sides[2] = { h, W_.twin(h) };
        const double b = l[e];
        Index x[2];
        for(int k = 0; k < 2; ++k) {
          const Index a = sides[k];
          if(a == Itr::null()) return false;
          x[k] = W_.origin(Itr::prev(a));
          if(!on_mirror(x[k])) return false;
          const Index e1 = W_.edge(Itr::next(a)), e2 = W_.edge(Itr::prev(a));
          const double l1 = l[e1], l2 = l[e2];
          const double A = 0.25 * four_area(b, l1, l2);
          const double p = 2 * A / b;
          if(!(p > 0) || !std::isfinite(p)) return false;
          s += p;
          // dp/dl1 = l1 (b^2 + l2^2 - l1^2) / (4 A b), dp/db = -p / b + (l1^2 + l2^2 - b^2) / (4 A)
          length_gradient(l, e1, ge); add_gradient(g.gradient, l1 * (b * b + l2 * l2 - l1 * l1) / (4 * A * b), ge);
          length_gradient(l, e2, ge); add_gradient(g.gradient, l2 * (b * b + l1 * l1 - l2 * l2) / (4 * A * b), ge);
          length_gradient(l, e, ge); add_gradient(g.gradient, -p / b + (l1 * l1 + l2 * l2 - b * b) / (4 * A), ge);
        }
        if(!are_ends(cls_[x[0]], cls_[x[1]])) return false;
        g.kite = true;
      }
      for(auto& t : g.gradient) t.second /= s;
      segment_length_[j] = s;
    }
    return true;
  }

  /// true if segment j's term -1/2 c b b^T is in the sparse pattern (an edge of the symmetric
  /// connectivity); kites, and every segment while W is on the Delaunay connectivity, are applied
  /// by apply_operator()
  bool segment_in_pattern(std::size_t j) const { return !segment_[j].kite && stuck_flips_.empty(); }

  // ---- the linear operator and its preconditioner ----
  // The Newton matrix (shift 0, scale 1) and the gradient-flow matrix (shift 1, scale dt) are
  // J = shift I + scale (H - D psi) on the free vertices, stored as a sparse part A_ (in the
  // fixed pattern) plus the rank-one term w w^T of a cyclic boundary. The factor of an earlier
  // matrix preconditions conjugate gradients (MINRES for a cyclic boundary) on the current
  // J; with a fresh factor that is an exact solve (no cyclic boundary), and later steps reuse the
  // factor until the inner iterations grow (then the matrix is refactored).

  void assemble_operator(double shift, double scale)
  {
    refresh_pattern();
    metric_->assemble(A_, shift, doubled_ ? 0.5 * scale : scale);
    w_.setZero(n_free_);
    if(!cyclic_) return;
    const std::size_t m = cyc_.size();
    // segments that are edges: -1/2 c b b^T in the pattern (their halfedges are up to date)
    explicit_segments_ = 0;
    for(std::size_t j = 0; j < m; ++j) {
      if(segment_in_pattern(j)) metric_->add_edge_term(A_, segment_[j].halfedge, -0.5 * scale * cyc_.c(j));
      else ++explicit_segments_;
    }
    if(explicit_segments_ == 0) {
      const double f = std::sqrt(scale / (2 * cyc_.sum_c()));
      for(std::size_t j = 0; j < m; ++j) {
        const int i = free_index_[cyc_.vertex(j)];
        if(i >= 0) w_[i] = f * cyc_.C(j);
      }
      return;
    }
    // with kites: -c b g^T per kite (applied in apply_operator) and the rank-one C G^T / sum c
    // (w_ = scale C / sum c, wg_ = G)
    wg_.setZero(n_free_);
    kite_scale_ = scale;
    for(std::size_t j = 0; j < m; ++j) {
      const int i = free_index_[cyc_.vertex(j)];
      if(i >= 0) w_[i] = scale * cyc_.C(j) / cyc_.sum_c();
      for(const auto& t : segment_[j].gradient) {
        const int c = free_index_[t.first];
        if(c >= 0) wg_[c] += cyc_.c(j) * t.second;
      }
    }
  }
  void apply_operator(const Vector& x, Vector& y) const
  {
    y = A_.selfadjointView<Eigen::Lower>() * x;
    if(!cyclic_) return;
    if(explicit_segments_ == 0) { y += w_ * w_.dot(x); return; }
    y += w_ * wg_.dot(x);
    for(std::size_t j = 0; j < segment_.size(); ++j) {
      if(segment_in_pattern(j)) continue;
      const Segment& g = segment_[j];
      double gx = 0;
      for(const auto& t : g.gradient) {
        const int c = free_index_[t.first];
        if(c >= 0) gx += t.second * x[c];
      }
      const double t = -kite_scale_ * cyc_.c(j) * gx;
      for(int k = 0; k < 2; ++k) {
        const int i = free_index_[g.end[k]];
        if(i >= 0) y[i] += t;
      }
    }
  }
  /// factors the preconditioner at the current metric. Without a cyclic boundary: the operator
  /// itself (positive definite). For the Riemann map, whose operator J = A + w w^T is indefinite
  /// away from the solution: shift I + scale H without the boundary terms (positive definite;
  /// MINRES runs on the true J). Measured on the corpus and the 0.5M/1M-face disks: factoring
  /// J itself instead (LDL^T of the indefinite sparse part plus w w^T by Sherman-Morrison) saves
  /// inner iterations but not time, and rules out CHOLMOD's Cholesky.
  bool factor_now(Flow_result& r, double shift, double scale)
  {
    ++r.factorizations;
    fresh_ = true;
    if(!cyclic_) return solver_.factorize(A_);
    F_ = A_;
    metric_->assemble(F_, shift, scale);
    return solver_.factorize(F_);
  }
  bool precondition(Flow_result& r, const Vector& x, Vector& y)
  {
    ++r.linear_solves;
    if(!solver_.solve(x, y)) return false;
    return true;
  }
  /// preconditioned MINRES (symmetric, possibly indefinite operator; positive definite
  /// preconditioner) on J x = b, to a preconditioned residual <= tol times the initial one
  bool minres(Flow_result& r, const Vector& b, Vector& x, double tol, int max_it, int& its)
  {
    its = 0;
    const Eigen::Index n = b.size();
    x.setZero(n);
    Vector v_prev = Vector::Zero(n), v = b, z, z_next, v_next, q;
    Vector w_prev = Vector::Zero(n), w = Vector::Zero(n), w_next;
    if(!precondition(r, v, z)) return false;
    double gamma_prev = 1, gamma = std::sqrt(std::max(0.0, z.dot(v)));
    if(!(gamma > 0)) return gamma == 0;
    const double gamma0 = gamma;
    double eta = gamma, s_prev = 0, s = 0, c_prev = 1, c = 1;
    while(its < max_it) {
      ++its;
      ++r.conjugate_gradient_iterations;
      z /= gamma;
      apply_operator(z, q);
      const double delta = q.dot(z);
      v_next = q - (delta / gamma) * v - (gamma / gamma_prev) * v_prev;
      if(!precondition(r, v_next, z_next)) return false;
      const double zv = z_next.dot(v_next);
      if(!(zv >= 0)) return false; // the preconditioner is not positive definite
      const double gamma_next = std::sqrt(zv);
      const double a0 = c * delta - c_prev * s * gamma;
      const double a1 = std::sqrt(a0 * a0 + gamma_next * gamma_next);
      const double a2 = s * delta + c_prev * c * gamma;
      const double a3 = s_prev * gamma;
      if(!(a1 > 0)) return false;
      c_prev = c; s_prev = s;
      c = a0 / a1; s = gamma_next / a1;
      w_next = (z - a3 * w_prev - a2 * w) / a1;
      x += (c * eta) * w_next;
      eta = -s * eta;
      if(!(std::abs(eta) > tol * gamma0)) return x.allFinite();
      if(!(gamma_next > 0)) return x.allFinite(); // exact solution reached
      v_prev.swap(v); v.swap(v_next);
      z.swap(z_next);
      w_prev.swap(w); w.swap(w_next);
      gamma_prev = gamma; gamma = gamma_next;
    }
    return false;
  }
  /// right-preconditioned restarted GMRES (non-symmetric operator: a Riemann map with kites;
  /// positive definite preconditioner M) on J x = b, to ||b - J x|| <= tol ||b||
  bool gmres(Flow_result& r, const Vector& b, Vector& x, double tol, int max_it, int& its)
  {
    its = 0;
    const Eigen::Index n = b.size();
    const int restart = Tolerances::gmres_restart;
    x.setZero(n);
    const double bnorm = b.norm();
    if(!(bnorm > 0)) return bnorm == 0;
    const double target = tol * bnorm;
    Vector res = b, q, z;
    std::vector<Vector> V, Z; // Arnoldi basis and its preconditioned images
    Eigen::MatrixXd Hm(restart + 1, restart);
    Eigen::VectorXd cs(restart), sn(restart), gv(restart + 1);
    double beta = bnorm;
    while(its < max_it) {
      V.assign(1, res / beta);
      Z.clear();
      Hm.setZero();
      gv.setZero();
      gv[0] = beta;
      int k = 0;
      for(; k < restart && its < max_it; ++k) {
        ++its;
        ++r.conjugate_gradient_iterations;
        if(!precondition(r, V[std::size_t(k)], z)) return false;
        Z.push_back(z);
        apply_operator(z, q);
        for(int i = 0; i <= k; ++i) { Hm(i, k) = q.dot(V[std::size_t(i)]); q -= Hm(i, k) * V[std::size_t(i)]; }
        Hm(k + 1, k) = q.norm();
        for(int i = 0; i < k; ++i) { // the earlier rotations
          const double a = Hm(i, k), c = Hm(i + 1, k);
          Hm(i, k) = cs[i] * a + sn[i] * c;
          Hm(i + 1, k) = -sn[i] * a + cs[i] * c;
        }
        const double den = std::hypot(Hm(k, k), Hm(k + 1, k));
        if(!(den > 0) || !std::isfinite(den)) return false;
        cs[k] = Hm(k, k) / den; sn[k] = Hm(k + 1, k) / den;
        const double hk1 = Hm(k + 1, k);
        Hm(k, k) = den; Hm(k + 1, k) = 0;
        gv[k + 1] = -sn[k] * gv[k];
        gv[k] = cs[k] * gv[k];
        if(!(std::abs(gv[k + 1]) > target) || !(hk1 > 0)) { ++k; break; }
        V.push_back(q / hk1);
      }
      // x += Z y, H y = g (upper triangular k x k)
      Eigen::VectorXd y = Hm.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(gv.head(k));
      for(int i = 0; i < k; ++i) x += y[i] * Z[std::size_t(i)];
      apply_operator(x, q);
      res = b - q;
      beta = res.norm();
      if(!std::isfinite(beta)) return false;
      if(!(beta > target)) return x.allFinite();
    }
    return false;
  }
  /// preconditioned conjugate gradients on J d = b to ||b - J d|| <= tol ||b||; returns false if
  /// it fails to converge in `max_it` inner iterations or meets a non-positive curvature
  bool pcg(Flow_result& r, const Vector& b, Vector& x, double tol, int max_it, int& its)
  {
    its = 0;
    if(!precondition(r, b, x)) return false;
    const double target = tol * b.norm();
    Vector res, z, p, q;
    apply_operator(x, q);
    res = b - q;
    if(!(res.norm() > target)) return res.allFinite();
    if(!precondition(r, res, z)) return false;
    p = z;
    double rz = res.dot(z);
    for(; its < max_it; ) {
      ++its;
      ++r.conjugate_gradient_iterations;
      apply_operator(p, q);
      const double pq = p.dot(q);
      if(!(pq > 0)) return false;
      const double alpha = rz / pq;
      x += alpha * p;
      res -= alpha * q;
      if(!(res.norm() > target)) return x.allFinite();
      if(!precondition(r, res, z)) return false;
      const double rz_new = res.dot(z);
      p = z + (rz_new / rz) * p;
      rz = rz_new;
    }
    return false;
  }

  // ---- Newton ----

  /// factors Newton's matrix at the current metric (assembled with `newton_shift_`, which is reset
  /// to 0 first). The circle-packing schemes may have a matrix that does not factor: inversive
  /// distance and virtual radius because their energies need not be convex, Thurston's and the
  /// tangential packing because radii many orders of magnitude apart make the (positive definite)
  /// matrix numerically singular. Then H + mu I, mu from 1e-8 of the largest diagonal entry and
  /// times 10 until it factors, gives a descent direction (`Flow_result::shifted_steps`), and the
  /// next step tries the unshifted matrix again.
  bool factor_newton(Flow_result& r)
  {
    if(newton_shift_ != 0) { newton_shift_ = 0; assemble_operator(0.0, 1.0); }
    if(factor_now(r, 0.0, 1.0)) return true;
    if(!packing_on_ || cyclic_) return false;
    const double base = A_.nonZeros() > 0 ? A_.diagonal().cwiseAbs().maxCoeff() : 1.0;
    // non-convex schemes: from the last shift that worked, divided by 100 (fewer factorizations
    // on their runs of many shifted steps), but not below 1e-8 of the diagonal; the convex
    // Thurston-type packings always from the smallest shift (the closest to Newton's step)
    double mu = (base > 0 && std::isfinite(base) ? base : 1.0) * Tolerances::shift_initial;
    if(last_shift_ > 0 && !is_thurston_type(settings_.conformal_scheme)) mu = (std::max)(mu, Tolerances::shift_reuse * last_shift_);
    for(int k = 0; k < Tolerances::shift_tries; ++k, mu *= Tolerances::shift_growth) {
      newton_shift_ = mu;
      assemble_operator(newton_shift_, 1.0);
      if(factor_now(r, 0.0, 1.0)) { ++r.shifted_steps; last_shift_ = mu; return true; }
    }
    newton_shift_ = 0;
    assemble_operator(0.0, 1.0);
    return false;
  }
  std::string newton_shift_message() const
  {
    return packing_on_ ? " (the Newton matrix is not positive definite, even shifted)" : " (the Newton matrix is not positive definite)";
  }

  Flow_result newton(Flow_result& r, std::vector<double>& u, double err)
  {
    Vector b, d;
    std::vector<double> trial;
    const std::size_t cap = settings_.iteration_cap();
    int blocked = 0; // consecutive iterations whose step was cut short by an invalid face
    bool need_factor = true;
    const int max_inner = Tolerances::inner_max_iterations;
    while(true) {
      if(err <= settings_.accuracy) return finish(r, Status::OK, "", u);
      if(!std::isfinite(err)) return finish(r, Status::SOLVER_FAILED, " (non-finite curvature)", u);
      if(r.iterations >= cap) return finish(r, Status::NOT_CONVERGED, "", u);
      if(seconds() > settings_.time_limit()) return finish(r, Status::TIME_LIMIT_REACHED, "", u);
      if(blocked >= Tolerances::blocked_steps)
        return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED,
                      " (5 consecutive Newton steps were cut below 1e-3 by faces about to degenerate" +
                      (flip_message_.empty() ? std::string() : "; the last step's trial points stopped flipping: " + flip_message_) + ")", u);
      flip_message_.clear(); // (set again by the flips of this step's trial points, if they fail)
      assemble_operator(newton_shift_, 1.0);
      fresh_ = false;
      if(need_factor) {
        if(!factor_newton(r)) return finish(r, Status::SOLVER_FAILED, newton_shift_message(), u);
        need_factor = newton_shift_ != 0;
      }
      residual(b);
      // inexact Newton: the inner tolerance follows the error (superlinear convergence)
      // (convex case: 1e-2 err, so that the last step overshoots the accuracy; the Riemann map
      // is not convex away from its solution, and the looser inner solves of its first steps
      // were measured to keep it in the basin on the face meshes of the corpus, where exact
      // early steps drift along the near-kernel of the disk automorphisms)
      typedef Tolerances Tol;
      const double tol = cyclic_ ? (std::min)(Tol::inner_tolerance_ceiling, (std::max)(Tol::inner_tolerance_cyclic_floor, err))
                                 : (std::min)(Tol::inner_tolerance_ceiling, (std::max)(Tol::inner_tolerance_floor, Tol::inner_tolerance_factor * err));
      int its = 0;
      auto inner = [&]() {
        if(!cyclic_) return pcg(r, b, d, tol, max_inner, its);
        return explicit_segments_ == 0 ? minres(r, b, d, tol, 2 * max_inner, its) : gmres(r, b, d, tol, 2 * max_inner, its);
      };
      if(!inner()) {
        if(fresh_) return finish(r, Status::SOLVER_FAILED, " (the Newton system could not be solved)", u);
        if(!factor_newton(r)) return finish(r, Status::SOLVER_FAILED, newton_shift_message(), u);
        if(newton_shift_ != 0) need_factor = true;
        if(!inner()) return finish(r, Status::SOLVER_FAILED, " (the Newton system could not be solved)", u);
      }
      double t = 1.0;
      bool accepted = false, hit_invalid = false;
      if(cyclic_) {
        // the Riemann map's functional is not convex away from the solution: a line search on
        // the merit |goal - k|^2 of the free vertices (a descent direction for any accurate
        // enough Newton direction); it is computed from residuals, not energy differences
        if(its > Tolerances::refactor_after_inner_cyclic) need_factor = true; // the old factor no longer preconditions well
        const double m0 = b.squaredNorm();
        Vector bt;
        for(int ls = 0; ls < Tolerances::merit_line_search_max_halvings && t > Tolerances::line_search_min_step; ++ls, t *= 0.5) {
          add_step(u, d, t, trial);
          ++r.evaluations;
          if(!evaluate(trial)) { hit_invalid = true; bad_face_ = metric_->first_invalid_face(); continue; }
          residual(bt);
          const double m = bt.squaredNorm();
          if(std::isfinite(m) && m <= (1 - Tolerances::line_search_armijo * t) * m0) { accepted = true; break; }
        }
      } else {
        // the direction is solved to the inner tolerance whatever the factor's age; refactor
        // only when the old factor no longer preconditions well (the inner iterations grow)
        if(its > Tolerances::refactor_after_inner_convex) need_factor = true;
        const double g0 = -b.dot(d); // directional derivative of the energy at t = 0, < 0
        if(!(g0 < 0)) return finish(r, Status::LINE_SEARCH_FAILED, " (not a descent direction)", u);
        // line search on the directional derivative phi'(t) = (k(u + t d) - goal) . d:
        // accept when phi'(t) <= 0.5 |phi'(0)|; shrink by a safeguarded secant step otherwise,
        // halve when a face becomes invalid (exact triangle inequality test)
        for(int ls = 0; ls < Tolerances::directional_line_search_max_trials && t > Tolerances::line_search_min_step; ++ls) {
          add_step(u, d, t, trial);
          ++r.evaluations;
          if(!evaluate(trial)) { hit_invalid = true; bad_face_ = metric_->first_invalid_face(); t *= 0.5; continue; }
          const double g = directional_derivative(d);
          if(!std::isfinite(g)) { t *= 0.5; continue; }
          if(g <= Tolerances::line_search_acceptance * (-g0)) { accepted = true; break; }
          const double secant = (-g0) / (g - g0); // root of the linear model of phi' on [0, t]
          t *= (std::min)(Tolerances::line_search_secant_max, (std::max)(Tolerances::line_search_secant_min, secant));
        }
      }
      if(!accepted) {
        const bool flip_failure = last_eval_ == Eval::FLIPS_FAILED;
        evaluate(u);
        if(flip_failure) return finish(r, Status::NOT_CONVERGED, " (intrinsic Delaunay flips: " + flip_message_ + ")", u);
        return finish(r, hit_invalid ? Status::TRIANGLE_INEQUALITY_VIOLATED : Status::LINE_SEARCH_FAILED,
                      hit_invalid ? " (the Newton step leaves the valid metrics)" : "", u);
      }
      u.swap(trial);
      ++r.iterations;
      blocked = (hit_invalid && t < Tolerances::blocked_step) ? blocked + 1 : 0;
      err = error();
      r.max_curvature_error = err;
      if(cyclic_) r.circle_radius = cyc_.radius();
      if(!notify_iteration(r.iterations, t, err, u)) return finish(r, Status::INTERRUPTED, "", u);
    }
  }

  // ---- gradient flow ----

  Flow_result gradient_flow(Flow_result& r, std::vector<double>& u, double err)
  {
    const double dt = settings_.time_step;
    Vector b, d;
    std::vector<double> trial;
    const std::size_t cap = settings_.iteration_cap();
    std::size_t since_factor = Tolerances::gradient_refactor_steps;
    while(true) {
      if(err <= settings_.accuracy) return finish(r, Status::OK, "", u);
      if(!std::isfinite(err)) return finish(r, Status::SOLVER_FAILED, " (non-finite curvature)", u);
      if(r.iterations >= cap) return finish(r, Status::NOT_CONVERGED, "", u);
      if(seconds() > settings_.time_limit()) return finish(r, Status::TIME_LIMIT_REACHED, "", u);
      // linearly implicit step (I + dt J) du = dt (goal - k), J at a metric at most 10 steps old
      assemble_operator(1.0, dt);
      if(since_factor >= Tolerances::gradient_refactor_steps) {
        if(!factor_now(r, 1.0, dt)) return finish(r, Status::SOLVER_FAILED, " (I + dt H is not positive definite)", u);
        since_factor = 0;
      }
      residual(b);
      b *= dt;
      if(!precondition(r, b, d)) return finish(r, Status::SOLVER_FAILED, " (non-finite step)", u);
      double t = 1.0;
      bool accepted = false;
      for(int ls = 0; ls < Tolerances::merit_line_search_max_halvings; ++ls, t *= 0.5) {
        add_step(u, d, t, trial);
        ++r.evaluations;
        if(evaluate(trial)) { accepted = true; break; }
        bad_face_ = metric_->first_invalid_face();
        since_factor = Tolerances::gradient_refactor_steps; // the metric changed a lot: refresh the factor next time
      }
      if(!accepted) { evaluate(u); return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED, "", u); }
      u.swap(trial);
      ++r.iterations;
      ++since_factor;
      err = error();
      r.max_curvature_error = err;
      if(cyclic_) r.circle_radius = cyc_.radius();
      if(!notify_iteration(r.iterations, t * dt, err, u)) return finish(r, Status::INTERRUPTED, "", u);
    }
  }

  Flow_state state(std::size_t it, double step, double err, const std::vector<double>& u) const
  {
    Flow_state s;
    s.iteration = it; s.step = step; s.max_curvature_error = err;
    s.triangulation = &W_;
    s.u = &u; s.lengths = &metric_->lengths(); s.curvature = &curvature();
    return s;
  }
  void notify_start(std::size_t it, double step, double err, const std::vector<double>& u)
  { if(callbacks_.on_start) callbacks_.on_start(state(it, step, err, u)); }
  bool notify_iteration(std::size_t it, double step, double err, const std::vector<double>& u)
  { return !callbacks_.on_iteration || callbacks_.on_iteration(state(it, step, err, u)); }

  Flow_result finish(Flow_result& r, Status s, const std::string& detail_in, const std::vector<double>&)
  {
    std::string detail = detail_in;
    if(packing_on_ && is_thurston_type(settings_.conformal_scheme) &&
       (s == Status::LINE_SEARCH_FAILED || s == Status::TRIANGLE_INEQUALITY_VIOLATED ||
        (s == Status::NOT_CONVERGED && settings_.number_of_iterations == 0))) {
      // Thurston's and the tangential packing: the energy is strictly convex on all radii and
      // every face stays valid, so a flow that does not converge has no packing to reach
      detail = " (the flow of the packing did not converge: " + std::string(status_name(s)) + detail +
               "; the energy of Thurston's and the tangential packing is strictly convex, so no packing has these "
               "curvatures: the target violates Thurston's conditions on some set of vertices, beyond the "
               "single-vertex ones checked first)";
      s = Status::TARGET_NOT_FEASIBLE;
      bad_face_ = Intrinsic_triangulation::null();
    } else if(packing_on_ && s == Status::TRIANGLE_INEQUALITY_VIOLATED) {
      detail += std::string(" (") + conformal_scheme_name(settings_.conformal_scheme) +
                ": the metric left this scheme's valid radii on the fixed triangulation; flips are not available for "
                "circle packings)";
    }
    r.status = s;
    r.message = std::string(status_message(s)) + detail;
    if(s == Status::TRIANGLE_INEQUALITY_VIOLATED && flips_on_ && !packing_on_) // (the generic message asks for flips)
      r.message = "the flow cannot proceed without breaking a triangle inequality, even with intrinsic Delaunay flips" + detail;
    if(s != Status::OK && s != Status::INTERRUPTED && s != Status::TIME_LIMIT_REACHED && flips_on_ && !packing_on_) {
      const Index e = needs_self_folded_triangle(W_, metric_->lengths());
      if(e != Intrinsic_triangulation::null())
        r.message += " (the Delaunay triangulation of this metric needs a self-folded triangle, a vertex of degree 1 inside a loop, " +
                     std::string(may_double_ ? "which flows with flips across the boundary (the symmetric double) do not make"
                                             : "which Flow_settings::self_folded_triangles = false refuses") +
                     ": edge " + std::to_string(e) + " is not Delaunay and an end point of it has degree 2; see the manual's limits, "
                     "self-folded triangles)";
    }
    const Index bad = metric_->first_invalid_face() != Intrinsic_triangulation::null() ? metric_->first_invalid_face() : bad_face_;
    if(s == Status::TRIANGLE_INEQUALITY_VIOLATED && bad != Intrinsic_triangulation::null()) {
      if(!W_.has_flips()) r.message += " [input face " + std::to_string(W_.input_face(bad)) + "]";
      else r.message += " [intrinsic face " + std::to_string(bad) + " after " + std::to_string(flips_) + " flips]";
      bool at_boundary = false;
      for(int k = 0; k < 3 && bad < Index(W_.number_of_faces()); ++k) at_boundary = at_boundary || W_.is_boundary_edge(W_.edge(3 * bad + k));
      if(flips_on_ && !doubled_ && !may_double_ && at_boundary)
        r.message += " (with interior flips: the face has a boundary edge, which they cannot change; flips across the boundary "
                     "may: Flow_settings::symmetric_double, --boundary-flips on)";
    }
    r.flips = flips_;
    r.self_folded_flips = self_folded_flips_;
    // the Delaunay metric of a double with stuck edges, before W goes back to its symmetric connectivity
    final_stuck_flips_ = stuck_flips_;
    final_delaunay_lengths_.clear();
    if(!final_stuck_flips_.empty()) final_delaunay_lengths_ = delaunay_lengths_;
    restore_symmetric_connectivity();
    try {
      store_geometry(r);
    } catch(const std::bad_alloc&) {
      geometry_ = Flow_geometry();
      if(r.status == Status::OK) { r.status = Status::OUT_OF_MEMORY; r.message = status_message(Status::OUT_OF_MEMORY); }
    }
    r.seconds = seconds();
    if(callbacks_.on_finish) callbacks_.on_finish(r);
    return r;
  }

  /// the final triangulation and metric: W with its lengths at the last evaluated u, or W cut
  /// back to the surface (the double; a failing cut of a successful flow is `CONSISTENCY_CHECK_FAILED`)
  void store_geometry(Flow_result& r)
  {
    geometry_ = Flow_geometry();
    if(doubled_) { store_cut_geometry(r); return; }
    geometry_.triangulation = W_;
    geometry_.lengths = metric_->lengths();
    geometry_.input_edge.resize(W_.number_of_edges());
    for(std::size_t e = 0; e < W_.number_of_edges(); ++e) geometry_.input_edge[e] = ever_flipped_[e] ? Intrinsic_triangulation::null() : Index(e);
    if(settings_.record_flips) { geometry_.flip_sequence = flip_log_; geometry_.euclidean_flips = euclidean_flips_; }
  }

  void store_cut_geometry(Flow_result& r)
  {
    typedef Intrinsic_triangulation Itr;
    std::vector<Index> boundary_next(itr_.number_of_vertices(), Itr::null());
    for(Index h = 0; h < Index(itr_.number_of_halfedges()); ++h)
      if(itr_.is_boundary_halfedge(h)) boundary_next[itr_.origin(h)] = itr_.target(h);
    std::vector<double> lengths = metric_->lengths();
    Intrinsic_triangulation D = W_;
    std::vector<char> ever = ever_flipped_;
    for(Index e : final_stuck_flips_) ever[e] = 1; // flipped and put back by a Euclidean flip: another curve
    Cut_surface cs;
    std::string message;
    const Status st = cut_symmetric_double(D, lengths, sd_, boundary_next, cs, message, [&](Index e) {
      ever[e] = 1;
      ++flips_;
      report_flip(D, e, true);
    });
    r.flips = flips_;
    if(st != Status::OK) {
      geometry_ = Flow_geometry();
      if(r.status == Status::OK) {
        r.status = st;
        r.message = std::string(status_message(st)) + " (cutting the flowed double back to the surface: " + message + ")";
      }
      return;
    }
    geometry_.symmetric_double = true;
    geometry_.triangulation = std::move(cs.T);
    geometry_.lengths = std::move(cs.lengths);
    std::vector<Index> input_of(D.number_of_edges(), Itr::null()); // copy0^-1
    for(Index e = 0; e < Index(sd_.copy0.size()); ++e) input_of[sd_.copy0[e]] = e;
    geometry_.input_edge.resize(cs.double_edge.size());
    for(std::size_t e = 0; e < cs.double_edge.size(); ++e)
      geometry_.input_edge[e] = ever[cs.double_edge[e]] ? Itr::null() : input_of[cs.double_edge[e]];
    geometry_.restoring_flips = cs.restoring.size();
    geometry_.double_lengths = metric_->lengths(); // before the restoring flips
    geometry_.double_edge = std::move(cs.double_edge);
    geometry_.double_face = std::move(cs.double_face);
    geometry_.stuck_edges = stuck_edges_.size();
    geometry_.resolutions = resolutions_;
    if(settings_.record_flips) {
      std::vector<Index>& seq = geometry_.double_flip_sequence;
      seq = double_log_;
      if(!final_stuck_flips_.empty()) { // the plain Ptolemy flips to the Delaunay metric, then their undo (Euclidean)
        seq.insert(seq.end(), final_stuck_flips_.begin(), final_stuck_flips_.end());
        for(auto it = final_stuck_flips_.rbegin(); it != final_stuck_flips_.rend(); ++it) seq.insert(seq.end(), 3, *it);
        geometry_.double_euclidean_suffix = 3 * final_stuck_flips_.size();
        geometry_.double_delaunay_lengths = final_delaunay_lengths_;
      }
      seq.insert(seq.end(), cs.restoring.begin(), cs.restoring.end());
      geometry_.double_euclidean_flips = double_euclidean_flips_;
    }
  }

public:
  /// the metric at the last accepted u (lengths, angles, curvature), on the flow's triangulation
  const Vertex_scaling_metric& metric() const { return *metric_; }
  /// the final triangulation and metric (after `run()`)
  Flow_geometry& geometry() { return geometry_; }

private:
  const Intrinsic_triangulation& itr_;
  const Flow_target& target_;
  Flow_settings settings_;
  const Flow_callbacks& callbacks_;
  Intrinsic_triangulation W_;               // the flow's triangulation (flipped, possibly doubled)
  std::unique_ptr<Vertex_scaling_metric> metric_;
  Circle_packing packing_;                  // the conformal structure of a circle-packing scheme
  bool started_ = false;
  bool packing_on_ = false;                 // a circle-packing scheme is in use
  bool dynamic_flips_ = false;              // experimental flips of inversive distance / virtual radius
  double newton_shift_ = 0;                 // mu of a shifted Newton matrix (non-convex packings), else 0
  double last_shift_ = 0;                   // the last mu that factored
  std::vector<char> ever_flipped_;          // per edge of W
  std::vector<Index> flip_log_;             // flips (W's numbering), with record_flips
  bool flips_on_ = true, pattern_dirty_ = false;
  std::size_t flips_ = 0, evaluation_ = 0, euclidean_flips_ = 0;
  // the symmetric double (Flow_settings::symmetric_double)
  bool may_double_ = false, doubled_ = false;
  Symmetric_double sd_;                     // the double's correspondence (its triangulation is W)
  std::vector<Index> cls_;                  // per vertex of W (doubled): the input vertex it carries
  std::vector<double> uW_, kc_;             // doubled: u per vertex of W; curvature per input vertex
  std::vector<Index> disk_flips_;           // flips before doubling (replayed on the double)
  std::vector<Index> double_log_;           // with record_flips: the flips in the double's numbering
  std::size_t double_euclidean_flips_ = 0, resolutions_ = 0;
  std::vector<Index> stuck_edges_;        // the edges of W that the last symmetric flips left stuck
  std::vector<Index> pattern_origins_;    // W's halfedge origins when the pattern was built
  std::string flip_message_;
  std::size_t self_folded_flips_ = 0;       // flips that made a self-folded triangle
  Eval last_eval_ = Eval::OK;
  Flow_result* r_ = nullptr;
  Flow_geometry geometry_;
  bool cyclic_ = false;
  Cyclic_boundary cyc_;
  /// a boundary segment of a cyclic boundary: its length's log-gradient d lambda / du, on the
  /// input vertices `vertex` (the segment's ends, and the kite's third vertex class)
  struct Segment
  {
    bool kite = false;                    ///< crossed by an edge kk' (else the edge `halfedge`)
    Index end[2] = { 0, 0 };              ///< the segment's end vertices (its rows in D psi)
    Sparse_gradient gradient;             ///< d lambda / du, lambda = log of the segment's length
    Index halfedge = 0;                   ///< the segment's edge, or the crossing edge
  };
  std::vector<Segment> segment_;
  std::vector<double> segment_length_;    ///< per boundary position j: the length of segment j
  std::size_t explicit_segments_ = 0;     ///< segments applied outside the sparse pattern (kites, or all on T_d)
  std::vector<Index> stuck_flips_;        ///< the plain flips from the symmetric to the Delaunay connectivity
  std::vector<double> delaunay_lengths_, symmetric_lengths_; ///< the Delaunay metric on both connectivities
  std::vector<Index> final_stuck_flips_;  ///< `stuck_flips_` at the end of the run (for the flip record)
  std::vector<double> final_delaunay_lengths_; ///< `delaunay_lengths_` at the end of the run, with `final_stuck_flips_`
  std::vector<char> undone_;              ///< per edge of W: its symmetric length comes from an undo flip
  std::vector<Sparse_gradient> undone_gradient_; ///< per edge of W with `undone_`: d length / du
  Vector wg_;                             ///< with kites: G = sum c_e g_e
  double kite_scale_ = 1;                 ///< with kites: the operator's scale
  std::vector<int> free_index_;
  int n_free_ = 0;
  Index bad_face_ = Intrinsic_triangulation::null(); // last face found invalid by a trial step
  Sparse_cholesky::Matrix A_, F_;
  Vector w_;
  bool fresh_ = false;
  Sparse_cholesky_solver own_solver_;
  Sparse_symmetric_solver& solver_;
  std::chrono::steady_clock::time_point start_;
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_FLOW_H
