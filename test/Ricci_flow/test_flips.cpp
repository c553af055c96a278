// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

// Tests of intrinsic edge flips (flip_to_delaunay.h, Intrinsic_triangulation::flip_edge):
//  (a) the exact Delaunay predicate against the angle-sum criterion, on exact and near ties,
//      and on lengths that violate a triangle inequality (lambda-length form);
//  (b) flip_edge: connectivity invariants after random flips, degree changes, refusals,
//      two flips restore the triangle set, four flips restore the arrays;
//  (c) flip_to_delaunay: planar point sets flipped (Euclidean rule) to the Delaunay
//      triangulation of CGAL::Delaunay_triangulation_2, metric preserved; Ptolemy rule:
//      cyclic quads, scaling invariance, flip-order independence; constrained edges against
//      CGAL::Constrained_Delaunay_triangulation_2; corpus meshes; the flip cap;
//  (d) self-folded triangles: the flip that makes one, random flips through them, Delaunay
//      triangulations that need them (the zigzag double against the 500-digit script), flows with
//      sharp cones, and the double of a triangle flowed to an obtuse one (the law of sines);
//  (e) hyperbolic triangles: isometric flips of points of the hyperbolic plane to the empty-circle
//      triangulation (hyperboloid side test), Ptolemy flips on inscribed quads and with scaling.

#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/Symmetric_double.h>
#include <CGAL/Ricci_flow/ricci_flow_parameterization.h>
#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Gmpq.h>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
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

static const long double PI_L = 3.141592653589793238462643383279502884L;
static const double PI = 3.14159265358979323846;

// =============================================================================================
// helpers

typedef std::array<double, 2> P2;

static double dist(const P2& a, const P2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

/// angle at p of the triangle (p, q, r), long double
static long double angle_at(const P2& p, const P2& q, const P2& r)
{
  const long double ux = (long double)q[0] - p[0], uy = (long double)q[1] - p[1];
  const long double vx = (long double)r[0] - p[0], vy = (long double)r[1] - p[1];
  return std::fabs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
}

/// the test's own exact evaluation: sign of X sqrt(q) + Y sqrt(p) by squaring both sides
static int gmpq_delaunay_sign(double lik, double ljk, double lil, double ljl, double lij)
{
  typedef CGAL::Gmpq Q;
  const Q a = Q(lik) * Q(lik), b = Q(ljk) * Q(ljk), c = Q(lil) * Q(lil), d = Q(ljl) * Q(ljl), e = Q(lij) * Q(lij);
  const Q X = a + b - e, Y = c + d - e, p = a * b, q = c * d;
  // A = X sqrt(q), B = Y sqrt(p): sign(A + B) = sign(A) if |A| > |B| else sign(B); |A|^2 = X^2 q
  const int sa = X.sign(), sb = Y.sign();
  const Q A2 = X * X * q, B2 = Y * Y * p;
  if(A2 == B2) return (sa == sb) ? sa : 0;
  return (A2 > B2) ? sa : sb;
}

/// the expression D itself, in long double (for lengths away from ties)
static long double direct_D(long double lik, long double ljk, long double lil, long double ljl, long double lij)
{
  return (lik * lik + ljk * ljk - lij * lij) / (lik * ljk) + (lil * lil + ljl * ljl - lij * lij) / (lil * ljl);
}

static Itr build(std::size_t nv, const std::vector<std::array<std::size_t, 3> >& tris, const std::vector<P2>& pts,
                 std::vector<double>* edge_lengths = nullptr)
{
  std::vector<double> l(3 * tris.size(), 1.0);
  if(!pts.empty())
    for(std::size_t f = 0; f < tris.size(); ++f)
      for(int k = 0; k < 3; ++k) l[3 * f + k] = dist(pts[tris[f][k]], pts[tris[f][(k + 1) % 3]]);
  Itr itr;
  const Status s = itr.build(nv, tris, l);
  RF_CHECK(s == Status::OK);
  if(edge_lengths) *edge_lengths = itr.lengths();
  return itr;
}

/// structural invariants of the halfedge arrays; returns false (and reports) on the first violation
static bool connectivity_ok(const Itr& itr, const std::string& name)
{
  const Index nh = Index(itr.number_of_halfedges());
  for(Index h = 0; h < nh; ++h) {
    const Index t = itr.twin(h);
    if(itr.edge(h) >= itr.number_of_edges()) { RF_CHECK_MSG(false, name + ": edge index in range"); return false; }
    const Index eh = itr.edge_halfedge(itr.edge(h));
    if(eh != h && eh != t) { RF_CHECK_MSG(false, name + ": edge_halfedge(edge(h)) is h or twin(h)"); return false; }
    if(t == Itr::null()) continue;
    if(t == h || itr.twin(t) != h) { RF_CHECK_MSG(false, name + ": twin(twin(h)) == h"); return false; }
    if(itr.origin(t) != itr.target(h) || itr.target(t) != itr.origin(h))
    { RF_CHECK_MSG(false, name + ": origin(twin(h)) == target(h)"); return false; }
    if(itr.edge(t) != itr.edge(h)) { RF_CHECK_MSG(false, name + ": edge(twin(h)) == edge(h)"); return false; }
  }
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e)
    if(itr.edge(itr.edge_halfedge(e)) != e) { RF_CHECK_MSG(false, name + ": edge(edge_halfedge(e)) == e"); return false; }
  // every vertex: the outgoing halfedges reached by for_each_outgoing are exactly those with origin v
  std::vector<std::vector<Index> > out(itr.number_of_vertices());
  for(Index h = 0; h < nh; ++h) out[itr.origin(h)].push_back(h);
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
    std::vector<Index> seen;
    itr.for_each_outgoing(v, [&](Index h) { if(seen.size() <= nh) seen.push_back(h); });
    std::sort(seen.begin(), seen.end());
    if(seen != out[v]) { RF_CHECK_MSG(false, name + ": for_each_outgoing(" + std::to_string(v) + ") reaches all outgoing halfedges"); return false; }
    bool has_boundary = false;
    for(Index h : out[v]) has_boundary = has_boundary || itr.is_boundary_halfedge(h);
    if(has_boundary != itr.is_boundary_vertex(v) || (has_boundary && !itr.is_boundary_halfedge(itr.vertex_halfedge(v))))
    { RF_CHECK_MSG(false, name + ": boundary vertex keeps its boundary halfedge"); return false; }
  }
  return true;
}

/// the boundary as a sorted list of directed (origin, target) pairs
static std::vector<std::pair<Index, Index> > boundary_pairs(const Itr& itr)
{
  std::vector<std::pair<Index, Index> > b;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h)
    if(itr.is_boundary_halfedge(h)) b.emplace_back(itr.origin(h), itr.target(h));
  std::sort(b.begin(), b.end());
  return b;
}

/// the faces as a sorted multiset of cyclically normalised vertex triples
static std::vector<std::array<Index, 3> > triangle_set(const Itr& itr)
{
  std::vector<std::array<Index, 3> > t;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    std::array<Index, 3> a = { itr.origin(3 * f), itr.origin(3 * f + 1), itr.origin(3 * f + 2) };
    // the smallest of the three rotations (vertices may repeat: self-loops)
    const std::array<Index, 3> r1 = { a[1], a[2], a[0] }, r2 = { a[2], a[0], a[1] };
    t.push_back(std::min(a, std::min(r1, r2)));
  }
  std::sort(t.begin(), t.end());
  return t;
}

/// the edges as a sorted set of input-vertex pairs
static std::set<std::pair<Index, Index> > edge_set(const Itr& itr)
{
  std::set<std::pair<Index, Index> > s;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    const Index h = itr.edge_halfedge(e);
    Index a = itr.input_vertex(itr.origin(h)), b = itr.input_vertex(itr.target(h));
    s.emplace(std::min(a, b), std::max(a, b));
  }
  return s;
}

/// corner angles from lengths (Kahan's Heron for the sine); false if a face is not a triangle
static bool angle_sums(const Itr& itr, const std::vector<double>& lengths, std::vector<long double>& sum)
{
  sum.assign(itr.number_of_vertices(), 0.0L);
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    long double l[3];
    for(int c = 0; c < 3; ++c) l[c] = lengths[itr.edge(Itr::next(3 * f + Index(c)))]; // opposite corner c
    long double s[3] = { l[0], l[1], l[2] };
    std::sort(s, s + 3);
    const long double x = s[2], y = s[1], z = s[0];
    const long double F = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z));
    if(!(F > 0)) return false;
    const long double four_area = std::sqrt(F);
    for(int c = 0; c < 3; ++c) {
      const long double p = l[(c + 1) % 3], q = l[(c + 2) % 3], o = l[c];
      sum[itr.origin(3 * f + Index(c))] += std::atan2(four_area, p * p + q * q - o * o);
    }
  }
  return true;
}

static bool all_faces_strict_triangles(const Itr& itr, const std::vector<double>& lengths)
{
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f)
    if(!RF::internal::is_valid_euclidean_triangle(lengths[itr.edge(3 * f)], lengths[itr.edge(3 * f + 1)],
                                                  lengths[itr.edge(3 * f + 2)])) return false;
  return true;
}

// =============================================================================================
// (a) the predicate

