// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of normal coordinates and of the common subdivision (common_subdivision.h):
//  (a) planar meshes with Euclidean flips (edges stay straight segments): the ordered, labelled
//      crossings and the normal coordinates agree with segment intersections, at checkpoints
//      along 3000 random flips; the integer flip formula agrees with the crossing lists;
//  (b) points on a circle (every quad cyclic: Ptolemy = Euclidean flips, every triangle's Klein
//      model is the same disk), final metric = a Moebius transformation of the disk (a vertex
//      scaling that stays planar): crossing points, 3D points and UVs against chord intersections;
//      the circumcircle-preserving projective map of a face;
//  (c) general Ptolemy flips (grid, and the closed double of a grid): each crossing recomputed
//      in an independent layout of the strip in one Klein disk (spinor coordinates), from both
//      T0 faces of the crossed edge, agrees with the library to 1e-12 (continuity);
//  (d) invariants everywhere: the polygons tile every T0 face and every T face (areas per face),
//      are convex and positively oriented in both charts, Euler characteristic, each T0 and T
//      edge is a monotone chain of subdivision edges; the corpus meshes after flip_to_delaunay.
//  (e) a Euclidean prefix (T0 -> T0' by Euclidean flips, then Ptolemy flips): points on a circle
//      (every vertex's UV against the Moebius image of two chords through it); a planar mesh
//      flipped to Delaunay with the Moebius image of T0' as final metric (chords of circumcircles);
//      general Ptolemy flips after the prefix (invariants, the projective maps of the pieces
//      against the Ptolemy part's crossings); a corpus disk with a real flow (flips recorded);
//  (f) self-folded triangles: (c) and (d) with random flips through them, and a flow with a sharp
//      cone that ends with one (the pieces tile the input, the final faces and the cut layout).
// The corpus meshes of (d) and (e) are the corpus part (`--part corpus`); the rest needs nothing.

#include <CGAL/Ricci_flow/common_subdivision.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/layout_planar.h>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <deque>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
typedef std::array<double, 2> P2;
typedef std::complex<double> Cx;

static const double PI = 3.14159265358979323846;

static double dist(const P2& a, const P2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }
static double orient(const P2& a, const P2& b, const P2& c)
{ return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); }

static Itr build(std::size_t nv, const std::vector<std::array<std::size_t, 3> >& tris, const std::vector<P2>& pts)
{
  std::vector<double> l(3 * tris.size());
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(int k = 0; k < 3; ++k) l[3 * f + k] = dist(pts[tris[f][k]], pts[tris[f][(k + 1) % 3]]);
  Itr itr;
  RF_CHECK(itr.build(nv, tris, l) == Status::OK);
  return itr;
}

/// n x n grid, interior points jittered; corner squares split so that no interior edge joins two
/// boundary vertices (so that the double is a simplicial closed surface)
static void grid(int n, std::mt19937& rng, double jitter, std::vector<P2>& pts, std::vector<std::array<std::size_t, 3> >& t)
{
  std::uniform_real_distribution<double> jt(-jitter, jitter);
  pts.clear(); t.clear();
  for(int y = 0; y < n; ++y)
    for(int x = 0; x < n; ++x) {
      const bool inner = x > 0 && y > 0 && x < n - 1 && y < n - 1;
      pts.push_back({ (x + (inner ? jt(rng) : 0.0)) / (n - 1), (y + (inner ? jt(rng) : 0.0)) / (n - 1) });
    }
  std::uniform_int_distribution<int> coin(0, 1);
  for(int y = 0; y + 1 < n; ++y)
    for(int x = 0; x + 1 < n; ++x) {
      const std::size_t a = y * n + x, b = a + 1, c = a + n + 1, d = a + n;
      int diag = coin(rng);
      if((x == 0 && y == 0) || (x == n - 2 && y == n - 2)) diag = 1;
      if((x == n - 2 && y == 0) || (x == 0 && y == n - 2)) diag = 0;
      if(diag) { t.push_back({ a, b, c }); t.push_back({ a, c, d }); }
      else { t.push_back({ a, b, d }); t.push_back({ b, c, d }); }
    }
}

/// Ptolemy flips to Delaunay, recording the flips
static void delaunay_flips(Itr& t, std::vector<double>& l, std::vector<Index>& seq)
{
  for(int pass = 0; pass < 20; ++pass) {
    std::deque<Index> q;
    std::vector<char> in(t.number_of_edges(), 1);
    for(Index e = 0; e < Index(t.number_of_edges()); ++e) q.push_back(e);
    std::size_t flips = 0;
    while(!q.empty()) {
      const Index e = q.front(); q.pop_front(); in[e] = 0;
      if(RF::is_delaunay_edge(t, l, e)) continue;
      if(!RF::flip_edge(t, l, e, RF::Flip_rule::PTOLEMY)) continue;
      seq.push_back(e); ++flips;
      const Index h = t.edge_halfedge(e), w = t.twin(h);
      for(Index s : { t.edge(Itr::next(h)), t.edge(Itr::prev(h)), t.edge(Itr::next(w)), t.edge(Itr::prev(w)) })
        if(!in[s]) { in[s] = 1; q.push_back(s); }
    }
    if(RF::is_delaunay(t, l) || flips == 0) return;
  }
}

/// `n` random flip attempts; `self_folded_seen` (if given) adds up the self-folded faces after each flip
static std::size_t random_flips(Itr& t, std::vector<double>& l, std::vector<Index>& seq, int n, std::mt19937& rng, RF::Flip_rule rule,
                                std::size_t* self_folded_seen = nullptr)
{
  std::uniform_int_distribution<Index> pick(0, Index(t.number_of_edges() - 1));
  std::size_t k = 0;
  for(int it = 0; it < n; ++it) {
    const Index e = pick(rng);
    if(RF::flip_edge(t, l, e, rule)) {
      seq.push_back(e); ++k;
      if(self_folded_seen) *self_folded_seen += t.number_of_self_folded_faces();
    }
  }
  return k;
}

/// the three corners of face f laid out from per-edge lengths (corner 0 at the origin, corner 1 on +x)
static std::array<P2, 3> chart(const Itr& t, const std::vector<double>& l, Index f)
{
  const double a = l[t.edge(3 * f)], b = l[t.edge(3 * f + 1)], c = l[t.edge(3 * f + 2)]; // c0c1, c1c2, c2c0
  const double x = (a * a + c * c - b * b) / (2 * a);
  const double y = std::sqrt((std::max)(0.0, c * c - x * x));
  return { P2{ 0, 0 }, P2{ a, 0 }, P2{ x, y } };
}
static P2 at(const std::array<P2, 3>& q, const std::array<double, 3>& b)
{ return { b[0] * q[0][0] + b[1] * q[1][0] + b[2] * q[2][0], b[0] * q[0][1] + b[1] * q[1][1] + b[2] * q[2][1] }; }
static double tri_area(const std::array<P2, 3>& q) { return 0.5 * orient(q[0], q[1], q[2]); }

