// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_SPHERE_FRAMES_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_SPHERE_FRAMES_H

// Frames of the unit sphere: a rotation of SO(3) stored by its columns (d, n, p), p the point,
// d the unit direction there and n = p x d (so that turning from d towards n is counter-clockwise
// seen from outside). The root frame is the identity: point (0, 0, 1), direction (1, 0, 0).
//
//   advance(F, l): p' = p cos l + d sin l, d' = d cos l - p sin l, n' = n (along the great circle)
//   turn(F, phi):  d' = d cos phi + n sin phi, n' = n cos phi - d sin phi (at the same point)
//
// Each step is followed by a Gram-Schmidt renormalisation (p, then d against p, then n = p x d).
// Also here: the spherical distance (atan2 of |p x q| and p . q, accurate at every distance) and
// the stereographic projection from the north pole (the plane of the planar pictures).

#include <array>
#include <cmath>
#include <complex>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

template <class FT> using Vector_3_of = std::array<FT, 3>;

template <class FT>
FT dot_3(const Vector_3_of<FT>& a, const Vector_3_of<FT>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

template <class FT>
Vector_3_of<FT> cross_3(const Vector_3_of<FT>& a, const Vector_3_of<FT>& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

template <class FT>
Vector_3_of<FT> combine_3(const FT& x, const Vector_3_of<FT>& a, const FT& y, const Vector_3_of<FT>& b)
{
  return {{x * a[0] + y * b[0], x * a[1] + y * b[1], x * a[2] + y * b[2]}};
}

template <class FT>
Vector_3_of<FT> normalised_3(const Vector_3_of<FT>& a)
{
  using std::sqrt;
  const FT k = FT(1) / sqrt(dot_3(a, a));
  return {{a[0] * k, a[1] * k, a[2] * k}};
}

/// a point of the unit sphere with a unit tangent direction: the rotation with columns (d, n, p)
template <class FT>
struct Sphere_frame
{
  Vector_3_of<FT> d = {{FT(1), FT(0), FT(0)}}; ///< the direction
  Vector_3_of<FT> n = {{FT(0), FT(1), FT(0)}}; ///< p x d
  Vector_3_of<FT> p = {{FT(0), FT(0), FT(1)}}; ///< the point
};

/// the frame made orthonormal again (Gram-Schmidt from p)
template <class FT>
Sphere_frame<FT> renormalised(const Sphere_frame<FT>& f)
{
  Sphere_frame<FT> r;
  r.p = normalised_3(f.p);
  r.d = normalised_3(combine_3(FT(1), f.d, FT(-dot_3(f.d, r.p)), r.p));
  r.n = cross_3(r.p, r.d);
  return r;
}

/// the frame moved by the spherical length `l` along its great circle
template <class FT>
Sphere_frame<FT> sphere_frame_advance(const Sphere_frame<FT>& f, const FT& l)
{
  using std::cos;
  using std::sin;
  const FT c = cos(l), s = sin(l);
  Sphere_frame<FT> r;
  r.p = combine_3(c, f.p, s, f.d);
  r.d = combine_3(c, f.d, FT(-s), f.p);
  r.n = f.n;
  return renormalised(r);
}

/// the frame with its direction turned counter-clockwise (seen from outside) by `phi`
template <class FT>
Sphere_frame<FT> sphere_frame_turn(const Sphere_frame<FT>& f, const FT& phi)
{
  using std::cos;
  using std::sin;
  const FT c = cos(phi), s = sin(phi);
  Sphere_frame<FT> r;
  r.p = f.p;
  r.d = combine_3(c, f.d, s, f.n);
  r.n = combine_3(c, f.n, FT(-s), f.d);
  return renormalised(r);
}

/// the point at spherical distance `l` along the frame's great circle
template <class FT>
Vector_3_of<FT> sphere_frame_point_at(const Sphere_frame<FT>& f, const FT& l)
{
  using std::cos;
  using std::sin;
  return normalised_3(combine_3(FT(cos(l)), f.p, FT(sin(l)), f.d));
}

/// the spherical distance (the angle) between the directions `a` and `b`
template <class FT>
FT sphere_distance(const Vector_3_of<FT>& a, const Vector_3_of<FT>& b)
{
  using std::atan2;
  using std::sqrt;
  const Vector_3_of<FT> c = cross_3(a, b);
  return atan2(FT(sqrt(dot_3(c, c))), dot_3(a, b));
}

/// the stereographic projection from the north pole (0, 0, 1) onto the plane z = 0
template <class FT>
std::complex<FT> stereographic(const Vector_3_of<FT>& x)
{
  return std::complex<FT>(x[0] / (FT(1) - x[2]), x[1] / (FT(1) - x[2]));
}

/// the inverse of `stereographic`
template <class FT>
Vector_3_of<FT> inverse_stereographic(const std::complex<FT>& w)
{
  const FT r2 = w.real() * w.real() + w.imag() * w.imag();
  const FT k = FT(1) / (r2 + FT(1));
  return {{FT(2) * w.real() * k, FT(2) * w.imag() * k, (r2 - FT(1)) * k}};
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_SPHERE_FRAMES_H
