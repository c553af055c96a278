// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_CYCLIC_BOUNDARY_H
#define CGAL_RICCI_FLOW_INTERNAL_CYCLIC_BOUNDARY_H

// The boundary condition of the discrete Riemann map: the boundary vertices of a disk lie on a
// circle. For the boundary segment lengths l_e (the Euclidean distance along the boundary between
// consecutive boundary vertices: the boundary edge, or on a flipped symmetric double the mirror
// segment through its kite, see the flow) the circle's radius R solves
//   sum_e 2 beta_e = 2 pi,   beta_e = arcsin(l_e / 2R)   (half the central angle of segment e),
// and the curvature (turning angle) the boundary vertex v must reach is psi_v = beta_{e-} + beta_{e+}
// (its two boundary segments). With lambda_e = log l_e and rho = log R,
//   d beta_e = c_e (d lambda_e - d rho),   c_e = x_e / sqrt(1 - x_e^2),   x_e = l_e / 2R,
// and the constraint gives d rho = sum_e c_e d lambda_e / sum_e c_e. With d lambda_e = g_e . du,
// b_e = 1_a + 1_b (the segment's end vertices) and C = sum_e c_e b_e, G = sum_e c_e g_e,
//   D psi = sum_e c_e b_e g_e^T - C G^T / sum_e c_e.
// When every segment is an edge ab, vertex scaling gives g_e = b_e / 2, G = C / 2, and
//   D psi = 1/2 sum_e c_e b_e b_e^T - 1/2 C C^T / sum_e c_e,
// symmetric and positive semidefinite (a weighted covariance), with D psi . 1 = 0 (scale
// invariance). The Newton matrix of the Riemann map is H - D psi: a sparse part
// (H - 1/2 sum c_e b_e b_e^T, in the pattern of H) plus the rank-one term w w^T,
// w = C / sqrt(2 sum c_e). A segment through a kite also depends on the kite's third vertex
// class, and D psi is no longer symmetric (the flow then solves with GMRES). Only the branch
// where the circle's centre is inside the polygon (every x_e < 1 with the arcsin branch) is
// handled; the other is reported as invalid.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// The boundary rule, in the number type `FT` (`double`, or an extended-precision type of
/// internal/extended_precision.h)
template <class FT>
class Cyclic_boundary_t
{
public:
  typedef Intrinsic_triangulation::Index Index;

  /// the boundary loop of the disk `itr` (its first boundary loop); edge(j) is the boundary edge
  /// of `itr` from vertex(j) to vertex(j+1)
  void init(const Intrinsic_triangulation& itr)
  {
    const std::vector<std::vector<Index> > loops = itr.boundary_loops();
    halfedge_ = loops.empty() ? std::vector<Index>() : loops[0];
    const std::size_t m = halfedge_.size();
    edge_.resize(m); vertex_.resize(m);
    for(std::size_t j = 0; j < m; ++j) { edge_[j] = itr.edge(halfedge_[j]); vertex_[j] = itr.origin(halfedge_[j]); }
    position_.assign(itr.number_of_vertices(), -1);
    for(std::size_t j = 0; j < m; ++j) position_[vertex_[j]] = int(j);
    x_.resize(m); c_.resize(m); beta_.resize(m); psi_.resize(m);
  }

  /// solves for R at the boundary segment lengths `lengths` (`lengths[j]` from vertex(j) to
  /// vertex(j+1)); false if the boundary polygon has no circumscribed circle around it with its
  /// centre inside
  bool update(const std::vector<FT>& lengths)
  {
    using std::asin; using std::sqrt; using std::exp; using std::isfinite;
    const std::size_t m = edge_.size();
    if(m < 3 || lengths.size() != m) return false;
    FT lmax = 0, total = 0;
    for(std::size_t j = 0; j < m; ++j) {
      const FT l = lengths[j];
      if(!(l > 0) || !isfinite(l)) return false;
      lmax = (std::max)(lmax, l); total += l;
    }
    if(!(lmax < 0.5 * total)) return false;
    // g(R) = sum arcsin(l_e / 2R) - pi is decreasing; g(lmax/2) >= 0 is needed (centre inside)
    auto g = [&](FT R) {
      FT s = 0;
      for(std::size_t j = 0; j < m; ++j) s += asin((std::min)(FT(1), lengths[j] / (2 * R)));
      return s - pi();
    };
    FT lo = 0.5 * lmax, hi = 0.25 * total; // g(lo) >= 0 >= g(hi) (arcsin x <= pi x / 2)
    if(!(g(lo) >= 0)) return false;
    // safeguarded Newton in rho = log R on [lo, hi], to 4e-16 relative in double (scaled by the
    // machine epsilon of FT)
    const FT tol = FT(Tolerances::circle_radius_tolerance) * (std::numeric_limits<FT>::epsilon() / std::numeric_limits<double>::epsilon());
    FT R = (std::max)(lo, (std::min)(hi, total / (2 * pi())));
    for(int it = 0; it < Tolerances::circle_radius_max_iterations; ++it) {
      const FT gr = g(R);
      if(gr > 0) lo = R; else hi = R;
      if(gr == 0 || (hi - lo) <= tol * hi) break;
      FT dg = 0; // dg/drho = - sum c_e
      for(std::size_t j = 0; j < m; ++j) {
        const FT x = (std::min)(FT(1), lengths[j] / (2 * R));
        dg -= x / sqrt((std::max)(FT(Tolerances::circle_radius_tiny), 1 - x * x));
      }
      FT next = R * exp(-gr / dg);
      if(!(next > lo && next < hi) || !isfinite(next)) next = 0.5 * (lo + hi);
      if(next == R) break;
      R = next;
    }
    R_ = R;
    sum_c_ = 0;
    for(std::size_t j = 0; j < m; ++j) {
      const FT x = lengths[j] / (2 * R);
      if(!(x < 1)) return false; // the longest edge is (numerically) a diameter
      x_[j] = x;
      beta_[j] = asin(x);
      c_[j] = x / sqrt(1 - x * x);
      sum_c_ += c_[j];
    }
    for(std::size_t j = 0; j < m; ++j) psi_[j] = beta_[j] + beta_[(j + m - 1) % m];
    return isfinite(sum_c_);
  }

  std::size_t size() const { return edge_.size(); }                  ///< boundary vertices (= edges)
  Index vertex(std::size_t j) const { return vertex_[j]; }           ///< j-th boundary vertex
  Index halfedge(std::size_t j) const { return halfedge_[j]; }       ///< from vertex(j) to vertex(j+1)
  Index edge(std::size_t j) const { return edge_[j]; }               ///< edge of halfedge(j)
  int position(Index v) const { return position_[v]; }               ///< j with vertex(j) == v, or -1
  FT radius() const { return R_; }                                   ///< R
  FT c(std::size_t j) const { return c_[j]; }                        ///< c of edge j
  FT sum_c() const { return sum_c_; }                                ///< sum of the c_e
  /// the curvature the boundary vertex at position j must reach
  FT psi(std::size_t j) const { return psi_[j]; }
  /// C_v = sum of c_e over the two boundary edges at position j
  FT C(std::size_t j) const { return c_[j] + c_[(j + size() - 1) % size()]; }

  static FT pi() { return pi_of<FT>(); }

private:
  std::vector<Index> halfedge_, edge_, vertex_;
  std::vector<int> position_;
  std::vector<FT> x_, c_, beta_, psi_;
  FT R_ = 0, sum_c_ = 0;
};

typedef Cyclic_boundary_t<double> Cyclic_boundary;

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_CYCLIC_BOUNDARY_H
