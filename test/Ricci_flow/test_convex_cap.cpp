// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the convex-cap embedding (internal/Prism.h, convex_cap_embedding.h):
//  (a) one prism: the closed forms against the paper's Algorithm 1 (explicit coordinates and
//      face normals), the derivatives d omega / d h against central differences, and the exact
//      existence test on exactly degenerate data (Pythagorean triples) and one ulp away;
//  (b) the functional on a cap with fixed triangulation: kappa = 0 and theta < pi at the true
//      heights, dS/dh = kappa and the Hessian d kappa / d h against central differences,
//      H(0) = 0;
//  (c) reconstruction (on intrinsic triangulations, and on CGAL::Surface_mesh and
//      CGAL::Polyhedron_3 through the mesh-level overload and a property map): random points of an ellipse disk lifted to a concave paraboloid (the
//      lift over the Delaunay triangulation of the affine image circle is convex), only the edge
//      lengths kept; the heights, the planar positions (up to a rigid motion) and the lengths
//      are recovered (up to 10k vertices, where the start-up has to raise a vertex stuck below
//      its neighbours; the raise is checked on its own); also from a triangulation scrambled by
//      intrinsic flips (the embedding must flip back), from a warm start, and by gradient ascent;
//  (d) refusals: negative interior curvature, boundary angle sums = pi and > pi, not a disk,
//      bad lengths; interruption leaves a consistent partial state; a convex polytope whose
//      upper surface overhangs its base (CAP_OVERHANGS) and its non-overhanging siblings (OK);
//  (e) corpus (`--part corpus`): disk/bff_hemisphere.obj (an admissible metric: must embed), and
//      corpus disks flowed to convex targets (igl_camelhead: the envelope start; lion-head:
//      overhang at eps 0.05, graph at 0.1); lengths and convexity recomputed from the positions;
//  (f) conformal_deformation.h: max_dihedral_excess() on analytic pyramids and the deformation
//      sequence of the bundled nefertiti, frame by frame (include/deformation_tests.h).

#include <CGAL/Ricci_flow/convex_cap_embedding.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <boost/property_map/property_map.hpp>
#include <map>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "ricci_flow_test.h"
#include "deformation_tests.h"

/// the full symmetric matrix of a lower-triangle sparse matrix
static Eigen::MatrixXd full_symmetric(const Eigen::SparseMatrix<double>& A)
{
  Eigen::MatrixXd L = Eigen::MatrixXd(A);
  Eigen::MatrixXd F = L + L.transpose();
  F.diagonal() = L.diagonal();
  return F;
}

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;

static const double PI = 3.14159265358979323846;

typedef std::array<double, 3> P3;

static P3 sub(const P3& a, const P3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
static P3 cross(const P3& a, const P3& b)
{ return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}}; }
static double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double norm(const P3& a) { return std::sqrt(dot(a, a)); }
static double angle_between(const P3& a, const P3& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

// =============================================================================================
// (a) one prism

static void test_prism_closed_forms()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double err_alg1 = 0, err_len = 0, err_dw = 0, err_sym = 0;
  int tried = 0, valid = 0;
  while(valid < 2000 && tried < 100000) {
    ++tried;
    double l[3] = {0.5 + U(rng), 0.5 + U(rng), 0.5 + U(rng)};
    if(!RF::internal::is_valid_euclidean_triangle(l[0], l[1], l[2])) continue;
    double h[3] = {0.6 * (U(rng) - 0.5), 0.6 * (U(rng) - 0.5), 0.6 * (U(rng) - 0.5)};
    RF::internal::Prism p;
    if(!RF::internal::compute_prism(l, h, p)) continue;
    ++valid;
    // Algorithm 1: v0 = (0,0,h0), v1 = (lbar_01, 0, h1), v2 = (lbar_20 cos w0, lbar_20 sin w0, h2)
    const P3 v[3] = {{{0, 0, h[0]}}, {{p.lbar[0], 0, h[1]}},
                     {{p.lbar[2] * std::cos(p.omega[0]), p.lbar[2] * std::sin(p.omega[0]), h[2]}}};
    for(int k = 0; k < 3; ++k) err_len = (std::max)(err_len, std::abs(norm(sub(v[(k + 1) % 3], v[k])) - l[k]));
    const P3 n_top = cross(sub(v[1], v[0]), sub(v[2], v[0])); // outward (up): the projection is CCW
    for(int k = 0; k < 3; ++k) {
      const P3 e = sub(v[(k + 1) % 3], v[k]);
      const P3 n_side = {{e[1], -e[0], 0.0}};                   // outward normal of the vertical face
      const double alpha = PI - angle_between(n_top, n_side);
      err_alg1 = (std::max)(err_alg1, std::abs(alpha - p.alpha[k]));
      // projected angles from the coordinates
      const P3 a = sub(v[(k + 1) % 3], v[k]), b = sub(v[(k + 2) % 3], v[k]);
      const P3 a2 = {{a[0], a[1], 0}}, b2 = {{b[0], b[1], 0}};
      err_alg1 = (std::max)(err_alg1, std::abs(angle_between(a2, b2) - p.omega[k]));
      err_alg1 = (std::max)(err_alg1, std::abs(std::atan2(1.0, p.cot_alpha[k]) - p.alpha[k]));
    }
    // d omega_a / d h_b by central differences
    const double eps = 1e-6;
    for(int b = 0; b < 3; ++b) {
      double hp[3] = {h[0], h[1], h[2]}, hm[3] = {h[0], h[1], h[2]};
      hp[b] += eps; hm[b] -= eps;
      RF::internal::Prism pp, pm;
      if(!RF::internal::compute_prism(l, hp, pp) || !RF::internal::compute_prism(l, hm, pm)) continue;
      for(int a = 0; a < 3; ++a) {
        const double fd = (pp.omega[a] - pm.omega[a]) / (2 * eps);
        double formula;
        if(a == b) formula = -(p.d_omega[a] + p.d_omega[(a + 2) % 3]); // edges a and a-1 touch corner a
        else if(b == (a + 1) % 3) formula = p.d_omega[a];
        else formula = p.d_omega[b];                                  // edge b joins b and b+1 = a
        err_dw = (std::max)(err_dw, std::abs(fd - formula) / (1 + std::abs(formula)));
      }
    }
    // symmetric form: d omega_a/d h_b = -l cot alpha / lbar^2
    for(int k = 0; k < 3; ++k)
      err_sym = (std::max)(err_sym, std::abs(p.d_omega[k] + l[k] * p.cot_alpha[k] / p.lbar2[k]) / (1 + std::abs(p.d_omega[k])));
  }
  std::printf("prism: %d valid of %d; Algorithm 1 vs closed forms %.2e, 3D lengths %.2e, d omega/d h vs FD %.2e, "
              "-l cot(alpha)/lbar^2 form %.2e\n", valid, tried, err_alg1, err_len, err_dw, err_sym);
  RF_CHECK(valid == 2000);
  RF_CHECK(err_alg1 < 1e-10);
  RF_CHECK(err_len < 1e-12);
  RF_CHECK(err_dw < 1e-6);
  RF_CHECK(err_sym < 1e-12);
  // flat prism: alpha = pi/2, no derivative
  {
    const double l[3] = {3, 4, 5}, h[3] = {0, 0, 0};
    RF::internal::Prism p;
    RF_CHECK(RF::internal::compute_prism(l, h, p));
    for(int k = 0; k < 3; ++k) { RF_CHECK(p.alpha[k] == PI / 2); RF_CHECK(p.d_omega[k] == 0); }
  }
}

