// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_EUCLIDEAN_SUFFIX_H
#define CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_EUCLIDEAN_SUFFIX_H

/// \file internal/subdivision/euclidean_suffix.h
/// Part of `common_subdivision.h` (which includes it after `Common_subdivision`): the Euclidean
/// suffix of the common subdivision (flips of the final metric after the Ptolemy ones, which cut
/// the polygons along the new diagonals), and `compute_common_subdivision()` with prefix, Ptolemy
/// flips and suffix.

#ifndef CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
#error "internal/subdivision/euclidean_suffix.h is a part of <CGAL/Ricci_flow/common_subdivision.h>: include that header"
#endif

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/subdivision/charts.h>
#include <CGAL/Ricci_flow/internal/subdivision/euclidean_prefix.h>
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

/// a failure of the Euclidean suffix (see `subdivision_refusal()`, `subdivision_inconsistency()`)
inline Status suffix_refusal(std::string* message, const std::string& m) { return subdivision_refusal(message, m + " (Euclidean suffix)"); }
inline Status suffix_inconsistency(std::string* message, const std::string& m) { return subdivision_inconsistency(message, m + " (Euclidean suffix)"); }

/// a corner of a polygon in the flipped quad: its chart point, its coordinates in its old face and
/// in T0, the label pairs (bit masks) of the quad sides it lies on (up to two)
struct Suffix_corner { Intrinsic_triangulation::Index v; std::array<double, 2> x; std::array<double, 3> b_old; std::array<double, 3> b0; int zero_pair_a, zero_pair_b; bool on_diagonal; };

/// a new vertex on a polygon side: its chart point, its T0 face, coordinates and edge (or null)
struct Suffix_cut { Intrinsic_triangulation::Index v; std::array<double, 2> x; Intrinsic_triangulation::Index t0_face; std::array<double, 3> b0; Intrinsic_triangulation::Index e0; };

/// the side of the new diagonal of every vertex, decided once per vertex and flip
struct Suffix_vertex_sides { std::vector<int> stamp, side; std::vector<double> orient; };

/// the quad of a run of flips of edge `e`: its corners i, j, k, l (labels 0..3) in its chart
/// (final metric), the labels of the corners of its two faces before and after, the diagonal
struct Suffix_quad
{
  typedef Intrinsic_triangulation::Index Index;
  typedef std::array<double, 2> P2;
  typedef std::array<double, 3> B3;
  Index e;
  bool geometric;          // an odd run: one Euclidean flip (an even run is a relabelling)
  Index f[2];              // the two faces (the same indices after the flips)
  P2 P[4];
  int old_label[2][3], new_label[2][3];
  int face_of_i, face_of_j;// the new faces holding i and j
  int d0, d1;              // the diagonal's pair of labels, after
  double dlen, sign_i;     // its length; the side of the new diagonal i lies on

