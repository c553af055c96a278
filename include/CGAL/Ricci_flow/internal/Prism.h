// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_PRISM_H
#define CGAL_RICCI_FLOW_INTERNAL_PRISM_H

// The prism of a triangle of a convex cap (Izmestiev 2008, section 2; paper section 6,
// Algorithm 1): a triangle with side lengths l and vertex heights h is placed with its vertices
// on three vertical lines; its vertical projection has the side lengths
//   lbar_ab = sqrt(l_ab^2 - (h_a - h_b)^2).
// The prism is the convex hull of the triangle and its projection. Its angles:
//   omega_a  = angle of the projected triangle at a = dihedral angle at the vertical edge over a;
//   alpha_ab = dihedral angle at the top edge ab, between the top face and the vertical face over
//              ab, inside the prism (pi/2 when the prism is flat, < pi/2 at a ridge).
// No coordinates are built (Algorithm 1 of the paper uses them; the closed forms below are the
// same numbers, see MATH_embedding.md section 6 and test_convex_cap.cpp).
//
// Closed forms used. Let g be the affine function on the projected triangle with g = h at the
// corners, u_ab the unit normal of the projected edge ab pointing into the triangle, A the area
// of the projected triangle. The outward normals of the top face and of the vertical face give
//   cos alpha_ab = -(grad g . u_ab) / sqrt(1 + |grad g|^2),
// and with grad g . t_ab = (h_b - h_a) / lbar_ab along the edge, lbar^2 + (h_a - h_b)^2 = l^2:
//   cot alpha_ab = -(grad g . u_ab) lbar_ab / l_ab.
//   grad g . u_ab = [ lbar_ab^2 (h_c - h_a) - (h_b - h_a)(lbar_ab^2 + lbar_ca^2 - lbar_bc^2)/2 ] / (2A lbar_ab).
// The derivative of the projected angles with respect to the heights, per prism (symmetric):
//   d omega_a / d h_b = d omega_b / d h_a = (grad g . u_ab) / lbar_ab = -l_ab cot alpha_ab / lbar_ab^2,
//   d omega_a / d h_a = -(d omega_a / d h_b + d omega_a / d h_c)   (a common vertical shift of the
//   three heights changes nothing).
// Both are checked against central finite differences in test_convex_cap.cpp.
//
// Existence of the prism is decided exactly on the double data (l, h):
//   lbar_ab^2 = l_ab^2 - (h_a - h_b)^2 > 0 for the three sides, and
//   16 A^2 = 2(xy + yz + zx) - (x^2 + y^2 + z^2) > 0 on x, y, z = the three lbar^2
//   (equivalent to the strict triangle inequalities of the lbar),
// with a floating-point fast path (safe relative margins), an interval filter and a Gmpq fallback,
// as in exact_predicates.h.

#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Gmpq.h>
#include <CGAL/enum.h>

#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// why a prism does not exist
enum class Prism_validity
{
  VALID,          ///< the three lbar^2 are positive and satisfy the strict triangle inequalities
  VERTICAL_EDGE,  ///< some |h_a - h_b| >= l_ab: the edge would be vertical or longer than its length
  DEGENERATE_BASE ///< the lbar violate a triangle inequality (the projection is flat or inverted)
};

/// lbar^2 = l^2 - (ha - hb)^2 on a generic number type (exact on Gmpq)
template <class NT>
NT projected_squared_length(const NT& l, const NT& ha, const NT& hb)
{
  const NT d = ha - hb;
  return l * l - d * d;
}

/// exact decision whether the prism of side lengths `l[k]` (edge from corner k to corner k+1)
/// and corner heights `h[k]` exists (interval filter, Gmpq fallback)
inline Prism_validity prism_validity_exact(const double l[3], const double h[3])
{
  for(int k = 0; k < 3; ++k) // non-finite data: no prism (and no NaN into Gmpq)
    if(!std::isfinite(l[k]) || !std::isfinite(h[k])) return Prism_validity::VERTICAL_EDGE;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    typedef CGAL::Interval_nt<false> I;
    I x[3];
    bool decided = true;
    for(int k = 0; k < 3; ++k) {
      x[k] = projected_squared_length(I(l[k]), I(h[k]), I(h[(k + 1) % 3]));
      if(x[k].sup() <= 0) return Prism_validity::VERTICAL_EDGE;
      if(!(x[k].inf() > 0)) decided = false;
    }
    if(decided) {
      const I s = sixteen_area_squared(x[0], x[1], x[2]);
      if(s.inf() > 0) return Prism_validity::VALID;
      if(s.sup() <= 0) return Prism_validity::DEGENERATE_BASE;
    }
  }
  typedef CGAL::Gmpq Q;
  Q x[3];
  for(int k = 0; k < 3; ++k) {
    x[k] = projected_squared_length(Q(l[k]), Q(h[k]), Q(h[(k + 1) % 3]));
    if(x[k].sign() <= 0) return Prism_validity::VERTICAL_EDGE;
  }
  return sixteen_area_squared(x[0], x[1], x[2]).sign() > 0 ? Prism_validity::VALID
                                                          : Prism_validity::DEGENERATE_BASE;
}