static void test_prism_exact_checks()
{
  typedef RF::internal::Prism_validity V;
  RF::internal::Prism p;
  V why;
  // l = (5, 5, 6), heights (0, 4, 0): lbar = (3, 3, 6), exactly degenerate (a vertical triangle)
  {
    const double l[3] = {5, 5, 6};
    double h[3] = {0, 4, 0};
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::DEGENERATE_BASE);
    RF_CHECK(!RF::internal::compute_prism(l, h, p, &why) && why == V::DEGENERATE_BASE);
    h[1] = std::nextafter(4.0, 0.0); // lbar slightly longer than 3: valid, by a hair
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::VALID);
    h[1] = std::nextafter(4.0, 5.0);
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::DEGENERATE_BASE);
    RF_CHECK(!RF::internal::compute_prism(l, h, p));
  }
  // |h_0 - h_1| = l_01 exactly: vertical edge; one ulp less: the edge exists but the base is
  // degenerate (lbar_01 ~ 3e-8 < 6 - 5)
  {
    const double l[3] = {5, 5, 6};
    double h[3] = {0, 5, 0};
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::VERTICAL_EDGE);
    RF_CHECK(!RF::internal::compute_prism(l, h, p, &why) && why == V::VERTICAL_EDGE);
    h[1] = 7;
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::VERTICAL_EDGE);
    h[1] = std::nextafter(5.0, 0.0);
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::DEGENERATE_BASE);
    const double inf = std::numeric_limits<double>::infinity();
    h[1] = inf;
    RF_CHECK(!RF::internal::compute_prism(l, h, p));
    h[1] = std::nan("");
    RF_CHECK(!RF::internal::compute_prism(l, h, p));
  }
  // an exact tie far from the fast path's margins is still found: lbar = (4, 4, 8) x 2^-30
  {
    const double s = std::ldexp(1.0, -30);
    const double l[3] = {5 * s, 5 * s, 8 * s};
    double h[3] = {0, 3 * s, 0}; // lbar = (4, 4, 8) s: degenerate
    RF_CHECK(RF::internal::prism_validity_exact(l, h) == V::DEGENERATE_BASE);
    RF_CHECK(!RF::internal::compute_prism(l, h, p));
    h[1] = 3 * s * (1 - 1e-12);
    RF_CHECK(RF::internal::compute_prism(l, h, p));
  }
}

// =============================================================================================
// caps

struct Cap_mesh
{
  std::vector<P3> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  double H = 0;
  std::size_t boundary = 0; // the first `boundary` points are on the ellipse
};

/// jittered grid points in the unit circle (u, v), boundary points on the circle; mapped to the
/// ellipse (a u, b v) and lifted to z = H (1 - u^2 - v^2); triangulated by the Delaunay
/// triangulation of (u, v), which makes the lift convex (upper hull of a concave paraboloid)
static Cap_mesh make_paraboloid_cap(std::size_t n_target, double a, double b, double H, unsigned seed)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> DT;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  // interior spacing s: pi / s^2 ~ n; boundary points about s apart
  const double s = std::sqrt(PI / double(n_target));
  const std::size_t m = (std::max)(std::size_t(8), std::size_t(2 * PI / s));
  std::vector<std::pair<K::Point_2, std::size_t> > pts;
  std::vector<std::array<double, 2> > uv;
  for(std::size_t k = 0; k < m; ++k) {
    const double t = 2 * PI * (double(k) + 0.3 * U(rng)) / double(m);
    uv.push_back({{std::cos(t), std::sin(t)}});
  }
  // interior points inside the boundary polygon with a margin
  const double r_max = std::cos(PI / double(m) * 1.6) - 0.3 * s;
  for(double x = -1; x <= 1; x += s)
    for(double y = -1; y <= 1; y += s) {
      const double px = x + 0.35 * s * U(rng), py = y + 0.35 * s * U(rng);
      if(px * px + py * py < r_max * r_max) uv.push_back({{px, py}});
    }
  Cap_mesh c;
  c.H = H;
  c.boundary = m;
  for(std::size_t i = 0; i < uv.size(); ++i) {
    const double u = uv[i][0], v = uv[i][1];
    c.points.push_back({{a * u, b * v, i < m ? 0.0 : H * (1 - u * u - v * v)}});
    pts.emplace_back(K::Point_2(u, v), i);
  }
  DT dt(pts.begin(), pts.end());
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    c.triangles.push_back({{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}});
  return c;
}

static bool build_itr(const Cap_mesh& c, Itr& itr)
{
  std::vector<double> lengths(3 * c.triangles.size());
  for(std::size_t f = 0; f < c.triangles.size(); ++f)
    for(int k = 0; k < 3; ++k)
      lengths[3 * f + k] = norm(sub(c.points[c.triangles[f][(k + 1) % 3]], c.points[c.triangles[f][k]]));
  return itr.build(c.points.size(), c.triangles, lengths) == Status::OK && itr.number_of_vertices() == c.points.size();
}

static std::set<std::pair<Index, Index> > edge_set(const Itr& t)
{
  std::set<std::pair<Index, Index> > s;
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index g = t.edge_halfedge(e);
    s.emplace((std::min)(t.origin(g), t.target(g)), (std::max)(t.origin(g), t.target(g)));
  }
  return s;
}

/// the errors of a result against the original cap: heights (relative to H), planar positions
/// after the best rigid motion (relative to the diameter), 3D lengths of the input edges
struct Cap_errors { double height = 0, planar = 0, input_lengths = 0; };

static Cap_errors compare(const Cap_mesh& c, const Itr& itr, const std::vector<double>& lengths, const RF::Cap_result& r)
{
  Cap_errors e;
  const std::size_t nv = c.points.size();
  if(r.positions.size() != nv) { e.height = e.planar = e.input_lengths = HUGE_VAL; return e; }
  for(std::size_t v = 0; v < nv; ++v) e.height = (std::max)(e.height, std::abs(r.heights[v] - c.points[v][2]) / c.H);
  double cx = 0, cy = 0, dx = 0, dy = 0;
  for(std::size_t v = 0; v < nv; ++v) { cx += c.points[v][0]; cy += c.points[v][1]; dx += r.positions[v][0]; dy += r.positions[v][1]; }
  cx /= nv; cy /= nv; dx /= nv; dy /= nv;
  double sxx = 0, sxy = 0, diam = 0;
  for(std::size_t v = 0; v < nv; ++v) {
    const double x = c.points[v][0] - cx, y = c.points[v][1] - cy, X = r.positions[v][0] - dx, Y = r.positions[v][1] - dy;
    sxx += x * X + y * Y; sxy += x * Y - y * X;
    diam = (std::max)(diam, 2 * std::hypot(x, y));
  }
  const double th = std::atan2(sxy, sxx), ct = std::cos(th), st = std::sin(th);
  for(std::size_t v = 0; v < nv; ++v) {
    const double x = c.points[v][0] - cx, y = c.points[v][1] - cy, X = r.positions[v][0] - dx, Y = r.positions[v][1] - dy;
    e.planar = (std::max)(e.planar, std::hypot(ct * x - st * y - X, st * x + ct * y - Y) / diam);
  }
  for(Index g = 0; g < Index(itr.number_of_halfedges()); ++g) {
    const double l = lengths[itr.edge(g)];
    const double d = norm(sub(r.positions[itr.target(g)], r.positions[itr.origin(g)]));
    e.input_lengths = (std::max)(e.input_lengths, std::abs(d - l) / l);
  }
  return e;
}

// =============================================================================================
// (b) the functional with a fixed triangulation

