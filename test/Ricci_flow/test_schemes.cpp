// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the circle-packing schemes of the unified Euclidean flow (Conformal_scheme.h,
// internal/Circle_packing.h, the power-centre weights of Vertex_scaling_metric):
//  (a) the initial radii and coefficients: eta round trip, the radius formula on an equilateral
//      grid (tangential and Thurston with s = 1 and sqrt 2 reproduce it), clamping counted;
//  (b) the power-centre weights against the power centre computed from coordinates;
//  (c) the assembled Hessian against fourth-order central differences of the curvature, every
//      scheme, on a jittered grid disk and a jittered closed sphere (relative 1e-9);
//  (d) Newton: u* recovered from the curvature of a random u*, quadratic error decay;
//  (e) inversive distance and virtual radius keep a planar mesh (u = 0, lengths to 1e-12) and
//      return to it from a perturbed start;
//  (f) tangential and Thurston: the packing's own curvature as target keeps u = 0, and a perturbed
//      start returns to it; Gauss-Bonnet and k = target recomputed from the final lengths;
//  (g) refusals: Thurston-infeasible targets (vertex named), cyclic boundary, flips, radius factor;
//  (h) corpus (`--part corpus`): the paper's figure-4 setting on two corpus disks (converges, for
//      s = 1 and sqrt 2), the needle disks (Thurston and tangential on mannequin-devil, inversive
//      distance with dynamic flips on camelhead), and inversive distance and virtual radius on the
//      eight corpus disks (which converge and which are expected limitations, as the manual says).
// Recomputed curvature is checked at the flow's accuracy (1e-10 or tighter).
// Only the mesh-independent overload on an Intrinsic_triangulation is used (light instantiations).

#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/internal/Circle_packing.h>
#include <CGAL/Ricci_flow/internal/Vertex_scaling_metric.h>

#include "ricci_flow_test.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;
using RF::Conformal_scheme;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;

static const double PI = 3.14159265358979323846;

static const Conformal_scheme all_schemes[] = {Conformal_scheme::VERTEX_SCALING, Conformal_scheme::THURSTON,
                                               Conformal_scheme::TANGENTIAL, Conformal_scheme::INVERSIVE_DISTANCE,
                                               Conformal_scheme::VIRTUAL_RADIUS};
static const Conformal_scheme packings[] = {Conformal_scheme::THURSTON, Conformal_scheme::TANGENTIAL,
                                            Conformal_scheme::INVERSIVE_DISTANCE, Conformal_scheme::VIRTUAL_RADIUS};

// =============================================================================================
// meshes

typedef std::array<double, 3> P3;

static Itr itr_from(const std::vector<P3>& p, const std::vector<std::array<std::size_t, 3> >& tri)
{
  std::vector<double> l(3 * tri.size());
  for(std::size_t f = 0; f < tri.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const P3& a = p[tri[f][std::size_t(k)]];
      const P3& b = p[tri[f][std::size_t((k + 1) % 3)]];
      l[3 * f + std::size_t(k)] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  Itr itr;
  const Status s = itr.build(p.size(), tri, l);
  RF_CHECK(s == Status::OK);
  return itr;
}

/// an n x n planar grid on [0, 1]^2, vertices jittered by up to `jitter` times the spacing
/// (boundary vertices along their side only), alternating diagonals; `equilateral`: a triangular
/// lattice instead (rows shifted by half a spacing, height sqrt 3 / 2), no jitter
static Itr grid_disk(int n, double jitter, unsigned seed, bool equilateral = false, std::vector<P3>* points = nullptr)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const double h = 1.0 / (n - 1);
  std::vector<P3> p;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      double x = i * h, y = j * h;
      if(equilateral) { x += (j % 2) * 0.5 * h; y *= std::sqrt(3.0) / 2; }
      else {
        const double dx = U(rng) * jitter * h, dy = U(rng) * jitter * h;
        if(i > 0 && i < n - 1) x += dx;
        if(j > 0 && j < n - 1) y += dy;
      }
      p.push_back(P3{{x, y, 0}});
    }
  std::vector<std::array<std::size_t, 3> > t;
  auto id = [n](int i, int j) { return std::size_t(j * n + i); };
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const bool diag = equilateral ? (j % 2 == 0) : ((i + j) % 2 == 0);
      if(diag) { t.push_back({{a, b, d}}); t.push_back({{b, c, d}}); }
      else { t.push_back({{a, b, c}}); t.push_back({{a, c, d}}); }
    }
  if(points) *points = p;
  return itr_from(p, t);
}

/// a jittered sphere: the octahedron, each face split into 4 twice, projected to radii in [0.9, 1.1]
static Itr jittered_sphere(unsigned seed)
{
  std::vector<P3> p = {{{1, 0, 0}}, {{-1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -1}}};
  std::vector<std::array<std::size_t, 3> > t = {{{0, 2, 4}}, {{2, 1, 4}}, {{1, 3, 4}}, {{3, 0, 4}},
                                                {{2, 0, 5}}, {{1, 2, 5}}, {{3, 1, 5}}, {{0, 3, 5}}};
  for(int level = 0; level < 2; ++level) {
    std::vector<std::array<std::size_t, 3> > nt;
    std::vector<std::array<std::size_t, 3> > mids; // (a, b, mid) with a < b
    auto mid = [&](std::size_t a, std::size_t b) {
      if(a > b) std::swap(a, b);
      for(const auto& m : mids) if(m[0] == a && m[1] == b) return m[2];
      p.push_back(P3{{(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2}});
      mids.push_back({{a, b, p.size() - 1}});
      return p.size() - 1;
    };
    for(const auto& f : t) {
      const std::size_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      nt.push_back({{f[0], ab, ca}}); nt.push_back({{ab, f[1], bc}}); nt.push_back({{ca, bc, f[2]}}); nt.push_back({{ab, bc, ca}});
    }
    t = nt;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.9, 1.1);
  for(P3& q : p) {
    const double r = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), s = U(rng) / r;
    for(double& c : q) c *= s;
  }
  return itr_from(p, t);
}

// =============================================================================================
// independent evaluation of a metric (long double law of cosines)

