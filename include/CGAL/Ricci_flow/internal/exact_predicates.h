// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_EXACT_PREDICATES_H
#define CGAL_RICCI_FLOW_INTERNAL_EXACT_PREDICATES_H

// Exact predicates on double data: an interval filter (CGAL::Interval_nt) with an exact
// rational fallback (CGAL::Gmpq). No kernel is involved, so nothing here depends on Epeck.

#include <CGAL/Ricci_flow/internal/constants.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Gmpq.h>
#include <CGAL/enum.h>

#include <array>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// 16 A^2 = 2(xy + yz + zx) - (x^2 + y^2 + z^2) on squared lengths, generic number type
template <class NT>
NT sixteen_area_squared(const NT& x, const NT& y, const NT& z)
{
  return NT(2) * (x * y + y * z + z * x) - (x * x + y * y + z * z);
}

template <class NT>
NT squared_distance_3(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  const NT dx = NT(p[0]) - NT(q[0]), dy = NT(p[1]) - NT(q[1]), dz = NT(p[2]) - NT(q[2]);
  return dx * dx + dy * dy + dz * dz;
}

inline CGAL::Sign sign_of(const CGAL::Gmpq& q) { return CGAL::Sign(q.sign()); }

/// exact sign of 16A^2 of the triangle (p, q, r), squared lengths computed exactly from the
/// coordinates (it is >= 0; zero exactly when the points are collinear)
inline CGAL::Sign sign_of_sixteen_area_squared(const std::array<double, 3>& p,
                                               const std::array<double, 3>& q,
                                               const std::array<double, 3>& r)
{
  {
    CGAL::Protect_FPU_rounding<true> guard;
    typedef CGAL::Interval_nt<false> I;
    const I a = squared_distance_3<I>(q, r), b = squared_distance_3<I>(r, p), c = squared_distance_3<I>(p, q);
    const I s = sixteen_area_squared(a, b, c);
    if(s.inf() > 0) return CGAL::POSITIVE;
    if(s.sup() < 0) return CGAL::NEGATIVE;
  }
  typedef CGAL::Gmpq Q;
  const Q a = squared_distance_3<Q>(q, r), b = squared_distance_3<Q>(r, p), c = squared_distance_3<Q>(p, q);
  return sign_of(sixteen_area_squared(a, b, c));
}

/// exact sign of 16A^2 for a triangle with side lengths (a, b, c) given as doubles (their squares
/// are formed exactly): POSITIVE iff the three strict triangle inequalities hold
inline CGAL::Sign sign_of_sixteen_area_squared(double a, double b, double c)
{
  {
    CGAL::Protect_FPU_rounding<true> guard;
    typedef CGAL::Interval_nt<false> I;
    const I x = I(a) * I(a), y = I(b) * I(b), z = I(c) * I(c);
    const I s = sixteen_area_squared(x, y, z);
    if(s.inf() > 0) return CGAL::POSITIVE;
    if(s.sup() < 0) return CGAL::NEGATIVE;
  }
  typedef CGAL::Gmpq Q;
  const Q x = Q(a) * Q(a), y = Q(b) * Q(b), z = Q(c) * Q(c);
  return sign_of(sixteen_area_squared(x, y, z));
}

/// true iff (a, b, c) are positive finite lengths of a non-degenerate Euclidean triangle (exact)
inline bool is_valid_euclidean_triangle(double a, double b, double c)
{
  if(!(a > 0 && b > 0 && c > 0)) return false;               // also rejects NaN
  if(!(a < HUGE_VAL && b < HUGE_VAL && c < HUGE_VAL)) return false;
  // fast accept with a safe margin: the strict inequalities with relative slack 1e-10
  // imply 16A^2 > 0; the exact test handles everything else
  const double s = a + b + c;
  const double m = Tolerances::fast_accept_margin_double;
  if(a < (b + c) - m * s && b < (c + a) - m * s && c < (a + b) - m * s) return true;
  return sign_of_sixteen_area_squared(a, b, c) == CGAL::POSITIVE;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_EXACT_PREDICATES_H
