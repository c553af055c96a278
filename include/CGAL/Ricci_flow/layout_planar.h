// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_LAYOUT_PLANAR_H
#define CGAL_RICCI_FLOW_LAYOUT_PLANAR_H

/// \file layout_planar.h
/// Planar layout of a flat metric on a disk (or a disk cut open along a cut graph), per corner,
/// with exact injectivity checks.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/layout_checks.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The outcome of a planar layout.
*/
struct Layout_result
{
  Status status = Status::OK;          ///< OK, WRONG_TOPOLOGY, TRIANGLE_INEQUALITY_VIOLATED, LAYOUT_NOT_INJECTIVE or LAYOUT_BOUNDARY_NOT_SIMPLE
  std::string message;                 ///< `status_message(status)` with details
  std::size_t flipped_faces = 0;       ///< faces that are not positively oriented (exact orientation test)
  std::size_t boundary_intersections = 0; ///< pairs of boundary segments that intersect improperly (exact), 0 if counting stopped early
  bool injective = false;              ///< both exact checks passed
  bool per_vertex = false;             ///< every vertex has a single position (no cut was needed)
  std::size_t cut_edges = 0;           ///< edges the layout was cut along
  double max_relative_length_error = 0; ///< max over edges of | |uv_j - uv_i| - l_ij | / l_ij
  /// the boundary of the cut disk in order (counter-clockwise), as corners: the polygon of the
  /// simplicity test is the sequence of `corner_uv[c]`
  std::vector<Intrinsic_triangulation::Index> boundary_corners;
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

/*!
\ingroup PkgRicciFlowRef

marks a cut graph that connects every vertex of `cones` to the boundary: cone after cone (nearest
first), the shortest edge path (Dijkstra on `lengths`) from the cone to the boundary or to the
part of the cut already built. Cutting along it leaves a disk, on which a metric that is flat
away from the cones lays out in the plane. Returns one flag per edge. With `allowed_edges` (one
flag per edge; empty = all) the paths use only allowed edges (after flips: the edges that are
also input edges, so that input corners can be assigned to the sides of the cut); a cone that
cannot reach the boundary through them is left uncut (the layout then reports it).

\pre `itr` is a topological disk and the cones are interior vertices.
*/
inline std::vector<char> cut_cones_to_boundary(const Intrinsic_triangulation& itr,
                                               const std::vector<double>& lengths,
                                               const std::vector<Intrinsic_triangulation::Index>& cones,
                                               const std::vector<char>& allowed_edges = std::vector<char>())
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t nv = itr.number_of_vertices();
  std::vector<char> cut(itr.number_of_edges(), 0);
  std::vector<char> in_tree(nv, 0), is_cone(nv, 0);
  for(Index v = 0; v < Index(nv); ++v) if(itr.is_boundary_vertex(v)) in_tree[v] = 1;
  for(Index c : cones) is_cone[c] = 1;
  std::size_t remaining = 0;
  for(Index c : cones) if(!in_tree[c]) ++remaining;
  while(remaining > 0) {
    // multi-source Dijkstra from the current tree
    std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
    std::vector<Index> via(nv, Intrinsic_triangulation::null()); // halfedge reaching the vertex
    typedef std::pair<double, Index> QE;
    std::priority_queue<QE, std::vector<QE>, std::greater<QE> > q;
    for(Index v = 0; v < Index(nv); ++v) if(in_tree[v]) { dist[v] = 0; q.emplace(0.0, v); }
    Index reached = Intrinsic_triangulation::null();
    while(!q.empty()) {
      const QE top = q.top(); q.pop();
      const Index v = top.second;
      if(top.first > dist[v]) continue;
      if(is_cone[v] && !in_tree[v]) { reached = v; break; }
      itr.for_each_outgoing(v, [&](Index h) {
        auto relax = [&](Index g) { // g goes from v to w
          if(!allowed_edges.empty() && !allowed_edges[itr.edge(g)]) return;
          const Index w = itr.target(g);
          const double d = dist[v] + lengths[itr.edge(g)];
          if(d < dist[w]) { dist[w] = d; via[w] = g; q.emplace(d, w); }
        };
        relax(h);
        // boundary vertices: the incoming boundary halfedge's edge is not an outgoing halfedge
        const Index p = Intrinsic_triangulation::prev(h);
        if(itr.is_boundary_halfedge(p) && (allowed_edges.empty() || allowed_edges[itr.edge(p)])) {
          const Index w = itr.origin(p);
          const double d = dist[v] + lengths[itr.edge(p)];
          if(d < dist[w]) { dist[w] = d; via[w] = p; q.emplace(d, w); }
        }
      });
    }
    if(reached == Intrinsic_triangulation::null()) break; // unreachable: cannot happen on a connected disk
    for(Index v = reached; !in_tree[v];) {
      const Index g = via[v];
      cut[itr.edge(g)] = 1;
      in_tree[v] = 1;
      if(is_cone[v]) --remaining;
      v = (itr.target(g) == v) ? itr.origin(g) : itr.target(g);
    }
  }
  return cut;
}

