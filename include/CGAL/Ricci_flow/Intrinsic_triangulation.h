// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTRINSIC_TRIANGULATION_H
#define CGAL_RICCI_FLOW_INTRINSIC_TRIANGULATION_H

/// \file Intrinsic_triangulation.h
/// The compact, index-based triangulation on which all numerics of the package run.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

An intrinsic triangulation: connectivity, edge lengths and the correspondence to the input,
stored in flat arrays and independent of the input mesh type.

<b>Halfedges.</b> Face `f` owns the three halfedges `3f`, `3f+1`, `3f+2`, in counter-clockwise
order; halfedge `h` goes from `origin(h)` to `target(h) = origin(next(h))`. A halfedge on the
boundary has no twin (`twin(h) == null()`); there are no separate boundary halfedges. Because
connectivity lives only in `twin` and `origin`, the structure holds multi-edges and self-loops
(which intrinsic edge flips create) and the double of a surface with boundary (whose mirrored faces
are glued along the boundary through `twin`).

<b>Corners.</b> Corner `c` is identified with halfedge `c`: it is the corner of face `c/3` at
vertex `origin(c)`, and the edge opposite it is `next(c)`.

<b>Per-edge data.</b> Each edge has an index; `edge(h)` gives it for both of its halfedges, and
`length(e)` its length. Later stages (flips, circle packings) attach further per-edge arrays
indexed the same way (lambda-lengths, scheme coefficients, constrained flags).

<b>Correspondence.</b> `input_vertex(v)` is the index of `v` in the input vertex order, and
`input_face(f)` the index of the input face that `f` was built from (valid until the first flip:
see `has_flips()`).

<b>Flips.</b> `flip_edge(e)` turns an interior edge inside the quadrilateral of its two faces; face
and edge indices are kept, only the connectivity changes.

<b>Self-folded triangles.</b> A flip whose end point has degree 2 would leave that vertex with a
single edge, inside a loop: a <em>self-folded triangle</em>, a face two of whose sides are the two
halfedges of one edge (`is_self_folded_face()`). The Delaunay triangulation of a metric needs
them around vertices of angle below pi that are much closer to one neighbour than to the others
(a sharp cone). The halfedge arrays hold them as they are (the two halfedges of the inner edge
are twins within the face), but algorithms that assume three distinct sides do not, so such flips
are refused unless `set_self_folded_triangles(true)`; the setting is copied with the triangulation.

The class does not keep a reference to the input; it never modifies it.
*/
class Intrinsic_triangulation
{
public:
  /// index type of vertices, halfedges, edges and faces
  typedef std::uint32_t Index;

  /// the index meaning "no element" (a boundary halfedge's twin)
  static constexpr Index null() { return (std::numeric_limits<Index>::max)(); }

  /// \name Construction
  /// @{

  /// an empty triangulation
  Intrinsic_triangulation() {}

