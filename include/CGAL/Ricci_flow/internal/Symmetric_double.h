// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SYMMETRIC_DOUBLE_H
#define CGAL_RICCI_FLOW_INTERNAL_SYMMETRIC_DOUBLE_H

// The symmetric double of a surface with boundary: the surface and its mirror image glued along
// the boundary, a closed triangulation with an orientation-reversing involution sigma that fixes
// the boundary (the "mirror"). A flow with flips runs on it (flips may cross the mirror), and the
// result is cut back to the surface afterwards.
//
//  * Flips are done in mirror pairs (e, sigma(e)), with bitwise equal lengths, so the double stays
//    exactly symmetric. An edge crossing the mirror is its own image (two distinct edges through
//    the same mirror point would cross): it joins a vertex k to its mirror k', and both of its
//    faces are (k, k', i) with i on the mirror.
//  * A symmetric Delaunay triangulation need not exist: symmetric pairs (x, x'), (p, p') form
//    isosceles trapezoids, which are cocircular, and whose two diagonals cross on the mirror. The
//    Lawson flips meet this as a non-Delaunay edge e = mx whose image mx' shares a face
//    B = (m, x, x') with it (m on the mirror): e cannot flip without breaking the symmetry. The
//    flips then first flip the third edge xx' of B (its own image; the kite (m, x, m2, x') is
//    convex), after which e and sigma(e) lie in different faces and flip as a pair. Each edge
//    takes part in at most one such resolution per call (the tie cells would otherwise cycle);
//    past that, the edge stays as it is ("stuck"): the result is symmetric and Delaunay except at
//    the stuck edges.
//  * Cut: between two consecutive boundary vertices i, j the mirror is either an edge or crossed
//    by exactly one self-symmetric edge kk', whose kite (i, k, j, k') is convex (its half
//    (i, k, midpoint) has a right angle): a Euclidean flip of kk' restores the mirror edge ij
//    without changing the metric. Then the faces on the surface's side form an intrinsic
//    triangulation of the surface with the input's vertices and boundary vertices.
//
// Numbering of the double: the surface's vertices keep their indices 0..n-1, interior vertex v
// gets its mirror copy n + (rank of v among the interior vertices); faces 0..F-1 are the
// surface's, face F + f is the mirror of face f (orientation reversed); edges are numbered by
// `Intrinsic_triangulation::assign()`.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the double of a surface and its correspondence to the surface
struct Symmetric_double
{
  typedef Intrinsic_triangulation::Index Index;
  Intrinsic_triangulation D;         ///< the double
  std::vector<Index> vertex_class;   ///< per vertex of D: the vertex of the surface it copies
  std::vector<Index> mirror_vertex;  ///< per vertex of D: its image under sigma
  std::vector<Index> copy0, copy1;   ///< per edge of the surface: its edge in D and its mirror's (equal on the boundary)
  std::vector<Index> sigma_edge;     ///< per edge of D: its mirror image (kept valid by flips in mirror pairs)
  std::size_t surface_faces = 0;     ///< F
  std::size_t surface_vertices = 0;  ///< n
};

