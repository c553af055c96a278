// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_FLOW_H
#define CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_FLOW_H

// Newton's method and the linearly implicit gradient flow for Euclidean vertex scaling.
// Instantiated once: it depends on neither the input mesh type nor the visitor type.

#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/internal/Vertex_scaling_metric.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

class Vertex_scaling_flow
{
public:
  typedef Intrinsic_triangulation::Index Index;

  Vertex_scaling_flow(const Intrinsic_triangulation& itr, const Flow_target& target,
                      const Flow_settings& settings, const Flow_callbacks& callbacks)
    : itr_(itr), target_(target), settings_(settings), callbacks_(callbacks), metric_(itr)
  {}

  Flow_result run(std::vector<double>& u)
  {
    start_ = std::chrono::steady_clock::now();
    Flow_result r;
    const std::size_t nv = itr_.number_of_vertices();
    if(u.size() != nv) u.assign(nv, 0.0);
    for(std::size_t v = 0; v < nv; ++v)
      if(target_.kind[v] == Flow_target::Kind::SCALE) u[v] = target_.value[v];
    // free vertices: curvature targets, minus one pinned vertex when nothing fixes the scale
    free_index_.assign(nv, -1);
    n_free_ = 0;
    const bool has_scale = target_.number_of_curvature_targets() < nv;
    bool pinned = has_scale || settings_.method == Flow_method::GRADIENT_FLOW;
    for(std::size_t v = 0; v < nv; ++v) {
      if(target_.kind[v] != Flow_target::Kind::CURVATURE) continue;
      if(!pinned) { pinned = true; continue; } // gauge: the first vertex keeps its u
      free_index_[v] = n_free_++;
    }
    if(!metric_.evaluate(u)) return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED, " (at the initial metric)", u);
    r.evaluations = 1;
    double err = error();
    r.max_curvature_error = err;
    notify_start(0, 0.0, err, u);
    if(n_free_ == 0) return finish(r, err <= settings_.accuracy ? Status::OK : Status::NOT_CONVERGED, "", u);
    metric_.build_pattern(free_index_, n_free_, H_);
    if(!solver_.analyze(H_)) return finish(r, Status::SOLVER_FAILED, " (symbolic analysis)", u);
    return settings_.method == Flow_method::NEWTON ? newton(r, u, err) : gradient_flow(r, u, err);
  }

