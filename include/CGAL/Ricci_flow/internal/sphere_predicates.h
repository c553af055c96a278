// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SPHERE_PREDICATES_H
#define CGAL_RICCI_FLOW_INTERNAL_SPHERE_PREDICATES_H

// Exact predicates of spherical geometry on double or binary128 data.
//
// - The perimeter test a + b + c < 2 pi of a spherical triangle: a static filter on the rounded
//   sum, then the exact rational sum against an enclosure of 2 pi from MPFR (mpfr_const_pi rounded
//   down and up), refined in precision until it separates. It terminates because the sum is
//   rational and 2 pi is not.
// - The orientation of three points of the unit sphere (vectors of R^3; only their directions
//   matter): the sign of det[p, q, r], positive iff the geodesic triangle p, q, r is
//   counter-clockwise seen from outside. An interval filter, then rationals.

#include <CGAL/Ricci_flow/internal/geometry/exact_conversion.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/enum.h>

#include <mpfr.h>

#include <array>
#include <limits>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// exact comparison of the rational `q` with 2 pi: SMALLER iff q < 2 pi (never EQUAL)
inline CGAL::Comparison_result compare_with_two_pi(const CGAL::Gmpq& q)
{
  for(mpfr_prec_t prec = 128;; prec *= 2) {
    mpfr_t lo, hi;
    mpfr_init2(lo, prec);
    mpfr_init2(hi, prec);
    mpfr_const_pi(lo, MPFR_RNDD);
    mpfr_const_pi(hi, MPFR_RNDU);
    mpfr_mul_2ui(lo, lo, 1, MPFR_RNDD); // exact
    mpfr_mul_2ui(hi, hi, 1, MPFR_RNDU);
    const int below = mpfr_cmp_q(lo, q.mpq()); // sign of lo - q
    const int above = mpfr_cmp_q(hi, q.mpq()); // sign of hi - q
    mpfr_clear(lo);
    mpfr_clear(hi);
    if(below > 0) return CGAL::SMALLER; // q < lo <= 2 pi
    if(above < 0) return CGAL::LARGER;  // q > hi >= 2 pi
  }
}

/// true iff a + b + c < 2 pi, decided exactly on the values of the finite arguments
template <class FT>
bool perimeter_below_two_pi(const FT& a, const FT& b, const FT& c)
{
  // filter: the rounded sum has a relative error of at most 2 ulps, 2 pi in FT one half ulp;
  // the margin is ten times that
  const FT two_pi = FT(2) * pi_of<FT>();
  const FT margin = FT(20) * std::numeric_limits<FT>::epsilon();
  const FT s = (a + b) + c;
  if(s < two_pi * (FT(1) - margin)) return true;
  if(s > two_pi * (FT(1) + margin)) return false;
  return compare_with_two_pi(CGAL::Gmpq(exact_of(a) + exact_of(b) + exact_of(c))) == CGAL::SMALLER;
}

/// det[p, q, r] of three vectors of R^3, generic number type
template <class NT>
NT determinant_3(const std::array<NT, 3>& p, const std::array<NT, 3>& q, const std::array<NT, 3>& r)
{
  return p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
}

/// the exact orientation of the geodesic triangle of the directions p, q, r on the unit sphere
/// (POSITIVE: counter-clockwise seen from outside); ZERO iff the three lie on one great circle
template <class FT>
CGAL::Orientation sphere_orientation(const std::array<FT, 3>& p, const std::array<FT, 3>& q, const std::array<FT, 3>& r)
{
  {
    CGAL::Protect_FPU_rounding<true> guard;
    typedef Filter_interval I;
    const std::array<I, 3> P = {{interval_of(p[0]), interval_of(p[1]), interval_of(p[2])}};
    const std::array<I, 3> Q = {{interval_of(q[0]), interval_of(q[1]), interval_of(q[2])}};
    const std::array<I, 3> R = {{interval_of(r[0]), interval_of(r[1]), interval_of(r[2])}};
    const I d = determinant_3(P, Q, R);
    if(d.inf() > 0) return CGAL::POSITIVE;
    if(d.sup() < 0) return CGAL::NEGATIVE;
  }
  typedef CGAL::Gmpq Q;
  const std::array<Q, 3> P = {{exact_of(p[0]), exact_of(p[1]), exact_of(p[2])}};
  const std::array<Q, 3> Qv = {{exact_of(q[0]), exact_of(q[1]), exact_of(q[2])}};
  const std::array<Q, 3> R = {{exact_of(r[0]), exact_of(r[1]), exact_of(r[2])}};
  return CGAL::Orientation(determinant_3(P, Qv, R).sign());
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SPHERE_PREDICATES_H
