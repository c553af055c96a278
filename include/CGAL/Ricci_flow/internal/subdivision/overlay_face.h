// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_OVERLAY_FACE_H
#define CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_OVERLAY_FACE_H

/// \file internal/subdivision/overlay_face.h
/// The chords and cells of one face f' of T0' in the Euclidean prefix of the common subdivision
/// (`internal/subdivision/euclidean_prefix.h`): points on the boundary of f' by their position
/// along it, the T0 arcs and T arcs between them, and on which side of an arc a point lies (by the
/// order of the end points along the boundary: all chords are straight in the chart of f').

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

// a corner of a cell in a face f' of T0'
struct Overlay_point
{
  Intrinsic_triangulation::Index v;  // subdivision vertex
  std::array<double, 3> b;           // barycentric coordinates in f' (T0' metric)
  double pos;                        // on the boundary of f': side s at parameter t is s + t, corner k is k; inside: -1
  int alpha, beta;                   // inside: the T0 arc and the T arc through it
};

// a chord of f': a piece of a T0 edge (T0 arc) or of a T edge (T arc)
struct Overlay_arc
{
  bool t0_arc;
  Intrinsic_triangulation::Index v[2];
  double pos[2];
  std::array<double, 3> b[2];
  Intrinsic_triangulation::Index edge; // the T0 edge or the T edge
  double param[2];                     // T0 arcs: parameter of each end point along T0.edge_halfedge(edge)
  int piece[2];                        // T0 arcs: the overlay piece on the side containing (pos min, pos max), on the other
};

inline Overlay_point overlay_point(Intrinsic_triangulation::Index v, const std::array<double, 3>& b)
{
  Overlay_point p;
  p.v = v; p.b = b; p.alpha = p.beta = -1; p.pos = -1;
  int zeros = 0, z = -1;
  for(int k = 0; k < 3; ++k) if(b[k] == 0) { ++zeros; z = k; }
  if(zeros >= 2) { for(int k = 0; k < 3; ++k) if(b[k] != 0) p.pos = k; }
  else if(zeros == 1) { const int s = (z + 1) % 3; p.pos = s + b[(s + 1) % 3]; }
  return p;
}
// the side of f' that p and q both lie on, or -1
inline int common_side(const Overlay_point& p, const Overlay_point& q)
{
  if(p.pos < 0 || q.pos < 0) return -1;
  for(int z = 0; z < 3; ++z) if(p.b[z] == 0 && q.b[z] == 0) return (z + 1) % 3;
  return -1;
}
// parameter along side s of f' (from corner s) of a boundary point on it
inline double side_parameter(const Overlay_point& p, int s)
{
  if(p.b[s] == 1) return 0;
  if(p.b[(s + 1) % 3] == 1) return 1;
  return p.b[(s + 1) % 3];
}

/// a cell: a piece of the polygon `P` of the Ptolemy part in a face f' of T0', on side `side` of
/// the T0 arc `arc` that cut it last (-1: not cut)
struct Overlay_cell { std::vector<Overlay_point> c; std::size_t P; int arc; int side; };

/// true if the boundary position x lies strictly between the end points of the arc a
inline bool inside_arc(double x, const Overlay_arc& a)
{
  const double lo = (std::min)(a.pos[0], a.pos[1]), hi = (std::max)(a.pos[0], a.pos[1]);
  return x > lo && x < hi;
}

/// the chords (T0 arcs first, then T arcs) and the cells of one face f' of T0'
struct Overlay_face
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<Overlay_arc> arcs;
  std::size_t n_t0_arcs = 0;
  std::map<std::pair<Index, Index>, int> arc_of;     // by its end points
  std::map<std::pair<int, int>, Index> cut_vertex;   // the crossing of a T0 arc and a T arc
  std::vector<Overlay_cell> cells, next;

  void clear() { arcs.clear(); arc_of.clear(); cut_vertex.clear(); cells.clear(); }
  static std::pair<Index, Index> key(Index a, Index b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }
  /// p lies on the arc a
  bool on(const Overlay_point& p, int a) const
  {
    if(p.pos < 0) return p.alpha == a || p.beta == a;
    return p.v == arcs[std::size_t(a)].v[0] || p.v == arcs[std::size_t(a)].v[1];
  }
  /// the side of the arc ai that p lies on: 1 (between its end points along the boundary), -1, or 0 on it
  int side_of(const Overlay_point& p, int ai) const
  {
    if(on(p, ai)) return 0;
    const Overlay_arc& a = arcs[std::size_t(ai)];
    if(p.pos >= 0) { // (an equal position: a T edge through the end point of a T0 arc, i.e. the same curve)
      if(p.pos == a.pos[0] || p.pos == a.pos[1]) return 0;
      return inside_arc(p.pos, a) ? 1 : -1;
    }
    const Overlay_arc& b = arcs[std::size_t(p.alpha)];
    for(int k = 0; k < 2; ++k)
      if(b.v[k] != a.v[0] && b.v[k] != a.v[1]) return inside_arc(b.pos[k], a) ? 1 : -1;
    return 0;
  }
  /// the chord of the cell side p -> q, or -1
  int chord(const Overlay_point& p, const Overlay_point& q) const
  {
    if(p.pos < 0 || q.pos < 0) {
      const Overlay_point& r = p.pos < 0 ? p : q;
      for(int a : { r.alpha, r.beta }) if(a >= 0 && on(p, a) && on(q, a)) return a;
      return -1;
    }
    auto it = arc_of.find(key(p.v, q.v));
    return it == arc_of.end() ? -1 : it->second;
  }
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_OVERLAY_FACE_H