namespace internal {

/// The exact injectivity checks of a layout done again on the positions `corner_uv` that are
/// delivered (after a normalisation moved them, or rounded to pairs of doubles): recounts
/// `flipped_faces` (the first `nf` faces) and `boundary_intersections` (the loop
/// `layout.boundary_corners`), sets `injective`, and the status and message: OK, or the first
/// failing check with `where` in the message (after the count of what failed, with `with_counts`).
/// The one copy of the re-check; `layout_planar()` itself checks once, before it returns.
template <class FT>
bool recheck_injectivity(Layout_result& layout, const std::vector<std::array<FT, 2> >& corner_uv, std::size_t nf, bool with_counts,
                         const std::string& where)
{
  layout.flipped_faces = count_non_positive_faces(corner_uv, nf);
  std::vector<std::array<FT, 2> > poly;
  poly.reserve(layout.boundary_corners.size());
  for(Intrinsic_triangulation::Index h : layout.boundary_corners) poly.push_back(corner_uv[h]);
  layout.boundary_intersections = count_boundary_self_intersections(poly);
  layout.injective = layout.flipped_faces == 0 && layout.boundary_intersections == 0;
  if(layout.flipped_faces > 0) {
    layout.status = Status::LAYOUT_NOT_INJECTIVE;
    layout.message = std::string(status_message(Status::LAYOUT_NOT_INJECTIVE)) + " (" +
                     (with_counts ? std::to_string(layout.flipped_faces) + " faces not positively oriented, " : std::string()) + where + ")";
  } else if(layout.boundary_intersections > 0) {
    layout.status = Status::LAYOUT_BOUNDARY_NOT_SIMPLE;
    layout.message = std::string(status_message(Status::LAYOUT_BOUNDARY_NOT_SIMPLE)) + " (" +
                     (with_counts ? std::to_string(layout.boundary_intersections) + " intersecting boundary segment pairs, " : std::string()) +
                     where + ")";
  } else {
    layout.status = Status::OK;
    layout.message = status_message(Status::OK);
  }
  return layout.injective;
}

/// `layout_planar()` in the number type `FT` of the lengths and positions (`double`, or an
/// extended-precision type of internal/extended_precision.h)
template <class FT>
Layout_result layout_planar_t(const Intrinsic_triangulation& itr, const std::vector<FT>& lengths,
                              std::vector<std::array<FT, 2> >& corner_uv, const std::vector<char>& cut_edges)
{
  using std::cos;
  using std::sin;
  using std::abs;
  using std::hypot;
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  Layout_result r;
  const std::size_t nf = itr.number_of_faces(), nh = itr.number_of_halfedges();
  auto fail = [&r](Status s, const std::string& d) { r.status = s; r.message = std::string(status_message(s)) + d; return r; };
  if(nf == 0) return fail(Status::EMPTY_MESH, "");
  auto is_cut = [&](Index h) { return itr.is_boundary_halfedge(h) || (!cut_edges.empty() && cut_edges[itr.edge(h)]); };
  // the cut surface must be a single disk: one boundary loop, chi = 1
  {
    std::size_t ncut = 0;
    for(std::size_t e = 0; e < cut_edges.size(); ++e) ncut += cut_edges[e] ? 1 : 0;
    r.cut_edges = ncut;
  }
  // corner angles
  std::vector<internal::Euclidean_triangle_angles_t<FT> > tri(nf);
  for(Index f = 0; f < Index(nf); ++f) {
    FT l[3];
    for(int k = 0; k < 3; ++k) l[k] = lengths[itr.edge(Intrinsic_triangulation::next(3 * f + Index(k)))];
    if(!internal::is_valid_euclidean_triangle(l[0], l[1], l[2]) || !internal::euclidean_triangle_angles(l, tri[f]))
      return fail(Status::TRIANGLE_INEQUALITY_VIOLATED, " (face " + std::to_string(itr.input_face(f)) + ")");
  }
  // wedges: corners around a vertex joined across uncut edges; corner c and corner next(twin(c))... :
  // corner c is at origin(c); across the edge of halfedge c the same vertex has corner next(twin(c))
  std::vector<Index> wedge(nh);
  for(Index c = 0; c < Index(nh); ++c) wedge[c] = c;
  std::function<Index(Index)> find = [&](Index x) { while(wedge[x] != x) { wedge[x] = wedge[wedge[x]]; x = wedge[x]; } return x; };
  for(Index c = 0; c < Index(nh); ++c) {
    if(is_cut(c)) continue;
    const Index d = Intrinsic_triangulation::next(itr.twin(c)); // corner of origin(c) in the neighbour face
    const Index a = find(c), b = find(d);
    if(a != b) wedge[(std::max)(a, b)] = (std::min)(a, b);
  }
  for(Index c = 0; c < Index(nh); ++c) find(c);
  // dual distance to the cut boundary, for the root
  std::vector<int> depth(nf, -1);
  std::deque<Index> dq;
  for(Index f = 0; f < Index(nf); ++f)
    for(int k = 0; k < 3; ++k) if(is_cut(3 * f + Index(k))) { depth[f] = 0; dq.push_back(f); break; }
  if(dq.empty()) return fail(Status::WRONG_TOPOLOGY, " (a closed surface needs a cut graph to be laid out)");
  while(!dq.empty()) {
    const Index f = dq.front(); dq.pop_front();
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k);
      if(is_cut(h)) continue;
      const Index g = Intrinsic_triangulation::face(itr.twin(h));
      if(depth[g] < 0) { depth[g] = depth[f] + 1; dq.push_back(g); }
    }
  }
  Index root = 0;
  for(Index f = 0; f < Index(nf); ++f) if(depth[f] > depth[root]) root = f;
  // face growing
  std::vector<std::array<FT, 2> > wpos(nh);
  std::vector<char> wset(nh, 0), placed(nf, 0);
  auto set_w = [&](Index c, const FT& x, const FT& y) { Index w = wedge[c]; if(!wset[w]) { wset[w] = 1; wpos[w] = {{x, y}}; } };
  // Directions of the laid-out halfedges are propagated as angles (sums of corner angles), never
  // recomputed from positions: recomputing them from the placed end points amplifies position
  // errors by (lever / shared edge) at every face, which compounds over long placement paths
  // (measured: relative length errors of 1e-8 at 150k faces and O(1) at 1M faces on a planar
  // disk); with angles the errors only add up.
  const FT pi_ = internal::pi_of<FT>();
  const FT two_pi = 2 * pi_;
  std::vector<FT> phi(nh, FT(0)); // direction of halfedge h in the layout of its face
  auto wrap = [&](const FT& a) -> FT { using std::remainder; return remainder(a, two_pi); };
  {
    const Index c0 = 3 * root, c1 = c0 + 1, c2 = c0 + 2;
    const FT l01 = lengths[itr.edge(c0)], l02 = lengths[itr.edge(c2)];
    const FT a0 = tri[root].angle[0];
    set_w(c0, FT(0), FT(0)); set_w(c1, l01, FT(0)); set_w(c2, l02 * cos(a0), l02 * sin(a0));
    phi[c0] = 0; phi[c1] = wrap(pi_ - tri[root].angle[1]); phi[c2] = wrap(a0 + pi_);
    placed[root] = 1;
  }
  // Dijkstra over the dual graph: a face is entered along the path of least accumulated
  // log(1 + lever/shared) (short shared edges last), which keeps the placement paths of thin
  // faces short
  std::size_t placed_count = 1;
  typedef std::pair<double, Index> QE;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE> > pq;
  std::vector<double> cost(nf, std::numeric_limits<double>::infinity());
  cost[root] = 0;
  auto push_neighbours = [&](Index f) {
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k);
      if(is_cut(h)) continue;
      const Index t = itr.twin(h), g = Intrinsic_triangulation::face(t);
      if(placed[g]) continue;
      const FT shared = lengths[itr.edge(t)];
      const FT lever = (std::min)(lengths[itr.edge(Intrinsic_triangulation::prev(t))],
                                      lengths[itr.edge(Intrinsic_triangulation::next(t))]);
      const double c = cost[f] + std::log1p(static_cast<double>(lever / shared)) + internal::Tolerances::layout_crossing_cost;
      if(c < cost[g]) { cost[g] = c; pq.emplace(c, t); }
    }
  };
  push_neighbours(root);
  while(!pq.empty()) {
    const QE top = pq.top(); pq.pop();
    const Index t = top.second, g = Intrinsic_triangulation::face(t);
    if(placed[g] || top.first > cost[g]) continue;
    // in g: t goes from A to B (both placed); corner t is at A, next(t) at B, prev(t) is the apex
    const Index ca = t, cb = Intrinsic_triangulation::next(t), cc = Intrinsic_triangulation::prev(t);
    const auto A = wpos[wedge[ca]];
    const auto B = wpos[wedge[cb]];
    const FT lac = lengths[itr.edge(cc)], lbc = lengths[itr.edge(cb)];
    // directions in g: t (A->B) is opposite to its placed twin; B->C turns by pi - angle at B;
    // C->A continues A->C (angle at A from A->B) reversed
    phi[ca] = wrap(phi[itr.twin(t)] + pi_);
    phi[cb] = wrap(phi[ca] + pi_ - tri[g].angle[cb % 3]);
    phi[cc] = wrap(phi[ca] + tri[g].angle[ca % 3] + pi_);
    FT x, y;
    if(lac <= lbc) { // from A along A->C
      const FT d = phi[ca] + tri[g].angle[ca % 3];
      x = A[0] + lac * cos(d); y = A[1] + lac * sin(d);
    } else {         // from B along B->C
      x = B[0] + lbc * cos(phi[cb]); y = B[1] + lbc * sin(phi[cb]);
    }
    set_w(cc, x, y);
    placed[g] = 1;
    ++placed_count;
    push_neighbours(g);
  }
  if(placed_count != nf) return fail(Status::WRONG_TOPOLOGY, " (the cut surface is not connected)");
  corner_uv.resize(nh);
  for(Index c = 0; c < Index(nh); ++c) corner_uv[c] = wpos[wedge[c]];
  // one position per vertex?
  {
    std::vector<Index> first(itr.number_of_vertices(), null);
    r.per_vertex = true;
    for(Index c = 0; c < Index(nh) && r.per_vertex; ++c) {
      Index& w = first[itr.origin(c)];
      if(w == null) w = wedge[c]; else if(w != wedge[c]) r.per_vertex = false;
    }
  }
  for(Index h = 0; h < Index(nh); ++h) {
    const auto& p = corner_uv[h];
    const auto& q = corner_uv[Intrinsic_triangulation::next(h)];
    const FT l = lengths[itr.edge(h)];
    const FT e = abs(FT(hypot(FT(q[0] - p[0]), FT(q[1] - p[1])) - l)) / l;
    if(!(e <= r.max_relative_length_error)) r.max_relative_length_error = static_cast<double>(e);
  }
  // exact checks
  r.flipped_faces = internal::count_non_positive_faces(corner_uv, nf);
  std::vector<Index> loop;
  {
    // the boundary of the cut surface, as a sequence of corners
    Index start = null;
    for(Index h = 0; h < Index(nh) && start == null; ++h) if(is_cut(h)) start = h;
    Index h = start;
    std::size_t guard = 0;
    do {
      loop.push_back(h);
      Index g = Intrinsic_triangulation::next(h);
      while(!is_cut(g)) g = Intrinsic_triangulation::next(itr.twin(g));
      h = g;
    } while(h != start && ++guard <= nh);
    std::size_t total_cut_halfedges = 0;
    for(Index x = 0; x < Index(nh); ++x) total_cut_halfedges += is_cut(x) ? 1 : 0;
    if(loop.size() != total_cut_halfedges)
      return fail(Status::WRONG_TOPOLOGY, " (the cut surface has several boundary loops: not a disk)");
  }
  r.boundary_corners = loop;
  std::vector<std::array<FT, 2> > poly;
  poly.reserve(loop.size());
  for(Index h : loop) poly.push_back(corner_uv[h]);
  r.boundary_intersections = internal::count_boundary_self_intersections(poly);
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

