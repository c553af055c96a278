// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_EUCLIDEAN_PREFIX_H
#define CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_EUCLIDEAN_PREFIX_H

/// \file internal/subdivision/euclidean_prefix.h
/// Part of `common_subdivision.h` (which includes it after `Common_subdivision`): the common
/// subdivision when the first flips are Euclidean (T0' = T0 after them, then Ptolemy flips to T).
/// The overlay of T0 and T0' (Euclidean, `subdivision_impl()` with `Flip_rule::EUCLIDEAN`) and the
/// Ptolemy part T0' x T are refined into the pieces of (face of T0) x (face of T0') x (face of T):
/// in every face f' of T0' the cells (the polygons of the Ptolemy part) are cut by the T0 arcs (the
/// chords of the overlay pieces), each cell is assigned its overlay piece, and its corners get
/// their coordinates in T0 (by the isometry of the piece) and in T (by the projective map of the
/// polygon, from the light-cone vectors of T's corners).

#ifndef CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
#error "internal/subdivision/euclidean_prefix.h is a part of <CGAL/Ricci_flow/common_subdivision.h>: include that header"
#endif

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/subdivision/charts.h>
#include <CGAL/Ricci_flow/internal/subdivision/overlay_face.h>
#include <CGAL/Ricci_flow/internal/subdivision/ptolemy_core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// what the Euclidean prefix knows of every output vertex: T0's, then the crossings of T0 and T0'
/// edges (the overlay's), then those of T0' and T edges (the Ptolemy part's), then the crossings of
/// T0 and T edges inside a face of T0' that the cuts find
struct Overlay_vertex_data
{
  typedef Intrinsic_triangulation::Index Index;
  std::size_t nv = 0, n_overlay = 0;     // T0's vertices; crossings of the overlay (the Ptolemy part's follow)
  std::vector<Index> vertex_t0_edge;     // the T0 edge the vertex lies on, or null
  std::vector<Index> vertex_t_edge;      // the T edge the vertex lies on, or null
  std::vector<double> vertex_t0_param;   // its parameter along T0.edge_halfedge(vertex_t0_edge)
  std::vector<double> vertex_t_param;    // its parameter along T.edge_halfedge(vertex_t_edge)
  std::vector<char> vertex_t_param_known;// vertex_t_param is set (else: from the first polygon that has the vertex)
  std::vector<char> vertex_in_t0;        // its T0 face and coordinates are set (else: from its first polygon)
  std::vector<char> vertex_in_t;         // its T face and coordinates are set (else: from its first polygon)
  /// the number of a Ptolemy-part vertex in the output
  Index of_ptolemy_part(Index v) const { return v < nv ? v : Index(v + n_overlay); }
};

