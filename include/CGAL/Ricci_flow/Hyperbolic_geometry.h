// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_HYPERBOLIC_GEOMETRY_H
#define CGAL_RICCI_FLOW_HYPERBOLIC_GEOMETRY_H

/// \file Hyperbolic_geometry.h
/// The hyperbolic background geometry (curvature -1): the model of `BackgroundGeometry` whose
/// faces are geodesic triangles of the hyperbolic plane, placed in the Poincare disk.

#include <CGAL/Ricci_flow/internal/disk_model_predicates.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>
#include <CGAL/Ricci_flow/internal/geometry/curved_triangle.h>
#include <CGAL/Ricci_flow/internal/geometry/disk_frames.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>

#include <CGAL/enum.h>

#include <cmath>
#include <type_traits>
#include <complex>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
\cgalModels `BackgroundGeometry`

The hyperbolic plane as the background geometry of a discrete metric: every face is a geodesic
triangle of curvature -1 with the given side lengths. A stateless traits class; every member is
static and templated on the number type `FT` (`double` or binary128, `internal::Quad`).

<b>Triangles.</b> Sides l_0, l_1, l_2 (side m opposite corner m) form a hyperbolic triangle iff
they satisfy the strict triangle inequalities, the same condition as in the plane
(`is_valid_triangle()`, decided exactly). Angles by the half-angle form
tan^2(theta_m/2) = sinh(s - l_p) sinh(s - l_q) / (sinh s sinh(s - l_m)), s the half perimeter,
written without overflow for long sides; area by L'Huilier's formula
tan(A/4) = sqrt(tanh(s/2) tanh((s-l_0)/2) tanh((s-l_1)/2) tanh((s-l_2)/2)), which equals the angle
defect pi - (theta_0 + theta_1 + theta_2).

<b>Derivatives.</b> d theta_m = g_m (dl_m - cos theta_q dl_p - cos theta_p dl_q) with
g_m = sinh l_m / (sinh l_p sinh l_q sin theta_m); `angle_block()` combines it with a scheme's
d l / d u by the chain rule. For vertex scaling, sinh(l_ij/2) = e^{(u_i + u_j)/2} sinh(l0_ij/2) and
d l_ij / d u_i = tanh(l_ij/2); the energy is then strictly convex (Bobenko, Pinkall, Springborn
2015), so the Hessian -sum_f J^f is positive definite and has no gauge.

<b>Gauss-Bonnet.</b> sum_i K_i = 2 pi chi + A for every hyperbolic metric (A the total area), so a
target prescribing every curvature is admissible iff it implies a positive area.

<b>Flips.</b> The Ptolemy coordinate is sinh(l/2) (Penner's lambda-length of the decorated ideal
triangulation): the Ptolemy flip on it keeps the discrete conformal class and equals the isometric
flip on a quadrilateral inscribed in a circle or a horocycle.

<b>Model space.</b> Points are complex numbers of the Poincare disk |z| < 1; frames are elements
of SU(1,1) (a point and a direction). `orientation()` is exact and is the orientation of the
geodesic triangle, which differs from that of the Euclidean triangle of the three points
(see `internal/disk_model_predicates.h` for the counterexample and the predicate).
*/
struct Hyperbolic_geometry
{
  /// the geometry's tag
  static constexpr Geometry kind = Geometry::HYPERBOLIC;
  /// the Gaussian curvature of the model space: Gauss-Bonnet reads sum K = 2 pi chi - curvature * area
  static constexpr int curvature = -1;
  /// false: the vertex-scaling Hessian has no constant kernel (no gauge to fix)
  static constexpr bool scale_gauge = false;
  /// true: the vertex-scaling energy is strictly convex
  static constexpr bool vertex_scaling_is_convex = true;
  /// the number types the model runs in: `double` and binary128
  template <class FT>
  static constexpr bool supports = std::is_same<FT, double>::value || std::is_same<FT, internal::Quad>::value;
  /// a point of the model space: the Poincare disk
  template <class FT> using Point = std::complex<FT>;
  /// a point and a direction: an element (a, b) of SU(1,1)
  template <class FT> using Frame = internal::Disk_frame<FT>;

  /// true iff `a`, `b`, `c` are the sides of a hyperbolic triangle: positive, finite and strictly
  /// satisfying the triangle inequalities, decided exactly on the values
  template <class FT>
  static bool is_valid_triangle(const FT& a, const FT& b, const FT& c)
  {
    return internal::is_valid_euclidean_triangle(a, b, c);
  }

  /// fills `t` (angles, cosines, g factors, area; not the Euclidean `cot` and `four_area`) for the
  /// triangle with sides `l`
  /// (side m opposite corner m); false if the rounded half-angle radicands are not positive
  /// (call it on valid triangles)
  template <class FT>
  static bool triangle(const FT l[3], Triangle<FT>& t)
  {
    if(!internal::hyperbolic_triangle_angles(l, t)) return false;
    t.area = area(l, t);
    return t.area > 0;
  }

  /// the per-face block J_ab = d theta_a / d u_b from the scheme's length derivatives `dl_du`
  /// (chain rule; `out.off[m]` = J_{m,m+1}, `out.diag[m]` = J_{m,m})
  template <class FT>
  static void angle_block(const FT /*l*/[3], const Triangle<FT>& t,
                          const Length_derivatives<FT>& dl_du, Face_block<FT>& out)
  {
    internal::chain_rule_block(t, dl_du, out);
  }

