// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_NORMAL_COORDINATES_H
#define CGAL_RICCI_FLOW_INTERNAL_NORMAL_COORDINATES_H

/// \file internal/Normal_coordinates.h
/// Normal coordinates of the edges of an input triangulation T0 with respect to a triangulation T
/// obtained from T0 by edge flips, with the ordered, labelled crossings of every edge of T.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/*!
\ingroup PkgRicciFlowRef
One crossing of an edge of T0 with an edge of T: the T0 edge `e0`, and its direction: `r2l` is
true iff the halfedge `T0.edge_halfedge(e0)` crosses the T halfedge the crossing is read along
from its right to its left.
*/
struct Normal_crossing
{
  Intrinsic_triangulation::Index e0 = Intrinsic_triangulation::null(); ///< the crossing T0 edge
  bool r2l = true; ///< T0.edge_halfedge(e0) goes from the right to the left of the T halfedge
};

/*!
\ingroup PkgRicciFlowRef
How the T0 edges run through one face f of T (sides `H_k = 3f+k` from corner k to corner k+1,
`N_k` crossings on `H_k`): `c[k]` corner arcs around corner k (from `H_k` to `H_{k+2}`) and `e[k]`
arcs emanating from corner k to the opposite side `H_{k+1}`; at most one `e[k]` is nonzero, and
then `c[k] = 0`. Along `H_m` from its origin: `c[m]` corner-m arcs, `e[m+2]` arcs from corner m+2,
`c[m+1]` corner-(m+1) arcs.
*/
struct Face_arcs
{
  int n[3]; ///< crossings on the sides (0 for a side shared with T0)
  int c[3]; ///< corner arcs per corner
  int e[3]; ///< emanating arcs per corner
};

/*!
\ingroup PkgRicciFlowRef
normal coordinates of T0's edges with respect to a triangulation T obtained from T0 by flips
(Gillespie, Sharp, Crane 2021): `normal_coordinate(e)` is the number of crossings of T0's edges
with the edge `e` of T, and -1 if `e` is itself an edge of T0 (a shared edge). Besides the
integers, the class keeps the crossings of every edge of T in order, with the T0 edge and its
direction (`Normal_crossing`), which is what the common subdivision is extracted from.

Usage: `init(T0)` on the input, then, for each flip, `flip(T, e)` with T as it is BEFORE
`T.flip_edge(e)` (which the caller does afterwards). T must be a copy of T0 that only `flip_edge`
changed (the vertex indices of T0 and T agree, and `flip_edge` keeps the direction of
`edge_halfedge()` of the four sides of the quad and turns that of the diagonal from i->j into k->l).

<b>Flip.</b> With the notation of `Intrinsic_triangulation::flip_edge()` (faces A = (i, j, k) and
B = (j, i, l)), the arcs of A and of B (`face_arcs()`) are glued along ij by their position from i;
a component crosses the new diagonal kl iff it separates k from l in the quad (corner arcs at k and
at l, arcs from side ki to lj and from il to jk, arcs emanating from i or j, and the old diagonal if
it is shared); kl is shared iff an arc emanating from k in A continues to l in B. The crossings of
kl are ordered along the path k -> i -> l of the quad's boundary.
*/
class Normal_coordinates
{
public:
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;

  /// all edges of T0 are shared with T = T0, none is crossed
  void init(const Itr& t0)
  {
    const std::size_t ne = t0.number_of_edges();
    crossings_.assign(ne, std::vector<Normal_crossing>());
    shared_.resize(ne);
    shared_same_direction_.assign(ne, 1);
    for(Index e = 0; e < Index(ne); ++e) shared_[e] = e;
  }

  /// the normal coordinate of the edge e of T: the number of crossings, or -1 if e is shared with T0
  int normal_coordinate(Index e) const
  { return shared_[e] != Itr::null() ? -1 : int(crossings_[e].size()); }
  /// the number of crossings of the edge e (0 for a shared edge)
  int crossing_count(Index e) const { return int(crossings_[e].size()); }
  /// the T0 edge that the edge e of T coincides with, or `null()`
  Index shared_edge(Index e) const { return shared_[e]; }
  /// for a shared edge: true iff `T0.edge_halfedge(shared_edge(e))` and `T.edge_halfedge(e)` have the same direction
  bool shared_same_direction(Index e) const { return shared_same_direction_[e] != 0; }
  /// the crossings of edge e in order along `T.edge_halfedge(e)`, labelled relative to it
  const std::vector<Normal_crossing>& crossings(Index e) const { return crossings_[e]; }

