// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_CURVED_TRIANGLE_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_CURVED_TRIANGLE_H

// The trigonometry of hyperbolic and spherical triangles from their side lengths, in forms that
// stay accurate for thin triangles, and the chain rule that turns d theta / d l into the per-face
// block d theta / d u of any conformal scheme (in every geometry).
//
// Notation: corner m is opposite side m; l_m its length; s = (l_0 + l_1 + l_2)/2 and
// h_m = s - l_m > 0 (the strict triangle inequalities). sigma = sinh (H) or sin (S).
//
// Angles: the half-angle form tan^2(theta_m/2) = sigma(h_p) sigma(h_q) / (sigma(s) sigma(h_m)),
// theta_m = 2 atan2(y_m, x_m) with y_m, x_m the square roots of the numerator and denominator,
// and from r = tan(theta_m/2) = y_m/x_m: cos = (1 - r^2)/(1 + r^2), sin = 2r/(1 + r^2) (no
// cosine law, which cancels for thin faces, and no acos). The h_m are formed with Kahan's
// ordering of the sorted sides, so each has a few ulps of error.
// In H, sinh x = e^x E(x)/2 with E(x) = 1 - e^{-2x} = -expm1(-2x), and the exponentials of the
// half-angle form combine to e^{-2 h_m} (h_p + h_q - s - h_m = -2 h_m), so
//   y_m = e^{-h_m} sqrt(E(h_p) E(h_q)),  x_m = sqrt(E(s) E(h_m)),
// which neither overflows for long sides nor loses accuracy for short ones (E(x) ~ 2x); the
// angles of long triangles are exponentially small (theta_m ~ 4 e^{-h_m}) and stay representable
// while h_m < ~700 (double).
//
// Derivative: differentiating the cosine law, d theta_m = g_m (dl_m - cos theta_q dl_p -
// cos theta_p dl_q) for the corners p = m+1, q = m+2 (each cosine is that of the angle at the
// other end of the side it multiplies), with g_m = sigma(l_m)/(sigma(l_p) sigma(l_q) sin theta_m);
// in H, sinh l_m / (sinh l_p sinh l_q) = 2 e^{-2 h_m} E(l_m)/(E(l_p) E(l_q)), and g is formed
// from rho_m / tan(theta_m/2), in which one factor e^{-h_m} cancels.
//
// Area (L'Huilier): H tan(A/4) = sqrt(tanh(s/2) tanh(h_0/2) tanh(h_1/2) tanh(h_2/2)),
// S tan(A/4) = sqrt(tan(s/2) tan(h_0/2) tan(h_1/2) tan(h_2/2)); both equal the angle defect or
// excess (pi - sum, sum - pi) but keep their relative accuracy on small faces, where the
// difference of angle sums cancels.

#include <CGAL/Ricci_flow/internal/geometry/elementary_functions.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// s = (l_0 + l_1 + l_2)/2 and h_m = s - l_m, with Kahan's ordering of the sorted sides (each
/// h_m to a few ulps); false unless every h_m is positive
template <class FT>
bool half_perimeter_parts(const FT l[3], FT& s, FT h[3])
{
  int i0 = 0, i1 = 1, i2 = 2;
  if(l[i0] < l[i1]) std::swap(i0, i1);
  if(l[i1] < l[i2]) std::swap(i1, i2);
  if(l[i0] < l[i1]) std::swap(i0, i1);
  const FT x = l[i0], y = l[i1], z = l[i2];
  s = (x + (y + z)) / FT(2);
  h[i0] = (z - (x - y)) / FT(2); // (y + z - x)/2
  h[i1] = (z + (x - y)) / FT(2); // (x + z - y)/2
  h[i2] = (x + (y - z)) / FT(2); // (x + y - z)/2
  return h[0] > 0 && h[1] > 0 && h[2] > 0;
}

/// fills angle, cos and g from the half-angle form tan(theta_m/2) = r_m =
/// y_m / x_m (y_m, x_m > 0, kept apart so that tiny or huge tangents neither underflow nor
/// overflow) and from rho_m / r_m, where rho_m = sigma(l_m)/(sigma(l_p) sigma(l_q)) and g_m =
/// rho_m / sin theta_m = (rho_m / r_m)(1 + r_m^2)/2; false if a value is not positive and finite
template <class FT>
bool fill_angles(const FT y[3], const FT x[3], const FT rho_over_r[3], Triangle<FT>& t)
{
  using std::atan2;
  for(int m = 0; m < 3; ++m) {
    if(!(y[m] > 0) || !(x[m] > 0)) return false;
    const FT r = y[m] / x[m];
    t.angle[m] = FT(2) * atan2(y[m], x[m]);
    if(r <= FT(1)) {
      const FT r2 = r * r;
      t.cos[m] = (FT(1) - r2) / (FT(1) + r2);
      t.g[m] = rho_over_r[m] * (FT(1) + r2) / FT(2);
    } else {
      const FT q = FT(1) / r, q2 = q * q;
      t.cos[m] = (q2 - FT(1)) / (q2 + FT(1));
      t.g[m] = rho_over_r[m] * r * (r + q) / FT(2);
    }
    if(!(t.g[m] > 0) || !(t.g[m] < std::numeric_limits<FT>::infinity())) return false;
  }
  return true;
}