static void test_predicate()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-1, 2), uy(0.05, 1.5);
  // random planar quads: i = (0,0), j = (1,0), k above, l below
  int n = 0, mismatches = 0, non_delaunay = 0;
  for(int it = 0; it < 20000; ++it) {
    const P2 i = { 0, 0 }, j = { 1, 0 }, k = { ux(rng), uy(rng) }, l = { ux(rng), -uy(rng) };
    const long double s = angle_at(k, i, j) + angle_at(l, i, j);
    if(std::fabs(s - PI_L) < 1e-9L) continue;
    ++n;
    const CGAL::Sign sg = RF::internal::delaunay_sign(dist(i, k), dist(j, k), dist(i, l), dist(j, l), dist(i, j));
    if((sg != CGAL::NEGATIVE) != (s <= PI_L)) ++mismatches;
    if(s > PI_L) ++non_delaunay;
  }
  RF_CHECK_MSG(n > 19000 && mismatches == 0, std::to_string(mismatches) + " mismatches of " + std::to_string(n));
  RF_CHECK_MSG(non_delaunay > 200 && non_delaunay < n - 200, std::to_string(non_delaunay)); // both outcomes occur

  // exact ties. A 3x4 rectangle (diagonals 5, X = Y = 0): Delaunay both ways
  RF_CHECK(RF::internal::delaunay_sign(3, 4, 4, 3, 5) == CGAL::ZERO);
  {
    const std::vector<P2> pts = { { 0, 0 }, { 4, 0 }, { 4, 3 }, { 0, 3 } };
    std::vector<double> len;
    Itr itr = build(4, { { 0, 1, 2 }, { 0, 2, 3 } }, pts, &len);
    Index diag = Itr::null();
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) if(!itr.is_boundary_edge(e)) diag = e;
    RF_CHECK(diag != Itr::null() && len[diag] == 5.0);
    RF_CHECK(RF::is_delaunay_edge(itr, len, diag) && RF::is_delaunay(itr, len));
    RF_CHECK(RF::flip_edge(itr, len, diag, RF::Flip_rule::PTOLEMY));
    RF_CHECK(len[diag] == 5.0); // Ptolemy on a cyclic quad: (3*3 + 4*4)/5 = 5, exactly the other diagonal
    RF_CHECK(RF::is_delaunay_edge(itr, len, diag) && RF::is_delaunay(itr, len));
    const RF::Flip_result r = RF::flip_to_delaunay(itr, len);
    RF_CHECK(r.status == Status::OK && r.flips == 0); // ties are not flipped
  }
  // a cyclic quad on the circle of radius 25 with integer sides, the diagonal not a diameter:
  // i = (25,0), j = (-7,24), k = (7,24), l = (-25,0); X = -504 < 0 < Y = 1800 and X^2 q = Y^2 p
  RF_CHECK(RF::internal::delaunay_sign(30, 14, 50, 30, 40) == CGAL::ZERO);
  RF_CHECK(gmpq_delaunay_sign(30, 14, 50, 30, 40) == 0);
  {
    const std::vector<P2> pts = { { 25, 0 }, { 7, 24 }, { -7, 24 }, { -25, 0 } }; // convex, counter-clockwise
    std::vector<double> len;
    Itr itr = build(4, { { 0, 2, 3 }, { 0, 1, 2 } }, pts, &len); // diagonal 0-2 (i-j), length 40
    Index diag = Itr::null();
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) if(!itr.is_boundary_edge(e)) diag = e;
    RF_CHECK(len[diag] == 40.0 && RF::is_delaunay(itr, len));
    std::vector<double> len_e = len;
    Itr itr_e = itr;
    RF_CHECK(RF::flip_edge(itr, len, diag, RF::Flip_rule::PTOLEMY));
    RF_CHECK(RF::flip_edge(itr_e, len_e, diag, RF::Flip_rule::EUCLIDEAN));
    RF_CHECK(len[diag] == 40.0);                      // (30*30 + 50*14)/40 = |(7,24) - (-25,0)| = 40
    RF_CHECK(std::fabs(len_e[diag] - 40.0) < 1e-12); // the isometric flip gives the same diagonal
    RF_CHECK(RF::is_delaunay(itr, len));
  }

  // near ties: cyclic quads with double lengths, perturbed by a few ulps; the predicate agrees
  // with the exact polynomial, and with D in long double where |D| is resolvable
  {
    std::uniform_real_distribution<double> ang(0, 2 * PI);
    std::uniform_int_distribution<int> ulps(-3, 3), which(0, 4);
    int agree = 0, total = 0, zero = 0, signs[3] = { 0, 0, 0 };
    // the quad lengths (ik, jk, il, jl, ij) of a random cyclic quad i, l, j, k (counter-clockwise on the unit circle)
    auto cyclic_quad = [&](double q[5]) {
      double t[4];
      for(double& a : t) a = ang(rng);
      std::sort(t, t + 4);
      const P2 i = { std::cos(t[0]), std::sin(t[0]) }, l = { std::cos(t[1]), std::sin(t[1]) },
               j = { std::cos(t[2]), std::sin(t[2]) }, k = { std::cos(t[3]), std::sin(t[3]) };
      q[0] = dist(i, k); q[1] = dist(j, k); q[2] = dist(i, l); q[3] = dist(j, l); q[4] = dist(i, j);
    };
    for(int it = 0; it < 5000; ++it) {
      double q[5];
      cyclic_quad(q);
      const int w = which(rng), u = ulps(rng);
      for(int s = 0; s < std::abs(u); ++s) q[w] = std::nextafter(q[w], u > 0 ? 10.0 : 0.0);
      const CGAL::Sign sg = RF::internal::delaunay_sign(q[0], q[1], q[2], q[3], q[4]);
      const int ex = gmpq_delaunay_sign(q[0], q[1], q[2], q[3], q[4]);
      ++total;
      if(int(sg) == ex) ++agree;
      if(ex == 0) ++zero;
      ++signs[ex + 1];
    }
    // and around the static filter's error bound (about 1e-15 of the terms): perturbations of up to 64 ulps
    std::uniform_int_distribution<int> wide(-64, 64);
    for(int it = 0; it < 5000; ++it) {
      double q[5];
      cyclic_quad(q);
      for(double& x : q) {
        const int u = wide(rng);
        for(int s = 0; s < std::abs(u); ++s) x = std::nextafter(x, u > 0 ? 10.0 : 0.0);
      }
      const CGAL::Sign sg = RF::internal::delaunay_sign(q[0], q[1], q[2], q[3], q[4]);
      ++total;
      if(int(sg) == gmpq_delaunay_sign(q[0], q[1], q[2], q[3], q[4])) ++agree;
    }
    RF_CHECK_MSG(agree == total, std::to_string(total - agree) + " near-tie disagreements with the exact polynomial");
    RF_CHECK_MSG(signs[0] > 100 && signs[2] > 100, "near ties fall on both sides: " + std::to_string(signs[0]) + " / " +
                 std::to_string(signs[2]) + " (exact zeros " + std::to_string(zero) + ")");
  }

  // any positive lengths, triangle inequalities violated included: the sign of D itself
  {
    std::uniform_real_distribution<double> lg(-1.5, 1.5);
    int n2 = 0, mism = 0, violated = 0;
    for(int it = 0; it < 20000; ++it) {
      double q[5];
      for(double& x : q) x = std::exp(lg(rng));
      const long double D = direct_D(q[0], q[1], q[2], q[3], q[4]);
      if(std::fabs(D) < 1e-12L) continue;
      ++n2;
      if(!RF::internal::is_valid_euclidean_triangle(q[4], q[1], q[0]) ||
         !RF::internal::is_valid_euclidean_triangle(q[4], q[3], q[2])) ++violated;
      const CGAL::Sign sg = RF::internal::delaunay_sign(q[0], q[1], q[2], q[3], q[4]);
      if(int(sg) != (D > 0 ? 1 : -1)) ++mism;
    }
    RF_CHECK_MSG(mism == 0, std::to_string(mism) + " mismatches with the sign of D of " + std::to_string(n2));
    RF_CHECK(violated > 5000); // the test really covers non-triangles
    // l_ij longer than l_ik + l_jk and l_il + l_jl: each term is below -2, not Delaunay
    RF_CHECK(RF::internal::delaunay_sign(1, 1, 1, 1, 2.5) == CGAL::NEGATIVE);
    // l_ij tiny with two long, unequal sides per face: each term is near 2 (a >> e), Delaunay
    RF_CHECK(RF::internal::delaunay_sign(10, 0.5, 10, 0.5, 1e-3) == CGAL::POSITIVE);
    // huge and tiny magnitudes: the filter overflows, the exact fallback decides
    // (3, 4, 5 times 2^660 are exact doubles whose products overflow; times 2^-600 they underflow)
    const double H = std::ldexp(1.0, 660), T = std::ldexp(1.0, -600);
    RF_CHECK(RF::internal::delaunay_sign(3 * H, 4 * H, 4 * H, 3 * H, 5 * H) == CGAL::ZERO);
    RF_CHECK(RF::internal::delaunay_sign(3 * H, 4 * H, 4 * H, 3 * H, std::nextafter(5 * H, 0.0)) == CGAL::POSITIVE);
    RF_CHECK(RF::internal::delaunay_sign(3 * T, 4 * T, 4 * T, 3 * T, 5.000001 * T) == CGAL::NEGATIVE);
    RF_CHECK(RF::internal::delaunay_sign(3 * T, 4 * T, 4 * T, 3 * T, 5 * T) == CGAL::ZERO);
  }
}

// =============================================================================================
// (b) flip_edge

/// the connectivity of an n x n grid with random diagonals (a disk)
static std::vector<std::array<std::size_t, 3> > grid_triangles(int n, std::mt19937& rng)
{
  std::vector<std::array<std::size_t, 3> > t;
  std::uniform_int_distribution<int> coin(0, 1);
  for(int y = 0; y + 1 < n; ++y)
    for(int x = 0; x + 1 < n; ++x) {
      const std::size_t a = y * n + x, b = a + 1, c = a + n + 1, d = a + n;
      if(coin(rng)) { t.push_back({ a, b, c }); t.push_back({ a, c, d }); }
      else { t.push_back({ a, b, d }); t.push_back({ b, c, d }); }
    }
  return t;
}

/// a jittered n x n grid on [0,1]^2 (a convex domain, so that its intrinsic Delaunay
/// triangulation is the Delaunay triangulation of the points)
static std::vector<P2> grid_points(int n, std::mt19937& rng, double jitter)
{
  std::uniform_real_distribution<double> jt(-jitter, jitter);
  std::vector<P2> p;
  for(int y = 0; y < n; ++y)
    for(int x = 0; x < n; ++x) { // boundary points move along their side only: the domain stays convex
      const double dx = jt(rng), dy = jt(rng);
      p.push_back({ (x + ((x == 0 || x == n - 1) ? 0.0 : dx)) / (n - 1), (y + ((y == 0 || y == n - 1) ? 0.0 : dy)) / (n - 1) });
    }
  return p;
}

/// an n x m torus grid (closed, chi = 0)
static std::vector<std::array<std::size_t, 3> > torus_triangles(int n, int m)
{
  std::vector<std::array<std::size_t, 3> > t;
  for(int y = 0; y < m; ++y)
    for(int x = 0; x < n; ++x) {
      const std::size_t a = y * n + x, b = y * n + (x + 1) % n, c = ((y + 1) % m) * n + (x + 1) % n,
                        d = ((y + 1) % m) * n + x;
      t.push_back({ a, b, c }); t.push_back({ a, c, d });
    }
  return t;
}