/// the double of `S` (with its lengths `S.length()`); `Status::INVALID_PARAMETER` if `S` has no boundary
inline Status make_symmetric_double(const Intrinsic_triangulation& S, Symmetric_double& out)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t n = S.number_of_vertices(), F = S.number_of_faces(), nh = S.number_of_halfedges();
  out = Symmetric_double();
  out.surface_faces = F;
  out.surface_vertices = n;
  bool boundary = false;
  std::vector<Index> sigma(n);
  for(Index v = 0; v < Index(n); ++v) out.vertex_class.push_back(v);
  for(Index v = 0; v < Index(n); ++v) {
    if(S.is_boundary_vertex(v)) { sigma[v] = v; boundary = true; continue; }
    sigma[v] = Index(out.vertex_class.size());
    out.vertex_class.push_back(v);
  }
  if(!boundary) return Status::INVALID_PARAMETER;
  const std::size_t nd = out.vertex_class.size();
  out.mirror_vertex.resize(nd);
  for(Index v = 0; v < Index(n); ++v) { out.mirror_vertex[v] = sigma[v]; out.mirror_vertex[sigma[v]] = v; }
  // halfedge h = 3f + k -> its mirror in face F + f, reversed: (3f, 3f+1, 3f+2) -> 3(F+f) + (2, 1, 0)
  auto mirror = [F](Index h) { const Index f = h / 3, k = h % 3; return Index(3 * (F + f) + (2 - k)); };
  std::vector<Index> origin(2 * nh), twin(2 * nh), input_vertex(nd), input_face(2 * F);
  std::vector<double> len(2 * nh);
  for(Index v = 0; v < Index(nd); ++v) input_vertex[v] = S.input_vertex(out.vertex_class[v]);
  for(Index f = 0; f < Index(F); ++f) { input_face[f] = S.input_face(f); input_face[F + f] = S.input_face(f); }
  for(Index h = 0; h < Index(nh); ++h) {
    const Index m = mirror(h);
    origin[h] = S.origin(h);
    origin[m] = sigma[S.target(h)];
    len[h] = len[m] = S.length(S.edge(h));
    const Index t = S.twin(h);
    if(t == Itr::null()) { twin[h] = m; twin[m] = h; }
    else { twin[h] = t; twin[m] = mirror(t); }
  }
  const Status s = out.D.assign(origin, twin, len, input_vertex, input_face, S.has_flips());
  if(s != Status::OK) return s;
  out.copy0.resize(S.number_of_edges());
  out.copy1.resize(S.number_of_edges());
  for(Index e = 0; e < Index(S.number_of_edges()); ++e) {
    const Index h = S.edge_halfedge(e);
    out.copy0[e] = out.D.edge(h);
    out.copy1[e] = out.D.edge(mirror(h));
  }
  out.sigma_edge.assign(out.D.number_of_edges(), Itr::null());
  for(Index e = 0; e < Index(S.number_of_edges()); ++e) { out.sigma_edge[out.copy0[e]] = out.copy1[e]; out.sigma_edge[out.copy1[e]] = out.copy0[e]; }
  return Status::OK;
}

/// sigma on the halfedges of `D` (orientation reversing: sigma(h) runs from sigma(target(h)) to
/// sigma(origin(h)), sigma(next(h)) = prev(sigma(h)), sigma(twin(h)) = twin(sigma(h))), found by
/// propagation from a seed; false if `D` (connected) has no such involution for the vertex map
inline bool find_halfedge_symmetry(const Intrinsic_triangulation& D, const std::vector<Intrinsic_triangulation::Index>& mirror_vertex,
                                   std::vector<Intrinsic_triangulation::Index>& sigma)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t nh = D.number_of_halfedges();
  if(nh == 0) return false;
  const Index h0 = 0;
  const Index want_origin = mirror_vertex[D.target(h0)], want_target = mirror_vertex[D.origin(h0)];
  std::vector<Index> stack;
  for(Index g0 = 0; g0 < Index(nh); ++g0) {
    if(D.origin(g0) != want_origin || D.target(g0) != want_target) continue;
    sigma.assign(nh, Itr::null());
    auto set = [&](Index h, Index g) {
      if(sigma[h] == Itr::null()) {
        if(D.origin(g) != mirror_vertex[D.target(h)] || D.target(g) != mirror_vertex[D.origin(h)]) return false;
        sigma[h] = g; stack.push_back(h); return true;
      }
      return sigma[h] == g;
    };
    stack.clear();
    bool ok = set(h0, g0);
    while(ok && !stack.empty()) {
      const Index h = stack.back(); stack.pop_back();
      const Index g = sigma[h];
      ok = set(Itr::next(h), Itr::prev(g)) && set(Itr::prev(h), Itr::next(g));
      if(ok) {
        const Index t = D.twin(h), tg = D.twin(g);
        if((t == Itr::null()) != (tg == Itr::null())) ok = false;
        else if(t != Itr::null()) ok = set(t, tg);
      }
    }
    for(Index h = 0; h < Index(nh) && ok; ++h) ok = sigma[h] != Itr::null() && sigma[sigma[h]] == h;
    if(ok) return true;
  }
  sigma.clear();
  return false;
}