  static bool has(const int* lab, int x) { return lab[0] == x || lab[1] == x || lab[2] == x; }
  /// a corner's chart point and the label pairs of the quad sides it lies on
  Suffix_corner make_corner(int a, Index v, const B3& b, const B3& b0) const
  {
    Suffix_corner c;
    c.v = v; c.b_old = b; c.b0 = b0; c.on_diagonal = false;
    c.x = P2{ { 0, 0 } };
    for(int k = 0; k < 3; ++k) { c.x[0] += b[k] * P[old_label[a][k]][0]; c.x[1] += b[k] * P[old_label[a][k]][1]; }
    c.zero_pair_a = c.zero_pair_b = -1; // bit masks of labels of the sides it is on (up to two)
    for(int k = 0; k < 3; ++k)
      if(b[k] == 0) {
        const int mask = (1 << old_label[a][(k + 1) % 3]) | (1 << old_label[a][(k + 2) % 3]);
        if(c.zero_pair_a < 0) c.zero_pair_a = mask; else c.zero_pair_b = mask;
      }
    return c;
  }
  /// coordinates in new face a2 of a corner, exact on the sides it is on
  B3 new_bary(int a2, const Suffix_corner& c, int hot_label) const
  {
    B3 b;
    const int* L = new_label[a2];
    if(hot_label >= 0) {
      b = { { 0, 0, 0 } };
      for(int k = 0; k < 3; ++k) if(L[k] == hot_label) b[k] = 1;
      return b;
    }
    const double A = orient2(P[L[0]], P[L[1]], P[L[2]]);
    b = { { orient2(c.x, P[L[1]], P[L[2]]) / A, orient2(P[L[0]], c.x, P[L[2]]) / A, orient2(P[L[0]], P[L[1]], c.x) / A } };
    const int dmask = (1 << d0) | (1 << d1);
    for(int k = 0; k < 3; ++k) {
      const int mask = (1 << L[(k + 1) % 3]) | (1 << L[(k + 2) % 3]);
      const bool diagonal_side = mask == dmask;
      const bool on_old = (c.zero_pair_a == mask || c.zero_pair_b == mask) && (!geometric || mask != 3); // not the removed ij
      if((diagonal_side && c.on_diagonal) || on_old) b[k] = 0;
    }
    double sum = 0;
    for(int k = 0; k < 3; ++k) { b[k] = (std::max)(0.0, b[k]); sum += b[k]; }
    for(int k = 0; k < 3; ++k) b[k] /= sum;
    return b;
  }
  /// the map from new-face coordinates to old-face coordinates (the columns: the new corners in the old face)
  Mat3 change_of_face(int a, int a2) const
  {
    Mat3 B;
    const int* Lo = old_label[a];
    const double A = orient2(P[Lo[0]], P[Lo[1]], P[Lo[2]]);
    for(int c = 0; c < 3; ++c) {
      const P2& x = P[new_label[a2][c]];
      const B3 b = { { orient2(x, P[Lo[1]], P[Lo[2]]) / A, orient2(P[Lo[0]], x, P[Lo[2]]) / A, orient2(P[Lo[0]], P[Lo[1]], x) / A } };
      for(int k = 0; k < 3; ++k) B[3 * k + c] = (Lo[k] == new_label[a2][c]) ? 1.0 : (has(Lo, new_label[a2][c]) ? 0.0 : b[k]);
    }
    return B;
  }
};

/// the parameter of a point of T0 edge e0 (barycentric b in face g) along t0.edge_halfedge(e0)
inline double t0_edge_parameter(const Intrinsic_triangulation& t0, Intrinsic_triangulation::Index g,
                                const std::array<double, 3>& b, Intrinsic_triangulation::Index e0)
{
  Intrinsic_triangulation::Index f = g;
  std::array<double, 3> c = b;
  if(!onto_edge(t0, f, c, e0)) return -1.0;
  return c[(t0.edge_halfedge(e0) + 1) % 3];
}