/// curvature per vertex of the lengths `l` (per edge); false if a face is not a strict triangle
static bool curvature_of(const Itr& itr, const std::vector<double>& l, std::vector<double>& k)
{
  k.assign(itr.number_of_vertices(), 0.0);
  std::vector<long double> sum(itr.number_of_vertices(), 0.0L);
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
    const long double a = l[itr.edge(c)], b = l[itr.edge(Itr::prev(c))], o = l[itr.edge(Itr::next(c))];
    if(!(a + b > o && a + o > b && b + o > a)) return false;
    const long double cs = (a * a + b * b - o * o) / (2 * a * b);
    sum[itr.origin(c)] += std::acos(std::max(-1.0L, std::min(1.0L, cs)));
  }
  for(Index v = 0; v < Index(k.size()); ++v) k[v] = double((itr.is_boundary_vertex(v) ? PI : 2 * PI) - sum[v]);
  return true;
}

static std::vector<double> curvature_at(RF::internal::Vertex_scaling_metric& m, const std::vector<double>& u, bool& ok)
{
  ok = m.evaluate(u);
  return m.curvature();
}

static RF::Flow_settings settings_for(Conformal_scheme s, double accuracy = 1e-12)
{
  RF::Flow_settings st;
  st.conformal_scheme = s;
  st.accuracy = accuracy;
  st.thurston_radius_factor = 1.0;
  return st;
}

static std::string name(Conformal_scheme s) { return RF::conformal_scheme_name(s); }

// =============================================================================================
// (a) the initial conformal structure

static void test_initial_structure()
{
  // equilateral lattice: every tangency radius is l/2
  const Itr eq = grid_disk(7, 0, 1, true);
  const double l = eq.length(0);
  RF::internal::Circle_packing cp;
  RF_CHECK(RF::internal::make_circle_packing(eq, Conformal_scheme::TANGENTIAL, 1.0, cp));
  double rdev = 0;
  for(double r : cp.radius) rdev = std::max(rdev, std::abs(r - l / 2));
  RF_CHECK_MSG(rdev <= 1e-15, "tangency radius l/2: " + std::to_string(rdev));
  RF_CHECK(RF::internal::initial_length_deviation(eq, cp) <= 1e-14);
  // Thurston s = 1 on the equilateral lattice: cos Phi = 1, Phi = 0 (not clamped), lengths reproduced
  RF_CHECK(RF::internal::make_circle_packing(eq, Conformal_scheme::THURSTON, 1.0, cp));
  RF_CHECK(cp.clamped_edges == 0);
  RF_CHECK(RF::internal::initial_length_deviation(eq, cp) <= 1e-14);
  // s = sqrt 2: r = l/sqrt 2, cos Phi = (l^2 - l^2)/l^2 = 0, Phi = pi/2 exactly at the bound
  RF_CHECK(RF::internal::make_circle_packing(eq, Conformal_scheme::THURSTON, std::sqrt(2.0), cp));
  double emax = 0;
  for(double e : cp.eta) emax = std::max(emax, std::abs(e));
  RF_CHECK_MSG(emax <= 1e-14 && cp.clamped_edges == 0, "eta at s = sqrt 2: " + std::to_string(emax));
  RF_CHECK(RF::internal::initial_length_deviation(eq, cp) <= 1e-14);

  // jittered grid: inversive distance and virtual radius reproduce the input (eta round trip)
  const Itr g = grid_disk(8, 0.3, 2);
  for(Conformal_scheme s : {Conformal_scheme::INVERSIVE_DISTANCE, Conformal_scheme::VIRTUAL_RADIUS}) {
    RF_CHECK(RF::internal::make_circle_packing(g, s, 1.0, cp));
    const double d = RF::internal::initial_length_deviation(g, cp);
    RF_CHECK_MSG(d <= 1e-14, name(s) + ": deviation " + std::to_string(d));
    double emin = 1e300;
    for(double e : cp.eta) emin = std::min(emin, e);
    // inversive distance with r0 = min edge / 3: disjoint circles, eta >= (9 - 2)/2; virtual: eta >= 1
    RF_CHECK_MSG(emin >= (s == Conformal_scheme::INVERSIVE_DISTANCE ? 3.5 - 1e-12 : 1.0), name(s) + ": min eta " + std::to_string(emin));
  }
  // Thurston on the jittered grid: every eta in [0, 1]; the radius r_i <= every tangency radius at
  // i makes r_i + r_j <= l_ij, so with s = 1 every cos Phi >= 1 (up to round-off on the ties
  // r_i + r_j = l_ij): Phi = 0, clamped unless a tie
  // the radii, recomputed here: s times the smallest tangency radius (l_ij + l_ik - l_jk) / 2 of
  // vertex i over its faces; the clamped edges, recounted here: those whose raw cosine law
  // (l^2 - r_i^2 - r_j^2) / (2 r_i r_j) is outside [0, 1] (beyond round-off)
  auto recount_clamped = [&g](double factor, const RF::internal::Circle_packing& p, std::size_t& inside) {
    std::vector<double> r(g.number_of_vertices(), HUGE_VAL);
    for(Index c = 0; c < Index(g.number_of_halfedges()); ++c) {
      const double a = g.length(g.edge(c)), b = g.length(g.edge(Itr::prev(c))), o = g.length(g.edge(Itr::next(c)));
      r[g.origin(c)] = std::min(r[g.origin(c)], 0.5 * (a + b - o));
    }
    double rdev = 0;
    for(std::size_t v = 0; v < r.size(); ++v) rdev = std::max(rdev, std::abs(p.radius[v] - factor * r[v]) / (factor * r[v]));
    RF_CHECK_MSG(rdev <= 1e-15, "Thurston radii: s times the smallest tangency radius, off by " + std::to_string(rdev));
    std::size_t clamped = 0;
    inside = 0;
    for(Index e = 0; e < Index(g.number_of_edges()); ++e) {
      const Index h = g.edge_halfedge(e);
      const double ri = factor * r[g.origin(h)], rj = factor * r[g.target(h)], l = g.length(e);
      const double raw = (l * l - ri * ri - rj * rj) / (2 * ri * rj);
      clamped += (raw > 1 + 1e-12 || raw < -1e-12);
      inside += (raw > 1e-12 && raw < 1 - 1e-12);
    }
    return clamped;
  };
  RF_CHECK(RF::internal::make_circle_packing(g, Conformal_scheme::THURSTON, 1.0, cp));
  std::size_t at_one = 0, inside1 = 0;
  for(double e : cp.eta) { RF_CHECK(e >= 0 && e <= 1); at_one += (e >= 1 - 1e-12); }
  RF_CHECK(at_one == cp.eta.size());
  const std::size_t clamped1 = recount_clamped(1.0, cp, inside1);
  RF_CHECK_MSG(clamped1 == cp.clamped_edges && inside1 == 0,
               "s = 1: clamped " + std::to_string(cp.clamped_edges) + ", recounted " + std::to_string(clamped1));
  const double dev1 = RF::internal::initial_length_deviation(g, cp);
  RF_CHECK_MSG(dev1 > 1e-3 && dev1 < 1, "Thurston s = 1 deviation " + std::to_string(dev1));
  RF_CHECK(RF::internal::make_circle_packing(g, Conformal_scheme::THURSTON, 1.3, cp));
  // s = 1.3: overlapping circles, part of the edges get a Phi inside (0, pi/2) (those whose raw
  // cosine is in (0, 1), recounted here), the others are clamped
  std::size_t inside = 0, inside13 = 0;
  for(Index e = 0; e < Index(g.number_of_edges()); ++e) inside += (cp.eta[e] > 0 && cp.eta[e] < 1);
  const std::size_t clamped13 = recount_clamped(1.3, cp, inside13);
  RF_CHECK_MSG(inside > 0 && inside == inside13 && clamped13 == cp.clamped_edges && cp.clamped_edges > 0,
               "s = 1.3: " + std::to_string(inside) + " edges inside (recounted " + std::to_string(inside13) + "), " +
               std::to_string(cp.clamped_edges) + " clamped (recounted " + std::to_string(clamped13) + ")");
  // the tangential lengths r_i + r_j
  RF_CHECK(RF::internal::make_circle_packing(g, Conformal_scheme::TANGENTIAL, 1.0, cp));
  RF::internal::Vertex_scaling_metric m(g);
  m.set_packing(&cp);
  RF_CHECK(m.evaluate(std::vector<double>(g.number_of_vertices(), 0.0)));
  double tdev = 0;
  for(Index e = 0; e < Index(g.number_of_edges()); ++e) {
    const Index h = g.edge_halfedge(e);
    tdev = std::max(tdev, std::abs(m.lengths()[e] - (cp.radius[g.origin(h)] + cp.radius[g.target(h)])));
  }
  RF_CHECK(tdev <= 1e-15);
}

