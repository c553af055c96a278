// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_LAYOUT_FACE_GROWING_H
#define CGAL_RICCI_FLOW_INTERNAL_LAYOUT_FACE_GROWING_H

// The combinatorial part of a layout by face growing, independent of the geometry that places
// the faces: the wedges (corners of one vertex not separated by the cut, which share a
// position), the root (a face farthest from the cut boundary in the dual graph), the order in
// which faces are entered (Dijkstra on the dual graph with the cost log(1 + lever/shared) + 1e-3
// per crossing, so that needles are not entered through their short side), and the boundary loop
// of the cut surface. The order only depends on the lengths, never on positions, and is the order
// of layout_planar.h (the same priority queue, the same ties).

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the face-growing schedule of a cut surface
struct Face_growing_plan
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<Index> wedge;    ///< per corner, the representative corner of its wedge
  Index root = 0;              ///< the first face
  std::vector<Index> entering; ///< per later face in placement order: its halfedge whose twin is placed
  std::size_t cut_edges = 0;   ///< the number of edges flagged in the cut
};

/// a halfedge is on the cut boundary if it is a boundary halfedge or its edge is cut
inline bool is_cut_halfedge(const Intrinsic_triangulation& itr, const std::vector<char>& cut_edges,
                            Intrinsic_triangulation::Index h)
{
  return itr.is_boundary_halfedge(h) || (!cut_edges.empty() && cut_edges[itr.edge(h)]);
}

/// the wedges of the cut surface: corner c and the corner next(twin(c)) of the same vertex in the
/// neighbouring face are joined across every uncut edge
inline std::vector<Intrinsic_triangulation::Index> corner_wedges(const Intrinsic_triangulation& itr,
                                                                 const std::vector<char>& cut_edges)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t nh = itr.number_of_halfedges();
  std::vector<Index> wedge(nh);
  for(Index c = 0; c < Index(nh); ++c) wedge[c] = c;
  auto find = [&](Index x) { while(wedge[x] != x) { wedge[x] = wedge[wedge[x]]; x = wedge[x]; } return x; };
  for(Index c = 0; c < Index(nh); ++c) {
    if(is_cut_halfedge(itr, cut_edges, c)) continue;
    const Index d = Intrinsic_triangulation::next(itr.twin(c));
    const Index a = find(c), b = find(d);
    if(a != b) wedge[(std::max)(a, b)] = (std::min)(a, b);
  }
  for(Index c = 0; c < Index(nh); ++c) find(c);
  return wedge;
}

/// the schedule; false if the surface has no cut boundary (a closed surface needs a cut graph)
/// or the cut surface is not connected (`connected` tells which)
template <class FT>
bool make_face_growing_plan(const Intrinsic_triangulation& itr, const std::vector<FT>& lengths,
                            const std::vector<char>& cut_edges, Face_growing_plan& plan, bool& has_cut, bool& connected)
{
  typedef Intrinsic_triangulation::Index Index;
  typedef Intrinsic_triangulation Itr;
  const std::size_t nf = itr.number_of_faces();
  plan = Face_growing_plan();
  for(std::size_t e = 0; e < cut_edges.size(); ++e) plan.cut_edges += cut_edges[e] ? 1 : 0;
  plan.wedge = corner_wedges(itr, cut_edges);
  auto is_cut = [&](Index h) { return is_cut_halfedge(itr, cut_edges, h); };
  // dual distance to the cut boundary, for the root
  std::vector<int> depth(nf, -1);
  std::deque<Index> dq;
  for(Index f = 0; f < Index(nf); ++f)
    for(int k = 0; k < 3; ++k) if(is_cut(3 * f + Index(k))) { depth[f] = 0; dq.push_back(f); break; }
  has_cut = !dq.empty();
  connected = false;
  if(!has_cut) return false;
  while(!dq.empty()) {
    const Index f = dq.front(); dq.pop_front();
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k);
      if(is_cut(h)) continue;
      const Index g = Itr::face(itr.twin(h));
      if(depth[g] < 0) { depth[g] = depth[f] + 1; dq.push_back(g); }
    }
  }
  Index root = 0;
  for(Index f = 0; f < Index(nf); ++f) if(depth[f] > depth[root]) root = f;
  plan.root = root;
  // Dijkstra over the dual graph
  std::vector<char> placed(nf, 0);
  placed[root] = 1;
  std::size_t placed_count = 1;
  typedef std::pair<double, Index> QE;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE> > pq;
  std::vector<double> cost(nf, std::numeric_limits<double>::infinity());
  cost[root] = 0;
  auto push_neighbours = [&](Index f) {
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k);
      if(is_cut(h)) continue;
      const Index t = itr.twin(h), g = Itr::face(t);
      if(placed[g]) continue;
      const FT shared = lengths[itr.edge(t)];
      const FT lever = (std::min)(lengths[itr.edge(Itr::prev(t))], lengths[itr.edge(Itr::next(t))]);
      const double c = cost[f] + std::log1p(static_cast<double>(lever / shared)) + 1e-3;
      if(c < cost[g]) { cost[g] = c; pq.emplace(c, t); }
    }
  };
  push_neighbours(root);
  plan.entering.reserve(nf > 0 ? nf - 1 : 0);
  while(!pq.empty()) {
    const QE top = pq.top(); pq.pop();
    const Index t = top.second, g = Itr::face(t);
    if(placed[g] || top.first > cost[g]) continue;
    plan.entering.push_back(t);
    placed[g] = 1;
    ++placed_count;
    push_neighbours(g);
  }
  connected = placed_count == nf;
  return connected;
}

/// the boundary of the cut surface as a sequence of corners (counter-clockwise around the cut
/// disk); false if the cut halfedges form several loops (the cut surface is not a disk)
inline bool cut_boundary_loop(const Intrinsic_triangulation& itr, const std::vector<char>& cut_edges,
                              std::vector<Intrinsic_triangulation::Index>& loop)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  const std::size_t nh = itr.number_of_halfedges();
  auto is_cut = [&](Index h) { return is_cut_halfedge(itr, cut_edges, h); };
  loop.clear();
  Index start = null;
  for(Index h = 0; h < Index(nh) && start == null; ++h) if(is_cut(h)) start = h;
  if(start == null) return false;
  Index h = start;
  std::size_t guard = 0;
  do {
    loop.push_back(h);
    Index g = Intrinsic_triangulation::next(h);
    while(!is_cut(g)) g = Intrinsic_triangulation::next(itr.twin(g));
    h = g;
  } while(h != start && ++guard <= nh);
  std::size_t total = 0;
  for(Index x = 0; x < Index(nh); ++x) total += is_cut(x) ? 1 : 0;
  return loop.size() == total;
}

/// true if every vertex has a single wedge (no cut separates its corners)
inline bool single_position_per_vertex(const Intrinsic_triangulation& itr, const std::vector<Intrinsic_triangulation::Index>& wedge)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  std::vector<Index> first(itr.number_of_vertices(), null);
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
    Index& w = first[itr.origin(c)];
    if(w == null) w = wedge[c];
    else if(w != wedge[c]) return false;
  }
  return true;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_LAYOUT_FACE_GROWING_H