/// checks the quad of the run of `run` flips of edge `e` of T = `cs.t` (not a boundary edge, two
/// faces, strictly convex in the final metric `lengths` for a Euclidean flip), lays it out, flips
/// it with the labels its flips move, and sets the new length (Euclidean flip length, Ptolemy
/// length of the flip) of a geometric flip
inline Status suffix_check_flip(Common_subdivision& cs, std::vector<double>& lengths, Intrinsic_triangulation::Index e,
                                std::size_t run, std::vector<char>& flipped, Suffix_quad& quad, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  Itr& T = cs.t;
  const bool geometric = run % 2 == 1;
  quad.e = e; quad.geometric = geometric;
  if(T.is_boundary_edge(e)) return suffix_refusal(message, "boundary edge " + std::to_string(e) + " cannot flip");
  const Index h = T.edge_halfedge(e), w = T.twin(h);
  Index* f = quad.f;
  f[0] = Itr::face(h); f[1] = Itr::face(w);
  if(f[0] == f[1]) return suffix_refusal(message, "edge " + std::to_string(e) + " has one face on both sides");
  // the quad's corners i, j, k, l (labels 0..3) in its chart; per halfedge of the two faces, the label of its origin
  const Index slot[6] = { h, Itr::next(h), Itr::prev(h), w, Itr::next(w), Itr::prev(w) };
  int label[6] = { 0, 1, 2, 1, 0, 3 };
  auto label_of = [&](Index g) { for(int q = 0; q < 6; ++q) if(slot[q] == g) return q; return -1; };
  const Index vertex_of[4] = { T.origin(h), T.origin(w), T.origin(Itr::prev(h)), T.origin(Itr::prev(w)) };
  double q5[5];
  quad_lengths(T, lengths, e, q5); // ik, jk, il, jl, ij
  P2* P = quad.P;
  P[0] = P2{ { 0, 0 } }; P[1] = P2{ { q5[4], 0 } };
  P[2] = apex_position(P[0], P[1], q5[0], q5[1]);
  P[3] = apex_position(P[1], P[0], q5[3], q5[2]);
  const Index side_edge[4] = { T.edge(Itr::prev(h)), T.edge(Itr::next(h)), T.edge(Itr::next(w)), T.edge(Itr::prev(w)) }; // ik, jk, il, jl
  double new_length = lengths[e];
  if(geometric) {
    new_length = euclidean_flip_length(q5);
    const double oi = orient2(P[2], P[3], P[0]), oj = orient2(P[2], P[3], P[1]);
    if(!(new_length > 0) || !(oi * oj < 0) || !(orient2(P[0], P[1], P[2]) > 0) || !(orient2(P[1], P[0], P[3]) > 0))
      return suffix_refusal(message, "the quad of edge " + std::to_string(e) + " is not convex in the final metric");
  }
  // old faces: per face, per corner, the label
  for(int a = 0; a < 2; ++a) for(int c = 0; c < 3; ++c) quad.old_label[a][c] = label[label_of(Itr::halfedge(f[a], c))];
  // the flips, with the labels they move
  for(std::size_t r = 0; r < run; ++r) {
    const Index hh = T.edge_halfedge(e), ww = T.twin(hh);
    const int qi = label_of(hh), qj = label_of(ww), qk = label_of(Itr::prev(hh)), ql = label_of(Itr::prev(ww));
    const int qn = label_of(Itr::next(hh)), qm = label_of(Itr::next(ww));
    if(qi < 0 || qj < 0 || qk < 0 || ql < 0 || qn < 0 || qm < 0) return suffix_inconsistency(message, "flip of edge " + std::to_string(e) + " left its quad");
    const int li = label[qi], lj = label[qj], lk = label[qk], ll = label[ql];
    if(!T.flip_edge(e)) return suffix_refusal(message, "flip of edge " + std::to_string(e) + " is refused");
    label[qi] = lk; label[qn] = ll; label[qk] = lj; label[qj] = ll; label[qm] = lk; label[ql] = li;
  }
  for(int q = 0; q < 6; ++q)
    if(T.origin(slot[q]) != vertex_of[label[q]]) return suffix_inconsistency(message, "flip of edge " + std::to_string(e) + ": inconsistent relabelling");
  for(int a = 0; a < 2; ++a) for(int c = 0; c < 3; ++c) quad.new_label[a][c] = label[label_of(Itr::halfedge(f[a], c))];
  if(geometric) {
    lengths[e] = new_length;
    const std::vector<double>& lp = cs.ptolemy_lengths;
    cs.ptolemy_lengths[e] = (lp[side_edge[0]] * lp[side_edge[3]] + lp[side_edge[1]] * lp[side_edge[2]]) / lp[e];
    flipped[e] = 1;
  }
  // the new faces: which one holds label 0 (i), which label 1 (j)
  quad.face_of_i = Suffix_quad::has(quad.new_label[0], 0) ? 0 : 1; quad.face_of_j = Suffix_quad::has(quad.new_label[0], 1) ? 0 : 1;
  if(geometric ? quad.face_of_i == quad.face_of_j : false) return suffix_inconsistency(message, "flip of edge " + std::to_string(e) + ": i and j in one face");
  for(int a = 0; a < 2; ++a)
    if(orient2(P[quad.new_label[a][0]], P[quad.new_label[a][1]], P[quad.new_label[a][2]]) <= 0)
      return suffix_inconsistency(message, "flip of edge " + std::to_string(e) + ": a new face is not positively oriented");
  // the diagonal's pair of labels, after
  quad.d0 = geometric ? 2 : 0; quad.d1 = geometric ? 3 : 1;
  quad.dlen = std::hypot(P[quad.d1][0] - P[quad.d0][0], P[quad.d1][1] - P[quad.d0][1]);
  quad.sign_i = orient2(P[2], P[3], P[0]) > 0 ? 1 : -1;
  return Status::OK;
}

