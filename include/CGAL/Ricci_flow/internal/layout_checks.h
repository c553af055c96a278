// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_LAYOUT_CHECKS_H
#define CGAL_RICCI_FLOW_INTERNAL_LAYOUT_CHECKS_H

// Exact injectivity checks of a planar layout on its double coordinates: orientation of every
// face and simplicity of the boundary polygon (filtered exact predicates of Epick; no
// constructions, so no exact number type is ever needed for the result). On extended-precision
// coordinates (internal/extended_precision.h) the same checks run on their exact rational values.

#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Layout_kernel;

/// the kernel of the exact checks on coordinates of type `FT`, and the conversion of a position
template <class FT> struct Layout_check_kernel;
template <> struct Layout_check_kernel<double>
{
  typedef Layout_kernel K;
  static K::Point_2 point(const std::array<double, 2>& p) { return K::Point_2(p[0], p[1]); }
};
template <> struct Layout_check_kernel<Quad>
{
  typedef CGAL::Simple_cartesian<CGAL::Gmpq> K; // exact values of the Quad coordinates
  static K::Point_2 point(const std::array<Quad, 2>& p) { return K::Point_2(to_gmpq(p[0]), to_gmpq(p[1])); }
};

/// number of faces (corners 3f, 3f+1, 3f+2) that are not strictly counter-clockwise
template <class FT>
std::size_t count_non_positive_faces(const std::vector<std::array<FT, 2> >& corner_uv, std::size_t nf)
{
  typedef Layout_check_kernel<FT> C;
  std::size_t bad = 0;
  for(std::size_t f = 0; f < nf; ++f)
    if(CGAL::orientation(C::point(corner_uv[3 * f]), C::point(corner_uv[3 * f + 1]), C::point(corner_uv[3 * f + 2])) != CGAL::LEFT_TURN)
      ++bad;
  return bad;
}

/// number of pairs of segments of the closed polygon `poly` that meet improperly: non-adjacent
/// segments that intersect, or adjacent segments that overlap beyond their common vertex.
/// Sweep over x with bounding boxes; exact segment predicates.
template <class FT>
std::size_t count_boundary_self_intersections(const std::vector<std::array<FT, 2> >& poly)
{
  typedef Layout_check_kernel<FT> C;
  typedef typename C::K::Point_2 P;
  typedef typename C::K::Segment_2 S;
  const std::size_t n = poly.size();
  if(n < 3) return 1;
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  auto xmin = [&](std::size_t i) { return (std::min)(poly[i][0], poly[(i + 1) % n][0]); };
  auto xmax = [&](std::size_t i) { return (std::max)(poly[i][0], poly[(i + 1) % n][0]); };
  auto ymin = [&](std::size_t i) { return (std::min)(poly[i][1], poly[(i + 1) % n][1]); };
  auto ymax = [&](std::size_t i) { return (std::max)(poly[i][1], poly[(i + 1) % n][1]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b) || (xmin(a) == xmin(b) && a < b); });
  std::vector<P> points; // (each converted once: for binary128 an exact rational conversion)
  points.reserve(n);
  for(const std::array<FT, 2>& q : poly) points.push_back(C::point(q));
  auto point = [&](std::size_t i) -> const P& { return points[i % n]; };
  std::size_t bad = 0;
  std::vector<std::size_t> active;
  for(std::size_t oi = 0; oi < n; ++oi) {
    const std::size_t i = order[oi];
    const FT x0 = xmin(i);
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
