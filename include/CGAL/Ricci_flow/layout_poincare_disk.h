// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_LAYOUT_POINCARE_DISK_H
#define CGAL_RICCI_FLOW_LAYOUT_POINCARE_DISK_H

/// \file layout_poincare_disk.h
/// Layout of a hyperbolic metric on a disk (or a surface cut open to a disk) in the Poincare
/// disk, per corner, with exact injectivity checks; the geodesic arcs for drawing it.

#include <CGAL/Ricci_flow/Hyperbolic_geometry.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/layout_planar.h>
#include <CGAL/Ricci_flow/internal/geometry/disk_frames.h>
#include <CGAL/Ricci_flow/internal/layout/disk_layout_checks.h>
#include <CGAL/Ricci_flow/internal/layout/face_growing.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The outcome of a layout in the Poincare disk: the fields of `Layout_result`, where the length
error compares hyperbolic distances of the placed corners with the metric, and the positions.
*/
struct Disk_layout_result : Layout_result
{
  /// the position of corner `c` (vertex `itr.origin(c)` in face `c/3`) in the unit disk
  std::vector<std::complex<double> > corner_z;
};

namespace internal {

/// `layout_poincare_disk()` in the number type `FT` of the lengths and positions (`double` or
/// binary128); `corner_z` receives the positions
template <class FT>
Layout_result layout_poincare_disk_t(const Intrinsic_triangulation& itr, const std::vector<FT>& lengths,
                                     std::vector<std::complex<FT> >& corner_z, const std::vector<char>& cut_edges)
{
  using std::abs;
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Hyperbolic_geometry G;
  typedef typename G::template Frame<FT> Frame;
  Layout_result r;
  const std::size_t nf = itr.number_of_faces(), nh = itr.number_of_halfedges();
  auto fail = [&r](Status s, const std::string& d) { r.status = s; r.message = std::string(status_message(s)) + d; return r; };
  if(nf == 0) return fail(Status::EMPTY_MESH, "");
  // corner angles
  std::vector<Triangle<FT> > tri(nf);
  for(Index f = 0; f < Index(nf); ++f) {
    FT l[3];
    for(int k = 0; k < 3; ++k) l[k] = lengths[itr.edge(Itr::next(3 * f + Index(k)))];
    if(!G::is_valid_triangle(l[0], l[1], l[2]) || !G::triangle(l, tri[f]))
      return fail(Status::TRIANGLE_INEQUALITY_VIOLATED, " (face " + std::to_string(itr.input_face(f)) + ")");
  }
  Face_growing_plan plan;
  bool has_cut = false, connected = false;
  make_face_growing_plan(itr, lengths, cut_edges, plan, has_cut, connected);
  r.cut_edges = plan.cut_edges;
  if(!has_cut) return fail(Status::WRONG_TOPOLOGY, " (a closed surface needs a cut graph to be laid out)");
  if(!connected) return fail(Status::WRONG_TOPOLOGY, " (the cut surface is not connected)");
  const std::vector<Index>& wedge = plan.wedge;
  // Frames per halfedge (origin, direction along the halfedge), propagated by products only:
  // no position is ever recomputed from positions (see layout_planar.h for why)
  std::vector<Frame> F(nh);
  std::vector<std::complex<FT> > wpos(nh);
  std::vector<char> wset(nh, 0);
  auto set_w = [&](Index c, const std::complex<FT>& z) { const Index w = wedge[c]; if(!wset[w]) { wset[w] = 1; wpos[w] = z; } };
  const FT pi = pi_of<FT>();
  auto angle = [&](Index c) -> const FT& { return tri[Itr::face(c)].angle[c % 3]; };
  auto len = [&](Index h) -> const FT& { return lengths[itr.edge(h)]; };
  {
    const Index c0 = 3 * plan.root, c1 = c0 + 1, c2 = c0 + 2;
    F[c0] = G::template root_frame<FT>();
    const Frame f02 = G::turn(F[c0], angle(c0));           // at c0 towards c2
    F[c1] = G::turn(G::turn(G::advance(F[c0], len(c0)), pi), FT(-angle(c1)));
    F[c2] = G::turn(G::advance(f02, len(c2)), pi);
    set_w(c0, G::origin(F[c0]));
    set_w(c1, G::point_at(F[c0], len(c0)));
    set_w(c2, G::point_at(f02, len(c2)));
  }
  for(const Index t : plan.entering) {
    // in face g: t runs A -> B (its twin, B -> A, is placed), prev(t) is the apex C
    const Index ca = t, cb = Itr::next(t), cc = Itr::prev(t);
    const Frame& back = F[itr.twin(t)];                       // at B towards A
    F[ca] = G::turn(G::advance(back, len(t)), pi);            // at A towards B
    F[cb] = G::turn(back, FT(-angle(cb)));                    // at B towards C
    const Frame a_to_c = G::turn(F[ca], angle(ca));           // at A towards C
    if(len(cc) <= len(cb)) {                                  // place C from A (shorter lever)
      set_w(cc, G::point_at(a_to_c, len(cc)));
    } else {                                                  // from B
      set_w(cc, G::point_at(F[cb], len(cb)));
    }
    F[cc] = G::turn(G::advance(a_to_c, len(cc)), pi);         // at C towards A
  }
  corner_z.resize(nh);
  for(Index c = 0; c < Index(nh); ++c) corner_z[c] = wpos[wedge[c]];
  // the exact checks need points of the open disk: beyond the resolution of FT a position rounds
  // onto (or outside) the unit circle
  for(const std::complex<FT>& w : corner_z)
    if(!is_finite_value(w.real()) || !is_finite_value(w.imag()) || !(squared_modulus(w) < FT(1)))
      return fail(Status::LAYOUT_NOT_INJECTIVE, " (a corner is farther from the root face than the number type resolves, about "
                                                "36 in hyperbolic distance for double: its position rounds onto the unit circle)");
  r.per_vertex = single_position_per_vertex(itr, wedge);
  for(Index h = 0; h < Index(nh); ++h) {
    const FT l = len(h);
    const FT e = abs(FT(G::distance(corner_z[h], corner_z[Itr::next(h)]) - l)) / l;
    if(!(e <= r.max_relative_length_error)) r.max_relative_length_error = to_double(e);
  }
  // exact checks
  r.flipped_faces = count_non_positive_disk_faces(corner_z, nf);
  std::vector<Index> loop;
  if(!cut_boundary_loop(itr, cut_edges, loop))
    return fail(Status::WRONG_TOPOLOGY, " (the cut surface has several boundary loops: not a disk)");
  r.boundary_corners = loop;
  std::vector<std::complex<FT> > poly;
  poly.reserve(loop.size());
  for(Index h : loop) poly.push_back(corner_z[h]);
  r.boundary_intersections = count_disk_boundary_self_intersections(poly);
  if(r.flipped_faces > 0)
    return fail(Status::LAYOUT_NOT_INJECTIVE, " (" + std::to_string(r.flipped_faces) + " faces not positively oriented)");
  if(r.boundary_intersections > 0)
    return fail(Status::LAYOUT_BOUNDARY_NOT_SIMPLE, " (" + std::to_string(r.boundary_intersections) + " intersecting boundary segment pairs)");
  r.injective = true;
  r.status = Status::OK;
  r.message = status_message(Status::OK);
  return r;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

lays out the hyperbolic metric `lengths` (per edge: every face a hyperbolic triangle) of a disk
in the Poincare disk, per corner: `corner_z[c]` of the result is the position of corner `c`
(vertex `itr.origin(c)` in face `c/3`). The surface is cut along `cut_edges` (one flag per edge;
empty = no cut) and along nothing else; a closed surface or a surface with several boundaries
needs a cut to a disk (for a closed hyperbolic surface, a cut graph from a system of loops).

Faces are grown in the order of `layout_planar()` (from the face farthest from the boundary in
the dual graph; Dijkstra with the cost log(1 + lever/shared edge) per crossing). The first face
has its first corner at 0 and its first side along the positive real axis. Each halfedge carries
a frame of SU(1,1) (its origin and direction), obtained from its neighbour's by a translation
along the shared edge and a rotation by a corner angle; the new vertex is the point at its
distance along the frame of the shared edge's end with the shorter lever. Positions are never
recomputed from positions, and frames are renormalised after every product.

Then two exact tests (on the double coordinates): every face positively oriented as a geodesic
triangle (the sign of det[1 + |z|^2, x, y], not the orientation of the Euclidean triangle of the
vertices), and the boundary a simple geodesic polygon. The layout is injective iff both pass;
otherwise the status says which failed (`corner_z` is filled anyway).
`max_relative_length_error` compares the hyperbolic distances of the placed corners with the
metric. The metric must be hyperbolic-flat at every vertex that is not on the boundary or on the
cut (angle sum 2 pi, up to the flow's accuracy); the layout does not check this.

Double coordinates resolve points up to hyperbolic distance about 36 from the root; a deeper
layout loses its positions to rounding (1 - |z| ~ 2 e^{-d}).

\return the status: `OK`, `EMPTY_MESH`, `TRIANGLE_INEQUALITY_VIOLATED`, `WRONG_TOPOLOGY` (no cut
on a closed surface, the cut surface not connected, or not a disk), `LAYOUT_NOT_INJECTIVE` or
`LAYOUT_BOUNDARY_NOT_SIMPLE`.
*/
inline Disk_layout_result layout_poincare_disk(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                               const std::vector<char>& cut_edges = std::vector<char>())
{
  Disk_layout_result r;
  static_cast<Layout_result&>(r) = internal::layout_poincare_disk_t<double>(itr, lengths, r.corner_z, cut_edges);
  return r;
}

/*!
\ingroup PkgRicciFlowRef
The geodesic through two points of the Poincare disk, as a drawing needs it: a diameter
(`straight`), or an arc of the circle orthogonal to the unit circle with centre `centre` and radius
`radius`, from the first point to the second, counter-clockwise around the centre if
`counterclockwise` (in SVG, whose y axis points down, that is the sweep flag 0 after mapping
y to -y).
*/
struct Geodesic_arc
{
  bool straight = true;                ///< the geodesic is a diameter: draw the straight segment
  std::complex<double> centre;         ///< the centre of the circle (when not straight)
  double radius = 0;                   ///< its radius, sqrt(|centre|^2 - 1)
  bool counterclockwise = false;       ///< the minor arc from z1 to z2 turns counter-clockwise around the centre
};

/*!
\ingroup PkgRicciFlowRef
returns the geodesic arc from `z1` to `z2` (points of the open unit disk): the circle through them
orthogonal to the unit circle, whose centre c solves Re(conj(c) z_m) = (1 + |z_m|^2)/2 for
m = 1, 2 (radius sqrt(|c|^2 - 1)), or the diameter when the two points are collinear with 0 up to
`straight_tolerance` (|Im(conj(z1) z2)| relative to |z1||z2|, and when one point is 0).
*/
inline Geodesic_arc geodesic_arc(const std::complex<double>& z1, const std::complex<double>& z2,
                                 double straight_tolerance = 1e-12)
{
  Geodesic_arc a;
  const double det = z1.real() * z2.imag() - z1.imag() * z2.real(); // Im(conj(z1) z2)
  if(!(std::abs(det) > straight_tolerance * std::abs(z1) * std::abs(z2))) return a;
  const double r1 = 0.5 * (1 + std::norm(z1)), r2 = 0.5 * (1 + std::norm(z2));
  // cx x_m + cy y_m = r_m
  const double cx = (r1 * z2.imag() - r2 * z1.imag()) / det, cy = (z1.real() * r2 - z2.real() * r1) / det;
  a.straight = false;
  a.centre = std::complex<double>(cx, cy);
  a.radius = std::sqrt((std::max)(0.0, std::norm(a.centre) - 1));
  const std::complex<double> p = z1 - a.centre, q = z2 - a.centre;
  a.counterclockwise = p.real() * q.imag() - p.imag() * q.real() > 0;
  return a;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_LAYOUT_POINCARE_DISK_H