/// the new vertex where the side c -> d of polygon `Pg` (projective map `map_p`, old face `a` of
/// the quad) crosses the new diagonal, at `sigma` from c: its T0 coordinates by the polygon's
/// projective map, exact on the T0 side the polygon side is on; the vertex that the polygon on
/// the other side of the polygon side made, if any (`cut_of`), else a new one
inline Status suffix_new_vertex(const Intrinsic_triangulation& t0, Common_subdivision& cs, const Suffix_quad& quad,
                                const Common_subdivision::Polygon& Pg, const Mat3& map_p, int a,
                                const Suffix_corner& Cc, const Suffix_corner& Cd, double sigma,
                                std::map<std::pair<Intrinsic_triangulation::Index, Intrinsic_triangulation::Index>, std::vector<Suffix_cut> >& cut_of,
                                Suffix_vertex_sides& sides, int step, Suffix_corner& X, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  typedef std::array<double, 3> B3;
  typedef Common_subdivision::Vertex Vertex;
  const Index null = Itr::null();
  std::vector<Vertex>& V = cs.vertices;
  X.x = P2{ { Cc.x[0] + sigma * (Cd.x[0] - Cc.x[0]), Cc.x[1] + sigma * (Cd.x[1] - Cc.x[1]) } };
  X.zero_pair_a = X.zero_pair_b = -1;
  for(int k = 0; k < 3; ++k) {
    const bool z = Cc.b_old[k] == 0 && Cd.b_old[k] == 0;
    X.b_old[k] = z ? 0.0 : (1 - sigma) * Cc.b_old[k] + sigma * Cd.b_old[k];
    if(z) X.zero_pair_a = (1 << quad.old_label[a][(k + 1) % 3]) | (1 << quad.old_label[a][(k + 2) % 3]);
  }
  X.on_diagonal = true;
  // its T0 coordinates by the polygon's projective map, exact on the T0 side the polygon side is on
  B3 b0 = apply_projective(map_p, X.b_old);
  int zero = -1;
  for(int k = 0; k < 3; ++k) if(Cc.b0[k] == 0 && Cd.b0[k] == 0) { b0[k] = 0; zero = k; }
  double sum = 0;
  for(int k = 0; k < 3; ++k) { b0[k] = (std::max)(0.0, b0[k]); sum += b0[k]; }
  if(!(sum > 0)) return suffix_inconsistency(message, "a new vertex has no input coordinates (" + std::to_string(b0[0]) + ", " + std::to_string(b0[1]) + ", " + std::to_string(b0[2]) + ")");
  for(int k = 0; k < 3; ++k) b0[k] /= sum;
  X.b0 = b0;
  const Index e0 = zero >= 0 ? t0.edge(Itr::halfedge(Pg.t0_face, (zero + 1) % 3)) : null;
  const Index vc = Cc.v, vd = Cd.v;
  std::vector<Suffix_cut>& found = cut_of[std::make_pair((std::min)(vc, vd), (std::max)(vc, vd))];
  Index id = null;
  for(const Suffix_cut& k : found) {
    if(std::hypot(k.x[0] - X.x[0], k.x[1] - X.x[1]) > Tolerances::subdivision_same_point * quad.dlen) continue;
    id = k.v;
    double dev = -1;
    if(k.t0_face == Pg.t0_face) { dev = 0; for(int j = 0; j < 3; ++j) dev = (std::max)(dev, std::fabs(k.b0[j] - b0[j])); }
    else if(e0 != null && k.e0 == e0) dev = std::fabs(t0_edge_parameter(t0, k.t0_face, k.b0, e0) - t0_edge_parameter(t0, Pg.t0_face, b0, e0));
    if(dev >= 0) cs.max_suffix_map_error = (std::max)(cs.max_suffix_map_error, dev);
    break;
  }
  if(id == null) {
    id = Index(V.size());
    Vertex x;
    x.t0_vertex = null; x.t0_edge = e0; x.t_edge = quad.e;
    x.t0_face = Pg.t0_face; x.t0_barycentric = b0;
    if(e0 != null && !onto_edge(t0, x.t0_face, x.t0_barycentric, e0)) return suffix_inconsistency(message, "a new vertex is not on its input edge");
    x.t_face = null; x.t_barycentric = { { 0, 0, 0 } };
    x.intermediate_edge = V[vc].intermediate_edge == V[vd].intermediate_edge ? V[vc].intermediate_edge : null;
    V.push_back(x);
    sides.stamp.push_back(step); sides.side.push_back(0); sides.orient.push_back(0);
    found.push_back(Suffix_cut{ id, X.x, Pg.t0_face, b0, e0 });
  }
  X.v = id;
  return Status::OK;
}