static void test_functional_derivatives()
{
  const Cap_mesh c = make_paraboloid_cap(60, 1.4, 1.0, 0.8, 11);
  Itr itr;
  RF_CHECK(build_itr(c, itr));
  const std::size_t nv = itr.number_of_vertices();
  RF::internal::Cap_state s;
  s.tri = itr; s.len = itr.lengths();
  s.h.assign(nv, 0.0);
  for(std::size_t v = 0; v < nv; ++v) s.h[v] = c.points[v][2];
  RF_CHECK(s.compute_prisms());
  s.compute_curvatures();
  double max_theta = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) if(!itr.is_boundary_edge(e)) max_theta = (std::max)(max_theta, s.theta(e));
  std::printf("true cap (%zu vertices): max |kappa| = %.2e, max theta - pi = %.3f\n", nv, s.max_defect(), max_theta - PI);
  RF_CHECK(s.max_defect() < 1e-12);
  RF_CHECK(max_theta < PI);

  std::vector<Index> unknown(nv, Itr::null()), interior;
  for(Index v = 0; v < Index(nv); ++v) if(!itr.is_boundary_vertex(v)) { unknown[v] = Index(interior.size()); interior.push_back(v); }
  const std::size_t n = interior.size();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double err_grad = 0, err_hess = 0, err_sym = 0;
  int configs = 0, reflex_configs = 0;
  for(int trial = 0; trial < 400 && configs < 4; ++trial) {
    RF::internal::Cap_state t = s;
    for(Index v : interior) t.h[v] = c.points[v][2] * (1 + 0.1 * U(rng));
    if(!t.compute_prisms()) continue;
    t.compute_curvatures();
    ++configs;
    double mt = 0;
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) if(!itr.is_boundary_edge(e)) mt = (std::max)(mt, t.theta(e));
    if(mt > PI) ++reflex_configs;
    Eigen::SparseMatrix<double> A;
    RF::internal::cap_negative_hessian(t, unknown, n, 0.0, A);
    Eigen::MatrixXd Hf = -full_symmetric(A);
    Eigen::MatrixXd Hd(n, n);
    const double eps = 1e-6;
    for(std::size_t j = 0; j < n; ++j) {
      RF::internal::Cap_state p = t, m = t;
      p.h[interior[j]] += eps; m.h[interior[j]] -= eps;
      RF_CHECK(p.compute_prisms() && m.compute_prisms());
      p.compute_curvatures(); m.compute_curvatures();
      const double g = (p.S - m.S) / (2 * eps);
      err_grad = (std::max)(err_grad, std::abs(g - t.kappa[interior[j]]));
      for(std::size_t i = 0; i < n; ++i) Hd(Eigen::Index(i), Eigen::Index(j)) = (p.kappa[interior[i]] - m.kappa[interior[i]]) / (2 * eps);
    }
    const double sc = Hd.cwiseAbs().maxCoeff();
    err_hess = (std::max)(err_hess, (Hd - Hf).cwiseAbs().maxCoeff() / sc);
    err_sym = (std::max)(err_sym, (Hd - Hd.transpose()).cwiseAbs().maxCoeff() / sc);
  }
  std::printf("functional (%zu unknowns, %d configs, %d with reflex edges): dS/dh vs kappa %.2e, "
              "Hessian vs FD (rel.) %.2e, FD symmetry %.2e\n", n, configs, reflex_configs, err_grad, err_hess, err_sym);
  RF_CHECK(configs == 4);
  RF_CHECK(err_grad < 1e-6);
  RF_CHECK(err_hess < 1e-6);
  RF_CHECK(err_sym < 1e-6);
  // negative definite at the true heights (Cholesky of -H succeeds)
  {
    Eigen::SparseMatrix<double> A;
    RF::internal::cap_negative_hessian(s, unknown, n, 0.0, A);
    RF::internal::Sparse_cholesky ch;
    RF_CHECK(ch.analyze(A) && ch.factorize(A));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(full_symmetric(A));
    std::printf("  -H at the cap: smallest eigenvalue %.3e, largest %.3e\n", es.eigenvalues()[0], es.eigenvalues()[Eigen::Index(n) - 1]);
    RF_CHECK(es.eigenvalues()[0] > 0);
  }
  // h = 0: all prisms flat, the Hessian vanishes, kappa = metric curvature K
  {
    RF::internal::Cap_state z = s;
    std::fill(z.h.begin(), z.h.end(), 0.0);
    RF_CHECK(z.compute_prisms());
    z.compute_curvatures();
    Eigen::SparseMatrix<double> A;
    RF::internal::cap_negative_hessian(z, unknown, n, 0.0, A);
    double mx = 0;
    for(int k = 0; k < A.outerSize(); ++k)
      for(Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) mx = (std::max)(mx, std::abs(it.value()));
    RF_CHECK(mx == 0);
    double kmin = HUGE_VAL;
    for(Index v : interior) kmin = (std::min)(kmin, z.kappa[v]);
    RF_CHECK(kmin > 0); // the metric curvature of a strictly convex cap
  }
}

// =============================================================================================
// (c) reconstruction

static void run_reconstruction(const char* name, std::size_t n_target, double a, double b, double H, unsigned seed,
                               std::size_t max_newton, bool print_only_timing = false)
{
  const Cap_mesh c = make_paraboloid_cap(n_target, a, b, H, seed);
  Itr itr;
  RF_CHECK(build_itr(c, itr));
  const std::vector<double> lengths = itr.lengths();
  const RF::Cap_result r = RF::convex_cap_embedding(itr, lengths);
  const Cap_errors e = compare(c, itr, lengths, r);
  const bool same_edges = r.status == Status::OK && edge_set(r.triangulation) == edge_set(itr);
  std::printf("%s: %zu vertices (%zu boundary), a=%.2f b=%.2f H=%.2f: %s, %zu Newton steps (+%zu start, %zu raised), "
              "%zu flips, max|kappa| %.2e, height err %.2e H, planar err %.2e diam, length err %.2e (cap edges %.2e), "
              "same triangulation %d, %.3f s\n",
              name, c.points.size(), c.boundary, a, b, H, RF::status_name(r.status), r.iterations, r.start_attempts,
              r.start_raised_vertices, r.flips, r.max_defect, e.height, e.planar, e.input_lengths, r.max_relative_length_error, int(same_edges), r.seconds);
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  RF_CHECK(r.iterations <= max_newton);
  RF_CHECK(r.max_defect <= 1e-11);
  RF_CHECK(e.height <= 1e-8);
  RF_CHECK(e.planar <= 1e-8);
  RF_CHECK(e.input_lengths <= 1e-10);
  RF_CHECK(r.max_relative_length_error <= 1e-10);
  RF_CHECK(same_edges);
  (void)print_only_timing;
}