/// the invariants of (d); returns the number of non-convex corners (printed)
struct Invariant_report { double area0 = 0, area1 = 0; std::size_t nonconvex0 = 0, nonconvex1 = 0, polygons = 0, vertices = 0, invalid_faces = 0; };
static Invariant_report check_invariants(const std::string& name, const Itr& t0, const RF::Common_subdivision& cs,
                                         const std::vector<double>& final_lengths, bool strict_convexity, bool t_order_by_index = true)
{
  Invariant_report r;
  const Itr& t = cs.t;
  const std::size_t nf = t0.number_of_faces();
  std::vector<double> a0(nf, 0.0), a1(nf, 0.0);
  std::vector<std::array<P2, 3> > ch0(nf), ch1(nf);
  std::vector<char> valid(nf, 1); // T faces whose final lengths are a strict triangle (charts exist)
  for(Index f = 0; f < Index(nf); ++f) {
    ch0[f] = chart(t0, t0.lengths(), f); ch1[f] = chart(t, final_lengths, f);
    const double a = final_lengths[t.edge(3 * f)], b = final_lengths[t.edge(3 * f + 1)], c = final_lengths[t.edge(3 * f + 2)];
    if(!(a < b + c && b < c + a && c < a + b)) { valid[f] = 0; ++r.invalid_faces; }
  }
  RF_CHECK_MSG(strict_convexity ? r.invalid_faces == 0 : true, name + ": the final faces are triangles");
  std::map<std::pair<Index, Index>, int> dir; // directed subdivision edges
  bool duplicate = false;
  double worst_neg = 0;
  for(const RF::Common_subdivision::Polygon& p : cs.polygons) {
    const std::size_t n = p.vertices.size();
    std::vector<P2> q0(n), q1(n);
    for(std::size_t c = 0; c < n; ++c) { q0[c] = at(ch0[p.t0_face], p.t0_barycentric[c]); q1[c] = at(ch1[p.t_face], p.t_barycentric[c]); }
    double s0 = 0, s1 = 0;
    for(std::size_t c = 0; c < n; ++c) {
      const std::size_t d = (c + 1) % n, e = (c + 2) % n;
      s0 += 0.5 * (q0[c][0] * q0[d][1] - q0[d][0] * q0[c][1]);
      s1 += 0.5 * (q1[c][0] * q1[d][1] - q1[d][0] * q1[c][1]);
      const double o0 = orient(q0[c], q0[d], q0[e]), o1 = orient(q1[c], q1[d], q1[e]);
      if(!(o0 > 0)) { ++r.nonconvex0; worst_neg = (std::min)(worst_neg, o0 / (dist(q0[c], q0[d]) * dist(q0[d], q0[e]))); }
      if(valid[p.t_face] && !(o1 > 0)) { ++r.nonconvex1; worst_neg = (std::min)(worst_neg, o1 / (dist(q1[c], q1[d]) * dist(q1[d], q1[e]))); }
      if(dir[{ p.vertices[c], p.vertices[d] }]++) duplicate = true;
    }
    a0[p.t0_face] += s0; a1[p.t_face] += s1;
  }
  double worst0 = 0, worst1 = 0;
  for(Index f = 0; f < Index(nf); ++f) {
    const double A0 = tri_area(ch0[f]), A1 = tri_area(ch1[f]);
    worst0 = (std::max)(worst0, std::fabs(a0[f] - A0) / A0);
    if(valid[f]) worst1 = (std::max)(worst1, std::fabs(a1[f] - A1) / A1);
    r.area0 += A0; r.area1 += A1;
  }
  RF_CHECK_MSG(worst0 < 1e-9 && worst1 < 1e-9, name + ": the polygons tile every face: rel. area error T0 " + std::to_string(worst0) +
               ", T " + std::to_string(worst1));
  RF_CHECK_MSG(!duplicate, name + ": no directed subdivision edge twice");
  std::size_t unmatched = 0;
  for(const auto& d : dir) if(!dir.count({ d.first.second, d.first.first })) ++unmatched;
  std::size_t boundary = 0;
  for(Index e = 0; e < Index(t0.number_of_edges()); ++e) boundary += t0.is_boundary_edge(e);
  const long E = long(dir.size() + unmatched) / 2;
  const long chi = long(cs.vertices.size()) - E + long(cs.polygons.size());
  RF_CHECK_MSG(chi == t0.euler_characteristic(), name + ": Euler characteristic " + std::to_string(chi));
  RF_CHECK_MSG(unmatched == boundary, name + ": unmatched subdivision edges are the boundary edges");
  if(strict_convexity)
    RF_CHECK_MSG(r.nonconvex0 == 0 && r.nonconvex1 == 0, name + ": convex polygons: " + std::to_string(r.nonconvex0) + " / " +
                 std::to_string(r.nonconvex1) + " non-positive corners, worst " + std::to_string(worst_neg));
  // chains: along each T0 edge and each T edge, the crossings sorted by parameter, with the end
  // points, are consecutive subdivision edges; and the parameters are strictly monotone
  std::vector<std::vector<std::pair<double, Index> > > on0(t0.number_of_edges()), on1(t.number_of_edges());
  for(Index v = 0; v < Index(cs.vertices.size()); ++v) {
    const RF::Common_subdivision::Vertex& x = cs.vertices[v];
    // (with a Euclidean prefix, crossings with T0' edges lie on one of the two edges only)
    if(x.t0_edge != Itr::null()) {
      const Index g0 = t0.edge_halfedge(x.t0_edge);
      RF_CHECK(Itr::face(g0) == x.t0_face);
      on0[x.t0_edge].emplace_back(x.t0_barycentric[(g0 + 1) % 3], v);
    }
    if(x.t_edge != Itr::null()) {
      const Index h = t.edge_halfedge(x.t_edge);
      RF_CHECK(Itr::face(h) == x.t_face);
      on1[x.t_edge].emplace_back(x.t_barycentric[(h + 1) % 3], v);
    }
  }
  std::size_t broken = 0, ties = 0;
  auto chain = [&](std::vector<std::pair<double, Index> >& s, Index a, Index b, bool sorted_expected) {
    std::vector<std::pair<double, Index> > sorted = s;
    std::stable_sort(sorted.begin(), sorted.end(), [](const std::pair<double, Index>& x, const std::pair<double, Index>& y) { return x.first < y.first; });
    if(sorted_expected) for(std::size_t i = 0; i < s.size(); ++i) if(s[i].second != sorted[i].second) ++broken;
    for(std::size_t i = 0; i + 1 < sorted.size(); ++i) if(!(sorted[i].first < sorted[i + 1].first)) ++ties;
    std::vector<Index> c;
    c.push_back(a);
    for(const auto& x : sorted) c.push_back(x.second);
    c.push_back(b);
    for(std::size_t i = 0; i + 1 < c.size(); ++i) if(!dir.count({ c[i], c[i + 1] }) && !dir.count({ c[i + 1], c[i] })) ++broken;
  };
  for(Index e = 0; e < Index(t0.number_of_edges()); ++e) {
    const Index g = t0.edge_halfedge(e);
    chain(on0[e], t0.origin(g), t0.target(g), false);
  }
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    chain(on1[e], t.origin(h), t.target(h), t_order_by_index);
  }
  RF_CHECK_MSG(broken == 0 && ties == 0, name + ": T0 and T edges are monotone chains of subdivision edges (" + std::to_string(broken) +
               " breaks, " + std::to_string(ties) + " ties)");
  RF_CHECK_MSG(cs.max_strip_length_error < 1e-11, name + ": Ptolemy length across the strips, rel. error " + std::to_string(cs.max_strip_length_error));
  r.polygons = cs.polygons.size(); r.vertices = cs.vertices.size();
  return r;
}

/// brute force: the crossings of T's straight edges with T0's, in order, against the normal coordinates
static bool crossings_match(const Itr& t0, const Itr& t, const RF::internal::Normal_coordinates& nc, const std::vector<P2>& pts,
                            std::size_t& total)
{
  bool ok = true;
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    const P2 &k = pts[t.input_vertex(t.origin(h))], &l = pts[t.input_vertex(t.target(h))];
    std::vector<std::pair<double, RF::internal::Normal_crossing> > geo;
    Index shared = Itr::null();
    bool same = false;
    for(Index e0 = 0; e0 < Index(t0.number_of_edges()); ++e0) {
      const Index g = t0.edge_halfedge(e0);
      const Index a = t0.origin(g), b = t0.target(g);
      if((a == t.origin(h) && b == t.target(h)) || (b == t.origin(h) && a == t.target(h))) { shared = e0; same = a == t.origin(h); continue; }
      const P2 &A = pts[t0.input_vertex(a)], &B = pts[t0.input_vertex(b)];
      const double o1 = orient(k, l, A), o2 = orient(k, l, B), o3 = orient(A, B, k), o4 = orient(A, B, l);
      if(o1 * o2 < 0 && o3 * o4 < 0) {
        RF::internal::Normal_crossing c;
        c.e0 = e0; c.r2l = o1 < 0; // A (origin) on the right of k->l
        geo.emplace_back(o3 / (o3 - o4), c);
      }
    }
    std::sort(geo.begin(), geo.end(), [](const std::pair<double, RF::internal::Normal_crossing>& x,
                                         const std::pair<double, RF::internal::Normal_crossing>& y) { return x.first < y.first; });
    total += geo.size();
    const std::vector<RF::internal::Normal_crossing>& s = nc.crossings(e);
    const int expected_n = shared != Itr::null() ? -1 : int(geo.size());
    if(nc.normal_coordinate(e) != expected_n) ok = false;
    if(shared != Itr::null() && (nc.shared_edge(e) != shared || nc.shared_same_direction(e) != same)) ok = false;
    if(s.size() != geo.size()) { ok = false; continue; }
    for(std::size_t m = 0; m < s.size(); ++m)
      if(s[m].e0 != geo[m].second.e0 || s[m].r2l != geo[m].second.r2l) ok = false;
  }
  return ok;
}

/// the number of edges of `t` (as vertex pairs) that are not edges of `t0`
static std::size_t edges_not_in(const Itr& t, const Itr& t0)
{
  std::set<std::pair<Index, Index> > e0;
  for(Index e = 0; e < Index(t0.number_of_edges()); ++e) {
    const Index h = t0.edge_halfedge(e);
    e0.insert(std::minmax(t0.origin(h), t0.target(h)));
  }
  std::size_t n = 0;
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    n += !e0.count(std::minmax(t.origin(h), t.target(h)));
  }
  return n;
}

// =============================================================================================
// (a)

static void test_euclidean_topology()
{
  std::mt19937 rng(11);
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  grid(9, rng, 0.35, pts, tris);
  const Itr t0 = build(pts.size(), tris, pts);
  Itr t = t0;
  std::vector<double> l = t0.lengths();
  RF::internal::Normal_coordinates nc;
  nc.init(t0);
  std::size_t total = 0, formula_mismatch = 0, flips = 0, checkpoints = 0, bad = 0, refused_convex = 0, new_edges = 0;
  int max_n = 0;
  std::vector<Index> seq;
  std::uniform_int_distribution<Index> pick(0, Index(t.number_of_edges() - 1));
  for(int it = 0; it < 6000; ++it) {
    const Index e = pick(rng);
    if(t.is_boundary_edge(e)) continue;
    { // a Euclidean flip keeps the edges straight only in a strictly convex quad
      const Index h = t.edge_halfedge(e), w = t.twin(h);
      const P2 &I = pts[t.origin(h)], &J = pts[t.target(h)], &K = pts[t.apex(h)], &Lq = pts[t.apex(w)];
      if(!(orient(K, Lq, J) > 0 && orient(Lq, K, I) > 0)) continue;
    }
    const int predicted = nc.flipped_normal_coordinate(t, e);
    const auto saved = nc.state(e);
    if(!nc.flip(t, e)) { ++bad; continue; }
    // a strictly convex quad of a planar straight-line triangulation always flips (its end points
    // have degree 3 at least: two triangles cannot fill the angle 2 pi around an interior vertex)
    if(!RF::flip_edge(t, l, e, RF::Flip_rule::EUCLIDEAN)) { nc.set_state(e, saved); ++refused_convex; continue; }
    seq.push_back(e);
    ++flips;
    if(predicted != nc.normal_coordinate(e)) ++formula_mismatch;
    max_n = (std::max)(max_n, nc.normal_coordinate(e));
    if(it % 200 == 0) { ++checkpoints; if(!crossings_match(t0, t, nc, pts, total)) ++bad; new_edges += edges_not_in(t, t0); }
  }
  if(!crossings_match(t0, t, nc, pts, total)) ++bad;
  new_edges += edges_not_in(t, t0);
  std::cout << "euclidean flips: " << flips << " flips, " << checkpoints << " checkpoints, " << total
            << " crossings compared, max normal coordinate " << max_n << "\n";
  RF_CHECK_MSG(bad == 0, std::to_string(bad) + " checkpoints where the crossings differ from segment intersections");
  RF_CHECK_MSG(formula_mismatch == 0, "the integer flip formula agrees with the crossing lists");
  RF_CHECK_MSG(refused_convex == 0, std::to_string(refused_convex) + " Euclidean flips of strictly convex quads refused");
  // the test is not trivial. Flips: exactly the picks of an interior edge with a strictly convex
  // quad flip (checked above); the floor of 1000 (a sixth of the picks) only guards against a
  // sequence too short to exercise the formula (the grid's boundary points are collinear, so no
  // general-position lower bound on flippable edges applies). Crossings: a straight edge of T
  // that is not an edge of T0 crosses some edge of T0 (T0 covers the convex hull and the inner
  // points are jittered off every line), so the crossings compared are at least the edges of T not
  // in T0, summed over the checkpoints; the crossing order along an edge matters from two on
  RF_CHECK_MSG(flips >= 1000, std::to_string(flips) + " flips");
  RF_CHECK_MSG(total >= new_edges && new_edges > 0, std::to_string(total) + " crossings for " + std::to_string(new_edges) + " edges not in T0");
  RF_CHECK_MSG(max_n >= 2, "some edge crosses two edges of T0 at least, " + std::to_string(max_n));
  // the same sequence through compute_common_subdivision: the same normal coordinates; the conformal
  // realisation of the same combinatorics (Ptolemy lengths); end with Ptolemy-Delaunay so that T's faces are triangles
  {
    Itr tt = t0;
    std::vector<double> lam = t0.lengths();
    std::size_t refused = 0;
    for(Index e : seq) refused += !RF::flip_edge(tt, lam, e, RF::Flip_rule::PTOLEMY);
    RF_CHECK(refused == 0); // the combinatorial conditions of a flip do not depend on the metric
    std::vector<Index> seq2 = seq;
    delaunay_flips(tt, lam, seq2);
    RF::Common_subdivision cs;
    std::string msg;
    RF_CHECK_MSG(RF::compute_common_subdivision(t0, seq2, lam, cs, &msg) == Status::OK, msg);
    RF_CHECK(cs.max_scale_factor_spread < 1e-12);
    check_invariants("grid, euclidean-random then ptolemy-delaunay", t0, cs, lam, true);
  }
}