static void random_flips(Itr itr, const std::string& name, std::mt19937& rng, std::size_t* self_folded_seen = nullptr)
{
  const long chi = itr.euler_characteristic();
  const std::size_t loops = itr.number_of_boundary_loops();
  const auto bnd = boundary_pairs(itr);
  std::uniform_int_distribution<Index> pick(0, Index(itr.number_of_edges() - 1));
  int done = 0, refused_boundary = 0, degree_ok = 0, attempts = 0;
  bool ok = true;
  for(int it = 0; it < 3000 && ok; ++it) {
    const Index e = pick(rng);
    std::vector<int> deg(itr.number_of_vertices(), 0);
    for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) ++deg[itr.origin(h)];
    const Index h = itr.edge_halfedge(e);
    const Index i = itr.origin(h), j = itr.target(h), k = itr.apex(h);
    const Index l = itr.is_boundary_halfedge(h) ? Itr::null() : itr.apex(itr.twin(h));
    const Itr before = itr;
    ++attempts;
    if(!itr.flip_edge(e)) {
      if(itr.is_boundary_edge(e)) ++refused_boundary;
      ok = triangle_set(itr) == triangle_set(before) && boundary_pairs(itr) == bnd; // unchanged
      RF_CHECK_MSG(ok, name + ": a refused flip changes nothing");
      continue;
    }
    ++done;
    std::vector<int> expect = deg;
    --expect[i]; --expect[j]; ++expect[k]; ++expect[l];
    std::vector<int> now(itr.number_of_vertices(), 0);
    for(Index g = 0; g < Index(itr.number_of_halfedges()); ++g) ++now[itr.origin(g)];
    if(now == expect) ++degree_ok;
    // the flipped edge now joins k and l
    const Index g = itr.edge_halfedge(e);
    if(!(itr.origin(g) == k && itr.target(g) == l)) { RF_CHECK_MSG(false, name + ": the new edge goes from k to l"); ok = false; }
    if(it % 50 == 0 || it < 30) ok = ok && connectivity_ok(itr, name);
    if(self_folded_seen) {
      const std::size_t n = itr.number_of_self_folded_faces();
      if(n > 0) { ok = ok && connectivity_ok(itr, name); *self_folded_seen += n; }
      RF_CHECK_MSG(itr.self_folded_triangles() || n == 0, name + ": no self-folded face unless they are allowed");
    }
  }
  RF_CHECK_MSG(ok && connectivity_ok(itr, name), name + ": invariants after random flips");
  RF_CHECK_MSG(done > 1000 && degree_ok == done, name + ": " + std::to_string(done) + " flips, degrees i,j -1 and k,l +1 in " +
               std::to_string(degree_ok));
  RF_CHECK(itr.has_flips());
  RF_CHECK(itr.euler_characteristic() == chi);
  RF_CHECK(itr.number_of_boundary_loops() == loops);
  RF_CHECK(boundary_pairs(itr) == bnd);
  if(loops > 0) RF_CHECK_MSG(refused_boundary > 0, name + ": boundary edges are refused");
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e)
    if(itr.is_boundary_edge(e)) { RF_CHECK(!itr.flip_edge(e)); break; }

  // two flips of the same edge restore the triangle set, four restore the arrays
  int restored2 = 0, restored4 = 0, tried = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()) && tried < 200; ++e) {
    const Itr before = itr;
    if(!itr.flip_edge(e)) continue;
    ++tried;
    bool ok2 = itr.flip_edge(e) && triangle_set(itr) == triangle_set(before);
    if(ok2) ++restored2;
    bool ok4 = ok2 && itr.flip_edge(e) && itr.flip_edge(e);
    for(Index h = 0; ok4 && h < Index(itr.number_of_halfedges()); ++h)
      ok4 = itr.origin(h) == before.origin(h) && itr.twin(h) == before.twin(h) && itr.edge(h) == before.edge(h);
    if(ok4) ++restored4;
    itr = before;
  }
  RF_CHECK_MSG(tried > 0 && restored2 == tried && restored4 == tried,
               name + ": double flips " + std::to_string(restored2) + "/" + std::to_string(tried) + ", quadruple " + std::to_string(restored4));
}

static void test_flip_edge()
{
  std::mt19937 rng(11);
  {
    std::vector<P2> none;
    Itr itr = build(100, grid_triangles(10, rng), none);
    RF_CHECK(!itr.has_flips());
    random_flips(itr, "grid disk", rng);
  }
  {
    std::vector<P2> none;
    Itr itr = build(48, torus_triangles(8, 6), none);
    RF_CHECK(itr.euler_characteristic() == 0 && itr.number_of_boundary_loops() == 0);
    random_flips(itr, "torus", rng);
  }
  { // the tetrahedron: a flip creates a degree-2 vertex, whose edges are then refused
    std::vector<P2> none;
    Itr itr = build(4, { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } }, none);
    RF_CHECK(itr.euler_characteristic() == 2);
    const Index e = 0, h = itr.edge_halfedge(e);
    const Index i = itr.origin(h);
    RF_CHECK(itr.flip_edge(e) && connectivity_ok(itr, "tetrahedron"));
    int deg_i = 0;
    itr.for_each_outgoing(i, [&](Index) { ++deg_i; });
    RF_CHECK(deg_i == 2);
    int refused = 0, total = 0;
    const Itr before = itr;
    itr.for_each_outgoing(i, [&](Index g) { ++total; Itr copy = itr; if(!copy.flip_edge(itr.edge(g))) ++refused; });
    RF_CHECK(total == 2 && refused == 2);
    RF_CHECK(triangle_set(itr) == triangle_set(before));
    RF_CHECK(itr.euler_characteristic() == 2);
    RF_CHECK(itr.number_of_self_folded_faces() == 0);

    // with self-folded triangles allowed, the same flips are done: each leaves i with one edge,
    // inside a loop (a face (k, k, i) holding both halfedges of i's edge)
    Itr sf = itr;
    sf.set_self_folded_triangles(true);
    RF_CHECK(Itr(sf).self_folded_triangles()); // copied with the triangulation
    int made = 0;
    sf.for_each_outgoing(i, [&](Index g) {
      Itr copy = sf;
      const Index e1 = sf.edge(g);
      if(!copy.flip_edge(e1)) return;
      ++made;
      int deg = 0;
      copy.for_each_outgoing(i, [&](Index) { ++deg; });
      const Index h1 = copy.edge_halfedge(e1);
      const Index f1 = Itr::face(h1), f2 = Itr::face(copy.twin(h1));
      RF_CHECK_MSG(deg == 1 && copy.origin(h1) == copy.target(h1), "self-folded flip: i keeps one edge, the new edge is a loop");
      RF_CHECK_MSG(copy.number_of_self_folded_faces() == 1 && (copy.is_self_folded_face(f1) != copy.is_self_folded_face(f2)),
                   "self-folded flip: one of the loop's faces is self-folded");
      RF_CHECK(connectivity_ok(copy, "self-folded tetrahedron") && copy.euler_characteristic() == 2);
      // the edge inside the self-folded face cannot flip (its two halfedges are in one face)
      const Index fs = copy.is_self_folded_face(f1) ? f1 : f2;
      for(int c = 0; c < 3; ++c) {
        const Index x = 3 * fs + Index(c);
        if(Itr::face(copy.twin(x)) == fs) { Itr c2 = copy; RF_CHECK(!c2.flip_edge(copy.edge(x))); }
      }
      // four flips of the loop restore the arrays
      Itr back = copy;
      bool ok4 = back.flip_edge(e1) && back.flip_edge(e1) && back.flip_edge(e1);
      for(Index x = 0; ok4 && x < Index(sf.number_of_halfedges()); ++x)
        ok4 = back.origin(x) == sf.origin(x) && back.twin(x) == sf.twin(x) && back.edge(x) == sf.edge(x);
      RF_CHECK_MSG(ok4, "self-folded flip: four flips of an edge restore the arrays");
    });
    RF_CHECK(made == 2);
  }
  { // random flips with self-folded triangles allowed: the invariants hold through them
    std::vector<P2> none;
    std::size_t seen_grid = 0, seen_torus = 0;
    Itr grid = build(100, grid_triangles(10, rng), none);
    grid.set_self_folded_triangles(true);
    random_flips(grid, "grid disk, self-folded", rng, &seen_grid);
    Itr torus = build(48, torus_triangles(8, 6), none);
    torus.set_self_folded_triangles(true);
    random_flips(torus, "torus, self-folded", rng, &seen_torus);
    RF_CHECK_MSG(seen_grid > 0 && seen_torus > 0, "random flips go through self-folded faces: " + std::to_string(seen_grid) +
                 " / " + std::to_string(seen_torus) + " face-steps");
    std::size_t none_seen = 0;
    random_flips(build(48, torus_triangles(8, 6), none), "torus", rng, &none_seen);
    RF_CHECK(none_seen == 0);
  }
}

/// the symmetric double of the zigzag strip of height h (42 vertices on the x axis at spacing
/// 0.025, odd ones raised to h; both copies share every vertex): a sphere with 80 faces whose
/// Delaunay triangulation needs a self-folded triangle when the apex angles are obtuse
static Itr zigzag_double(double h, std::vector<P2>& pts)
{
  pts.clear();
  std::vector<std::array<std::size_t, 3> > tris;
  const std::size_t n = 42;
  for(std::size_t i = 0; i < n; ++i) pts.push_back({ { 0.025 * double(i), (i % 2) ? h : 0.0 } });
  for(std::size_t i = 0; i + 2 < n; ++i) tris.push_back(i % 2 == 0 ? std::array<std::size_t, 3>{ { i, i + 2, i + 1 } } : std::array<std::size_t, 3>{ { i, i + 1, i + 2 } });
  const Itr strip = build(n, tris, pts);
  RF::internal::Symmetric_double sd; // the strip and its mirror glued along the boundary (every vertex is on it)
  RF_CHECK(RF::internal::make_symmetric_double(strip, sd) == Status::OK && sd.D.number_of_vertices() == n);
  return sd.D;
}

/// Delaunay triangulations that need self-folded triangles: the double of an obtuse zigzag strip,
/// flipped with Euclidean flips (the metric is kept); cross-checked against the independent
/// 500-digit implementation of scripts/analysis/zigzag_strip_crowding.py (40 flips to a Delaunay
/// triangulation with two self-folded faces, one at each end of the strip)
static void test_self_folded_delaunay()
{
  std::printf("Delaunay triangulations with self-folded triangles\n");
  for(double h : { 0.03, 0.01, 1e-3 }) {
    std::vector<P2> pts;
    const Itr d0 = zigzag_double(h, pts);
    const std::string name = "zigzag double h=" + std::to_string(h);
    RF_CHECK(d0.euler_characteristic() == 2 && d0.number_of_boundary_loops() == 0);
    std::vector<long double> before;
    RF_CHECK(angle_sums(d0, d0.lengths(), before));
    // refused: the flips stop at an edge that would need the loop
    Itr off = d0;
    std::vector<double> loff = d0.lengths();
    const RF::Flip_result r_off = RF::flip_to_delaunay(off, loff, 0, RF::Flip_rule::EUCLIDEAN);
    // allowed
    Itr on = d0;
    on.set_self_folded_triangles(true);
    std::vector<double> lon = d0.lengths();
    const RF::Flip_result r_on = RF::flip_to_delaunay(on, lon, 0, RF::Flip_rule::EUCLIDEAN);
    RF_CHECK_MSG(r_on.status == Status::OK && RF::is_delaunay(on, lon), name + ": Delaunay with self-folded triangles, " + r_on.message);
    RF_CHECK(connectivity_ok(on, name) && on.euler_characteristic() == 2);
    std::vector<long double> after;
    RF_CHECK_MSG(angle_sums(on, lon, after) && all_faces_strict_triangles(on, lon), name + ": every face a strict triangle");
    double d = 0;
    for(std::size_t v = 0; v < before.size(); ++v) d = std::max(d, double(std::fabs(after[v] - before[v])));
    RF_CHECK_MSG(d < 1e-12, name + ": Euclidean flips keep every cone angle, " + std::to_string(d));
    const std::size_t folded = on.number_of_self_folded_faces();
    if(h >= 0.03) { // acute apices: the double is Delaunay already
      RF_CHECK(r_on.flips == 0 && r_off.status == Status::OK && folded == 0);
    } else {
      RF_CHECK_MSG(folded == 2 && r_on.flips == 40, name + ": 40 flips and two self-folded faces, as the 500-digit script finds: " +
                   std::to_string(r_on.flips) + ", " + std::to_string(folded));
      RF_CHECK_MSG(r_off.status == Status::NOT_CONVERGED && r_off.message.find("self-folded") != std::string::npos,
                   name + ": without them the flips stop with a message, " + r_off.message);
    }
    std::printf("  %s: %zu Euclidean flips, %zu self-folded faces; without them: %s\n", name.c_str(), r_on.flips, folded,
                RF::status_name(r_off.status));
  }
}