/// the start-up repair on the configuration that needs it: the torsion start of the 10k-vertex
/// ellipse cap. The flips get stuck at reflex edges with non-convex quads around a vertex below
/// its neighbours; raising it (cap_raise_vertex) makes its edges convex with the least raise
/// (to the bisection's 1e-3), keeps every prism, and lets the flips finish
static void test_start_raise()
{
  const Cap_mesh c = make_paraboloid_cap(10000, 1.5, 1.0, 0.8, 6);
  Itr itr;
  RF_CHECK(build_itr(c, itr));
  const std::vector<double> g = RF::internal::cap_torsion_shape(itr, itr.lengths());
  RF_CHECK(g.size() == itr.number_of_vertices());
  RF::internal::Cap_state s;
  s.tri = itr; s.len = itr.lengths(); s.h.assign(g.size(), 0.0);
  for(Index v = 0; v < Index(g.size()); ++v) if(!itr.is_boundary_vertex(v)) s.h[v] = 0.5 * g[v];
  RF_CHECK(s.compute_prisms());
  std::vector<Index> stuck;
  RF_CHECK(RF::internal::cap_make_convex(s, 1e-12, stuck));
  RF_CHECK(!stuck.empty()); // (if the generator changes and this fails, find another stuck start)
  if(stuck.empty()) return;
  const Index v = RF::internal::cap_reflex_end(s, stuck[0]);
  RF_CHECK(v != Itr::null() && !s.tri.is_boundary_vertex(v));
  if(v == Itr::null()) return;
  std::vector<Index> out;
  s.tri.for_each_outgoing(v, [&](Index h) { out.push_back(h); });
  auto theta_max_at_v = [&](RF::internal::Cap_state& t) {
    double m = -HUGE_VAL;
    for(Index h : out) m = (std::max)(m, t.theta(t.tri.edge(h)));
    return m;
  };
  const double before = theta_max_at_v(s) - PI, h0 = s.h[v];
  const std::size_t n_stuck = stuck.size();
  RF_CHECK(RF::internal::cap_raise_vertex(s, v));
  const double d = s.h[v] - h0;
  RF::internal::Cap_state t = s;
  RF_CHECK(t.compute_prisms()); // every prism, from scratch
  const double after = theta_max_at_v(t) - PI;
  RF::internal::Cap_state u = s;
  u.h[v] = h0 + 0.99 * d;
  RF_CHECK(u.compute_prisms());
  const double below = theta_max_at_v(u) - PI;
  const std::size_t flips0 = s.flips;
  const bool ok = RF::internal::cap_make_convex(s, 1e-12, stuck);
  std::printf("start-up raise: %zu stuck reflex edges at vertex %u (degree %zu), raised by %.3e: max theta - pi "
              "at it %.3e -> %.3e (%.3e at 0.99 of the raise); then %zu more flips, %zu stuck\n", n_stuck, v,
              out.size(), d, before, after, below, s.flips - flips0, stuck.size());
  RF_CHECK(d > 0);
  RF_CHECK(before > 0 && after <= 0 && below >= 0);
  RF_CHECK(ok && stuck.empty());

  // the default start on the same cap: the torsion shape raised to its concave envelope lies in
  // the domain without any vertex raise of the old kind, and lies above the torsion shape at its
  // own scale (the pass only raises; the scale c is the same for the whole shape)
  std::size_t raises = 0;
  const std::vector<double> he = RF::internal::cap_envelope_start(itr, itr.lengths(), &raises);
  RF_CHECK(he.size() == itr.number_of_vertices());
  if(he.size() != itr.number_of_vertices()) return;
  RF::internal::Cap_state w;
  w.tri = itr; w.len = itr.lengths(); w.h = he;
  RF_CHECK(w.compute_prisms());
  RF_CHECK(RF::internal::cap_make_convex(w, 1e-12, stuck) && stuck.empty());
  // he = c (g + raises) for one c: the smallest ratio he / g over the interior is that c, and no
  // ratio is below it (raised vertices have larger ratios)
  double cmin = HUGE_VAL, cmax = 0;
  for(Index x = 0; x < Index(g.size()); ++x)
    if(!itr.is_boundary_vertex(x) && g[x] > 0) { cmin = (std::min)(cmin, he[x] / g[x]); cmax = (std::max)(cmax, he[x] / g[x]); }
  std::printf("envelope start on the same cap: %zu raises, in the domain, he / g in [%.4g, %.4g]\n", raises, cmin, cmax);
  RF_CHECK(cmin > 0 && cmin <= cmax);
}

/// the same cap, but first the triangulation is scrambled by intrinsic (isometric) flips of
/// random edges with convex quads: the geodesic edges cross the cap's ridges, so the embedding
/// has to flip back to the convex triangulation
static void test_scrambled_triangulation()
{
  const Cap_mesh c = make_paraboloid_cap(800, 1.3, 1.0, 0.7, 5);
  Itr itr;
  RF_CHECK(build_itr(c, itr));
  const Itr original = itr;
  RF::internal::Cap_state s;
  s.tri = itr; s.len = itr.lengths();
  std::mt19937 rng(9);
  std::size_t done = 0;
  for(int k = 0; k < 4000 && done < 300; ++k) {
    const Index e = Index(rng() % itr.number_of_edges());
    if(s.tri.is_boundary_edge(e)) continue;
    const double l = RF::internal::cap_flip_length(s, e);
    if(!(l > 0)) continue;
    if(!s.tri.flip_edge(e)) continue;
    s.len[e] = l;
    ++done;
  }
  const std::size_t changed = [&]() {
    const auto a = edge_set(original), b = edge_set(s.tri);
    std::size_t d = 0;
    for(const auto& x : b) d += a.count(x) ? 0 : 1;
    return d;
  }();
  const RF::Cap_result r = RF::convex_cap_embedding(s.tri, s.len);
  const Cap_errors e = compare(c, s.tri, s.len, r);
  // the input edges are geodesics of the cap, not straight: check the final triangulation instead
  const bool same_edges = r.status == Status::OK && edge_set(r.triangulation) == edge_set(original);
  std::printf("scrambled (%zu flips, %zu edges not in the convex triangulation): %s, %zu Newton steps, %zu flips, "
              "max|kappa| %.2e, height err %.2e H, planar err %.2e, cap edge lengths %.2e, back to the convex "
              "triangulation %d, %.3f s\n", done, changed, RF::status_name(r.status), r.iterations, r.flips,
              r.max_defect, e.height, e.planar, r.max_relative_length_error, int(same_edges), r.seconds);
  RF_CHECK(changed > 50); // a precondition: the scramble moved a good part of the 300 flipped edges off the convex triangulation
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  RF_CHECK(r.flips >= changed);
  RF_CHECK(e.height <= 1e-8);
  RF_CHECK(e.planar <= 1e-8);
  RF_CHECK(r.max_relative_length_error <= 1e-10);
  RF_CHECK(same_edges);
}

/// a sharp pyramid (apex j at height 6 over a regular octagon of radius 1; a flat vertex k on the
/// ridge from j to b0, 5 % of the way down): the intrinsic Delaunay triangulation of its metric
/// holds the apex in a self-folded triangle (j has angle 1.0 and k is 20 times nearer than its
/// other neighbours). The embedding unfolds it by a Euclidean flip of the loop, makes none itself,
/// and reconstructs the pyramid, as from the original triangulation. (Without the unfolding the
/// iteration converges too, its weighted Delaunay flips remove the face: the Izmestiev functional
/// is defined on any triangulation; the check is that the output is a triangulation of a cap.)
static void test_self_folded_input()
{
  Cap_mesh c;
  const std::size_t m = 8;
  c.H = 6;
  c.boundary = m;
  for(std::size_t i = 0; i < m; ++i) c.points.push_back({{std::cos(2 * PI * double(i) / double(m)), std::sin(2 * PI * double(i) / double(m)), 0.0}});
  const std::size_t j = m, k = m + 1;
  c.points.push_back({{0.0, 0.0, c.H}});
  const double t = 0.05;
  c.points.push_back({{t * c.points[0][0], t * c.points[0][1], (1 - t) * c.H}});
  for(std::size_t i = 1; i + 1 < m; ++i) c.triangles.push_back({{i, i + 1, j}});
  c.triangles.push_back({{m - 1, 0, k}}); c.triangles.push_back({{m - 1, k, j}});
  c.triangles.push_back({{0, 1, k}}); c.triangles.push_back({{k, 1, j}});
  Itr itr;
  RF_CHECK(build_itr(c, itr));
  Itr folded = itr;
  folded.set_self_folded_triangles(true);
  std::vector<double> fl = itr.lengths();
  const RF::Flip_result fr = RF::flip_to_delaunay(folded, fl, 0, RF::Flip_rule::EUCLIDEAN);
  RF_CHECK_MSG(fr.status == Status::OK && folded.number_of_self_folded_faces() == 1,
               "sharp pyramid: its Delaunay triangulation has a self-folded face, " + std::to_string(folded.number_of_self_folded_faces()));
  const RF::Cap_result a = RF::convex_cap_embedding(itr, itr.lengths());
  const RF::Cap_result b = RF::convex_cap_embedding(folded, fl);
  RF_CHECK_MSG(a.status == Status::OK && b.status == Status::OK, "sharp pyramid: " + a.message + " / " + b.message);
  if(a.status != Status::OK || b.status != Status::OK) return;
  RF_CHECK(b.triangulation.number_of_self_folded_faces() == 0 && !b.triangulation.self_folded_triangles());
  const Cap_errors ea = compare(c, itr, itr.lengths(), a), eb = compare(c, folded, fl, b);
  std::printf("sharp pyramid: %zu Delaunay flips, self-folded input: %s, %zu Newton, height err %.2e H, planar %.2e "
              "(original triangulation: %.2e, %.2e)\n", fr.flips, RF::status_name(b.status), b.iterations, eb.height, eb.planar, ea.height, ea.planar);
  // the manual's figures (RFCapsTarget): heights to 1e-14 of the apex height, planar positions to
  // 3e-14 of the diameter (measured 8.9e-16 and 1.5e-14 from the self-folded triangulation)
  RF_CHECK_LE(ea.height, 1e-14);
  RF_CHECK_LE(ea.planar, 3e-14);
  // (the Delaunay edges are geodesics over the ridges, not straight: the cap's own edges are checked)
  RF_CHECK_LE(eb.height, 1e-14);
  RF_CHECK_LE(eb.planar, 3e-14);
  RF_CHECK_LE(b.max_relative_length_error, 1e-13);
}

