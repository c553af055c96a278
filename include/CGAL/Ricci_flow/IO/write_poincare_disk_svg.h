// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_WRITE_POINCARE_DISK_SVG_H
#define CGAL_RICCI_FLOW_IO_WRITE_POINCARE_DISK_SVG_H

/// \file write_poincare_disk_svg.h
/// SVG drawings of layouts in the Poincare disk: every edge a hyperbolic geodesic, the arc of the
/// circle orthogonal to the unit circle (`geodesic_arc()`), not the chord.

#include <CGAL/Ricci_flow/IO/write_svg.h>
#include <CGAL/Ricci_flow/layout_poincare_disk.h>

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/*!
\ingroup PkgRicciFlowRef
adds the hyperbolic geodesic from `z1` to `z2` (points of the open unit disk) to `d`: the minor
arc of `geodesic_arc()`, or the straight segment of a diameter.
*/
inline void add_geodesic(Svg_drawing& d, const std::complex<double>& z1, const std::complex<double>& z2, const Svg_style& style)
{
  const Geodesic_arc a = geodesic_arc(z1, z2);
  const std::array<double, 2> p{{z1.real(), z1.imag()}}, q{{z2.real(), z2.imag()}};
  if(a.straight) d.add_polyline({p, q}, style);
  else d.add_arc(p, q, a.radius, a.counterclockwise, style);
}

/*!
\ingroup PkgRicciFlowRef
writes the Poincare-disk layout `corner_z` (one point per corner of `tri`, as
`Disk_layout_result::corner_z`) as an SVG file: the unit circle (the ideal boundary), every edge
once as a geodesic arc, edges whose two sides are laid out apart (cuts, the boundary) in
`boundary_color`, and the faces filled with `face_colors` (per face; empty: no fill) as the
polygons of their corners.
\returns `Status::OK` or `Status::FILE_NOT_WRITABLE`
*/
inline Status write_poincare_disk_svg(const std::string& filename, const Intrinsic_triangulation& tri,
                                      const std::vector<std::complex<double> >& corner_z,
                                      const std::vector<Rgb8>& face_colors = std::vector<Rgb8>(),
                                      const std::string& edge_color = "#555555", const std::string& boundary_color = "#000000",
                                      const std::string& title = "", double width = 800)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  Svg_drawing d;
  d.set_title(title);
  Svg_style disk; disk.stroke = "#2060c0"; disk.stroke_width = 1.2;
  d.add_circle({{0.0, 0.0}}, 1.0, disk);
  auto pt = [](const std::complex<double>& z) { return std::array<double, 2>{{z.real(), z.imag()}}; };
  if(face_colors.size() == tri.number_of_faces())
    for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
      Svg_style s; s.fill = svg_color(face_colors[f]); s.stroke = "none";
      d.add_polygon({pt(corner_z[3 * f]), pt(corner_z[3 * f + 1]), pt(corner_z[3 * f + 2])}, s);
    }
  Svg_style interior, boundary;
  interior.stroke = edge_color; interior.stroke_width = 0.5;
  boundary.stroke = boundary_color; boundary.stroke_width = 1.2;
  for(Index h = 0; h < Index(tri.number_of_halfedges()); ++h) {
    const Index t = tri.twin(h);
    const bool cut = t == Itr::null() || corner_z[h] != corner_z[Itr::next(t)] || corner_z[Itr::next(h)] != corner_z[t];
    if(!cut && h > t) continue;
    add_geodesic(d, corner_z[h], corner_z[Itr::next(h)], cut ? boundary : interior);
  }
  return d.write(filename, width);
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_WRITE_POINCARE_DISK_SVG_H