  /*!
  builds the triangulation of a checked soup: `triangles` index into `input_vertex_count`
  input vertices, `lengths[3f+k]` is the length of the edge from corner `k` to corner `k+1` of
  triangle `f`. Vertices that no triangle uses get no intrinsic vertex.

  \pre the soup passed `check_polygon_soup()` (manifold, consistently oriented triangles).
  \return `Status::OK`, or `Status::NOT_MANIFOLD_EDGE` / `Status::INCONSISTENT_ORIENTATION` if
  the precondition is violated after all (the triangulation is then left empty).
  */
  Status build(std::size_t input_vertex_count,
               const std::vector<std::array<std::size_t, 3> >& triangles,
               const std::vector<double>& lengths)
  {
    clear();
    const std::size_t nf = triangles.size();
    // compact vertex numbering in input order
    std::vector<Index> new_index(input_vertex_count, null());
    for(const auto& t : triangles)
      for(std::size_t k = 0; k < 3; ++k) new_index[t[k]] = 0;
    for(std::size_t v = 0; v < input_vertex_count; ++v)
      if(new_index[v] != null()) { new_index[v] = Index(input_vertex_.size()); input_vertex_.push_back(Index(v)); }

    origin_.resize(3 * nf);
    for(std::size_t f = 0; f < nf; ++f)
      for(std::size_t k = 0; k < 3; ++k) origin_[3 * f + k] = new_index[triangles[f][k]];
    input_face_.resize(nf);
    for(std::size_t f = 0; f < nf; ++f) input_face_[f] = Index(f);

    // pair halfedges by sorting (deterministic, no hashing)
    std::vector<std::tuple<Index, Index, Index> > keys; keys.reserve(3 * nf);
    for(Index h = 0; h < Index(3 * nf); ++h) {
      Index a = origin_[h], b = origin_[next(h)];
      keys.emplace_back((std::min)(a, b), (std::max)(a, b), h);
    }
    std::sort(keys.begin(), keys.end());
    twin_.assign(3 * nf, null());
    edge_.assign(3 * nf, null());
    for(std::size_t i = 0; i < keys.size();) {
      std::size_t j = i + 1;
      while(j < keys.size() && std::get<0>(keys[j]) == std::get<0>(keys[i]) &&
            std::get<1>(keys[j]) == std::get<1>(keys[i])) ++j;
      const Index h0 = std::get<2>(keys[i]);
      const Index e = Index(edge_halfedge_.size());
      if(j - i > 2) { clear(); return Status::NOT_MANIFOLD_EDGE; }
      if(j - i == 2) {
        const Index h1 = std::get<2>(keys[i + 1]);
        if(origin_[h0] == origin_[h1]) { clear(); return Status::INCONSISTENT_ORIENTATION; }
        twin_[h0] = h1; twin_[h1] = h0;
        edge_[h0] = e; edge_[h1] = e;
      } else {
        edge_[h0] = e;
      }
      edge_halfedge_.push_back(h0);
      length_.push_back(lengths[h0]);
      i = j;
    }
    // one outgoing halfedge per vertex; the boundary one for boundary vertices
    vertex_halfedge_.assign(input_vertex_.size(), null());
    is_boundary_vertex_.assign(input_vertex_.size(), 0);
    for(Index h = 0; h < Index(3 * nf); ++h) {
      const Index v = origin_[h];
      if(vertex_halfedge_[v] == null()) vertex_halfedge_[v] = h;
      if(twin_[h] == null()) { vertex_halfedge_[v] = h; is_boundary_vertex_[v] = 1; }
    }
    return Status::OK;
  }