static void test_warm_start_and_gradient_ascent()
{
  const Cap_mesh c = make_paraboloid_cap(120, 1.2, 1.0, 0.6, 21);
  Itr itr;
  RF_CHECK(build_itr(c, itr));
  const std::size_t nv = itr.number_of_vertices();
  // warm start close to the solution: few Newton steps
  {
    RF::Cap_settings st;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    st.initial_heights.resize(nv);
    for(std::size_t v = 0; v < nv; ++v) st.initial_heights[v] = c.points[v][2] * (1 + 1e-3 * U(rng));
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths(), st);
    const Cap_errors e = compare(c, itr, itr.lengths(), r);
    std::printf("warm start (1e-3 perturbation): %s, %zu Newton steps, start attempts %zu, height err %.2e\n",
                RF::status_name(r.status), r.iterations, r.start_attempts, e.height);
    RF_CHECK(r.status == Status::OK && r.start_attempts == 1 && r.iterations <= 5 && e.height <= 1e-8);
  }
  // gradient ascent (the paper's Algorithm 2), with a visitor recording the defect
  {
    RF::Cap_settings st;
    st.method = RF::Cap_method::GRADIENT_ASCENT;
    st.accuracy = 1e-5; // slow (linear rate): the option is for animations
    st.max_iterations = 20000;
    std::size_t calls = 0;
    st.visitor = [&](const RF::Cap_progress& p) { ++calls; return p.heights != nullptr && p.heights->size() == nv; };
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths(), st);
    const Cap_errors e = compare(c, itr, itr.lengths(), r);
    std::printf("gradient ascent: %s, %zu steps, max|kappa| %.2e, height err %.2e H, %.3f s\n",
                RF::status_name(r.status), r.iterations, r.max_defect, e.height, r.seconds);
    RF_CHECK_MSG(r.status == Status::OK, r.message);
    RF_CHECK(calls == r.iterations + 1);
    RF_CHECK(e.height <= 1e-3);
  }
  // interruption: consistent partial state
  {
    RF::Cap_settings st;
    st.visitor = [](const RF::Cap_progress& p) { return p.iteration < 2; };
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths(), st);
    RF_CHECK(r.status == Status::INTERRUPTED);
    RF_CHECK(r.iterations == 2 && r.positions.empty() && r.heights.size() == nv);
    RF::internal::Cap_state s;
    s.tri = r.triangulation; s.len = r.lengths; s.h = r.heights;
    RF_CHECK(s.compute_prisms());
    s.compute_curvatures();
    double mt = 0;
    for(Index e = 0; e < Index(s.tri.number_of_edges()); ++e) if(!s.tri.is_boundary_edge(e)) mt = (std::max)(mt, s.theta(e));
    RF_CHECK(mt <= PI + 1e-12);
    RF_CHECK(s.max_defect() == r.max_defect && r.max_defect > 0);
    // the defect recomputed here from the returned heights and lengths: 2 pi minus the angle sums
    // of the prisms' projected triangles, sides sqrt(l^2 - (h_i - h_j)^2)
    std::vector<double> lbar(r.lengths.size());
    for(Index e = 0; e < Index(lbar.size()); ++e) {
      const Index g = r.triangulation.edge_halfedge(e);
      const long double dh = (long double)r.heights[r.triangulation.origin(g)] - r.heights[r.triangulation.target(g)], l = r.lengths[e];
      lbar[e] = double(std::sqrt(l * l - dh * dh));
    }
    const std::vector<double> kappa = deformation_tests::independent_curvature(r.triangulation, lbar);
    double kmax = 0;
    for(Index v = 0; v < Index(nv); ++v) if(!r.triangulation.is_boundary_vertex(v)) kmax = (std::max)(kmax, std::abs(kappa[v]));
    RF_CHECK_MSG(std::abs(kmax - r.max_defect) <= 1e-13 * (1 + r.max_defect),
                 "interrupted: max |kappa| " + std::to_string(r.max_defect) + ", recomputed " + std::to_string(kmax));
    for(std::size_t v = 0; v < nv; ++v) if(itr.is_boundary_vertex(Index(v))) RF_CHECK(r.heights[v] == 0);
  }
}

// =============================================================================================
// (d) refusals

