// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_EUCLIDEAN_TRIANGLE_H
#define CGAL_RICCI_FLOW_INTERNAL_EUCLIDEAN_TRIANGLE_H

// Angles and cotangents of a Euclidean triangle from its side lengths, numerically stable for
// needles and caps (Kahan's ordering of the Heron factors; half-angle arctangent, no acos).

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// Angles and cotangents of a triangle; index k refers to the corner opposite side l[k]. `FT` is
/// `double` or an extended-precision type (internal/extended_precision.h).
template <class FT>
struct Euclidean_triangle_angles_t
{
  FT angle[3];
  FT cot[3];
  FT four_area; // 4A = sqrt(16 A^2)
};
typedef Euclidean_triangle_angles_t<double> Euclidean_triangle_angles;

/// angles and cotangents of the triangle with sides `l`; false if the (rounded) Heron factors
/// are not all positive
template <class FT>
bool euclidean_triangle_angles(const FT l[3], Euclidean_triangle_angles_t<FT>& out)
{
  using std::sqrt;
  using std::atan2;
  // sort indices by length, descending: l[i0] >= l[i1] >= l[i2]
  int i0 = 0, i1 = 1, i2 = 2;
  if(l[i0] < l[i1]) std::swap(i0, i1);
  if(l[i1] < l[i2]) std::swap(i1, i2);
  if(l[i0] < l[i1]) std::swap(i0, i1);
  const FT x = l[i0], y = l[i1], z = l[i2];
  // Kahan: each factor accurate to a few ulps
  const FT sum = x + (y + z);
  FT d[3];
  d[i0] = z - (x - y); // y + z - x
  d[i1] = z + (x - y); // x + z - y
  d[i2] = x + (y - z); // x + y - z
  if(!(d[0] > 0 && d[1] > 0 && d[2] > 0)) return false;
  const FT prod = sum * d[0] * d[1] * d[2];
  out.four_area = sqrt(prod);
  for(int t = 0; t < 3; ++t) {
    const int u = (t + 1) % 3, v = (t + 2) % 3;
    out.angle[t] = FT(2) * atan2(sqrt(d[u] * d[v]), sqrt(sum * d[t]));
    out.cot[t] = (l[u] * l[u] + l[v] * l[v] - l[t] * l[t]) / out.four_area;
  }
  return true;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_EUCLIDEAN_TRIANGLE_H