  /// the area of the triangle with sides `l` (L'Huilier's formula; `t` is not needed)
  template <class FT>
  static FT area(const FT l[3], const Triangle<FT>& /*t*/ = Triangle<FT>())
  {
    return internal::hyperbolic_triangle_area(l);
  }

  /// the admissibility of a target with the curvature sum `target_sum` at every vertex on a
  /// surface of Euler characteristic `chi`: the implied area target_sum - 2 pi chi must exceed
  /// `tolerance`; `residual` is the implied area too (negative or below the tolerance: refused)
  template <class FT>
  static Gauss_bonnet gauss_bonnet(const FT& target_sum, long chi, const FT& tolerance)
  {
    Gauss_bonnet r;
    const FT implied = target_sum - FT(2) * internal::pi_of<FT>() * FT(chi);
    r.implied_area = internal::to_double(implied);
    r.ok = implied > tolerance;
    r.residual = r.implied_area;
    return r;
  }

  /// the Ptolemy coordinate sinh(l/2) (the lambda-length)
  template <class FT>
  static FT ptolemy_coordinate(const FT& l) { using std::sinh; return sinh(l / FT(2)); }

  /// the length of Ptolemy coordinate `p`: 2 asinh(p)
  template <class FT>
  static FT length_from_ptolemy(const FT& p) { return FT(2) * internal::asinh_of(p); }

  /*!
  the length of the new diagonal kl when the edge ij between the faces (i, j, k) and (j, i, l)
  is flipped isometrically, q = (l_ik, l_jk, l_il, l_jl, l_ij): the hyperbolic cosine law at i
  with the angle theta = theta_i^{ijk} + theta_i^{jil}, in the form sinh^2(d/2) =
  sinh^2((l_ik - l_il)/2) + sinh l_ik sinh l_il sin^2(theta/2). A negative value if a face is not
  a valid triangle or the quadrilateral is not strictly convex (its angle at i or j reaches pi).
  */
  template <class FT>
  static FT isometric_flip_length(const FT q[5])
  {
    using std::sinh;
    using std::sin;
    using std::sqrt;
    const FT l_ik = q[0], l_jk = q[1], l_il = q[2], l_jl = q[3], l_ij = q[4];
    if(!is_valid_triangle(l_ij, l_jk, l_ik) || !is_valid_triangle(l_ij, l_jl, l_il)) return FT(-1);
    const FT a[3] = {l_jk, l_ik, l_ij}, b[3] = {l_jl, l_il, l_ij}; // corners (i, j, k) and (i, j, l)
    Triangle<FT> ta, tb;
    if(!internal::hyperbolic_triangle_angles(a, ta) || !internal::hyperbolic_triangle_angles(b, tb)) return FT(-1);
    const FT pi = internal::pi_of<FT>();
    const FT theta_i = ta.angle[0] + tb.angle[0], theta_j = ta.angle[1] + tb.angle[1];
    if(!(theta_i < pi) || !(theta_j < pi)) return FT(-1);
    const FT sh = sinh((l_ik - l_il) / FT(2)), sn = sin(theta_i / FT(2));
    const FT x = sh * sh + sinh(l_ik) * sinh(l_il) * sn * sn;
    if(!(x > 0) || !internal::is_finite_value(x)) return FT(-1);
    return FT(2) * internal::asinh_of(FT(sqrt(x)));
  }

  /// the frame at the origin with direction +x
  template <class FT>
  static Frame<FT> root_frame() { return Frame<FT>(); }

  /// the frame moved by the hyperbolic length `l` along its geodesic
  template <class FT>
  static Frame<FT> advance(const Frame<FT>& f, const FT& l) { return internal::frame_advance(f, l); }

  /// the frame with its direction turned counter-clockwise by `angle`
  template <class FT>
  static Frame<FT> turn(const Frame<FT>& f, const FT& angle) { return internal::frame_turn(f, angle); }

  /// the frame's point
  template <class FT>
  static Point<FT> origin(const Frame<FT>& f) { return internal::frame_origin(f); }

  /// the point at hyperbolic distance `l` along the frame's ray (= `origin(advance(f, l))`, one
  /// product fewer)
  template <class FT>
  static Point<FT> point_at(const Frame<FT>& f, const FT& l) { return internal::frame_point_at(f, l); }

  /// the end of the frame's ray on the unit circle (an ideal point)
  template <class FT>
  static Point<FT> ideal_point(const Frame<FT>& f) { return internal::frame_ideal_point(f); }

  /// the hyperbolic distance of two points of the disk
  template <class FT>
  static FT distance(const Point<FT>& a, const Point<FT>& b) { return internal::disk_distance(a, b); }

  /// the exact orientation of the geodesic triangle (a, b, c) of the closed disk (POSITIVE:
  /// counter-clockwise), on the values of the coordinates
  template <class FT>
  static CGAL::Orientation orientation(const Point<FT>& a, const Point<FT>& b, const Point<FT>& c)
  {
    return internal::disk_orientation(a, b, c);
  }
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_HYPERBOLIC_GEOMETRY_H