// =============================================================================================
// (b) power-centre weights against the power centre from coordinates

static void test_power_centre()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1), R(0.1, 0.8);
  double worst = 0;
  for(int trial = 0; trial < 200; ++trial) {
    std::vector<P3> p(3);
    for(P3& q : p) q = P3{{U(rng), U(rng), 0}};
    double cr = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    if(std::abs(cr) < 0.2) { --trial; continue; }
    if(cr < 0) std::swap(p[1], p[2]);
    const Itr t = itr_from(p, {{{0, 1, 2}}});
    for(Conformal_scheme s : packings) {
      RF::internal::Circle_packing cp;
      cp.scheme = s;
      cp.epsilon = s == Conformal_scheme::VIRTUAL_RADIUS ? -1 : 1;
      cp.radius = {R(rng), R(rng), R(rng)};
      cp.eta.resize(3);
      for(Index e = 0; e < 3; ++e) {
        const Index h = t.edge_halfedge(e);
        const double ri = cp.radius[t.origin(h)], rj = cp.radius[t.target(h)], l = t.length(e);
        cp.eta[e] = (l * l - cp.epsilon * (ri * ri + rj * rj)) / (2 * ri * rj);
      }
      RF::internal::Vertex_scaling_metric m(t);
      m.set_packing(&cp);
      if(!m.evaluate(std::vector<double>(3, 0.0))) { RF_CHECK(false); continue; }
      // power centre O: |O - p_v|^2 - eps r_v^2 equal for the three vertices (2x2 linear system)
      double a[3];
      for(int v = 0; v < 3; ++v) a[v] = cp.epsilon * cp.radius[std::size_t(v)] * cp.radius[std::size_t(v)];
      Eigen::Matrix2d M;
      Eigen::Vector2d b;
      for(int r = 0; r < 2; ++r) {
        const P3& q = p[std::size_t(r + 1)];
        M(r, 0) = 2 * (q[0] - p[0][0]); M(r, 1) = 2 * (q[1] - p[0][1]);
        b[r] = (q[0] * q[0] + q[1] * q[1] - a[r + 1]) - (p[0][0] * p[0][0] + p[0][1] * p[0][1] - a[0]);
      }
      const Eigen::Vector2d O = M.fullPivLu().solve(b);
      for(Index h = 0; h < 3; ++h) {
        const P3& pi = p[t.origin(h)];
        const P3& pj = p[t.target(h)];
        const double ex = pj[0] - pi[0], ey = pj[1] - pi[1], len = std::hypot(ex, ey);
        // signed distance, positive to the left of i -> j (the face is counter-clockwise)
        const double d = (ex * (O[1] - pi[1]) - ey * (O[0] - pi[0])) / len;
        worst = std::max(worst, std::abs(m.weight(h) - d / len) / (1 + std::abs(d / len)));
      }
    }
  }
  RF_CHECK_MSG(worst <= 1e-11, "power-centre weight vs coordinates: " + std::to_string(worst));
  std::printf("power centre: max deviation of d_ij/l_ij from coordinates %.2e\n", worst);
}

// =============================================================================================
// (c) assembled Hessian vs central finite differences of the curvature

static Eigen::MatrixXd dense_hessian(RF::internal::Vertex_scaling_metric& m, std::size_t n)
{
  std::vector<int> fi(n);
  for(std::size_t v = 0; v < n; ++v) fi[v] = int(v);
  RF::internal::Vertex_scaling_metric::Matrix H;
  m.build_pattern(fi, int(n), H);
  m.assemble(H);
  Eigen::MatrixXd D = Eigen::MatrixXd(H);
  Eigen::MatrixXd S = D.selfadjointView<Eigen::Lower>();
  return S;
}