// =============================================================================================
// (c) flip_to_delaunay

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> DT;

/// the finite edges of a CGAL 2D triangulation whose vertices carry their point index, as sorted pairs
template <class Triangulation_2>
static std::set<std::pair<Index, Index> > edge_pairs(const Triangulation_2& t)
{
  std::set<std::pair<Index, Index> > s;
  for(auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e) {
    const Index a = Index(e->first->vertex(Triangulation_2::cw(e->second))->info());
    const Index b = Index(e->first->vertex(Triangulation_2::ccw(e->second))->info());
    s.emplace(std::min(a, b), std::max(a, b));
  }
  return s;
}

static std::set<std::pair<Index, Index> > delaunay_edges(const std::vector<P2>& pts)
{
  std::vector<std::pair<K::Point_2, std::size_t> > in;
  for(std::size_t i = 0; i < pts.size(); ++i) in.emplace_back(K::Point_2(pts[i][0], pts[i][1]), i);
  return edge_pairs(DT(in.begin(), in.end()));
}

/// max relative difference between each edge's length and the distance of its end points
static double max_point_distance_error(const Itr& a, const std::vector<double>& la, const std::vector<P2>& pts)
{
  double worst = 0;
  for(Index e = 0; e < Index(a.number_of_edges()); ++e) {
    const Index h = a.edge_halfedge(e);
    const double d = dist(pts[a.input_vertex(a.origin(h))], pts[a.input_vertex(a.target(h))]);
    worst = std::max(worst, std::fabs(la[e] - d) / d);
  }
  return worst;
}

/// the same edges (as vertex pairs) with the same lengths (relative 1e-9), in any numbering
static bool same_edges_and_lengths(const Itr& a, const std::vector<double>& la, const Itr& b, const std::vector<double>& lb)
{
  std::vector<std::tuple<Index, Index, double> > ea, eb;
  for(Index e = 0; e < Index(a.number_of_edges()); ++e) {
    const Index p = a.origin(a.edge_halfedge(e)), q = a.target(a.edge_halfedge(e));
    ea.emplace_back(std::min(p, q), std::max(p, q), la[e]);
  }
  for(Index e = 0; e < Index(b.number_of_edges()); ++e) {
    const Index p = b.origin(b.edge_halfedge(e)), q = b.target(b.edge_halfedge(e));
    eb.emplace_back(std::min(p, q), std::max(p, q), lb[e]);
  }
  std::sort(ea.begin(), ea.end()); std::sort(eb.begin(), eb.end());
  bool same = ea.size() == eb.size();
  for(std::size_t m = 0; same && m < ea.size(); ++m)
    same = std::get<0>(ea[m]) == std::get<0>(eb[m]) && std::get<1>(ea[m]) == std::get<1>(eb[m]) &&
           std::fabs(std::get<2>(ea[m]) - std::get<2>(eb[m])) <= 1e-9 * std::get<2>(ea[m]);
  return same;
}

static void planar_case(const std::string& name, const std::vector<P2>& pts, const std::vector<std::array<std::size_t, 3> >& tris)
{
  std::vector<double> len;
  Itr itr = build(pts.size(), tris, pts, &len);
  const auto dt_edges = delaunay_edges(pts);
  const auto before_edges = edge_set(itr);
  RF_CHECK_MSG(before_edges != dt_edges, name + ": the input is not the Delaunay triangulation (non-trivial case)");
  RF_CHECK_MSG(RF::is_delaunay(itr, len) == (before_edges == dt_edges), name + ": is_delaunay before agrees with CGAL");
  std::vector<long double> sum0, sum1;
  RF_CHECK(angle_sums(itr, len, sum0));

  // Euclidean (isometric) flips
  {
    Itr a = itr;
    std::vector<double> la = len;
    const RF::Flip_result r = RF::flip_to_delaunay(a, la, 0, RF::Flip_rule::EUCLIDEAN);
    RF_CHECK_MSG(r.status == Status::OK && r.flips > 0, name + ": " + r.message);
    RF_CHECK(connectivity_ok(a, name + " euclidean"));
    RF_CHECK(RF::is_delaunay(a, la));
    RF_CHECK_MSG(edge_set(a) == dt_edges, name + ": the flipped triangulation is CGAL's Delaunay triangulation");
    const double worst = max_point_distance_error(a, la, pts);
    RF_CHECK_MSG(worst <= 1e-12, name + ": flipped lengths are the point distances, rel. error " + std::to_string(worst));
    RF_CHECK(angle_sums(a, la, sum1));
    double dk = 0;
    for(std::size_t v = 0; v < sum0.size(); ++v) dk = std::max(dk, double(std::fabs(sum1[v] - sum0[v])));
    RF_CHECK_MSG(dk <= 1e-12, name + ": angle sums unchanged, max change " + std::to_string(dk));
    RF_CHECK(a.euler_characteristic() == itr.euler_characteristic() && boundary_pairs(a) == boundary_pairs(itr));
  }
  // Ptolemy flips: Delaunay for the (changed) lengths, triangles, and independent of the flip order
  {
    Itr a = itr;
    std::vector<double> la = len;
    const RF::Flip_result r = RF::flip_to_delaunay(a, la);
    RF_CHECK_MSG(r.status == Status::OK && r.flips > 0, name + " ptolemy: " + r.message);
    RF_CHECK(connectivity_ok(a, name + " ptolemy"));
    RF_CHECK(RF::is_delaunay(a, la));
    RF_CHECK_MSG(all_faces_strict_triangles(a, la), name + ": Ptolemy-Delaunay faces are triangles");
    // the same conformal class reached through random Ptolemy flips first: same final triangulation
    Itr b = itr;
    std::vector<double> lb = len;
    std::mt19937 rng(5);
    std::uniform_int_distribution<Index> pick(0, Index(b.number_of_edges() - 1));
    for(int it = 0; it < 200; ++it) RF::flip_edge(b, lb, pick(rng), RF::Flip_rule::PTOLEMY);
    RF_CHECK(!RF::is_delaunay(b, lb));
    // the seeded pass (internal, the flow's stuck edges): started from the non-Delaunay edges
    // alone, it must end where the full pass ends
    Itr c = b;
    std::vector<double> lc = lb;
    std::vector<Index> seed;
    for(Index e = 0; e < Index(c.number_of_edges()); ++e)
      if(!c.is_boundary_edge(e) && !RF::is_delaunay_edge(c, lc, e)) seed.push_back(e);
    const RF::Flip_result rc = RF::internal::flip_to_delaunay_impl(c, lc, 0, RF::Flip_rule::PTOLEMY, [](Index) { return false; },
                                                                   [](Index) {}, &seed);
    RF_CHECK_MSG(rc.status == Status::OK && RF::is_delaunay(c, lc), name + ": the seeded Ptolemy pass reaches Delaunay: " + rc.message);
    const RF::Flip_result rb = RF::flip_to_delaunay(b, lb);
    RF_CHECK(rb.status == Status::OK);
    RF_CHECK_MSG(same_edges_and_lengths(b, lb, c, lc), name + ": the seeded pass ends in the full pass's triangulation and lengths (" +
                                                       std::to_string(seed.size()) + " seeds, " + std::to_string(rc.flips) + " flips)");
    RF_CHECK_MSG(same_edges_and_lengths(a, la, b, lb), name + ": Ptolemy flips to Delaunay end in the same triangulation and lengths from any start");
  }
  // already Delaunay (CGAL's triangulation): nothing to flip, with either rule
  {
    std::vector<std::array<std::size_t, 3> > dtris;
    std::vector<std::pair<K::Point_2, std::size_t> > in;
    for(std::size_t i = 0; i < pts.size(); ++i) in.emplace_back(K::Point_2(pts[i][0], pts[i][1]), i);
    DT dt(in.begin(), in.end());
    for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
      dtris.push_back({ f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() });
    std::vector<double> ld;
    Itr d = build(pts.size(), dtris, pts, &ld);
    RF_CHECK(RF::is_delaunay(d, ld));
    std::vector<double> ld2 = ld;
    RF_CHECK(RF::flip_to_delaunay(d, ld).flips == 0 && RF::flip_to_delaunay(d, ld2, 0, RF::Flip_rule::EUCLIDEAN).flips == 0);
    RF_CHECK(!d.has_flips());
  }
}

