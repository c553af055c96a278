// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_CHECKERBOARD_H
#define CGAL_RICCI_FLOW_CHECKERBOARD_H

/// \file checkerboard.h
/// Checkerboard texture mapping (the paper's section 5 and figure 7): texture coordinates from
/// any layout, conformal as laid out or skewed by a shear, the checkerboard image, and how far
/// the squares of the texture stay squares on the surface.

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The similarity z -> scale z + offset that `checkerboard_uv()` applied after its shear (so the
layout is (t - offset) / scale, then unsheared).
*/
struct Uv_similarity
{
  double scale = 1;                                  ///< the uniform scale
  std::array<double, 2> offset = {{0.0, 0.0}};       ///< the translation after the scale
};

/*!
\ingroup PkgRicciFlowRef
returns texture coordinates from the layout `uv` (any number of points, for example one per
corner): the points are first skewed by the shear (u, v) -> (u + shear v, v), which is conformal
only for `shear` = 0 (figure 7's skewed fundamental domain: its squares become parallelograms),
then moved and scaled uniformly so that their bounding box is centred in the unit square with its
longer side of length `fill` (so a conformal layout stays conformal); `similarity`, if given,
receives that move and scale. Non-finite points map to (0, 0).
*/
inline std::vector<std::array<double, 2> > checkerboard_uv(const std::vector<std::array<double, 2> >& uv, double shear = 0,
                                                           double fill = 1, Uv_similarity* similarity = nullptr)
{
  std::vector<std::array<double, 2> > t(uv.size(), std::array<double, 2>{{0.0, 0.0}});
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  bool first = true;
  for(std::size_t i = 0; i < uv.size(); ++i) {
    const double a = uv[i][0] + shear * uv[i][1], b = uv[i][1];
    if(!std::isfinite(a) || !std::isfinite(b)) continue;
    t[i] = std::array<double, 2>{{a, b}};
    if(first) { lo[0] = hi[0] = a; lo[1] = hi[1] = b; first = false; }
    lo[0] = (std::min)(lo[0], a); hi[0] = (std::max)(hi[0], a);
    lo[1] = (std::min)(lo[1], b); hi[1] = (std::max)(hi[1], b);
  }
  const double side = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  const double s = side > 0 ? fill / side : 1;
  if(similarity != nullptr) {
    similarity->scale = s;
    for(int k = 0; k < 2; ++k) similarity->offset[std::size_t(k)] = 0.5 - s * 0.5 * (lo[k] + hi[k]);
  }
  for(std::size_t i = 0; i < uv.size(); ++i) {
    if(!std::isfinite(uv[i][0]) || !std::isfinite(uv[i][1])) continue;
    for(int k = 0; k < 2; ++k) t[i][std::size_t(k)] = 0.5 + s * (t[i][std::size_t(k)] - 0.5 * (lo[k] + hi[k]));
  }
  return t;
}

/*!
\ingroup PkgRicciFlowRef
returns a `size` x `size` checkerboard of `squares` x `squares` squares, alternately `dark` and
`light` (the square at the texture origin, bottom left, is dark), with a thin line of `line`
colour along every square's side so that the grid reads at any scale.
*/
inline Image checkerboard_image(std::size_t size = 512, std::size_t squares = 16, Rgb8 dark = Rgb8{{40, 40, 40}},
                                Rgb8 light = Rgb8{{235, 235, 225}}, Rgb8 line = Rgb8{{200, 40, 40}})
{
  Image im(size, size, light);
  if(squares == 0) squares = 1;
  const double cell = double(size) / double(squares);
  for(std::size_t y = 0; y < size; ++y)
    for(std::size_t x = 0; x < size; ++x) {
      const double fx = (double(x) + 0.5) / cell, fy = (double(size - 1 - y) + 0.5) / cell;
      const std::size_t i = std::size_t(fx), j = std::size_t(fy);
      const double dx = fx - double(i), dy = fy - double(j);
      const double edge = 0.6 / cell; // about one pixel
      if(dx < edge || dx > 1 - edge || dy < edge || dy > 1 - edge) im.set(x, y, line);
      else im.set(x, y, (i + j) % 2 == 0 ? dark : light);
    }
  return im;
}

/*!
\ingroup PkgRicciFlowRef
How the texture's squares look on the surface: per face, from the affine map of the face's
texture triangle onto its triangle in space (the Jacobian J, 3 x 2), the aspect ratio
sigma_max / sigma_min of J (1: a small texture square stays a square, up to a rotation and a
scale), the angle between the images of the texture's u and v axes minus 90 degrees, and the
face's area in space (the weight of the statistics).
*/
struct Texture_distortion
{
  std::vector<double> aspect_ratio;      ///< per face; infinity for a degenerate face
  std::vector<double> angle_error;       ///< per face, |angle(J e_u, J e_v) - 90| in degrees
  std::vector<double> area;              ///< per face, its area in space
  double mean_aspect_ratio = 0;          ///< area-weighted mean over the non-degenerate faces
  double median_aspect_ratio = 0;        ///< area-weighted median
  double max_aspect_ratio = 0;           ///< largest
  double mean_angle_error = 0;           ///< area-weighted mean, degrees
  std::size_t degenerate_faces = 0;      ///< faces with a degenerate texture or space triangle
};

