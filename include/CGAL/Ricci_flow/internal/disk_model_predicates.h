// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_DISK_MODEL_PREDICATES_H
#define CGAL_RICCI_FLOW_INTERNAL_DISK_MODEL_PREDICATES_H

// Exact predicates on geodesic triangles and segments of the Poincare disk D = {|z| < 1}, on
// double or binary128 coordinates (points of the closed disk; ideal points |z| = 1 allowed).
//
// Orientation. The orientation of a geodesic triangle is NOT that of the Euclidean triangle of
// its vertices: for (0.6, 0.285 + 0.285i, 0.6i) the Euclidean triangle is clockwise but the
// geodesic one is counter-clockwise, because the geodesic from 0.6 to 0.6i (an arc of the circle
// orthogonal to the unit circle) bows towards the origin, past the middle vertex. What holds: the
// Klein map K(z) = 2z/(1 + |z|^2) sends geodesics to straight chords and, being radial and
// increasing in |z|, keeps the orientation of triangles; so the geodesic triangle (a, b, c) has
// the orientation of the Euclidean triangle (K(a), K(b), K(c)), and since 1 + |z|^2 > 0,
//   orient_H(a, b, c) = sign det [[1 + |a|^2, a_x, a_y], [1 + |b|^2, b_x, b_y], [1 + |c|^2, c_x, c_y]],
// a polynomial of degree 4, zero iff the three points lie on one geodesic (a diameter or a circle
// orthogonal to the unit circle). It holds for ideal points too (K(z) = z on |z| = 1). Evaluated by
// an interval filter (CGAL::Interval_nt), then exactly in rationals (CGAL::Gmpq) on the values
// of the coordinates.
//
// Segments. Geodesic segments are Klein chords, so two of them meet iff the usual orientation
// tests with orient_H say so; the order of collinear points along their geodesic is that of their
// Klein points, whose coordinates are rational in the inputs (compared exactly).

#include <CGAL/Ricci_flow/internal/geometry/exact_conversion.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/enum.h>

#include <complex>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// det [[1 + |a|^2, a_x, a_y], [1 + |b|^2, b_x, b_y], [1 + |c|^2, c_x, c_y]] in the number type NT
template <class NT>
NT disk_orientation_determinant(const NT& ax, const NT& ay, const NT& bx, const NT& by, const NT& cx, const NT& cy)
{
  const NT one(1);
  const NT wa = one + (ax * ax + ay * ay), wb = one + (bx * bx + by * by), wc = one + (cx * cx + cy * cy);
  return wa * (bx * cy - by * cx) - wb * (ax * cy - ay * cx) + wc * (ax * by - ay * bx);
}

/// the sign of `disk_orientation_determinant` on exact inputs (a number type with exact ring
/// operations and comparisons, such as CGAL::Gmpq)
template <class NT>
CGAL::Orientation disk_orientation_exact(const NT& ax, const NT& ay, const NT& bx, const NT& by, const NT& cx, const NT& cy)
{
  const NT d = disk_orientation_determinant(ax, ay, bx, by, cx, cy);
  return d > NT(0) ? CGAL::POSITIVE : (d < NT(0) ? CGAL::NEGATIVE : CGAL::ZERO);
}

/// the exact orientation of the geodesic triangle (a, b, c) of the closed Poincare disk:
/// POSITIVE iff counter-clockwise, ZERO iff the three points lie on one geodesic
template <class FT>
CGAL::Orientation disk_orientation(const std::complex<FT>& a, const std::complex<FT>& b, const std::complex<FT>& c)
{
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Filter_interval d = disk_orientation_determinant(interval_of(a.real()), interval_of(a.imag()),
                                                           interval_of(b.real()), interval_of(b.imag()),
                                                           interval_of(c.real()), interval_of(c.imag()));
    if(d.inf() > 0) return CGAL::POSITIVE;
    if(d.sup() < 0) return CGAL::NEGATIVE;
  }
  return disk_orientation_exact(exact_of(a.real()), exact_of(a.imag()), exact_of(b.real()), exact_of(b.imag()),
                                exact_of(c.real()), exact_of(c.imag()));
}

/// the exact Klein point K(z) = 2z/(1 + |z|^2) of a point of the closed disk
template <class FT>
std::array<CGAL::Gmpq, 2> exact_klein_point(const std::complex<FT>& z)
{
  const CGAL::Gmpq x = exact_of(z.real()), y = exact_of(z.imag());
  const CGAL::Gmpq w = CGAL::Gmpq(1) + x * x + y * y;
  return {{CGAL::Gmpq(2) * x / w, CGAL::Gmpq(2) * y / w}};
}

/// for three points of one geodesic (`disk_orientation` ZERO): true iff `m` lies on the closed
/// geodesic segment from `a` to `c` (exact, by the order of the Klein points along their chord)
template <class FT>
bool collinear_on_segment(const std::complex<FT>& a, const std::complex<FT>& m, const std::complex<FT>& c)
{
  const std::array<CGAL::Gmpq, 2> A = exact_klein_point(a), M = exact_klein_point(m), C = exact_klein_point(c);
  const CGAL::Gmpq dot = (A[0] - M[0]) * (C[0] - M[0]) + (A[1] - M[1]) * (C[1] - M[1]);
  return dot <= CGAL::Gmpq(0); // m between a and c, or equal to one of them
}

/// for three points of one geodesic: true iff `m` lies strictly between `a` and `c` (the two
/// geodesic segments a-m and m-c meet only at m)
template <class FT>
bool collinear_strictly_between(const std::complex<FT>& a, const std::complex<FT>& m, const std::complex<FT>& c)
{
  const std::array<CGAL::Gmpq, 2> A = exact_klein_point(a), M = exact_klein_point(m), C = exact_klein_point(c);
  const CGAL::Gmpq dot = (A[0] - M[0]) * (C[0] - M[0]) + (A[1] - M[1]) * (C[1] - M[1]);
  return dot < CGAL::Gmpq(0);
}

/// true iff the closed geodesic segments p-q and r-s of the closed disk have a common point (exact)
template <class FT>
bool geodesic_segments_intersect(const std::complex<FT>& p, const std::complex<FT>& q,
                                 const std::complex<FT>& r, const std::complex<FT>& s)
{
  const int o1 = int(disk_orientation(p, q, r)), o2 = int(disk_orientation(p, q, s));
  const int o3 = int(disk_orientation(r, s, p)), o4 = int(disk_orientation(r, s, q));
  if(o1 * o2 < 0 && o3 * o4 < 0) return true; // proper crossing
  if(o1 == 0 && collinear_on_segment(p, r, q)) return true;
  if(o2 == 0 && collinear_on_segment(p, s, q)) return true;
  if(o3 == 0 && collinear_on_segment(r, p, s)) return true;
  if(o4 == 0 && collinear_on_segment(r, q, s)) return true;
  return false;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_DISK_MODEL_PREDICATES_H
