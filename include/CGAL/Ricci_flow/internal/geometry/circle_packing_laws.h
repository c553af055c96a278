// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_CIRCLE_PACKING_LAWS_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_CIRCLE_PACKING_LAWS_H

// The circle packings of the curved geometries as length laws: what a scheme model (Thurston,
// tangential, inversive distance, virtual radius, vertex scaling as the case eps = 0) hands to
// Hyperbolic_geometry or Spherical_geometry, and the faces with ideal (horocyclic) corners of the
// hyperbolic maximal packing.
//
// The unified law. Per vertex a sign eps_v in {+1, 0, -1} and a factor u_v, r_v = e^{u_v},
// a_v = eps_v e^{2 u_v}; per edge a coefficient eta. The hyperbolic cosine law
//   cosh l = (4 eta r_i r_j + (1 + a_i)(1 + a_j)) / ((1 - a_i)(1 - a_j))
// is written without the cancellation of cosh l - 1 for short edges:
//   sinh^2(l/2) = x = (a_i + a_j + 2 eta r_i r_j) / ((1 - a_i)(1 - a_j)),   l = 2 asinh(sqrt x).
// With eps = +1 it is cosh l = cosh g_i cosh g_j + eta sinh g_i sinh g_j for circles of radii g,
// u = log tanh(g/2) (Thurston: eta = cos Phi in [0, 1]; tangential: eta = 1, l = g_i + g_j;
// inversive distance: eta > -1); with eps = 0 it is vertex scaling (sinh^2(l/2) = 2 eta r_i r_j).
// Its derivative, from dx/du_i = 2 (a_i (1 + a_j) + eta r_i r_j (1 + a_i)) / ((1 - a_i)^2 (1 - a_j))
// and dl = 2 dx / sinh l:
//   d l / d u_i = 4 (a_i (1 + a_j) + eta r_i r_j (1 + a_i)) / ((1 - a_i)^2 (1 - a_j) sinh l),
// equal to MATH_flow's (c_i cosh l - c_j)/sinh l, c_v = (1 + a_v)/(1 - a_v), without its
// cancellation (for eps, eta >= 0 every term is positive). The face's angles and block are then
// the geometry's (Hyperbolic_geometry::triangle, the chain rule of angle_block).
//
// The spherical law cos l = (-4 eta r_i r_j + (1 - a_i)(1 - a_j)) / ((1 + a_i)(1 + a_j)) (eps = +1:
// cos l = cos g_i cos g_j - eta sin g_i sin g_j, u = log tan(g/2)) is the same with the signs of
// the a's in the denominators turned:
//   sin^2(l/2) = x = (a_i + a_j + 2 eta r_i r_j) / ((1 + a_i)(1 + a_j)),   l = 2 asin(sqrt x) (x < 1),
//   d l / d u_i = 4 (a_i (1 - a_j) + eta r_i r_j (1 - a_i)) / ((1 + a_i)^2 (1 + a_j) sin l).
//
// Tangential faces (eps = +1, eta = 1 on the three sides): l_m = g_p + g_q, so h_m = s - l_m = g_m
// exactly, and the half-angle form tan^2(theta_m/2) = sinh g_p sinh g_q / (sinh(g_0 + g_1 + g_2)
// sinh g_m) has no cancellation at all; d l / d u = sinh g at either end, so
//   J_{m,m+1} = g_m sinh g_{m+1} (1 - cos theta_{m+1}),  J_{m,m} = -g_m sinh g_m (cos theta_{m+1} + cos theta_{m+2}).
//
// Ideal corners (the maximal packing: boundary vertices are horocycles, g = infinity, t = 1, not
// unknowns). For a finite circle v and a horocycle k, the distance of their centres grows like
// g_k + log P_vk with P_vk = cosh g_v + eta_vk sinh g_v, so in a face (i, j, k) with k ideal the
// cosine law at i tends to cos theta_i = (cosh c - e^delta)/sinh c, c = l_ij, delta = log(P_jk/P_ik),
// theta_k = 0; in half-angle form (no cancellation)
//   tan^2(theta_i/2) = e^{-(c + delta)} expm1(c + delta) / expm1(c - delta),   theta_j: delta -> -delta,
// the face existing iff |delta| < c. With two ideal corners j, k the angle at i is
// 1 - cos theta_i = w = (1 + eta_jk)/(P_ij P_ik), tan^2(theta_i/2) = w/(2 - w). Three ideal corners:
// every angle 0, area pi. Their derivatives: with T = tan^2(theta/2), d theta = (sin theta / 2) d log T,
// d log T_i = dA / expm1(A) - e^B dB / expm1(B) (A = c + delta, B = c - delta), and for two ideal
// corners d theta_i = sin theta_i / (2 - w) d log w; dP_vk/du_v = (sinh g_v + eta_vk cosh g_v) sinh g_v.
// In the tangential case (eta = 1, P = e^g) these are the closed forms tan(theta_i/2) = sqrt(t_j/t_i)
// (1 - t_i)/(1 + t_j) and (1 - t_i)/(2 sqrt t_i) with t = e^u = tanh(g/2).