/// the vertices of the output with what the overlay `ov` (with its strips `overlay_extra`) and the
/// Ptolemy part `cs` (with `ptolemy_extra`) know of them: a crossing of the overlay is on a T edge
/// when its T0' edge is one (its parameter from the face maps b' ~ e^{-u} b, which agree on the
/// edge), a crossing of the Ptolemy part is on a T0 edge when its T0' edge is one
inline void overlay_vertices(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& tp,
                             const Common_subdivision& ov, const Subdivision_extra& overlay_extra,
                             const Common_subdivision& cs, const Subdivision_extra& ptolemy_extra,
                             std::vector<Common_subdivision::Vertex>& V, Overlay_vertex_data& data)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Vertex Vertex;
  const Itr& t = cs.t;
  const std::size_t nv = t0.number_of_vertices(), ne = t0.number_of_edges();
  const std::size_t nA = ov.vertices.size() - nv, nB = cs.vertices.size() - nv;
  const Index null = Itr::null();
  data.nv = nv; data.n_overlay = nA;

  // T0' edge -> the T edge that is it (shared in the Ptolemy part)
  std::vector<Index> tp_to_t(ne, null);
  std::vector<char> tp_to_t_same(ne, 1);
  for(Index e = 0; e < Index(ne); ++e)
    if(ptolemy_extra.shared[e] != null) { tp_to_t[ptolemy_extra.shared[e]] = e; tp_to_t_same[ptolemy_extra.shared[e]] = ptolemy_extra.shared_same_direction[e]; }

  // vertices: T0's, then the crossings of T0 and T0' edges, then those of T0' and T edges, then T0 x T
  V.assign(nv + nA + nB, Vertex());
  data.vertex_t0_edge.assign(V.size(), null); data.vertex_t_edge.assign(V.size(), null);
  data.vertex_t0_param.assign(V.size(), 0); data.vertex_t_param.assign(V.size(), 0);
  data.vertex_t_param_known.assign(V.size(), 1); data.vertex_in_t0.assign(V.size(), 1); data.vertex_in_t.assign(V.size(), 1);
  for(Index v = 0; v < Index(nv); ++v) { V[v] = cs.vertices[v]; V[v].t0_face = ov.vertices[v].t0_face; V[v].t0_barycentric = ov.vertices[v].t0_barycentric; V[v].intermediate_edge = null; }
  for(std::size_t i = 0; i < nA; ++i) {
    const Vertex& a = ov.vertices[nv + i];
    Vertex& x = V[nv + i];
    x = a;
    x.intermediate_edge = a.t_edge; x.t_edge = null;
    const Index g0 = t0.edge_halfedge(a.t0_edge);
    data.vertex_t0_edge[nv + i] = a.t0_edge; data.vertex_t0_param[nv + i] = a.t0_barycentric[(g0 + 1) % 3];
    const Index et = tp_to_t[a.t_edge];
    if(et != null) { // on a T edge
      const Index hp = tp.edge_halfedge(a.t_edge), h = t.edge_halfedge(et);
      const double s0 = a.t_barycentric[(hp + 1) % 3], s = tp_to_t_same[a.t_edge] ? s0 : 1 - s0; // from T's k, T0' chart
      // the face maps b' ~ e^{-u} b agree on the edge
      const double wk = std::exp(-ptolemy_extra.u[t.origin(h)]) * (1 - s), wl = std::exp(-ptolemy_extra.u[t.target(h)]) * s;
      const double tau = wl / (wk + wl);
      x.t_edge = et; x.t_face = Itr::face(h); x.t_barycentric = { 0, 0, 0 };
      x.t_barycentric[h % 3] = 1 - tau; x.t_barycentric[(h + 1) % 3] = tau;
      data.vertex_t_edge[nv + i] = et; data.vertex_t_param[nv + i] = tau;
    } else { data.vertex_in_t[nv + i] = 0; x.t_face = null; }
  }
  for(std::size_t j = 0; j < nB; ++j) {
    const Vertex& c = cs.vertices[nv + j];
    Vertex& x = V[nv + nA + j];
    x = c;
    x.intermediate_edge = c.t0_edge; x.t0_edge = null;
    const Index h = t.edge_halfedge(c.t_edge);
    data.vertex_t_edge[nv + nA + j] = c.t_edge; data.vertex_t_param[nv + nA + j] = c.t_barycentric[(h + 1) % 3];
    const Index e0 = overlay_extra.shared[c.t0_edge];
    if(e0 != null) { // on a T0 edge
      const Index hp = tp.edge_halfedge(c.t0_edge), g0 = t0.edge_halfedge(e0);
      const double s = c.t0_barycentric[(hp + 1) % 3];
      const double tt = overlay_extra.shared_same_direction[c.t0_edge] ? s : 1 - s;
      x.t0_edge = e0; x.t0_face = Itr::face(g0); x.t0_barycentric = { 0, 0, 0 };
      x.t0_barycentric[g0 % 3] = 1 - tt; x.t0_barycentric[(g0 + 1) % 3] = tt;
      data.vertex_t0_edge[nv + nA + j] = e0; data.vertex_t0_param[nv + nA + j] = tt;
    } else { data.vertex_in_t0[nv + nA + j] = 0; x.t0_face = null; }
  }
}

/// the isometry of an overlay piece Q: chart of its face f' of T0' -> chart of its T0 face
/// (x -> c1 + (cr + i sr)(x - c0), the rotation that best matches Q's corners about their centroids)
struct Overlay_isometry { std::array<double, 2> c0, c1; double cr, sr; };