/*!
\ingroup PkgRicciFlowRef
measures `Texture_distortion` of the texture coordinates `corner_uv` (one per corner of `tri`)
on the surface with the vertex positions `positions` (one per vertex of `tri`). A conformal map
has aspect ratios and angle errors that tend to 1 and 0 under refinement; the shear s of
`checkerboard_uv()` gives the ratio ((sqrt(s^2 + 4) + |s|) / 2)^2 on a flat surface.
*/
inline Texture_distortion texture_distortion(const Intrinsic_triangulation& tri,
                                             const std::vector<std::array<double, 3> >& positions,
                                             const std::vector<std::array<double, 2> >& corner_uv)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t nf = tri.number_of_faces();
  Texture_distortion d;
  d.aspect_ratio.assign(nf, std::numeric_limits<double>::infinity());
  d.angle_error.assign(nf, 90.0);
  d.area.assign(nf, 0.0);
  std::vector<std::pair<double, double> > weighted; // (ratio, area)
  double total = 0, sum_ratio = 0, sum_angle = 0;
  for(Index f = 0; f < Index(nf); ++f) {
    const std::array<double, 3>& p0 = positions[tri.origin(3 * f)];
    const std::array<double, 3>& p1 = positions[tri.origin(3 * f + 1)];
    const std::array<double, 3>& p2 = positions[tri.origin(3 * f + 2)];
    const std::array<double, 2>& q0 = corner_uv[3 * f];
    const std::array<double, 2>& q1 = corner_uv[3 * f + 1];
    const std::array<double, 2>& q2 = corner_uv[3 * f + 2];
    const double a = q1[0] - q0[0], b = q2[0] - q0[0], c = q1[1] - q0[1], e = q2[1] - q0[1];
    const double det = a * e - b * c;
    double P[3][2]; // [p1 - p0, p2 - p0]
    for(int k = 0; k < 3; ++k) { P[k][0] = p1[std::size_t(k)] - p0[std::size_t(k)]; P[k][1] = p2[std::size_t(k)] - p0[std::size_t(k)]; }
    const double cx = P[1][0] * P[2][1] - P[2][0] * P[1][1], cy = P[2][0] * P[0][1] - P[0][0] * P[2][1],
                 cz = P[0][0] * P[1][1] - P[1][0] * P[0][1];
    d.area[f] = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    if(!(std::abs(det) > 0) || !(d.area[f] > 0)) { ++d.degenerate_faces; continue; }
    // J = P Q^{-1}, Q^{-1} = [e -b; -c a] / det
    double J[3][2];
    for(int k = 0; k < 3; ++k) {
      J[k][0] = (P[k][0] * e - P[k][1] * c) / det;
      J[k][1] = (-P[k][0] * b + P[k][1] * a) / det;
    }
    double g11 = 0, g12 = 0, g22 = 0;
    for(int k = 0; k < 3; ++k) { g11 += J[k][0] * J[k][0]; g12 += J[k][0] * J[k][1]; g22 += J[k][1] * J[k][1]; }
    const double tr = g11 + g22, disc = std::sqrt((std::max)(0.0, 0.25 * (g11 - g22) * (g11 - g22) + g12 * g12));
    const double lmax = 0.5 * tr + disc, lmin = 0.5 * tr - disc;
    d.aspect_ratio[f] = lmin > 0 ? std::sqrt(lmax / lmin) : std::numeric_limits<double>::infinity();
    const double cosang = g12 / std::sqrt(g11 * g22);
    d.angle_error[f] = std::abs(std::acos((std::max)(-1.0, (std::min)(1.0, cosang))) * 180 / 3.14159265358979323846 - 90);
    if(!std::isfinite(d.aspect_ratio[f])) { ++d.degenerate_faces; continue; }
    total += d.area[f];
    sum_ratio += d.area[f] * d.aspect_ratio[f];
    sum_angle += d.area[f] * d.angle_error[f];
    d.max_aspect_ratio = (std::max)(d.max_aspect_ratio, d.aspect_ratio[f]);
    weighted.emplace_back(d.aspect_ratio[f], d.area[f]);
  }
  if(total > 0) {
    d.mean_aspect_ratio = sum_ratio / total;
    d.mean_angle_error = sum_angle / total;
    std::sort(weighted.begin(), weighted.end());
    double acc = 0;
    for(const auto& w : weighted) { acc += w.second; if(acc >= 0.5 * total) { d.median_aspect_ratio = w.first; break; } }
  }
  return d;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_CHECKERBOARD_H