#include <CGAL/Ricci_flow/Hyperbolic_geometry.h>
#include <CGAL/Ricci_flow/internal/geometry/elementary_functions.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// sinh^2(l/2) of the unified law for the edge ij (see the header comment); not positive or
/// not finite when the data give no length (a_v >= 1, or a negative value)
template <class FT>
FT hyperbolic_packing_x(const FT& u_i, const FT& u_j, int eps_i, int eps_j, const FT& eta)
{
  using std::exp;
  const FT r_i = exp(u_i), r_j = exp(u_j);
  const FT a_i = FT(eps_i) * r_i * r_i, a_j = FT(eps_j) * r_j * r_j;
  return (a_i + a_j + FT(2) * eta * r_i * r_j) / ((FT(1) - a_i) * (FT(1) - a_j));
}

/// the length of edge ij by the unified law and its derivatives d l/d u_i (`d_i`) and d l/d u_j
/// (`d_j`); false if the data give no length
template <class FT>
bool hyperbolic_packing_length(const FT& u_i, const FT& u_j, int eps_i, int eps_j, const FT& eta, FT& l, FT& d_i, FT& d_j)
{
  using std::exp;
  using std::sqrt;
  using std::sinh;
  const FT r_i = exp(u_i), r_j = exp(u_j);
  const FT a_i = FT(eps_i) * r_i * r_i, a_j = FT(eps_j) * r_j * r_j;
  const FT b_i = FT(1) - a_i, b_j = FT(1) - a_j;
  if(!(b_i > 0) || !(b_j > 0)) return false;
  const FT rr = eta * r_i * r_j;
  const FT x = (a_i + a_j + FT(2) * rr) / (b_i * b_j);
  if(!(x > 0) || !is_finite_value(x)) return false;
  l = FT(2) * asinh_of(FT(sqrt(x)));
  const FT sh = FT(2) * sqrt(x) * sqrt(FT(FT(1) + x)); // sinh l = 2 sinh(l/2) cosh(l/2)
  d_i = FT(4) * (a_i * (FT(1) + a_j) + rr * (FT(1) + a_i)) / (b_i * b_i * b_j * sh);
  d_j = FT(4) * (a_j * (FT(1) + a_i) + rr * (FT(1) + a_j)) / (b_j * b_j * b_i * sh);
  return true;
}

/// the length of edge ij by the spherical law and its derivatives; false if the data give no
/// length (x outside (0, 1))
template <class FT>
bool spherical_packing_length(const FT& u_i, const FT& u_j, int eps_i, int eps_j, const FT& eta, FT& l, FT& d_i, FT& d_j)
{
  using std::exp;
  using std::sqrt;
  using std::asin;
  const FT r_i = exp(u_i), r_j = exp(u_j);
  const FT a_i = FT(eps_i) * r_i * r_i, a_j = FT(eps_j) * r_j * r_j;
  const FT b_i = FT(1) + a_i, b_j = FT(1) + a_j;
  if(!(b_i > 0) || !(b_j > 0)) return false;
  const FT rr = eta * r_i * r_j;
  const FT x = (a_i + a_j + FT(2) * rr) / (b_i * b_j);
  if(!(x > 0) || !(x < FT(1))) return false;
  l = FT(2) * asin(FT(sqrt(x)));
  const FT sn = FT(2) * sqrt(x) * sqrt(FT(FT(1) - x)); // sin l = 2 sin(l/2) cos(l/2)
  d_i = FT(4) * (a_i * (FT(1) - a_j) + rr * (FT(1) - a_i)) / (b_i * b_i * b_j * sn);
  d_j = FT(4) * (a_j * (FT(1) - a_i) + rr * (FT(1) - a_j)) / (b_j * b_j * b_i * sn);
  return true;
}

/// the lengths and length derivatives of a face by the spherical law (as
/// `hyperbolic_packing_face_lengths()`)
template <class FT>
bool spherical_packing_face_lengths(const FT u[3], const int eps[3], const FT eta[3], FT l[3], Length_derivatives<FT>& d)
{
  for(int m = 0; m < 3; ++m) {
    const int p = (m + 1) % 3, q = (m + 2) % 3;
    if(!spherical_packing_length(u[p], u[q], eps[p], eps[q], eta[m], l[m], d.d[m][0], d.d[m][1])) return false;
  }
  return true;
}