static void fd_hessian_check(const Itr& itr, const std::string& mesh, double amplitude, unsigned seed)
{
  for(Conformal_scheme s : all_schemes) {
    RF::internal::Circle_packing cp;
    RF::internal::Vertex_scaling_metric m(itr);
    if(s != Conformal_scheme::VERTEX_SCALING) {
      RF_CHECK(RF::internal::make_circle_packing(itr, s, 1.3, cp));
      m.set_packing(&cp);
    }
    const std::size_t n = itr.number_of_vertices();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-amplitude, amplitude);
    std::vector<double> u(n);
    for(double& x : u) x = U(rng);
    bool ok = false;
    curvature_at(m, u, ok);
    for(int halve = 0; halve < 6 && !ok; ++halve) { // a sample inside the valid metrics
      for(double& x : u) x *= 0.5;
      curvature_at(m, u, ok);
    }
    RF_CHECK_MSG(ok, mesh + " " + name(s) + ": valid metric at the sample");
    if(!ok) continue;
    const Eigen::MatrixXd H = dense_hessian(m, n);
    // the fourth-order central difference quotient (8 (k(u+h) - k(u-h)) - (k(u+2h) - k(u-2h))) / 12h:
    // its truncation error is O(h^4) (1e-20 here), so what is left is the round-off of k, about
    // 1e-16 |k| / h = 1e-11 relative; the bound 1e-9 (the manual's figure) leaves a factor 20 over
    // the largest measured error. (The second-order quotient's h^2 truncation reached 1e-7.)
    Eigen::MatrixXd F(n, n);
    const double step = 1e-5;
    for(std::size_t j = 0; j < n; ++j) {
      std::vector<double> up = u, um = u, upp = u, umm = u;
      up[j] += step; um[j] -= step; upp[j] += 2 * step; umm[j] -= 2 * step;
      bool okp = false, okm = false, okpp = false, okmm = false;
      const std::vector<double> kp = curvature_at(m, up, okp), km = curvature_at(m, um, okm);
      const std::vector<double> kpp = curvature_at(m, upp, okpp), kmm = curvature_at(m, umm, okmm);
      RF_CHECK(okp && okm && okpp && okmm);
      for(std::size_t i = 0; i < n; ++i) F(Eigen::Index(i), Eigen::Index(j)) = (8 * (kp[i] - km[i]) - (kpp[i] - kmm[i])) / (12 * step);
    }
    const double rel = (H - F).cwiseAbs().maxCoeff() / H.cwiseAbs().maxCoeff();
    RF_CHECK_MSG(rel <= 1e-9, mesh + " " + name(s) + ": relative error " + std::to_string(rel));
    // Euclidean scale invariance: H 1 = 0; symmetry is built in, FD must agree with it
    const double row = (H * Eigen::VectorXd::Ones(Eigen::Index(n))).cwiseAbs().maxCoeff();
    RF_CHECK(row <= 1e-12 * H.cwiseAbs().maxCoeff() * double(n));
    const double asym = (F - F.transpose()).cwiseAbs().maxCoeff() / H.cwiseAbs().maxCoeff();
    RF_CHECK_MSG(asym <= 1e-9, mesh + " " + name(s) + ": FD asymmetry " + std::to_string(asym));
    std::printf("Hessian vs FD, %-12s %-15s: relative error %.2e, FD asymmetry %.2e\n", mesh.c_str(), name(s).c_str(), rel, asym);
  }
}

// =============================================================================================
// (d) Newton: recover u* from k(u*), quadratic convergence

static void test_newton_recovery(const Itr& itr, const std::string& mesh, bool closed)
{
  const std::size_t n = itr.number_of_vertices();
  for(Conformal_scheme s : all_schemes) {
    RF::internal::Circle_packing cp;
    RF::internal::Vertex_scaling_metric m(itr);
    if(s != Conformal_scheme::VERTEX_SCALING) {
      RF_CHECK(RF::internal::make_circle_packing(itr, s, 1.0, cp));
      m.set_packing(&cp);
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-0.25, 0.25);
    std::vector<double> ustar(n, 0.0);
    for(std::size_t v = 1; v < n; ++v) if(closed || !itr.is_boundary_vertex(Index(v))) ustar[v] = U(rng);
    bool ok = false;
    std::vector<double> kstar = curvature_at(m, ustar, ok);
    for(int halve = 0; halve < 6 && !ok; ++halve) { // a u* inside the valid metrics
      for(double& x : ustar) x *= 0.5;
      kstar = curvature_at(m, ustar, ok);
    }
    RF_CHECK(ok);
    RF::Flow_target target = closed ? RF::make_curvature_target(itr, kstar) : RF::make_free_boundary_target(itr, kstar);
    std::vector<double> errors;
    RF::Flow_callbacks cb;
    cb.on_start = [&](const RF::Flow_state& st) { errors.push_back(st.max_curvature_error); };
    cb.on_iteration = [&](const RF::Flow_state& st) { errors.push_back(st.max_curvature_error); return true; };
    std::vector<double> u(n, 0.0);
    RF::Flow_settings st = settings_for(s, 1e-13);
    const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, st, cb);
    RF_CHECK_MSG(r.status == Status::OK, mesh + " " + name(s) + ": " + r.message);
    double du = 0;
    for(std::size_t v = 0; v < n; ++v) du = std::max(du, std::abs(u[v] - ustar[v]));
    RF_CHECK_MSG(du <= 1e-9, mesh + " " + name(s) + ": |u - u*| " + std::to_string(du));
    // quadratic convergence: some step from an error in [1e-7, 1e-2] lands below 50 e^2 (the
    // target accuracy bounds the last step; inexact Newton uses inner tolerance 1e-2 err)
    bool quadratic = false;
    std::string seq;
    for(std::size_t i = 0; i < errors.size(); ++i) {
      char buf[32]; std::snprintf(buf, sizeof buf, "%s%.1e", i ? " " : "", errors[i]); seq += buf;
      if(i > 0 && errors[i - 1] <= 1e-2 && errors[i - 1] >= 1e-7 && errors[i] <= 50 * errors[i - 1] * errors[i - 1]) quadratic = true;
    }
    RF_CHECK_MSG(quadratic, mesh + " " + name(s) + ": errors " + seq);
    std::printf("Newton %-12s %-15s: %zu iterations, errors %s\n", mesh.c_str(), name(s).c_str(), r.iterations, seq.c_str());
  }
}

// =============================================================================================
// (e) planar meshes keep their shape (inversive distance, virtual radius)