  /*!
  builds the triangulation from its halfedge arrays directly, for structures that `build()`
  cannot express (multi-edges, self-loops, the double of a surface with boundary): `origin[h]`
  and `twin[h]` per halfedge (face `f` owns `3f`, `3f+1`, `3f+2`; `twin[h] == null()` on the
  boundary), `halfedge_length[h]` the length of the edge of `h`, `input_vertex` per vertex (the
  vertices are `0 .. input_vertex.size()-1`), `input_face` per face; `flipped` sets `has_flips()`.
  Edges are numbered in the order of their smallest halfedge, and `edge_halfedge(e)` is that
  halfedge; a boundary vertex's `vertex_halfedge()` is an outgoing boundary halfedge.

  \return `Status::OK`, or `Status::INVALID_PARAMETER` (the triangulation is then left empty) if
  the sizes disagree, a vertex index is out of range or unused, `twin` is not an involution
  without fixed points, a twin does not run backwards along its halfedge, or the two halfedges
  of an edge have different lengths.
  */
  Status assign(const std::vector<Index>& origin, const std::vector<Index>& twin,
                const std::vector<double>& halfedge_length, const std::vector<Index>& input_vertex,
                const std::vector<Index>& input_face, bool flipped)
  {
    clear();
    const std::size_t nh = origin.size(), nv = input_vertex.size();
    auto fail = [this]() { clear(); return Status::INVALID_PARAMETER; };
    if(nh % 3 != 0 || twin.size() != nh || halfedge_length.size() != nh || input_face.size() != nh / 3) return fail();
    std::vector<char> used(nv, 0);
    for(Index h = 0; h < Index(nh); ++h) {
      if(origin[h] >= nv) return fail();
      used[origin[h]] = 1;
    }
    for(std::size_t v = 0; v < nv; ++v) if(!used[v]) return fail();
    for(Index h = 0; h < Index(nh); ++h) {
      const Index t = twin[h];
      if(t == null()) continue;
      if(t >= nh || t == h || twin[t] != h || origin[t] != origin[next(h)] || origin[next(t)] != origin[h] ||
         halfedge_length[t] != halfedge_length[h]) return fail();
    }
    origin_ = origin; twin_ = twin;
    input_vertex_ = input_vertex; input_face_ = input_face;
    edge_.assign(nh, null());
    for(Index h = 0; h < Index(nh); ++h) {
      if(edge_[h] != null()) continue;
      const Index e = Index(edge_halfedge_.size());
      edge_[h] = e;
      if(twin_[h] != null()) edge_[twin_[h]] = e;
      edge_halfedge_.push_back(h);
      length_.push_back(halfedge_length[h]);
    }
    vertex_halfedge_.assign(nv, null());
    is_boundary_vertex_.assign(nv, 0);
    for(Index h = 0; h < Index(nh); ++h) {
      const Index v = origin_[h];
      if(vertex_halfedge_[v] == null()) vertex_halfedge_[v] = h;
      if(twin_[h] == null()) { vertex_halfedge_[v] = h; is_boundary_vertex_[v] = 1; }
    }
    has_flips_ = flipped;
    return Status::OK;
  }

  /// removes everything
  void clear()
  {
    has_flips_ = false;
    origin_.clear(); twin_.clear(); edge_.clear(); edge_halfedge_.clear(); length_.clear();
    vertex_halfedge_.clear(); is_boundary_vertex_.clear(); input_vertex_.clear(); input_face_.clear();
  }
  /// @}

  /// \name Sizes
  /// @{
  std::size_t number_of_vertices() const { return input_vertex_.size(); }   ///< vertices used by faces
  std::size_t number_of_faces() const { return origin_.size() / 3; }         ///< triangles
  std::size_t number_of_halfedges() const { return origin_.size(); }         ///< 3 per face
  std::size_t number_of_edges() const { return edge_halfedge_.size(); }      ///< interior + boundary edges
  /// V - E + F
  long euler_characteristic() const
  { return long(number_of_vertices()) - long(number_of_edges()) + long(number_of_faces()); }
  /// @}