// =============================================================================================
// (b)

static Cx mobius(Cx z) { const Cx a(0.45, -0.3), r = std::polar(1.0, 0.7); return r * (z - a) / (1.0 - std::conj(a) * z); }
static P2 p2(Cx z) { return { z.real(), z.imag() }; }
static Cx cx(const P2& p) { return Cx(p[0], p[1]); }

/// intersection of the segments ab and cd; s = parameter along ab
static P2 intersect(const P2& a, const P2& b, const P2& c, const P2& d, double* s = nullptr)
{
  const double o1 = orient(c, d, a), o2 = orient(c, d, b);
  const double u = o1 / (o1 - o2);
  if(s) *s = u;
  return { a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]) };
}

static void test_cyclic()
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(0, 2 * PI);
  const int n = 60;
  std::vector<double> th(n);
  for(double& a : th) a = ang(rng);
  std::sort(th.begin(), th.end());
  std::vector<P2> pts;
  for(double a : th) pts.push_back({ std::cos(a), std::sin(a) });
  // a random triangulation of the polygon as T0
  std::vector<std::array<std::size_t, 3> > fan;
  for(int i = 1; i + 1 < n; ++i) fan.push_back({ 0, std::size_t(i), std::size_t(i + 1) });
  std::vector<std::array<std::size_t, 3> > tris;
  {
    Itr a = build(pts.size(), fan, pts);
    std::vector<double> l = a.lengths();
    std::vector<Index> s;
    random_flips(a, l, s, 400, rng, RF::Flip_rule::EUCLIDEAN);
    for(Index f = 0; f < Index(a.number_of_faces()); ++f)
      tris.push_back({ a.input_vertex(a.origin(3 * f)), a.input_vertex(a.origin(3 * f + 1)), a.input_vertex(a.origin(3 * f + 2)) });
  }
  const Itr t0 = build(pts.size(), tris, pts);
  Itr t = t0;
  std::vector<double> lam = t0.lengths();
  std::vector<Index> seq;
  random_flips(t, lam, seq, 2000, rng, RF::Flip_rule::PTOLEMY);
  // final metric: the Moebius image, a vertex scaling of the chord lengths
  std::vector<P2> mp(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) mp[i] = p2(mobius(cx(pts[i])));
  std::vector<double> fl(t.number_of_edges());
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    fl[e] = dist(mp[t.input_vertex(t.origin(h))], mp[t.input_vertex(t.target(h))]);
  }
  RF::Common_subdivision cs;
  std::string msg;
  const auto c0 = std::chrono::steady_clock::now();
  RF_CHECK_MSG(RF::compute_common_subdivision(t0, seq, fl, cs, &msg) == Status::OK, msg);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  // topology against chords
  {
    RF::internal::Normal_coordinates nc;
    nc.init(t0);
    Itr tt = t0;
    std::vector<double> ll = t0.lengths();
    for(Index e : seq) { nc.flip(tt, e); RF::flip_edge(tt, ll, e, RF::Flip_rule::PTOLEMY); }
    std::size_t total = 0;
    RF_CHECK_MSG(crossings_match(t0, tt, nc, pts, total), "cyclic: crossings are the chord intersections");
    const std::size_t new_edges = edges_not_in(tt, t0);
    std::cout << "cyclic: " << seq.size() << " ptolemy flips, " << total << " crossings, " << new_edges << " edges not in T0, " << secs << " s\n";
    // a chord of the circle that is not an edge of T0 crosses some edge of T0 (points in convex position)
    RF_CHECK_MSG(total >= new_edges && new_edges > 0, "cyclic: " + std::to_string(total) + " crossings for " + std::to_string(new_edges) +
                 " chords not in T0");
  }
  // the circumcircle-preserving projective map of each T face: b' ~ e^{-u} b maps the circle of
  // the Ptolemy triangle onto that of the final one
  {
    double worst = 0;
    for(Index f = 0; f < Index(t.number_of_faces()); ++f) {
      const std::array<P2, 3> q = chart(cs.t, cs.ptolemy_lengths, f), Q = chart(cs.t, fl, f);
      double w[3];
      for(int k = 0; k < 3; ++k) {
        const Index v = cs.t.input_vertex(cs.t.origin(3 * f + k));
        w[k] = 1.0 / std::abs(1.0 / (1.0 - std::conj(Cx(0.45, -0.3)) * cx(pts[v])) /
                              (1.0 - std::conj(Cx(0.45, -0.3)) * cx(pts[v])) * (1.0 - std::norm(Cx(0.45, -0.3))));
      }
      // w_k = e^{-u_k} = 1 / |M'(z_k)|
      auto centre = [](const std::array<P2, 3>& x, double& R) {
        const double ax = x[0][0], ay = x[0][1], bx = x[1][0], by = x[1][1], cxx = x[2][0], cy = x[2][1];
        const double d = 2 * (ax * (by - cy) + bx * (cy - ay) + cxx * (ay - by));
        const double ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay) + (cxx * cxx + cy * cy) * (ay - by)) / d;
        const double uy = ((ax * ax + ay * ay) * (cxx - bx) + (bx * bx + by * by) * (ax - cxx) + (cxx * cxx + cy * cy) * (bx - ax)) / d;
        R = std::hypot(ax - ux, ay - uy);
        return P2{ ux, uy };
      };
      double r0, r1;
      const P2 o0 = centre(q, r0), o1 = centre(Q, r1);
      for(int s = 0; s < 8; ++s) {
        const double a = 2 * PI * s / 8 + 0.1;
        const P2 p = { o0[0] + r0 * std::cos(a), o0[1] + r0 * std::sin(a) };
        // barycentric coordinates of p (outside the triangle is fine)
        const double A = orient(q[0], q[1], q[2]);
        std::array<double, 3> b = { orient(p, q[1], q[2]) / A, orient(q[0], p, q[2]) / A, orient(q[0], q[1], p) / A };
        double sum = 0;
        for(int k = 0; k < 3; ++k) { b[k] *= w[k]; sum += b[k]; }
        for(int k = 0; k < 3; ++k) b[k] /= sum;
        const P2 P = at(Q, b);
        worst = (std::max)(worst, std::fabs(std::hypot(P[0] - o1[0], P[1] - o1[1]) - r1) / r1);
      }
    }
    RF_CHECK_MSG(worst < 1e-9, "b' ~ e^{-u} b maps circumcircle to circumcircle, rel. error " + std::to_string(worst));
  }
  // the crossing points, their 3D points and UVs against chord intersections
  {
    std::vector<std::array<double, 2> > corner_uv(3 * cs.t.number_of_faces());
    for(Index h = 0; h < Index(corner_uv.size()); ++h) corner_uv[h] = mp[cs.t.input_vertex(cs.t.origin(h))];
    std::vector<std::array<double, 3> > p3(pts.size());
    for(std::size_t i = 0; i < pts.size(); ++i) p3[i] = { pts[i][0], pts[i][1], 0.0 };
    const auto uv = RF::subdivision_vertex_uv(cs, corner_uv);
    const auto xyz = RF::subdivision_vertex_points(t0, cs, p3);
    const auto puv = RF::subdivision_polygon_uv(cs, corner_uv);
    double e_t = 0, e_uv = 0, e_xyz = 0, e_puv = 0;
    for(Index v = 0; v < Index(cs.vertices.size()); ++v) {
      const RF::Common_subdivision::Vertex& x = cs.vertices[v];
      P2 X0, X1;
      if(x.t0_edge == Itr::null()) { X0 = pts[t0.input_vertex(x.t0_vertex)]; X1 = mp[t0.input_vertex(x.t0_vertex)]; }
      else {
        const Index g = t0.edge_halfedge(x.t0_edge), h = cs.t.edge_halfedge(x.t_edge);
        const Index a = t0.input_vertex(t0.origin(g)), b = t0.input_vertex(t0.target(g));
        const Index k = cs.t.input_vertex(cs.t.origin(h)), l = cs.t.input_vertex(cs.t.target(h));
        double s;
        X0 = intersect(pts[a], pts[b], pts[k], pts[l], &s);
        X1 = intersect(mp[a], mp[b], mp[k], mp[l]);
        e_t = (std::max)(e_t, std::fabs(x.t0_barycentric[(g + 1) % 3] - s));
      }
      e_uv = (std::max)(e_uv, dist(uv[v], X1));
      e_xyz = (std::max)(e_xyz, std::hypot(dist({ xyz[v][0], xyz[v][1] }, X0), xyz[v][2]));
    }
    for(std::size_t p = 0; p < cs.polygons.size(); ++p)
      for(std::size_t c = 0; c < puv[p].size(); ++c) e_puv = (std::max)(e_puv, dist(puv[p][c], uv[cs.polygons[p].vertices[c]]));
    std::cout << "cyclic: max error t " << e_t << ", xyz " << e_xyz << ", uv " << e_uv << ", polygon uv " << e_puv << "\n";
    RF_CHECK_MSG(e_t < 1e-12 && e_xyz < 1e-12, "crossing points on T0's edges are the chord intersections");
    RF_CHECK_MSG(e_uv < 1e-11 && e_puv < 1e-11, "UVs are the chord intersections of the Moebius image");
  }
  check_invariants("cyclic", t0, cs, fl, true);
}