inline std::vector<Overlay_isometry> overlay_piece_isometries(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& tp,
                                                              const std::vector<Common_subdivision::Polygon>& QQ)
{
  typedef std::array<double, 2> P2;
  typedef Common_subdivision::Polygon Polygon;
  std::vector<Overlay_isometry> iso(QQ.size());
  for(std::size_t qi = 0; qi < QQ.size(); ++qi) {
    const Polygon& Q = QQ[qi];
    const auto ch1 = face_chart(tp, Q.t_face), ch0 = face_chart(t0, Q.t0_face);
    const std::size_t n = Q.vertices.size();
    std::vector<P2> a(n), b(n);
    P2 ca = { 0, 0 }, cb = { 0, 0 };
    for(std::size_t c = 0; c < n; ++c) {
      a[c] = chart_point(ch1, Q.t_barycentric[c]); b[c] = chart_point(ch0, Q.t0_barycentric[c]);
      for(int d = 0; d < 2; ++d) { ca[d] += a[c][d] / double(n); cb[d] += b[c][d] / double(n); }
    }
    double re = 0, im = 0; // sum (b - cb) conj(a - ca)
    for(std::size_t c = 0; c < n; ++c) {
      const double ax = a[c][0] - ca[0], ay = a[c][1] - ca[1], bx = b[c][0] - cb[0], by = b[c][1] - cb[1];
      re += bx * ax + by * ay; im += by * ax - bx * ay;
    }
    const double r = std::hypot(re, im);
    iso[qi] = Overlay_isometry{ ca, cb, re / r, im / r };
  }
  return iso;
}

/// the T0 arcs of face f' of T0' (the chords of its overlay pieces `Q_of_face`), each with the
/// pieces on its two sides, then the cells (the polygons `P_of_face` of the Ptolemy part) with
/// their T arcs
inline Status overlay_cells(const Intrinsic_triangulation& t0, const std::vector<Common_subdivision::Polygon>& QQ,
                            const std::vector<std::size_t>& Q_of_face, const std::vector<Common_subdivision::Polygon>& PP,
                            const std::vector<std::size_t>& P_of_face, const Overlay_vertex_data& data,
                            Overlay_face& F, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Polygon Polygon;
  const std::size_t nv = data.nv;
  const Index null = Itr::null();
  std::vector<Overlay_arc>& arcs = F.arcs;
  for(std::size_t qi : Q_of_face) {
    const Polygon& Q = QQ[qi];
    const std::size_t n = Q.vertices.size();
    for(std::size_t c = 0; c < n; ++c) {
      const std::size_t d = (c + 1) % n;
      // (the overlay's vertices keep their numbers in the output)
      const Overlay_point p = overlay_point(Q.vertices[c], Q.t_barycentric[c]), q = overlay_point(Q.vertices[d], Q.t_barycentric[d]);
      if(p.pos < 0 || q.pos < 0) return subdivision_inconsistency(message, "an overlay vertex is not on its face of T0'");
      if(common_side(p, q) >= 0) continue;
      auto it = F.arc_of.find(Overlay_face::key(p.v, q.v));
      int ai;
      if(it == F.arc_of.end()) {
        Overlay_arc a;
        a.t0_arc = true; a.v[0] = p.v; a.v[1] = q.v; a.pos[0] = p.pos; a.pos[1] = q.pos; a.b[0] = p.b; a.b[1] = q.b;
        a.piece[0] = a.piece[1] = -1;
        a.edge = data.vertex_t0_edge[p.v >= nv ? p.v : q.v];
        if(a.edge == null) return subdivision_inconsistency(message, "a T0 arc between two corners (Euclidean prefix)");
        const Index g0 = t0.edge_halfedge(a.edge);
        for(int k = 0; k < 2; ++k) {
          const Index w = a.v[k];
          if(w >= nv) a.param[k] = data.vertex_t0_param[w];
          else a.param[k] = (t0.origin(g0) == w && !(t0.target(g0) == w && data.vertex_t0_param[a.v[1 - k]] > 0.5)) ? 0 : 1;
        }
        ai = int(arcs.size());
        arcs.push_back(a);
        F.arc_of[Overlay_face::key(p.v, q.v)] = ai;
      } else ai = it->second;
      // the side of Q: a corner of Q not on the arc
      for(std::size_t e = 0; e < n; ++e) {
        const Overlay_point r = overlay_point(Q.vertices[e], Q.t_barycentric[e]);
        if(r.v == arcs[std::size_t(ai)].v[0] || r.v == arcs[std::size_t(ai)].v[1]) continue;
        arcs[std::size_t(ai)].piece[inside_arc(r.pos, arcs[std::size_t(ai)]) ? 0 : 1] = int(qi);
        break;
      }
    }
  }
  F.n_t0_arcs = arcs.size();
  // the cells: the polygons of cs in fp, with their T arcs
  for(std::size_t pi : P_of_face) {
    const Polygon& P = PP[pi];
    Overlay_cell cell;
    cell.P = pi; cell.arc = -1; cell.side = 0;
    const std::size_t n = P.vertices.size();
    for(std::size_t c = 0; c < n; ++c) {
      cell.c.push_back(overlay_point(data.of_ptolemy_part(P.vertices[c]), P.t0_barycentric[c]));
      if(cell.c.back().pos < 0) return subdivision_inconsistency(message, "a vertex of the Ptolemy part is not on its face of T0'");
    }
    for(std::size_t c = 0; c < n; ++c) {
      const Overlay_point &p = cell.c[c], &q = cell.c[(c + 1) % n];
      if(common_side(p, q) >= 0 || F.arc_of.count(Overlay_face::key(p.v, q.v))) continue;
      Overlay_arc a;
      a.t0_arc = false; a.v[0] = p.v; a.v[1] = q.v; a.pos[0] = p.pos; a.pos[1] = q.pos; a.b[0] = p.b; a.b[1] = q.b;
      a.piece[0] = a.piece[1] = -1; a.param[0] = a.param[1] = 0;
      a.edge = data.vertex_t_edge[p.v >= nv ? p.v : q.v];
      F.arc_of[Overlay_face::key(p.v, q.v)] = int(arcs.size());
      arcs.push_back(a);
    }
    F.cells.push_back(cell);
  }
  return Status::OK;
}