/// what `flip_symmetric_to_delaunay()` did
struct Symmetric_flip_result
{
  Flip_result flip;              ///< status (OK: Delaunay except at `stuck_edges`), message, flips
  std::size_t resolutions = 0;   ///< self-symmetric edges flipped to free a mirror pair
  /// the non-Delaunay edges left at the end (in mirror pairs: 2 per pair)
  std::vector<Intrinsic_triangulation::Index> stuck_edges;
};

/*
flips the double D towards the Delaunay triangulation of `lengths` by mirror pairs, so that it
stays exactly symmetric (see the file comment): `sigma_edge` is the mirror image of each edge (an
involution; flips keep edge indices, flipping e together with sigma(e) keeps it valid). An edge
that is its own image flips alone; the two flips of a pair get the same new length. Edges with
`near_tie(e)` count as Delaunay. `on_flip(e)` after each single flip.
*/
template <class Near_tie, class On_flip>
Symmetric_flip_result flip_symmetric_to_delaunay(Intrinsic_triangulation& D, std::vector<double>& lengths,
                                                 const std::vector<Intrinsic_triangulation::Index>& sigma_edge,
                                                 Flip_rule rule, const Near_tie& near_tie, On_flip&& on_flip)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  Symmetric_flip_result r;
  const std::size_t ne = D.number_of_edges();
  // the exact Delaunay predicate needs positive finite lengths (a trial step of the flow can
  // overflow them): refused like flip_to_delaunay() does, so that the caller rejects the step
  for(std::size_t e = 0; e < ne && e < lengths.size(); ++e)
    if(!(lengths[e] > 0) || !std::isfinite(lengths[e])) {
      r.flip.status = Status::INVALID_PARAMETER;
      r.flip.message = "flip_symmetric_to_delaunay: the length of edge " + std::to_string(e) + " is not positive and finite";
      return r;
    }
  const std::size_t cap = 10 * ne;
  std::vector<char> queued(ne, 0), resolved(ne, 0);
  std::deque<Index> queue;
  auto push = [&](Index e) { if(!queued[e] && !D.is_boundary_edge(e)) { queued[e] = 1; queue.push_back(e); } };
  auto push_quad = [&](Index e) {
    const Index h = D.edge_halfedge(e), t = D.twin(h);
    push(D.edge(Itr::next(h))); push(D.edge(Itr::prev(h))); push(D.edge(Itr::next(t))); push(D.edge(Itr::prev(t)));
  };
  auto bad = [&](Index e) { return !is_delaunay_edge(D, lengths, e) && !near_tie(e); };
  // the face shared by the quads of e and m (e != m), or null()
  auto shared_face = [&](Index e, Index m) {
    const Index he = D.edge_halfedge(e), hm = D.edge_halfedge(m);
    const Index fe[2] = { Itr::face(he), Itr::face(D.twin(he)) }, fm[2] = { Itr::face(hm), Itr::face(D.twin(hm)) };
    for(Index a : fe) for(Index b : fm) if(a == b) return a;
    return Itr::null();
  };
  auto single = [&](Index e) {
    if(!flip_edge(D, lengths, e, rule)) return false;
    ++r.flip.flips; on_flip(e); push_quad(e);
    return true;
  };
  // flips the pair (e, m) whose quads are face-disjoint; undoes e if m refuses (cannot happen
  // in exact symmetry, kept as a guard)
  auto pair = [&](Index e, Index m) {
    const double old = lengths[e];
    if(!flip_edge(D, lengths, e, rule)) return false;
    if(!flip_edge(D, lengths, m, rule)) { undo_flip(D, e); lengths[e] = old; return false; }
    lengths[m] = lengths[e]; // equal in exact arithmetic; bitwise equal keeps the symmetry exact
    r.flip.flips += 2;
    on_flip(e); on_flip(m);
    push_quad(e); push_quad(m);
    return true;
  };
  for(Index e = 0; e < Index(ne); ++e) push(e);
  for(int pass = 0; pass < 16; ++pass) {
    std::size_t flips_in_pass = 0;
    while(!queue.empty()) {
      const Index e = queue.front();
      queue.pop_front();
      queued[e] = 0;
      if(!bad(e)) continue;
      if(flips_in_pass >= cap) {
        r.flip.status = Status::NOT_CONVERGED;
        r.flip.message = "flip cap reached: " + std::to_string(cap) + " flips in pass " + std::to_string(pass + 1) + " (symmetric double)";
        return r;
      }
      const Index m = sigma_edge[e];
      if(m == e) { if(single(e)) ++flips_in_pass; continue; }
      const Index B = shared_face(e, m);
      if(B == Itr::null()) { if(pair(e, m)) flips_in_pass += 2; continue; }
      // resolution: flip the third edge s of B (its own image), once per edge and call
      Index s = Itr::null();
      for(int k = 0; k < 3; ++k) {
        const Index c = D.edge(Itr::halfedge(B, k));
        if(c != e && c != m) s = c;
      }
      if(s == Itr::null() || sigma_edge[s] != s || resolved[s] || D.is_boundary_edge(s)) continue; // stuck
      if(!flip_edge(D, lengths, s, rule)) continue;
      resolved[s] = 1;
      ++r.resolutions; ++r.flip.flips; ++flips_in_pass;
      on_flip(s); push_quad(s); push(s);
      if(bad(e) && shared_face(e, m) == Itr::null() && pair(e, m)) flips_in_pass += 2;
      else push(e);
    }
    std::size_t remaining = 0;
    for(Index e = 0; e < Index(ne); ++e)
      if(bad(e)) { ++remaining; push(e); }
    if(remaining == 0) return r;
    if(flips_in_pass == 0) { // Delaunay except at stuck edges
      r.stuck_edges.assign(queue.begin(), queue.end()); // the `remaining` edges
      queue.clear();
      return r;
    }
  }
  r.flip.status = Status::NOT_CONVERGED;
  r.flip.message = "flip cap reached: 16 passes (symmetric double)";
  return r;
}