// =============================================================================================
// (c) continuity: each T edge's strip laid out in one Klein disk with spinor coordinates

static double det(const P2& a, const P2& b) { return a[0] * b[1] - a[1] * b[0]; }

static void check_strips(const std::string& name, const Itr& t0, const RF::Common_subdivision& cs, std::size_t max_len, double tol_disk)
{
  const Itr& t = cs.t;
  std::vector<std::vector<Index> > by_edge(t.number_of_edges());
  for(Index v = 0; v < Index(cs.vertices.size()); ++v)
    if(cs.vertices[v].t_edge != Itr::null()) by_edge[cs.vertices[v].t_edge].push_back(v);
  double worst_ab = 0, worst_lib = 0, worst_len = 0;
  std::size_t strips = 0, crossings = 0;
  auto L = [&](Index g) { return t0.length(t0.edge(g)); };
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const std::vector<Index>& vs = by_edge[e];
    if(vs.empty() || vs.size() > max_len) continue;
    const Index h = t.edge_halfedge(e), k = t.origin(h), l = t.target(h);
    // the T0 halfedges R->L crossed, R on the right of k->l
    std::vector<Index> g(vs.size());
    bool ok = true;
    for(int choice = 0; choice < 2; ++choice) {
      const Index g0 = t0.edge_halfedge(cs.vertices[vs[0]].t0_edge);
      g[0] = choice ? t0.twin(g0) : g0;
      ok = g[0] != Itr::null() && t0.apex(g[0]) == k;
      for(std::size_t m = 0; ok && m + 1 < vs.size(); ++m) {
        const Index tw = t0.twin(g[m]);
        const Index e1 = cs.vertices[vs[m + 1]].t0_edge;
        if(t0.edge(Itr::next(tw)) == e1) g[m + 1] = Itr::next(tw);
        else if(t0.edge(Itr::prev(tw)) == e1) g[m + 1] = Itr::prev(tw);
        else ok = false;
      }
      ok = ok && t0.apex(t0.twin(g.back())) == l;
      if(ok) break;
    }
    RF_CHECK_MSG(ok, name + ": the crossed T0 edges form a strip from k to l");
    if(!ok) continue;
    ++strips;
    // spinors: det(p_a, p_b) = lambda_ab for a before b counter-clockwise on the circle at infinity
    std::vector<P2> pR(vs.size()), pL(vs.size());
    P2 R = { 1, 0 }, Lp = { 0, L(g[0]) };
    const double lRL0 = L(g[0]);
    const P2 pk = { (-L(Itr::next(g[0])) * R[0] + L(Itr::prev(g[0])) * Lp[0]) / lRL0,
                    (-L(Itr::next(g[0])) * R[1] + L(Itr::prev(g[0])) * Lp[1]) / lRL0 };
    std::vector<P2> apexA(vs.size()), apexB(vs.size());
    apexA[0] = pk;
    for(std::size_t m = 0; m < vs.size(); ++m) {
      pR[m] = R; pL[m] = Lp;
      const Index tw = t0.twin(g[m]);
      const double lRL = L(g[m]), lRx = L(Itr::next(tw)), lxL = L(Itr::prev(tw));
      const P2 x = { (lxL * R[0] + lRx * Lp[0]) / lRL, (lxL * R[1] + lRx * Lp[1]) / lRL };
      apexB[m] = x;
      if(m + 1 < vs.size()) {
        if(g[m + 1] == Itr::next(tw)) Lp = x; else R = x;
        apexA[m + 1] = (g[m + 1] == Itr::next(tw)) ? pL[m] : pR[m];
      }
    }
    const P2 pl = apexB.back();
    worst_len = (std::max)(worst_len, std::fabs(std::fabs(det(pk, pl)) / cs.ptolemy_lengths[e] - 1));
    auto ideal = [](const P2& p) { const double a = 2 * std::atan2(p[1], p[0]); return P2{ std::cos(a), std::sin(a) }; };
    const P2 zk = ideal(pk), zl = ideal(pl);
    for(std::size_t m = 0; m < vs.size(); ++m) {
      const P2 zR = ideal(pR[m]), zL = ideal(pL[m]);
      double s;
      intersect(zR, zL, zk, zl, &s); // along the disk chord R -> L
      // the face chart -> disk map: b_disk ~ w b, w_i = l_ij l_ik c_jk / (l_jk c_ij c_ik); on RL: s/(1-s) = (w_L/w_R) t/(1-t)
      auto t_from = [&](const P2& zx, double l_Rx, double l_Lx) {
        const double cRL = dist(zR, zL), cRx = dist(zR, zx), cLx = dist(zL, zx), lRL = L(g[m]);
        const double wR = lRL * l_Rx * cLx / (l_Lx * cRL * cRx), wL = lRL * l_Lx * cRx / (l_Rx * cRL * cLx);
        const double odds = s / (1 - s) * wR / wL;
        return odds / (1 + odds);
      };
      const Index gA = g[m], tw = t0.twin(g[m]);
      const double tA = t_from(ideal(apexA[m]), L(Itr::prev(gA)), L(Itr::next(gA)));
      const double tB = t_from(ideal(apexB[m]), L(Itr::next(tw)), L(Itr::prev(tw)));
      const RF::Common_subdivision::Vertex& x = cs.vertices[vs[m]];
      const Index g0 = t0.edge_halfedge(x.t0_edge);
      const double lib = (g0 == g[m]) ? x.t0_barycentric[(g0 + 1) % 3] : x.t0_barycentric[g0 % 3]; // from R
      worst_ab = (std::max)(worst_ab, std::fabs(tA - tB));
      worst_lib = (std::max)(worst_lib, std::fabs(tA - lib));
      ++crossings;
    }
  }
  std::cout << name << ": strips " << strips << ", crossings " << crossings << ": |t(face A) - t(face B)| " << worst_ab
            << ", |t(disk) - t(library)| " << worst_lib << ", Ptolemy length " << worst_len << "\n";
  RF_CHECK(strips > 20);
  RF_CHECK_MSG(worst_ab < 1e-12, name + ": the crossing point seen from both T0 faces agrees (continuity)");
  RF_CHECK_MSG(worst_lib < tol_disk, name + ": the library's crossing point is the Klein-disk chord intersection");
  RF_CHECK_MSG(worst_len < 1e-12, name + ": the spinor layout reproduces the Ptolemy length");
}

/// the triangulation of an n x n grid `pts`/`tris`, or (closed) its double: the first F faces the
/// disk, the next F its mirror (orientation reversed), boundary vertices shared
static Itr grid_triangulation(const std::vector<P2>& pts, const std::vector<std::array<std::size_t, 3> >& tris, int n, bool closed)
{
  std::vector<std::array<std::size_t, 3> > T = tris;
  std::vector<P2> P = pts;
  if(closed) {
    std::vector<std::size_t> mirror(pts.size());
    for(std::size_t v = 0; v < pts.size(); ++v) {
      const int x = int(v) % n, y = int(v) / n;
      const bool on_boundary = x == 0 || y == 0 || x == n - 1 || y == n - 1;
      mirror[v] = on_boundary ? v : P.size();
      if(!on_boundary) P.push_back(pts[v]);
    }
    for(const auto& f : tris) T.push_back({ mirror[f[0]], mirror[f[2]], mirror[f[1]] });
  }
  std::vector<double> lens;
  for(const auto& f : T) for(int k = 0; k < 3; ++k) lens.push_back(dist(P[f[k]], P[f[(k + 1) % 3]]));
  Itr t0;
  RF_CHECK(t0.build(P.size(), T, lens) == Status::OK);
  return t0;
}

/// with `self_folded`, the random flips go through self-folded triangles (a vertex of degree 1
/// inside a loop), and so may the Delaunay flips
static void test_ptolemy_general(bool self_folded = false)
{
  std::mt19937 rng(self_folded ? 29 : 17);
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  grid(10, rng, 0.4, pts, tris);
  for(int closed = 0; closed < 2; ++closed) {
    const Itr t0 = grid_triangulation(pts, tris, 10, closed != 0);
    const std::string name = std::string(closed ? "closed double" : "grid") + (self_folded ? " with self-folded flips" : "");
    RF_CHECK(t0.euler_characteristic() == (closed ? 2 : 1));
    Itr t = t0;
    t.set_self_folded_triangles(self_folded);
    std::vector<double> lam = t0.lengths();
    std::vector<Index> seq;
    std::size_t seen = 0;
    random_flips(t, lam, seq, 3000, rng, RF::Flip_rule::PTOLEMY, &seen);
    RF_CHECK_MSG(self_folded ? seen > 0 : seen == 0, name + ": " + std::to_string(seen) + " self-folded face-steps");
    delaunay_flips(t, lam, seq);
    RF_CHECK(RF::is_delaunay(t, lam));
    std::uniform_real_distribution<double> uu(-0.7, 0.7);
    std::vector<double> u(t.number_of_vertices());
    for(double& x : u) x = uu(rng);
    std::vector<double> fl(lam.size());
    for(Index e = 0; e < Index(lam.size()); ++e) {
      const Index h = t.edge_halfedge(e);
      fl[e] = lam[e] * std::exp(0.5 * (u[t.origin(h)] + u[t.target(h)]));
    }
    // flips to Delaunay for the scaled metric (as the flow does), so that T's final faces are triangles
    delaunay_flips(t, fl, seq);
    RF::Common_subdivision cs;
    std::string msg;
    RF_CHECK_MSG(RF::compute_common_subdivision(t0, seq, fl, cs, &msg) == Status::OK, msg);
    std::cout << name << ": " << seq.size() << " flips (" << seen << " self-folded face-steps, " << cs.t.number_of_self_folded_faces()
              << " at the end), " << cs.vertices.size() << " vertices, " << cs.polygons.size() << " polygons\n";
    RF_CHECK(cs.max_scale_factor_spread < 1e-12);
    check_invariants(name, t0, cs, fl, true);
    check_strips(name, t0, cs, 60, 1e-12);
    // final metric = Ptolemy lengths: the T charts are the u = 0 realisation
    RF::Common_subdivision cs0;
    RF_CHECK(RF::compute_common_subdivision(t0, seq, cs.ptolemy_lengths, cs0) == Status::OK);
    RF_CHECK(cs0.max_scale_factor_spread == 0);
    // the T0-side data do not depend on the final metric
    double dt = 0;
    for(std::size_t v = 0; v < cs.vertices.size(); ++v)
      for(int k = 0; k < 3; ++k) dt = (std::max)(dt, std::fabs(cs.vertices[v].t0_barycentric[k] - cs0.vertices[v].t0_barycentric[k]));
    RF_CHECK(dt == 0);
  }
}

