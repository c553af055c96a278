// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SOLVE_KRYLOV_H
#define CGAL_RICCI_FLOW_INTERNAL_SOLVE_KRYLOV_H

// The Krylov solvers of Newton's inner systems as free templates: preconditioned conjugate
// gradients (symmetric positive definite operators), preconditioned MINRES (symmetric, possibly
// indefinite: the Riemann map) and right-preconditioned restarted GMRES (non-symmetric: the
// Riemann map on the symmetric double with kites). Each takes
//   Operator:       void operator()(const Vector& x, Vector& y) const;   y = J x
//   Preconditioner: bool operator()(const Vector& r, Vector& z);          z = M^-1 r (false: failed)
// and returns what it did (`Krylov_outcome`); the caller sums the counters. The loops are the
// flow's own, expression for expression, so the iterates are those it always computed.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// what a Krylov solve did
struct Krylov_outcome
{
  bool converged = false;                ///< the tolerance was reached with finite iterates
  int iterations = 0;                    ///< inner iterations
  std::size_t preconditioner_solves = 0; ///< calls of the preconditioner (triangular solves with a factor)
};

/// one preconditioner application, counted
template <class Preconditioner, class Vector>
bool precondition(Preconditioner& M, Krylov_outcome& o, const Vector& r, Vector& z)
{
  ++o.preconditioner_solves;
  return M(r, z);
}

/// preconditioned conjugate gradients on J d = b to ||b - J d|| <= tol ||b||, starting from
/// M^-1 b; not converged if it needs more than `max_it` inner iterations or meets a non-positive
/// curvature
template <class Operator, class Preconditioner, class Vector>
Krylov_outcome pcg(const Operator& A, Preconditioner& M, const Vector& b, Vector& x, double tol, int max_it)
{
  Krylov_outcome o;
  int& its = o.iterations;
  if(!precondition(M, o, b, x)) return o;
  const double target = tol * b.norm();
  Vector res, z, p, q;
  A(x, q);
  res = b - q;
  if(!(res.norm() > target)) { o.converged = res.allFinite(); return o; }
  if(!precondition(M, o, res, z)) return o;
  p = z;
  double rz = res.dot(z);
  for(; its < max_it; ) {
    ++its;
    A(p, q);
    const double pq = p.dot(q);
    if(!(pq > 0)) return o;
    const double alpha = rz / pq;
    x += alpha * p;
    res -= alpha * q;
    if(!(res.norm() > target)) { o.converged = x.allFinite(); return o; }
    if(!precondition(M, o, res, z)) return o;
    const double rz_new = res.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  return o;
}

/// preconditioned MINRES (symmetric, possibly indefinite operator; positive definite
/// preconditioner) on J x = b, to a preconditioned residual <= tol times the initial one
template <class Operator, class Preconditioner, class Vector>
Krylov_outcome minres(const Operator& A, Preconditioner& M, const Vector& b, Vector& x, double tol, int max_it)
{
  Krylov_outcome o;
  int& its = o.iterations;
  const Eigen::Index n = b.size();
  x.setZero(n);
  Vector v_prev = Vector::Zero(n), v = b, z, z_next, v_next, q;
  Vector w_prev = Vector::Zero(n), w = Vector::Zero(n), w_next;
  if(!precondition(M, o, v, z)) return o;
  double gamma_prev = 1, gamma = std::sqrt(std::max(0.0, z.dot(v)));
  if(!(gamma > 0)) { o.converged = gamma == 0; return o; }
  const double gamma0 = gamma;
  double eta = gamma, s_prev = 0, s = 0, c_prev = 1, c = 1;
  while(its < max_it) {
    ++its;
    z /= gamma;
    A(z, q);
    const double delta = q.dot(z);
    v_next = q - (delta / gamma) * v - (gamma / gamma_prev) * v_prev;
    if(!precondition(M, o, v_next, z_next)) return o;
    const double zv = z_next.dot(v_next);
    if(!(zv >= 0)) return o; // the preconditioner is not positive definite
    const double gamma_next = std::sqrt(zv);
    const double a0 = c * delta - c_prev * s * gamma;
    const double a1 = std::sqrt(a0 * a0 + gamma_next * gamma_next);
    const double a2 = s * delta + c_prev * c * gamma;
    const double a3 = s_prev * gamma;
    if(!(a1 > 0)) return o;
    c_prev = c; s_prev = s;
    c = a0 / a1; s = gamma_next / a1;
    w_next = (z - a3 * w_prev - a2 * w) / a1;
    x += (c * eta) * w_next;
    eta = -s * eta;
    if(!(std::abs(eta) > tol * gamma0)) { o.converged = x.allFinite(); return o; }
    if(!(gamma_next > 0)) { o.converged = x.allFinite(); return o; } // exact solution reached
    v_prev.swap(v); v.swap(v_next);
    z.swap(z_next);
    w_prev.swap(w); w.swap(w_next);
    gamma_prev = gamma; gamma = gamma_next;
  }
  return o;
}

/// right-preconditioned restarted GMRES (non-symmetric operator: a Riemann map with kites;
/// positive definite preconditioner M) on J x = b, to ||b - J x|| <= tol ||b||, restarted after
/// `restart` Arnoldi vectors
template <class Operator, class Preconditioner, class Vector>
Krylov_outcome gmres(const Operator& A, Preconditioner& M, const Vector& b, Vector& x, double tol, int max_it, int restart)
{
  Krylov_outcome o;
  int& its = o.iterations;
  const Eigen::Index n = b.size();
  x.setZero(n);
  const double bnorm = b.norm();
  if(!(bnorm > 0)) { o.converged = bnorm == 0; return o; }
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
      if(!precondition(M, o, V[std::size_t(k)], z)) return o;
      Z.push_back(z);
      A(z, q);
      for(int i = 0; i <= k; ++i) { Hm(i, k) = q.dot(V[std::size_t(i)]); q -= Hm(i, k) * V[std::size_t(i)]; }
      Hm(k + 1, k) = q.norm();
      for(int i = 0; i < k; ++i) { // the earlier rotations
        const double a = Hm(i, k), c = Hm(i + 1, k);
        Hm(i, k) = cs[i] * a + sn[i] * c;
        Hm(i + 1, k) = -sn[i] * a + cs[i] * c;
      }
      const double den = std::hypot(Hm(k, k), Hm(k + 1, k));
      if(!(den > 0) || !std::isfinite(den)) return o;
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
    A(x, q);
    res = b - q;
    beta = res.norm();
    if(!std::isfinite(beta)) return o;
    if(!(beta > target)) { o.converged = x.allFinite(); return o; }
  }
  return o;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SOLVE_KRYLOV_H