  /// the crossing number `idx` (0-based from `T.origin(h)`) of the halfedge h of T, labelled relative to h
  Normal_crossing crossing_along(const Itr& t, Index h, int idx) const
  {
    const Index e = t.edge(h);
    const std::vector<Normal_crossing>& s = crossings_[e];
    if(t.edge_halfedge(e) == h) return s[std::size_t(idx)];
    Normal_crossing c = s[s.size() - 1 - std::size_t(idx)];
    c.r2l = !c.r2l;
    return c;
  }

  /// the arcs of T0 in the face f of T (see `Face_arcs`); false if the counts are inconsistent (a parity error)
  bool face_arcs(const Itr& t, Index f, Face_arcs& a) const
  {
    for(int k = 0; k < 3; ++k) a.n[k] = crossing_count(t.edge(Itr::halfedge(f, k)));
    return decompose(a);
  }

  /// the corner decomposition from the side counts `a.n`
  static bool decompose(Face_arcs& a)
  {
    int r[3];
    for(int k = 0; k < 3; ++k) a.e[k] = (std::max)(0, a.n[(k + 1) % 3] - a.n[k] - a.n[(k + 2) % 3]);
    for(int m = 0; m < 3; ++m) r[m] = a.n[m] - a.e[(m + 2) % 3]; // side m is opposite corner m+2
    for(int k = 0; k < 3; ++k) {
      const int twice = r[k] + r[(k + 2) % 3] - r[(k + 1) % 3];
      if(twice < 0 || twice % 2 != 0) return false;
      a.c[k] = twice / 2;
    }
    return true;
  }

  /// what the edge e holds; to undo a `flip()` whose `flip_edge()` was refused
  struct Edge_state
  {
    std::vector<Normal_crossing> crossings; ///< the crossings
    Index shared;                           ///< the shared T0 edge or null
    char same_direction;                    ///< direction of the shared edge
  };
  /// the state of edge e
  Edge_state state(Index e) const { return Edge_state{ crossings_[e], shared_[e], shared_same_direction_[e] }; }
  /// restores the state of edge e
  void set_state(Index e, const Edge_state& s)
  { crossings_[e] = s.crossings; shared_[e] = s.shared; shared_same_direction_[e] = s.same_direction; }