static void test_planar_kept()
{
  const Itr g = grid_disk(9, 0.3, 5);
  const std::size_t n = g.number_of_vertices();
  const RF::Flow_target target = RF::make_free_boundary_target(g);
  for(Conformal_scheme s : {Conformal_scheme::INVERSIVE_DISTANCE, Conformal_scheme::VIRTUAL_RADIUS}) {
    for(int perturbed = 0; perturbed < 2; ++perturbed) {
      std::vector<double> u(n, 0.0);
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> U(-0.05, 0.05);
      if(perturbed) for(std::size_t v = 0; v < n; ++v) if(!g.is_boundary_vertex(Index(v))) u[v] = U(rng);
      std::vector<double> lengths;
      const RF::Flow_result r = RF::compute_ricci_flow(g, target, u, settings_for(s, 1e-13), RF::Flow_callbacks(), &lengths);
      RF_CHECK_MSG(r.status == Status::OK, name(s) + ": " + r.message);
      RF_CHECK(r.initial_length_deviation <= 1e-14 && r.clamped_edges == 0);
      if(!perturbed) RF_CHECK(r.iterations == 0);
      double dl = 0, umax = 0;
      for(Index e = 0; e < Index(g.number_of_edges()); ++e) dl = std::max(dl, std::abs(lengths[e] - g.length(e)) / g.length(e));
      for(double x : u) umax = std::max(umax, std::abs(x));
      RF_CHECK_MSG(dl <= (perturbed ? 1e-10 : 1e-12), name(s) + (perturbed ? " perturbed" : "") + ": length deviation " + std::to_string(dl));
      RF_CHECK(umax <= (perturbed ? 1e-10 : 0.0));
      std::printf("planar %-15s %s: %zu iterations, max relative length change %.2e, max |u| %.2e\n", name(s).c_str(),
                  perturbed ? "perturbed start" : "u = 0 start    ", r.iterations, dl, umax);
    }
  }
}

// =============================================================================================
// (f) Thurston-type: the packing's own curvature keeps u = 0

static void test_own_curvature(const Itr& itr, const std::string& mesh)
{
  const std::size_t n = itr.number_of_vertices();
  for(Conformal_scheme s : {Conformal_scheme::TANGENTIAL, Conformal_scheme::THURSTON}) {
    for(double factor : {1.0, 1.3}) {
      if(s == Conformal_scheme::TANGENTIAL && factor != 1.0) continue;
      RF::internal::Circle_packing cp;
      RF_CHECK(RF::internal::make_circle_packing(itr, s, factor, cp));
      RF::internal::Vertex_scaling_metric m(itr);
      m.set_packing(&cp);
      bool ok = false;
      const std::vector<double> k0 = curvature_at(m, std::vector<double>(n, 0.0), ok);
      RF_CHECK(ok);
      const RF::Flow_target target = RF::make_curvature_target(itr, k0);
      RF::Flow_settings st = settings_for(s, 1e-12);
      st.thurston_radius_factor = factor;
      for(int perturbed = 0; perturbed < 2; ++perturbed) {
        std::vector<double> u(n, 0.0);
        std::mt19937 rng(9);
        std::uniform_real_distribution<double> U(-0.3, 0.3);
        if(perturbed) for(std::size_t v = 1; v < n; ++v) u[v] = U(rng); // vertex 0 is the gauge
        std::vector<double> lengths;
        const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, st, RF::Flow_callbacks(), &lengths);
        RF_CHECK_MSG(r.status == Status::OK, mesh + " " + name(s) + ": " + r.message);
        if(r.status != Status::OK) continue; // (no metric to check)
        double umax = 0;
        for(double x : u) umax = std::max(umax, std::abs(x));
        if(!perturbed) RF_CHECK(r.iterations == 0 && umax == 0);
        else RF_CHECK_MSG(umax <= 1e-9, mesh + " " + name(s) + ": returned to u = 0 up to " + std::to_string(umax));
        // independent check of the final metric: k = target, Gauss-Bonnet
        std::vector<double> k;
        RF_CHECK(curvature_of(itr, lengths, k));
        double err = 0, sum = 0;
        for(std::size_t v = 0; v < n; ++v) { err = std::max(err, std::abs(k[v] - k0[v])); sum += k[v]; }
        RF_CHECK_MSG(err <= 1e-12, mesh + " " + name(s) + ": recomputed |k - target| " + std::to_string(err)); // the accuracy
        RF_CHECK(std::abs(sum - 2 * PI * double(itr.euler_characteristic())) <= 1e-12); // 100 vertices' rounding
        std::printf("own curvature %-12s %-10s s=%.1f %s: %zu iterations, max |u| %.1e, clamped %zu, deviation %.3f, |k - target| %.1e\n",
                    mesh.c_str(), name(s).c_str(), factor, perturbed ? "perturbed" : "u = 0    ", r.iterations, umax,
                    r.clamped_edges, r.initial_length_deviation, err);
      }
    }
  }
}

// =============================================================================================
// (g) refusals

