// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_EUCLIDEAN_GEOMETRY_H
#define CGAL_RICCI_FLOW_EUCLIDEAN_GEOMETRY_H

/// \file Euclidean_geometry.h
/// The flat background geometry (curvature 0), a model of `BackgroundGeometry`.

#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>
#include <CGAL/Ricci_flow/internal/layout_checks.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// a point of the plane and a direction, the angle of a unit vector from +x (Euclidean_geometry::Frame)
template <class FT>
struct Planar_frame
{
  std::array<FT, 2> point; ///< where the frame is
  FT direction;            ///< the angle of its direction, in [-pi, pi] after `turn()`
};

/// 4A of a triangle with sides (a, b, c) in the number type FT, Kahan's ordering; 0 if not a
/// triangle (the template of `four_area()` of flip_to_delaunay.h, the same operations)
template <class FT>
FT four_area_t(FT a, FT b, FT c)
{
  using std::sqrt;
  using std::swap;
  if(a < b) swap(a, b);
  if(b < c) swap(b, c);
  if(a < b) swap(a, b);
  const FT f = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return f > 0 ? FT(sqrt(f)) : FT(0);
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef
\cgalModels `BackgroundGeometry`

Flat triangles. Every computation is the package's Euclidean arithmetic as the flow and the
layouts have always done it: the exact strict triangle inequality, Kahan's half-angle form of
the angles, the Ptolemy coordinate l itself, the planar layout of a quad for the isometric flip,
and Epick's orientation. Vertex scaling has the scale gauge: its Hessian is the cotangent
Laplacian, whose rows sum to 0.
*/
struct Euclidean_geometry
{
  static constexpr Geometry kind = Geometry::EUCLIDEAN; ///< `Geometry::EUCLIDEAN`
  static constexpr int curvature = 0;                   ///< flat
  static constexpr bool scale_gauge = true;             ///< a common u is a similarity
  static constexpr bool vertex_scaling_is_convex = true; ///< convex, with the constants as kernel
  /// double and binary128
  template <class FT>
  static constexpr bool supports = std::is_same<FT, double>::value || std::is_same<FT, internal::Quad>::value;
  /// a point of the plane
  template <class FT> using Point = std::array<FT, 2>;
  /// a point and the angle of a direction
  template <class FT> using Frame = internal::Planar_frame<FT>;

  /// the exact strict triangle inequality on the values (`internal::is_valid_euclidean_triangle()`)
  template <class FT>
  static bool is_valid_triangle(const FT& a, const FT& b, const FT& c)
  { return internal::is_valid_euclidean_triangle(a, b, c); }

  /// Kahan's angles, cotangents and 4A (exactly `internal::euclidean_triangle_angles()`); then
  /// the cosines of the angles, g[m] = 2 l_m / 4A and the area 4A / 4
  template <class FT>
  static bool triangle(const FT l[3], Triangle<FT>& t)
  {
    using std::cos;
    internal::Euclidean_triangle_angles_t<FT> k;
    if(!internal::euclidean_triangle_angles(l, k)) return false;
    for(int m = 0; m < 3; ++m) {
      t.angle[m] = k.angle[m];
      t.cot[m] = k.cot[m];
      t.cos[m] = cos(k.angle[m]);
      t.g[m] = FT(2) * l[m] / k.four_area;
    }
    t.four_area = k.four_area;
    t.area = k.four_area / FT(4);
    return true;
  }

  /// the chain rule d theta_m = g_m (dl_m - cos theta_{m+2} dl_{m+1} - cos theta_{m+1} dl_{m+2});
  /// with vertex scaling (dl/du = l/2 at both ends) it is the half-cotangent block,
  /// off[m] = cot(theta_{m+2}) / 2, diag[m] = -(off[m] + off[m+2])
  template <class FT>
  static void angle_block(const FT /*l*/[3], const Triangle<FT>& t, const Length_derivatives<FT>& dl, Face_block<FT>& out)
  {
    for(int m = 0; m < 3; ++m) {
      const int a = (m + 1) % 3, b = (m + 2) % 3;
      out.off[m] = t.g[m] * (dl.d[m][0] - t.cos[a] * dl.d[b][1]);
      out.diag[m] = -t.g[m] * (t.cos[b] * dl.d[a][1] + t.cos[a] * dl.d[b][0]);
    }
  }

  /// the area, 4A / 4
  template <class FT>
  static FT area(const FT /*l*/[3], const Triangle<FT>& t) { return t.four_area / FT(4); }

  /// |sum - 2 pi chi| <= tolerance; no area is implied
  template <class FT>
  static Gauss_bonnet gauss_bonnet(const FT& target_sum, long chi, const FT& tolerance)
  {
    using std::abs;
    Gauss_bonnet r;
    const FT residual = target_sum - internal::two_pi_of<FT>() * FT(chi);
    r.residual = static_cast<double>(residual);
    r.implied_area = 0;
    r.ok = abs(residual) <= tolerance;
    return r;
  }

  /// l itself (Ptolemy's relation and the lambda-length test on the lengths)
  template <class FT> static FT ptolemy_coordinate(const FT& l) { return l; }
  /// p itself
  template <class FT> static FT length_from_ptolemy(const FT& p) { return p; }

  /// the distance of k and l after laying out (i, j, k) above and (j, i, l) below the segment ij
  /// (`internal::euclidean_flip_length()`'s operations); negative if a face is invalid or the
  /// quad is not strictly convex (kl does not cross ij between i and j)
  template <class FT>
  static FT isometric_flip_length(const FT q[5])
  {
    using std::sqrt;
    const FT l_ik = q[0], l_jk = q[1], l_il = q[2], l_jl = q[3], l_ij = q[4];
    if(!is_valid_triangle(l_ij, l_jk, l_ik) || !is_valid_triangle(l_ij, l_jl, l_il)) return FT(-1);
    const FT xk = (l_ij * l_ij + l_ik * l_ik - l_jk * l_jk) / (2 * l_ij);
    const FT yk = internal::four_area_t(l_ij, l_jk, l_ik) / (2 * l_ij);
    const FT xl = (l_ij * l_ij + l_il * l_il - l_jl * l_jl) / (2 * l_ij);
    const FT yl = internal::four_area_t(l_ij, l_jl, l_il) / (2 * l_ij);
    const FT cross = (xk * yl + xl * yk) / (yk + yl); // where kl meets the line ij
    if(!(cross > 0 && cross < l_ij)) return FT(-1);
    return hypot_of(FT(xk - xl), FT(yk + yl));
  }

  /// the origin, direction +x
  template <class FT>
  static Frame<FT> root_frame() { Frame<FT> f; f.point = {{FT(0), FT(0)}}; f.direction = FT(0); return f; }
  /// the frame moved by `l` along its direction
  template <class FT>
  static Frame<FT> advance(const Frame<FT>& f, const FT& l)
  {
    using std::cos;
    using std::sin;
    Frame<FT> g = f;
    g.point = {{f.point[0] + l * cos(f.direction), f.point[1] + l * sin(f.direction)}};
    return g;
  }
  /// the frame turned counter-clockwise by `angle`, its direction wrapped into [-pi, pi]
  template <class FT>
  static Frame<FT> turn(const Frame<FT>& f, const FT& angle)
  {
    using std::remainder;
    Frame<FT> g = f;
    g.direction = remainder(FT(f.direction + angle), internal::two_pi_of<FT>());
    return g;
  }
  /// the frame's point
  template <class FT> static Point<FT> origin(const Frame<FT>& f) { return f.point; }
  /// |a - b|
  template <class FT>
  static FT distance(const Point<FT>& a, const Point<FT>& b) { return hypot_of(FT(a[0] - b[0]), FT(a[1] - b[1])); }
  /// the exact orientation of (a, b, c) on the values (Epick for double, rationals for binary128)
  template <class FT>
  static CGAL::Orientation orientation(const Point<FT>& a, const Point<FT>& b, const Point<FT>& c)
  {
    typedef internal::Layout_check_kernel<FT> C;
    return CGAL::orientation(C::point(a), C::point(b), C::point(c));
  }

private:
  template <class FT>
  static FT hypot_of(const FT& x, const FT& y) { using std::hypot; return hypot(x, y); }
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_EUCLIDEAN_GEOMETRY_H