// =============================================================================================

static void test_status()
{
  std::mt19937 rng(1);
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  grid(4, rng, 0.2, pts, tris);
  const Itr t0 = build(pts.size(), tris, pts);
  RF::Common_subdivision cs;
  std::string msg;
  RF_CHECK(RF::compute_common_subdivision(t0, {}, std::vector<double>(3), cs, &msg) == Status::INVALID_PARAMETER && !msg.empty());
  Index b = 0;
  while(!t0.is_boundary_edge(b)) ++b;
  RF_CHECK(RF::compute_common_subdivision(t0, { b }, t0.lengths(), cs, &msg) == Status::INVALID_PARAMETER);
  std::vector<double> bad = t0.lengths();
  bad[0] = -1;
  RF_CHECK(RF::compute_common_subdivision(t0, {}, bad, cs) == Status::INVALID_PARAMETER);
  // no flips: the subdivision is T0 itself
  RF_CHECK(RF::compute_common_subdivision(t0, {}, t0.lengths(), cs) == Status::OK);
  RF_CHECK(cs.polygons.size() == t0.number_of_faces() && cs.vertices.size() == t0.number_of_vertices());
  bool same = true;
  for(const auto& p : cs.polygons) same = same && p.t0_face == p.t_face && p.vertices.size() == 3;
  RF_CHECK(same);
  // an internal consistency failure is CONSISTENCY_CHECK_FAILED, not a user error: the suffix
  // given polygons without their projective maps (which compute_common_subdivision() never does)
  std::vector<RF::internal::Mat3> no_maps;
  std::vector<double> l = t0.lengths();
  Index e = 0;
  while(t0.is_boundary_edge(e)) ++e;
  RF_CHECK(RF::internal::euclidean_suffix(t0, cs, no_maps, l, &e, 1, &msg) == Status::CONSISTENCY_CHECK_FAILED &&
           msg.find("projective maps") != std::string::npos && msg.find("(Euclidean suffix)") != std::string::npos);
}

/// a corpus disk (`disk/<name>`) as an intrinsic triangulation; inside a present corpus a mesh
/// that cannot be read or does not pass the input checks is a failure
static bool load_corpus_disk(const std::string& name, Itr& t0)
{
  const std::string path = ricci_flow_test::corpus_path("disk/" + name);
  RF::Polygon_soup soup;
  std::string detail;
  const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
  RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + std::string(RF::status_name(rs)) + ", " + detail);
  if(rs != Status::OK) return false;
  const RF::Input_report rep = RF::make_intrinsic_triangulation(soup, t0);
  RF_CHECK_MSG(bool(rep), path + ": " + rep.message);
  return bool(rep);
}

static void test_corpus()
{
  for(const std::string name : { "cgal_mannequin-devil.off", "igl_camelhead.off" }) {
    Itr t0;
    if(!load_corpus_disk(name, t0)) continue;
    Itr t = t0;
    std::vector<double> lam = t0.lengths();
    std::vector<Index> seq;
    delaunay_flips(t, lam, seq);
    RF_CHECK(RF::is_delaunay(t, lam));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uu(-0.5, 0.5);
    std::vector<double> u(t.number_of_vertices());
    for(double& x : u) x = uu(rng);
    std::vector<double> fl(lam.size());
    for(Index e = 0; e < Index(lam.size()); ++e) {
      const Index h = t.edge_halfedge(e);
      fl[e] = lam[e] * std::exp(0.5 * (u[t.origin(h)] + u[t.target(h)]));
    }
    delaunay_flips(t, fl, seq);
    RF::Common_subdivision cs;
    std::string msg;
    const auto c0 = std::chrono::steady_clock::now();
    const Status s = RF::compute_common_subdivision(t0, seq, fl, cs, &msg);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    RF_CHECK_MSG(s == Status::OK, msg);
    int max_n = 0;
    for(int n : cs.normal_coordinates) max_n = (std::max)(max_n, n);
    const Invariant_report r = check_invariants(name, t0, cs, fl, false);
    check_strips(name, t0, cs, 40, 1e-10); // the test's own disk layout loses digits on long strips
    std::cout << name << ": " << t0.number_of_faces() << " faces, " << seq.size() << " flips, max normal coordinate " << max_n
              << ", " << r.vertices << " vertices, " << r.polygons << " polygons, " << secs << " s; non-convex corners "
              << r.nonconvex0 << " (T0 charts) / " << r.nonconvex1 << " (T charts, " << r.invalid_faces << " T faces not triangles skipped); strip length error "
              << cs.max_strip_length_error << "\n";
    // rounding may flatten a sliver's corner, never more than a handful in a million
    RF_CHECK(r.nonconvex0 + r.nonconvex1 <= r.polygons / 100000 + 5);
  }
}


// =============================================================================================
// (e) Euclidean prefix

/// Delaunay flips with `rule`, recording them
static void delaunay_flips_rule(Itr& t, std::vector<double>& l, std::vector<Index>& seq, RF::Flip_rule rule)
{
  for(int pass = 0; pass < 20; ++pass) {
    std::size_t flips = 0;
    for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
      if(RF::is_delaunay_edge(t, l, e)) continue;
      if(RF::flip_edge(t, l, e, rule)) { seq.push_back(e); ++flips; }
    }
    if(RF::is_delaunay(t, l) || flips == 0) return;
  }
}

/// the second point of a line through x with direction d on the circle (centre o, radius r), both ways
static void line_circle(const P2& x, const P2& d, const P2& o, double r, P2& p, P2& q)
{
  const double dx = x[0] - o[0], dy = x[1] - o[1], a = d[0] * d[0] + d[1] * d[1], b = dx * d[0] + dy * d[1], c = dx * dx + dy * dy - r * r;
  const double disc = std::sqrt((std::max)(0.0, b * b - a * c));
  const double s1 = (-b - disc) / a, s2 = (-b + disc) / a;
  p = { x[0] + s1 * d[0], x[1] + s1 * d[1] };
  q = { x[0] + s2 * d[0], x[1] + s2 * d[1] };
}
static P2 circumcentre(const P2& a, const P2& b, const P2& c, double& R)
{
  const double d = 2 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]));
  const double na = a[0] * a[0] + a[1] * a[1], nb = b[0] * b[0] + b[1] * b[1], nc = c[0] * c[0] + c[1] * c[1];
  const P2 o = { (na * (b[1] - c[1]) + nb * (c[1] - a[1]) + nc * (a[1] - b[1])) / d, (na * (c[0] - b[0]) + nb * (a[0] - c[0]) + nc * (b[0] - a[0])) / d };
  R = dist(o, a);
  return o;
}
static P2 line_intersection(const P2& a, const P2& b, const P2& c, const P2& d)
{
  const double o1 = orient(c, d, a), o2 = orient(c, d, b), u = o1 / (o1 - o2);
  return { a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]) };
}

/// the library's UVs (corner_uv = Moebius images of T's corners) and 3D points of the vertices
static void uv_and_points(const Itr& t0, const RF::Common_subdivision& cs, const std::vector<P2>& pts, Cx (*mob)(Cx),
                          std::vector<std::array<double, 2> >& uv, std::vector<std::array<double, 3> >& xyz,
                          std::vector<std::vector<std::array<double, 2> > >& puv)
{
  std::vector<std::array<double, 2> > corner_uv(3 * cs.t.number_of_faces());
  for(Index h = 0; h < Index(corner_uv.size()); ++h) corner_uv[h] = p2(mob(cx(pts[cs.t.input_vertex(cs.t.origin(h))])));
  std::vector<std::array<double, 3> > p3(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) p3[i] = { pts[i][0], pts[i][1], 0.0 };
  uv = RF::subdivision_vertex_uv(cs, corner_uv);
  xyz = RF::subdivision_vertex_points(t0, cs, p3);
  puv = RF::subdivision_polygon_uv(cs, corner_uv);
}

static std::size_t count_kinds(const RF::Common_subdivision& cs, std::size_t kinds[4])
{
  for(int k = 0; k < 4; ++k) kinds[k] = 0;
  for(const auto& x : cs.vertices) {
    if(x.t0_vertex != Itr::null()) ++kinds[0];
    else if(x.t0_edge != Itr::null() && x.t_edge != Itr::null()) ++kinds[1];
    else if(x.t0_edge != Itr::null()) ++kinds[2];
    else ++kinds[3];
  }
  return cs.vertices.size();
}

