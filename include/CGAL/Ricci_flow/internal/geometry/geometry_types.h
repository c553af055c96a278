// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_GEOMETRY_TYPES_H
#define CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_GEOMETRY_TYPES_H

// The vocabulary shared by the models of the concept `BackgroundGeometry` (Background_geometry.h):
// the runtime tag of a geometry and the plain structs through which a model hands a face's
// trigonometry to the schemes and the flow engine. Every model header includes this one (and not
// Background_geometry.h, which includes the models).
//
// Corner and side conventions of a face f with halfedges 3f, 3f+1, 3f+2 (Intrinsic_triangulation):
// corner m is the origin of halfedge 3f+m, and side m (length l[m]) is the side opposite corner m,
// the edge of halfedge 3f+(m+1)%3, joining corners m+1 and m+2 (indices mod 3).

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The background geometry of a flow: the curvature of the model space whose triangles the faces
are. Each value has a model of the concept `BackgroundGeometry` (Background_geometry.h).
*/
enum class Geometry
{
  EUCLIDEAN,  ///< flat triangles (curvature 0): `Euclidean_geometry`, the package's geometry so far
  HYPERBOLIC, ///< hyperbolic triangles (curvature -1): `Hyperbolic_geometry`
  SPHERICAL   ///< spherical triangles (curvature +1): `Spherical_geometry`
};

/// \ingroup PkgRicciFlowRef
/// the name of a geometry as the reports write it: "euclidean", "hyperbolic", "spherical"
inline const char* geometry_name(Geometry g)
{
  switch(g) {
    case Geometry::EUCLIDEAN: return "euclidean";
    case Geometry::HYPERBOLIC: return "hyperbolic";
    case Geometry::SPHERICAL: return "spherical";
  }
  return "unknown"; // not reached for valid enumerators
}

/*!
\ingroup PkgRicciFlowRef
The trigonometry of one face from its three side lengths, as `BackgroundGeometry::triangle()`
fills it; index m is corner m and side m opposite it.
*/
template <class FT>
struct Triangle
{
  FT angle[3];  ///< the angle at corner m, in (0, pi)
  FT cos[3];    ///< the cosine of `angle[m]` (from the angle or an equivalent stable form, never the raw cosine law)
  /// the factor of the angle's differential: d theta_m = g[m] (dl_m - cos theta_{m+2} dl_{m+1} - cos theta_{m+1} dl_{m+2});
  /// l_m / (l_{m+1} l_{m+2} sin theta_m) in E, with sinh (H) or sin (S) of the lengths
  FT g[3];
  FT area;      ///< the area of the face in the model space
  FT cot[3];    ///< Euclidean only: the cotangent of `angle[m]` (unset by the other models)
  FT four_area; ///< Euclidean only: 4A by Kahan's ordering of Heron's factors (unset by the other models)
};

/*!
\ingroup PkgRicciFlowRef
How a face's side lengths depend on the conformal factors of its corners: `d[m][0]` is
dl_m / du at corner m+1 and `d[m][1]` at corner m+2 (side m joins them). A scheme fills it
(vertex scaling: l/2 in E, tanh(l/2) in H, tan(l/2) in S, at both ends).
*/
template <class FT>
struct Length_derivatives
{
  FT d[3][2]; ///< dl_m/du_{m+1}, dl_m/du_{m+2}
};

/*!
\ingroup PkgRicciFlowRef
The derivative of a face's angles in the conformal factors of its corners, symmetric for every
scheme with an energy: `off[m]` = d theta_m / du_{m+1} = d theta_{m+1} / du_m (halfedge 3f+m
goes from corner m to corner m+1), `diag[m]` = d theta_m / du_m.
*/
template <class FT>
struct Face_block
{
  FT off[3];  ///< d theta_m / du_{m+1} (= d theta_{m+1} / du_m)
  FT diag[3]; ///< d theta_m / du_m
};

/*!
\ingroup PkgRicciFlowRef
What Gauss-Bonnet says of a target whose every vertex has a prescribed curvature:
sum k = 2 pi chi - curvature A, so E needs the sum to be 2 pi chi, and H and S need the area it
implies to be positive.
*/
struct Gauss_bonnet
{
  bool ok = false;           ///< the target is compatible with the geometry (within the tolerance)
  double implied_area = 0;   ///< the area the sum implies, (2 pi chi - sum k) / curvature; 0 in E
  double residual = 0;       ///< E: sum k - 2 pi chi; H, S: how far the implied area is from 0 (negative: refused)
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_GEOMETRY_GEOMETRY_TYPES_H