/// cuts every cell of face f' of T0' (chart `chp`) by every T0 arc; a T0 arc crosses a T arc
/// (chord intersection in the chart) at a new vertex, appended to `V` and `data`
inline Status cut_overlay_cells(const Intrinsic_triangulation& t0, const std::array<std::array<double, 2>, 3>& chp,
                                Overlay_face& F, std::vector<Common_subdivision::Vertex>& V, Overlay_vertex_data& data,
                                std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  typedef Common_subdivision::Vertex Vertex;
  const Index null = Itr::null();
  const std::vector<Overlay_arc>& arcs = F.arcs;
  for(std::size_t ai = 0; ai < F.n_t0_arcs; ++ai) {
    const Overlay_arc& A = arcs[ai];
    F.next.clear();
    for(Overlay_cell& cell : F.cells) {
      const std::size_t n = cell.c.size();
      std::vector<int> sd(n);
      bool plus = false, minus = false;
      for(std::size_t c = 0; c < n; ++c) { sd[c] = F.side_of(cell.c[c], int(ai)); plus |= sd[c] > 0; minus |= sd[c] < 0; }
      if(!(plus && minus)) { F.next.push_back(std::move(cell)); continue; }
      Overlay_cell cp, cm;
      cp.P = cm.P = cell.P; cp.arc = cm.arc = int(ai); cp.side = 0; cm.side = 1;
      for(std::size_t c = 0; c < n; ++c) {
        const std::size_t d = (c + 1) % n;
        if(sd[c] >= 0) cp.c.push_back(cell.c[c]);
        if(sd[c] <= 0) cm.c.push_back(cell.c[c]);
        if(sd[c] * sd[d] >= 0) continue;
        const Overlay_point &p = cell.c[c], &q = cell.c[d];
        Overlay_point X;
        if(common_side(p, q) >= 0) { // the arc's end point on this piece of the boundary
          int k = -1;
          for(int w = 0; w < 2; ++w) {
            const double x = A.pos[w];
            const bool between = p.pos < q.pos ? (x > p.pos && x < q.pos) : (x > p.pos || x < q.pos);
            if(between) k = w;
          }
          if(k < 0) return subdivision_inconsistency(message, "a T0 arc leaves a cell through no end point (Euclidean prefix)");
          X = overlay_point(A.v[k], A.b[k]);
        } else {
          const int bi = F.chord(p, q);
          if(bi < 0 || arcs[std::size_t(bi)].t0_arc) return subdivision_inconsistency(message, "two T0 arcs cross, or a cell side is not a chord (Euclidean prefix)");
          const Overlay_arc& Bc = arcs[std::size_t(bi)];
          auto it = F.cut_vertex.find(std::make_pair(int(ai), bi));
          Index vid;
          double sigma;
          const P2 p1 = chart_point(chp, A.b[0]), p2 = chart_point(chp, A.b[1]);
          const P2 q1 = chart_point(chp, Bc.b[0]), q2 = chart_point(chp, Bc.b[1]);
          const double o1 = orient2(q1, q2, p1), o2 = orient2(q1, q2, p2);
          sigma = o1 / (o1 - o2);
          if(!(sigma > 0 && sigma < 1)) sigma = (std::min)(1.0, (std::max)(0.0, sigma));
          if(it == F.cut_vertex.end()) {
            vid = Index(V.size());
            F.cut_vertex[std::make_pair(int(ai), bi)] = vid;
            Vertex x;
            x.t0_vertex = null; x.t0_edge = A.edge; x.t_edge = Bc.edge; x.intermediate_edge = null;
            const double tt = (1 - sigma) * A.param[0] + sigma * A.param[1];
            const Index g0 = t0.edge_halfedge(A.edge);
            x.t0_face = Itr::face(g0); x.t0_barycentric = { 0, 0, 0 };
            x.t0_barycentric[g0 % 3] = 1 - tt; x.t0_barycentric[(g0 + 1) % 3] = tt;
            x.t_face = null; x.t_barycentric = { 0, 0, 0 };
            V.push_back(x);
            data.vertex_t0_edge.push_back(A.edge); data.vertex_t0_param.push_back(tt);
            data.vertex_t_edge.push_back(Bc.edge); data.vertex_t_param.push_back(0);
            data.vertex_t_param_known.push_back(0); data.vertex_in_t0.push_back(1); data.vertex_in_t.push_back(1);
          } else vid = it->second;
          X.v = vid; X.pos = -1; X.alpha = int(ai); X.beta = bi;
          for(int k = 0; k < 3; ++k) X.b[k] = (1 - sigma) * A.b[0][k] + sigma * A.b[1][k];
        }
        cp.c.push_back(X); cm.c.push_back(X);
      }
      F.next.push_back(std::move(cp)); F.next.push_back(std::move(cm));
    }
    F.cells.swap(F.next);
  }
  return Status::OK;
}