static void test_refusals()
{
  const Itr g = grid_disk(7, 0.3, 4);
  const std::size_t n = g.number_of_vertices();
  RF::internal::Circle_packing cp;
  RF_CHECK(RF::internal::make_circle_packing(g, Conformal_scheme::THURSTON, 1.0, cp));
  const std::vector<double> S = RF::internal::limit_angle_sums(g, cp);
  // an interior vertex with a target below Thurston's bound 2 pi - sum (pi - Phi_opp)
  Index vi = 0;
  for(Index v = 0; v < Index(n); ++v) if(!g.is_boundary_vertex(v)) { vi = v; break; }
  for(Conformal_scheme s : {Conformal_scheme::THURSTON, Conformal_scheme::TANGENTIAL}) {
    std::vector<double> k(n, 0.0);
    k[vi] = 2 * PI - S[vi] - 0.01; // tangential: Phi = 0 as for Thurston s = 1 here (all clamped)
    const RF::Flow_target t = RF::make_free_boundary_target(g, k);
    std::vector<double> u;
    RF::Flow_geometry geom;
    geom.lengths = {42.0};
    const RF::Flow_result r = RF::compute_ricci_flow(g, t, u, settings_for(s), RF::Flow_callbacks(), nullptr, &geom);
    RF_CHECK_MSG(r.status == Status::TARGET_NOT_FEASIBLE, name(s) + ": " + r.message);
    RF_CHECK_MSG(r.message.find("vertex " + std::to_string(vi) + " ") != std::string::npos, r.message);
    RF_CHECK(geom.lengths.size() == 1 && geom.lengths[0] == 42.0); // untouched before the flow
    // the same target with vertex scaling is not refused for feasibility (the check is the
    // packings'), but no metric on this triangulation reaches it: every corner angle is below pi,
    // so the angle sum at vi is below deg(vi) pi, and the target asks for S[vi] + 0.01 = deg(vi) pi
    // + 0.01 (every Phi is 0 here). Expected: the flow ends at the boundary of the valid metrics
    std::size_t degree = 0;
    g.for_each_outgoing(vi, [&](Index) { ++degree; });
    RF_CHECK_MSG(2 * PI - k[vi] > double(degree) * PI, "the target angle sum " + std::to_string(2 * PI - k[vi]) + " exceeds deg pi");
    std::vector<double> u2;
    const RF::Flow_result r2 = RF::compute_ricci_flow(g, t, u2, settings_for(Conformal_scheme::VERTEX_SCALING));
    RF_CHECK_MSG(r2.status == Status::TRIANGLE_INEQUALITY_VIOLATED, name(s) + " target with vertex scaling: " + RF::status_name(r2.status));
  }
  // just inside the bound the check passes. The condition is only necessary, but here it is
  // enough: one vertex pushed towards its limit (radius to infinity), every other interior vertex
  // flat and the free boundary taking up Gauss-Bonnet. Expected: OK, the target reached
  // (recomputed from the final lengths at the accuracy 1e-12)
  {
    std::vector<double> k(n, 0.0);
    k[vi] = 2 * PI - S[vi] + 1e-3;
    std::vector<double> u, lengths;
    const RF::Flow_target t = RF::make_free_boundary_target(g, k);
    const RF::Flow_result r = RF::compute_ricci_flow(g, t, u, settings_for(Conformal_scheme::THURSTON), RF::Flow_callbacks(), &lengths);
    RF_CHECK_MSG(r.status == Status::OK, std::string("just inside Thurston's bound: ") + RF::status_name(r.status) + " " + r.message);
    std::vector<double> kk;
    const bool valid = r.status == Status::OK && curvature_of(g, lengths, kk);
    RF_CHECK(valid);
    double err = 0;
    for(Index v = 0; valid && v < Index(n); ++v)
      if(t.kind[v] == RF::Flow_target::Kind::CURVATURE) err = std::max(err, std::abs(kk[v] - k[v]));
    double umax = 0;
    for(double x : u) umax = std::max(umax, std::abs(x));
    std::printf("just inside Thurston's bound: %s, %zu iterations, error %.2e, max |u| %.1f, recomputed |k - target| %.2e\n",
                RF::status_name(r.status), r.iterations, r.max_curvature_error, umax, err);
    // the flow stops at 1e-12 with angles from the radii; the recomputation works from the lengths
    // rounded to double, and the faces around the vertex with the large circle are needles whose
    // small angles the rounding of a length moves by ~1e-13 each: 1e-11 (below the default accuracy)
    RF_CHECK_MSG(r.max_curvature_error <= 1e-12, "just inside Thurston's bound: error " + std::to_string(r.max_curvature_error));
    RF_CHECK_MSG(valid && err <= 1e-11, "just inside Thurston's bound: recomputed |k - target| " + std::to_string(err));
  }
  // a boundary vertex below pi - sum (pi - Phi_opp), Gauss-Bonnet kept by the interior vertices
  {
    Index vb = Itr::null();
    for(Index v = 0; v < Index(n) && vb == Itr::null(); ++v) if(g.is_boundary_vertex(v) && S[v] < 1.5 * PI) vb = v; // a corner
    RF_CHECK(vb != Itr::null());
    std::vector<double> k(n, 0.0);
    std::size_t boundary = 0, interior = 0;
    for(Index v = 0; v < Index(n); ++v) (g.is_boundary_vertex(v) ? boundary : interior) += 1;
    for(Index v = 0; v < Index(n); ++v) if(g.is_boundary_vertex(v)) k[v] = 2 * PI / double(boundary);
    k[vb] = PI - S[vb] - 0.01;
    double sum = 0;
    for(double x : k) sum += x;
    for(Index v = 0; v < Index(n); ++v) if(!g.is_boundary_vertex(v)) k[v] = (2 * PI - sum) / double(interior);
    std::vector<double> u;
    const RF::Flow_result r = RF::compute_ricci_flow(g, RF::make_curvature_target(g, k), u, settings_for(Conformal_scheme::THURSTON));
    RF_CHECK_MSG(r.status == Status::TARGET_NOT_FEASIBLE, r.message);
    RF_CHECK_MSG(r.message.find("vertex " + std::to_string(vb) + " ") != std::string::npos && r.message.find("boundary") != std::string::npos, r.message);
  }
  // the discrete Riemann map with a packing: refused, the message names hyperbolic geometry
  for(Conformal_scheme s : packings) {
    std::vector<double> u;
    const RF::Flow_result r = RF::compute_ricci_flow(g, RF::make_riemann_map_target(g), u, settings_for(s));
    RF_CHECK_MSG(r.status == Status::INVALID_PARAMETER && r.message.find("hyperbolic") != std::string::npos, r.message);
    RF::Flow_settings st = settings_for(s);
    st.edge_flips = true;
    const RF::Flow_result rf = RF::compute_ricci_flow(g, RF::make_free_boundary_target(g), u, st);
    RF_CHECK_MSG(rf.status == Status::INVALID_PARAMETER && rf.message.find("flips") != std::string::npos, rf.message);
  }
  {
    std::vector<double> u;
    const RF::Flow_result r = RF::compute_ricci_flow(g, RF::make_riemann_map_target(g), u, settings_for(Conformal_scheme::VERTEX_SCALING));
    RF_CHECK_MSG(r.status == Status::OK, r.message); // vertex scaling still has the Riemann map
    RF::Flow_settings st = settings_for(Conformal_scheme::THURSTON);
    for(double f : {0.99, 1.5, std::nan("")}) {
      st.thurston_radius_factor = f;
      const RF::Flow_result rr = RF::compute_ricci_flow(g, RF::make_free_boundary_target(g), u, st);
      RF_CHECK_MSG(rr.status == Status::INVALID_PARAMETER, rr.message);
    }
  }
  // the named parameters reach the settings
  {
    const RF::Flow_settings st = RF::internal::flow_settings_from(
        RF::parameters::conformal_scheme(Conformal_scheme::INVERSIVE_DISTANCE).thurston_radius_factor(1.2));
    RF_CHECK(st.conformal_scheme == Conformal_scheme::INVERSIVE_DISTANCE && st.thurston_radius_factor == 1.2);
    const RF::Flow_settings d = RF::internal::flow_settings_from(RF::parameters::default_values());
    RF_CHECK(d.conformal_scheme == Conformal_scheme::VERTEX_SCALING && d.thurston_radius_factor == 1.0);
  }
  RF_CHECK(std::string(RF::status_name(Status::TARGET_NOT_FEASIBLE)) == "TARGET_NOT_FEASIBLE");
}