static void test_prefix_cyclic()
{
  // points on the unit circle: Euclidean = Ptolemy flips and one Klein disk for every face, so the
  // map T0 -> T is the hyperbolic isometry of the disk whose boundary map is the Moebius
  // transformation: a vertex on two chords (T0 edge, T or T0' edge) maps to the intersection of
  // the image chords
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ang(0, 2 * PI);
  const int n = 50;
  std::vector<double> th(n);
  for(double& a : th) a = ang(rng);
  std::sort(th.begin(), th.end());
  std::vector<P2> pts;
  for(double a : th) pts.push_back({ std::cos(a), std::sin(a) });
  std::vector<std::array<std::size_t, 3> > fan;
  for(int i = 1; i + 1 < n; ++i) fan.push_back({ 0, std::size_t(i), std::size_t(i + 1) });
  const Itr t0 = build(pts.size(), fan, pts);
  Itr t = t0;
  std::vector<double> lam = t0.lengths();
  std::vector<Index> seq;
  random_flips(t, lam, seq, 600, rng, RF::Flip_rule::EUCLIDEAN);
  const std::size_t prefix = seq.size();
  // Ptolemy flips that do not make an edge of T0 again: on a circle it would be the same chord as
  // the T0 edge (a degenerate overlay, T0 and T sharing an edge that T0' does not have)
  {
    std::set<std::pair<Index, Index> > e0;
    for(Index e = 0; e < Index(t0.number_of_edges()); ++e) {
      const Index h = t0.edge_halfedge(e);
      e0.insert(std::minmax(t0.origin(h), t0.target(h)));
    }
    std::uniform_int_distribution<Index> pick(0, Index(t.number_of_edges() - 1));
    for(int it = 0; it < 600; ++it) {
      const Index e = pick(rng);
      if(t.is_boundary_edge(e)) continue;
      const Index h = t.edge_halfedge(e);
      if(e0.count(std::minmax(t.apex(h), t.apex(t.twin(h))))) continue;
      if(RF::flip_edge(t, lam, e, RF::Flip_rule::PTOLEMY)) seq.push_back(e);
    }
  }
  std::vector<double> fl(t.number_of_edges());
  std::vector<P2> mp(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) mp[i] = p2(mobius(cx(pts[i])));
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    fl[e] = dist(mp[t.input_vertex(t.origin(h))], mp[t.input_vertex(t.target(h))]);
  }
  RF::Common_subdivision cs;
  std::string msg;
  const Status subdivision_status = RF::compute_common_subdivision(t0, seq, fl, cs, &msg, prefix);
  RF_CHECK_MSG(subdivision_status == Status::OK, msg);
  if(subdivision_status != Status::OK) return; // (nothing to measure)
  std::size_t kinds[4];
  count_kinds(cs, kinds);
  std::cout << "prefix cyclic: " << prefix << " euclidean + " << seq.size() - prefix << " ptolemy flips, " << cs.vertices.size() << " vertices ("
            << kinds[1] << " T0 x T, " << kinds[2] << " T0 x T0', " << kinds[3] << " T0' x T), " << cs.polygons.size() << " polygons; map error "
            << cs.max_projective_map_error << ", isometry error " << cs.max_correspondence_error << "\n";
  RF_CHECK(kinds[1] > 50 && kinds[2] > 50 && kinds[3] > 50); // every kind of vertex occurs
  std::vector<std::array<double, 2> > uv;
  std::vector<std::array<double, 3> > xyz;
  std::vector<std::vector<std::array<double, 2> > > puv;
  uv_and_points(t0, cs, pts, mobius, uv, xyz, puv);
  const Itr& tp = cs.intermediate;
  auto ends = [&](const Itr& tr, Index e, P2& a, P2& b) {
    const Index h = tr.edge_halfedge(e);
    a = pts[tr.input_vertex(tr.origin(h))]; b = pts[tr.input_vertex(tr.target(h))];
  };
  double e_xyz = 0, e_uv = 0, e_puv = 0;
  for(Index v = 0; v < Index(cs.vertices.size()); ++v) {
    const RF::Common_subdivision::Vertex& x = cs.vertices[v];
    P2 X0, X1;
    if(x.t0_vertex != Itr::null()) { X0 = pts[t0.input_vertex(x.t0_vertex)]; X1 = mp[t0.input_vertex(x.t0_vertex)]; }
    else {
      P2 a, b, c, d;
      if(x.t0_edge != Itr::null()) ends(t0, x.t0_edge, a, b); else ends(tp, x.intermediate_edge, a, b);
      if(x.t_edge != Itr::null()) ends(cs.t, x.t_edge, c, d); else ends(tp, x.intermediate_edge, c, d);
      X0 = line_intersection(a, b, c, d);
      X1 = line_intersection(p2(mobius(cx(a))), p2(mobius(cx(b))), p2(mobius(cx(c))), p2(mobius(cx(d))));
    }
    e_xyz = (std::max)(e_xyz, std::hypot(dist({ xyz[v][0], xyz[v][1] }, X0), xyz[v][2]));
    e_uv = (std::max)(e_uv, dist(uv[v], X1));
  }
  for(std::size_t p = 0; p < cs.polygons.size(); ++p)
    for(std::size_t c = 0; c < puv[p].size(); ++c) e_puv = (std::max)(e_puv, dist(puv[p][c], uv[cs.polygons[p].vertices[c]]));
  std::cout << "prefix cyclic: max error xyz " << e_xyz << ", uv " << e_uv << ", polygon uv " << e_puv << "\n";
  RF_CHECK_MSG(e_xyz < 1e-12, "prefix cyclic: 3D points are the chord intersections");
  RF_CHECK_MSG(e_uv < 1e-11 && e_puv < 1e-11, "prefix cyclic: UVs are the chord intersections of the Moebius image");
  RF_CHECK(cs.max_projective_map_error < 1e-11 && cs.max_correspondence_error < 1e-10); // sliver strips of random flips
  check_invariants("prefix cyclic", t0, cs, fl, true, false);
  // the same flips, all read as Ptolemy flips (they are, up to rounding): the same T0 x T crossings
  RF::Common_subdivision c0;
  RF_CHECK(RF::compute_common_subdivision(t0, seq, fl, c0) == Status::OK);
  std::size_t matched = 0;
  std::map<std::pair<Index, Index>, std::vector<Index> > by_pair;
  for(Index v = 0; v < Index(c0.vertices.size()); ++v) if(c0.vertices[v].t0_edge != Itr::null()) by_pair[{ c0.vertices[v].t0_edge, c0.vertices[v].t_edge }].push_back(v);
  double worst = 0;
  std::vector<std::array<double, 2> > uv0;
  std::vector<std::array<double, 3> > xyz0;
  std::vector<std::vector<std::array<double, 2> > > puv0;
  uv_and_points(t0, c0, pts, mobius, uv0, xyz0, puv0);
  for(Index v = 0; v < Index(cs.vertices.size()); ++v) {
    const auto& x = cs.vertices[v];
    if(x.t0_edge == Itr::null() || x.t_edge == Itr::null()) continue;
    double best = 1e300;
    for(Index w : by_pair[{ x.t0_edge, x.t_edge }]) best = (std::min)(best, dist(uv[v], uv0[w]) + std::hypot(xyz[v][0] - xyz0[w][0], xyz[v][1] - xyz0[w][1]));
    worst = (std::max)(worst, best);
    ++matched;
  }
  RF_CHECK_MSG(matched == std::size_t(c0.vertices.size() - c0.t0_vertex_map.size()) && worst < 1e-11,
               "prefix cyclic: the T0 x T crossings are those without the prefix (" + std::to_string(matched) + ", " + std::to_string(worst) + ")");
}

static void test_prefix_planar_moebius()
{
  // a planar grid that is not Delaunay, Euclidean flips to Delaunay (T0' is the planar Delaunay
  // triangulation of the same points), final metric on T = T0' the Moebius image (a vertex
  // scaling of T0''s lengths by |M'|): the map of a face of T0' is the hyperbolic isometry of its
  // circumdisk that is M on the circle, so a point of the face maps to the intersection of the
  // images of two chords of that circle through it (checked with the circles of both faces of the edge)
  std::mt19937 rng(29);
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  grid(9, rng, 0.3, pts, tris);
  const Itr t0 = build(pts.size(), tris, pts);
  RF_CHECK(!RF::is_delaunay(t0, t0.lengths()));
  Itr t = t0;
  std::vector<double> lam = t0.lengths();
  std::vector<Index> seq;
  delaunay_flips_rule(t, lam, seq, RF::Flip_rule::EUCLIDEAN);
  RF_CHECK(RF::is_delaunay(t, lam) && seq.size() > 20);
  std::vector<P2> mp(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) mp[i] = p2(mobius(cx(pts[i])));
  std::vector<double> fl(t.number_of_edges());
  double planar = 0;
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    fl[e] = dist(mp[t.input_vertex(t.origin(h))], mp[t.input_vertex(t.target(h))]);
    planar = (std::max)(planar, std::fabs(lam[e] / dist(pts[t.input_vertex(t.origin(h))], pts[t.input_vertex(t.target(h))]) - 1));
  }
  RF_CHECK(planar < 1e-12); // Euclidean flips of a planar mesh give its straight edges
  RF::Common_subdivision cs;
  std::string msg;
  RF_CHECK_MSG(RF::compute_common_subdivision(t0, seq, fl, cs, &msg, seq.size()) == Status::OK, msg);
  std::size_t kinds[4];
  count_kinds(cs, kinds);
  RF_CHECK(kinds[1] > 20 && kinds[2] == 0 && kinds[3] == 0); // T = T0': every crossing is on a T edge
  std::vector<std::array<double, 2> > uv;
  std::vector<std::array<double, 3> > xyz;
  std::vector<std::vector<std::array<double, 2> > > puv;
  uv_and_points(t0, cs, pts, mobius, uv, xyz, puv);
  const Itr& T = cs.t;
  double e_xyz = 0, e_uv = 0, e_puv = 0;
  for(Index v = 0; v < Index(cs.vertices.size()); ++v) {
    const RF::Common_subdivision::Vertex& x = cs.vertices[v];
    if(x.t0_vertex != Itr::null()) { e_uv = (std::max)(e_uv, dist(uv[v], mp[t0.input_vertex(x.t0_vertex)])); continue; }
    const Index g = t0.edge_halfedge(x.t0_edge), h = T.edge_halfedge(x.t_edge);
    const P2 &a = pts[t0.input_vertex(t0.origin(g))], &b = pts[t0.input_vertex(t0.target(g))];
    const P2 &k = pts[T.input_vertex(T.origin(h))], &l = pts[T.input_vertex(T.target(h))];
    const P2 X = line_intersection(a, b, k, l);
    e_xyz = (std::max)(e_xyz, std::hypot(dist({ xyz[v][0], xyz[v][1] }, X), xyz[v][2]));
    for(Index hh : { h, T.twin(h) }) {
      if(hh == Itr::null()) continue;
      double R;
      const Index f = Itr::face(hh);
      const P2 o = circumcentre(pts[T.input_vertex(T.origin(3 * f))], pts[T.input_vertex(T.origin(3 * f + 1))], pts[T.input_vertex(T.origin(3 * f + 2))], R);
      P2 p, q;
      line_circle(X, { b[0] - a[0], b[1] - a[1] }, o, R, p, q);
      const P2 Y = line_intersection(p2(mobius(cx(p))), p2(mobius(cx(q))), p2(mobius(cx(k))), p2(mobius(cx(l))));
      e_uv = (std::max)(e_uv, dist(uv[v], Y));
    }
  }
  for(std::size_t p = 0; p < cs.polygons.size(); ++p)
    for(std::size_t c = 0; c < puv[p].size(); ++c) e_puv = (std::max)(e_puv, dist(puv[p][c], uv[cs.polygons[p].vertices[c]]));
  std::cout << "prefix planar Moebius: " << seq.size() << " euclidean flips, " << cs.vertices.size() << " vertices, " << cs.polygons.size()
            << " polygons; max error xyz " << e_xyz << ", uv " << e_uv << ", polygon uv " << e_puv << "\n";
  RF_CHECK_MSG(e_xyz < 1e-12, "prefix planar: 3D points are the segment intersections");
  RF_CHECK_MSG(e_uv < 1e-12 && e_puv < 1e-12, "prefix planar: UVs are the Moebius images of chords of the circumcircles");
  check_invariants("prefix planar Moebius", t0, cs, fl, true, false);
  // the direct Moebius image of a crossing is NOT its image (the map is not M inside a face): a sanity check of the oracle
  double off = 0;
  for(Index v = 0; v < Index(cs.vertices.size()); ++v)
    if(cs.vertices[v].t0_vertex == Itr::null()) off = (std::max)(off, dist(uv[v], p2(mobius(Cx(xyz[v][0], xyz[v][1])))));
  RF_CHECK(off > 1e-4);
}

