// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_LAYOUT_CHECKS_H
#define CGAL_RICCI_FLOW_INTERNAL_LAYOUT_CHECKS_H

// Exact injectivity checks of a planar layout on its double coordinates: orientation of every
// face and simplicity of the boundary polygon (filtered exact predicates of Epick; no
// constructions, so no exact number type is ever needed for the result).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Layout_kernel;

/// number of faces (corners 3f, 3f+1, 3f+2) that are not strictly counter-clockwise
inline std::size_t count_non_positive_faces(const std::vector<std::array<double, 2> >& corner_uv, std::size_t nf)
{
  typedef Layout_kernel::Point_2 P;
  std::size_t bad = 0;
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& a = corner_uv[3 * f]; const auto& b = corner_uv[3 * f + 1]; const auto& c = corner_uv[3 * f + 2];
    if(CGAL::orientation(P(a[0], a[1]), P(b[0], b[1]), P(c[0], c[1])) != CGAL::LEFT_TURN) ++bad;
  }
  return bad;
}

/// number of pairs of segments of the closed polygon `poly` that meet improperly: non-adjacent
/// segments that intersect, or adjacent segments that overlap beyond their common vertex.
/// Sweep over x with bounding boxes; exact segment predicates.
inline std::size_t count_boundary_self_intersections(const std::vector<std::array<double, 2> >& poly)
{
  typedef Layout_kernel::Point_2 P;
  typedef Layout_kernel::Segment_2 S;
  const std::size_t n = poly.size();
  if(n < 3) return 1;
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  auto xmin = [&](std::size_t i) { return (std::min)(poly[i][0], poly[(i + 1) % n][0]); };
  auto xmax = [&](std::size_t i) { return (std::max)(poly[i][0], poly[(i + 1) % n][0]); };
  auto ymin = [&](std::size_t i) { return (std::min)(poly[i][1], poly[(i + 1) % n][1]); };
  auto ymax = [&](std::size_t i) { return (std::max)(poly[i][1], poly[(i + 1) % n][1]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b) || (xmin(a) == xmin(b) && a < b); });
  auto point = [&](std::size_t i) { return P(poly[i % n][0], poly[i % n][1]); };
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
        // common vertex m; the other ends a (of the first) and c (of the second)
        const std::size_t first = adjacent_next ? i : j, second = adjacent_next ? j : i;
        const P a = point(first), m = point(first + 1), c = point(second + 1);
        if(n == 3) continue; // a triangle's sides only meet at vertices unless degenerate (caught by orientation)
        if(CGAL::collinear(a, m, c) && !CGAL::collinear_are_strictly_ordered_along_line(a, m, c)) ++bad;
        continue;
      }
      if(CGAL::do_intersect(S(point(i), point(i + 1)), S(point(j), point(j + 1)))) ++bad;
    }
    active.push_back(i);
  }
  return bad;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_LAYOUT_CHECKS_H