static void test_refusals()
{
  // the time limit holds during the start-up too (the envelope pass checks it every round)
  {
    const Cap_mesh c = make_paraboloid_cap(2000, 1.4, 1.0, 0.7, 8);
    Itr itr;
    RF_CHECK(build_itr(c, itr));
    RF::Cap_settings s;
    s.maximum_running_time = 1e-9;
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths(), s);
    RF_CHECK_MSG(r.status == Status::TIME_LIMIT_REACHED, r.message);
    RF_CHECK(r.positions.empty());
  }
  // seven equilateral triangles around a vertex: angle sum 7 pi/3 > 2 pi (a saddle)
  {
    std::vector<std::array<std::size_t, 3> > tris;
    for(std::size_t i = 0; i < 7; ++i) tris.push_back({{0, 1 + i, 1 + (i + 1) % 7}});
    Itr itr;
    RF_CHECK(itr.build(8, tris, std::vector<double>(21, 1.0)) == Status::OK);
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths());
    std::printf("saddle: %s: %s\n", RF::status_name(r.status), r.message.c_str());
    RF_CHECK(r.status == RF::internal::cap_status_metric_not_convex);
    RF_CHECK(r.message.find("metric not convex") != std::string::npos);
    RF_CHECK(r.heights.empty() && r.positions.empty());
    // six: a flat interior vertex, boundary angles 2 pi/3: admissible; the cap is the flat hexagon
    tris.clear();
    for(std::size_t i = 0; i < 6; ++i) tris.push_back({{0, 1 + i, 1 + (i + 1) % 6}});
    Itr hex;
    RF_CHECK(hex.build(7, tris, std::vector<double>(18, 1.0)) == Status::OK);
    const RF::Cap_result f = RF::convex_cap_embedding(hex, hex.lengths());
    std::printf("flat hexagon (K = 0 inside): %s, %zu steps, height %.2e\n", RF::status_name(f.status), f.iterations,
                f.heights.empty() ? -1.0 : f.heights[0]);
    // K = 0 inside is degenerate: kappa ~ h^2 near the flat cap, so |kappa| <= 1e-11 only gives
    // h ~ 1e-6 (and Newton converges linearly)
    RF_CHECK(f.status == Status::OK && std::abs(f.heights[0]) < 1e-5 && f.max_relative_length_error < 1e-9);
    // five: a cone of curvature pi/3, boundary angles 2 pi/3: a pyramid over a regular pentagon
    tris.clear();
    for(std::size_t i = 0; i < 5; ++i) tris.push_back({{0, 1 + i, 1 + (i + 1) % 5}});
    Itr pent;
    RF_CHECK(pent.build(6, tris, std::vector<double>(15, 1.0)) == Status::OK);
    const RF::Cap_result q = RF::convex_cap_embedding(pent, pent.lengths());
    const double R = 1 / (2 * std::sin(PI / 5)), expected = std::sqrt(1 - R * R);
    std::printf("pentagonal pyramid: %s, %zu steps, apex height %.15f (exact %.15f)\n", RF::status_name(q.status),
                q.iterations, q.heights.empty() ? -1.0 : q.heights[0], expected);
    RF_CHECK(q.status == Status::OK && std::abs(q.heights[0] - expected) < 1e-12);
  }
  // a planar grid: boundary vertices on the sides have angle sum pi (vertical walls); an L shape
  // has a reflex boundary vertex (angle sum 3 pi / 2)
  auto grid = [](int nx, int ny, bool l_shape) {
    std::vector<std::array<std::size_t, 3> > tris;
    std::vector<double> lengths;
    auto id = [&](int i, int j) { return std::size_t(j * (nx + 1) + i); };
    auto pos = [&](std::size_t v) { return std::array<double, 2>{{double(v % (nx + 1)), double(v / (nx + 1))}}; };
    for(int j = 0; j < ny; ++j)
      for(int i = 0; i < nx; ++i) {
        if(l_shape && i >= nx / 2 && j >= ny / 2) continue;
        const std::array<std::size_t, 3> t1 = {{id(i, j), id(i + 1, j), id(i + 1, j + 1)}};
        const std::array<std::size_t, 3> t2 = {{id(i, j), id(i + 1, j + 1), id(i, j + 1)}};
        for(const auto& t : {t1, t2}) {
          tris.push_back(t);
          for(int k = 0; k < 3; ++k) {
            const auto p = pos(t[k]), q = pos(t[(k + 1) % 3]);
            lengths.push_back(std::hypot(p[0] - q[0], p[1] - q[1]));
          }
        }
      }
    Itr itr;
    itr.build(std::size_t((nx + 1) * (ny + 1)), tris, lengths);
    return itr;
  };
  for(bool l_shape : {false, true}) {
    const Itr itr = grid(4, 4, l_shape);
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths());
    std::printf("%s: %s: %s\n", l_shape ? "L shape" : "square grid", RF::status_name(r.status), r.message.c_str());
    RF_CHECK(r.status == RF::internal::cap_status_boundary_not_strictly_convex);
    RF_CHECK(r.message.find("boundary not strictly convex") != std::string::npos);
  }
  // not a disk: a tetrahedron
  {
    std::vector<std::array<std::size_t, 3> > tris = {{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 1}}, {{1, 3, 2}}};
    Itr itr;
    RF_CHECK(itr.build(4, tris, std::vector<double>(12, 1.0)) == Status::OK);
    RF_CHECK(RF::convex_cap_embedding(itr, itr.lengths()).status == Status::WRONG_TOPOLOGY);
  }
  // lengths and settings
  {
    const Cap_mesh c = make_paraboloid_cap(40, 1, 1, 0.5, 2);
    Itr itr;
    RF_CHECK(build_itr(c, itr));
    std::vector<double> l = itr.lengths();
    RF_CHECK(RF::convex_cap_embedding(itr, std::vector<double>(l.begin(), l.end() - 1)).status == Status::INVALID_PARAMETER);
    l[3] = -1;
    RF_CHECK(RF::convex_cap_embedding(itr, l).status == Status::INVALID_PARAMETER);
    l = itr.lengths();
    l[3] = 1e3; // breaks the triangle inequality of its faces
    RF_CHECK(RF::convex_cap_embedding(itr, l).status == Status::TRIANGLE_INEQUALITY_VIOLATED);
    RF::Cap_settings st;
    st.initial_height_factor = 1.0;
    RF_CHECK(RF::convex_cap_embedding(itr, itr.lengths(), st).status == Status::INVALID_PARAMETER);
    st = RF::Cap_settings();
    st.max_iterations = 1;
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths(), st);
    RF_CHECK(r.status == Status::NOT_CONVERGED && r.iterations == 1 && r.heights.size() == itr.number_of_vertices());
  }
}


// =============================================================================================
// (d') a cap that overhangs its base: the convex hull of a unit square (the base, z = 0), a
// vertex v = (0.5, y, 0.4) and w = (0.5, 0.55, 0.7). With y < 0, v lies outside the base and the
// hull face (b0, b1, v) leans outward (obtuse dihedral angle with the base), yet the metric of
// the upper surface is convex with a strictly convex boundary. No heights over the base realise
// it, and the embedding must say so (CAP_OVERHANGS naming v), not fail or return a wrong cap.
// With y > 0 (down to a face 2.9 degrees from vertical) the same construction is a graph cap and
// must be recovered.

/// the upper faces of the convex hull of points in general position (except the base points at
/// z = 0), oriented outwards
static bool upper_hull(const std::vector<P3>& p, std::vector<std::array<std::size_t, 3> >& faces)
{
  faces.clear();
  const std::size_t n = p.size();
  for(std::size_t a = 0; a < n; ++a)
    for(std::size_t b = a + 1; b < n; ++b)
      for(std::size_t c = b + 1; c < n; ++c) {
        if(p[a][2] == 0 && p[b][2] == 0 && p[c][2] == 0) continue; // a piece of the base
        const P3 nrm = cross(sub(p[b], p[a]), sub(p[c], p[a]));
        int pos = 0, neg = 0;
        for(std::size_t d = 0; d < n; ++d) {
          if(d == a || d == b || d == c) continue;
          const double side = dot(nrm, sub(p[d], p[a]));
          if(std::abs(side) < 1e-12) return false; // four coplanar points: not general position
          (side > 0 ? pos : neg)++;
        }
        if(pos && neg) continue;
        if(pos) faces.push_back({{a, c, b}}); else faces.push_back({{a, b, c}});
      }
  return true;
}

static void test_overhang()
{
  for(double y : {-0.15, -0.03, 0.02, 0.15}) {
    Cap_mesh c;
    c.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{0.5, y, 0.4}}, {{0.5, 0.55, 0.7}}};
    c.boundary = 4;
    c.H = 0.7;
    RF_CHECK(upper_hull(c.points, c.triangles));
    // v must be a vertex of the upper surface, adjacent to the base edge b0 b1
    bool rim_face = false;
    for(const auto& t : c.triangles) {
      int hits = 0;
      for(std::size_t k : t) hits += (k == 0 || k == 1 || k == 4);
      rim_face = rim_face || hits == 3;
    }
    RF_CHECK(rim_face && c.triangles.size() == 6);
    Itr itr;
    RF_CHECK(build_itr(c, itr));
    if(y == -0.15) {
      // the manual's description of this polytope: boundary angle sums pi - 0.59 and pi - 1.02,
      // curvatures 1.35 at v and 1.70 at w (two decimals), recomputed here from the lengths
      const std::vector<double> k = deformation_tests::independent_curvature(itr, itr.lengths());
      double bmin = HUGE_VAL, bmax = 0;
      for(Index b = 0; b < 4; ++b) { bmin = (std::min)(bmin, k[b]); bmax = (std::max)(bmax, k[b]); } // pi - angle sum
      std::printf("overhang polytope: boundary pi - angle sums in [%.4f, %.4f], curvature at v %.4f, at w %.4f\n", bmin, bmax, k[4], k[5]);
      RF_CHECK_MSG(std::abs(bmin - 0.59) <= 0.005 && std::abs(bmax - 1.02) <= 0.005, "overhang polytope: boundary angle sums");
      RF_CHECK_MSG(std::abs(k[4] - 1.35) <= 0.005 && std::abs(k[5] - 1.70) <= 0.005, "overhang polytope: curvatures at v and w");
    }
    const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths());
    // the tilt of the face (b0, b1, v) from the vertical, positive when it leans in
    const double tilt = std::atan2(y, 0.4) * 180 / PI;
    std::printf("overhang test, face (b0, b1, v) %+.1f degrees from vertical: %s, %zu steps, max|kappa| %.2e (%s)\n",
                tilt, RF::status_name(r.status), r.iterations, r.max_defect, r.message.c_str());
    if(y < 0) {
      RF_CHECK_MSG(r.status == Status::CAP_OVERHANGS, r.message);
      RF_CHECK(std::find(r.overhang_vertices.begin(), r.overhang_vertices.end(), std::size_t(4)) != r.overhang_vertices.end());
      RF_CHECK(r.message.find("vertex 4") != std::string::npos);
      RF_CHECK(r.positions.empty() && r.heights.size() == 6 && r.triangulation.number_of_vertices() == 6);
      // v is held at its distance to the side b0 b1: the face is vertical there
      const double a = norm(sub(c.points[4], c.points[0])), b = norm(sub(c.points[4], c.points[1]));
      const double s2 = (a + b + 1) * (-a + b + 1) * (a - b + 1) * (a + b - 1);
      const double altitude = std::sqrt(s2) / 2; // 2 * area / |b0 b1|, |b0 b1| = 1
      // held at its bound within the holding margin (relative 1e-7, the manual's figure)
      std::printf("  v held at %.3e of its altitude below it\n", (altitude - r.heights[4]) / altitude);
      RF_CHECK_MSG(r.heights[4] <= altitude && altitude - r.heights[4] <= 1e-7 * altitude,
                   std::to_string(r.heights[4]) + " vs altitude " + std::to_string(altitude));
    } else {
      RF_CHECK_MSG(r.status == Status::OK, r.message);
      const Cap_errors e = compare(c, itr, itr.lengths(), r);
      std::printf("  recovered: height err %.2e H, planar err %.2e, input lengths %.2e\n", e.height, e.planar, e.input_lengths);
      // heights to 1e-9 (the manual's figure), planar positions to 1e-9, lengths to 1e-10
      RF_CHECK_LE(e.height, 1e-9);
      RF_CHECK_LE(e.planar, 1e-9);
      RF_CHECK_LE(e.input_lengths, 1e-10);
    }
  }
}

