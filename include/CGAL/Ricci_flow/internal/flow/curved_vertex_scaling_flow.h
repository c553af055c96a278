// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_FLOW_CURVED_VERTEX_SCALING_FLOW_H
#define CGAL_RICCI_FLOW_INTERNAL_FLOW_CURVED_VERTEX_SCALING_FLOW_H

// Vertex scaling in a curved background geometry G (Hyperbolic_geometry; Spherical_geometry is
// refused by its driver, curved_flow.h, for now): one class template over the geometry, written against the
// BackgroundGeometry concept only (its triangles, angle blocks, Ptolemy coordinate and
// Gauss-Bonnet), so that a geometry is one model file.
//
// The metric: the Ptolemy coordinate p = G::ptolemy_coordinate(l) (sinh(l/2) in H) of every edge
// scales as p_ij(u) = e^{(u_i + u_j)/2} p0_ij (Bobenko, Pinkall and Springborn 2015 for H). The
// base coordinates p0 live on the current triangulation: a Ptolemy flip of the current p
// (Flip_rule::HYPERBOLIC_PTOLEMY) is p0's Ptolemy flip times e^{(u_k + u_l)/2} (Ptolemy's relation
// is homogeneous of degree 1 in each vertex's factor), so after a flip p0_kl = p_kl e^{-(u_k+u_l)/2}
// and the discrete conformal class is that of the input triangulation's p0 (Penner coordinates of
// the decorated metric), whatever flips happened, line-search trial points included. With flips
// every evaluation first flips to the Delaunay triangulation of the current metric (the exact
// lambda-length test on p).
//
// Newton (H: the energy is strictly convex, the Jacobian dk/du = -sum_f J^f positive definite,
// no gauge): H du = -(k - k*), backtracking on |k - k*|_2 (a descent direction of the residual
// for the exact Jacobian), halving the step while a triangle is not valid. The gradient flow
// du/dt = k* - k by linearly implicit steps (I/dt + H) du = k* - k, as the Euclidean flow's, the
// step halved while a triangle is not valid.

#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Sparse_symmetric_solver.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the named constants of the curved flows
struct Curved_flow_constants
{
  /// Armijo's constant of the backtracking line search on |k - k*|_2
  static constexpr double armijo = 1e-4;
  /// the smallest step tried before LINE_SEARCH_FAILED (2^-40: about 40 halvings)
  static constexpr double min_step = 9.094947017729282e-13;
};

template <class G>
class Curved_vertex_scaling_flow
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Eigen::Triplet<double, int> Triplet;