/// cuts the polygon `p` (of a face of the flipped quad) along the new diagonal into its pieces in
/// the new faces (a relabelling: the face with the same corners), with their projective maps
inline Status suffix_cut_polygon(const Intrinsic_triangulation& t0, Common_subdivision& cs, std::vector<Mat3>& maps,
                                 std::vector<std::vector<std::size_t> >& of_face, const Suffix_quad& quad, std::size_t p,
                                 std::map<std::pair<Intrinsic_triangulation::Index, Intrinsic_triangulation::Index>, std::vector<Suffix_cut> >& cut_of,
                                 Suffix_vertex_sides& sides, int step, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 3> B3;
  typedef Common_subdivision::Polygon Polygon;
  typedef Suffix_quad Q4;
  const Index null = Itr::null(), e = quad.e;
  const std::size_t nv = t0.number_of_vertices();
  const bool geometric = quad.geometric;
  const std::array<double, 2>* P = quad.P;
  std::vector<Polygon>& PP = cs.polygons;
  std::vector<Common_subdivision::Vertex>& V = cs.vertices;
  const Polygon Pg = PP[p];
  const Mat3 map_p = maps[p];
  const int a = Pg.t_face == quad.f[0] ? 0 : 1;
  const std::size_t m = Pg.vertices.size();
  std::vector<Suffix_corner> C(m);
  std::vector<int> hot(m, -1), sd(m, 1);
  std::vector<double> od(m, 0);
  for(std::size_t c = 0; c < m; ++c) {
    const Index v = Pg.vertices[c];
    C[c] = quad.make_corner(a, v, Pg.t_barycentric[c], Pg.t0_barycentric[c]);
    if(v < Index(nv)) {
      for(int k = 0; k < 3; ++k) if(Pg.t_barycentric[c][k] == 1) hot[c] = quad.old_label[a][k];
      if(hot[c] < 0) return suffix_inconsistency(message, "a vertex of T is not a corner of its face");
      if(geometric) {
        sd[c] = hot[c] >= 2 ? 0 : (hot[c] == 0 ? int(quad.sign_i) : -int(quad.sign_i));
        od[c] = hot[c] >= 2 ? 0.0 : orient2(P[2], P[3], P[hot[c]]);
      }
      continue;
    }
    if(!geometric) continue;
    if(sides.stamp[v] != step) {
      sides.stamp[v] = step;
      const double o = orient2(P[2], P[3], C[c].x);
      sides.orient[v] = o;
      sides.side[v] = std::fabs(o) <= Tolerances::subdivision_on_diagonal * quad.dlen * quad.dlen ? 0 : (o > 0 ? 1 : -1);
      if(V[v].t_edge == e) V[v].t_edge = null; // on the removed diagonal: now inside a face
      if(sides.side[v] == 0) V[v].t_edge = e;       // on the new one
    }
    sd[c] = sides.side[v];
    od[c] = sides.orient[v];
    C[c].on_diagonal = sd[c] == 0;
  }
  bool plus = false, minus = false;
  for(std::size_t c = 0; c < m; ++c) { plus |= sd[c] > 0; minus |= sd[c] < 0; }
  if(!plus && !minus) return suffix_inconsistency(message, "a polygon lies on the new diagonal of edge " + std::to_string(e));
  std::vector<Suffix_corner> piece[2];
  std::vector<int> piece_hot[2];
  int piece_face[2] = { -1, -1 };
  if(!geometric) { // a relabelling: the face with the same corners
    piece[0] = C; piece_hot[0] = hot;
    for(int a2 = 0; a2 < 2; ++a2)
      if(Q4::has(quad.new_label[a2], quad.old_label[a][0]) && Q4::has(quad.new_label[a2], quad.old_label[a][1]) &&
         Q4::has(quad.new_label[a2], quad.old_label[a][2])) piece_face[0] = a2;
    if(piece_face[0] < 0) return suffix_inconsistency(message, "flip of edge " + std::to_string(e) + ": an even run changed the faces");
  } else if(!(plus && minus)) {
    piece[0] = C; piece_hot[0] = hot;
    piece_face[0] = (plus ? 1 : -1) == int(quad.sign_i) ? quad.face_of_i : quad.face_of_j;
  } else {
    piece_face[0] = int(quad.sign_i) == 1 ? quad.face_of_i : quad.face_of_j;  // side > 0
    piece_face[1] = int(quad.sign_i) == 1 ? quad.face_of_j : quad.face_of_i;  // side < 0
    for(std::size_t c = 0; c < m; ++c) {
      const std::size_t d = (c + 1) % m;
      if(sd[c] >= 0) { piece[0].push_back(C[c]); piece_hot[0].push_back(hot[c]); }
      if(sd[c] <= 0) { piece[1].push_back(C[c]); piece_hot[1].push_back(hot[c]); }
      if(sd[c] * sd[d] >= 0) continue;
      const double sigma = od[c] / (od[c] - od[d]);
      Suffix_corner X;
      const Status s = suffix_new_vertex(t0, cs, quad, Pg, map_p, a, C[c], C[d], sigma, cut_of, sides, step, X, message);
      if(s != Status::OK) return s;
      piece[0].push_back(X); piece[1].push_back(X);
      piece_hot[0].push_back(-1); piece_hot[1].push_back(-1);
    }
  }
  for(int pc = 0; pc < 2; ++pc) {
    if(piece_face[pc] < 0) continue;
    if(piece[pc].size() < 3) return suffix_inconsistency(message, "a degenerate piece of a polygon cut by edge " + std::to_string(e));
    const int a2 = piece_face[pc];
    Polygon Q;
    Q.t0_face = Pg.t0_face; Q.t_face = quad.f[a2];
    for(std::size_t c = 0; c < piece[pc].size(); ++c) {
      Q.vertices.push_back(piece[pc][c].v);
      Q.t0_barycentric.push_back(piece[pc][c].b0);
      Q.t_barycentric.push_back(quad.new_bary(a2, piece[pc][c], piece_hot[pc][c]));
      const B3& b = Q.t_barycentric.back();
      if(!(std::fabs(b[0] + b[1] + b[2] - 1) < Tolerances::subdivision_barycentric)) return suffix_inconsistency(message, "a corner of a piece is not in its new face (edge " + std::to_string(e) + ")");
    }
    const Mat3 M = mat3_mul(map_p, quad.change_of_face(a, a2));
    std::size_t id = p;
    if(pc == 1 && piece_face[0] >= 0) { id = PP.size(); PP.push_back(Polygon()); maps.push_back(Mat3()); }
    PP[id] = std::move(Q);
    maps[id] = M;
    of_face[quad.f[a2]].push_back(id);
  }
  return Status::OK;
}