static void test_planar()
{
  std::mt19937 rng(3);
  {
    const std::vector<P2> pts = grid_points(9, rng, 0.3);
    planar_case("jittered grid", pts, grid_triangles(9, rng));
  }
  { // fan triangulation of a convex polygon (points on an ellipse): slivers everywhere
    std::uniform_real_distribution<double> ang(0, 2 * PI);
    std::vector<double> t(40);
    for(double& a : t) a = ang(rng);
    std::sort(t.begin(), t.end());
    std::vector<P2> pts;
    for(double a : t) pts.push_back({ 2.0 * std::cos(a), 0.7 * std::sin(a) });
    std::vector<std::array<std::size_t, 3> > fan;
    for(std::size_t i = 1; i + 1 < pts.size(); ++i) fan.push_back({ 0, i, i + 1 });
    planar_case("ellipse fan", pts, fan);
  }
  { // scaling commutes with Ptolemy flips: l' = e^{(u_i+u_j)/2} l stays so along any flip sequence
    const std::vector<P2> pts = grid_points(7, rng, 0.3);
    std::vector<double> l;
    Itr a = build(pts.size(), grid_triangles(7, rng), pts, &l);
    std::uniform_real_distribution<double> uu(-1, 1);
    std::vector<double> u(a.number_of_vertices());
    for(double& x : u) x = uu(rng);
    auto scale = [&](const Itr& t, Index e) { const Index h = t.edge_halfedge(e); return std::exp(0.5 * (u[t.origin(h)] + u[t.target(h)])); };
    std::vector<double> ls(l.size());
    for(Index e = 0; e < Index(l.size()); ++e) ls[e] = l[e] * scale(a, e);
    Itr b = a;
    std::uniform_int_distribution<Index> pick(0, Index(l.size() - 1));
    int flips = 0;
    bool same = true;
    for(int it = 0; it < 300; ++it) {
      const Index e = pick(rng);
      const bool fa = RF::flip_edge(a, l, e), fb = RF::flip_edge(b, ls, e);
      same = same && fa == fb;
      flips += fa;
    }
    double worst = 0;
    for(Index e = 0; e < Index(l.size()); ++e) worst = std::max(worst, std::fabs(ls[e] / (l[e] * scale(a, e)) - 1));
    RF_CHECK_MSG(same && flips > 100 && worst < 1e-12, "Ptolemy flips commute with vertex scaling, rel. error " + std::to_string(worst));
  }
  { // Ptolemy relation and involution on a single convex quad
    const std::vector<P2> pts = { { 0, 0 }, { 3, 0.2 }, { 2.5, 2 }, { 0.3, 1.1 } };
    std::vector<double> l;
    Itr a = build(4, { { 0, 1, 2 }, { 0, 2, 3 } }, pts, &l);
    Index diag = 0;
    for(Index e = 0; e < Index(a.number_of_edges()); ++e) if(!a.is_boundary_edge(e)) diag = e;
    const double l02 = l[diag];
    RF_CHECK(RF::flip_edge(a, l, diag));
    const double p = (dist(pts[0], pts[1]) * dist(pts[2], pts[3]) + dist(pts[1], pts[2]) * dist(pts[3], pts[0])) / l02;
    RF_CHECK(std::fabs(l[diag] - p) <= 1e-15 * p);
    RF_CHECK(l[diag] > dist(pts[1], pts[3])); // Ptolemy's inequality: strict for a non-cyclic quad
    RF_CHECK(RF::flip_edge(a, l, diag));
    RF_CHECK(std::fabs(l[diag] - l02) <= 1e-15 * l02);
  }
}

/// flip_to_delaunay() with constrained edges: on a jittered grid with random input edges
/// constrained, the Euclidean flips end in CGAL's constrained Delaunay triangulation of the points
/// and those segments; the constrained edges keep their index, end points and length; with the
/// Ptolemy rule every unconstrained edge ends Delaunay; a wrong-sized flag vector is refused
static void test_constrained()
{
  std::mt19937 rng(11);
  const std::vector<P2> pts = grid_points(10, rng, 0.35);
  std::vector<double> len;
  const Itr itr = build(pts.size(), grid_triangles(10, rng), pts, &len);
  const Index ne = Index(itr.number_of_edges());
  auto ends = [](const Itr& t, Index e) {
    const Index a = t.origin(t.edge_halfedge(e)), b = t.target(t.edge_halfedge(e));
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  // constrain a fifth of the interior input edges, among them ones that the Delaunay triangulation lacks
  const auto dt_edges = delaunay_edges(pts);
  std::vector<bool> constrained(ne, false);
  std::bernoulli_distribution coin(0.2);
  std::size_t n_constrained = 0, not_delaunay = 0;
  for(Index e = 0; e < ne; ++e)
    if(!itr.is_boundary_edge(e) && coin(rng)) {
      constrained[e] = true;
      ++n_constrained;
      not_delaunay += dt_edges.count(ends(itr, e)) == 0;
    }
  RF_CHECK_MSG(n_constrained > 30 && not_delaunay > 5, "constrained: " + std::to_string(n_constrained) + " constraints, " +
                                                        std::to_string(not_delaunay) + " of them not Delaunay edges");
  // the oracle: CGAL's constrained Delaunay triangulation
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> CVb;
  typedef CGAL::Constrained_triangulation_face_base_2<K> CFb;
  typedef CGAL::Triangulation_data_structure_2<CVb, CFb> CTds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<K, CTds, CGAL::Exact_predicates_tag> CDT;
  CDT cdt;
  std::vector<CDT::Vertex_handle> vh;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    vh.push_back(cdt.insert(K::Point_2(pts[i][0], pts[i][1])));
    vh.back()->info() = i;
  }
  for(Index e = 0; e < ne; ++e)
    if(constrained[e]) cdt.insert_constraint(vh[ends(itr, e).first], vh[ends(itr, e).second]);
  const std::set<std::pair<Index, Index> > cdt_edges = edge_pairs(cdt);
  RF_CHECK(cdt_edges != dt_edges);

  for(const RF::Flip_rule rule : { RF::Flip_rule::EUCLIDEAN, RF::Flip_rule::PTOLEMY }) {
    const std::string tag = rule == RF::Flip_rule::EUCLIDEAN ? "constrained, Euclidean" : "constrained, Ptolemy";
    Itr a = itr;
    std::vector<double> la = len;
    const RF::Flip_result r = RF::flip_to_delaunay(a, la, constrained, 0, rule);
    RF_CHECK_MSG(r.status == Status::OK && r.flips > 0, tag + ": " + r.message);
    RF_CHECK(connectivity_ok(a, tag));
    std::size_t moved = 0, bad = 0;
    for(Index e = 0; e < ne; ++e) {
      if(constrained[e]) moved += ends(a, e) != ends(itr, e) || la[e] != len[e];
      else bad += !RF::is_delaunay_edge(a, la, e);
    }
    RF_CHECK_MSG(moved == 0, tag + ": " + std::to_string(moved) + " constrained edges changed");
    RF_CHECK_MSG(bad == 0, tag + ": " + std::to_string(bad) + " unconstrained edges are not Delaunay");
    RF_CHECK_MSG(!RF::is_delaunay(a, la), tag + ": the constraints kept some non-Delaunay edge");
    if(rule == RF::Flip_rule::EUCLIDEAN) {
      RF_CHECK_MSG(edge_set(a) == cdt_edges, tag + ": the flipped triangulation is CGAL's constrained Delaunay triangulation");
      const double worst = max_point_distance_error(a, la, pts);
      RF_CHECK_MSG(worst <= 1e-12, tag + ": lengths are the point distances, rel. error " + std::to_string(worst));
    }
    std::printf("  %s: %zu constraints (%zu not Delaunay edges), %zu flips\n", tag.c_str(), n_constrained, not_delaunay, r.flips);
  }
  // refused: a flag vector of the wrong size, nothing flipped
  Itr a = itr;
  std::vector<double> la = len;
  const RF::Flip_result r = RF::flip_to_delaunay(a, la, std::vector<bool>(ne - 1, false));
  RF_CHECK_MSG(r.status == Status::INVALID_PARAMETER && r.flips == 0 && !a.has_flips() && la == len, "constrained: wrong size refused");
}

static void test_corpus()
{
  const std::string dir = ricci_flow_test::shared_meshes();
  for(const std::string name : { "cgal_mannequin-devil.off", "igl_camelhead.off" }) {
    const std::string path = dir.empty() ? std::string() : dir + "/disk/" + name;
    std::ifstream probe(path);
    if(dir.empty() || !probe) { ricci_flow_test::skip(name + " (shared corpus absent)"); continue; }
    RF::Polygon_soup soup;
    std::string detail;
    RF_CHECK_MSG(RF::IO::read_polygon_soup(path, soup, &detail) == Status::OK, detail);
    Itr itr;
    const RF::Input_report rep = RF::make_intrinsic_triangulation(soup, itr);
    RF_CHECK_MSG(bool(rep), rep.message);
    if(!rep) continue;
    const std::vector<double> len0 = itr.lengths();
    std::vector<long double> s0, s1;
    RF_CHECK(angle_sums(itr, len0, s0));
    const bool delaunay_before = RF::is_delaunay(itr, len0);
    for(int rule = 0; rule < 2; ++rule) {
      const RF::Flip_rule fr = rule ? RF::Flip_rule::EUCLIDEAN : RF::Flip_rule::PTOLEMY;
      const std::string tag = name + (rule ? " euclidean" : " ptolemy");
      Itr a = itr;
      std::vector<double> l = len0;
      const auto t0 = std::chrono::steady_clock::now();
      const RF::Flip_result r = RF::flip_to_delaunay(a, l, 0, fr);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << tag << ": " << status_name(r.status) << ", " << r.flips << " flips, " << secs << " s\n";
      RF_CHECK_MSG(r.status == Status::OK, tag + ": " + r.message);
      RF_CHECK(delaunay_before == (r.flips == 0));
      RF_CHECK(RF::is_delaunay(a, l));
      RF_CHECK(connectivity_ok(a, tag));
      RF_CHECK_MSG(all_faces_strict_triangles(a, l), tag + ": all faces are strict triangles");
      if(fr == RF::Flip_rule::EUCLIDEAN) {
        RF_CHECK(angle_sums(a, l, s1));
        double dk = 0;
        for(std::size_t v = 0; v < s0.size(); ++v) dk = std::max(dk, double(std::fabs(s1[v] - s0[v])));
        RF_CHECK_MSG(dk <= 1e-10, tag + ": angle sums unchanged, max change " + std::to_string(dk));
      }
      if(r.flips > 1) { // a tiny cap: a status, not a hang
        Itr c = itr;
        std::vector<double> lc = len0;
        const RF::Flip_result rc = RF::flip_to_delaunay(c, lc, 1, fr);
        RF_CHECK(rc.status == Status::NOT_CONVERGED && rc.message.find("flip cap") != std::string::npos);
        RF_CHECK(rc.flips >= 1 && rc.flips <= 16 && connectivity_ok(c, tag + " capped"));
      }
    }
  }
}

static void test_parameters()
{
  std::vector<double> l;
  const std::vector<P2> pts = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1.2 } };
  Itr a = build(4, { { 0, 1, 2 }, { 0, 2, 3 } }, pts, &l);
  std::vector<double> shorter(l.begin(), l.end() - 1);
  RF_CHECK(RF::flip_to_delaunay(a, shorter).status == Status::INVALID_PARAMETER);
  std::vector<double> bad = l;
  bad[0] = -1;
  RF_CHECK(RF::flip_to_delaunay(a, bad).status == Status::INVALID_PARAMETER);
  bad[0] = std::nan("");
  RF_CHECK(RF::flip_to_delaunay(a, bad).status == Status::INVALID_PARAMETER && !a.has_flips());
}


// =============================================================================================
// flips inside the flow