/// angles, cosines and g factors of the hyperbolic triangle with sides `l` (see the header
/// comment); false if the rounded half-angle radicands are not positive or an angle is below
/// the range of FT (tan(theta_m/2) ~ e^{-h_m}: below 1e-300 in double when h_m > 690)
template <class FT>
bool hyperbolic_triangle_angles(const FT l[3], Triangle<FT>& t)
{
  using std::exp;
  using std::sqrt;
  FT s, h[3];
  if(!half_perimeter_parts(l, s, h)) return false;
  auto E = [](const FT& x) -> FT { return -expm1_of(FT(FT(-2) * x)); };
  const FT Es = E(s), Eh[3] = {E(h[0]), E(h[1]), E(h[2])}, El[3] = {E(l[0]), E(l[1]), E(l[2])};
  FT y[3], x[3], q[3];
  for(int m = 0; m < 3; ++m) {
    const int p = (m + 1) % 3, n = (m + 2) % 3;
    const FT w = exp(-h[m]);                      // e^{-h_m}: tan(theta_m/2) = w sqrt(E_p E_q / (E_s E_m))
    const FT side = sqrt(Eh[p] * Eh[n]);
    y[m] = w * side;
    x[m] = sqrt(Es * Eh[m]);
    // rho_m / r_m with rho_m = sinh l_m / (sinh l_p sinh l_q) = 2 w^2 E(l_m) / (E(l_p) E(l_q))
    q[m] = FT(2) * w * El[m] * x[m] / (El[p] * El[n] * side);
  }
  return fill_angles(y, x, q, t);
}

/// the same for the spherical triangle with sides `l` (valid: the triangle inequalities and a
/// perimeter below 2 pi)
template <class FT>
bool spherical_triangle_angles(const FT l[3], Triangle<FT>& t)
{
  using std::sin;
  using std::sqrt;
  FT s, h[3];
  if(!half_perimeter_parts(l, s, h)) return false;
  const FT ss = sin(s), sh[3] = {sin(h[0]), sin(h[1]), sin(h[2])}, sl[3] = {sin(l[0]), sin(l[1]), sin(l[2])};
  FT y[3], x[3], q[3];
  for(int m = 0; m < 3; ++m) {
    const int p = (m + 1) % 3, n = (m + 2) % 3;
    if(!(sh[p] * sh[n] > 0) || !(ss * sh[m] > 0)) return false;
    y[m] = sqrt(sh[p] * sh[n]);
    x[m] = sqrt(ss * sh[m]);
    q[m] = sl[m] / (sl[p] * sl[n]) * x[m] / y[m];
  }
  return fill_angles(y, x, q, t);
}

/// the area of the hyperbolic triangle with sides `l` (L'Huilier); NaN if not a triangle
template <class FT>
FT hyperbolic_triangle_area(const FT l[3])
{
  using std::tanh;
  using std::sqrt;
  using std::atan;
  FT s, h[3];
  if(!half_perimeter_parts(l, s, h)) return std::numeric_limits<FT>::quiet_NaN();
  const FT half(0.5);
  return FT(4) * atan(sqrt(tanh(half * s) * tanh(half * h[0]) * tanh(half * h[1]) * tanh(half * h[2])));
}

/// the area of the spherical triangle with sides `l` (L'Huilier); NaN if not a triangle
template <class FT>
FT spherical_triangle_area(const FT l[3])
{
  using std::tan;
  using std::sqrt;
  using std::atan;
  FT s, h[3];
  if(!half_perimeter_parts(l, s, h)) return std::numeric_limits<FT>::quiet_NaN();
  const FT half(0.5);
  const FT x = tan(half * s) * tan(half * h[0]) * tan(half * h[1]) * tan(half * h[2]);
  if(!(x > 0)) return std::numeric_limits<FT>::quiet_NaN();
  return FT(4) * atan(sqrt(x));
}

/// the per-face block of a scheme whose side lengths have the derivatives `dl` (chain rule of the
/// header comment): J_ab = g_a (dl_a/du_b - cos theta_b dl_c/du_b) for b = a+1, c = a+2, and
/// J_aa = -g_a (cos theta_c dl_b/du_a + cos theta_b dl_c/du_a). Valid in every geometry.
template <class FT>
void chain_rule_block(const Triangle<FT>& t, const Length_derivatives<FT>& dl, Face_block<FT>& out)
{
  for(int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    // side a runs b -> c (u_b at its origin), side c runs a -> b (u_b at its target, u_a at its
    // origin), side b runs c -> a (u_a at its target)
    out.off[a] = t.g[a] * (dl.d[a][0] - t.cos[b] * dl.d[c][1]);
    out.diag[a] = -t.g[a] * (t.cos[c] * dl.d[b][1] + t.cos[b] * dl.d[c][0]);
  }
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_CURVED_TRIANGLE_H