// =============================================================================================
// (e) corpus

/// the independent checks of a cap result: the positions reproduce the cap's lengths on its
/// triangulation (relative, computed here) and every interior dihedral angle is at most pi plus
/// `tolerance` (computed here from the positions); returns the largest relative length error
static double check_cap_geometry(const RF::Cap_result& r, const std::string& name, double dihedral_bound)
{
  const Itr& t = r.triangulation;
  RF_CHECK_MSG(r.positions.size() == t.number_of_vertices() && r.lengths.size() == t.number_of_edges(), name + ": result sizes");
  if(r.positions.size() != t.number_of_vertices() || r.lengths.size() != t.number_of_edges()) return HUGE_VAL;
  double err = 0;
  for(Index e = 0; e < Index(t.number_of_edges()); ++e) {
    const Index h = t.edge_halfedge(e);
    err = (std::max)(err, std::abs(norm(sub(r.positions[t.target(h)], r.positions[t.origin(h)])) - r.lengths[e]) / r.lengths[e]);
  }
  RF_CHECK_MSG(std::abs(err - r.max_relative_length_error) <= 1e-15 + 1e-3 * err,
               name + ": reported length error " + std::to_string(r.max_relative_length_error) + ", here " + std::to_string(err));
  const double excess = deformation_tests::independent_dihedral_excess(t, r.positions);
  std::printf("  %s: positions reproduce the lengths to %.2e, max dihedral - pi %.2e\n", name.c_str(), err, excess);
  RF_CHECK_MSG(excess <= dihedral_bound, name + ": convex, max dihedral - pi = " + std::to_string(excess));
  bool boundary_zero = true;
  for(Index v = 0; v < Index(t.number_of_vertices()); ++v) if(t.is_boundary_vertex(v)) boundary_zero = boundary_zero && r.positions[v][2] == 0;
  RF_CHECK_MSG(boundary_zero, name + ": the boundary on z = 0");
  return err;
}

/// a corpus mesh; a file that cannot be read is a failure
static bool load_corpus(const std::string& file, RF::Polygon_soup& soup)
{
  std::string detail;
  const Status rs = RF::IO::read_polygon_soup(ricci_flow_test::corpus_path(file), soup, &detail);
  RF_CHECK_MSG(rs == Status::OK, file + ": " + RF::status_name(rs) + " " + detail);
  return rs == Status::OK;
}

/// disk/bff_hemisphere.obj (INDEX.md: a convex cap): its metric is admissible (measured here: every
/// boundary angle sum below pi, every interior curvature positive), so the embedding must succeed
static void test_hemisphere()
{
  RF::Polygon_soup soup;
  if(!load_corpus("disk/bff_hemisphere.obj", soup)) return;
  Itr itr;
  RF_CHECK(RF::make_intrinsic_triangulation(soup, itr));
  // the input's own numbers: boundary angle sums, rim heights, interior curvature
  double beta_max = 0, k_min = HUGE_VAL, zmin = HUGE_VAL, zmax = -HUGE_VAL, zbmin = HUGE_VAL, zbmax = -HUGE_VAL;
  {
    std::vector<double> sum(itr.number_of_vertices(), 0.0);
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      double l[3];
      for(int k = 0; k < 3; ++k) l[k] = itr.length(itr.edge(3 * f + Index(k)));
      RF::internal::Euclidean_triangle_angles t;
      RF::internal::euclidean_triangle_angles(l, t);
      for(int k = 0; k < 3; ++k) sum[itr.origin(3 * f + Index(k))] += t.angle[(k + 1) % 3];
    }
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
      const double z = soup.points[itr.input_vertex(v)][2];
      zmin = (std::min)(zmin, z); zmax = (std::max)(zmax, z);
      if(itr.is_boundary_vertex(v)) { beta_max = (std::max)(beta_max, sum[v]); zbmin = (std::min)(zbmin, z); zbmax = (std::max)(zbmax, z); }
      else k_min = (std::min)(k_min, 2 * PI - sum[v]);
    }
  }
  std::printf("bff_hemisphere: %zu vertices, max boundary angle sum - pi = %.3e, min interior K = %.3e, "
              "z in [%.3f, %.3f], rim z in [%.3f, %.3f]\n", itr.number_of_vertices(), beta_max - PI, k_min, zmin, zmax, zbmin, zbmax);
  const RF::Cap_result r = RF::convex_cap_embedding(itr, itr.lengths());
  std::printf("bff_hemisphere: %s (%s), %zu Newton steps, %zu start attempts, %zu flips, max|kappa| %.2e, "
              "length err %.2e, %.3f s\n", RF::status_name(r.status), r.message.c_str(), r.iterations, r.start_attempts,
              r.flips, r.max_defect, r.max_relative_length_error, r.seconds);
  RF_CHECK_MSG(beta_max < PI && k_min > 0, "bff_hemisphere: an admissible metric (strictly convex boundary, convex interior)");
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  if(r.status != Status::OK) return;
  // lengths to 1e-12 (measured 9.3e-14); convex with every interior dihedral below pi plus the
  // flip tolerance 1e-12 (a strictly convex metric: no dihedral needs to be flat)
  const double err = check_cap_geometry(r, "bff_hemisphere", 1e-12);
  RF_CHECK_LE(err, 1e-12);
  RF_CHECK_LE(r.max_defect, 1e-11); // the cap accuracy
}

/// the mesh-level overload on CGAL::Surface_mesh and CGAL::Polyhedron_3: the paraboloid cap as a
/// mesh, its positions forgotten (only the distances are used), the cap written through a vertex
/// property map; heights to 8e-14 of the cap height (the manual's figure; measured 3.9e-14), every
/// mesh edge's length reproduced to 1e-12 (measured 2.9e-13),
/// the mesh itself unchanged; and a refusal (a closed mesh) leaves the map unwritten
template <class Mesh, class CapMap>
static void check_mesh_cap(const char* name, Mesh& m, CapMap cap, const Cap_mesh& c)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point_3;
  std::vector<Point_3> before;
  for(auto v : vertices(m)) before.push_back(get(CGAL::vertex_point, m, v));
  const RF::Cap_result r = RF::convex_cap_embedding(m, cap, CGAL::parameters::accuracy(1e-12));
  RF_CHECK_MSG(r.status == Status::OK, std::string(name) + ": " + r.message);
  if(r.status != Status::OK) return;
  double height_err = 0, length_err = 0, zmin = HUGE_VAL;
  std::size_t i = 0;
  for(auto v : vertices(m)) {
    const Point_3 p = get(CGAL::vertex_point, m, v), q = get(cap, v);
    RF_CHECK(p == before[i++]); // the mesh is not modified
    height_err = (std::max)(height_err, std::abs(q.z() - p.z()) / c.H);
    zmin = (std::min)(zmin, q.z());
  }
  for(auto h : halfedges(m)) {
    const Point_3 a = get(CGAL::vertex_point, m, source(h, m)), b = get(CGAL::vertex_point, m, target(h, m));
    const Point_3 qa = get(cap, source(h, m)), qb = get(cap, target(h, m));
    const double l = std::sqrt(CGAL::squared_distance(a, b)), lq = std::sqrt(CGAL::squared_distance(qa, qb));
    length_err = (std::max)(length_err, std::abs(lq - l) / l);
  }
  std::printf("%s: cap through a property map, %zu Newton steps, height err %.2e H, length err %.2e, min z %.1e\n", name,
              r.iterations, height_err, length_err, zmin);
  RF_CHECK_LE(height_err, 8e-14);
  RF_CHECK_LE(length_err, 1e-12);
  RF_CHECK(zmin >= 0); // the boundary at z = 0 exactly, the interior above
}

