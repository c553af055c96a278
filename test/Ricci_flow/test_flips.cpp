// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of intrinsic edge flips (flip_to_delaunay.h, Intrinsic_triangulation::flip_edge):
//  (a) the exact Delaunay predicate against the angle-sum criterion, on exact and near ties,
//      and on lengths that violate a triangle inequality (lambda-length form); the length-based
//      triangle predicate (internal/exact_predicates.h) against an exact evaluation of its own;
//      both again on binary128 lengths (internal/extended_precision.h, the tests of
//      Precision::QUAD), against exact integers and rationals;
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
// The corpus meshes of (c) and of the flows are the corpus part (`--part corpus`).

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

#include <boost/multiprecision/cpp_int.hpp>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cfloat>
#include <cmath>
#include <iostream>
#include <limits>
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
// (a') the length-based triangle predicate (internal/exact_predicates.h), which the checks of
// this suite use as an oracle: sign_of_sixteen_area_squared(a, b, c) and
// is_valid_euclidean_triangle(a, b, c), against an independent exact evaluation

typedef boost::multiprecision::cpp_int Zint;
typedef boost::multiprecision::cpp_rational Qrat;

/// a finite double as an exact rational, built from its significand and exponent (frexp): no
/// library conversion of doubles is involved (the header converts with CGAL::Gmpq)
static Qrat exact_rational(double x)
{
  if(x == 0) return Qrat(0);
  int e = 0;
  const double m = std::frexp(x, &e);                        // x = m 2^e, 0.5 <= |m| < 1
  const long long M = static_cast<long long>(std::ldexp(m, 53)); // an integer of 53 bits, exactly
  Qrat r = Qrat(Zint(M));
  const int s = e - 53;
  if(s > 0) r *= Qrat(Zint(1) << s);
  else if(s < 0) r /= Qrat(Zint(1) << (-s));
  return r;
}

/// the sign of 16 A^2 by Heron's factorisation (a+b+c)(-a+b+c)(a-b+c)(a+b-c) on the exact
/// rationals of the lengths (the header evaluates 2(xy+yz+zx) - (x^2+y^2+z^2) on the squares;
/// the two polynomials are equal for all real a, b, c, negative ones included)
static int heron_sign(double a, double b, double c)
{
  const Qrat A = exact_rational(a), B = exact_rational(b), C = exact_rational(c);
  const Qrat p = (A + B + C) * (B + C - A) * (C + A - B) * (A + B - C);
  return p > 0 ? 1 : (p < 0 ? -1 : 0);
}

/// a non-degenerate Euclidean triangle: finite positive lengths with the three strict triangle
/// inequalities, compared exactly
static bool exact_strict_triangle(double a, double b, double c)
{
  if(!(std::isfinite(a) && std::isfinite(b) && std::isfinite(c))) return false;
  if(!(a > 0 && b > 0 && c > 0)) return false;
  const Qrat A = exact_rational(a), B = exact_rational(b), C = exact_rational(c);
  return A < B + C && B < C + A && C < A + B;
}

