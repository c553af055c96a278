// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_LAYOUT_DISK_LAYOUT_CHECKS_H
#define CGAL_RICCI_FLOW_INTERNAL_LAYOUT_DISK_LAYOUT_CHECKS_H

// Exact injectivity checks of a layout in the Poincare disk, on its double or binary128
// coordinates: every face positively oriented as a geodesic triangle, and the boundary a simple
// geodesic polygon (internal/disk_model_predicates.h). No constructions enter the decisions; the
// sweep that prunes the pairs of boundary segments uses rounded Klein coordinates with a margin
// far above their rounding error (geodesic segments are Klein chords, so the bounding box of a
// chord's end points contains it).

#include <CGAL/Ricci_flow/internal/disk_model_predicates.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>
#include <CGAL/Ricci_flow/internal/geometry/disk_frames.h>
#include <CGAL/Ricci_flow/internal/geometry/exact_conversion.h>

#include <algorithm>
#include <array>
#include <complex>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// number of faces (corners 3f, 3f+1, 3f+2) that are not strictly counter-clockwise as
/// geodesic triangles of the disk (exact)
template <class FT>
std::size_t count_non_positive_disk_faces(const std::vector<std::complex<FT> >& corner_z, std::size_t nf)
{
  std::size_t bad = 0;
  // (a non-finite point, which the exact predicate cannot take, makes its face count as not
  // positive; ideal points, on the unit circle up to rounding, are taken as they are)
  auto inside = [](const std::complex<FT>& w) { return is_finite_value(w.real()) && is_finite_value(w.imag()); };
  for(std::size_t f = 0; f < nf; ++f)
    if(!inside(corner_z[3 * f]) || !inside(corner_z[3 * f + 1]) || !inside(corner_z[3 * f + 2]) ||
       disk_orientation(corner_z[3 * f], corner_z[3 * f + 1], corner_z[3 * f + 2]) != CGAL::POSITIVE) ++bad;
  return bad;
}

/// number of pairs of geodesic segments of the closed polygon `poly` (points of the closed disk)
/// that meet improperly: non-adjacent segments with a common point, or adjacent segments that
/// overlap beyond their common vertex (exact)
template <class FT>
std::size_t count_disk_boundary_self_intersections(const std::vector<std::complex<FT> >& poly)
{
  const std::size_t n = poly.size();
  if(n < 3) return 1;
  // rounded Klein coordinates for the sweep; their error is a few ulps of 1, the margin 1e-9
  std::vector<std::array<double, 2> > k(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double x = to_double(poly[i].real()), y = to_double(poly[i].imag());
    const double w = 1 + (x * x + y * y);
    k[i] = {{2 * x / w, 2 * y / w}};
  }
  const double margin = 1e-9;
  auto xmin = [&](std::size_t i) { return (std::min)(k[i][0], k[(i + 1) % n][0]) - margin; };
  auto xmax = [&](std::size_t i) { return (std::max)(k[i][0], k[(i + 1) % n][0]) + margin; };
  auto ymin = [&](std::size_t i) { return (std::min)(k[i][1], k[(i + 1) % n][1]) - margin; };
  auto ymax = [&](std::size_t i) { return (std::max)(k[i][1], k[(i + 1) % n][1]) + margin; };
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b) || (xmin(a) == xmin(b) && a < b); });
  auto point = [&](std::size_t i) -> const std::complex<FT>& { return poly[i % n]; };
  std::size_t bad = 0;
  std::vector<std::size_t> active;
  for(std::size_t oi = 0; oi < n; ++oi) {
    const std::size_t i = order[oi];
    const double x0 = xmin(i);
    active.erase(std::remove_if(active.begin(), active.end(), [&](std::size_t j) { return xmax(j) < x0; }), active.end());
    for(std::size_t j : active) {
      if(ymax(j) < ymin(i) || ymax(i) < ymin(j)) continue;
      const bool adjacent_next = (j == (i + 1) % n), adjacent_prev = (i == (j + 1) % n);
      if(adjacent_next || adjacent_prev) {
        if(n == 3) continue; // a triangle's sides meet only at vertices unless degenerate (caught by orientation)
        const std::size_t first = adjacent_next ? i : j, second = adjacent_next ? j : i;
        const std::complex<FT>& a = point(first);
        const std::complex<FT>& m = point(first + 1);
        const std::complex<FT>& c = point(second + 1);
        if(disk_orientation(a, m, c) == CGAL::ZERO && !collinear_strictly_between(a, m, c)) ++bad;
        continue;
      }
      if(geodesic_segments_intersect(point(i), point(i + 1), point(j), point(j + 1))) ++bad;
    }
    active.push_back(i);
  }
  return bad;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_LAYOUT_DISK_LAYOUT_CHECKS_H
