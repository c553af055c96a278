// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_DISK_FRAMES_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_DISK_FRAMES_H

// Frames of the Poincare disk: orientation-preserving isometries M(z) = (a z + b)/(conj(b) z +
// conj(a)) with |a|^2 - |b|^2 = 1 (SU(1,1); M and -M act alike), stored as the pair (a, b).
// A frame stands for a point, M(0) = b/conj(a), and a unit direction there, the image of the
// positive real axis; the ray of the frame is M([0, 1)), ending at the ideal point M(1).
//
//   product        (a1, b1)(a2, b2) = (a1 a2 + b1 conj(b2), a1 b2 + b1 conj(a2))  (M1 after M2)
//   translation    T_l = (cosh(l/2), sinh(l/2)): 0 -> tanh(l/2), hyperbolic distance l along [0, 1)
//   rotation       R_phi = (e^{i phi/2}, 0): z -> e^{i phi} z
//   advance(F, l)  = F T_l: the frame moved by l along its own geodesic (same direction)
//   turn(F, phi)   = F R_phi: the direction turned counter-clockwise by phi at the same point
//
// A product is renormalised by 1/sqrt(|a|^2 - |b|^2), which keeps the drift of the determinant
// at rounding level along long chains of products. Resolution: a point at distance d from 0 has
// 1 - |z| ~ 2 e^{-d}, so double coordinates separate points up to d ~ 36, binary128 up to ~ 77.
//
// Also here: the hyperbolic distance, the geodesic circle through two points (for drawing), the
// Euclidean circle of a hyperbolic circle, and the horocycle utilities of the maximal packing.

#include <CGAL/Ricci_flow/internal/geometry/elementary_functions.h>

#include <cmath>
#include <complex>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// an element (a, b) of SU(1,1) acting on the Poincare disk: a point and a direction there
template <class FT>
struct Disk_frame
{
  std::complex<FT> a = std::complex<FT>(FT(1), FT(0));
  std::complex<FT> b = std::complex<FT>(FT(0), FT(0));
};

/// |z|^2 (written out: std::norm is not used on binary128 complexes)
template <class FT>
FT squared_modulus(const std::complex<FT>& z) { return z.real() * z.real() + z.imag() * z.imag(); }

/// |z|
template <class FT>
FT modulus(const std::complex<FT>& z) { using std::hypot; return hypot(z.real(), z.imag()); }

/// e^{i phi}
template <class FT>
std::complex<FT> unit_complex(const FT& phi) { using std::cos; using std::sin; return std::complex<FT>(cos(phi), sin(phi)); }

/// the frame scaled back to |a|^2 - |b|^2 = 1
template <class FT>
Disk_frame<FT> renormalised(const Disk_frame<FT>& f)
{
  using std::sqrt;
  const FT n = squared_modulus(f.a) - squared_modulus(f.b);
  const FT k = FT(1) / sqrt(n);
  Disk_frame<FT> r;
  r.a = f.a * k;
  r.b = f.b * k;
  return r;
}

/// the product M1 M2 (apply M2 first), renormalised
template <class FT>
Disk_frame<FT> frame_product(const Disk_frame<FT>& m1, const Disk_frame<FT>& m2)
{
  Disk_frame<FT> r;
  r.a = m1.a * m2.a + m1.b * std::conj(m2.b);
  r.b = m1.a * m2.b + m1.b * std::conj(m2.a);
  return renormalised(r);
}

/// the inverse isometry (conj(a), -b)
template <class FT>
Disk_frame<FT> frame_inverse(const Disk_frame<FT>& m)
{
  Disk_frame<FT> r;
  r.a = std::conj(m.a);
  r.b = -m.b;
  return r;
}

/// the translation by the hyperbolic length `l` along the positive real axis
template <class FT>
Disk_frame<FT> translation_frame(const FT& l)
{
  using std::cosh;
  using std::sinh;
  Disk_frame<FT> r;
  r.a = std::complex<FT>(cosh(l / FT(2)), FT(0));
  r.b = std::complex<FT>(sinh(l / FT(2)), FT(0));
  return r;
}

/// the rotation by `phi` about the origin
template <class FT>
Disk_frame<FT> rotation_frame(const FT& phi)
{
  Disk_frame<FT> r;
  r.a = unit_complex(FT(phi / FT(2)));
  r.b = std::complex<FT>(FT(0), FT(0));
  return r;
}