// =============================================================================================
// (h) the paper's figure 4: a face mesh, flat inside, boundary curvature summing to 2 pi

/// reads a corpus mesh into an intrinsic triangulation; a file that cannot be read or built is a
/// failure (inside a present corpus)
static bool load_corpus(const std::string& file, Itr& itr)
{
  RF::Polygon_soup soup;
  std::string detail;
  const std::string path = ricci_flow_test::corpus_path(file);
  const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
  RF_CHECK_MSG(rs == Status::OK, path + ": " + RF::status_name(rs) + " " + detail);
  if(rs != Status::OK) return false;
  const RF::Input_report in = RF::make_intrinsic_triangulation(soup, itr);
  RF_CHECK_MSG(bool(in), file + ": " + in.message);
  return bool(in);
}

/// expected: OK on both meshes for s = 1 and s = sqrt 2. The target passes Thurston's
/// single-vertex conditions (interior 0 > 2 pi - sum (pi - Phi) needs only degree >= 3 with Phi
/// <= pi/2; boundary shares of 2 pi are far below pi), the energy is strictly convex, and the
/// packing exists (measured: 4 to 7 Newton steps); a change to TARGET_NOT_FEASIBLE is noticed
static void test_figure4()
{
  for(const char* file : {"disk/bff_face.obj", "disk/cgal_nefertiti.off"}) {
    Itr itr;
    if(!load_corpus(file, itr)) continue;
    // boundary curvature proportional to the input length around each boundary vertex (sum 2 pi)
    const std::vector<std::vector<Index> > loops = itr.boundary_loops();
    RF_CHECK(loops.size() == 1);
    std::vector<double> share(itr.number_of_vertices(), 0.0);
    double total = 0;
    for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h)
      if(itr.is_boundary_halfedge(h)) {
        const double l = itr.length(itr.edge(h));
        share[itr.origin(h)] += 0.5 * l; share[itr.target(h)] += 0.5 * l; total += l;
      }
    std::vector<double> k(itr.number_of_vertices(), 0.0);
    for(Index v = 0; v < Index(k.size()); ++v) if(itr.is_boundary_vertex(v)) k[v] = 2 * PI * share[v] / total;
    const RF::Flow_target target = RF::make_curvature_target(itr, k);
    for(double factor : {1.0, std::sqrt(2.0)}) {
      RF::Flow_settings st = settings_for(Conformal_scheme::THURSTON, 1e-11);
      st.thurston_radius_factor = factor;
      std::vector<double> u, lengths;
      const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, st, RF::Flow_callbacks(), &lengths);
      RF_CHECK_MSG(r.status == Status::OK, std::string(file) + ": " + RF::status_name(r.status) + " " + r.message);
      std::vector<double> kk;
      const bool valid = r.status == Status::OK && curvature_of(itr, lengths, kk);
      RF_CHECK_MSG(valid, std::string(file) + ": a valid final metric");
      double err = 0;
      for(std::size_t v = 0; valid && v < kk.size(); ++v) err = std::max(err, std::abs(kk[v] - k[v]));
      // at the flow's accuracy 1e-11
      RF_CHECK_MSG(valid && err <= 1e-11, std::string(file) + ": recomputed |k - target| " + std::to_string(err));
      std::printf("figure 4, %s, Thurston s=%.3f: %s, %zu iterations, clamped %zu of %zu, deviation %.3f, %.2f s, "
                  "recomputed |k - target| %.1e\n", file, factor, RF::status_name(r.status), r.iterations, r.clamped_edges,
                  itr.number_of_edges(), r.initial_length_deviation, r.seconds, err);
    }
  }
}

// corpus disks with needles: Thurston's and the tangential packing converge on
// cgal_mannequin-devil (radii many orders of magnitude apart: angles from the radii, shifted
// steps where the matrix does not factor); inversive distance leaves its valid radii on
// igl_camelhead (an expected limitation, section "disk corpus"), and converges there with the
// experimental dynamic flips
static void test_corpus_needles()
{
  auto check_reached = [&](const Itr& itr, const RF::Flow_target& target, const std::vector<double>& lengths, const std::string& ctx) {
    std::vector<double> k;
    const bool valid = curvature_of(itr, lengths, k);
    RF_CHECK_MSG(valid, ctx + ": valid final metric");
    double err = 0;
    for(std::size_t v = 0; valid && v < k.size(); ++v)
      if(target.kind[v] == RF::Flow_target::Kind::CURVATURE) err = std::max(err, std::abs(k[v] - target.value[v]));
    std::printf("  %s: recomputed |k - target| %.1e\n", ctx.c_str(), err);
    // at the flow's accuracy 1e-10
    RF_CHECK_MSG(valid && err <= 1e-10, ctx + ": recomputed |k - target| " + std::to_string(err));
  };
  Itr devil;
  if(load_corpus("disk/cgal_mannequin-devil.off", devil)) {
    const RF::Flow_target target = RF::make_free_boundary_target(devil);
    for(Conformal_scheme sc : {Conformal_scheme::THURSTON, Conformal_scheme::TANGENTIAL}) {
      std::vector<double> u, lengths;
      const RF::Flow_result r = RF::compute_ricci_flow(devil, target, u, settings_for(sc, 1e-10), RF::Flow_callbacks(), &lengths);
      RF_CHECK_MSG(r.status == Status::OK, "mannequin-devil " + name(sc) + ": " + r.message);
      double rmin = HUGE_VAL, rmax = 0;
      for(double x : u) { rmin = std::min(rmin, x); rmax = std::max(rmax, x); }
      std::printf("mannequin-devil %s: %s, %zu iterations, %zu shifted, u in [%.2f, %.2f]\n", name(sc).c_str(), RF::status_name(r.status),
                  r.iterations, r.shifted_steps, rmin, rmax);
      // (the final lengths are those of the packing on the input triangulation)
      if(r.status == Status::OK) check_reached(devil, target, lengths, "mannequin-devil " + name(sc));
    }
  }
  Itr camel;
  if(load_corpus("disk/igl_camelhead.off", camel)) {
    const RF::Flow_target target = RF::make_free_boundary_target(camel);
    // (on the fixed triangulation: an expected limitation, section "disk corpus")
    RF::Flow_settings st = settings_for(Conformal_scheme::INVERSIVE_DISTANCE, 1e-10);
    std::vector<double> u;
    st.dynamic_flips = true;
    RF::Flow_geometry geometry;
    std::size_t flip_events = 0;
    RF::Flow_callbacks cb;
    cb.on_flip = [&](const RF::Flip_event& e) { flip_events += e.euclidean; };
    const RF::Flow_result dyn = RF::compute_ricci_flow(camel, target, u, st, cb, nullptr, &geometry);
    // every flip the result counts is one the visitor saw; and the triangulation changed
    RF_CHECK_MSG(dyn.status == Status::OK && dyn.flips > 0 && flip_events == dyn.flips && geometry.triangulation.has_flips(),
                 std::string("camelhead inversive, dynamic flips: ") + RF::status_name(dyn.status) + " " + dyn.message);
    std::printf("camelhead inversive, dynamic flips: %s, %zu iterations, %zu flips\n", RF::status_name(dyn.status), dyn.iterations, dyn.flips);
    if(dyn.status == Status::OK) check_reached(geometry.triangulation, target, geometry.lengths, "camelhead inversive, dynamic flips");
  }
}