/// the overlay piece (in `Q_of_face`) that contains the cell: the piece on its side of the arc
/// that cut it last, or for an uncut cell the piece with a boundary side through the middle of
/// one of the cell's boundary sides; -1 if none
inline int assign_cell_to_piece(const Overlay_cell& cell, const Overlay_face& F, const std::vector<Common_subdivision::Polygon>& QQ,
                                const std::vector<std::size_t>& Q_of_face)
{
  typedef Common_subdivision::Polygon Polygon;
  int qi = -1;
  if(cell.arc >= 0) qi = F.arcs[std::size_t(cell.arc)].piece[cell.side];
  else {
    const std::size_t n = cell.c.size();
    for(std::size_t c = 0; c < n && qi < 0; ++c) {
      const Overlay_point &p = cell.c[c], &q = cell.c[(c + 1) % n];
      const int s = common_side(p, q);
      if(s < 0) continue;
      const double mid = 0.5 * (side_parameter(p, s) + side_parameter(q, s));
      for(std::size_t qj : Q_of_face) {
        const Polygon& Q = QQ[qj];
        const std::size_t m = Q.vertices.size();
        for(std::size_t e = 0; e < m && qi < 0; ++e) {
          const Overlay_point a = overlay_point(Q.vertices[e], Q.t_barycentric[e]), b = overlay_point(Q.vertices[(e + 1) % m], Q.t_barycentric[(e + 1) % m]);
          if(common_side(a, b) != s) continue;
          const double ta = side_parameter(a, s), tb = side_parameter(b, s);
          if(mid > (std::min)(ta, tb) && mid < (std::max)(ta, tb)) qi = int(qj);
        }
        if(qi >= 0) break;
      }
    }
  }
  return qi;
}

