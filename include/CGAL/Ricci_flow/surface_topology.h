// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_SURFACE_TOPOLOGY_H
#define CGAL_RICCI_FLOW_SURFACE_TOPOLOGY_H

/// \file surface_topology.h
/// Topology of an intrinsic triangulation: boundary loops, Euler characteristic and genus; a
/// homotopy basis through a base vertex (greedy tree-cotree), the cut graph that opens a closed
/// surface into a disk, the cut surface itself, its boundary word, and the canonical system of
/// loops a1 b1 a1^-1 b1^-1 ... ag bg ag^-1 bg^-1.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/internal/topology/canonical_schema.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The topology of a connected triangulated surface: V - E + F = 2 - 2g - b.
*/
struct Surface_topology
{
  std::size_t vertices = 0, edges = 0, faces = 0; ///< counts of the triangulation
  std::size_t boundary_loops = 0;                 ///< b
  long euler_characteristic = 0;                  ///< V - E + F
  int genus = -1;                                 ///< g = (2 - chi - b)/2, or -1 if that is not a non-negative integer
  bool closed() const { return boundary_loops == 0; } ///< no boundary
};

/// computes the topology of `itr` (which must be connected: a single component)
inline Surface_topology surface_topology(const Intrinsic_triangulation& itr)
{
  Surface_topology t;
  t.vertices = itr.number_of_vertices();
  t.edges = itr.number_of_edges();
  t.faces = itr.number_of_faces();
  t.boundary_loops = itr.number_of_boundary_loops();
  t.euler_characteristic = itr.euler_characteristic();
  const long twice = 2 - t.euler_characteristic - long(t.boundary_loops);
  t.genus = (twice >= 0 && twice % 2 == 0) ? int(twice / 2) : -1;
  return t;
}

/*!
\ingroup PkgRicciFlowRef
computes the topology of the triangle mesh `tm` (any `FaceGraph`; connected); `Status` other than
`OK` if it does not pass the input checks of `make_intrinsic_triangulation()`.
*/
template <class TriangleMesh>
Status surface_topology(const TriangleMesh& tm, Surface_topology& out)
{
  Intrinsic_triangulation itr;
  Mesh_correspondence<TriangleMesh> corr;
  const Input_report r = make_intrinsic_triangulation(tm, itr, corr);
  if(!r) return r.status;
  out = surface_topology(itr);
  return Status::OK;
}

/*!
\ingroup PkgRicciFlowRef

A homotopy basis of a closed surface through a base vertex, from a greedy tree-cotree
decomposition (Erickson and Whittlesey 2005): `tree` is the shortest-path tree from the base vertex
in the metric `lengths`; `cotree` is a spanning tree of the dual graph on the other edges, chosen
greedily by decreasing length of the loop an edge closes; the 2g edges in neither are the
generators. Generator `j` is the loop x_j: the tree path from the base to `origin(generator[j])`,
the halfedge `generator[j]`, the tree path back. Of all homotopy bases through the base vertex,
this one is the shortest (its loops are the shortest by the greedy exchange argument).
*/
struct Homotopy_basis
{
  typedef Intrinsic_triangulation::Index Index;
  Index base_vertex = Intrinsic_triangulation::null();
  std::vector<double> distance;        ///< per vertex: shortest-path distance from the base vertex
  std::vector<Index> parent_halfedge;  ///< per vertex: the tree halfedge from its parent to it (null at the base)
  std::vector<char> tree;              ///< per edge: in the shortest-path tree
  std::vector<char> cotree;            ///< per edge: its dual edge is in the cotree
  std::vector<Index> generator;        ///< the 2g generator halfedges, in the order of their loops
  std::vector<double> loop_length;     ///< per generator: the length of its loop
  /// per edge: on the cut graph (the tree and the generators, pruned of the tree branches that end
  /// in a vertex of degree 1): cutting along it leaves a disk
  std::vector<char> cut;
  /// per edge: the generator whose halfedge lies on it, or -1
  std::vector<int> generator_of_edge;
};

/// the closed halfedge path of a loop: a sequence of halfedges, each starting where the previous one ends
typedef std::vector<Intrinsic_triangulation::Index> Edge_path;

