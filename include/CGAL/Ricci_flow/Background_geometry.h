// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_BACKGROUND_GEOMETRY_H
#define CGAL_RICCI_FLOW_BACKGROUND_GEOMETRY_H

/// \file Background_geometry.h
/// The background geometries of a flow: the runtime tag `Geometry`, the concept
/// `BackgroundGeometry` and its models.

#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>
#include <CGAL/Ricci_flow/Euclidean_geometry.h>
// the curved models, where they exist (they are written in parallel; each header is self-contained)
#if __has_include(<CGAL/Ricci_flow/Hyperbolic_geometry.h>)
#include <CGAL/Ricci_flow/Hyperbolic_geometry.h>
#endif
#if __has_include(<CGAL/Ricci_flow/Spherical_geometry.h>)
#include <CGAL/Ricci_flow/Spherical_geometry.h>
#endif

#ifdef DOXYGEN_RUNNING
/*!
\ingroup PkgRicciFlowConcepts
\cgalConcept

A background geometry: a stateless traits class that says everything that depends on the
curvature of the model space whose geodesic triangles the faces are. The conformal schemes decide
how lengths depend on the conformal factors u; the geometry decides what a triangle with given
lengths is. Every member is static and templated on the number type `FT` (`double` or
`internal::Quad`, binary128), except the constants.

Conventions: a face's corners are m = 0, 1, 2 (the origins of halfedges 3f + m), side m is
opposite corner m (see `Triangle`, `Length_derivatives`, `Face_block`).

\cgalHasModel `CGAL::Ricci_flow::Euclidean_geometry`
\cgalHasModel `CGAL::Ricci_flow::Hyperbolic_geometry`
\cgalHasModel `CGAL::Ricci_flow::Spherical_geometry`

What a new geometry needs: this model file, its value in `Geometry` and its include above, one
line per supported scheme in the scheme dispatch, and an instance of the conformance test
(test/Ricci_flow/test_geometries.cpp).
*/
class BackgroundGeometry
{
public:
  /// its runtime tag
  static constexpr Geometry kind;
  /// the curvature of the model space, 0, -1 or +1: Gauss-Bonnet reads sum k = 2 pi chi - curvature A
  static constexpr int curvature;
  /// true iff growing every u by the same amount is a similarity (E only): the Hessian of vertex
  /// scaling then has the constants as kernel, its rows sum to 0, and the flow pins one vertex
  static constexpr bool scale_gauge;
  /// true iff the vertex-scaling energy is convex (E: convex with the kernel of `scale_gauge`; H:
  /// strictly convex; S: not convex)
  static constexpr bool vertex_scaling_is_convex;
  /// true for the number types the model runs in
  template <class FT> static constexpr bool supports;
  /// a point of the model space (E: `std::array<FT, 2>`; H: a complex number in the Poincare disk)
  template <class FT> using Point = unspecified_type;
  /// a point with a unit direction, for placing triangles one after the other
  template <class FT> using Frame = unspecified_type;

  /// true iff a, b, c are the side lengths of a non-degenerate triangle of the model space,
  /// decided exactly on the values of `FT`
  template <class FT> static bool is_valid_triangle(const FT& a, const FT& b, const FT& c);
  /// the angles, their cosines, the factors g and the area of the face with sides `l`; false if
  /// the (rounded) computation finds no triangle
  template <class FT> static bool triangle(const FT l[3], Triangle<FT>& t);
  /// the face's block d theta / du from its trigonometry and the scheme's dl/du (chain rule)
  template <class FT> static void angle_block(const FT l[3], const Triangle<FT>& t,
                                              const Length_derivatives<FT>& dl_du, Face_block<FT>& out);
  /// the area of the face
  template <class FT> static FT area(const FT l[3], const Triangle<FT>& t);
  /// whether a target whose every vertex has a prescribed curvature, summing to `target_sum`, is
  /// compatible with Gauss-Bonnet on a surface of Euler characteristic `chi`
  template <class FT> static Gauss_bonnet gauss_bonnet(const FT& target_sum, long chi, const FT& tolerance);
  /// the coordinate in which Ptolemy flips and the lambda-length Delaunay test are written (E: l;
  /// H: sinh(l/2); S: sin(l/2)), and its inverse
  template <class FT> static FT ptolemy_coordinate(const FT& l);
  /// the inverse of `ptolemy_coordinate()`
  template <class FT> static FT length_from_ptolemy(const FT& p);
  /// the length of the new diagonal kl of the quad q = (l_ik, l_jk, l_il, l_jl, l_ij) laid out in
  /// the model space (an isometric flip); negative if a face is invalid or the quad is not strictly convex
  template <class FT> static FT isometric_flip_length(const FT q[5]);
  /// the frame at the model's origin, pointing along +x
  template <class FT> static Frame<FT> root_frame();
  /// the frame moved by `l` along its geodesic, keeping its direction (parallel transport)
  template <class FT> static Frame<FT> advance(const Frame<FT>& f, const FT& l);
  /// the frame turned counter-clockwise by `angle` at its point
  template <class FT> static Frame<FT> turn(const Frame<FT>& f, const FT& angle);
  /// the point of a frame
  template <class FT> static Point<FT> origin(const Frame<FT>& f);
  /// the geodesic distance of two points
  template <class FT> static FT distance(const Point<FT>& a, const Point<FT>& b);
  /// the orientation of the geodesic triangle (a, b, c), decided exactly on the values of `FT`
  template <class FT> static CGAL::Orientation orientation(const Point<FT>& a, const Point<FT>& b, const Point<FT>& c);
};
#endif // DOXYGEN_RUNNING

#endif // CGAL_RICCI_FLOW_BACKGROUND_GEOMETRY_H
