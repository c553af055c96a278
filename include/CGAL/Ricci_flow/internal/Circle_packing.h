// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_CIRCLE_PACKING_H
#define CGAL_RICCI_FLOW_INTERNAL_CIRCLE_PACKING_H

// The conformal structure of the circle-packing schemes of the unified Euclidean flow
// (Conformal_scheme.h): per vertex the initial radius r0 and the sign eps, per edge eta, so that
// l_ij^2 = eps r_i^2 + eps r_j^2 + 2 eta_ij r_i r_j with r_i = r0_i exp(u_i); the initial length
// deviation; Thurston's single-vertex feasibility conditions for the targets.

#include <CGAL/Ricci_flow/Conformal_scheme.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the conformal structure of a circle-packing scheme on a triangulation
struct Circle_packing
{
  Conformal_scheme scheme = Conformal_scheme::THURSTON;
  double epsilon = 1;                 ///< +1 (real circles) or -1 (virtual radius)
  std::vector<double> radius;         ///< r0 per vertex (the radius at u = 0)
  std::vector<double> eta;            ///< per edge
  std::size_t clamped_edges = 0;      ///< Thurston: edges whose cos Phi was clamped into [0, 1]

  /// the squared length of edge e = ij at the radii r_i, r_j
  double squared_length(double ri, double rj, std::size_t e) const
  { return epsilon * (ri * ri + rj * rj) + 2 * eta[e] * ri * rj; }
};

/// the smallest tangency radius (l_ij + l_ik - l_jk)/2 over the faces (i, j, k) at every vertex i
inline std::vector<double> smallest_tangency_radii(const Intrinsic_triangulation& itr)
{
  typedef Intrinsic_triangulation Itr;
  std::vector<double> r(itr.number_of_vertices(), std::numeric_limits<double>::infinity());
  for(Itr::Index c = 0; c < Itr::Index(itr.number_of_halfedges()); ++c) {
    const double t = 0.5 * (itr.length(itr.edge(c)) + itr.length(itr.edge(Itr::prev(c))) - itr.length(itr.edge(Itr::next(c))));
    double& rv = r[itr.origin(c)];
    rv = (std::min)(rv, t);
  }
  return r;
}

/// builds the conformal structure of `scheme` (not `VERTEX_SCALING`) from the lengths of `itr`;
/// `s` is Thurston's radius factor. false if a radius is not positive (a degenerate face).
inline bool make_circle_packing(const Intrinsic_triangulation& itr, Conformal_scheme scheme, double s, Circle_packing& cp)
{
  typedef Intrinsic_triangulation Itr;
  const std::size_t nv = itr.number_of_vertices(), ne = itr.number_of_edges();
  cp = Circle_packing();
  cp.scheme = scheme;
  cp.epsilon = scheme == Conformal_scheme::VIRTUAL_RADIUS ? -1.0 : 1.0;
  switch(scheme) {
  case Conformal_scheme::THURSTON:
  case Conformal_scheme::TANGENTIAL:
    cp.radius = smallest_tangency_radii(itr);
    if(scheme == Conformal_scheme::THURSTON) for(double& r : cp.radius) r *= s;
    break;
  case Conformal_scheme::INVERSIVE_DISTANCE:
    cp.radius.assign(nv, std::numeric_limits<double>::infinity());
    for(Itr::Index h = 0; h < Itr::Index(itr.number_of_halfedges()); ++h) {
      const double l = itr.length(itr.edge(h)) / 3;
      cp.radius[itr.origin(h)] = (std::min)(cp.radius[itr.origin(h)], l);
      cp.radius[itr.target(h)] = (std::min)(cp.radius[itr.target(h)], l);
    }
    break;
  case Conformal_scheme::VIRTUAL_RADIUS: {
    double mean = 0;
    for(std::size_t e = 0; e < ne; ++e) mean += itr.length(Itr::Index(e));
    cp.radius.assign(nv, ne > 0 ? mean / double(ne) : 1.0);
    break;
  }
  case Conformal_scheme::VERTEX_SCALING:
    return false;
  }
  for(double r : cp.radius) if(!(r > 0 && r < HUGE_VAL)) return false;
  cp.eta.resize(ne);
  for(std::size_t e = 0; e < ne; ++e) {
    const Itr::Index h = itr.edge_halfedge(Itr::Index(e));
    const double ri = cp.radius[itr.origin(h)], rj = cp.radius[itr.target(h)], l = itr.length(Itr::Index(e));
    // the inverse of the length formula: eta = (l^2 - eps (r_i^2 + r_j^2)) / (2 r_i r_j)
    const double eta = (l * l - cp.epsilon * (ri * ri + rj * rj)) / (2 * ri * rj);
    if(scheme == Conformal_scheme::TANGENTIAL) {
      cp.eta[e] = 1.0;
    } else if(scheme == Conformal_scheme::THURSTON) {
      // cos Phi clamped into [0, 1], i.e. Phi into [0, pi/2]; a change above round-off counts
      const double c = (std::min)(1.0, (std::max)(0.0, eta));
      if(std::abs(c - eta) > Tolerances::thurston_clamp_count) ++cp.clamped_edges;
      cp.eta[e] = c;
    } else {
      cp.eta[e] = eta;
    }
  }
  return true;
}