/*!
\ingroup PkgRicciFlowRef
computes the greedy homotopy basis of the closed connected surface `itr` through `base`
(`Homotopy_basis`), with `lengths` per edge (the uniformized metric, or any positive weights).

\return `Status::OK`; `Status::WRONG_TOPOLOGY` if `itr` has a boundary or is not connected;
`Status::INVALID_PARAMETER` if `base` is not a vertex or `lengths` has the wrong size.
*/
inline Status compute_homotopy_basis(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                     Intrinsic_triangulation::Index base, Homotopy_basis& out)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  out = Homotopy_basis();
  const std::size_t nv = itr.number_of_vertices(), ne = itr.number_of_edges(), nf = itr.number_of_faces();
  if(base >= nv || lengths.size() != ne) return Status::INVALID_PARAMETER;
  if(itr.number_of_boundary_loops() != 0) return Status::WRONG_TOPOLOGY;
  out.base_vertex = base;
  // shortest-path tree (Dijkstra), ties broken by halfedge index for determinism
  out.distance.assign(nv, std::numeric_limits<double>::infinity());
  out.parent_halfedge.assign(nv, null);
  typedef std::pair<double, Index> QE;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE> > q;
  out.distance[base] = 0;
  q.emplace(0.0, base);
  while(!q.empty()) {
    const QE top = q.top(); q.pop();
    const Index v = top.second;
    if(top.first > out.distance[v]) continue;
    itr.for_each_outgoing(v, [&](Index h) {
      const Index w = itr.target(h);
      const double d = out.distance[v] + lengths[itr.edge(h)];
      if(d < out.distance[w]) { out.distance[w] = d; out.parent_halfedge[w] = h; q.emplace(d, w); }
    });
  }
  out.tree.assign(ne, 0);
  for(Index v = 0; v < Index(nv); ++v) {
    if(v == base) continue;
    if(out.parent_halfedge[v] == null) return Status::WRONG_TOPOLOGY; // not connected
    out.tree[itr.edge(out.parent_halfedge[v])] = 1;
  }
  // cotree: Kruskal on the dual, the longest loops first
  std::vector<Index> candidates;
  for(Index e = 0; e < Index(ne); ++e) if(!out.tree[e]) candidates.push_back(e);
  auto loop_of = [&](Index e) {
    const Index h = itr.edge_halfedge(e);
    return out.distance[itr.origin(h)] + lengths[e] + out.distance[itr.target(h)];
  };
  std::stable_sort(candidates.begin(), candidates.end(), [&](Index a, Index b) { return loop_of(a) > loop_of(b); });
  std::vector<Index> set(nf);
  std::iota(set.begin(), set.end(), Index(0));
  std::function<Index(Index)> find = [&](Index x) { while(set[x] != x) { set[x] = set[set[x]]; x = set[x]; } return x; };
  out.cotree.assign(ne, 0);
  out.generator_of_edge.assign(ne, -1);
  std::vector<Index> generator_edges;
  for(Index e : candidates) {
    const Index h = itr.edge_halfedge(e);
    const Index a = find(Intrinsic_triangulation::face(h)), b = find(Intrinsic_triangulation::face(itr.twin(h)));
    if(a != b) { set[(std::max)(a, b)] = (std::min)(a, b); out.cotree[e] = 1; }
    else generator_edges.push_back(e);
  }
  // generators, shortest loop first
  std::reverse(generator_edges.begin(), generator_edges.end());
  for(Index e : generator_edges) {
    out.generator_of_edge[e] = int(out.generator.size());
    out.generator.push_back(itr.edge_halfedge(e));
    out.loop_length.push_back(loop_of(e));
  }
  // cut graph: tree + generators, pruned of its degree-1 vertices
  out.cut.assign(ne, 0);
  std::vector<int> degree(nv, 0);
  for(Index e = 0; e < Index(ne); ++e)
    if(out.tree[e] || out.generator_of_edge[e] >= 0) {
      out.cut[e] = 1;
      const Index h = itr.edge_halfedge(e);
      ++degree[itr.origin(h)]; ++degree[itr.target(h)];
    }
  std::vector<Index> leaves;
  for(Index v = 0; v < Index(nv); ++v) if(degree[v] == 1) leaves.push_back(v);
  while(!leaves.empty()) {
    const Index v = leaves.back(); leaves.pop_back();
    if(degree[v] != 1) continue;
    Index g = null;
    itr.for_each_outgoing(v, [&](Index h) { if(g == null && out.cut[itr.edge(h)]) g = h; });
    out.cut[itr.edge(g)] = 0;
    --degree[v];
    const Index w = itr.target(g);
    if(--degree[w] == 1) leaves.push_back(w);
  }
  return Status::OK;
}

