// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_REPAIR_POLYGON_SOUP_H
#define CGAL_RICCI_FLOW_REPAIR_POLYGON_SOUP_H

/// \file repair_polygon_soup.h
/// The two repairs the package offers on request (never silently): merging points with equal
/// coordinates, and re-orienting the faces of an orientable soup consistently.

#include <CGAL/Ricci_flow/Polygon_soup.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

Merges the points of `soup` whose three coordinates are equal (compared exactly, as doubles;
`0.0` and `-0.0` are equal, NaN equals nothing): each group keeps its first point, in file order,
and the faces are re-indexed. A mesh written with its vertices split at texture or normal seams
(one OBJ vertex per distinct attribute) becomes one surface again.

`new_index` receives, for each point of the input soup, its index in the merged soup. Faces keep
their order and orientation; a face that uses two copies of one point then repeats a vertex,
which the input checks report (`REPEATED_FACE_VERTEX`). Indices out of range are kept as they
are (the checks report them).

\returns the number of points removed.
*/
inline std::size_t merge_duplicate_points(Polygon_soup& soup, std::vector<std::size_t>& new_index)
{
  const std::size_t n = soup.points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::vector<std::array<double, 3> >& p = soup.points;
  // lexicographic order with ties broken by index, so that each group's first point leads it
  std::sort(order.begin(), order.end(), [&p](std::size_t a, std::size_t b) {
    for(int k = 0; k < 3; ++k) {
      if(p[a][k] < p[b][k]) return true;
      if(p[b][k] < p[a][k]) return false;
    }
    return a < b;
  });
  auto equal = [&p](std::size_t a, std::size_t b) {
    return p[a][0] == p[b][0] && p[a][1] == p[b][1] && p[a][2] == p[b][2];
  };
  std::vector<std::size_t> representative(n);
  for(std::size_t i = 0; i < n; ++i)
    representative[order[i]] = (i > 0 && equal(order[i - 1], order[i])) ? representative[order[i - 1]] : order[i];
  new_index.assign(n, 0);
  std::vector<std::array<double, 3> > points;
  points.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    if(representative[i] == i) {
      new_index[i] = points.size();
      points.push_back(p[i]);
    } else
      new_index[i] = new_index[representative[i]]; // the representative comes first in file order
  }
  const std::size_t removed = n - points.size();
  if(removed == 0) return 0;
  for(std::vector<std::size_t>& f : soup.polygons)
    for(std::size_t& v : f)
      if(v < n) v = new_index[v];
  soup.points.swap(points);
  return removed;
}

/*!
\ingroup PkgRicciFlowRef

Reverses faces of `soup` so that every two faces that share an edge (an unordered pair of
consecutive corners, used by exactly two faces) traverse it in opposite directions. In each
connected component (through such edges) the orientation of the majority of its faces is kept,
and on a tie that of its first face.

`reversed`, if not null, receives one flag per face.

\pre The soup passed the input checks up to the orientation test (`check_polygon_soup()` returned
`Status::INCONSISTENT_ORIENTATION` or `Status::OK`): it is manifold and orientable. On a
non-orientable soup the result is some orientation that is still inconsistent.

\returns the number of faces reversed.
*/
inline std::size_t orient_polygon_soup_consistently(Polygon_soup& soup, std::vector<bool>* reversed = nullptr)
{
  const std::size_t nf = soup.polygons.size();
  struct Side { std::size_t a, b, face, corner; };
  std::vector<Side> sides;
  for(std::size_t f = 0; f < nf; ++f) {
    const std::vector<std::size_t>& t = soup.polygons[f];
    for(std::size_t k = 0; k < t.size(); ++k) {
      const std::size_t a = t[k], b = t[(k + 1) % t.size()];
      sides.push_back(Side{(std::min)(a, b), (std::max)(a, b), f, k});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.face < y.face);
  });
  // neighbours, with "traverse the shared edge in the same direction" flags
  std::vector<std::vector<std::pair<std::size_t, bool> > > adjacent(nf);
  for(std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while(j < sides.size() && sides[j].a == sides[i].a && sides[j].b == sides[i].b) ++j;
    if(j - i == 2 && sides[i].face != sides[i + 1].face) {
      const Side& x = sides[i];
      const Side& y = sides[i + 1];
      const bool same = soup.polygons[x.face][x.corner] == soup.polygons[y.face][y.corner];
      adjacent[x.face].emplace_back(y.face, same);
      adjacent[y.face].emplace_back(x.face, same);
    }
    i = j;
  }
  std::vector<signed char> flip(nf, -1); // relative to the component's first face
  std::deque<std::size_t> queue;
  std::vector<std::size_t> component;
  std::size_t count = 0;
  if(reversed) reversed->assign(nf, false);
  for(std::size_t s = 0; s < nf; ++s) {
    if(flip[s] >= 0) continue;
    component.clear();
    flip[s] = 0;
    queue.push_back(s);
    while(!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop_front();
      component.push_back(f);
      for(const std::pair<std::size_t, bool>& n : adjacent[f])
        if(flip[n.first] < 0) {
          flip[n.first] = static_cast<signed char>(n.second ? 1 - flip[f] : flip[f]);
          queue.push_back(n.first);
        }
    }
    std::size_t flipped_relative = 0;
    for(std::size_t f : component) flipped_relative += std::size_t(flip[f]);
    const bool invert = 2 * flipped_relative > component.size(); // reverse the minority
    for(std::size_t f : component)
      if((flip[f] != 0) != invert) {
        std::reverse(soup.polygons[f].begin() + 1, soup.polygons[f].end()); // keeps the first corner
        if(reversed) (*reversed)[f] = true;
        ++count;
      }
  }
  return count;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_REPAIR_POLYGON_SOUP_H