public:
  typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> Matrix;

  Curved_vertex_scaling_flow(const Itr& itr, const Flow_target& target, const Flow_settings& settings,
                             const Flow_callbacks& callbacks)
    : T_(itr), target_(target), settings_(settings), callbacks_(callbacks)
  {
    T_.set_self_folded_triangles(settings.self_folded_triangles);
    const std::size_t ne = T_.number_of_edges();
    p0_.resize(ne);
    input_edge_.resize(ne);
    for(Index e = 0; e < Index(ne); ++e) {
      p0_[e] = G::ptolemy_coordinate(T_.length(e));
      input_edge_[e] = e;
    }
    unknown_.assign(T_.number_of_vertices(), -1);
    for(Index v = 0; v < Index(T_.number_of_vertices()); ++v)
      if(target_.kind[v] == Flow_target::Kind::CURVATURE) unknown_[v] = int(n_++);
  }

  /// runs the flow from `u` (per vertex; SCALE vertices get their value) and leaves the result in `u`
  Flow_result run(std::vector<double>& u)
  {
    typedef std::chrono::steady_clock Clock;
    const Clock::time_point start = Clock::now();
    auto seconds = [&start]() { return std::chrono::duration<double>(Clock::now() - start).count(); };
    Flow_result r;
    auto finish = [&](Status s, const std::string& detail) {
      r.status = s;
      r.message = std::string(status_message(s)) + detail;
      r.seconds = seconds();
      r.flips = flips_;
      r.self_folded_flips = self_folded_flips_;
      r.evaluations = evaluations_;
      if(callbacks_.on_finish) callbacks_.on_finish(r);
      return r;
    };
    const std::size_t nv = T_.number_of_vertices();
    u.resize(nv, 0.0);
    for(Index v = 0; v < Index(nv); ++v)
      if(target_.kind[v] == Flow_target::Kind::SCALE) u[v] = target_.value[v];
    const bool newton = settings_.flow_method == Flow_method::NEWTON;
    const std::size_t cap = settings_.number_of_iterations > 0 ? settings_.number_of_iterations : (newton ? 100 : 100000);
    const double time_limit = settings_.maximum_running_time > 0 ? settings_.maximum_running_time
                                                                  : std::numeric_limits<double>::infinity();
    if(!evaluate(u))
      return finish(Status::TRIANGLE_INEQUALITY_VIOLATED, " (the start metric: face " + std::to_string(bad_face_) + ")");
    double error = max_error();
    r.max_curvature_error = error;
    report(0, 0.0, u, error, callbacks_.on_start);
    std::unique_ptr<Sparse_symmetric_solver> own;
    Sparse_symmetric_solver* solver = settings_.sparse_solver;
    if(!solver) { own.reset(new Sparse_cholesky_solver()); solver = own.get(); }
    bool analysed = false;
    std::size_t pattern_flips = flips_;
    for(std::size_t it = 0;; ++it) {
      r.iterations = it;
      r.max_curvature_error = error;
      if(error <= settings_.accuracy) break;
      if(it == cap) return finish(Status::NOT_CONVERGED, " (" + std::to_string(cap) + " iterations, max |k - k*| = " + std::to_string(error) + ")");
      if(seconds() > time_limit) return finish(Status::TIME_LIMIT_REACHED, "");
      // Newton: H d = -(k - k*); the gradient flow du/dt = k* - k by linearly implicit steps,
      // (I/dt + H) d = k* - k (stable for every dt where H is positive definite)
      std::vector<double> d(nv, 0.0);
      if(n_ > 0) {
        Matrix H;
        assemble(H, newton ? 0.0 : 1.0 / settings_.time_step);
        if(!analysed || pattern_flips != flips_) {
          if(analysed) solver->pattern_changed();
          if(!analysed && !solver->analyze(H, false)) return finish(Status::SOLVER_FAILED, " (symbolic analysis)");
          analysed = true;
          pattern_flips = flips_;
        }
        ++r.factorizations;
        if(!solver->factorize(H)) return finish(Status::SOLVER_FAILED, " (the Hessian is not positive definite)");
        Eigen::VectorXd b(n_), x(n_);
        for(Index v = 0; v < Index(nv); ++v) if(unknown_[v] >= 0) b[unknown_[v]] = -(k_[v] - target_.value[v]);
        ++r.linear_solves;
        if(!solver->solve(b, x)) return finish(Status::SOLVER_FAILED, " (the linear system)");
        for(Index v = 0; v < Index(nv); ++v) if(unknown_[v] >= 0) d[v] = x[unknown_[v]];
      }
      // the step: Newton backtracks on |k - k*|, the gradient flow only keeps triangles valid
      const double r0 = residual_norm();
      std::vector<double> trial(nv);
      double t = 1;
      bool accepted = false;
      for(; t >= Curved_flow_constants::min_step; t *= 0.5) {
        for(Index v = 0; v < Index(nv); ++v) trial[v] = u[v] + t * d[v];
        if(!evaluate(trial)) continue;
        if(!newton || residual_norm() <= (1 - Curved_flow_constants::armijo * t) * r0) { accepted = true; break; }
      }
      if(!accepted) {
        evaluate(u);
        return finish(Status::LINE_SEARCH_FAILED, " (no step down to " + std::to_string(Curved_flow_constants::min_step) + " decreases the error)");
      }
      u = trial;
      error = max_error();
      r.max_curvature_error = error;
      Flow_state st;
      if(callbacks_.on_iteration) {
        fill_state(st, it + 1, t, u, error);
        if(!callbacks_.on_iteration(st)) { r.iterations = it + 1; return finish(Status::INTERRUPTED, ""); }
      }
    }
    return finish(Status::OK, "");
  }

  /// the final triangulation and metric (valid after `run()`)
  Flow_geometry geometry()
  {
    Flow_geometry g;
    g.triangulation = T_;
    g.lengths = l_;
    g.input_edge = input_edge_;
    return g;
  }

  /// the curvature at the last evaluation, per vertex
  const std::vector<double>& curvature() const { return k_; }
  /// the total area at the last evaluation
  double area() const { return area_; }
  /// evaluates the metric at `u` (flipping to Delaunay with flips on): the curvature, the
  /// triangles; false if a face is not a valid triangle (for the tests of the Jacobian)
  bool evaluate_at(const std::vector<double>& u) { return evaluate(u); }
  /// dk/du over the unknowns at the last evaluation (lower triangle)
  void jacobian(Matrix& H) const { assemble(H); }
  /// the unknown of vertex `v`, or -1 (a SCALE vertex)
  int unknown(Index v) const { return unknown_[v]; }