static void test_triangle_predicate()
{
  using RF::internal::is_valid_euclidean_triangle;
  using RF::internal::sign_of_sixteen_area_squared;
  std::size_t cases = 0, sign_mismatch = 0, valid_mismatch = 0, oracle_mismatch = 0;
  std::string first_failure;
  // one case, all six orders of its lengths: both functions against both oracles (the sign is
  // only asked of finite lengths: is_valid_euclidean_triangle tests finiteness before it)
  auto check_case = [&](double a, double b, double c, int expected_sign, int expected_valid) {
    const double l[3] = { a, b, c };
    const int perm[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
    for(const auto& p : perm) {
      const double x = l[p[0]], y = l[p[1]], z = l[p[2]];
      ++cases;
      const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
      const bool valid = is_valid_euclidean_triangle(x, y, z), oracle_valid = exact_strict_triangle(x, y, z);
      char buf[160];
      std::snprintf(buf, sizeof buf, "(%.17g, %.17g, %.17g)", x, y, z);
      if(valid != oracle_valid) { ++valid_mismatch; if(first_failure.empty()) first_failure = std::string("valid ") + buf; }
      if(expected_valid >= 0 && oracle_valid != (expected_valid != 0)) { ++oracle_mismatch; if(first_failure.empty()) first_failure = std::string("oracle valid ") + buf; }
      if(!finite) continue;
      const int sign = int(sign_of_sixteen_area_squared(x, y, z)), oracle_sign = heron_sign(x, y, z);
      if(sign != oracle_sign) { ++sign_mismatch; if(first_failure.empty()) first_failure = std::string("sign ") + buf; }
      if(expected_sign != 2 && oracle_sign != expected_sign) { ++oracle_mismatch; if(first_failure.empty()) first_failure = std::string("oracle sign ") + buf; }
      // for positive lengths the predicate is the sign: valid iff POSITIVE
      if(x > 0 && y > 0 && z > 0 && valid != (sign > 0)) { ++valid_mismatch; if(first_failure.empty()) first_failure = std::string("valid vs sign ") + buf; }
    }
  };
  const int ANY = 2, UNKNOWN = -1;
  // exact cases, the expected outcome stated (and the oracles checked against it)
  check_case(3, 4, 5, 1, 1);
  check_case(1, 1, 1, 1, 1);
  check_case(1, 2, 3, 0, 0);          // a + b = c exactly: degenerate, 16 A^2 = 0
  check_case(0.5, 0.25, 0.75, 0, 0);
  check_case(1, 1, 2, 0, 0);
  check_case(1, 3, 2.5, 1, 1);
  check_case(1, 1, 2.5, -1, 0);       // c > a + b
  // 0.1 + 0.2 rounds up: the double c = fl(0.1 + 0.2) is longer than the exact sum of the
  // doubles 0.1 and 0.2, a violated triangle inequality that a floating-point test calls degenerate
  check_case(0.1, 0.2, 0.1 + 0.2, -1, 0);
  // one ulp either way from an exactly representable degenerate triangle, at several magnitudes
  // (2^k scales exactly; 2^600 squared overflows, 2^-600 squared underflows to zero, and 2^-1070
  // is subnormal: the interval filter cannot decide, the exact fallback must)
  for(int k : { -1070, -600, -300, 0, 300, 600, 1000 }) {
    const double s = std::ldexp(1.0, k);
    const double a = 1 * s, b = 2 * s, c = 3 * s; // a + b = c exactly
    check_case(a, b, c, 0, 0);
    check_case(a, b, std::nextafter(c, HUGE_VAL), -1, 0); // c above a + b
    check_case(a, b, std::nextafter(c, 0.0), 1, 1);       // c below a + b: a sliver
    check_case(std::nextafter(a, HUGE_VAL), b, c, 1, 1);   // a longer: a + b > c
    check_case(std::nextafter(a, 0.0), b, c, -1, 0);
    check_case(3 * s, 4 * s, 5 * s, 1, 1);
    check_case(1 * s, 1 * s, 2.5 * s, -1, 0);
  }
  // the largest and the smallest doubles
  check_case(DBL_MAX / 2, DBL_MAX / 2, DBL_MAX, 0, 0);
  check_case(DBL_MAX / 2, DBL_MAX / 2, std::nextafter(DBL_MAX, 0.0), 1, 1);
  check_case(DBL_MAX, DBL_MAX, DBL_MAX, 1, 1);
  const double dmin = std::numeric_limits<double>::denorm_min();
  check_case(dmin, dmin, 2 * dmin, 0, 0);
  check_case(dmin, dmin, dmin, 1, 1);
  check_case(dmin, dmin, 3 * dmin, -1, 0);
  check_case(dmin, 1, 1, 1, 1);                          // a needle of width 2^-1074
  check_case(dmin, 1, std::nextafter(1.0, 2.0), -1, 0);  // 1 + 2^-52 > 1 + 2^-1074
  check_case(1e-300, 1e300, 1e300, 1, 1);
  check_case(1e-300, 1e300, std::nextafter(1e300, HUGE_VAL), -1, 0); // an ulp of 1e300 is far above 1e-300
  // zero, negative and non-finite lengths: never a valid triangle; the sign of 16 A^2 follows
  // the polynomial (zero lengths give 0 or a negative value, the signs of the lengths do not matter)
  check_case(0, 1, 1, 0, 0);
  check_case(0, 0, 0, 0, 0);
  check_case(0, 1, 2, -1, 0);
  check_case(-3, 4, 5, 1, 0);
  check_case(-1, -1, -1, 1, 0);
  check_case(-1, 2, 3, 0, 0);         // the squares of (1, 2, 3)
  check_case(-1, 2, 4, -1, 0);
  check_case(-0.0, 1, 1, 0, 0);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for(double bad : { inf, -inf, nan })
    for(const std::array<double, 2>& rest : { std::array<double, 2>{ { 1, 1 } }, std::array<double, 2>{ { 1e308, 1e308 } },
                                              std::array<double, 2>{ { 3, 4 } } })
      check_case(bad, rest[0], rest[1], ANY, 0);
  check_case(inf, inf, inf, ANY, 0);
  check_case(nan, nan, nan, ANY, 0);
  const std::size_t exact_cases = cases;

  // random near-degenerate triples at random magnitudes: c within a few ulps of fl(a + b) (the
  // long side) or of fl(a - b) (the short side), and around the header's fast-accept margin
  // (relative slack 1e-10); the oracles decide, about as many valid as not
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> mant(1, 2);
  std::uniform_int_distribution<int> expo(-1060, 1010), spread(-60, 0), ulps(-4, 4), kind(0, 3);
  std::size_t valid_drawn = 0, drawn = 0;
  for(int it = 0; it < 20000; ++it) {
    const int ea = expo(rng);
    const double a = std::ldexp(mant(rng), ea), b = std::ldexp(mant(rng), ea + spread(rng));
    double c = 0;
    switch(kind(rng)) {
    case 0: c = a + b; break;
    case 1: c = a - b; break;
    case 2: c = (a + b) * (1 - 1e-10); break;
    default: c = (a + b) * (1 - 2e-16 * double(ulps(rng))); break;
    }
    const int u = ulps(rng);
    for(int s = 0; s < std::abs(u); ++s) c = std::nextafter(c, u > 0 ? HUGE_VAL : 0.0);
    if(!(c > 0) || !std::isfinite(c)) continue;
    ++drawn;
    valid_drawn += exact_strict_triangle(a, b, c);
    check_case(a, b, c, ANY, UNKNOWN);
  }
  std::printf("  %zu exact cases and %zu random near-degenerate triples (%zu valid), each in its 6 orders: %zu sign and %zu validity "
              "mismatches, %zu oracle mismatches with the stated outcome\n", exact_cases / 6, drawn, valid_drawn, sign_mismatch,
              valid_mismatch, oracle_mismatch);
  RF_CHECK_MSG(sign_mismatch == 0, "sign_of_sixteen_area_squared agrees with Heron's product on exact rationals, first failure " + first_failure);
  RF_CHECK_MSG(valid_mismatch == 0, "is_valid_euclidean_triangle agrees with the exact strict inequalities, first failure " + first_failure);
  RF_CHECK_MSG(oracle_mismatch == 0, "the oracles give the stated outcome of every exact case, first failure " + first_failure);
  // both outcomes are drawn in numbers (c is put on either side of a degenerate triangle with
  // equal probability, so each outcome is about half of the draws; a quarter is a safe floor)
  RF_CHECK_MSG(valid_drawn > drawn / 4 && drawn - valid_drawn > drawn / 4,
               "near-degenerate draws on both sides: " + std::to_string(valid_drawn) + " valid of " + std::to_string(drawn));
}

// =============================================================================================
// (a'') the binary128 triangle predicate (internal/extended_precision.h:
// is_valid_euclidean_triangle on Quad, the face test of Precision::QUAD), against exact integers

/// The binary128 test has its own fast accept (relative margin 1e-28) before the exact decision.
/// The lengths are integers below 2^112 times a power of two (exact in binary128, 113-bit
/// significand, and inside the predicate's range [1e-280, 1e280]), so the oracle is exact integer
/// arithmetic, independent of the header's conversion to rationals: a, b of about 100 bits and
/// c = a + b + d (the long side) or c = a - b + d (the short side), |d| <= 3, so that the margin
/// of the decisive inequality (|d| against lengths of about 2^99, near 1e-30 relative) is far
/// inside the fast accept's slack, and the exact part decides. The outcome is stated: with c = a + b + d the
/// triangle is valid iff d < 0, with c = a - b + d iff d > 0; each case in its 6 orders.
static void test_triangle_predicate_binary128()
{
  typedef RF::internal::Quad Quad;
  typedef boost::multiprecision::cpp_int Zint;
  using RF::internal::is_valid_euclidean_triangle;
  std::mt19937_64 rng(128);
  std::uniform_int_distribution<int> expo(-700, 700), delta(-3, 3), side(0, 1);
  std::size_t cases = 0, mismatches = 0, valid_cases = 0;
  std::string first_failure;
  auto quad_of = [](const Zint& n, int k) { return boost::multiprecision::ldexp(Quad(n), k); }; // exact: n < 2^112
  for(int it = 0; it < 4000; ++it) {
    Zint a = (Zint(rng()) << 36) | Zint(rng() >> 28), b = (Zint(rng()) << 30) | Zint(rng() >> 34); // ~100 and ~94 bits
    if(side(rng) == 0 && it % 4 == 0) b = a - Zint(rng() >> 40); // b close to a: a long needle
    if(b > a) std::swap(a, b);
    const bool long_side = side(rng) == 0;
    const int d = delta(rng);
    const Zint c = long_side ? Zint(a + b + d) : Zint(a - b + d);
    if(c <= 0) continue;
    const bool expected = long_side ? d < 0 : d > 0;
    // the oracle on the integers: the three strict inequalities
    const bool oracle = a < b + c && b < c + a && c < a + b;
    const int k = expo(rng);
    const Quad l[3] = { quad_of(a, k), quad_of(b, k), quad_of(c, k) };
    const int perm[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
    for(const auto& p : perm) {
      ++cases;
      const bool valid = is_valid_euclidean_triangle(l[p[0]], l[p[1]], l[p[2]]);
      valid_cases += valid;
      if(valid != oracle || oracle != expected) {
        ++mismatches;
        if(first_failure.empty())
          first_failure = (long_side ? "c = a + b + " : "c = a - b + ") + std::to_string(d) + " at 2^" + std::to_string(k) + ": " +
                          (valid ? "valid" : "invalid") + (oracle ? ", oracle valid" : ", oracle invalid");
      }
    }
  }
  // exactly representable stated cases at several magnitudes: (3, 4, 5), degenerate (1, 2, 3),
  // and one unit of 2^-112 relative either way from the degenerate (2^111, 2^111 - 1, 2^112 - 1)
  for(int k : { -900, -300, 0, 300, 800 }) {
    const Zint t = Zint(1) << 111;
    const struct { Zint a, b, c; bool valid; } s[] = {
      { 3, 4, 5, true }, { 1, 2, 3, false }, { 1, 1, 3, false }, { t, t - 1, 2 * t - 1, false }, { t, t - 1, 2 * t - 2, true },
      { t, t, 2 * t - 1, true }, { t, t - 2, 2 * t - 1, false } };
    for(const auto& x : s) {
      const Quad l[3] = { quad_of(x.a, k), quad_of(x.b, k), quad_of(x.c, k) };
      const int perm[3][3] = { { 0, 1, 2 }, { 1, 2, 0 }, { 2, 0, 1 } };
      for(const auto& p : perm) {
        ++cases;
        if(is_valid_euclidean_triangle(l[p[0]], l[p[1]], l[p[2]]) != x.valid) {
          ++mismatches;
          if(first_failure.empty()) first_failure = "stated case at 2^" + std::to_string(k) + (x.valid ? " (valid)" : " (invalid)");
        }
      }
    }
  }
  std::printf("  %zu binary128 triples (%zu valid): %zu mismatches with the integer oracle\n", cases, valid_cases, mismatches);
  RF_CHECK_MSG(mismatches == 0, "binary128 is_valid_euclidean_triangle agrees with the exact integer inequalities, first failure " + first_failure);
  RF_CHECK_MSG(valid_cases > cases / 4 && cases - valid_cases > cases / 4, "both outcomes drawn: " + std::to_string(valid_cases) + " of " + std::to_string(cases));
}

/// the exact rational value of a finite binary128 number, from its significand and exponent
/// (frexp: an integer of 113 bits times a power of two); no library conversion to rationals
static boost::multiprecision::cpp_rational exact_rational_quad(const RF::internal::Quad& x)
{
  typedef boost::multiprecision::cpp_int Zint;
  typedef boost::multiprecision::cpp_rational Qrat;
  if(x == 0) return Qrat(0);
  int e = 0;
  const RF::internal::Quad m = boost::multiprecision::frexp(x, &e); // x = m 2^e, 0.5 <= |m| < 1
  Qrat r = Qrat(boost::multiprecision::ldexp(m, 113).convert_to<Zint>()); // an integer of 113 bits, exactly
  const int s = e - 113;
  if(s > 0) r *= Qrat(Zint(1) << s);
  else if(s < 0) r /= Qrat(Zint(1) << (-s));
  return r;
}

/// The binary128 Delaunay test (internal/extended_precision.h: delaunay_sign on Quad, the test of
/// the Precision::QUAD flips) has its own filter (the double expression in binary128 with a bound
/// of 10 ulps) before the rational stage it shares with the double test. Against the sign of
/// X sqrt(q) + Y sqrt(p) decided on the exact rationals of the binary128 lengths by squaring
/// (as gmpq_delaunay_sign, in boost's rationals): random quads of any positive lengths (most
/// decided by the filter, triangle inequalities violated included), cyclic quads computed in
/// binary128 and moved by up to 3 units of their last place (near ties, where the filter must
/// hand over), and exact ties at several magnitudes.
static void test_predicate_binary128()
{
  typedef RF::internal::Quad Quad;
  typedef boost::multiprecision::cpp_rational Qrat;
  auto oracle = [](const Quad l[5]) {
    Qrat s[5];
    for(int k = 0; k < 5; ++k) { const Qrat r = exact_rational_quad(l[k]); s[k] = r * r; }
    const Qrat X = s[0] + s[1] - s[4], Y = s[2] + s[3] - s[4], p = s[0] * s[1], q = s[2] * s[3];
    const int sa = X > 0 ? 1 : (X < 0 ? -1 : 0), sb = Y > 0 ? 1 : (Y < 0 ? -1 : 0);
    const Qrat A2 = X * X * q, B2 = Y * Y * p;
    if(A2 == B2) return (sa == sb) ? sa : 0;
    return (A2 > B2) ? sa : sb;
  };
  std::mt19937_64 rng(1282);
  std::uniform_real_distribution<double> lg(-1.5, 1.5), ang(0, 2 * PI);
  std::uniform_int_distribution<int> ulps(-3, 3), which(0, 4);
  std::size_t total = 0, mismatches = 0, signs[3] = { 0, 0, 0 };
  auto check = [&](const Quad l[5]) {
    const int ex = oracle(l), sg = int(RF::internal::delaunay_sign(l[0], l[1], l[2], l[3], l[4]));
    ++total;
    ++signs[ex + 1];
    if(sg != ex) ++mismatches;
  };
  for(int it = 0; it < 3000; ++it) { // any positive lengths: the filter decides almost all
    Quad l[5];
    for(Quad& x : l) x = exp(Quad(lg(rng)));
    check(l);
  }
  for(int it = 0; it < 3000; ++it) { // a cyclic quad i, l, j, k on the unit circle, in binary128, then a few ulps off
    double t[4];
    for(double& a : t) a = ang(rng);
    std::sort(t, t + 4);
    Quad x[4], y[4];
    for(int k = 0; k < 4; ++k) { x[k] = cos(Quad(t[k])); y[k] = sin(Quad(t[k])); }
    auto d = [&](int a, int b) { return Quad(sqrt(Quad((x[a] - x[b]) * (x[a] - x[b]) + (y[a] - y[b]) * (y[a] - y[b])))); };
    Quad l[5] = { d(0, 3), d(2, 3), d(0, 1), d(2, 1), d(0, 2) }; // ik, jk, il, jl, ij with i, l, j, k = 0, 1, 2, 3
    const int w = which(rng), u = ulps(rng);
    int e = 0;
    boost::multiprecision::frexp(l[w], &e);
    l[w] += Quad(u) * boost::multiprecision::ldexp(Quad(1), e - 113); // u units in the last place
    check(l);
  }
  for(int k : { -800, -200, 0, 200, 800 }) { // exact ties (X = Y = 0, and X = -504 < 0 < Y = 1800 with X^2 q = Y^2 p)
    const double s1[5] = { 3, 4, 4, 3, 5 }, s2[5] = { 30, 14, 50, 30, 40 };
    Quad l1[5], l2[5];
    for(int m = 0; m < 5; ++m) { l1[m] = boost::multiprecision::ldexp(Quad(s1[m]), k); l2[m] = boost::multiprecision::ldexp(Quad(s2[m]), k); }
    check(l1); check(l2);
    RF_CHECK(RF::internal::delaunay_sign(l2[0], l2[1], l2[2], l2[3], l2[4]) == CGAL::ZERO);
  }
  std::printf("  binary128: %zu quads (%zu negative, %zu ties, %zu positive), %zu disagreements with the exact rationals\n", total,
              signs[0], signs[1], signs[2], mismatches);
  RF_CHECK_MSG(mismatches == 0, std::to_string(mismatches) + " binary128 Delaunay signs differ from the exact rational evaluation");
  RF_CHECK(signs[0] > 500 && signs[2] > 500 && signs[1] >= 10); // both signs and exact ties occur
}

static void test_binary128_predicates()
{
  test_triangle_predicate_binary128();
  test_predicate_binary128();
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
  int done = 0, refused_boundary = 0, refused_one_face = 0, refused_degree = 0, mispredicted = 0, degree_ok = 0, attempts = 0;
  std::size_t interior_edges = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) interior_edges += !itr.is_boundary_edge(e);
  bool ok = true;
  for(int it = 0; it < 3000 && ok; ++it) {
    const Index e = pick(rng);
    std::vector<int> deg(itr.number_of_vertices(), 0); // edge ends per vertex (outgoing halfedges; a boundary vertex has one more edge)
    for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) ++deg[itr.origin(h)];
    const Index h = itr.edge_halfedge(e);
    const Index i = itr.origin(h), j = itr.target(h), k = itr.apex(h);
    const Index l = itr.is_boundary_halfedge(h) ? Itr::null() : itr.apex(itr.twin(h));
    // the outcome flip_edge()'s contract gives, derived here from the connectivity alone: refused
    // for a boundary edge, for the edge inside a self-folded face (both halfedges in one face),
    // and, without self-folded triangles, when an end point is an interior vertex of degree 2
    // (the flip would leave it with a single edge, inside a loop)
    const bool boundary = itr.is_boundary_halfedge(h);
    const bool one_face = !boundary && Itr::face(h) == Itr::face(itr.twin(h));
    const bool degree2 = !boundary && i != j && ((!itr.is_boundary_vertex(i) && deg[i] == 2) || (!itr.is_boundary_vertex(j) && deg[j] == 2));
    const bool expect_flip = !boundary && !one_face && !(degree2 && !itr.self_folded_triangles());
    const Itr before = itr;
    ++attempts;
    const bool flipped = itr.flip_edge(e);
    if(flipped != expect_flip) ++mispredicted;
    if(!flipped) {
      if(boundary) ++refused_boundary; else if(one_face) ++refused_one_face; else ++refused_degree;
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
  RF_CHECK_MSG(mispredicted == 0, name + ": every attempt flipped or was refused as the contract says, " + std::to_string(mispredicted) +
               " did not (" + std::to_string(done) + " flips; refused: " + std::to_string(refused_boundary) + " boundary, " +
               std::to_string(refused_one_face) + " inside a self-folded face, " + std::to_string(refused_degree) + " at a vertex of degree 2)");
  RF_CHECK_MSG(degree_ok == done, name + ": " + std::to_string(done) + " flips, degrees i,j -1 and k,l +1 in " + std::to_string(degree_ok));
  // the checks are about flips, not refusals: a uniform pick is an interior edge with probability
  // interior_edges / edges (86% on the grid disk, all on the torus), and the refusals of interior
  // edges (a vertex of degree 2, counted above) must not take more than half of those picks
  RF_CHECK_MSG(double(done) >= 0.5 * double(attempts) * double(interior_edges) / double(itr.number_of_edges()),
               name + ": at least half of the interior picks flip, " + std::to_string(done) + " of " + std::to_string(attempts) + " attempts");
  std::printf("  %s: %d attempts, %d flips; refused %d boundary, %d inside a self-folded face, %d at a vertex of degree 2\n", name.c_str(),
              attempts, done, refused_boundary, refused_one_face, refused_degree);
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
/// 500-digit implementation of scripts/analysis/zigzag_strip_crowding.py, whose `--check` (ctest
/// analysis_zigzag_strip_crowding) asserts the figures used here: for h = 0.03 no flip (the apex
/// angles are acute, the double is Delaunay); for h = 0.01 and 1e-3, 40 flips to a Delaunay
/// triangulation with two self-folded faces (one at each end of the strip), the same in two flip
/// orders (the Delaunay triangulation of the metric is unique, and so is the count here)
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
    RF_CHECK_LE(d, 1e-12); // Euclidean flips keep every cone angle (the manual's figure, RFFlipsFlow)
    const std::size_t folded = on.number_of_self_folded_faces();
    // the figures that scripts/analysis/zigzag_strip_crowding.py --check asserts for these heights
    const std::size_t script_flips = h >= 0.03 ? 0 : 40, script_folded = h >= 0.03 ? 0 : 2;
    RF_CHECK_MSG(r_on.flips == script_flips && folded == script_folded,
                 name + ": " + std::to_string(script_flips) + " flips and " + std::to_string(script_folded) +
                 " self-folded faces, as the 500-digit script finds: " + std::to_string(r_on.flips) + ", " + std::to_string(folded));
    if(h >= 0.03) { // acute apices: the double is Delaunay already, with or without self-folded triangles
      RF_CHECK(r_off.status == Status::OK && r_off.flips == 0);
    } else {
      RF_CHECK_MSG(r_off.status == Status::NOT_CONVERGED && r_off.message.find("self-folded") != std::string::npos,
                   name + ": without them the flips stop with a message, " + r_off.message);
    }
    std::printf("  %s: %zu Euclidean flips, %zu self-folded faces, cone angles kept to %.1e; without them: %s\n", name.c_str(),
                r_on.flips, folded, d, RF::status_name(r_off.status));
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
    // (flips > 100 of 300 picks: 96 of the 7 x 7 grid's 120 edges are interior, and a Ptolemy flip
    // of an interior edge is refused only at a vertex of degree 2)
    RF_CHECK_MSG(same && flips > 100 && worst < 1e-12, "Ptolemy flips commute with vertex scaling, rel. error " + std::to_string(worst) +
                 ", " + std::to_string(flips) + " flips");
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

/// the corpus disks on which the flow fails without flips (section "corpus flow with flips"):
/// flip_to_delaunay with both rules, the metric kept by the Euclidean flips, the flip cap
static void test_corpus()
{
  for(const std::string name : { "cgal_mannequin-devil.off", "igl_camelhead.off" }) {
    const std::string path = ricci_flow_test::corpus_path("disk/" + name);
    RF::Polygon_soup soup;
    std::string detail;
    const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
    RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + detail);
    if(rs != Status::OK) continue;
    Itr itr;
    const RF::Input_report rep = RF::make_intrinsic_triangulation(soup, itr);
    RF_CHECK_MSG(bool(rep), rep.message);
    if(!rep) continue;
    const std::vector<double> len0 = itr.lengths();
    std::vector<long double> s0, s1;
    RF_CHECK(angle_sums(itr, len0, s0));
    // not Delaunay as given: the flow without flips stops on both (TRIANGLE_INEQUALITY_VIOLATED,
    // section "corpus flow with flips"), which a Delaunay input would not
    RF_CHECK_MSG(!RF::is_delaunay(itr, len0), name + ": the input is not Delaunay");
    for(int rule = 0; rule < 2; ++rule) {
      const RF::Flip_rule fr = rule ? RF::Flip_rule::EUCLIDEAN : RF::Flip_rule::PTOLEMY;
      const std::string tag = name + (rule ? " euclidean" : " ptolemy");
      Itr a = itr;
      std::vector<double> l = len0;
      const auto t0 = std::chrono::steady_clock::now();
      const RF::Flip_result r = RF::flip_to_delaunay(a, l, 0, fr);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "  " << tag << ": " << status_name(r.status) << ", " << r.flips << " flips, " << secs << " s\n";
      RF_CHECK_MSG(r.status == Status::OK, tag + ": " + r.message);
      RF_CHECK_MSG(r.flips > 0, tag + ": a non-Delaunay input needs flips");
      RF_CHECK(RF::is_delaunay(a, l));
      RF_CHECK(connectivity_ok(a, tag));
      RF_CHECK_MSG(all_faces_strict_triangles(a, l), tag + ": all faces are strict triangles");
      if(fr == RF::Flip_rule::EUCLIDEAN) {
        RF_CHECK(angle_sums(a, l, s1));
        double dk = 0;
        for(std::size_t v = 0; v < s0.size(); ++v) dk = std::max(dk, double(std::fabs(s1[v] - s0[v])));
        RF_CHECK_MSG(dk <= 1e-10, tag + ": angle sums unchanged, max change " + std::to_string(dk));
      }
      // a cap of one flip per pass: a status, not a hang. Every non-Delaunay edge is in the queue
      // (all edges start there, and a flip queues the four sides whose test it changes), so after
      // its one flip the first pass meets the next non-Delaunay edge and stops: exactly one flip
      // (the uncapped run above, in the same order, needed more than one)
      Itr c = itr;
      std::vector<double> lc = len0;
      const RF::Flip_result rc = RF::flip_to_delaunay(c, lc, 1, fr);
      RF_CHECK_MSG(r.flips > 1 && rc.status == Status::NOT_CONVERGED && rc.message.find("flip cap") != std::string::npos,
                   tag + ", capped: " + rc.message);
      RF_CHECK_MSG(rc.flips == 1 && connectivity_ok(c, tag + " capped"), tag + ", capped: one flip, " + std::to_string(rc.flips));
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
  // (at the flow's default accuracy 1e-10: the flows here stop far below it, 1e-12 at most)
  RF_CHECK_LE(err, 1e-10);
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
  s.edge_flips = flips;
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
      s.edge_flips = true;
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
}

/// (b) corpus disks on which the fixed triangulation fails and the flips succeed
static void test_flow_with_flips_corpus()
{
  for(const std::string name : { "cgal_mannequin-devil.off", "igl_camelhead.off" }) {
    const std::string path = ricci_flow_test::corpus_path("disk/" + name);
    RF::Polygon_soup soup;
    std::string detail;
    const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
    RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + detail);
    if(rs != Status::OK) continue;
    Itr itr;
    const RF::Input_report rep = RF::make_intrinsic_triangulation(soup, itr);
    RF_CHECK_MSG(bool(rep), name + ": " + rep.message);
    if(!rep) continue;
    const std::pair<std::string, std::string> m(name, path);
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
    s.edge_flips = true;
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
    // the manual's figure (RFFlipsFlow): 7e-15, twice the measured 3.4e-15 rounded up
    RF_CHECK_MSG(AC > 0 && BC > 0 && CC > 0, tag + ": the loop and the sides found");
    RF_CHECK_LE(e1, 7e-15); // the law of sines, BC / AC
    RF_CHECK_LE(e2, 7e-15); // the law of sines, CC / AC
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
  s.edge_flips = true;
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
  // the manual's figure (RFFlips, hyperbolic triangles): 3e-15, twice the measured 1.2e-15 rounded up
  RF_CHECK_LE(dmax, 3e-15); // hyperbolic: isometric flips keep every edge a geodesic (relative length error)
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
  std::size_t euclidean_violations = 0; // the same empty-circle oracle on the Euclidean test's triangulation
  for(Index f = 0; f < Index(te.number_of_faces()); ++f) {
    const Index fa = te.input_vertex(te.origin(3 * f)), fb = te.input_vertex(te.origin(3 * f + 1)), fc = te.input_vertex(te.origin(3 * f + 2));
    const CGAL::Orientation o = CGAL::orientation(lift[fa], lift[fb], lift[fc], origin);
    for(std::size_t v = 0; v < lift.size(); ++v)
      if(Index(v) != fa && Index(v) != fb && Index(v) != fc && CGAL::orientation(lift[fa], lift[fb], lift[fc], lift[v]) == o) ++euclidean_violations;
  }
  RF_CHECK_MSG(violations == 0 && checked > 0, "hyperbolic: every face's circumdisk is empty (hyperboloid side test), " +
               std::to_string(violations) + " of " + std::to_string(checked));
  RF_CHECK_MSG(differ > 0 && euclidean_violations > 0, "hyperbolic: the Euclidean test on the same lengths gives another triangulation, "
               "whose circumdisks are not all empty: " + std::to_string(differ) + " edges differ, " + std::to_string(euclidean_violations) + " pairs fail");
  std::printf("  %zu points: %zu hyperbolic flips from the Klein Delaunay triangulation (Euclidean test there: %s), "
              "length error %.1e, %zu empty-circle checks, %zu edges differ from the Euclidean test's triangulation (%zu of its pairs fail)\n",
              klein.size(), fr.flips, euclid_delaunay ? "Delaunay" : "not Delaunay", dmax, checked, differ, euclidean_violations);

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
  // the manual's figure: 4e-15, twice the measured 1.7e-15 rounded up
  RF_CHECK_LE(cyc, 4e-15); // hyperbolic: on inscribed quads the Ptolemy and isometric flips give the distance (relative)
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
    // the manual's figure: 2e-15, twice the measured 1.0e-15. At least 500 of the 2000 attempts
    // flip: a uniform pick of the 300-point triangulation is interior with probability about 0.96,
    // and a Ptolemy flip is refused only at a vertex of degree 2
    RF_CHECK_MSG(done > 500, "hyperbolic Ptolemy flips: " + std::to_string(done) + " of 2000 attempts");
    RF_CHECK_LE(d, 2e-15); // hyperbolic Ptolemy flips commute with hyperbolic vertex scaling (relative)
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

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "Delaunay predicate", test_predicate, Needs::NOTHING },
    { "triangle predicate", test_triangle_predicate, Needs::NOTHING },
    { "binary128 predicates", test_binary128_predicates, Needs::NOTHING },
    { "flip_edge", test_flip_edge, Needs::NOTHING },
    { "self-folded Delaunay triangulations", test_self_folded_delaunay, Needs::NOTHING },
    { "planar point sets", test_planar, Needs::NOTHING },
    { "constrained edges", test_constrained, Needs::NOTHING },
    { "parameters", test_parameters, Needs::NOTHING },
    { "flips inside the flow", test_flow_with_flips, Needs::NOTHING },
    { "triangle double", test_flow_to_triangle_double, Needs::NOTHING },
    { "hyperbolic flips", test_hyperbolic, Needs::NOTHING },
    { "mollification", test_mollification, Needs::NOTHING },
    { "corpus flip_to_delaunay", test_corpus, Needs::CORPUS },
    { "corpus flow with flips", test_flow_with_flips_corpus, Needs::CORPUS },
  });
}