static void test_mesh_types()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point_3;
  const Cap_mesh c = make_paraboloid_cap(1500, 1.4, 1.0, 0.7, 21);
  std::vector<Point_3> pts;
  for(const P3& p : c.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : c.triangles) polygons.push_back({t[0], t[1], t[2]});
  {
    typedef CGAL::Surface_mesh<Point_3> SM;
    SM m;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polygons, m);
    auto cap = m.add_property_map<SM::Vertex_index, Point_3>("v:cap", Point_3(0, 0, 0)).first;
    check_mesh_cap("Surface_mesh", m, cap, c);
    // a closed mesh is refused and the map is left as it was
    SM closed;
    const std::vector<Point_3> tp = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1)};
    const std::vector<std::vector<std::size_t> > tf = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(tp, tf, closed);
    auto cap2 = closed.add_property_map<SM::Vertex_index, Point_3>("v:cap", Point_3(7, 7, 7)).first;
    const RF::Cap_result r = RF::convex_cap_embedding(closed, cap2);
    RF_CHECK_MSG(r.status == Status::WRONG_TOPOLOGY, r.message);
    for(auto v : vertices(closed)) RF_CHECK(get(cap2, v) == Point_3(7, 7, 7));
  }
  {
    typedef CGAL::Polyhedron_3<K> PH;
    PH m;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polygons, m);
    std::map<boost::graph_traits<PH>::vertex_descriptor, Point_3> store;
    check_mesh_cap("Polyhedron_3", m, boost::make_assoc_property_map(store), c);
  }
}

/// corpus disks flowed to convex_cap_curvature(eps) (as `ricci_flow cap --flow EPS` does), then
/// embedded: igl_camelhead concentrates curvature in a region of tiny triangles, where the torsion
/// shape is not concave at any scale (about 875 reflex edges that flips cannot remove): the
/// default start (its concave envelope) must start at attempt 1 and converge; lion-head at
/// eps 0.05 overhangs (its fold is at t = 0.98 of the deformation), at eps 0.1 it is a graph
static void test_flowed_corpus_caps()
{
  struct Case { const char* file; double eps; Status expected; };
  const Case cases[] = {{"igl_camelhead.off", 0.05, Status::OK}, {"cgal_lion-head.off", 0.05, Status::CAP_OVERHANGS},
                        {"cgal_lion-head.off", 0.1, Status::OK}};
  for(const Case& c : cases) {
    RF::Polygon_soup soup;
    if(!load_corpus(std::string("disk/") + c.file, soup)) continue;
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(soup, itr));
    RF::Flow_settings fs;
    fs.edge_flips = true;
    std::vector<double> u;
    RF::Flow_geometry geo;
    const RF::Flow_result fr = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, RF::convex_cap_curvature(itr, c.eps)), u, fs,
                                                      RF::Flow_callbacks(), nullptr, &geo);
    RF_CHECK_MSG(fr.status == Status::OK, fr.message);
    if(fr.status != Status::OK) continue;
    // the target reached, recomputed from the flow's lengths at the flow's accuracy 1e-10
    {
      const std::vector<double> k = deformation_tests::independent_curvature(geo.triangulation, geo.lengths);
      const std::vector<double> target = RF::convex_cap_curvature(itr, c.eps);
      double err = 0;
      for(std::size_t v = 0; v < k.size(); ++v) err = (std::max)(err, std::abs(k[v] - target[v]));
      RF_CHECK_MSG(err <= fs.accuracy, std::string(c.file) + ": flowed to convex_cap_curvature, recomputed error " + std::to_string(err));
    }
    RF::scale_to_area(geo, RF::total_area(itr, itr.lengths()));
    const RF::Cap_result r = RF::convex_cap_embedding(geo.triangulation, geo.lengths);
    std::printf("%s flowed to eps %.2f: %s, %zu Newton steps, %zu start attempts, %zu envelope raises, max|kappa| %.2e, "
                "length err %.2e, %zu held, %.2f s\n", c.file, c.eps, RF::status_name(r.status), r.iterations, r.start_attempts,
                r.envelope_raises, r.max_defect, r.max_relative_length_error, r.overhang_vertices.size(), r.seconds);
    RF_CHECK_MSG(r.status == c.expected, std::string(c.file) + ": " + r.message);
    RF_CHECK(r.start_attempts == 1 && r.iterations <= 30);
    if(c.expected == Status::OK) {
      // the cap accuracy 1e-11; the lengths to 1e-9 (measured 9.4e-11 on camelhead: its tiny
      // triangles); convex: every dihedral at most pi plus the flip tolerance 1e-12, from the
      // positions, computed here
      RF_CHECK_LE(r.max_defect, 1e-11);
      const double err = check_cap_geometry(r, c.file, 1e-12);
      RF_CHECK_LE(err, 1e-9);
    } else {
      RF_CHECK(!r.overhang_vertices.empty() && r.positions.empty());
    }
  }
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "prism closed forms", test_prism_closed_forms, Needs::NOTHING },
    { "prism exact checks", test_prism_exact_checks, Needs::NOTHING },
    { "functional derivatives", test_functional_derivatives, Needs::NOTHING },
    { "reconstruction", [] {
        run_reconstruction("circle disk", 400, 1.0, 1.0, 0.8, 1, 30);
        run_reconstruction("ellipse", 2000, 1.6, 1.0, 0.9, 2, 30);
        run_reconstruction("flat ellipse", 2000, 1.5, 1.0, 0.15, 3, 30);
        run_reconstruction("steep ellipse", 2000, 1.3, 1.0, 2.5, 4, 30);
        // 10k vertices: the plain torsion start gets stuck at a degree-3 vertex in a sliver below
        // its neighbours, which the start-up raises (section "start raise"); the default envelope
        // start does not
        run_reconstruction("ellipse 10k", 10000, 1.5, 1.0, 0.8, 6, 30);
      }, Needs::NOTHING },
    { "start raise", test_start_raise, Needs::NOTHING },
    { "scrambled triangulation", test_scrambled_triangulation, Needs::NOTHING },
    { "self-folded input", test_self_folded_input, Needs::NOTHING },
    { "warm start and gradient ascent", test_warm_start_and_gradient_ascent, Needs::NOTHING },
    { "refusals", test_refusals, Needs::NOTHING },
    { "overhang", test_overhang, Needs::NOTHING },
    { "mesh types", test_mesh_types, Needs::NOTHING },
    { "dihedral excess", deformation_tests::test_max_dihedral_excess, Needs::NOTHING },      // conformal_deformation.h
    { "deformation sequence", deformation_tests::test_deformation_sequence, Needs::NOTHING },
    { "disk without interior vertices", deformation_tests::test_disk_without_interior_vertices, Needs::NOTHING },
    { "hemisphere", test_hemisphere, Needs::CORPUS },
    { "flowed corpus caps", test_flowed_corpus_caps, Needs::CORPUS },
  });
}