  /// \name Connectivity
  /// @{
  static Index next(Index h) { return (h % 3 == 2) ? h - 2 : h + 1; }          ///< next halfedge in the face
  static Index prev(Index h) { return (h % 3 == 0) ? h + 2 : h - 1; }          ///< previous halfedge in the face
  static Index face(Index h) { return h / 3; }                                  ///< face of a halfedge
  static Index halfedge(Index f, int k) { return 3 * f + Index(k); }            ///< k-th halfedge of face f
  Index twin(Index h) const { return twin_[h]; }                                ///< opposite halfedge or `null()`
  Index origin(Index h) const { return origin_[h]; }                            ///< tail vertex
  Index target(Index h) const { return origin_[next(h)]; }                      ///< head vertex
  Index apex(Index h) const { return origin_[prev(h)]; }                        ///< vertex opposite h in its face
  Index edge(Index h) const { return edge_[h]; }                                ///< edge of a halfedge
  Index edge_halfedge(Index e) const { return edge_halfedge_[e]; }              ///< a halfedge of edge e
  bool is_boundary_halfedge(Index h) const { return twin_[h] == null(); }       ///< no face on the other side
  bool is_boundary_edge(Index e) const { return twin_[edge_halfedge_[e]] == null(); } ///< one face only
  bool is_boundary_vertex(Index v) const { return is_boundary_vertex_[v] != 0; }///< on a boundary
  /// an outgoing halfedge of v; for a boundary vertex, the outgoing boundary halfedge
  Index vertex_halfedge(Index v) const { return vertex_halfedge_[v]; }
  /// next outgoing halfedge around origin(h), clockwise; `null()` past the boundary
  Index next_around_origin(Index h) const { return twin_[prev(h)]; }
  /// the boundary halfedge that follows boundary halfedge h along its boundary loop
  Index next_boundary_halfedge(Index h) const
  {
    Index g = next(h);
    while(twin_[g] != null()) g = next(twin_[g]);
    return g;
  }
  /// calls `f(h)` for every outgoing halfedge of v (boundary vertices: from the boundary halfedge on)
  template <class F> void for_each_outgoing(Index v, F f) const
  {
    const Index start = vertex_halfedge_[v];
    Index h = start;
    do { f(h); h = twin_[prev(h)]; } while(h != null() && h != start);
  }
  /// number of boundary loops
  std::size_t number_of_boundary_loops() const
  {
    std::vector<char> seen(origin_.size(), 0);
    std::size_t loops = 0;
    for(Index h = 0; h < Index(origin_.size()); ++h) {
      if(twin_[h] != null() || seen[h]) continue;
      ++loops;
      Index g = h;
      do { seen[g] = 1; g = next_boundary_halfedge(g); } while(g != h && !seen[g]);
    }
    return loops;
  }
  /// the halfedges of every boundary loop, each loop in order, loops ordered by their smallest halfedge
  std::vector<std::vector<Index> > boundary_loops() const
  {
    std::vector<std::vector<Index> > loops;
    std::vector<char> seen(origin_.size(), 0);
    for(Index h = 0; h < Index(origin_.size()); ++h) {
      if(twin_[h] != null() || seen[h]) continue;
      loops.emplace_back();
      Index g = h;
      do { seen[g] = 1; loops.back().push_back(g); g = next_boundary_halfedge(g); } while(g != h && !seen[g]);
    }
    return loops;
  }

  /*!
  flips the interior edge `e`. With `h = edge_halfedge(e)` going from `i` to `j` in face
  `A = face(h)` = (i, j, k) and `twin(h)` in face `B` = (j, i, l), the edge is turned
  counter-clockwise inside the quadrilateral (i, l, j, k): afterwards `h` goes from `k` to `l` in
  face `A` = (k, l, j), `twin(h)` from `l` to `k` in face `B` = (l, k, i); the four sides of the
  quadrilateral keep their edge indices and their outer twins. Face and edge indices are kept,
  `edge_halfedge(e)` is still `h`, and `vertex_halfedge()` stays valid (boundary vertices keep
  their outgoing boundary halfedge). Multi-edges and self-loops may result; that is allowed.

  Only the connectivity changes: `length(e)` is not updated (the caller owns the metric, see
  `flip_to_delaunay()`), and `input_face()` loses its meaning (`has_flips()` becomes true).

  \return false, and nothing changes, if `e` is a boundary edge, if its two halfedges lie in the
  same face, or if an end point of `e` is an interior vertex of degree 2 (the flip would leave it
  with a single edge inside a face) and `self_folded_triangles()` is false. With it, that flip
  makes the face (k, k, j) self-folded, j inside the loop kk (the quad's k and l are one vertex).
  */
  bool flip_edge(Index e)
  {
    const Index h = edge_halfedge_[e];
    const Index t = twin_[h];
    if(t == null() || face(h) == face(t)) return false;
    const Index hn = next(h), hp = prev(h), tn = next(t), tp = prev(t);
    if(!self_folded_ && (twin_[hn] == tp || twin_[hp] == tn)) return false; // j resp. i has degree 2
    const Index i = origin_[h], j = origin_[t], k = origin_[hp], l = origin_[tp];

    // the four sides move: hn (j->k) -> hp, hp (k->i) -> tn, tn (i->l) -> tp, tp (l->j) -> hn;
    // the diagonal's halfedges h (i->j) and t (j->i) are replaced, for their origins, by tp and hp
    const Index side[4] = { hn, hp, tn, tp };
    const Index dest[4] = { hp, tn, tp, hn };
    auto moved = [&](Index g) -> Index {
      for(int s = 0; s < 4; ++s) if(side[s] == g) return dest[s];
      if(g == h) return tp;
      if(g == t) return hp;
      return g;
    };
    Index new_twin[4], new_edge[4], old_edge_halfedge[4];
    for(int s = 0; s < 4; ++s) {
      const Index g = twin_[side[s]];
      new_twin[s] = (g == null()) ? null() : moved(g);
      new_edge[s] = edge_[side[s]];
      old_edge_halfedge[s] = edge_halfedge_[edge_[side[s]]];
    }
    for(int s = 0; s < 4; ++s) {
      const Index d = dest[s];
      twin_[d] = new_twin[s];
      edge_[d] = new_edge[s];
      if(new_twin[s] != null()) twin_[new_twin[s]] = d; // outer twins (and sides glued to sides)
      if(old_edge_halfedge[s] == side[s]) edge_halfedge_[new_edge[s]] = d;
    }
    origin_[h] = k; origin_[hn] = l; origin_[hp] = j;
    origin_[t] = l; origin_[tn] = k; origin_[tp] = i;
    const Index vs[4] = { i, j, k, l };
    for(int a = 0; a < 4; ++a) { // each distinct vertex once (i, j, k, l need not be distinct)
      bool repeated = false;
      for(int b = 0; b < a; ++b) repeated = repeated || vs[b] == vs[a];
      if(!repeated) vertex_halfedge_[vs[a]] = moved(vertex_halfedge_[vs[a]]);
    }
    has_flips_ = true;
    return true;
  }