/// the closed halfedge path of generator `j`: base -> origin(generator[j]) in the tree, the
/// generator halfedge, target -> base in the tree
inline Edge_path generator_loop(const Intrinsic_triangulation& itr, const Homotopy_basis& basis, std::size_t j)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index g = basis.generator[j];
  Edge_path down; // base -> origin(g)
  for(Index v = itr.origin(g); v != basis.base_vertex; v = itr.origin(basis.parent_halfedge[v])) down.push_back(basis.parent_halfedge[v]);
  std::reverse(down.begin(), down.end());
  down.push_back(g);
  for(Index v = itr.target(g); v != basis.base_vertex; v = itr.origin(basis.parent_halfedge[v]))
    down.push_back(itr.twin(basis.parent_halfedge[v]));
  return down;
}

/*!
\ingroup PkgRicciFlowRef
The surface cut open along a set of edges, as a triangulation of its own: the same faces and
halfedges (face `f`, halfedge `h` of the input are face `f`, halfedge `h` here), the cut edges
split in two boundary edges, and each vertex split into one vertex per wedge of corners between
cut edges.
*/
struct Cut_surface
{
  typedef Intrinsic_triangulation::Index Index;
  Intrinsic_triangulation triangulation;  ///< the cut surface (`input_vertex(v)` is the vertex of the uncut surface)
  /// the boundary of the cut surface as halfedges, in order (the interior on the left), one loop
  /// per entry of `triangulation.boundary_loops()` when the cut leaves a disk
  std::vector<Index> boundary;
};

/*!
\ingroup PkgRicciFlowRef
cuts `itr` along the edges flagged in `cut` (one flag per edge) into `out` (`Cut_surface`).
\return `Status::OK`, or `Status::INVALID_PARAMETER` if `cut` has the wrong size.
*/
inline Status cut_surface_open(const Intrinsic_triangulation& itr, const std::vector<char>& cut, Cut_surface& out)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  out = Cut_surface();
  const std::size_t nh = itr.number_of_halfedges();
  if(cut.size() != itr.number_of_edges()) return Status::INVALID_PARAMETER;
  auto is_cut = [&](Index h) { return itr.is_boundary_halfedge(h) || cut[itr.edge(h)]; };
  // wedges: corner c and the corner of origin(c) across the edge of c, unless it is cut
  std::vector<Index> wedge(nh);
  std::iota(wedge.begin(), wedge.end(), Index(0));
  std::function<Index(Index)> find = [&](Index x) { while(wedge[x] != x) { wedge[x] = wedge[wedge[x]]; x = wedge[x]; } return x; };
  for(Index c = 0; c < Index(nh); ++c) {
    if(is_cut(c)) continue;
    const Index a = find(c), b = find(Intrinsic_triangulation::next(itr.twin(c)));
    if(a != b) wedge[(std::max)(a, b)] = (std::min)(a, b);
  }
  std::vector<Index> vertex_of_wedge(nh, null), origin(nh), twin(nh), input_vertex, input_face(itr.number_of_faces());
  std::vector<double> length(nh);
  for(Index c = 0; c < Index(nh); ++c) {
    const Index w = find(c);
    if(vertex_of_wedge[w] == null) { vertex_of_wedge[w] = Index(input_vertex.size()); input_vertex.push_back(itr.origin(c)); }
    origin[c] = vertex_of_wedge[w];
    twin[c] = is_cut(c) ? null : itr.twin(c);
    length[c] = itr.length(itr.edge(c));
  }
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) input_face[f] = f;
  const Status s = out.triangulation.assign(origin, twin, length, input_vertex, input_face, itr.has_flips());
  if(s != Status::OK) return s;
  for(const std::vector<Index>& loop : out.triangulation.boundary_loops())
    out.boundary.insert(out.boundary.end(), loop.begin(), loop.end());
  return Status::OK;
}