/// the surface cut back out of a flipped double: the faces on the surface's side after the edges
/// crossing the mirror were restored to mirror edges by Euclidean flips
struct Cut_surface
{
  typedef Intrinsic_triangulation::Index Index;
  Intrinsic_triangulation T;        ///< the surface's intrinsic triangulation (vertices 0..n-1 as in the surface)
  std::vector<double> lengths;      ///< per edge of T
  std::vector<Index> double_edge;   ///< per edge of T: its edge in the double
  std::vector<Index> double_face;   ///< per face of T: its face in the double
  std::vector<Index> restoring;     ///< the edges of the double flipped back onto the mirror, in order
};

/*
cuts the surface out of `D` (the double of `sd`, flipped since, with per-edge `lengths`; both are
changed by the restoring flips). `boundary_next[v]` is, for a boundary vertex v of the surface,
the next boundary vertex along its boundary loop (the surface's side is the one whose mirror
halfedges run in that direction). `on_flip(e)` is called after each restoring flip.
*/
template <class On_flip>
Status cut_symmetric_double(Intrinsic_triangulation& D, std::vector<double>& lengths, const Symmetric_double& sd,
                            const std::vector<Intrinsic_triangulation::Index>& boundary_next, Cut_surface& out,
                            std::string& message, On_flip&& on_flip)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index null = Itr::null();
  const std::size_t n = sd.surface_vertices;
  std::vector<Index> sigma;
  out = Cut_surface();
  if(!find_halfedge_symmetry(D, sd.mirror_vertex, sigma)) {
    message = "the flipped double of the surface is not mirror-symmetric";
    return Status::CONSISTENCY_CHECK_FAILED;
  }
  // 1. restore the mirror: Euclidean flips of the edges crossing it (the kites are face-disjoint)
  for(Index e = 0; e < Index(D.number_of_edges()); ++e)
    if(sigma[D.edge_halfedge(e)] == D.edge_halfedge(e)) out.restoring.push_back(e);
  for(Index e : out.restoring) {
    if(!flip_edge(D, lengths, e, Flip_rule::EUCLIDEAN)) {
      message = "an edge crossing the boundary could not be flipped back onto it";
      return Status::CONSISTENCY_CHECK_FAILED;
    }
    on_flip(e);
  }
  if(!out.restoring.empty() && !find_halfedge_symmetry(D, sd.mirror_vertex, sigma)) {
    message = "the double lost its symmetry while the boundary was restored";
    return Status::CONSISTENCY_CHECK_FAILED;
  }
  for(Index h = 0; h < Index(D.number_of_halfedges()); ++h)
    if(sigma[h] == h) { message = "an edge still crosses the boundary"; return Status::CONSISTENCY_CHECK_FAILED; }
  // 2. sides: components of faces across non-mirror edges (mirror edge: sigma(h) == twin(h))
  const std::size_t nf = D.number_of_faces();
  std::vector<int> side(nf, -1);
  auto is_mirror = [&](Index h) { return sigma[h] == D.twin(h); };
  int components = 0;
  for(Index f0 = 0; f0 < Index(nf); ++f0) {
    if(side[f0] >= 0) continue;
    if(components == 2) { message = "the double has more than two sides"; return Status::CONSISTENCY_CHECK_FAILED; }
    std::vector<Index> stack(1, f0);
    side[f0] = components;
    while(!stack.empty()) {
      const Index f = stack.back(); stack.pop_back();
      for(int k = 0; k < 3; ++k) {
        const Index h = Itr::halfedge(f, k);
        if(is_mirror(h)) continue;
        const Index g = Itr::face(D.twin(h));
        if(side[g] < 0) { side[g] = side[f]; stack.push_back(g); }
      }
    }
    ++components;
  }
  int surface_side = -1;
  for(Index h = 0; h < Index(D.number_of_halfedges()) && surface_side < 0; ++h)
    if(is_mirror(h) && D.origin(h) < n && boundary_next[D.origin(h)] == D.target(h) &&
       boundary_next[D.target(h)] != D.origin(h))
      surface_side = side[Itr::face(h)];
  if(surface_side < 0) { message = "the boundary was not found in the flipped double"; return Status::CONSISTENCY_CHECK_FAILED; }
  // 3. the surface's faces, in increasing face order, as a triangulation of their own
  std::vector<Index> new_face(nf, null);
  for(Index f = 0; f < Index(nf); ++f)
    if(side[f] == surface_side) { new_face[f] = Index(out.double_face.size()); out.double_face.push_back(f); }
  const std::size_t F = out.double_face.size();
  std::vector<Index> origin(3 * F), twin(3 * F), input_face(F);
  std::vector<double> len(3 * F);
  for(Index g = 0; g < Index(F); ++g) {
    for(int k = 0; k < 3; ++k) {
      const Index h = Itr::halfedge(out.double_face[g], k), a = Itr::halfedge(g, k);
      if(D.origin(h) >= n) { message = "a mirror vertex is on the surface's side"; return Status::CONSISTENCY_CHECK_FAILED; }
      origin[a] = D.origin(h);
      len[a] = lengths[D.edge(h)];
      twin[a] = is_mirror(h) ? null : Index(3 * new_face[Itr::face(D.twin(h))] + D.twin(h) % 3);
    }
    input_face[g] = D.input_face(out.double_face[g]);
  }
  std::vector<Index> input_vertex(n);
  for(Index v = 0; v < Index(n); ++v) input_vertex[v] = D.input_vertex(v);
  const Status s = out.T.assign(origin, twin, len, input_vertex, input_face, true);
  if(s != Status::OK) { message = "the cut surface is not a valid triangulation"; return Status::CONSISTENCY_CHECK_FAILED; }
  out.lengths = out.T.lengths();
  out.double_edge.resize(out.T.number_of_edges());
  for(Index e = 0; e < Index(out.T.number_of_edges()); ++e) {
    const Index a = out.T.edge_halfedge(e);
    out.double_edge[e] = D.edge(Itr::halfedge(out.double_face[Itr::face(a)], int(a % 3)));
  }
  return Status::OK;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SYMMETRIC_DOUBLE_H
