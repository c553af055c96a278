// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_EXACT_CONVERSION_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_EXACT_CONVERSION_H

// The two views of a value of the flow's number types (double, binary128) that the filtered
// exact predicates of the curved geometries take: an interval that certainly contains it (for
// the filter) and its exact rational value (for the fallback).

#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

typedef CGAL::Interval_nt<false> Filter_interval;

/// an interval containing `x` (the point interval of a finite double)
inline Filter_interval interval_of(double x) { return Filter_interval(x); }

/// an interval containing `x`: its nearest double d is within half an ulp of it, so `x` lies in
/// [pred(d), succ(d)]
inline Filter_interval interval_of(const Quad& x)
{
  const double d = to_double(x);
  if(Quad(d) == x) return Filter_interval(d);
  const double inf = std::numeric_limits<double>::infinity();
  return Filter_interval(std::nextafter(d, -inf), std::nextafter(d, inf));
}

/// the exact rational value of a finite double
inline CGAL::Gmpq exact_of(double x) { return CGAL::Gmpq(x); }

/// the exact rational value of a binary128 value (in the range of `to_gmpq`, or 0)
inline CGAL::Gmpq exact_of(const Quad& x) { return x == Quad(0) ? CGAL::Gmpq(0) : to_gmpq(x); }

/// true if `x` is finite (not NaN, not infinite)
inline bool is_finite_value(double x) { return std::isfinite(x); }
inline bool is_finite_value(const Quad& x) { return boost::multiprecision::isfinite(x); }

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_EXACT_CONVERSION_H