static void test_suffix_planar_moebius()
{
  // T0 a jittered planar grid that is not Delaunay; the final metric on T_D = T0 is its Moebius
  // image (a vertex scaling by |M'|, no Ptolemy flip), then Euclidean flips of that metric (the
  // suffix) to the Delaunay triangulation of the image points, one more flip made of three flips
  // of one edge (an undo) and two flips of another (a relabelling). The map of a face of T0 is the
  // hyperbolic isometry of its circumdisk that is M on the circle, then the identity of the image
  // plane: a point of a face of T0 maps to the intersection of the images of two chords of its
  // circumcircle through it, wherever the suffix's straight edges cut the polygons
  std::mt19937 rng(31);
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  grid(9, rng, 0.3, pts, tris);
  const Itr t0 = build(pts.size(), tris, pts);
  std::vector<P2> mp(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) mp[i] = p2(mobius(cx(pts[i])));
  std::vector<double> fl(t0.number_of_edges());
  for(Index e = 0; e < Index(t0.number_of_edges()); ++e) {
    const Index h = t0.edge_halfedge(e);
    fl[e] = dist(mp[t0.origin(h)], mp[t0.target(h)]);
  }
  Itr t = t0;
  std::vector<double> l = fl;
  std::vector<Index> seq;
  delaunay_flips_rule(t, l, seq, RF::Flip_rule::EUCLIDEAN);
  RF_CHECK(RF::is_delaunay(t, l) && seq.size() > 10);
  // a flip made of three flips (an edge whose quad is convex, not the last one), a relabelling
  auto convex_quad = [&](Index e) {
    if(t.is_boundary_edge(e)) return false;
    const Index h = t.edge_halfedge(e), w = t.twin(h);
    const P2 &i = mp[t.origin(h)], &j = mp[t.target(h)], &k = mp[t.apex(h)], &m = mp[t.apex(w)];
    return orient(k, m, i) * orient(k, m, j) < 0 && orient(i, j, k) * orient(i, j, m) < 0;
  };
  Index x = Itr::null(), y = Itr::null();
  for(Index e = 0; e < Index(t.number_of_edges()) && (x == Itr::null() || y == Itr::null()); ++e) {
    if(!convex_quad(e) || e == seq.back()) continue;
    if(x == Itr::null()) x = e; else if(t.edge_halfedge(e) != Itr::null() && !t.is_boundary_edge(e)) y = e;
  }
  RF_CHECK(x != Itr::null() && y != Itr::null());
  if(x == Itr::null() || y == Itr::null()) return;
  for(int r = 0; r < 3; ++r) { RF_CHECK(t.flip_edge(x)); seq.push_back(x); }
  for(int r = 0; r < 2; ++r) { RF_CHECK(t.flip_edge(y)); seq.push_back(y); }
  RF::Common_subdivision cs;
  std::string msg;
  const Status st = RF::compute_common_subdivision(t0, seq, fl, cs, &msg, 0, seq.size());
  RF_CHECK_MSG(st == Status::OK, "suffix planar Moebius: " + msg);
  if(st != Status::OK) return;
  const Itr& T = cs.t;
  // T is the flipped triangulation, with the straight lengths of the image points
  bool same = T.number_of_faces() == t.number_of_faces() && cs.lengths.size() == T.number_of_edges();
  double e_len = 0;
  for(Index h = 0; same && h < Index(T.number_of_halfedges()); ++h) same = T.origin(h) == t.origin(h);
  for(Index e = 0; same && e < Index(T.number_of_edges()); ++e) {
    const Index h = T.edge_halfedge(e);
    e_len = (std::max)(e_len, std::fabs(cs.lengths[e] / dist(mp[T.origin(h)], mp[T.target(h)]) - 1));
  }
  RF_CHECK_MSG(same && e_len < 1e-12 && cs.euclidean_suffix == seq.size(), "suffix planar Moebius: T and its straight lengths, " + std::to_string(e_len));
  // the kinds of vertices: T0 x T crossings, T0 edges bent on removed T_D edges, T edges crossing removed T_D edges
  std::size_t both = 0, bends = 0, t_bends = 0;
  for(const auto& v : cs.vertices) {
    if(v.t0_vertex != Itr::null()) continue;
    if(v.t0_edge != Itr::null() && v.t_edge != Itr::null()) ++both;
    else if(v.t0_edge != Itr::null()) ++bends;
    else if(v.t_edge != Itr::null()) ++t_bends;
  }
  // the oracle, vertex by vertex, and the public UV helper
  std::vector<std::array<double, 2> > corner_uv(3 * T.number_of_faces());
  for(Index h = 0; h < Index(corner_uv.size()); ++h) corner_uv[h] = mp[T.origin(h)];
  const std::vector<std::array<double, 2> > uv = RF::subdivision_vertex_uv(cs, corner_uv);
  double e_uv = 0, e_t = 0, off = 0;
  for(Index v = 0; v < Index(cs.vertices.size()); ++v) {
    const RF::Common_subdivision::Vertex& z = cs.vertices[v];
    const Index g = z.t0_face, f = z.t_face;
    const P2 X = at({ { pts[t0.origin(3 * g)], pts[t0.origin(3 * g + 1)], pts[t0.origin(3 * g + 2)] } }, z.t0_barycentric);
    const P2 Yt = at({ { mp[T.origin(3 * f)], mp[T.origin(3 * f + 1)], mp[T.origin(3 * f + 2)] } }, z.t_barycentric);
    double R;
    const P2 o = circumcentre(pts[t0.origin(3 * g)], pts[t0.origin(3 * g + 1)], pts[t0.origin(3 * g + 2)], R);
    P2 p1, q1, p2_, q2;
    line_circle(X, { 1.0, 0.3 }, o, R, p1, q1);
    line_circle(X, { -0.2, 1.0 }, o, R, p2_, q2);
    const P2 Y = line_intersection(p2(mobius(cx(p1))), p2(mobius(cx(q1))), p2(mobius(cx(p2_))), p2(mobius(cx(q2))));
    e_t = (std::max)(e_t, dist(Yt, Y));
    e_uv = (std::max)(e_uv, dist(uv[v], Y));
    if(z.t0_vertex == Itr::null()) off = (std::max)(off, dist(Y, p2(mobius(cx(X)))));
  }
  std::cout << "suffix planar Moebius: " << seq.size() << " Euclidean flips of the final metric, " << cs.vertices.size() << " vertices ("
            << both << " T0 x T, " << bends << " T0 x T_D, " << t_bends << " T x T_D), " << cs.polygons.size() << " polygons; max error "
            << e_t << " (T coordinates), " << e_uv << " (uv), map deviation across sides " << cs.max_suffix_map_error << "\n";
  // (T_D = T0: the T0 edges are T_D's, so no T0 edge bends and every crossing of a T edge is one with a T0 edge;
  // the bends are exercised by the Riemann map on the double, test_symmetric_double)
  RF_CHECK_MSG(both > 20 && bends == 0 && t_bends == 0, "suffix planar Moebius: the suffix's crossings");
  // the manual's figure (RFSubdivision, Euclidean suffix): 1e-15, twice the measured 4.7e-16 rounded up
  RF_CHECK_MSG(e_t <= 1e-15 && e_uv <= 1e-15, "suffix planar Moebius: every vertex at the image of its input point, error " +
               std::to_string(e_t) + " (T coordinates), " + std::to_string(e_uv) + " (uv)");
  RF_CHECK_MSG(cs.max_suffix_map_error < 1e-12, "suffix planar Moebius: both sides of a cut give the same input point");
  RF_CHECK(off > 1e-4); // (the oracle is not the Moebius map itself)
  check_invariants("suffix planar Moebius", t0, cs, cs.lengths, true, false);
  // refusals: a suffix longer than the sequence, a non-convex quad, a boundary edge
  RF::Common_subdivision bad;
  RF_CHECK(RF::compute_common_subdivision(t0, seq, fl, bad, &msg, 1, seq.size()) == Status::INVALID_PARAMETER && bad.polygons.empty());
  Index nonconvex = Itr::null(), boundary = Itr::null();
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    if(t.is_boundary_edge(e)) { if(boundary == Itr::null()) boundary = e; }
    else if(!convex_quad(e) && nonconvex == Itr::null()) nonconvex = e;
  }
  for(Index e : { nonconvex, boundary }) {
    if(e == Itr::null()) continue;
    std::vector<Index> s2 = seq;
    s2.push_back(e);
    const Status sb = RF::compute_common_subdivision(t0, s2, fl, bad, &msg, 0, s2.size());
    RF_CHECK_MSG(sb == Status::INVALID_PARAMETER && bad.polygons.empty() && !msg.empty(), "suffix: refused flip of edge " + std::to_string(e) + ": " + msg);
  }
}