/// checks a successful parameterization with flips on its final triangulation: the lengths are the
/// vertex scaling of the final triangulation's base lengths, the curvature recomputed here reaches
/// the target, boundary edges and u = 0 on the boundary are kept (free boundary), the triangulation
/// is Delaunay up to near-ties, the layout is injective, and the input corners sit at their vertices
static void check_flipped_result(const std::string& tag, const Itr& input, const RF::Flow_target& target,
                                 const RF::Parameterization_result& p, std::size_t flip_events)
{
  const Itr& T = p.triangulation;
  RF_CHECK_MSG(T.number_of_vertices() == input.number_of_vertices() && T.number_of_faces() == input.number_of_faces(),
               tag + ": same vertices and face count");
  RF_CHECK_MSG(p.flow.flips > 0 && T.has_flips(), tag + ": flips reported, " + std::to_string(p.flow.flips));
  RF_CHECK_MSG(flip_events == p.flow.flips, tag + ": one visitor event per flip (" + std::to_string(flip_events) + ")");
  RF_CHECK_MSG(p.flow.iterations <= 20, tag + ": at most 20 Newton steps, " + std::to_string(p.flow.iterations));
  double dl = 0;
  for(Index e = 0; e < Index(T.number_of_edges()); ++e) {
    const Index h = T.edge_halfedge(e);
    const double l = std::exp(0.5 * (p.u[T.origin(h)] + p.u[T.target(h)])) * T.length(e);
    dl = std::max(dl, std::fabs(l - p.lengths[e]) / l);
  }
  RF_CHECK_MSG(dl <= 1e-14, tag + ": lengths = exp((u_i + u_j)/2) times the final base lengths, " + std::to_string(dl));
  std::vector<long double> sums;
  const bool valid = angle_sums(T, p.lengths, sums);
  RF_CHECK_MSG(valid && all_faces_strict_triangles(T, p.lengths), tag + ": every final face is a strict triangle");
  if(!valid) return;
  const long double PI_L = 3.14159265358979323846264338327950288L;
  double err = 0;
  long double total = 0;
  for(Index v = 0; v < Index(T.number_of_vertices()); ++v) {
    const long double k = (T.is_boundary_vertex(v) ? PI_L : 2 * PI_L) - sums[v];
    total += k;
    if(target.kind[v] == RF::Flow_target::Kind::CURVATURE) err = std::max(err, double(std::fabs(k - target.value[v])));
  }
  RF_CHECK_MSG(err <= 1e-10 + 1e-12, tag + ": target curvature reached (recomputed) " + std::to_string(err));
  RF_CHECK_MSG(std::fabs(double(total - 2 * PI_L * T.euler_characteristic())) <= 1e-9, tag + ": Gauss-Bonnet");
  bool boundary_kept = true;
  for(Index e = 0; e < Index(T.number_of_edges()); ++e)
    if(T.is_boundary_edge(e) && (p.input_edge[e] != e || !input.is_boundary_edge(e))) boundary_kept = false;
  RF_CHECK_MSG(boundary_kept, tag + ": boundary edges are never flipped");
  std::size_t non_delaunay = 0;
  for(Index e = 0; e < Index(T.number_of_edges()); ++e) {
    if(RF::is_delaunay_edge(T, p.lengths, e)) continue;
    double q[5];
    RF::internal::quad_lengths(T, p.lengths, e, q);
    const double d = (q[0] * q[0] + q[1] * q[1] - q[4] * q[4]) / (q[0] * q[1]) + (q[2] * q[2] + q[3] * q[3] - q[4] * q[4]) / (q[2] * q[3]);
    if(d < -1e-12) ++non_delaunay;
  }
  RF_CHECK_MSG(non_delaunay == 0, tag + ": the final triangulation is Delaunay up to near-ties, " + std::to_string(non_delaunay));
  RF_CHECK_MSG(p.layout.injective && p.layout.flipped_faces == 0, tag + ": the intrinsic layout is injective (exact)");
  RF_CHECK_MSG(p.layout.max_relative_length_error <= 1e-9, tag + ": the layout has the final lengths");
  bool corners = p.input_corner_uv.size() == input.number_of_halfedges();
  if(corners && p.layout.per_vertex) {
    std::vector<std::array<double, 2> > at(T.number_of_vertices());
    for(Index c = 0; c < Index(T.number_of_halfedges()); ++c) at[T.origin(c)] = p.corner_uv[c];
    for(Index c = 0; c < Index(input.number_of_halfedges()); ++c) if(p.input_corner_uv[c] != at[input.origin(c)]) corners = false;
  }
  RF_CHECK_MSG(corners, tag + ": input corners take their vertex's position in the intrinsic layout");
  RF_CHECK_MSG(p.input_faces_flipped <= input.number_of_faces(), tag + ": input_faces_flipped counted");
  std::printf("  %s: OK, %zu Newton, %zu flips (%zu made a self-folded triangle), error %.2e, %.3f s, %zu input faces fold\n", tag.c_str(), p.flow.iterations,
              p.flow.flips, p.flow.self_folded_flips, p.flow.max_curvature_error, p.flow.seconds, p.input_faces_flipped);
}

static RF::Parameterization_result run_with_flips(const Itr& itr, const RF::Flow_target& t, bool flips, std::size_t& events)
{
  RF::Flow_settings s;
  s.flips = flips;
  events = 0;
  RF::Flow_callbacks cb;
  cb.on_flip = [&events](const RF::Flip_event&) { ++events; };
  return RF::ricci_flow_parameterization(itr, t, s, cb);
}

static void test_flow_with_flips()
{
  std::printf("flips inside the flow\n");
  // (a) a planar disk that is not Delaunay stays flat: the Euclidean flips keep the metric
  {
    std::vector<P2> pts;
    std::vector<std::array<std::size_t, 3> > tris;
    const int n = 8;
    for(int j = 0; j <= n; ++j) for(int i = 0; i <= n; ++i) pts.push_back({ { double(i) + 0.3 * double(j % 2), 0.35 * double(j) } });
    for(int j = 0; j < n; ++j) for(int i = 0; i < n; ++i) {
      const std::size_t a = std::size_t(j * (n + 1) + i), b = a + 1, c = a + std::size_t(n + 1), d = c + 1;
      tris.push_back({ { a, b, d } }); tris.push_back({ { a, d, c } }); // long diagonals: not Delaunay
    }
    const Itr itr = build(pts.size(), tris, pts, nullptr);
    RF_CHECK(!RF::is_delaunay(itr, itr.lengths()));
    std::size_t events = 0;
    const RF::Parameterization_result p = run_with_flips(itr, RF::make_free_boundary_target(itr), true, events);
    RF_CHECK_MSG(p.status == Status::OK, "planar with flips: " + p.message);
    double umax = 0;
    for(double x : p.u) umax = std::max(umax, std::fabs(x));
    RF_CHECK_MSG(p.flow.flips > 0 && p.flow.iterations == 0 && umax == 0.0,
                 "planar with flips: Euclidean flips only, u = 0, " + std::to_string(p.flow.flips) + " flips");
    RF_CHECK_MSG(p.layout.injective && p.input_faces_flipped == 0, "planar with flips: the input faces keep their layout");
    double dx = 0; // the layout is the plane itself up to a rigid motion: compare distances
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
      const Index d = Itr::next(c);
      const P2 &a = pts[itr.input_vertex(itr.origin(c))], &b = pts[itr.input_vertex(itr.origin(d))];
      const double lin = std::hypot(a[0] - b[0], a[1] - b[1]);
      const double lout = std::hypot(p.input_corner_uv[c][0] - p.input_corner_uv[d][0], p.input_corner_uv[c][1] - p.input_corner_uv[d][1]);
      dx = std::max(dx, std::fabs(lin - lout) / lin);
    }
    RF_CHECK_MSG(dx <= 1e-12, "planar with flips: input edge lengths reproduced in the layout, " + std::to_string(dx));
  }
  // (c) sharp cones: the Delaunay triangulation of the flat cone metric holds the cone in a
  // self-folded triangle (angle below pi, one neighbour much closer than the others). Without
  // them the flow stops on a non-Delaunay edge; with them (the default) it converges, and the
  // layout cut through the cone's single edge is injective
  {
    RF::Polygon_soup soup;
    RF_CHECK(RF::IO::read_polygon_soup(RICCI_FLOW_DATA_DIR "/nefertiti.off", soup) == Status::OK);
    Itr itr;
    RF_CHECK(bool(RF::make_intrinsic_triangulation(soup, itr)));
    for(const std::pair<Index, double>& cone : { std::pair<Index, double>(150, 6.0), std::pair<Index, double>(175, 5.5) }) {
      const Index v = itr.input_vertex(cone.first) == cone.first ? cone.first : Itr::null(); // nefertiti uses every vertex
      RF_CHECK(v != Itr::null() && !itr.is_boundary_vertex(v));
      RF::Flow_target t = RF::make_free_boundary_target(itr);
      t.value[v] = cone.second;
      const std::string tag = "nefertiti cone " + std::to_string(cone.second) + " at " + std::to_string(cone.first);
      RF::Flow_settings s;
      s.flips = true;
      s.self_folded_triangles = false;
      const RF::Parameterization_result refused = RF::ricci_flow_parameterization(itr, t, s, RF::Flow_callbacks());
      RF_CHECK_MSG(refused.status == Status::TRIANGLE_INEQUALITY_VIOLATED, tag + " without self-folded triangles: fails cleanly, " + refused.message);
      std::size_t events = 0;
      const RF::Parameterization_result p = run_with_flips(itr, t, true, events);
      RF_CHECK_MSG(p.status == Status::OK, tag + ": " + p.message);
      RF_CHECK_MSG(p.triangulation.number_of_self_folded_faces() >= 1 && p.flow.self_folded_flips >= 1 && refused.flow.self_folded_flips == 0,
                   tag + ": the final triangulation has a self-folded face, " + std::to_string(p.flow.self_folded_flips) + " flips made one");
      RF_CHECK_MSG(p.cones.size() == 1 && !p.layout.per_vertex && p.layout.cut_edges >= 1, tag + ": the cone is cut");
      if(p) check_flipped_result(tag, itr, t, p, events);
    }
  }
  // (b) meshes on which the fixed triangulation fails and the flips succeed
  std::vector<std::pair<std::string, std::string> > meshes;
  const std::string dir = ricci_flow_test::shared_meshes();
  if(dir.empty()) ricci_flow_test::skip("flow with flips on corpus disks (shared corpus absent)");
  else for(const char* f : { "cgal_mannequin-devil.off", "igl_camelhead.off" }) meshes.emplace_back(f, dir + "/disk/" + f);
  for(const auto& m : meshes) {
    std::ifstream probe(m.second);
    if(!probe) { ricci_flow_test::skip(m.first); continue; }
    RF::Polygon_soup soup;
    RF_CHECK(RF::IO::read_polygon_soup(m.second, soup) == Status::OK);
    Itr itr;
    RF_CHECK(bool(RF::make_intrinsic_triangulation(soup, itr)));
    for(int bc = 0; bc < 2; ++bc) {
      const RF::Flow_target t = bc == 0 ? RF::make_free_boundary_target(itr) : RF::make_riemann_map_target(itr);
      const std::string tag = m.first + (bc == 0 ? " free boundary" : " Riemann map");
      std::size_t events = 0;
      const RF::Parameterization_result fixed = run_with_flips(itr, t, false, events);
      RF_CHECK_MSG(fixed.status == Status::TRIANGLE_INEQUALITY_VIOLATED && events == 0,
                   tag + " without flips: a clean TRIANGLE_INEQUALITY_VIOLATED, got " + RF::status_name(fixed.status));
      const RF::Parameterization_result p = run_with_flips(itr, t, true, events);
      RF_CHECK_MSG(p.status == Status::OK, tag + " with flips: " + p.message);
      if(p) check_flipped_result(tag, itr, t, p, events);
    }
  }
}