/// The geometry of one prism. Index conventions of `Intrinsic_triangulation`: edge k joins
/// corner k to corner k+1 (mod 3); corner k is opposite edge k+1.
struct Prism
{
  double lbar[3];      ///< projected length of edge k
  double lbar2[3];     ///< its square, l^2 - dh^2 formed as (l - dh)(l + dh)
  double omega[3];     ///< projected angle at corner k (dihedral at the vertical edge over k)
  double cot_alpha[3]; ///< cot of the dihedral angle at top edge k
  double alpha[3];     ///< dihedral angle at top edge k, in (0, pi)
  double d_omega[3];   ///< d omega_k / d h_{k+1} = d omega_{k+1} / d h_k (edge k)
  double four_area;    ///< 4 A of the projected triangle
};

/// computes the prism of side lengths `l` and corner heights `h`; false if the prism does not
/// exist (decided exactly) or its projected triangle is too flat for the rounded Heron factors
inline bool compute_prism(const double l[3], const double h[3], Prism& p,
                          Prism_validity* why = nullptr)
{
  if(why) *why = Prism_validity::VALID;
  bool safe = true;
  for(int k = 0; k < 3; ++k)
    if(!std::isfinite(l[k]) || !std::isfinite(h[k])) {
      if(why) *why = Prism_validity::VERTICAL_EDGE;
      return false;
    }
  for(int k = 0; k < 3; ++k) {
    const double dh = std::abs(h[k] - h[(k + 1) % 3]);
    const double a = l[k] - dh, b = l[k] + dh;
    p.lbar2[k] = a * b;
    // fast path: a = l - dh carries an absolute rounding error of a few ulps of l + |h_a| + |h_b|,
    // so with this margin lbar has a relative error below 1e-9, far inside the 1e-7 margins of the
    // triangle inequalities below; everything else goes to the exact test
    if(!(a > 1e-6 * (l[k] + std::abs(h[k]) + std::abs(h[(k + 1) % 3])))) safe = false;
    p.lbar[k] = (a > 0) ? std::sqrt(p.lbar2[k]) : 0.0;
  }
  if(safe) {
    const double x = p.lbar[0], y = p.lbar[1], z = p.lbar[2], s = x + y + z;
    safe = x < (y + z) - 1e-7 * s && y < (z + x) - 1e-7 * s && z < (x + y) - 1e-7 * s;
  }
  if(!safe) {
    const Prism_validity v = prism_validity_exact(l, h);
    if(why) *why = v;
    if(v != Prism_validity::VALID) return false;
  }
  Euclidean_triangle_angles t;
  if(!euclidean_triangle_angles(p.lbar, t)) {
    if(why) *why = Prism_validity::DEGENERATE_BASE;
    return false;
  }
  p.four_area = t.four_area;
  for(int k = 0; k < 3; ++k) p.omega[k] = t.angle[(k + 1) % 3]; // corner k is opposite edge k+1
  const double two_area = 0.5 * t.four_area;
  for(int k = 0; k < 3; ++k) {
    const int a = k, b = (k + 1) % 3, c = (k + 2) % 3;
    // edges: ab = k, bc = k+1, ca = k+2
    const double lab2 = p.lbar2[k], lbc2 = p.lbar2[b], lca2 = p.lbar2[c];
    const double num = lab2 * (h[c] - h[a]) - 0.5 * (h[b] - h[a]) * (lab2 + lca2 - lbc2);
    const double grad_u = num / (two_area * p.lbar[k]); // grad g . u_ab
    p.cot_alpha[k] = -grad_u * p.lbar[k] / l[k];
    p.alpha[k] = std::atan2(1.0, p.cot_alpha[k]);
    p.d_omega[k] = num / (two_area * lab2);
  }
  return true;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_PRISM_H