/// cuts the polygons of the two faces of the flipped quad (`suffix_cut_polygon()`)
inline Status suffix_cut_polygons(const Intrinsic_triangulation& t0, Common_subdivision& cs, std::vector<Mat3>& maps,
                                  std::vector<std::vector<std::size_t> >& of_face, const Suffix_quad& quad,
                                  Suffix_vertex_sides& sides, int step, std::string* message)
{
  // the old polygons
  std::vector<std::size_t> polys = of_face[quad.f[0]];
  polys.insert(polys.end(), of_face[quad.f[1]].begin(), of_face[quad.f[1]].end());
  of_face[quad.f[0]].clear(); of_face[quad.f[1]].clear();
  std::map<std::pair<Intrinsic_triangulation::Index, Intrinsic_triangulation::Index>, std::vector<Suffix_cut> > cut_of; // polygon side (vertex pair) -> the new vertices on it
  for(std::size_t p : polys) {
    const Status s = suffix_cut_polygon(t0, cs, maps, of_face, quad, p, cut_of, sides, step, message);
    if(s != Status::OK) return s;
  }
  return Status::OK;
}

/// after the flips: the vertices' coordinates in T (a face of T that contains them; on their edge
/// of T exactly), the normal coordinates of T, its lengths
inline Status suffix_new_vertices(Common_subdivision& cs, const std::vector<char>& flipped, const std::vector<double>& lengths,
                                  std::size_t n, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index null = Itr::null();
  Itr& T = cs.t;
  const std::size_t ne = T.number_of_edges();
  std::vector<Common_subdivision::Vertex>& V = cs.vertices;
  std::vector<char> seen(V.size(), 0);
  for(const Common_subdivision::Polygon& Q : cs.polygons)
    for(std::size_t c = 0; c < Q.vertices.size(); ++c) {
      const Index v = Q.vertices[c];
      if(seen[v]) continue;
      seen[v] = 1;
      V[v].t_face = Q.t_face; V[v].t_barycentric = Q.t_barycentric[c];
      if(V[v].t_edge != null && !onto_edge(T, V[v].t_face, V[v].t_barycentric, V[v].t_edge))
        return suffix_inconsistency(message, "vertex " + std::to_string(v) + " is not on its edge of T");
    }
  for(std::size_t v = 0; v < V.size(); ++v) if(!seen[v]) return suffix_inconsistency(message, "vertex " + std::to_string(v) + " is in no polygon");
  for(Index e = 0; e < Index(ne); ++e) if(!(cs.normal_coordinates[e] < 0 && !flipped[e])) cs.normal_coordinates[e] = 0;
  for(const Common_subdivision::Vertex& x : V)
    if(x.t0_vertex == null && x.t0_edge != null && x.t_edge != null && cs.normal_coordinates[x.t_edge] >= 0) ++cs.normal_coordinates[x.t_edge];
  cs.lengths = lengths;
  cs.euclidean_suffix = n;
  if(message) message->clear();
  return Status::OK;
}