/// The angles of a face of a Thurston-type packing (eta in [0, 1] on its three edges) from its
/// radii, without the cancellation of the triangle-inequality margins that rounded lengths suffer
/// when one circle is much smaller than its neighbours. Corner k has radius r[k], l[k] is the
/// length of the edge opposite corner k (from `Circle_packing::squared_length`) and eta[k] that
/// edge's coefficient. With corner k of radius R and the others p, q:
///   (l_p + l_q)^2 - l_k^2 = 2 R^2 + 2 eta_p R r_q + 2 eta_q R r_p + 2 (1 - eta_k) r_p r_q
///                           + 2 (l_p^2 l_q^2 - r_p^2 r_q^2) / (l_p l_q + r_p r_q),
///   l_p^2 l_q^2 - r_p^2 r_q^2 = (R^2 + 2 eta_p R r_q)(R^2 + r_p^2 + 2 eta_q R r_p) + r_q^2 (R^2 + 2 eta_q R r_p),
/// sums of non-negative terms, so the margins d_k = l_p + l_q - l_k are positive and accurate to a
/// few ulps whenever the radii are positive: the triangle inequality of these schemes holds
/// exactly (Thurston), and no exact test is needed. false if a radius is not positive and finite.
inline bool packing_triangle_angles(const double r[3], const double eta[3], const double l[3], Euclidean_triangle_angles& out)
{
  for(int k = 0; k < 3; ++k) if(!(r[k] > 0 && r[k] < HUGE_VAL) || !(l[k] > 0 && l[k] < HUGE_VAL)) return false;
  const double sum = l[0] + l[1] + l[2];
  double d[3];
  for(int k = 0; k < 3; ++k) {
    const int p = (k + 1) % 3, q = (k + 2) % 3;
    const double R = r[k], rp = r[p], rq = r[q];
    const double prod = (R * R + 2 * eta[p] * R * rq) * (R * R + rp * rp + 2 * eta[q] * R * rp) + rq * rq * (R * R + 2 * eta[q] * R * rp);
    const double num = 2 * R * R + 2 * eta[p] * R * rq + 2 * eta[q] * R * rp + 2 * (1 - eta[k]) * rp * rq +
                       2 * prod / (l[p] * l[q] + rp * rq);
    d[k] = num / sum;
  }
  if(!(d[0] > 0 && d[1] > 0 && d[2] > 0)) return false;
  out.four_area = std::sqrt(sum * d[0] * d[1] * d[2]);
  if(!(out.four_area > 0)) return false;
  for(int t = 0; t < 3; ++t) {
    const int u = (t + 1) % 3, v = (t + 2) % 3;
    out.angle[t] = 2.0 * std::atan2(std::sqrt(d[u] * d[v]), std::sqrt(sum * d[t]));
    out.cot[t] = (l[u] * l[u] + l[v] * l[v] - l[t] * l[t]) / out.four_area;
  }
  return true;
}

/// max over edges of |l_ij(u = 0) - l0_ij| / l0_ij, l0 the lengths of `itr`
inline double initial_length_deviation(const Intrinsic_triangulation& itr, const Circle_packing& cp)
{
  typedef Intrinsic_triangulation Itr;
  double d = 0;
  for(std::size_t e = 0; e < itr.number_of_edges(); ++e) {
    const Itr::Index h = itr.edge_halfedge(Itr::Index(e));
    const double l0 = itr.length(Itr::Index(e));
    const double l2 = cp.squared_length(cp.radius[itr.origin(h)], cp.radius[itr.target(h)], e);
    const double dev = l2 > 0 ? std::abs(std::sqrt(l2) - l0) / l0 : std::numeric_limits<double>::infinity();
    if(!(dev <= d)) d = dev;
  }
  return d;
}

/// the sum over the faces at v of (pi - Phi_opp), Phi_opp = acos(eta) of the face's edge opposite
/// v: the angle sum at v in the limit r_v -> 0 (Thurston-type packings only, eta in [0, 1])
inline std::vector<double> limit_angle_sums(const Intrinsic_triangulation& itr, const Circle_packing& cp)
{
  typedef Intrinsic_triangulation Itr;
  const double pi = pi_of<double>();
  std::vector<double> s(itr.number_of_vertices(), 0.0);
  for(Itr::Index c = 0; c < Itr::Index(itr.number_of_halfedges()); ++c)
    s[itr.origin(c)] += pi - std::acos((std::min)(1.0, (std::max)(-1.0, cp.eta[itr.edge(Itr::next(c))])));
  return s;
}

/// Thurston's single-vertex conditions on the curvature targets: interior
/// 2 pi - sum_f (pi - Phi_opp) < k_v < 2 pi, boundary pi - sum_f (pi - Phi_opp) < k_v < pi.
/// They are necessary (the angle sum at v lies strictly between 0, as r_v -> infinity, and
/// sum_f (pi - Phi_opp), as r_v -> 0, whatever the other radii), not sufficient.
/// Returns `Status::OK` or `Status::TARGET_NOT_FEASIBLE` with `message` naming the first failing vertex.
inline Status check_thurston_feasibility(const Intrinsic_triangulation& itr, const Flow_target& target,
                                         const Circle_packing& cp, std::string& message)
{
  const double pi = pi_of<double>();
  const std::vector<double> s = limit_angle_sums(itr, cp);
  for(std::size_t v = 0; v < itr.number_of_vertices(); ++v) {
    if(target.kind[v] != Flow_target::Kind::CURVATURE) continue;
    const bool boundary = itr.is_boundary_vertex(Intrinsic_triangulation::Index(v));
    const double top = boundary ? pi : 2 * pi, low = top - s[v], k = target.value[v];
    if(k > low && k < top) continue;
    message = std::string(status_message(Status::TARGET_NOT_FEASIBLE)) + " (vertex " + std::to_string(v) +
              " (input vertex " + std::to_string(itr.input_vertex(Intrinsic_triangulation::Index(v))) + "), " +
              (boundary ? "boundary" : "interior") + ": target " + std::to_string(k) + " outside (" +
              std::to_string(low) + ", " + std::to_string(top) + "), the curvatures its circles can reach)";
    return Status::TARGET_NOT_FEASIBLE;
  }
  return Status::OK;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_CIRCLE_PACKING_H