static void test_prefix_general()
{
  std::mt19937 rng(31);
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  grid(10, rng, 0.3, pts, tris);
  for(int closed = 0; closed < 2; ++closed) {
    const Itr t0 = grid_triangulation(pts, tris, 10, closed != 0);
    const std::string name = closed ? "prefix closed double" : "prefix grid";
    Itr t = t0;
    std::vector<double> lam = t0.lengths();
    std::vector<Index> seq;
    delaunay_flips_rule(t, lam, seq, RF::Flip_rule::EUCLIDEAN);
    const std::size_t prefix = seq.size();
    random_flips(t, lam, seq, 1500, rng, RF::Flip_rule::PTOLEMY);
    std::uniform_real_distribution<double> uu(-0.7, 0.7);
    std::vector<double> u(t.number_of_vertices());
    for(double& x : u) x = uu(rng);
    std::vector<double> fl(lam.size());
    for(Index e = 0; e < Index(lam.size()); ++e) {
      const Index h = t.edge_halfedge(e);
      fl[e] = lam[e] * std::exp(0.5 * (u[t.origin(h)] + u[t.target(h)]));
    }
    delaunay_flips(t, fl, seq);
    RF::Common_subdivision cs;
    std::string msg;
    const Status subdivision_status = RF::compute_common_subdivision(t0, seq, fl, cs, &msg, prefix);
    RF_CHECK_MSG(subdivision_status == Status::OK, msg);
    if(subdivision_status != Status::OK) continue; // (nothing to measure)
    std::size_t kinds[4];
    count_kinds(cs, kinds);
    std::cout << name << ": " << prefix << " euclidean + " << seq.size() - prefix << " ptolemy flips, " << cs.vertices.size() << " vertices ("
              << kinds[1] << " T0 x T, " << kinds[2] << " T0 x T0', " << kinds[3] << " T0' x T), " << cs.polygons.size() << " polygons; map error "
              << cs.max_projective_map_error << ", isometry error " << cs.max_correspondence_error << ", strips " << cs.max_strip_length_error << "\n";
    RF_CHECK(kinds[1] > 50 && kinds[2] > 10 && kinds[3] > 10);
    RF_CHECK_MSG(cs.max_projective_map_error < 1e-11, name + ": the projective maps of the pieces reproduce the Ptolemy part's crossings");
    RF_CHECK_MSG(cs.max_correspondence_error < 1e-12, name + ": the isometries of the overlay pieces");
    RF_CHECK(cs.max_scale_factor_spread < 1e-12);
    check_invariants(name, t0, cs, fl, true, false);
  }
  // the status of a prefix longer than the sequence
  {
    const Itr t0 = build(pts.size(), tris, pts);
    RF::Common_subdivision cs;
    std::string msg;
    RF_CHECK(RF::compute_common_subdivision(t0, {}, t0.lengths(), cs, &msg, 1) == Status::INVALID_PARAMETER && !msg.empty());
  }
}

static void test_prefix_flow(const std::string& name);
static void test_prefix_flow()
{
  for(const std::string name : { "igl_camelhead.off", "cgal_mannequin-devil.off" }) test_prefix_flow(name);
}

static void test_prefix_flow(const std::string& name)
{
  Itr t0;
  if(!load_corpus_disk(name, t0)) return;
  RF::Flow_settings settings;
  settings.edge_flips = true;
  settings.record_flips = true;
  std::vector<double> u;
  RF::Flow_geometry geometry;
  const auto c0 = std::chrono::steady_clock::now();
  const RF::Flow_result r = RF::compute_ricci_flow(t0, RF::make_free_boundary_target(t0), u, settings, RF::Flow_callbacks(), nullptr, &geometry);
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  if(r.status != Status::OK) return;
  RF::Common_subdivision cs;
  std::string msg;
  const auto c1 = std::chrono::steady_clock::now();
  const Status s = RF::compute_common_subdivision(t0, geometry.flip_sequence, geometry.lengths, cs, &msg, geometry.euclidean_flips);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c1).count();
  RF_CHECK_MSG(s == Status::OK, msg);
  if(s != Status::OK) return;
  std::size_t kinds[4];
  count_kinds(cs, kinds);
  std::vector<std::array<double, 2> > corner_uv;
  const auto lr = RF::layout_planar(geometry.triangulation, geometry.lengths, corner_uv);
  RF_CHECK_MSG(lr.status == Status::OK, lr.message);
  const auto puv = RF::subdivision_polygon_uv(cs, corner_uv);
  std::size_t negative = 0, nonconvex = 0;
  double worst = 0;
  for(std::size_t p = 0; p < puv.size(); ++p) {
    const std::size_t n = puv[p].size();
    double a = 0;
    for(std::size_t c = 0; c < n; ++c) {
      a += 0.5 * (puv[p][c][0] * puv[p][(c + 1) % n][1] - puv[p][(c + 1) % n][0] * puv[p][c][1]);
      if(!(orient(puv[p][c], puv[p][(c + 1) % n], puv[p][(c + 2) % n]) > 0)) ++nonconvex;
    }
    if(!(a > 0)) { ++negative; worst = (std::min)(worst, a); }
  }
  const Invariant_report ir = check_invariants(name + " flow", t0, cs, geometry.lengths, false, false);
  std::cout << name << " flow: " << std::chrono::duration<double>(c1 - c0).count() << " s, " << geometry.euclidean_flips << " euclidean + "
            << geometry.flip_sequence.size() - geometry.euclidean_flips << " ptolemy flips; subdivision " << secs << " s, " << cs.vertices.size()
            << " vertices (" << kinds[1] << " T0 x T, " << kinds[2] << " T0 x T0', " << kinds[3] << " T0' x T), " << cs.polygons.size()
            << " polygons; map error " << cs.max_projective_map_error << ", isometry error " << cs.max_correspondence_error << ", scale spread "
            << cs.max_scale_factor_spread << "; UV: " << negative << " polygons not positive (worst area " << worst << "), " << nonconvex
            << " non-convex corners; non-convex corners of the charts " << ir.nonconvex0 << " / " << ir.nonconvex1 << "\n";
  RF_CHECK(geometry.euclidean_flips > 0 && geometry.flip_sequence.size() > geometry.euclidean_flips);
  RF_CHECK_MSG(negative == 0, name + " flow: every polygon is positively oriented in the layout");
  RF_CHECK(nonconvex + ir.nonconvex0 + ir.nonconvex1 <= cs.polygons.size() / 100000 + 5);
  RF_CHECK(cs.max_projective_map_error < 1e-8 && cs.max_correspondence_error < 1e-9); // long sliver strips unfolded
}

// =============================================================================================
// (f) self-folded triangles in the flip sequence

/// random Ptolemy flips that go through self-folded triangles (a vertex of degree 1 inside a
/// loop), then Delaunay flips of a scaled metric: the invariants of (d) and the strips of (c);
/// and a flow with a sharp cone whose final triangulation holds the cone in a self-folded face,
/// its subdivision tiling the input, the final faces and the cut layout
static void test_self_folded()
{
  test_ptolemy_general(true);
  // a flow: nefertiti with a cone of angle 2 pi - 6 (16 degrees) at input vertex 150
  RF::Polygon_soup soup;
  RF_CHECK(RF::IO::read_polygon_soup(RICCI_FLOW_DATA_DIR "/nefertiti.off", soup) == Status::OK);
  Itr t0;
  RF_CHECK(bool(RF::make_intrinsic_triangulation(soup, t0)));
  RF::Flow_settings settings;
  settings.edge_flips = true;
  settings.record_flips = true;
  RF::Flow_target target = RF::make_free_boundary_target(t0);
  target.value[150] = 6.0;
  std::vector<double> u;
  RF::Flow_geometry geometry;
  const RF::Flow_result r = RF::compute_ricci_flow(t0, target, u, settings, RF::Flow_callbacks(), nullptr, &geometry);
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  if(r.status != Status::OK) return;
  RF_CHECK_MSG(geometry.triangulation.number_of_self_folded_faces() == 1, "sharp cone: the final triangulation has a self-folded face");
  RF::Common_subdivision cs;
  std::string msg;
  RF_CHECK_MSG(RF::compute_common_subdivision(t0, geometry.flip_sequence, geometry.lengths, cs, &msg, geometry.euclidean_flips) == Status::OK, msg);
  // (with a Euclidean prefix the crossings of a T edge are not numbered along it: as test_prefix_flow)
  const Invariant_report ir = check_invariants("sharp cone flow", t0, cs, geometry.lengths, true, false);
  // the layout, cut from the cone to the boundary (through its single edge), and the pieces in it
  const std::vector<char> cut = RF::cut_cones_to_boundary(geometry.triangulation, geometry.lengths, { Index(150) });
  std::vector<std::array<double, 2> > corner_uv;
  const auto lr = RF::layout_planar(geometry.triangulation, geometry.lengths, corner_uv, cut);
  RF_CHECK_MSG(lr.status == Status::OK && lr.injective, "sharp cone flow: injective cut layout, " + lr.message);
  const auto puv = RF::subdivision_polygon_uv(cs, corner_uv);
  std::size_t negative = 0;
  double area = 0, area_t = 0;
  for(std::size_t p = 0; p < puv.size(); ++p) {
    const std::size_t n = puv[p].size();
    double a = 0;
    for(std::size_t c = 0; c < n; ++c) a += 0.5 * (puv[p][c][0] * puv[p][(c + 1) % n][1] - puv[p][(c + 1) % n][0] * puv[p][c][1]);
    if(!(a > 0)) ++negative;
    area += a;
  }
  for(Index f = 0; f < Index(geometry.triangulation.number_of_faces()); ++f) {
    const auto& A = corner_uv[3 * f]; const auto& B = corner_uv[3 * f + 1]; const auto& C = corner_uv[3 * f + 2];
    area_t += 0.5 * ((B[0] - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (B[1] - A[1]));
  }
  RF_CHECK_MSG(negative == 0 && std::fabs(area - area_t) <= 1e-12 * area_t,
               "sharp cone flow: the pieces are positive in the layout and tile it, " + std::to_string(negative) + " not positive");
  std::cout << "sharp cone flow: " << geometry.flip_sequence.size() << " flips, " << cs.polygons.size() << " polygons, "
            << ir.nonconvex0 << " / " << ir.nonconvex1 << " non-convex corners\n";
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "status", test_status, Needs::NOTHING },
    { "Euclidean flips: normal coordinates", test_euclidean_topology, Needs::NOTHING },
    { "points on a circle", test_cyclic, Needs::NOTHING },
    { "general Ptolemy flips", [] { test_ptolemy_general(false); }, Needs::NOTHING },
    { "Euclidean prefix on a circle", test_prefix_cyclic, Needs::NOTHING },
    { "Euclidean prefix, planar Moebius", test_prefix_planar_moebius, Needs::NOTHING },
    { "Euclidean suffix, planar Moebius", test_suffix_planar_moebius, Needs::NOTHING },
    { "Euclidean prefix, general Ptolemy flips", test_prefix_general, Needs::NOTHING },
    { "self-folded triangles", test_self_folded, Needs::NOTHING },
    { "corpus after flip_to_delaunay", test_corpus, Needs::CORPUS },
    { "corpus flows with a Euclidean prefix", [] { test_prefix_flow(); }, Needs::CORPUS },
  });
}