/*
The Euclidean suffix: `cs` is a common subdivision of T0 and T_D (its polygons in T_D's faces with
the final metric `lengths`, `maps[P]` the projective map of polygon P from its T-barycentric to its
T0-barycentric coordinates), and the `n` flips `seq` are Euclidean flips of the final metric. They
keep the metric, so the correspondence from T0 is unchanged: every polygon is cut by the new
diagonals, straight segments in the Euclidean chart of the flipped quad. The T0 edges bend where
they crossed the removed diagonals (in the quad's chart: the two faces are different Klein charts),
so those crossings stay vertices, and the polygons are pieces of (face of T0) x (face of T_D) x
(face of T). A new vertex is the crossing of a new diagonal with a polygon side; its T0 coordinates
come from the projective map of the polygon (both polygons on a side give them: the deviation is
`max_suffix_map_error`). A run of flips of one edge is one Euclidean flip if its length is odd (an
undo is three flips), a relabelling if it is even. Side tests are made once per vertex and flip
(consistent between the polygons that share it); a vertex within 1e-10 (relative to the
diagonal) of the new diagonal is put on it (e.g. the mirror of a symmetric double, where the
diagonal restores a mirror edge).
*/
inline Status euclidean_suffix(const Intrinsic_triangulation& t0, Common_subdivision& cs, std::vector<Mat3>& maps,
                               std::vector<double>& lengths, const Intrinsic_triangulation::Index* seq, std::size_t n,
                               std::string* message)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t ne = cs.t.number_of_edges();
  if(maps.size() != cs.polygons.size()) return suffix_inconsistency(message, "the polygons have no projective maps");
  std::vector<std::vector<std::size_t> > of_face(cs.t.number_of_faces());
  for(std::size_t p = 0; p < cs.polygons.size(); ++p) of_face[cs.polygons[p].t_face].push_back(p);
  std::vector<char> flipped(ne, 0);
  Suffix_vertex_sides sides;
  sides.stamp.assign(cs.vertices.size(), -1); sides.side.assign(cs.vertices.size(), 0);
  sides.orient.assign(cs.vertices.size(), 0);
  int step = 0;
  for(std::size_t s = 0; s < n; ++step) {
    const Index e = seq[s];
    if(e >= Index(ne)) return suffix_refusal(message, "edge " + std::to_string(e) + " does not exist");
    std::size_t run = 1;
    while(s + run < n && seq[s + run] == e) ++run;
    s += run;
    Suffix_quad quad;
    Status st = suffix_check_flip(cs, lengths, e, run, flipped, quad, message);
    if(st != Status::OK) return st;
    st = suffix_cut_polygons(t0, cs, maps, of_face, quad, sides, step, message);
    if(st != Status::OK) return st;
  }
  return suffix_new_vertices(cs, flipped, lengths, n, message);
}