private:
  double error() const
  {
    double e = 0;
    const std::vector<double>& k = metric_.curvature();
    for(std::size_t v = 0; v < k.size(); ++v)
      if(target_.kind[v] == Flow_target::Kind::CURVATURE) {
        const double d = std::abs(k[v] - target_.value[v]);
        if(!(d <= e)) e = d; // NaN propagates
      }
    return e;
  }
  double seconds() const
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  void residual(Eigen::VectorXd& b) const // k_target - k on the free vertices
  {
    b.resize(n_free_);
    const std::vector<double>& k = metric_.curvature();
    for(std::size_t v = 0; v < free_index_.size(); ++v)
      if(free_index_[v] >= 0) b[free_index_[v]] = target_.value[v] - k[v];
  }
  double directional_derivative(const Eigen::VectorXd& d) const // (k - k_target) . d
  {
    double g = 0;
    const std::vector<double>& k = metric_.curvature();
    for(std::size_t v = 0; v < free_index_.size(); ++v)
      if(free_index_[v] >= 0) g += (k[v] - target_.value[v]) * d[free_index_[v]];
    return g;
  }
  void add_step(const std::vector<double>& u, const Eigen::VectorXd& d, double t, std::vector<double>& out) const
  {
    out = u;
    for(std::size_t v = 0; v < free_index_.size(); ++v)
      if(free_index_[v] >= 0) out[v] += t * d[free_index_[v]];
  }

  Flow_result newton(Flow_result& r, std::vector<double>& u, double err)
  {
    Eigen::VectorXd b, d;
    std::vector<double> trial;
    const std::size_t cap = settings_.iteration_cap();
    int blocked = 0; // consecutive iterations whose step was cut short by an invalid face
    while(true) {
      if(err <= settings_.accuracy) return finish(r, Status::OK, "", u);
      if(!std::isfinite(err)) return finish(r, Status::SOLVER_FAILED, " (non-finite curvature)", u);
      if(r.iterations >= cap) return finish(r, Status::NOT_CONVERGED, "", u);
      if(seconds() > settings_.max_seconds) return finish(r, Status::TIME_LIMIT_REACHED, "", u);
      if(blocked >= 5)
        return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED,
                      " (5 consecutive Newton steps were cut below 1e-3 by faces about to degenerate)", u);
      metric_.assemble(H_);
      ++r.factorizations;
      if(!solver_.factorize(H_)) return finish(r, Status::SOLVER_FAILED, " (the Hessian is not positive definite)", u);
      residual(b);
      ++r.linear_solves;
      if(!solver_.solve(b, d)) return finish(r, Status::SOLVER_FAILED, " (non-finite Newton direction)", u);
      const double g0 = -b.dot(d); // directional derivative of the energy at t = 0, < 0
      if(!(g0 < 0)) return finish(r, Status::LINE_SEARCH_FAILED, " (not a descent direction)", u);
      // line search on the directional derivative phi'(t) = (k(u + t d) - k_target) . d:
      // accept when phi'(t) <= 0.5 |phi'(0)|; shrink by a safeguarded secant step otherwise,
      // halve when a face becomes invalid (exact triangle inequality test)
      double t = 1.0;
      bool accepted = false, hit_invalid = false;
      for(int ls = 0; ls < 80 && t > 1e-12; ++ls) {
        add_step(u, d, t, trial);
        ++r.evaluations;
        if(!metric_.evaluate(trial)) { hit_invalid = true; bad_face_ = metric_.first_invalid_face(); t *= 0.5; continue; }
        const double g = directional_derivative(d);
        if(!std::isfinite(g)) { t *= 0.5; continue; }
        if(g <= 0.5 * (-g0)) { accepted = true; break; }
        const double secant = (-g0) / (g - g0); // root of the linear model of phi' on [0, t]
        t *= (std::min)(0.9, (std::max)(0.1, secant));
      }
      if(!accepted) {
        metric_.evaluate(u);
        return finish(r, hit_invalid ? Status::TRIANGLE_INEQUALITY_VIOLATED : Status::LINE_SEARCH_FAILED,
                      hit_invalid ? " (the Newton step leaves the valid metrics)" : "", u);
      }
      u.swap(trial);
      ++r.iterations;
      blocked = (hit_invalid && t < 1e-3) ? blocked + 1 : 0;
      err = error();
      r.max_curvature_error = err;
      if(!notify_iteration(r.iterations, t, err, u)) return finish(r, Status::INTERRUPTED, "", u);
    }
  }

  Flow_result gradient_flow(Flow_result& r, std::vector<double>& u, double err)
  {
    if(!(settings_.time_step > 0) || !std::isfinite(settings_.time_step))
      return finish(r, Status::INVALID_PARAMETER, " (the time step must be positive and finite)", u);
    const double dt = settings_.time_step;
    Eigen::VectorXd b, d;
    std::vector<double> trial;
    const std::size_t cap = settings_.iteration_cap();
    std::size_t since_factor = 10;
    while(true) {
      if(err <= settings_.accuracy) return finish(r, Status::OK, "", u);
      if(!std::isfinite(err)) return finish(r, Status::SOLVER_FAILED, " (non-finite curvature)", u);
      if(r.iterations >= cap) return finish(r, Status::NOT_CONVERGED, "", u);
      if(seconds() > settings_.max_seconds) return finish(r, Status::TIME_LIMIT_REACHED, "", u);
      if(since_factor >= 10) { // (I + dt H) at the current metric, reused for 10 steps
        metric_.assemble(H_, 1.0, dt);
        ++r.factorizations;
        if(!solver_.factorize(H_)) return finish(r, Status::SOLVER_FAILED, " (I + dt H is not positive definite)", u);
        since_factor = 0;
      }
      residual(b);
      b *= dt;
      ++r.linear_solves;
      if(!solver_.solve(b, d)) return finish(r, Status::SOLVER_FAILED, " (non-finite step)", u);
      double t = 1.0;
      bool accepted = false;
      for(int ls = 0; ls < 60; ++ls, t *= 0.5) {
        add_step(u, d, t, trial);
        ++r.evaluations;
        if(metric_.evaluate(trial)) { accepted = true; break; }
        bad_face_ = metric_.first_invalid_face();
        since_factor = 10; // the metric changed a lot: refresh the factor next time
      }
      if(!accepted) { metric_.evaluate(u); return finish(r, Status::TRIANGLE_INEQUALITY_VIOLATED, "", u); }
      u.swap(trial);
      ++r.iterations;
      ++since_factor;
      err = error();
      r.max_curvature_error = err;
      if(!notify_iteration(r.iterations, t * dt, err, u)) return finish(r, Status::INTERRUPTED, "", u);
    }
  }

  Flow_state state(std::size_t it, double step, double err, const std::vector<double>& u) const
  {
    Flow_state s;
    s.iteration = it; s.step = step; s.max_curvature_error = err;
    s.u = &u; s.lengths = &metric_.lengths(); s.curvature = &metric_.curvature();
    return s;
  }
  void notify_start(std::size_t it, double step, double err, const std::vector<double>& u)
  { if(callbacks_.on_start) callbacks_.on_start(state(it, step, err, u)); }
  bool notify_iteration(std::size_t it, double step, double err, const std::vector<double>& u)
  { return !callbacks_.on_iteration || callbacks_.on_iteration(state(it, step, err, u)); }

  Flow_result finish(Flow_result& r, Status s, const std::string& detail, const std::vector<double>&)
  {
    r.status = s;
    r.message = std::string(status_message(s)) + detail;
    const Index bad = metric_.first_invalid_face() != Intrinsic_triangulation::null() ? metric_.first_invalid_face() : bad_face_;
    if(s == Status::TRIANGLE_INEQUALITY_VIOLATED && bad != Intrinsic_triangulation::null())
      r.message += " [input face " + std::to_string(itr_.input_face(bad)) + "]";
    r.seconds = seconds();
    if(callbacks_.on_finish) callbacks_.on_finish(r);
    return r;
  }

public:
  /// the metric at the last accepted u (lengths, angles, curvature)
  const Vertex_scaling_metric& metric() const { return metric_; }

private:
  const Intrinsic_triangulation& itr_;
  const Flow_target& target_;
  Flow_settings settings_;
  const Flow_callbacks& callbacks_;
  Vertex_scaling_metric metric_;
  std::vector<int> free_index_;
  int n_free_ = 0;
  Index bad_face_ = Intrinsic_triangulation::null(); // last face found invalid by a trial step
  Sparse_cholesky::Matrix H_;
  Sparse_cholesky solver_;
  std::chrono::steady_clock::time_point start_;
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_FLOW_H