/// the double of a triangle (3 vertices, 2 faces, every vertex of degree 2): with cone curvatures
/// 2 pi - 2 alpha_i the flat metric is the double of the triangle of angles alpha_i (a
/// three-punctured sphere has one conformal structure), whatever the input lengths. With an
/// obtuse alpha_C its Delaunay triangulation is the loop CC around A and B (twice the height on
/// AB) and two self-folded faces; the lengths against the law of sines: BC / AC = sin alpha_A /
/// sin alpha_B, CC / AC = 2 sin alpha_A
static void test_flow_to_triangle_double()
{
  const double alpha[3] = { 0.3, 0.5, PI - 0.8 }; // A, B, C
  std::vector<std::array<std::size_t, 3> > tris = { { { 0, 1, 2 } }, { { 0, 2, 1 } } };
  Itr d;
  {
    // lengths of an acute input triangle: AB = 1.3, BC = 1, CA = 1.1 (halfedges 3f + k from corner k to k+1)
    const double AB = 1.3, BC = 1.0, CA = 1.1;
    std::vector<Index> origin = { 0, 1, 2, 0, 2, 1 }, twin = { 5, 4, 3, 2, 1, 0 }, iv = { 0, 1, 2 }, ifc = { 0, 1 };
    std::vector<double> hl = { AB, BC, CA, CA, BC, AB };
    RF_CHECK(d.assign(origin, twin, hl, iv, ifc, false) == Status::OK);
  }
  RF_CHECK(d.euler_characteristic() == 2 && d.number_of_boundary_loops() == 0);
  std::vector<double> k(3);
  for(int i = 0; i < 3; ++i) k[std::size_t(i)] = 2 * PI - 2 * alpha[i];
  for(int sf = 0; sf < 2; ++sf) {
    const RF::Flow_target t = RF::make_curvature_target(d, k);
    RF::Flow_settings s;
    s.flips = true;
    s.self_folded_triangles = sf != 0;
    std::vector<double> u;
    RF::Flow_geometry g;
    const RF::Flow_result r = RF::compute_ricci_flow(d, t, u, s, RF::Flow_callbacks(), nullptr, &g);
    const std::string tag = std::string("triangle double, self-folded ") + (sf ? "on" : "off");
    if(!sf) {
      RF_CHECK_MSG(r.status != Status::OK && r.message.find("self-folded") != std::string::npos,
                   tag + ": the flow stops, naming the refused loop: " + r.message);
      std::printf("  %s: %s\n", tag.c_str(), r.message.c_str());
      continue;
    }
    RF_CHECK_MSG(r.status == Status::OK && r.max_curvature_error <= 1e-10, tag + ": " + r.message);
    if(r.status != Status::OK) continue;
    const Itr& T = g.triangulation;
    RF_CHECK_MSG(T.number_of_self_folded_faces() == 2 && RF::is_delaunay(T, g.lengths) && connectivity_ok(T, tag),
                 tag + ": Delaunay, two self-folded faces, " + std::to_string(T.number_of_self_folded_faces()));
    double AC = -1, BC = -1, CC = -1;
    for(Index e = 0; e < Index(T.number_of_edges()); ++e) {
      const Index h = T.edge_halfedge(e);
      const Index a = std::min(T.origin(h), T.target(h)), b = std::max(T.origin(h), T.target(h));
      if(a == 0 && b == 2) AC = g.lengths[e];
      if(a == 1 && b == 2) BC = g.lengths[e];
      if(a == 2 && b == 2) CC = g.lengths[e];
    }
    const double e1 = std::fabs(BC / AC - std::sin(alpha[0]) / std::sin(alpha[1]));
    const double e2 = std::fabs(CC / AC - 2 * std::sin(alpha[0]));
    RF_CHECK_MSG(AC > 0 && BC > 0 && CC > 0 && e1 < 1e-12 && e2 < 1e-12,
                 tag + ": the law of sines, errors " + std::to_string(e1) + ", " + std::to_string(e2));
    std::printf("  %s: %zu Newton, %zu flips (%zu self-folded), law-of-sines errors %.1e %.1e\n", tag.c_str(), r.iterations, r.flips,
                r.self_folded_flips, e1, e2);
  }
}

/// intrinsic mollification: a disk with a collinear face (a boundary vertex exactly at the midpoint
/// of an edge) is refused by the input checks, breaks the flow when let through, and maps once
/// mollified: every edge grows by delta = eps (the worst corner has l_a + l_b - l_c = 0)
static void test_mollification()
{
  std::printf("intrinsic mollification\n");
  RF::Polygon_soup soup;
  soup.points.push_back({ { 0, 0, 0 } });
  const int m = 6;
  for(int k = 0; k < m; ++k) soup.points.push_back({ { std::cos(2 * M_PI * k / m), std::sin(2 * M_PI * k / m), 0 } });
  // b1 = (1, 0), b2 = (0, 1) and their midpoint, exact in binary: an exactly collinear face
  soup.points.push_back({ { 0.5, 0.5, 0 } });
  soup.points[1] = { { 1, 0, 0 } };
  soup.points[2] = { { 0, 1, 0 } };
  for(int k = 0; k < m; ++k) soup.polygons.push_back({ 0, std::size_t(1 + k), std::size_t(1 + (k + 1) % m) });
  soup.polygons.push_back({ 2, 1, 7 }); // collinear: 1 -> 7 -> 2 on the boundary
  Itr itr;
  RF_CHECK_MSG(RF::make_intrinsic_triangulation(soup, itr).status == Status::DEGENERATE_TRIANGLE, "a collinear face is refused by default");
  RF::Input_check_options opt;
  opt.allow_degenerate_triangles = true;
  RF_CHECK_MSG(bool(RF::make_intrinsic_triangulation(soup, itr, opt)), "accepted for mollification");
  const RF::Flow_target t = RF::make_free_boundary_target(itr);
  std::size_t events = 0;
  const RF::Parameterization_result none = run_with_flips(itr, t, false, events);
  RF_CHECK_MSG(none.status == Status::TRIANGLE_INEQUALITY_VIOLATED && none.flow.mollified_edges == 0,
               "without mollification or flips: TRIANGLE_INEQUALITY_VIOLATED, got " + std::string(RF::status_name(none.status)));
  // (here the flips alone remove the degenerate face: the Euclidean flip of the edge opposite its
  // straight angle gives two strict triangles)
  const RF::Parameterization_result flipped = run_with_flips(itr, t, true, events);
  RF_CHECK_MSG(flipped.status == Status::OK && flipped.flow.flips > 0 && all_faces_strict_triangles(flipped.triangulation, flipped.lengths),
               "flips alone: the degenerate face is flipped away, " + flipped.message);
  RF::Flow_settings s;
  s.flips = true;
  s.mollification = 1e-3;
  const RF::Parameterization_result p = RF::ricci_flow_parameterization(itr, t, s);
  RF_CHECK_MSG(p.status == Status::OK, "mollified: " + p.message);
  double mean = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) mean += itr.length(e);
  mean /= double(itr.number_of_edges());
  RF_CHECK_MSG(p.flow.mollified_edges == itr.number_of_edges(), "mollified: every edge changed");
  RF_CHECK_MSG(std::fabs(p.flow.mollification_delta - 1e-3 * mean) <= 1e-15 * mean,
               "mollified: delta = eps for an exactly collinear face, " + std::to_string(p.flow.mollification_delta));
  if(p) {
    RF_CHECK_MSG(all_faces_strict_triangles(p.triangulation, p.lengths) && p.layout.injective, "mollified: strict triangles, injective layout");
    RF_CHECK_MSG(p.flow.max_curvature_error <= 1e-10, "mollified: the flow converged");
  }
  RF::Flow_settings bad = s;
  bad.mollification = -1;
  std::vector<double> u;
  RF_CHECK(RF::compute_ricci_flow(itr, t, u, bad).status == Status::INVALID_PARAMETER);
}

// =============================================================================================
// (e) hyperbolic triangles (Flip_rule::HYPERBOLIC_PTOLEMY, Flip_rule::HYPERBOLIC)

typedef std::array<double, 3> H3; // a point of the hyperboloid x0^2 - x1^2 - x2^2 = 1, x0 > 0

static H3 from_klein(const P2& p)
{
  const double w = 1 / std::sqrt(1 - p[0] * p[0] - p[1] * p[1]);
  return { { w, w * p[0], w * p[1] } };
}
/// hyperbolic distance, 2 asinh(|X - Y| / 2) with the (spacelike) Minkowski norm of the chord
static double hdist(const H3& a, const H3& b)
{
  const double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  const double c2 = d1 * d1 + d2 * d2 - d0 * d0;
  return 2 * std::asinh(std::sqrt(std::max(0.0, c2)) / 2);
}