/*!
\ingroup PkgRicciFlowRef
The polygonal schema of a homotopy basis: the boundary of the surface cut along `basis.cut`
read as a word in the generators (tree edges contribute nothing). Letter `j + 1` is the
generator loop x_j run forwards, `-(j + 1)` backwards. For a closed surface of genus g the word
has 4g letters and every generator appears once with each sign.
*/
inline std::vector<int> boundary_word(const Intrinsic_triangulation& itr, const Homotopy_basis& basis)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t nh = itr.number_of_halfedges();
  auto is_cut = [&](Index h) { return itr.is_boundary_halfedge(h) || basis.cut[itr.edge(h)]; };
  Index start = Intrinsic_triangulation::null();
  for(Index h = 0; h < Index(nh) && start == Intrinsic_triangulation::null(); ++h)
    if(is_cut(h) && basis.generator_of_edge[itr.edge(h)] >= 0) start = h;
  std::vector<int> word;
  if(start == Intrinsic_triangulation::null()) return word;
  Index h = start;
  std::size_t guard = 0;
  do {
    const int j = basis.generator_of_edge[itr.edge(h)];
    if(j >= 0) word.push_back(h == basis.generator[std::size_t(j)] ? j + 1 : -(j + 1));
    Index g = Intrinsic_triangulation::next(h);
    while(!is_cut(g)) g = Intrinsic_triangulation::next(itr.twin(g));
    h = g;
  } while(h != start && ++guard <= nh);
  return word;
}

/*!
\ingroup PkgRicciFlowRef
A canonical system of loops through the base vertex of a homotopy basis: loops a_1, b_1, ...,
a_g, b_g whose polygonal schema is a1 b1 a1^-1 b1^-1 ... ag bg ag^-1 bg^-1 (Lazarus, Pocchiola,
Vegter, Verroust 2001). `words[2i]` is a_i and `words[2i+1]` is b_i as words in the generators of
the basis (letters as in `boundary_word()`); `loops` the same as closed edge paths through the base
vertex, freely reduced (no halfedge followed by its twin).
*/
struct Canonical_system
{
  std::vector<std::vector<int> > words;  ///< a_1, b_1, ..., a_g, b_g in the generators x_j
  std::vector<Edge_path> loops;          ///< the same, as edge paths
  std::vector<int> schema;               ///< the boundary word of the basis it was computed from
};

/*!
\ingroup PkgRicciFlowRef
computes the canonical system of loops of `basis` on the closed surface `itr`: the boundary word
of the basis is brought to the canonical form by the classification's cut-and-paste moves (each
move takes a pair of linked letters x ... y ... x^-1 ... y^-1 to a commutator; see
`internal::canonical_schema()`), and each canonical generator is the product of the basis loops
its word names. The product of the commutators of the result equals the boundary word of the
basis in the free group on the generators.

\return `Status::OK`, or `Status::WRONG_TOPOLOGY` if the boundary word is not the schema of an
orientable closed surface (a letter not used once with each sign, or not linked with another).
*/
inline Status compute_canonical_system(const Intrinsic_triangulation& itr, const Homotopy_basis& basis, Canonical_system& out)
{
  out = Canonical_system();
  out.schema = boundary_word(itr, basis);
  if(!internal::canonical_schema(out.schema, int(basis.generator.size()), out.words)) return Status::WRONG_TOPOLOGY;
  std::vector<Edge_path> x(basis.generator.size());
  for(std::size_t j = 0; j < x.size(); ++j) x[j] = generator_loop(itr, basis, j);
  for(const std::vector<int>& w : out.words) {
    Edge_path p;
    for(int letter : w) {
      const Edge_path& l = x[std::size_t(std::abs(letter) - 1)];
      auto push = [&](Intrinsic_triangulation::Index h) {
        if(!p.empty() && itr.twin(p.back()) == h) p.pop_back(); else p.push_back(h);
      };
      if(letter > 0) for(auto it = l.begin(); it != l.end(); ++it) push(*it);
      else for(auto it = l.rbegin(); it != l.rend(); ++it) push(itr.twin(*it));
    }
    out.loops.push_back(std::move(p));
  }
  return Status::OK;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_SURFACE_TOPOLOGY_H
