// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_SPHERICAL_GEOMETRY_H
#define CGAL_RICCI_FLOW_SPHERICAL_GEOMETRY_H

/// \file Spherical_geometry.h
/// The spherical background geometry (curvature +1): the model of `BackgroundGeometry` whose
/// faces are geodesic triangles of the unit sphere.

#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>
#include <CGAL/Ricci_flow/internal/geometry/curved_triangle.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>
#include <CGAL/Ricci_flow/internal/geometry/sphere_frames.h>
#include <CGAL/Ricci_flow/internal/sphere_predicates.h>

#include <CGAL/enum.h>

#include <array>
#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
\cgalModels `BackgroundGeometry`

The unit sphere as the background geometry of a discrete metric: every face is a geodesic
triangle of curvature +1 with the given side lengths. A stateless traits class; every member is
static and templated on the number type `FT` (`double` or binary128, `internal::Quad`).

<b>Triangles.</b> Sides l_0, l_1, l_2 form a spherical triangle iff they satisfy the strict
triangle inequalities <em>and</em> l_0 + l_1 + l_2 < 2 pi (each side is then below pi); both are
decided exactly (`is_valid_triangle()`: the perimeter against an MPFR enclosure of 2 pi, refined
until it separates). Angles by tan^2(theta_m/2) = sin(s - l_p) sin(s - l_q) / (sin s sin(s - l_m)),
area by L'Huilier's tan(A/4) = sqrt(tan(s/2) tan((s-l_0)/2) tan((s-l_1)/2) tan((s-l_2)/2)), which
equals the angle excess theta_0 + theta_1 + theta_2 - pi.

<b>Derivatives.</b> g_m = sin l_m / (sin l_p sin l_q sin theta_m) and the chain rule of
`angle_block()`; for vertex scaling, sin(l_ij/2) = e^{(u_i + u_j)/2} sin(l0_ij/2) and
d l_ij / d u_i = tan(l_ij/2). The energy is <b>not</b> convex: growing every u grows the area and
every angle, so 1^T(-J)1 < 0 on every face; at the round metric the Hessian has the exact
three-dimensional kernel of the Moebius maps of the sphere (spanned by the vertex coordinates x,
y, z) and one negative eigenvalue, the scale.

<b>Gauss-Bonnet.</b> sum_i K_i = 2 pi chi - A: a target prescribing every curvature is admissible
iff it implies a positive area 2 pi chi - sum K.

<b>Flips.</b> The Ptolemy coordinate is sin(l/2) (half the chord): the lambda-length Delaunay test
on it is the empty-circumcap test, and the Ptolemy flip on it equals the isometric flip on a
quadrilateral inscribed in a circle of the sphere.

<b>Model space.</b> Points are vectors of R^3 (their directions on the unit sphere); frames are
rotations (a point and a direction). `orientation()` is the exact sign of det[p, q, r].
*/
struct Spherical_geometry
{
  /// the geometry's tag
  static constexpr Geometry kind = Geometry::SPHERICAL;
  /// the Gaussian curvature of the model space: Gauss-Bonnet reads sum K = 2 pi chi - curvature * area
  static constexpr int curvature = 1;
  /// false: the vertex-scaling Hessian has no constant kernel
  static constexpr bool scale_gauge = false;
  /// false: the vertex-scaling energy is not convex (see the class documentation)
  static constexpr bool vertex_scaling_is_convex = false;
  /// the number types the model runs in: `double` and binary128
  template <class FT>
  static constexpr bool supports = std::is_same<FT, double>::value || std::is_same<FT, internal::Quad>::value;
  /// a point of the model space: a vector of R^3 standing for its direction on the unit sphere
  template <class FT> using Point = std::array<FT, 3>;
  /// a point and a direction: a rotation, stored by its columns
  template <class FT> using Frame = internal::Sphere_frame<FT>;

  /// true iff `a`, `b`, `c` are the sides of a spherical triangle: positive, finite, strictly
  /// satisfying the triangle inequalities, and of perimeter below 2 pi, decided exactly
  template <class FT>
  static bool is_valid_triangle(const FT& a, const FT& b, const FT& c)
  {
    return internal::is_valid_euclidean_triangle(a, b, c) && internal::perimeter_below_two_pi(a, b, c);
  }

  /// fills `t` (angles, cosines, g factors, area; not the Euclidean `cot` and `four_area`) for the
  /// triangle with sides `l`;
  /// false if the rounded half-angle radicands are not positive (call it on valid triangles)
  template <class FT>
  static bool triangle(const FT l[3], Triangle<FT>& t)
  {
    if(!internal::spherical_triangle_angles(l, t)) return false;
    t.area = area(l, t);
    return t.area > 0;
  }

  /// the per-face block J_ab = d theta_a / d u_b from the scheme's length derivatives (chain rule)
  template <class FT>
  static void angle_block(const FT /*l*/[3], const Triangle<FT>& t,
                          const Length_derivatives<FT>& dl_du, Face_block<FT>& out)
  {
    internal::chain_rule_block(t, dl_du, out);
  }