/// points in the Klein disk (radius 0.9, hyperbolic radius 1.47), triangulated by the Euclidean
/// Delaunay triangulation of their Klein coordinates (Klein geodesics are chords: a geodesic
/// triangulation of their hyperbolic convex hull), with hyperbolic lengths.
/// HYPERBOLIC flips to Delaunay: the metric is kept (every final edge is the geodesic between its
/// end points, so its length is their distance) and the result is the empty-circle triangulation
/// (independent oracle: every other point lies on the far side of the plane of each face in the
/// hyperboloid model, decided exactly on the lifted double coordinates). HYPERBOLIC_PTOLEMY:
/// equal to the isometric flip on quads inscribed in a hyperbolic circle, and commutes with
/// hyperbolic vertex scaling sinh(l/2) -> e^((u_i+u_j)/2) sinh(l/2)
static void test_hyperbolic()
{
  std::printf("hyperbolic flips\n");
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<P2> klein;
  while(klein.size() < 300) {
    const P2 p = { { 0.9 * U(rng), 0.9 * U(rng) } };
    if(p[0] * p[0] + p[1] * p[1] < 0.81) klein.push_back(p);
  }
  std::vector<std::pair<K::Point_2, std::size_t> > kp;
  for(std::size_t i = 0; i < klein.size(); ++i) kp.emplace_back(K::Point_2(klein[i][0], klein[i][1]), i);
  DT dt(kp.begin(), kp.end());
  std::vector<std::array<std::size_t, 3> > tris;
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    tris.push_back({ { f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() } });
  std::vector<H3> X;
  for(const P2& p : klein) X.push_back(from_klein(p));
  std::vector<double> hl(3 * tris.size());
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(int k = 0; k < 3; ++k) hl[3 * f + std::size_t(k)] = hdist(X[tris[f][std::size_t(k)]], X[tris[f][std::size_t((k + 1) % 3)]]);
  Itr t0;
  RF_CHECK(t0.build(klein.size(), tris, hl) == Status::OK);
  const bool euclid_delaunay = RF::is_delaunay(t0, t0.lengths());
  const bool hyp_delaunay0 = RF::is_delaunay(t0, t0.lengths(), RF::Flip_rule::HYPERBOLIC);
  Itr t = t0;
  std::vector<double> l = t0.lengths();
  const RF::Flip_result fr = RF::flip_to_delaunay(t, l, 0, RF::Flip_rule::HYPERBOLIC);
  RF_CHECK_MSG(fr.status == Status::OK && fr.flips > 0 && RF::is_delaunay(t, l, RF::Flip_rule::HYPERBOLIC) && !hyp_delaunay0,
               "hyperbolic: flipped to Delaunay, " + std::to_string(fr.flips) + " flips, " + fr.message);
  RF_CHECK(connectivity_ok(t, "hyperbolic") && t.euler_characteristic() == 1);
  double dmax = 0;
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    const double d = hdist(X[t.input_vertex(t.origin(h))], X[t.input_vertex(t.target(h))]);
    dmax = std::max(dmax, std::fabs(l[e] - d) / d);
  }
  RF_CHECK_MSG(dmax < 1e-12, "hyperbolic: isometric flips keep every edge a geodesic, rel. length error " + std::to_string(dmax));
  // the empty-circle oracle in the hyperboloid model
  typedef K::Point_3 P3;
  std::vector<P3> lift;
  for(const H3& x : X) lift.emplace_back(x[0], x[1], x[2]);
  const P3 origin(0, 0, 0);
  std::size_t violations = 0, checked = 0;
  for(Index f = 0; f < Index(t.number_of_faces()); ++f) {
    const P3& a = lift[t.input_vertex(t.origin(3 * f))];
    const P3& b = lift[t.input_vertex(t.origin(3 * f + 1))];
    const P3& c = lift[t.input_vertex(t.origin(3 * f + 2))];
    const CGAL::Orientation o = CGAL::orientation(a, b, c, origin);
    for(std::size_t v = 0; v < lift.size(); ++v) {
      const Index w = Index(v);
      if(w == t.input_vertex(t.origin(3 * f)) || w == t.input_vertex(t.origin(3 * f + 1)) || w == t.input_vertex(t.origin(3 * f + 2))) continue;
      ++checked;
      if(CGAL::orientation(a, b, c, lift[v]) == o) ++violations; // on the origin's side: inside the circumdisk
    }
  }
  // the Euclidean Delaunay triangulation of the Klein coordinates is not the hyperbolic one
  // (Klein circles are ellipses), and the Euclidean test on hyperbolic lengths is not the hyperbolic test
  Itr te = t0;
  std::vector<double> le = t0.lengths();
  RF::flip_to_delaunay(te, le, 0, RF::Flip_rule::EUCLIDEAN);
  std::size_t differ = 0;
  for(const auto& x : edge_set(t)) differ += edge_set(te).count(x) ? 0 : 1;
  RF_CHECK_MSG(violations == 0 && checked > 0, "hyperbolic: every face's circumdisk is empty (hyperboloid side test), " +
               std::to_string(violations) + " of " + std::to_string(checked));
  RF_CHECK_MSG(differ > 0, "hyperbolic: the hyperbolic Delaunay triangulation differs from the Euclidean one of the same lengths");
  std::printf("  %zu points: %zu hyperbolic flips from the Klein Delaunay triangulation (Euclidean test there: %s), "
              "length error %.1e, %zu empty-circle checks, %zu edges differ from the Euclidean test's triangulation\n",
              klein.size(), fr.flips, euclid_delaunay ? "Delaunay" : "not Delaunay", dmax, checked, differ);

  // HYPERBOLIC_PTOLEMY on cyclic quads: four points on a hyperbolic circle (centre c, radius r)
  double cyc = 0;
  for(int trial = 0; trial < 200; ++trial) {
    const double r = 0.2 + 1.5 * (0.5 + 0.5 * U(rng));
    double ang[4] = { 0, 0, 0, 0 };
    for(double& a : ang) a = 3.14159265358979 * (1 + U(rng));
    std::sort(ang, ang + 4);
    // the circle about the hyperboloid's apex (every circle is one, up to an isometry)
    std::vector<H3> c4;
    for(double a : ang) c4.push_back({ { std::cosh(r), std::sinh(r) * std::cos(a), std::sinh(r) * std::sin(a) } });
    // quad (i, l, j, k) counter-clockwise: i = c4[0], l = c4[1], j = c4[2], k = c4[3]
    const H3 &I = c4[0], &L = c4[1], &J = c4[2], &Kp = c4[3];
    std::vector<std::array<std::size_t, 3> > qt = { { { 0, 1, 2 } }, { { 1, 0, 3 } } }; // (i, j, k), (j, i, l)
    const H3* P[4] = { &I, &J, &Kp, &L };
    std::vector<double> ql(6);
    for(std::size_t f = 0; f < 2; ++f)
      for(int k = 0; k < 3; ++k) ql[3 * f + std::size_t(k)] = hdist(*P[qt[f][std::size_t(k)]], *P[qt[f][std::size_t((k + 1) % 3)]]);
    Itr q;
    if(q.build(4, qt, ql) != Status::OK) { RF_CHECK(false); break; }
    const Index e = [&]() { for(Index x = 0; x < 5; ++x) if(!q.is_boundary_edge(x)) return x; return Index(0); }();
    Itr q1 = q, q2 = q;
    std::vector<double> l1 = q.lengths(), l2 = q.lengths();
    if(!RF::flip_edge(q1, l1, e, RF::Flip_rule::HYPERBOLIC_PTOLEMY) || !RF::flip_edge(q2, l2, e, RF::Flip_rule::HYPERBOLIC)) { RF_CHECK(false); break; }
    const double exact = hdist(Kp, L);
    cyc = std::max(cyc, std::max(std::fabs(l1[e] - exact), std::fabs(l2[e] - exact)) / exact);
  }
  RF_CHECK_MSG(cyc < 1e-11, "hyperbolic: on inscribed quads the Ptolemy and isometric flips agree with the distance, " + std::to_string(cyc));
  // HYPERBOLIC_PTOLEMY commutes with hyperbolic vertex scaling
  {
    Itr a = t0, b = t0;
    std::vector<double> la = t0.lengths();
    std::vector<double> u(t0.number_of_vertices());
    for(double& x : u) x = 0.5 * U(rng);
    auto scaled = [&](const Itr& tr, const std::vector<double>& len) {
      std::vector<double> out(len.size());
      for(Index e = 0; e < Index(len.size()); ++e) {
        const Index h = tr.edge_halfedge(e);
        out[e] = 2 * std::asinh(std::exp(0.5 * (u[tr.origin(h)] + u[tr.target(h)])) * std::sinh(0.5 * len[e]));
      }
      return out;
    };
    std::vector<double> lb = scaled(b, b.lengths());
    std::uniform_int_distribution<Index> pick(0, Index(t0.number_of_edges() - 1));
    std::size_t done = 0;
    for(int it = 0; it < 2000; ++it) {
      const Index e = pick(rng);
      Itr a2 = a;
      std::vector<double> la2 = la;
      if(!RF::flip_edge(a2, la2, e, RF::Flip_rule::HYPERBOLIC_PTOLEMY)) continue;
      RF_CHECK(RF::flip_edge(b, lb, e, RF::Flip_rule::HYPERBOLIC_PTOLEMY));
      a = a2; la = la2; ++done;
    }
    const std::vector<double> la_scaled = scaled(a, la);
    double d = 0;
    for(Index e = 0; e < Index(la.size()); ++e) d = std::max(d, std::fabs(la_scaled[e] - lb[e]) / lb[e]);
    RF_CHECK_MSG(done > 500 && d < 1e-11, "hyperbolic Ptolemy flips commute with hyperbolic vertex scaling, " + std::to_string(d) +
                 " after " + std::to_string(done) + " flips");
    std::printf("  inscribed quads: Ptolemy = isometric = distance to %.1e; %zu Ptolemy flips commute with vertex scaling to %.1e\n", cyc, done, d);
  }
  // the isometric flips refuse a quad that is not convex (reflex at j: kl passes beyond j), in the
  // plane and in the hyperbolic plane (the same quad in the Klein disk, scaled by 0.3)
  for(int hyp = 0; hyp < 2; ++hyp) {
    const double sc = hyp ? 0.3 : 1.0;
    const std::vector<P2> pts = { { { 0, 0 } }, { { sc, 0 } }, { { 1.5 * sc, sc } }, { { 1.5 * sc, -0.2 * sc } } }; // i, j, k, l
    const std::vector<std::array<std::size_t, 3> > qt = { { { 0, 1, 2 } }, { { 1, 0, 3 } } };
    std::vector<double> ql(6);
    for(std::size_t f = 0; f < 2; ++f)
      for(int k = 0; k < 3; ++k) {
        const P2 &a = pts[qt[f][std::size_t(k)]], &b = pts[qt[f][std::size_t((k + 1) % 3)]];
        ql[3 * f + std::size_t(k)] = hyp ? hdist(from_klein(a), from_klein(b)) : dist(a, b);
      }
    Itr q;
    RF_CHECK(q.build(4, qt, ql) == Status::OK);
    Index e = 0;
    while(q.is_boundary_edge(e)) ++e;
    std::vector<double> lq = q.lengths();
    const std::vector<double> before = lq;
    const RF::Flip_rule rule = hyp ? RF::Flip_rule::HYPERBOLIC : RF::Flip_rule::EUCLIDEAN;
    RF_CHECK_MSG(!RF::flip_edge(q, lq, e, rule) && lq == before && !q.has_flips(),
                 std::string(hyp ? "hyperbolic" : "Euclidean") + " isometric flip of a reflex quad is refused");
  }
}

int main()
{
  const auto t0 = std::chrono::steady_clock::now();
  test_predicate();
  test_flip_edge();
  test_self_folded_delaunay();
  test_planar();
  test_constrained();
  test_parameters();
  test_corpus();
  test_flow_with_flips();
  test_flow_to_triangle_double();
  test_hyperbolic();
  test_mollification();
  std::cout << "time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  return ricci_flow_test::finish();
}