private:
  /// the lengths at `u` (after the flips to Delaunay, with flips on), the curvature and the
  /// triangles; false (bad_face_ set) if a face is not a valid triangle of G
  bool evaluate(const std::vector<double>& u)
  {
    using std::exp;
    ++evaluations_;
    const std::size_t ne = T_.number_of_edges(), nf = T_.number_of_faces(), nv = T_.number_of_vertices();
    l_.resize(ne);
    for(Index e = 0; e < Index(ne); ++e) {
      const Index h = T_.edge_halfedge(e);
      l_[e] = G::length_from_ptolemy(exp(0.5 * (u[T_.origin(h)] + u[T_.target(h)])) * p0_[e]);
    }
    if(settings_.edge_flips) {
      const Flip_rule rule = G::kind == Geometry::HYPERBOLIC ? Flip_rule::HYPERBOLIC_PTOLEMY : Flip_rule::PTOLEMY;
      bool finite = true;
      for(Index e = 0; e < Index(ne); ++e) finite = finite && l_[e] > 0 && std::isfinite(l_[e]);
      if(finite) {
        // (a flip cap or a flip refused leaves a valid, not quite Delaunay triangulation: the
        // curvature below is still that of the metric)
        flip_to_delaunay_impl(T_, l_, 0, rule, [](Index) { return false; }, [&](Index e) {
          const Index h = T_.edge_halfedge(e);
          p0_[e] = G::ptolemy_coordinate(l_[e]) * exp(-0.5 * (u[T_.origin(h)] + u[T_.target(h)]));
          input_edge_[e] = Itr::null();
          ++flips_;
          if(T_.is_self_folded_face(Itr::face(h)) || T_.is_self_folded_face(Itr::face(T_.twin(h)))) ++self_folded_flips_;
          if(callbacks_.on_flip) {
            Flip_event ev;
            ev.edge = e;
            ev.from = T_.input_vertex(T_.origin(h));
            ev.to = T_.input_vertex(T_.target(h));
            ev.evaluation = evaluations_;
            callbacks_.on_flip(ev);
          }
        });
      }
    }
    tri_.resize(nf);
    k_.assign(nv, 0.0);
    area_ = 0;
    for(Index v = 0; v < Index(nv); ++v) k_[v] = (T_.is_boundary_vertex(v) ? 1.0 : 2.0) * pi;
    for(Index f = 0; f < Index(nf); ++f) {
      double l[3];
      for(int m = 0; m < 3; ++m) l[m] = l_[T_.edge(Itr::next(3 * f + Index(m)))];
      if(!G::is_valid_triangle(l[0], l[1], l[2]) || !G::triangle(l, tri_[f])) { bad_face_ = std::size_t(f); return false; }
      for(int m = 0; m < 3; ++m) k_[T_.origin(3 * f + Index(m))] -= tri_[f].angle[m];
      area_ += tri_[f].area;
    }
    return true;
  }

  double max_error() const
  {
    double e = 0;
    for(Index v = 0; v < Index(k_.size()); ++v)
      if(unknown_[v] >= 0) e = (std::max)(e, std::abs(k_[v] - target_.value[v]));
    return e;
  }

  double residual_norm() const
  {
    double s = 0;
    for(Index v = 0; v < Index(k_.size()); ++v)
      if(unknown_[v] >= 0) { const double x = k_[v] - target_.value[v]; s += x * x; }
    return std::sqrt(s);
  }

  /// dk/du on the unknowns (lower triangle), from the geometry's blocks: dk_a/du_b = -sum_f J_ab,
  /// plus `shift` on the diagonal
  void assemble(Matrix& H, double shift = 0.0) const
  {
    std::vector<Triplet> trip;
    trip.reserve(9 * T_.number_of_faces());
    for(Index f = 0; f < Index(T_.number_of_faces()); ++f) {
      double l[3];
      Index v[3];
      for(int m = 0; m < 3; ++m) { l[m] = l_[T_.edge(Itr::next(3 * f + Index(m)))]; v[m] = T_.origin(3 * f + Index(m)); }
      Length_derivatives<double> dl;
      for(int m = 0; m < 3; ++m) dl.d[m][0] = dl.d[m][1] = vertex_scaling_derivative(l[m]);
      Face_block<double> J;
      G::angle_block(l, tri_[f], dl, J);
      for(int m = 0; m < 3; ++m) {
        const int a = unknown_[v[m]], b = unknown_[v[(m + 1) % 3]];
        if(a >= 0) trip.emplace_back(a, a, -J.diag[m]);
        if(a >= 0 && b >= 0) trip.emplace_back((std::max)(a, b), (std::min)(a, b), -J.off[m]);
      }
    }
    if(shift != 0) for(int a = 0; a < int(n_); ++a) trip.emplace_back(a, a, shift);
    H.resize(int(n_), int(n_));
    H.setFromTriplets(trip.begin(), trip.end());
  }

  /// d l / d u at either end of an edge of length l: tanh(l/2) (H), tan(l/2) (S)
  static double vertex_scaling_derivative(double l)
  {
    return G::curvature < 0 ? std::tanh(0.5 * l) : std::tan(0.5 * l);
  }

  void fill_state(Flow_state& st, std::size_t it, double step, const std::vector<double>& u, double error)
  {
    st.triangulation = &T_;
    st.iteration = it;
    st.step = step;
    st.max_curvature_error = error;
    st.u = &u;
    st.lengths = &l_;
    st.curvature = &k_;
  }

  void report(std::size_t it, double step, const std::vector<double>& u, double error,
              const std::function<void(const Flow_state&)>& f)
  {
    if(!f) return;
    Flow_state st;
    fill_state(st, it, step, u, error);
    f(st);
  }

  Itr T_;
  const Flow_target& target_;
  Flow_settings settings_;
  const Flow_callbacks& callbacks_;
  std::vector<double> p0_;         // base Ptolemy coordinates, per edge of T_
  std::vector<Index> input_edge_;  // per edge of T_: the input edge, or null (flipped)
  std::vector<int> unknown_;       // per vertex: its unknown, or -1 (SCALE)
  std::size_t n_ = 0;              // unknowns
  std::vector<double> l_, k_;
  std::vector<Triangle<double> > tri_;
  double area_ = 0;
  std::size_t flips_ = 0, self_folded_flips_ = 0, evaluations_ = 0, bad_face_ = 0;
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_FLOW_CURVED_VERTEX_SCALING_FLOW_H