/// the output polygon of a cell in the overlay piece `Q` (isometry `I`) and the T face `f` of its
/// polygon (projective map `K`): per corner, its T0 coordinates (by the isometry, exact on T0's
/// vertices and edges) and its T coordinates (by the projective map, exact on T's vertices and
/// edges); a vertex first met here gets them; the deviations go into the diagnostics of `out`,
/// and `maps` (if given) receives the projective map of the polygon from T to T0 coordinates
inline Status barycentric_of_cell(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& t,
                                  const std::array<std::array<double, 2>, 3>& chp, const Overlay_cell& cell,
                                  const Common_subdivision::Polygon& Q, const Overlay_isometry& I,
                                  Intrinsic_triangulation::Index f, const Mat3& K, Overlay_vertex_data& data,
                                  Common_subdivision& out, std::vector<Mat3>* maps, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 3> B3;
  typedef std::array<double, 2> P2;
  typedef Common_subdivision::Polygon Polygon;
  const Index null = Itr::null();
  const std::size_t nv = data.nv;
  std::vector<Common_subdivision::Vertex>& V = out.vertices;
  const Index g = Q.t0_face;
  const auto ch0 = face_chart(t0, g);
  const double A0 = orient2(ch0[0], ch0[1], ch0[2]);
  Polygon out_p;
  out_p.t0_face = g; out_p.t_face = f;
  for(const Overlay_point& x : cell.c) {
    const Index v = x.v;
    // T0 side
    const P2 pf = chart_point(chp, x.b);
    const double dx = pf[0] - I.c0[0], dy = pf[1] - I.c0[1];
    const P2 pg = { I.c1[0] + I.cr * dx - I.sr * dy, I.c1[1] + I.sr * dx + I.cr * dy };
    B3 b0 = { orient2(pg, ch0[1], ch0[2]) / A0, orient2(ch0[0], pg, ch0[2]) / A0, orient2(ch0[0], ch0[1], pg) / A0 };
    B3 e0b = { 0, 0, 0 };
    if(v < nv) {
      int best = -1;
      for(int k = 0; k < 3; ++k) if(t0.origin(Itr::halfedge(g, k)) == v && (best < 0 || b0[k] > b0[best])) best = k;
      if(best < 0) return subdivision_inconsistency(message, "a vertex is not a corner of its T0 face (Euclidean prefix)");
      e0b[best] = 1;
    } else if(data.vertex_t0_edge[v] != null) {
      int best = -1;
      for(int k = 0; k < 3; ++k) if(t0.edge(Itr::halfedge(g, k)) == data.vertex_t0_edge[v] && (best < 0 || b0[(k + 2) % 3] < b0[(best + 2) % 3])) best = k;
      if(best < 0) return subdivision_inconsistency(message, "a vertex is not on its T0 edge (Euclidean prefix)");
      const Index H = Itr::halfedge(g, best);
      const double tt = data.vertex_t0_param[v];
      const bool ref = t0.edge_halfedge(data.vertex_t0_edge[v]) == H;
      e0b[H % 3] = ref ? 1 - tt : tt; e0b[(H + 1) % 3] = ref ? tt : 1 - tt;
    } else if(data.vertex_in_t0[v]) e0b = V[v].t0_barycentric;
    else { V[v].t0_face = g; V[v].t0_barycentric = b0; data.vertex_in_t0[v] = 1; e0b = b0; }
    for(int k = 0; k < 3; ++k) out.max_correspondence_error = (std::max)(out.max_correspondence_error, std::fabs(e0b[k] - b0[k]));
    // T side
    const B3 b1 = apply_projective(K, x.b);
    B3 e1b = { 0, 0, 0 };
    if(v < nv) {
      int best = -1;
      for(int k = 0; k < 3; ++k) if(t.origin(Itr::halfedge(f, k)) == v && (best < 0 || b1[k] > b1[best])) best = k;
      if(best < 0) return subdivision_inconsistency(message, "a vertex is not a corner of its T face (Euclidean prefix)");
      e1b[best] = 1;
    } else if(data.vertex_t_edge[v] != null) {
      int best = -1;
      for(int k = 0; k < 3; ++k) if(t.edge(Itr::halfedge(f, k)) == data.vertex_t_edge[v] && (best < 0 || b1[(k + 2) % 3] < b1[(best + 2) % 3])) best = k;
      if(best < 0) return subdivision_inconsistency(message, "a vertex is not on its T edge (Euclidean prefix)");
      const Index H = Itr::halfedge(f, best);
      const bool ref = t.edge_halfedge(data.vertex_t_edge[v]) == H;
      if(!data.vertex_t_param_known[v]) {
        const double s = b1[(H + 1) % 3] / (b1[H % 3] + b1[(H + 1) % 3]);
        data.vertex_t_param[v] = ref ? s : 1 - s;
        data.vertex_t_param_known[v] = 1;
        const Index h = t.edge_halfedge(data.vertex_t_edge[v]);
        V[v].t_face = Itr::face(h); V[v].t_barycentric = { 0, 0, 0 };
        V[v].t_barycentric[h % 3] = 1 - data.vertex_t_param[v]; V[v].t_barycentric[(h + 1) % 3] = data.vertex_t_param[v];
      }
      const double tau = data.vertex_t_param[v];
      e1b[H % 3] = ref ? 1 - tau : tau; e1b[(H + 1) % 3] = ref ? tau : 1 - tau;
    } else if(data.vertex_in_t[v]) e1b = V[v].t_barycentric;
    else { V[v].t_face = f; V[v].t_barycentric = b1; data.vertex_in_t[v] = 1; e1b = b1; }
    for(int k = 0; k < 3; ++k) out.max_projective_map_error = (std::max)(out.max_projective_map_error, std::fabs(e1b[k] - b1[k]));
    out_p.vertices.push_back(v);
    out_p.t0_barycentric.push_back(e0b);
    out_p.t_barycentric.push_back(e1b);
  }
  out.polygons.push_back(std::move(out_p));
  if(maps) { // T-barycentric -> T0'-barycentric (K^-1) -> chart of f' -> isometry -> chart of g -> T0-barycentric
    const Mat3 iso_m = { { I.cr, -I.sr, I.c1[0] - (I.cr * I.c0[0] - I.sr * I.c0[1]),
                           I.sr, I.cr, I.c1[1] - (I.sr * I.c0[0] + I.cr * I.c0[1]), 0, 0, 1 } };
    maps->push_back(mat3_mul(mat3_adjugate(chart_matrix(ch0)),
                             mat3_mul(iso_m, mat3_mul(chart_matrix(chp), mat3_adjugate(K)))));
  }
  return Status::OK;
}