  /// the area of the triangle with sides `l` (L'Huilier's formula)
  template <class FT>
  static FT area(const FT l[3], const Triangle<FT>& /*t*/ = Triangle<FT>())
  {
    return internal::spherical_triangle_area(l);
  }

  /// the admissibility of a target with the curvature sum `target_sum` at every vertex: the
  /// implied area 2 pi chi - target_sum must exceed `tolerance` (`residual` is the implied area too)
  template <class FT>
  static Gauss_bonnet gauss_bonnet(const FT& target_sum, long chi, const FT& tolerance)
  {
    Gauss_bonnet r;
    const FT implied = FT(2) * internal::pi_of<FT>() * FT(chi) - target_sum;
    r.implied_area = internal::to_double(implied);
    r.ok = implied > tolerance;
    r.residual = r.implied_area;
    return r;
  }

  /// the Ptolemy coordinate sin(l/2) (half the chord of the unit sphere)
  template <class FT>
  static FT ptolemy_coordinate(const FT& l) { using std::sin; return sin(l / FT(2)); }

  /// the length of Ptolemy coordinate `p`: 2 asin(p); NaN unless 0 <= p <= 1 (no such length)
  template <class FT>
  static FT length_from_ptolemy(const FT& p)
  {
    using std::asin;
    if(!(p >= FT(0) && p <= FT(1))) return std::numeric_limits<FT>::quiet_NaN();
    return FT(2) * asin(p);
  }

  /*!
  the length of the new diagonal kl when the edge ij between the faces (i, j, k) and (j, i, l)
  is flipped isometrically, q = (l_ik, l_jk, l_il, l_jl, l_ij): the spherical cosine law
  cos l_kl = cos l_ik cos l_il + sin l_ik sin l_il cos theta at i (theta = theta_i^{ijk} +
  theta_i^{jil}) in the form sin^2(d/2) = sin^2((l_ik - l_il)/2) + sin l_ik sin l_il sin^2(theta/2).
  A negative value if a face is not a valid triangle, the quadrilateral is not strictly convex
  (its angle at i or j reaches pi), or a new face would not be a valid triangle.
  */
  template <class FT>
  static FT isometric_flip_length(const FT q[5])
  {
    using std::sin;
    using std::sqrt;
    using std::asin;
    const FT l_ik = q[0], l_jk = q[1], l_il = q[2], l_jl = q[3], l_ij = q[4];
    if(!is_valid_triangle(l_ij, l_jk, l_ik) || !is_valid_triangle(l_ij, l_jl, l_il)) return FT(-1);
    const FT a[3] = {l_jk, l_ik, l_ij}, b[3] = {l_jl, l_il, l_ij}; // corners (i, j, k) and (i, j, l)
    Triangle<FT> ta, tb;
    if(!internal::spherical_triangle_angles(a, ta) || !internal::spherical_triangle_angles(b, tb)) return FT(-1);
    const FT pi = internal::pi_of<FT>();
    const FT theta_i = ta.angle[0] + tb.angle[0], theta_j = ta.angle[1] + tb.angle[1];
    if(!(theta_i < pi) || !(theta_j < pi)) return FT(-1);
    const FT sh = sin((l_ik - l_il) / FT(2)), sn = sin(theta_i / FT(2));
    const FT x = sh * sh + sin(l_ik) * sin(l_il) * sn * sn;
    if(!(x > 0) || !(x <= FT(1))) return FT(-1);
    const FT d = FT(2) * asin(FT(sqrt(x)));
    if(!is_valid_triangle(l_ik, d, l_il) || !is_valid_triangle(l_jk, d, l_jl)) return FT(-1);
    return d;
  }

  /// the frame at (0, 0, 1) with direction (1, 0, 0)
  template <class FT>
  static Frame<FT> root_frame() { return Frame<FT>(); }

  /// the frame moved by the spherical length `l` along its great circle
  template <class FT>
  static Frame<FT> advance(const Frame<FT>& f, const FT& l) { return internal::sphere_frame_advance(f, l); }

  /// the frame with its direction turned counter-clockwise (seen from outside) by `angle`
  template <class FT>
  static Frame<FT> turn(const Frame<FT>& f, const FT& angle) { return internal::sphere_frame_turn(f, angle); }

  /// the frame's point
  template <class FT>
  static Point<FT> origin(const Frame<FT>& f) { return f.p; }

  /// the point at spherical distance `l` along the frame's great circle
  template <class FT>
  static Point<FT> point_at(const Frame<FT>& f, const FT& l) { return internal::sphere_frame_point_at(f, l); }

  /// the spherical distance of the directions `a` and `b`
  template <class FT>
  static FT distance(const Point<FT>& a, const Point<FT>& b) { return internal::sphere_distance(a, b); }

  /// the exact orientation of the geodesic triangle (a, b, c) (POSITIVE: counter-clockwise seen
  /// from outside), the sign of det[a, b, c] on the values of the coordinates
  template <class FT>
  static CGAL::Orientation orientation(const Point<FT>& a, const Point<FT>& b, const Point<FT>& c)
  {
    return internal::sphere_orientation(a, b, c);
  }
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_SPHERICAL_GEOMETRY_H