lays out the metric `lengths` (per edge) of a disk in the plane, per corner: `corner_uv[c]` is the
position of corner `c` (vertex `itr.origin(c)` in face `c/3`). The surface is cut along
`cut_edges` (one flag per edge; empty = no cut) and along nothing else.

Faces are placed by growing from a central face (the one farthest from the boundary in the dual
graph). A face is entered across the edge that minimises the accumulated error amplification
(Dijkstra on the dual graph with cost log(1 + lever/shared edge) per crossing: entering a needle
through its short side would multiply the error by its aspect ratio); its new vertex is placed
rigidly from the face's angle at the shared edge's end with the shorter lever. Corners of one vertex that are not separated by a cut share one position.

Then two exact tests (on the double coordinates): every face positively oriented, and the
boundary polygon of the cut layout simple. The layout is injective iff both pass; otherwise the
status says which failed (`corner_uv` is filled anyway).

The metric must be flat at every vertex that is not on the boundary or on the cut (up to the
flow's accuracy); the layout does not check this.
*/
inline Layout_result layout_planar(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                   std::vector<std::array<double, 2> >& corner_uv,
                                   const std::vector<char>& cut_edges = std::vector<char>())
{
  return internal::layout_planar_t<double>(itr, lengths, corner_uv, cut_edges);
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_LAYOUT_PLANAR_H
