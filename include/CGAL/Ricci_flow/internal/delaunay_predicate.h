// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_DELAUNAY_PREDICATE_H
#define CGAL_RICCI_FLOW_INTERNAL_DELAUNAY_PREDICATE_H

// The exact Delaunay test of an edge in lambda-length (horocyclic) form, on double lengths: a
// static floating-point filter (an a-priori error bound, no change of rounding mode), then an
// interval filter (CGAL::Interval_nt), then an exact rational fallback (CGAL::Gmpq) on the exact
// squares of the lengths. The exact stages take no square root (MATH_flow.md, section 7).

#include <CGAL/Ricci_flow/internal/exact_predicates.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Gmpq.h>
#include <CGAL/enum.h>

#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// sign of X sqrt(q) + Y sqrt(p) for p, q >= 0, from polynomials only (generic number type with
/// exact comparisons)
template <class NT>
CGAL::Sign sum_sqrt_sign(const NT& X, const NT& q, const NT& Y, const NT& p)
{
  const NT zero(0);
  if(!(X < zero) && !(Y < zero)) return (X == zero && Y == zero) ? CGAL::ZERO : CGAL::POSITIVE;
  if(!(X > zero) && !(Y > zero)) return CGAL::NEGATIVE; // one of them is < 0 here
  // opposite strict signs: compare X^2 q with Y^2 p, the sign follows X
  const NT t = X * X * q - Y * Y * p;
  const CGAL::Sign s = (t > zero) ? CGAL::POSITIVE : ((t < zero) ? CGAL::NEGATIVE : CGAL::ZERO);
  return (X > zero) ? s : CGAL::Sign(-int(s));
}

/// the same on intervals: the sign if the intervals decide it, `false` otherwise
inline bool sum_sqrt_sign_filtered(const CGAL::Interval_nt<false>& X, const CGAL::Interval_nt<false>& q,
                                   const CGAL::Interval_nt<false>& Y, const CGAL::Interval_nt<false>& p,
                                   CGAL::Sign& out)
{
  typedef CGAL::Interval_nt<false> I;
  if(X.inf() >= 0 && Y.inf() >= 0) {
    if(X.inf() > 0 || Y.inf() > 0) { out = CGAL::POSITIVE; return true; }
    return false; // a possible exact zero: let the exact code decide
  }
  if(X.sup() <= 0 && Y.sup() <= 0) {
    if(X.sup() < 0 || Y.sup() < 0) { out = CGAL::NEGATIVE; return true; }
    return false;
  }
  const bool x_pos = X.inf() > 0 && Y.sup() < 0, x_neg = X.sup() < 0 && Y.inf() > 0;
  if(!x_pos && !x_neg) return false; // the signs of X and Y are not both known
  const I t = X * X * q - Y * Y * p;
  if(t.inf() > 0) { out = x_pos ? CGAL::POSITIVE : CGAL::NEGATIVE; return true; }
  if(t.sup() < 0) { out = x_pos ? CGAL::NEGATIVE : CGAL::POSITIVE; return true; }
  return false;
}

template <class NT>
CGAL::Sign delaunay_sign_of_squares(const NT& a, const NT& b, const NT& c, const NT& d, const NT& e)
{
  return sum_sqrt_sign(NT(a + b - e), NT(c * d), NT(c + d - e), NT(a * b));
}

/*!
Exact sign of
  D = (l_ik^2 + l_jk^2 - l_ij^2) / (l_ik l_jk) + (l_il^2 + l_jl^2 - l_ij^2) / (l_il l_jl)
for the edge ij between the faces (i, j, k) and (j, i, l), all lengths positive and finite.
With a = l_ik^2, b = l_jk^2, c = l_il^2, d = l_jl^2, e = l_ij^2 (formed exactly),
X = a + b - e, p = ab, Y = c + d - e, q = cd, D has the sign of X sqrt(q) + Y sqrt(p).

When both faces are Euclidean triangles, D = 2 (cos alpha_k + cos alpha_l), so D >= 0 iff
alpha_k + alpha_l <= pi (the Delaunay condition). D is defined for any positive lengths, also when
a triangle inequality fails (Ptolemy flips produce such lengths); it is then the Delaunay
condition of the decorated ideal hyperbolic metric with these lambda-lengths (Penner coordinates).
*/
inline CGAL::Sign delaunay_sign(double l_ik, double l_jk, double l_il, double l_jl, double l_ij)
{
  // Static filter: D = X sqrt(q) + Y sqrt(p) in double, with a = l_ik^2 etc. rounded. With
  // u = 2^-53, |X~ - X| <= 3.01 u M_X (M_X = a + b + e), sqrt(q~) = sqrt(q) (1 + 2.52 u), so each
  // product is within 6.53 u M_X sqrt(q) and the sum within 7.6 u (M_X sqrt(q) + M_Y sqrt(p)) of
  // the exact value; 10 u is used. The lengths are kept in [1e-70, 1e70] so that no product
  // leaves the normal range (the bound needs no underflow or overflow).
  {
    const double lo = 1e-70, hi = 1e70;
    if(l_ik > lo && l_ik < hi && l_jk > lo && l_jk < hi && l_il > lo && l_il < hi && l_jl > lo && l_jl < hi && l_ij > lo && l_ij < hi) {
      const double a = l_ik * l_ik, b = l_jk * l_jk, c = l_il * l_il, d = l_jl * l_jl, e = l_ij * l_ij;
      const double sq = std::sqrt(c * d), sp = std::sqrt(a * b);
      const double D = (a + b - e) * sq + (c + d - e) * sp;
      const double bound = 10 * 0x1p-53 * ((a + b + e) * sq + (c + d + e) * sp);
      if(D > bound) return CGAL::POSITIVE;
      if(D < -bound) return CGAL::NEGATIVE;
    }
  }
  {
    CGAL::Protect_FPU_rounding<true> guard;
    typedef CGAL::Interval_nt<false> I;
    const I a = I(l_ik) * I(l_ik), b = I(l_jk) * I(l_jk), c = I(l_il) * I(l_il), d = I(l_jl) * I(l_jl),
            e = I(l_ij) * I(l_ij);
    CGAL::Sign s;
    if(sum_sqrt_sign_filtered(a + b - e, c * d, c + d - e, a * b, s)) return s;
  }
  typedef CGAL::Gmpq Q;
  const Q a = Q(l_ik) * Q(l_ik), b = Q(l_jk) * Q(l_jk), c = Q(l_il) * Q(l_il), d = Q(l_jl) * Q(l_jl),
          e = Q(l_ij) * Q(l_ij);
  return delaunay_sign_of_squares(a, b, c, d, e);
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_DELAUNAY_PREDICATE_H
