// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_MOBIUS_NORMALIZATION_H
#define CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_MOBIUS_NORMALIZATION_H

// The Moebius normalisation of a map to the unit sphere: the conformal barycentre of weighted
// points moved to the origin by a hyperbolic translation of the ball, then a rotation.
//
// For a in the open unit ball, phi_a(x) = (1 - |a|^2)(x - a)/|x - a|^2 - a maps the unit sphere
// onto itself (|phi_a(x)| = 1 when |x| = 1) and is the trace of the hyperbolic isometry of the
// ball that sends a to 0. The weighted barycentre sum w_i phi_a(x_i) vanishes exactly at the
// critical points of E(a) = sum w_i log(|x_i - a|^2 / (1 - |a|^2)), a sum of Busemann functions,
// which is strictly convex along hyperbolic geodesics when no point carries half the weight
// (Hersch's lemma; Douady and Earle's conformal barycentre): the critical point exists and is
// unique. Newton's method runs at the origin after each move: there grad E = -2 c with
// c = sum w_i x_i, and Hess E = 4 (I - sum w_i x_i x_i^T), so the step is
// delta = (I - M)^-1 c / 2 (sum w_i = 1), the points are moved by phi_delta, and it repeats.

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

typedef std::array<double, 3> Point3;

/// phi_a(x) for |x| = 1 (see above), renormalised to the unit sphere against round-off
inline Point3 ball_translation(const Point3& a, const Point3& x)
{
  const double aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  const double d[3] = {x[0] - a[0], x[1] - a[1], x[2] - a[2]};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  Point3 y;
  for(int k = 0; k < 3; ++k) y[std::size_t(k)] = (1 - aa) * d[k] / dd - a[std::size_t(k)];
  const double n = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  for(double& c : y) c /= n;
  return y;
}

struct Mobius_normalization_report
{
  std::size_t iterations = 0;
  double residual = 0;   ///< |sum w_i x_i| at the end (sum w_i = 1)
  bool converged = false;
};

/// moves `points` (on the unit sphere) by hyperbolic translations until the `weights`-weighted
/// barycentre is at the origin (relative residual `tolerance`)
inline Mobius_normalization_report centre_on_sphere(std::vector<Point3>& points, const std::vector<double>& weights,
                                                     double tolerance = 1e-14, std::size_t max_iterations = 200)
{
  Mobius_normalization_report r;
  double total = 0;
  for(double w : weights) total += w;
  auto moments = [&](Eigen::Vector3d& c, Eigen::Matrix3d& M) {
    c.setZero(); M.setZero();
    for(std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d x(points[i][0], points[i][1], points[i][2]);
      c += (weights[i] / total) * x;
      M += (weights[i] / total) * x * x.transpose();
    }
  };
  Eigen::Vector3d c; Eigen::Matrix3d M;
  for(;;) {
    moments(c, M);
    r.residual = c.norm();
    if(r.residual <= tolerance) { r.converged = true; return r; }
    if(r.iterations >= max_iterations) return r;
    ++r.iterations;
    Eigen::Vector3d delta = 0.5 * (Eigen::Matrix3d::Identity() - M).ldlt().solve(c);
    // stay well inside the ball: the step is a hyperbolic translation by 2 artanh |delta|
    const double cap = 0.5;
    if(!(delta.norm() <= cap)) delta *= cap / delta.norm();
    const Point3 a = {{delta[0], delta[1], delta[2]}};
    for(Point3& p : points) p = ball_translation(a, p);
  }
}

/// the rotation that takes the weighted principal axes of `points` (centred at 0) to those of
/// `reference` (weighted, about its weighted centre): axes by decreasing second moment, each
/// sign chosen so that the two projections correlate positively, the third axis the cross
/// product of the first two (a proper rotation). Applied to `points`.
inline void align_principal_axes(std::vector<Point3>& points, const std::vector<Point3>& reference, const std::vector<double>& weights)
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double total = 0;
  for(std::size_t i = 0; i < reference.size(); ++i) {
    centre += weights[i] * Eigen::Vector3d(reference[i][0], reference[i][1], reference[i][2]);
    total += weights[i];
  }
  centre /= total;
  Eigen::Matrix3d Cr = Eigen::Matrix3d::Zero(), Cs = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(reference[i][0], reference[i][1], reference[i][2]) - centre;
    const Eigen::Vector3d s(points[i][0], points[i][1], points[i][2]);
    Cr += weights[i] * p * p.transpose();
    Cs += weights[i] * s * s.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> er(Cr), es(Cs);
  Eigen::Matrix3d E, F; // columns: axes, decreasing moment
  for(int k = 0; k < 3; ++k) { E.col(k) = er.eigenvectors().col(2 - k); F.col(k) = es.eigenvectors().col(2 - k); }
  for(int k = 0; k < 2; ++k) {
    double corr = 0;
    for(std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d p = Eigen::Vector3d(reference[i][0], reference[i][1], reference[i][2]) - centre;
      corr += weights[i] * E.col(k).dot(p) * F.col(k).dot(Eigen::Vector3d(points[i][0], points[i][1], points[i][2]));
    }
    if(corr < 0) F.col(k) = -F.col(k);
  }
  E.col(2) = E.col(0).cross(E.col(1));
  F.col(2) = F.col(0).cross(F.col(1));
  const Eigen::Matrix3d R = E * F.transpose();
  for(Point3& q : points) {
    const Eigen::Vector3d y = R * Eigen::Vector3d(q[0], q[1], q[2]);
    q = {{y[0], y[1], y[2]}};
  }
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_MOBIUS_NORMALIZATION_H