/*
The Euclidean prefix: `ov` is the subdivision of T0 and T0' (Euclidean overlay, ov.t = T0'), `tp`
is T0' with its (Euclidean) lengths, `cs` the subdivision of T0' and T (Ptolemy part) with its
strips `ptolemy_extra`, `overlay_extra` those of the overlay. Every cell of the output is a piece
of a polygon P of `cs` (in a face f' of T0', a face f of T) cut by the T0 arcs in f' (the chords
that bound the overlay pieces Q of f'): all chords are straight in the Euclidean chart of f',
which is also its Klein chart. Which side of a chord a point lies on is decided by the order of
the end points along the boundary of f'; positions are chord intersections in the chart of f'.
The chart of f' maps to T0's face of Q by the isometry of Q, and to T's face f by the projective
map of P.
*/
inline Status refine_by_euclidean_overlay(const Intrinsic_triangulation& t0, const Intrinsic_triangulation& tp,
                                          const Common_subdivision& ov, const Subdivision_extra& overlay_extra,
                                          const Common_subdivision& cs, const Subdivision_extra& ptolemy_extra,
                                          Common_subdivision& out, std::string* message,
                                          std::vector<Mat3>* maps = nullptr)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Polygon Polygon;
  const Itr& t = cs.t;
  const std::size_t nf = t0.number_of_faces();
  std::vector<Common_subdivision::Vertex>& V = out.vertices;
  Overlay_vertex_data data;
  overlay_vertices(t0, tp, ov, overlay_extra, cs, ptolemy_extra, V, data);

  // the projective map of every polygon P of cs: final T-barycentric ~ K (T0'-barycentric)
  const std::vector<Polygon>& PP = cs.polygons;
  std::vector<Mat3> K;
  {
    std::string why;
    if(!ptolemy_polygon_maps(tp, cs, ptolemy_extra, K, why)) return subdivision_inconsistency(message, why);
  }
  // the isometry of every overlay piece Q: chart of f' -> chart of its T0 face
  const std::vector<Polygon>& QQ = ov.polygons;
  const std::vector<Overlay_isometry> iso = overlay_piece_isometries(t0, tp, QQ);

  // polygons and pieces by face of T0'
  std::vector<std::vector<std::size_t> > P_of(nf), Q_of(nf);
  for(std::size_t pi = 0; pi < PP.size(); ++pi) P_of[PP[pi].t0_face].push_back(pi);
  for(std::size_t qi = 0; qi < QQ.size(); ++qi) Q_of[QQ[qi].t_face].push_back(qi);

  Overlay_face F;
  for(Index fp = 0; fp < Index(nf); ++fp) {
    const auto chp = face_chart(tp, fp);
    F.clear();
    Status s = overlay_cells(t0, QQ, Q_of[fp], PP, P_of[fp], data, F, message);
    if(s != Status::OK) return s;
    s = cut_overlay_cells(t0, chp, F, V, data, message);
    if(s != Status::OK) return s;
    // output
    for(const Overlay_cell& cell : F.cells) {
      const int qi = assign_cell_to_piece(cell, F, QQ, Q_of[fp]);
      if(qi < 0) return subdivision_inconsistency(message, "a cell in no overlay piece (Euclidean prefix)");
      s = barycentric_of_cell(t0, t, chp, cell, QQ[std::size_t(qi)], iso[std::size_t(qi)], PP[cell.P].t_face, K[cell.P],
                              data, out, maps, message);
      if(s != Status::OK) return s;
    }
  }
  for(std::size_t v = 0; v < V.size(); ++v)
    if(!data.vertex_in_t0[v] || !data.vertex_in_t[v] || !data.vertex_t_param_known[v])
      return subdivision_inconsistency(message, "vertex " + std::to_string(v) + " is in no polygon (Euclidean prefix)");
  return Status::OK;
}