/// inversive distance and virtual radius on the eight corpus disks, free boundary, fixed
/// triangulation, as the manual lists them ("What each scheme guarantees"): inversive distance
/// converges on six (not on the needle disks mannequin-devil and camelhead), virtual radius on two
/// (bff_hemisphere, cgal_mushroom); the others are expected limitations. (bff_face_loop1 with
/// virtual radius takes about 40 s before it fails: this section is slow)
static void test_disk_corpus_schemes()
{
  const std::vector<const char*> inversive_converges = {"bff_face.obj", "bff_face_loop1.off.gz", "bff_hemisphere.obj",
                                                        "cgal_lion-head.off", "cgal_mushroom.off", "cgal_nefertiti.off"};
  const std::vector<const char*> virtual_converges = {"bff_hemisphere.obj", "cgal_mushroom.off"};
  const char* disks[] = {"bff_face.obj", "bff_face_loop1.off.gz", "bff_hemisphere.obj", "cgal_lion-head.off",
                         "cgal_mannequin-devil.off", "cgal_mushroom.off", "cgal_nefertiti.off", "igl_camelhead.off"};
  for(const char* file : disks) {
    Itr itr;
    if(!load_corpus(std::string("disk/") + file, itr)) continue;
    const RF::Flow_target target = RF::make_free_boundary_target(itr);
    for(Conformal_scheme sc : {Conformal_scheme::INVERSIVE_DISTANCE, Conformal_scheme::VIRTUAL_RADIUS}) {
      std::vector<double> u, lengths;
      const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, settings_for(sc, 1e-10), RF::Flow_callbacks(), &lengths);
      std::printf("disk/%s %s: %s, %zu iterations, %.2f s\n", file, name(sc).c_str(), RF::status_name(r.status), r.iterations, r.seconds);
      const std::string ctx = std::string("disk/") + file + " " + name(sc);
      bool converges = false;
      for(const char* f : sc == Conformal_scheme::INVERSIVE_DISTANCE ? inversive_converges : virtual_converges)
        converges = converges || std::string(f) == file;
      if(converges) {
        RF_CHECK_MSG(r.status == Status::OK, ctx + ": " + RF::status_name(r.status) + " " + r.message);
        std::vector<double> k;
        const bool valid = r.status == Status::OK && curvature_of(itr, lengths, k);
        double err = 0;
        for(Index v = 0; valid && v < Index(k.size()); ++v) if(!itr.is_boundary_vertex(v)) err = std::max(err, std::abs(k[v]));
        RF_CHECK_MSG(valid && err <= 1e-10, ctx + ": recomputed interior curvature " + std::to_string(err)); // the accuracy
      } else {
        RF_EXPECT_LIMITATION(ctx + ", fixed triangulation", std::string("the ") + name(sc) +
                             " radii leave the valid triangles of the fixed triangulation", "TRIANGLE_INEQUALITY_VIOLATED", RF::status_name(r.status));
      }
    }
  }
}

/// the dynamic flips are for inversive distance and virtual radius only
static void test_dynamic_flips_refusals()
{
  const Itr disk = grid_disk(5, 0.2, 3);
  const RF::Flow_target target = RF::make_free_boundary_target(disk);
  for(Conformal_scheme sc : {Conformal_scheme::VERTEX_SCALING, Conformal_scheme::THURSTON, Conformal_scheme::TANGENTIAL}) {
    RF::Flow_settings st = settings_for(sc);
    st.dynamic_flips = true;
    std::vector<double> u;
    RF_CHECK_MSG(RF::compute_ricci_flow(disk, target, u, st, RF::Flow_callbacks()).status == Status::INVALID_PARAMETER,
                 "dynamic flips refused with " + name(sc));
  }
}

static const Itr& test_disk() { static const Itr d = grid_disk(7, 0.35, 21); return d; }
static const Itr& test_sphere() { static const Itr s = jittered_sphere(5); return s; }

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "initial structure", test_initial_structure, Needs::NOTHING },
    { "power centre", test_power_centre, Needs::NOTHING },
    { "hessian", [] {
        fd_hessian_check(test_disk(), "jittered disk", 0.3, 1);
        fd_hessian_check(test_sphere(), "jittered sphere", 0.3, 2);
      }, Needs::NOTHING },
    { "newton recovery", [] {
        test_newton_recovery(test_disk(), "jittered disk", false);
        test_newton_recovery(test_sphere(), "jittered sphere", true);
      }, Needs::NOTHING },
    { "planar kept", test_planar_kept, Needs::NOTHING },
    { "own curvature", [] {
        test_own_curvature(test_disk(), "jittered disk");
        test_own_curvature(test_sphere(), "jittered sphere");
      }, Needs::NOTHING },
    { "refusals", test_refusals, Needs::NOTHING },
    { "dynamic flips refusals", test_dynamic_flips_refusals, Needs::NOTHING },
    { "figure 4", test_figure4, Needs::CORPUS },
    { "needle disks", test_corpus_needles, Needs::CORPUS },
    { "disk corpus", test_disk_corpus_schemes, Needs::CORPUS },
  });
}
