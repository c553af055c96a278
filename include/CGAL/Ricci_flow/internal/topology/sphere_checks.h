// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_SPHERE_CHECKS_H
#define CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_SPHERE_CHECKS_H

// Injectivity of a triangulation drawn on the unit sphere. A face (a, b, c) is positively oriented
// on the sphere when det[a, b, c] > 0 (the origin on the inner side of its plane), decided exactly
// on the double coordinates (Epick's filtered orientation). A closed surface all of whose faces
// are positive is a branched covering of the sphere of degree d, and the spherical areas sum to
// 4 pi d; with d = 1 it has no branch point (Riemann-Hurwitz), so it is a homeomorphism.

#include <CGAL/Ricci_flow/internal/constants.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

struct Sphere_check
{
  std::size_t inverted = 0; ///< faces with det[a, b, c] <= 0 (exact)
  double degree = 0;        ///< sum of the signed spherical areas over 4 pi
};

/// the signed area of the spherical triangle (a, b, c) (Van Oosterom and Strackee:
/// tan(E/2) = det[a, b, c] / (1 + a.b + b.c + c.a) for unit vectors)
inline double spherical_triangle_area(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c)
{
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  auto dot = [](const std::array<double, 3>& p, const std::array<double, 3>& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; };
  return 2 * std::atan2(det, 1 + dot(a, b) + dot(b, c) + dot(c, a));
}

template <class Index>
Sphere_check check_on_sphere(const std::vector<std::array<double, 3> >& x, const std::vector<std::array<Index, 3> >& faces)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  const K::Point_3 o(0, 0, 0);
  Sphere_check r;
  double area = 0;
  for(const std::array<Index, 3>& f : faces) {
    const std::array<double, 3>& a = x[f[0]], &b = x[f[1]], &c = x[f[2]];
    if(CGAL::orientation(o, K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]), K::Point_3(c[0], c[1], c[2])) != CGAL::POSITIVE)
      ++r.inverted;
    area += spherical_triangle_area(a, b, c);
  }
  r.degree = area / (4 * pi);
  return r;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_SPHERE_CHECKS_H