/// `compute_common_subdivision()` without a suffix; with `maps`, the projective map of every
/// polygon from its T-barycentric to its T0-barycentric coordinates
inline Status common_subdivision_prefix(const Intrinsic_triangulation& t0,
                                        const std::vector<Intrinsic_triangulation::Index>& flip_sequence,
                                        const std::vector<double>& final_lengths,
                                        Common_subdivision& out, std::string* message,
                                        std::size_t euclidean_prefix, std::vector<Mat3>* maps)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index* seq = flip_sequence.data();
  if(maps) maps->clear();
  if(euclidean_prefix == 0) {
    Subdivision_extra x;
    const Status s = internal::subdivision_impl(t0, seq, flip_sequence.size(), Flip_rule::PTOLEMY, &final_lengths, out, message,
                                                maps ? &x : nullptr);
    if(s != Status::OK) return s;
    out.lengths = final_lengths;
    if(maps) {
      std::vector<Mat3> K;
      std::string why;
      if(!ptolemy_polygon_maps(t0, out, x, K, why)) {
        out = Common_subdivision();
        return subdivision_inconsistency(message, why);
      }
      for(const Mat3& k : K) maps->push_back(mat3_adjugate(k));
    }
    return s;
  }
  out = Common_subdivision();
  if(euclidean_prefix > flip_sequence.size())
    return subdivision_refusal(message, "a Euclidean prefix of " + std::to_string(euclidean_prefix) + " flips in a sequence of " +
                                        std::to_string(flip_sequence.size()));
  if(final_lengths.size() != t0.number_of_edges())
    return internal::subdivision_impl(t0, seq, 0, Flip_rule::PTOLEMY, &final_lengths, out, message, nullptr); // reports the size
  // T0 x T0' (Euclidean), then T0' x T (Ptolemy)
  Common_subdivision ov, cs;
  internal::Subdivision_extra overlay_extra, ptolemy_extra;
  Status s = internal::subdivision_impl(t0, seq, euclidean_prefix, Flip_rule::EUCLIDEAN, nullptr, ov, message, &overlay_extra);
  if(s != Status::OK) return s;
  Itr tp = ov.t;
  for(Index e = 0; e < Index(tp.number_of_edges()); ++e) tp.set_length(e, ov.ptolemy_lengths[e]);
  std::vector<Index> rest(flip_sequence.begin() + std::ptrdiff_t(euclidean_prefix), flip_sequence.end());
  s = internal::subdivision_impl(tp, rest.data(), rest.size(), Flip_rule::PTOLEMY, &final_lengths, cs, message, &ptolemy_extra);
  if(s != Status::OK) {
    if(message) *message += " (after the Euclidean prefix)";
    return s;
  }
  s = internal::refine_by_euclidean_overlay(t0, tp, ov, overlay_extra, cs, ptolemy_extra, out, message, maps);
  if(s != Status::OK) { out = Common_subdivision(); return s; }
  out.lengths = final_lengths;
  out.t = cs.t;
  out.ptolemy_lengths = cs.ptolemy_lengths;
  out.intermediate = tp;
  out.euclidean_prefix = euclidean_prefix;
  out.max_strip_length_error = (std::max)(ov.max_strip_length_error, cs.max_strip_length_error);
  out.max_scale_factor_spread = cs.max_scale_factor_spread;
  const std::size_t nv = t0.number_of_vertices(), ne = t0.number_of_edges();
  out.t0_vertex_map.resize(nv);
  for(Index v = 0; v < Index(nv); ++v) out.t0_vertex_map[v] = v;
  out.normal_coordinates.assign(ne, 0);
  for(const Common_subdivision::Vertex& x : out.vertices)
    if(x.t0_edge != Itr::null() && x.t_edge != Itr::null()) ++out.normal_coordinates[x.t_edge];
  for(Index e = 0; e < Index(ne); ++e)
    if(ptolemy_extra.shared[e] != Itr::null() && overlay_extra.shared[ptolemy_extra.shared[e]] != Itr::null()) out.normal_coordinates[e] = -1;
  if(message) message->clear();
  return Status::OK;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_EUCLIDEAN_PREFIX_H