/// M(z)
template <class FT>
std::complex<FT> apply_frame(const Disk_frame<FT>& m, const std::complex<FT>& z)
{
  return (m.a * z + m.b) / (std::conj(m.b) * z + std::conj(m.a));
}

/// the frame's point M(0)
template <class FT>
std::complex<FT> frame_origin(const Disk_frame<FT>& m) { return m.b / std::conj(m.a); }

/// the end of the frame's ray on the unit circle, M(1)
template <class FT>
std::complex<FT> frame_ideal_point(const Disk_frame<FT>& m) { return (m.a + m.b) / (std::conj(m.b) + std::conj(m.a)); }

/// the point at hyperbolic distance `l` along the frame's ray, M(tanh(l/2))
template <class FT>
std::complex<FT> frame_point_at(const Disk_frame<FT>& m, const FT& l)
{
  using std::tanh;
  return apply_frame(m, std::complex<FT>(tanh(l / FT(2)), FT(0)));
}

/// the frame moved by the hyperbolic length `l` along its geodesic
template <class FT>
Disk_frame<FT> frame_advance(const Disk_frame<FT>& m, const FT& l) { return frame_product(m, translation_frame(l)); }

/// the frame with its direction turned counter-clockwise by `phi`
template <class FT>
Disk_frame<FT> frame_turn(const Disk_frame<FT>& m, const FT& phi)
{
  const std::complex<FT> w = unit_complex(FT(phi / FT(2)));
  Disk_frame<FT> r;
  r.a = m.a * w;
  r.b = m.b * std::conj(w);
  return r;
}

/// the frame at `z` whose direction points along the geodesic towards `w` (w != z): the map
/// sending 0 to z and the positive real axis onto the geodesic ray from z through w
template <class FT>
Disk_frame<FT> frame_towards(const std::complex<FT>& z, const std::complex<FT>& w)
{
  using std::sqrt;
  // T(x) = (x + z)/(conj(z) x + 1) sends 0 to z; its inverse sends w to t; rotate by arg t
  Disk_frame<FT> T;
  const FT k = FT(1) / sqrt(FT(1) - squared_modulus(z));
  T.a = std::complex<FT>(k, FT(0));
  T.b = z * k;
  const std::complex<FT> t = apply_frame(frame_inverse(T), w);
  using std::atan2;
  Disk_frame<FT> R;
  R.a = unit_complex(FT(atan2(t.imag(), t.real()) / FT(2)));
  return frame_product(T, R);
}

/// the hyperbolic distance of two points of the open disk: sinh(d/2) = |z - w| / sqrt((1 -
/// |z|^2)(1 - |w|^2)), d = 2 asinh of it (accurate for close points, no acosh)
template <class FT>
FT disk_distance(const std::complex<FT>& z, const std::complex<FT>& w)
{
  using std::sqrt;
  const FT nz = modulus(z), nw = modulus(w);
  const FT q = (FT(1) - nz) * (FT(1) + nz) * ((FT(1) - nw) * (FT(1) + nw));
  return FT(2) * asinh_of(FT(modulus(std::complex<FT>(z - w)) / sqrt(q)));
}

/// the Euclidean circle of the hyperbolic circle of centre `c` and hyperbolic radius `r`: with t =
/// tanh(r/2), centre c (1 - t^2)/(1 - t^2 |c|^2) and radius t (1 - |c|^2)/(1 - t^2 |c|^2)
template <class FT>
void hyperbolic_circle_to_euclidean(const std::complex<FT>& c, const FT& r, std::complex<FT>& centre, FT& radius)
{
  using std::tanh;
  const FT t = tanh(r / FT(2)), t2 = t * t, c2 = squared_modulus(c);
  const FT den = FT(1) - t2 * c2;
  centre = c * ((FT(1) - t2) / den);
  radius = t * (FT(1) - c2) / den;
}

/// the Euclidean radius of the horocycle at the ideal point `zeta` (|zeta| = 1) through the point
/// `p` of the disk: |zeta - p|^2 / (2 (1 - Re(conj(zeta) p))); its centre is (1 - radius) zeta
template <class FT>
FT horocycle_radius_through(const std::complex<FT>& zeta, const std::complex<FT>& p)
{
  const std::complex<FT> d = zeta - p;
  return squared_modulus(d) / (FT(2) * (FT(1) - (std::conj(zeta) * p).real()));
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_DISK_FRAMES_H