  /*!
  updates edge e for the flip of e in t (t before the flip; the caller then calls
  `t.flip_edge(e)`). Returns false, changing nothing, if e is a boundary edge or lies twice in one
  face, or if the data are inconsistent (which means that t is not T0 after the flips reported).
  */
  bool flip(const Itr& t, Index e)
  {
    const Index h = t.edge_halfedge(e), tw = t.twin(h);
    if(tw == Itr::null() || Itr::face(h) == Itr::face(tw)) return false;
    const Index hn = Itr::next(h), hp = Itr::prev(h), tn = Itr::next(tw), tp = Itr::prev(tw);
    Face_arcs A, B;
    if(!face_arcs(t, Itr::face(h), A) || !face_arcs(t, Itr::face(tw), B)) return false;
    const int kh = int(h % 3), kt = int(tw % 3);
    auto m3 = [](int x) { return x % 3; };
    // A = (i, j, k): corner kh = i, kh+1 = j, kh+2 = k;  B = (j, i, l): corner kt = j, kt+1 = i, kt+2 = l
    const int cAi = A.c[kh], eAk = A.e[m3(kh + 2)];
    const int cBi = B.c[m3(kt + 1)], eBl = B.e[m3(kt + 2)];
    const int N_ij = A.n[kh];
    // an arc from k (positions [cAi, cAi+eAk) on ij from i) continuing to l ([cBi, cBi+eBl))
    const int lo = (std::max)(cAi, cBi), hi = (std::min)(cAi + eAk, cBi + eBl);
    if(hi > lo) {
      if(hi - lo != 1) return false; // two T0 edges from k to l in the same homotopy class
      const Normal_crossing c = crossing_along(t, h, lo);
      crossings_[e].clear();
      shared_[e] = c.e0;
      // the T0 edge crosses i->j from the l side (right) to the k side iff r2l: then it goes l->k
      shared_same_direction_[e] = c.r2l ? 0 : 1;
      return true;
    }
    std::vector<Normal_crossing> out;
    out.reserve(std::size_t(A.n[m3(kh + 1)] + A.n[m3(kh + 2)] + B.n[m3(kt + 1)] + B.n[m3(kt + 2)]) + 1);
    // 1. side k->i (hp = H_{kh+2}), from k: corner-k arcs, arcs from j, then corner-i arcs of A
    //    that continue in B as corner-j arcs (to side lj)
    {
      const int m = m3(kh + 2), N = A.n[m];
      for(int idx = 0; idx < N; ++idx) {
        if(idx >= A.c[m] + A.e[m3(m + 2)]) { // a corner-i arc of A, at position d on ij from i
          const int d = N - 1 - idx;
          if(d < cBi + eBl) continue;           // corner i of the quad (to il) or an arc to l
        }
        out.push_back(crossing_along(t, hp, idx)); // ki is on the right of k->l: label unchanged
      }
    }
    // 2. the fan at i, from k's side: arcs from i to jk (A), the old diagonal if shared, arcs from i to lj (B)
    {
      const int m = m3(kh + 1); // hn = j->k, arcs from i at [c[m], c[m]+e[kh]) from j
      for(int idx = A.c[m] + A.e[kh] - 1; idx >= A.c[m]; --idx) {
        Normal_crossing c = crossing_along(t, hn, idx);
        c.r2l = !c.r2l; // jk is on the left of k->l
        out.push_back(c);
      }
      if(shared_[e] != Itr::null()) {
        Normal_crossing c;
        c.e0 = shared_[e];
        c.r2l = shared_same_direction_[e] != 0; // i->j goes from the right of k->l to its left
        out.push_back(c);
      }
      const int mb = m3(kt + 2); // tp = l->j, arcs from i at [c[mb], c[mb]+e[kt+1]) from l
      for(int idx = B.c[mb] + B.e[m3(kt + 1)] - 1; idx >= B.c[mb]; --idx) {
        Normal_crossing c = crossing_along(t, tp, idx);
        c.r2l = !c.r2l;
        out.push_back(c);
      }
    }
    // 3. side i->l (tn = H_{kt+1}), from i: corner-i arcs of B continuing in A as corner-j arcs
    //    (to jk), arcs from j, corner-l arcs
    {
      const int m = m3(kt + 1), N = B.n[m];
      for(int idx = 0; idx < N; ++idx) {
        if(idx < B.c[m] && idx < cAi + eAk) continue; // corner i of the quad, or an arc to k
        out.push_back(crossing_along(t, tn, idx));
      }
    }
    (void)N_ij;
    crossings_[e].swap(out);
    shared_[e] = Itr::null();
    shared_same_direction_[e] = 1;
    return true;
  }

  /*!
  the normal coordinate that edge e of t would have after its flip, from the normal coordinates
  only (the integer flip formula, with -1 for shared edges): -1 if an arc from k to l crosses ij,
  else c_k(A) + c_l(B) + e_i(A) + e_j(A) + e_i(B) + e_j(B) + max(0, c_i(A) - c_i(B) - e_l(B)) +
  max(0, c_i(B) - c_i(A) - e_k(A)) + [ij shared]. Returns -2 for a boundary edge or inconsistent data.
  */
  int flipped_normal_coordinate(const Itr& t, Index e) const
  {
    const Index h = t.edge_halfedge(e), tw = t.twin(h);
    if(tw == Itr::null() || Itr::face(h) == Itr::face(tw)) return -2;
    Face_arcs A, B;
    if(!face_arcs(t, Itr::face(h), A) || !face_arcs(t, Itr::face(tw), B)) return -2;
    const int kh = int(h % 3), kt = int(tw % 3);
    const int i_A = kh, j_A = (kh + 1) % 3, k_A = (kh + 2) % 3;
    const int j_B = kt, i_B = (kt + 1) % 3, l_B = (kt + 2) % 3;
    const int lo = (std::max)(A.c[i_A], B.c[i_B]), hi = (std::min)(A.c[i_A] + A.e[k_A], B.c[i_B] + B.e[l_B]);
    if(hi > lo) return -1;
    return A.c[k_A] + B.c[l_B] + A.e[i_A] + A.e[j_A] + B.e[i_B] + B.e[j_B] +
           (std::max)(0, A.c[i_A] - B.c[i_B] - B.e[l_B]) + (std::max)(0, B.c[i_B] - A.c[i_A] - A.e[k_A]) +
           (shared_[e] != Itr::null() ? 1 : 0);
  }

private:
  std::vector<std::vector<Normal_crossing> > crossings_; // per T edge, along T.edge_halfedge(e)
  std::vector<Index> shared_;                            // per T edge: the T0 edge or null
  std::vector<char> shared_same_direction_;              // per T edge
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_NORMAL_COORDINATES_H
