// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_ELEMENTARY_FUNCTIONS_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_ELEMENTARY_FUNCTIONS_H

// expm1, log1p and asinh for the flow's number types. For double they are the C library's. For
// binary128 they are written here on exp, log and sqrt of boost::multiprecision, because
// boost::math's expm1 and asinh read __float128 constants in GCC's GNU mode and would need
// libquadmath (as pi_of<Quad>() in extended_precision.h avoids boost::math::constants). The forms
// are Kahan's: with u = exp(x) rounded, expm1(x) = (u - 1) x / log(u), and with u = 1 + y rounded,
// log1p(y) = log(u) y / (u - 1); each cancels the rounding of u and is accurate to a few ulps.

#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

inline double expm1_of(double x) { return std::expm1(x); }
inline double log1p_of(double x) { return std::log1p(x); }
inline double asinh_of(double x) { return std::asinh(x); }

/// e^x - 1 in binary128
inline Quad expm1_of(const Quad& x)
{
  using std::exp;
  using std::log;
  using std::abs;
  if(abs(x) > Quad(0.5)) return Quad(exp(x) - Quad(1));
  const Quad u = exp(x);
  if(u == Quad(1)) return x;
  return (u - Quad(1)) * x / log(u);
}

/// log(1 + y) in binary128 (y > -1)
inline Quad log1p_of(const Quad& y)
{
  using std::log;
  const Quad u = Quad(1) + y;
  if(u == Quad(1)) return y;
  return log(u) * y / (u - Quad(1));
}

/// asinh(x) = sign(x) log1p(|x| + x^2 / (1 + sqrt(1 + x^2))) in binary128
inline Quad asinh_of(const Quad& x)
{
  using std::sqrt;
  using std::abs;
  using std::log;
  const Quad a = abs(x);
  Quad r;
  if(a > Quad(1e17)) r = log(a) + log(Quad(2));
  else r = log1p_of(Quad(a + a * a / (Quad(1) + sqrt(Quad(1) + a * a))));
  return x < 0 ? Quad(-r) : r;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_ELEMENTARY_FUNCTIONS_H