/// the lengths and length derivatives of a face by the unified law: corner m has (u[m], eps[m]),
/// side m (opposite corner m, from corner m+1 to corner m+2) the coefficient eta[m]
template <class FT>
bool hyperbolic_packing_face_lengths(const FT u[3], const int eps[3], const FT eta[3], FT l[3], Length_derivatives<FT>& d)
{
  for(int m = 0; m < 3; ++m) {
    const int p = (m + 1) % 3, q = (m + 2) % 3;
    if(!hyperbolic_packing_length(u[p], u[q], eps[p], eps[q], eta[m], l[m], d.d[m][0], d.d[m][1])) return false;
  }
  return true;
}

/// the values of a finite circle (eps = +1) with t = e^u = tanh(g/2) < 1: cosh g and sinh g
template <class FT>
void circle_of(const FT& u, FT& cosh_g, FT& sinh_g)
{
  using std::exp;
  const FT t = exp(u), t2 = t * t, den = FT(1) - t2;
  cosh_g = (FT(1) + t2) / den;
  sinh_g = FT(2) * t / den;
}

/// the angles and block of a tangential face (eps = +1, eta = 1 on every side) from the conformal
/// factors u (< 0) of its corners, by the closed forms of the header comment; `l` receives the
/// lengths g_p + g_q. False if some u is not negative.
template <class FT>
bool tangential_face(const FT u[3], Triangle<FT>& t, Face_block<FT>& b, FT l[3])
{
  using std::sqrt;
  using std::atan2;
  using std::exp;
  using std::log;
  FT g[3], shg[3], E[3];
  for(int m = 0; m < 3; ++m) {
    if(!(u[m] < 0)) return false;
    // g = 2 atanh(t) = log((1 + t)/(1 - t)), with 1 - t = -expm1(u)
    const FT t_m = exp(u[m]), one_minus_t = -expm1_of(u[m]);
    g[m] = log1p_of(FT(FT(2) * t_m / one_minus_t));
    shg[m] = FT(2) * t_m / (one_minus_t * (FT(1) + t_m));
    E[m] = -expm1_of(FT(FT(-2) * g[m]));   // 1 - e^{-2 g}
  }
  const FT s = g[0] + g[1] + g[2];
  const FT Es = -expm1_of(FT(FT(-2) * s));
  for(int m = 0; m < 3; ++m) l[m] = g[(m + 1) % 3] + g[(m + 2) % 3];
  // the half-angle form of curved_triangle.h with h_m = g_m exactly
  FT y[3], x[3], q[3];
  for(int m = 0; m < 3; ++m) {
    const int p = (m + 1) % 3, n = (m + 2) % 3;
    const FT w = exp(-g[m]);
    const FT side = sqrt(E[p] * E[n]);
    y[m] = w * side;
    x[m] = sqrt(Es * E[m]);
    const FT El = -expm1_of(FT(FT(-2) * l[m])), Elp = -expm1_of(FT(FT(-2) * l[p])), Eln = -expm1_of(FT(FT(-2) * l[n]));
    q[m] = FT(2) * w * El * x[m] / (Elp * Eln * side);
  }
  if(!fill_angles(y, x, q, t)) return false;
  t.area = hyperbolic_triangle_area(l);
  for(int m = 0; m < 3; ++m) {
    const int p = (m + 1) % 3, n = (m + 2) % 3;
    b.off[m] = t.g[m] * shg[p] * (FT(1) - t.cos[p]);
    b.diag[m] = -t.g[m] * shg[m] * (t.cos[p] + t.cos[n]);
  }
  return true;
}

