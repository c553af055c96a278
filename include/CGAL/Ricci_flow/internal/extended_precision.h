// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_EXTENDED_PRECISION_H
#define CGAL_RICCI_FLOW_INTERNAL_EXTENDED_PRECISION_H

// The extended-precision number type of the flow (Flow_settings::precision = Precision::QUAD) and
// the exact predicates on it.
//
// Quad is IEEE binary128 in software (boost::multiprecision::cpp_bin_float_quad: 113-bit
// significand, machine epsilon 1.9e-34, header-only, no library to link). Its values convert
// exactly to rationals: x = a + b + c with a = double(x), b = double(x - a), c = double(x - a - b)
// (x - a has at most 61 significant bits and x - a - b at most 8, so both subtractions are exact
// in binary128 and c is exact in double), away from the underflow range, which the callers keep
// out of by their own range checks (lengths within [1e-280, 1e280]).

#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/delaunay_predicate.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>

#include <CGAL/Gmpq.h>

#include <boost/multiprecision/eigen.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

// Quad (IEEE binary128) and pi_of<FT>() are defined in internal/constants.h.

/// the double nearest to `x` (`double` itself unchanged)
inline double to_double(double x) { return x; }
inline double to_double(const Quad& x) { return x.convert_to<double>(); }

/// true if every length is in the range where the exact conversion holds
inline bool in_exact_range(const Quad& x) { return x > Quad(1e-280) && x < Quad(1e280); }

/// the exact value of `x` (finite, in the exact range or 0)
inline CGAL::Gmpq to_gmpq(const Quad& x)
{
  const double a = to_double(x);
  const Quad r = x - Quad(a);
  const double b = to_double(r);
  const double c = to_double(Quad(r - Quad(b)));
  return CGAL::Gmpq(a) + CGAL::Gmpq(b) + CGAL::Gmpq(c);
}

/// `x` and the remainder: `x` = hi + lo to 106 bits (hi the nearest double)
inline void split(const Quad& x, double& hi, double& lo)
{
  hi = to_double(x);
  lo = to_double(Quad(x - Quad(hi)));
}

/// true iff (a, b, c) are positive lengths of a non-degenerate Euclidean triangle, decided exactly
inline bool is_valid_euclidean_triangle(const Quad& a, const Quad& b, const Quad& c)
{
  if(!in_exact_range(a) || !in_exact_range(b) || !in_exact_range(c)) return false; // also NaN
  // fast accept with a margin far above the rounding of the sums
  const Quad s = a + b + c, m = Quad(Tolerances::fast_accept_margin_binary128) * s;
  if(a < (b + c) - m && b < (c + a) - m && c < (a + b) - m) return true;
  const CGAL::Gmpq x = to_gmpq(a), y = to_gmpq(b), z = to_gmpq(c);
  return sign_of(sixteen_area_squared(CGAL::Gmpq(x * x), CGAL::Gmpq(y * y), CGAL::Gmpq(z * z))) == CGAL::POSITIVE;
}

/// exact sign of the lambda-length Delaunay test (`delaunay_sign()`, delaunay_predicate.h) on
/// extended-precision lengths
inline CGAL::Sign delaunay_sign(const Quad& l_ik, const Quad& l_jk, const Quad& l_il, const Quad& l_jl, const Quad& l_ij)
{
  {
    // filter: the double expression of delaunay_sign() in Quad, with a bound of 10 ulps of Quad
    using std::sqrt; // (not CGAL::sqrt, whose traits would be instantiated for Quad)
    const Quad a = l_ik * l_ik, b = l_jk * l_jk, c = l_il * l_il, d = l_jl * l_jl, e = l_ij * l_ij;
    const Quad sq = sqrt(Quad(c * d)), sp = sqrt(Quad(a * b));
    const Quad D = (a + b - e) * sq + (c + d - e) * sp;
    const Quad bound = Quad(10) * std::numeric_limits<Quad>::epsilon() * ((a + b + e) * sq + (c + d + e) * sp);
    if(D > bound) return CGAL::POSITIVE;
    if(D < -bound) return CGAL::NEGATIVE;
  }
  typedef CGAL::Gmpq Q;
  const Q ik = to_gmpq(l_ik), jk = to_gmpq(l_jk), il = to_gmpq(l_il), jl = to_gmpq(l_jl), ij = to_gmpq(l_ij);
  return delaunay_sign_of_squares(Q(ik * ik), Q(jk * jk), Q(il * il), Q(jl * jl), Q(ij * ij));
}

/// `x` in decimal with every digit binary128 holds (36 significant digits: the exact value
/// rounds back to `x`)
inline std::string to_decimal_string(const Quad& x)
{
  return x.str(36, std::ios_base::scientific);
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_EXTENDED_PRECISION_H