  /// true once `flip_edge()` succeeded (until `build()` or `clear()`): `input_face()` is then meaningless
  bool has_flips() const { return has_flips_; }

  /// lets `flip_edge()` make self-folded triangles (off by default; `build()`, `assign()` and
  /// `clear()` keep the setting)
  void set_self_folded_triangles(bool allowed) { self_folded_ = allowed; }
  /// whether `flip_edge()` may make self-folded triangles
  bool self_folded_triangles() const { return self_folded_; }
  /// true iff two sides of face f are the two halfedges of one edge (f = (k, k, j), j of degree 1)
  bool is_self_folded_face(Index f) const
  {
    for(int k = 0; k < 3; ++k) {
      const Index t = twin_[3 * f + Index(k)];
      if(t != null() && face(t) == f) return true;
    }
    return false;
  }
  /// the number of self-folded faces
  std::size_t number_of_self_folded_faces() const
  {
    std::size_t n = 0;
    for(Index f = 0; f < Index(number_of_faces()); ++f) n += is_self_folded_face(f) ? 1 : 0;
    return n;
  }
  /// @}

  /// \name Metric and correspondence
  /// @{
  double length(Index e) const { return length_[e]; }                        ///< length of edge e
  void set_length(Index e, double l) { length_[e] = l; }                     ///< sets the length of edge e
  const std::vector<double>& lengths() const { return length_; }             ///< all edge lengths, by edge index
  Index input_vertex(Index v) const { return input_vertex_[v]; }             ///< input index of vertex v
  Index input_face(Index f) const { return input_face_[f]; }                 ///< input index of face f
  /// @}

private:
  std::vector<Index> origin_;            // per halfedge
  std::vector<Index> twin_;              // per halfedge
  std::vector<Index> edge_;              // per halfedge
  std::vector<Index> edge_halfedge_;     // per edge
  std::vector<double> length_;           // per edge
  std::vector<Index> vertex_halfedge_;   // per vertex
  std::vector<char> is_boundary_vertex_; // per vertex
  std::vector<Index> input_vertex_;      // per vertex
  std::vector<Index> input_face_;        // per face
  bool has_flips_ = false;
  bool self_folded_ = false;
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTRINSIC_TRIANGULATION_H