/// the angles (`t.angle`, `t.cos`; `t.g` unset) and the block of a face of an (eps = +1, eta)
/// packing with one or two ideal corners (`ideal[m]`: corner m is a horocycle; its u is not
/// read and its rows and columns of the block are 0), eta[m] on side m; the area is pi minus the
/// angle sum. False if the face does not exist (one ideal corner: |delta| >= c; two: w >= 2) or
/// a finite corner has u >= 0. Faces without ideal corners go through the unified law and the
/// geometry; three ideal corners have every angle 0 and no unknown.
template <class FT>
bool horocyclic_face(const FT u[3], const FT eta[3], const bool ideal[3], Triangle<FT>& t, Face_block<FT>& b)
{
  using std::sqrt;
  using std::atan2;
  using std::exp;
  using std::log;
  int n_ideal = 0;
  for(int m = 0; m < 3; ++m) n_ideal += ideal[m] ? 1 : 0;
  for(int m = 0; m < 3; ++m) { b.off[m] = FT(0); b.diag[m] = FT(0); t.angle[m] = FT(0); t.cos[m] = FT(1); t.g[m] = FT(0); }
  if(n_ideal == 0) return false;
  for(int m = 0; m < 3; ++m) if(!ideal[m] && !(u[m] < 0)) return false;
  const FT pi = pi_of<FT>();
  // P_vk = cosh g_v + eta_vk sinh g_v and dP_vk/du_v / P_vk for a finite v and an ideal k on side e
  auto P = [&](int v, int e, FT& value, FT& log_derivative) {
    FT ch, sh;
    circle_of(u[v], ch, sh);
    value = ch + eta[e] * sh;
    log_derivative = (sh + eta[e] * ch) * sh / value;
  };
  if(n_ideal == 3) { t.area = pi; return true; }
  if(n_ideal == 1) {
    int k = 0;
    while(!ideal[k]) ++k;
    const int i = (k + 1) % 3, j = (k + 2) % 3; // the finite corners, counter-clockwise after k
    // side k = ij (finite), side j = ki, side i = jk
    FT c, dc_i, dc_j;
    if(!hyperbolic_packing_length(u[i], u[j], 1, 1, eta[k], c, dc_i, dc_j)) return false;
    FT P_ik, L_ik, P_jk, L_jk;
    P(i, j, P_ik, L_ik);
    P(j, i, P_jk, L_jk);
    const FT delta = log(FT(P_jk / P_ik));
    const FT A = c + delta, B = c - delta;
    if(!(A > 0) || !(B > 0)) return false;
    const FT EA = expm1_of(A), EB = expm1_of(B);
    // tan^2(theta_i/2) = e^{-A} EA/EB, tan^2(theta_j/2) = e^{-B} EB/EA
    const FT yi = sqrt(FT(exp(-A) * EA)), xi = sqrt(EB);
    const FT yj = sqrt(FT(exp(-B) * EB)), xj = sqrt(EA);
    t.angle[i] = FT(2) * atan2(yi, xi);
    t.angle[j] = FT(2) * atan2(yj, xj);
    const FT ri = yi / xi, rj = yj / xj;
    t.cos[i] = (FT(1) - ri * ri) / (FT(1) + ri * ri);
    t.cos[j] = (FT(1) - rj * rj) / (FT(1) + rj * rj);
    const FT sin_i = FT(2) * ri / (FT(1) + ri * ri), sin_j = FT(2) * rj / (FT(1) + rj * rj);
    // dA, dB in u_i and u_j; delta = log P_jk - log P_ik
    const FT dA_i = dc_i - L_ik, dB_i = dc_i + L_ik, dA_j = dc_j + L_jk, dB_j = dc_j - L_jk;
    const FT fA = FT(1) / EA, fB = exp(B) / EB; // d log T_i = fA dA - fB dB
    const FT gB = FT(1) / EB, gA = exp(A) / EA; // d log T_j = gB dB - gA dA
    const FT Jii = sin_i / FT(2) * (fA * dA_i - fB * dB_i), Jij = sin_i / FT(2) * (fA * dA_j - fB * dB_j);
    const FT Jjj = sin_j / FT(2) * (gB * dB_j - gA * dA_j), Jji = sin_j / FT(2) * (gB * dB_i - gA * dA_i);
    b.diag[i] = Jii;
    b.diag[j] = Jjj;
    b.off[i] = FT(0.5) * (Jij + Jji); // halfedge i -> j; the two agree (an energy exists), averaged
    t.area = pi - t.angle[i] - t.angle[j];
    return true;
  }
  // two ideal corners: the finite corner i
  int i = 0;
  while(ideal[i]) ++i;
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  FT P_ij, L_ij, P_ik, L_ik;
  P(i, k, P_ij, L_ij); // side k = ij
  P(i, j, P_ik, L_ik); // side j = ki
  const FT w = (FT(1) + eta[i]) / (P_ij * P_ik); // eta on side i = jk
  if(!(w > 0) || !(w < FT(2))) return false;
  const FT y = sqrt(w), x = sqrt(FT(FT(2) - w));
  t.angle[i] = FT(2) * atan2(y, x);
  t.cos[i] = FT(1) - w;
  const FT sin_i = y * x; // sin theta = 2 sqrt(w(2 - w))/2
  b.diag[i] = -sin_i / (FT(2) - w) * (L_ij + L_ik);
  t.area = pi - t.angle[i];
  return true;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_CIRCLE_PACKING_LAWS_H