/// `compute_common_subdivision()`: the prefix and the Ptolemy part (`common_subdivision_prefix()`),
/// then the suffix (`euclidean_suffix()`)
inline Status common_subdivision_with_suffix(const Intrinsic_triangulation& t0,
                                             const std::vector<Intrinsic_triangulation::Index>& flip_sequence,
                                             const std::vector<double>& final_lengths,
                                             Common_subdivision& out, std::string* message,
                                             std::size_t euclidean_prefix, std::size_t euclidean_suffix)
{
  typedef Intrinsic_triangulation::Index Index;
  if(euclidean_suffix == 0) return internal::common_subdivision_prefix(t0, flip_sequence, final_lengths, out, message, euclidean_prefix, nullptr);
  out = Common_subdivision();
  if(euclidean_prefix > flip_sequence.size() || euclidean_suffix > flip_sequence.size() - euclidean_prefix)
    return subdivision_refusal(message, "a Euclidean prefix of " + std::to_string(euclidean_prefix) + " and a suffix of " +
                                        std::to_string(euclidean_suffix) + " flips in a sequence of " + std::to_string(flip_sequence.size()));
  const std::vector<Index> head(flip_sequence.begin(), flip_sequence.end() - std::ptrdiff_t(euclidean_suffix));
  std::vector<internal::Mat3> maps;
  Status s = internal::common_subdivision_prefix(t0, head, final_lengths, out, message, euclidean_prefix, &maps);
  if(s != Status::OK) return s;
  std::vector<double> l = final_lengths;
  s = internal::euclidean_suffix(t0, out, maps, l, flip_sequence.data() + head.size(), euclidean_suffix, message);
  if(s != Status::OK) out = Common_subdivision();
  return s;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_EUCLIDEAN_SUFFIX_H
