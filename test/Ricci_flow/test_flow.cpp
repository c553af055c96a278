// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the vertex-scaling Ricci flow (compute_ricci_flow, mesh-independent and mesh-level, and
// the flow stage of ricci_flow_parameterization) on CGAL::Surface_mesh and CGAL::Polyhedron_3:
//  - the assembled Hessian against central finite differences of k(u), its sign, symmetry,
//    kernel and definiteness;
//  - Gauss-Bonnet at u = 0 and at the flow's result (curvature recomputed here from lengths);
//  - targets reached (free boundary, cones, prescribed boundary curvature, Moebius oracle);
//  - planar meshes keep their shape; the gradient flow; the visitor; every documented named
//    parameter; bit-identical results across mesh types and runs; nothing written on failure;
//  - the settings: the named parameters' defaults are Flow_settings' field by field, each named
//    parameter fills its field of the same name, the deprecated aliases compile, win over a default
//    and are refused when they conflict, a time limit of 0 or +infinity is none;
//  - multithreading (TBB): lengths, angles, curvature, Hessian, the first invalid face and whole
//    flows bit-identical for 1, the default and 4 threads, and equal to the serial loops.
// Curvature recomputed here is checked at the flow's accuracy (default 1e-10) itself.
// `--part core` needs nothing but the bundled meshes; `--part corpus` (../shared/meshes) runs the
// Hessian on a closed corpus mesh, the disk corpus (one table line per mesh; 2 to 5 Newton steps on
// the disks without flips, the manual's figure; mannequin-devil and camelhead an expected limitation
// without flips and OK with them), uniform curvature on closed meshes of genus 0 to 3, and the
// thread-count comparison of whole flows on two corpus disks.

#include <Eigen/SparseCholesky>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/internal/Vertex_scaling_metric.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include "ricci_flow_test.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2                                          Point_2;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Surface_mesh;
typedef CGAL::Polyhedron_3<K>                               Polyhedron;
typedef RF::Intrinsic_triangulation                         Itr;
typedef Itr::Index                                          Index;

static const double PI = 3.14159265358979323846;
static const double SENTINEL = -12345.0;

static std::string str(double x)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3e", x);
  return buf;
}

// =============================================================================================
// meshes

static RF::Polygon_soup read_soup(const std::string& path)
{
  RF::Polygon_soup soup;
  std::string detail;
  const Status s = RF::IO::read_polygon_soup(path, soup, &detail);
  RF_CHECK_MSG(s == Status::OK, path + ": " + detail);
  return soup;
}

static std::string bundled(const std::string& name) { return std::string(RICCI_FLOW_DATA_DIR) + "/" + name; }

template <class Mesh>
static void soup_to_mesh(const RF::Polygon_soup& soup, Mesh& mesh)
{
  std::vector<Point_3> points;
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polygons = soup.polygons;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
}

static Itr soup_to_itr(const RF::Polygon_soup& soup)
{
  Itr itr;
  const RF::Input_report r = RF::make_intrinsic_triangulation(soup, itr);
  RF_CHECK_MSG(bool(r), r.message);
  return itr;
}

/// an n x n grid on [-0.5, 0.5]^2 with jittered vertices and random diagonals, mapped to 3D by `embed`
template <class Embed>
static RF::Polygon_soup make_grid_disk(int n, unsigned seed, Embed embed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::uniform_int_distribution<int> coin(0, 1);
  const double h = 1.0 / (n - 1);
  RF::Polygon_soup soup;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      double x = -0.5 + i * h, y = -0.5 + j * h;
      if(i > 0 && i < n - 1) x += jitter(rng) * h;
      if(j > 0 && j < n - 1) y += jitter(rng) * h;
      soup.points.push_back(embed(x, y));
    }
  auto id = [n](int i, int j) { return std::size_t(j * n + i); };
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(coin(rng)) { soup.polygons.push_back({a, b, c}); soup.polygons.push_back({a, c, d}); }
      else { soup.polygons.push_back({a, b, d}); soup.polygons.push_back({b, c, d}); }
    }
  return soup;
}

static RF::Polygon_soup make_bumpy_disk(int n, unsigned seed)
{
  return make_grid_disk(n, seed, [](double x, double y) {
    return std::array<double, 3>{{ x, y, 0.3 * std::cos(2.5 * x) * std::cos(1.7 * y + 0.3) + 0.2 * x * y }};
  });
}

/// a closed genus-1 surface: an n x m torus grid with jittered parameters and random diagonals
static RF::Polygon_soup make_torus(int n, int m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::uniform_int_distribution<int> coin(0, 1);
  RF::Polygon_soup soup;
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i) {
      const double a = 2 * PI * (i + jitter(rng)) / n, b = 2 * PI * (j + jitter(rng)) / m;
      const double R = 1.0, r = 0.45;
      soup.points.push_back({{ (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b) }});
    }
  auto id = [n, m](int i, int j) { return std::size_t(((j + m) % m) * n + (i + n) % n); };
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(coin(rng)) { soup.polygons.push_back({a, b, c}); soup.polygons.push_back({a, c, d}); }
      else { soup.polygons.push_back({a, b, d}); soup.polygons.push_back({b, c, d}); }
    }
  return soup;
}

// =============================================================================================
// curvature recomputed here, independently of the package: law of cosines for the cosine,
// Heron (Kahan's ordering) for the sine, so that small angles stay accurate

static bool triangle_angles(double a, double b, double c, double out[3]) // out[k] opposite side k
{
  const double l[3] = { a, b, c };
  double s[3] = { a, b, c };
  std::sort(s, s + 3); // s[2] >= s[1] >= s[0]
  const double x = s[2], y = s[1], z = s[0];
  const double f = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z));
  if(!(f > 0) || !std::isfinite(f)) return false;
  const double four_area = std::sqrt(f);
  for(int k = 0; k < 3; ++k) {
    const double p = l[(k + 1) % 3], q = l[(k + 2) % 3], o = l[k];
    out[k] = std::atan2(four_area, p * p + q * q - o * o); // tan = 4A / (2 p q cos)
  }
  return true;
}

/// curvature per intrinsic vertex from per-edge lengths; false if a face is not a triangle
static bool curvature_from_lengths(const Itr& itr, const std::vector<double>& lengths, std::vector<double>& k)
{
  const std::size_t nv = itr.number_of_vertices();
  std::vector<long double> sum(nv, 0.0L);
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double l[3], ang[3];
    for(int c = 0; c < 3; ++c) l[c] = lengths[itr.edge(Itr::next(3 * f + Index(c)))]; // opposite corner c
    if(!triangle_angles(l[0], l[1], l[2], ang)) return false;
    for(int c = 0; c < 3; ++c) sum[itr.origin(3 * f + Index(c))] += ang[c];
  }
  k.resize(nv);
  for(Index v = 0; v < Index(nv); ++v) k[v] = double((itr.is_boundary_vertex(v) ? PI : 2 * PI) - sum[v]);
  return true;
}

static std::vector<double> lengths_from_u(const Itr& itr, const std::vector<double>& u)
{
  std::vector<double> l(itr.number_of_edges());
  for(Index e = 0; e < Index(l.size()); ++e) {
    const Index h = itr.edge_halfedge(e);
    l[e] = std::exp(0.5 * (u[itr.origin(h)] + u[itr.target(h)])) * itr.length(e);
  }
  return l;
}

static double gauss_bonnet_defect(const Itr& itr, const std::vector<double>& k)
{
  long double s = 0;
  for(double x : k) s += x;
  return double(std::abs(s - 2.0L * PI * itr.euler_characteristic()));
}

static double gauss_bonnet_tolerance(const Itr& itr) { return 1e-11 + 3e-15 * double(itr.number_of_faces()); }

static double max_target_error(const RF::Flow_target& t, const std::vector<double>& k)
{
  double e = 0;
  for(std::size_t v = 0; v < k.size(); ++v)
    if(t.kind[v] == RF::Flow_target::Kind::CURVATURE) e = (std::max)(e, std::abs(k[v] - t.value[v]));
  return e;
}

/// graph distance (in edges) of every vertex to the boundary
static std::vector<int> distance_to_boundary(const Itr& itr)
{
  std::vector<int> d(itr.number_of_vertices(), -1);
  std::deque<Index> q;
  for(Index v = 0; v < Index(d.size()); ++v) if(itr.is_boundary_vertex(v)) { d[v] = 0; q.push_back(v); }
  while(!q.empty()) {
    const Index v = q.front(); q.pop_front();
    itr.for_each_outgoing(v, [&](Index h) {
      for(Index w : { itr.target(h), itr.apex(h) })
        if(d[w] < 0) { d[w] = d[v] + 1; q.push_back(w); }
    });
  }
  return d;
}

/// `count` interior vertices spread out by farthest-point sampling on the graph distance
static std::vector<Index> spread_interior_vertices(const Itr& itr, int count)
{
  std::vector<int> d = distance_to_boundary(itr);
  std::vector<Index> chosen;
  for(int c = 0; c < count; ++c) {
    Index best = 0;
    for(Index v = 0; v < Index(d.size()); ++v) if(d[v] > d[best]) best = v;
    chosen.push_back(best);
    // distance to the boundary or to the chosen vertices
    std::deque<Index> q; q.push_back(best);
    std::vector<int> e(d.size(), -1); e[best] = 0;
    while(!q.empty()) {
      const Index v = q.front(); q.pop_front();
      itr.for_each_outgoing(v, [&](Index h) {
        for(Index w : { itr.target(h), itr.apex(h) })
          if(e[w] < 0) { e[w] = e[v] + 1; q.push_back(w); }
      });
    }
    for(std::size_t v = 0; v < d.size(); ++v) d[v] = (std::min)(d[v], e[v]);
  }
  return chosen;
}

// =============================================================================================
// a visitor that records everything (a model of RicciFlowVisitor, not derived from the default)

struct Recorder
{
  // optional: the target per intrinsic vertex, to recompute the error from the curvature seen
  std::vector<char> has_target;
  std::vector<double> target;
  std::size_t nv = 0, ne = 0;  // expected array sizes
  std::size_t stop_after = 0;  // on_iteration returns false at this iteration (0: never)

  int starts = 0, finishes = 0;
  bool start_iteration_zero = true, sizes_ok = true, calls_after_finish = false;
  double worst_error_mismatch = 0;
  std::vector<std::size_t> iterations;
  std::vector<double> errors, steps;
  std::vector<double> first_curvature, last_u, last_lengths;
  RF::Flow_result finish_result;

  void record(const RF::Flow_state& s)
  {
    if(finishes > 0) calls_after_finish = true;
    if(s.u == nullptr || s.lengths == nullptr || s.curvature == nullptr) { sizes_ok = false; return; }
    if((nv && (s.u->size() != nv || s.curvature->size() != nv)) || (ne && s.lengths->size() != ne)) sizes_ok = false;
    if(!has_target.empty() && s.curvature->size() == has_target.size()) {
      double e = 0;
      for(std::size_t v = 0; v < has_target.size(); ++v)
        if(has_target[v]) e = (std::max)(e, std::abs((*s.curvature)[v] - target[v]));
      worst_error_mismatch = (std::max)(worst_error_mismatch, std::abs(e - s.max_curvature_error));
    }
    last_u = *s.u;
    last_lengths = *s.lengths;
  }
  void on_start(const RF::Flow_state& s)
  {
    ++starts;
    if(s.iteration != 0) start_iteration_zero = false;
    if(s.curvature) first_curvature = *s.curvature;
    errors.push_back(s.max_curvature_error);
    record(s);
  }
  bool on_iteration(const RF::Flow_state& s)
  {
    iterations.push_back(s.iteration);
    errors.push_back(s.max_curvature_error);
    steps.push_back(s.step);
    record(s);
    return stop_after == 0 || s.iteration < stop_after;
  }
  void on_finish(const RF::Flow_result& r) { ++finishes; finish_result = r; }

  void set_target(const RF::Flow_target& t)
  {
    has_target.assign(t.kind.size(), 0);
    for(std::size_t v = 0; v < t.kind.size(); ++v) has_target[v] = (t.kind[v] == RF::Flow_target::Kind::CURVATURE);
    target = t.value;
  }
  bool iterations_in_order() const
  {
    for(std::size_t i = 0; i < iterations.size(); ++i) if(iterations[i] != i + 1) return false;
    return true;
  }
};

// the visitor sees the flow's arrays read-only
static_assert(std::is_same<decltype(RF::Flow_state::u), const std::vector<double>*>::value, "read-only u");
static_assert(std::is_same<decltype(RF::Flow_state::lengths), const std::vector<double>*>::value, "read-only lengths");
static_assert(std::is_same<decltype(RF::Flow_state::curvature), const std::vector<double>*>::value, "read-only curvature");

static RF::Flow_callbacks callbacks_of(Recorder& rec) { return RF::internal::make_callbacks(rec); }

// =============================================================================================
// 1. Hessian against central finite differences

static Eigen::MatrixXd dense_from_lower(const RF::internal::Vertex_scaling_metric::Matrix& H, bool& lower_only)
{
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(H.rows(), H.cols());
  lower_only = true;
  for(int c = 0; c < H.outerSize(); ++c)
    for(RF::internal::Vertex_scaling_metric::Matrix::InnerIterator it(H, c); it; ++it) {
      if(it.row() < it.col()) lower_only = false;
      A(it.row(), it.col()) = it.value();
      A(it.col(), it.row()) = it.value();
    }
  return A;
}

static void test_hessian(const std::string& name, const Itr& itr, double amplitude, unsigned seed)
{
  typedef RF::internal::Vertex_scaling_metric Metric;
  const int n = int(itr.number_of_vertices());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-amplitude, amplitude);
  std::vector<double> u(static_cast<std::size_t>(n));
  for(double& x : u) x = U(rng);

  Metric m(itr);
  RF_CHECK_MSG(m.evaluate(u), name + ": the random u must give a valid metric");
  const std::vector<double> k0 = m.curvature();
  std::vector<int> all(static_cast<std::size_t>(n));
  for(int i = 0; i < n; ++i) all[std::size_t(i)] = i;
  Metric::Matrix H;
  m.build_pattern(all, n, H);
  m.assemble(H);
  bool lower_only = false;
  const Eigen::MatrixXd A = dense_from_lower(H, lower_only);
  RF_CHECK_MSG(lower_only, name + ": the pattern is lower triangular");
  std::vector<std::vector<char> > in_pattern(std::size_t(n), std::vector<char>(std::size_t(n), 0));
  for(int c = 0; c < H.outerSize(); ++c)
    for(Metric::Matrix::InnerIterator it(H, c); it; ++it)
      in_pattern[std::size_t(it.row())][std::size_t(it.col())] = in_pattern[std::size_t(it.col())][std::size_t(it.row())] = 1;

  // J(i, j) = dk_i / du_j by central differences
  const double h = 1e-6;
  Eigen::MatrixXd J(n, n);
  Metric probe(itr);
  for(int j = 0; j < n; ++j) {
    std::vector<double> up = u, um = u;
    up[std::size_t(j)] += h; um[std::size_t(j)] -= h;
    RF_CHECK(probe.evaluate(up));
    const std::vector<double> kp = probe.curvature();
    RF_CHECK(probe.evaluate(um));
    const std::vector<double>& km = probe.curvature();
    for(int i = 0; i < n; ++i) J(i, j) = (kp[std::size_t(i)] - km[std::size_t(i)]) / (2 * h);
  }
  double worst = 0, worst_zero = 0, worst_asym = 0;
  bool diag_positive = true;
  for(int i = 0; i < n; ++i) {
    if(!(J(i, i) > 0) || !(A(i, i) > 0)) diag_positive = false;
    for(int j = 0; j < n; ++j) {
      worst = (std::max)(worst, std::abs(J(i, j) - A(i, j)) / (1.0 + std::abs(A(i, j))));
      worst_asym = (std::max)(worst_asym, std::abs(J(i, j) - J(j, i)));
      if(!in_pattern[std::size_t(i)][std::size_t(j)]) worst_zero = (std::max)(worst_zero, std::abs(J(i, j)) + std::abs(A(i, j)));
    }
  }
  std::printf("  hessian %-22s n=%4d  max |FD - H|/(1+|H|) = %s\n", name.c_str(), n, str(worst).c_str());
  RF_CHECK_MSG(worst <= 1e-6, name + ": FD vs assembled Hessian " + str(worst));
  RF_CHECK_MSG(worst_zero == 0.0, name + ": entries outside the pattern must be exactly zero");
  RF_CHECK_MSG(worst_asym <= 1e-6, name + ": dk_i/du_j = dk_j/du_i " + str(worst_asym));
  // sign convention: H = +dk/du (the Newton step solves H d = k_target - k), so dk_i/du_i > 0
  RF_CHECK_MSG(diag_positive, name + ": dk_i/du_i > 0 (H = +dk/du)");

  // kernel: constants (a global scale changes no angle), for closed meshes and disks alike
  const double row_sum = (A * Eigen::VectorXd::Ones(n)).cwiseAbs().maxCoeff();
  RF_CHECK_MSG(row_sum <= 1e-12 * (1 + A.cwiseAbs().maxCoeff()), name + ": rows sum to zero " + str(row_sum));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  RF_CHECK_MSG(lambda[0] >= -1e-12 * lambda[n - 1], name + ": positive semidefinite, min eigenvalue " + str(lambda[0]));
  RF_CHECK_MSG(lambda[1] > 1e-6 * lambda[n - 1], name + ": the kernel is one-dimensional, second eigenvalue " + str(lambda[1]));
  const Eigen::VectorXd v0 = eig.eigenvectors().col(0);
  RF_CHECK_MSG((v0.array() - v0.mean()).abs().maxCoeff() <= 1e-8, name + ": the kernel is the constants");

  // identity shift and scale, as the gradient flow assembles it: I + dt H
  Metric::Matrix H2;
  m.build_pattern(all, n, H2);
  m.assemble(H2, 1.0, 0.3);
  bool dummy = false;
  const Eigen::MatrixXd B = dense_from_lower(H2, dummy);
  const Eigen::MatrixXd expected = Eigen::MatrixXd::Identity(n, n) + 0.3 * A;
  RF_CHECK_MSG((B - expected).cwiseAbs().maxCoeff() <= 1e-14, name + ": assemble(H, 1, dt) = I + dt H");

  // principal submatrix on a subset of free vertices (boundary removed, or one vertex pinned on a
  // closed mesh), as Newton assembles it: positive definite, and the Newton step built from it
  // reaches a nearby target to second order
  std::vector<int> free_index(std::size_t(n), -1);
  std::vector<int> rows;
  for(int v = 0; v < n; ++v) {
    const bool fixed = itr.number_of_boundary_loops() > 0 ? itr.is_boundary_vertex(Index(v)) : (v == 0);
    if(!fixed) { free_index[std::size_t(v)] = int(rows.size()); rows.push_back(v); }
  }
  const int nf = int(rows.size());
  Metric sub(itr);
  RF_CHECK(sub.evaluate(u));
  Metric::Matrix Hs;
  sub.build_pattern(free_index, nf, Hs);
  sub.assemble(Hs);
  const Eigen::MatrixXd S = dense_from_lower(Hs, dummy);
  double worst_sub = 0;
  for(int a = 0; a < nf; ++a)
    for(int b = 0; b < nf; ++b) worst_sub = (std::max)(worst_sub, std::abs(S(a, b) - A(rows[std::size_t(a)], rows[std::size_t(b)])));
  RF_CHECK_MSG(worst_sub <= 1e-14, name + ": the free-vertex Hessian is the principal submatrix");
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_s(S, Eigen::EigenvaluesOnly);
  RF_CHECK_MSG(eig_s.eigenvalues()[0] > 0, name + ": the free-vertex Hessian is positive definite");
  // target k* = k0 + delta r on the free vertices; one step H d = k* - k0 leaves O(delta^2)
  const double delta = 1e-4;
  Eigen::VectorXd r(nf);
  for(int a = 0; a < nf; ++a) r[a] = U(rng) / amplitude;
  const Eigen::VectorXd d = S.ldlt().solve(delta * r);
  std::vector<double> u1 = u;
  for(int a = 0; a < nf; ++a) u1[std::size_t(rows[std::size_t(a)])] += d[a];
  RF_CHECK(probe.evaluate(u1));
  double residual = 0;
  for(int a = 0; a < nf; ++a)
    residual = (std::max)(residual, std::abs(probe.curvature()[std::size_t(rows[std::size_t(a)])] - (k0[std::size_t(rows[std::size_t(a)])] + delta * r[a])));
  RF_CHECK_MSG(residual <= 1e-2 * delta, name + ": the Newton step reaches the target to second order, residual " + str(residual));
}

static void test_hessians()
{
  test_hessian("bumpy disk 7x7", soup_to_itr(make_bumpy_disk(7, 11)), 0.3, 1);
  test_hessian("torus 8x5 (closed)", soup_to_itr(make_torus(8, 5, 12)), 0.3, 2);
  test_hessian("nefertiti", soup_to_itr(read_soup(bundled("nefertiti.off"))), 0.1, 3);
}

static void test_hessian_corpus()
{
  test_hessian("cgal_ellipsoid (closed)", soup_to_itr(read_soup(ricci_flow_test::corpus_path("genus0/cgal_ellipsoid.off"))), 0.1, 4);
}

// =============================================================================================
// free-boundary flow on an intrinsic triangulation, with every check of items 2 and 3

struct Flow_run
{
  RF::Flow_result result;
  std::vector<double> u, lengths;
  RF::Flow_geometry geometry;
};

static Flow_run run_free_boundary(const Itr& itr, const RF::Flow_settings& settings = RF::Flow_settings())
{
  Flow_run run;
  const RF::Flow_target target = RF::make_free_boundary_target(itr);
  run.result = RF::compute_ricci_flow(itr, target, run.u, settings, RF::Flow_callbacks(), &run.lengths, &run.geometry);
  return run;
}

/// checks a successful free-boundary run on the flow's final triangulation (the input's without
/// flips): boundary u exactly 0, boundary lengths kept, the final lengths are those of u on the
/// final triangulation's base lengths, Gauss-Bonnet, and the interior curvature recomputed here
/// within accuracy
static void check_free_boundary_result(const std::string& name, const Itr& input, const Flow_run& run, double accuracy)
{
  RF_CHECK_MSG(run.geometry.triangulation.number_of_faces() == input.number_of_faces() &&
               run.geometry.triangulation.number_of_vertices() == input.number_of_vertices(),
               name + ": the final triangulation has the input's vertices and face count");
  const Itr& itr = run.geometry.triangulation;
  if(itr.number_of_faces() != input.number_of_faces()) return;
  RF_CHECK_MSG((run.result.flips == 0) == !itr.has_flips(), name + ": flips reported = flips in the final triangulation");
  RF_CHECK_MSG(run.lengths == run.geometry.lengths, name + ": final_lengths = geometry lengths");
  const std::size_t nv = itr.number_of_vertices();
  RF_CHECK_MSG(run.u.size() == nv && run.lengths.size() == itr.number_of_edges(), name + ": output sizes");
  if(run.u.size() != nv || run.lengths.size() != itr.number_of_edges()) return;
  bool boundary_zero = true;
  for(Index v = 0; v < Index(nv); ++v) if(itr.is_boundary_vertex(v) && run.u[v] != 0.0) boundary_zero = false;
  RF_CHECK_MSG(boundary_zero, name + ": u == 0 exactly on the boundary");
  bool boundary_lengths = true;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e)
    if(itr.is_boundary_edge(e) && run.lengths[e] != itr.length(e)) boundary_lengths = false;
  RF_CHECK_MSG(boundary_lengths, name + ": boundary lengths kept exactly");
  const std::vector<double> from_u = lengths_from_u(itr, run.u);
  double worst_l = 0;
  for(std::size_t e = 0; e < from_u.size(); ++e) worst_l = (std::max)(worst_l, std::abs(from_u[e] - run.lengths[e]) / from_u[e]);
  RF_CHECK_MSG(worst_l <= 1e-15, name + ": final lengths = exp((u_i + u_j)/2) l0_ij, " + str(worst_l));
  std::vector<double> k;
  const bool valid = curvature_from_lengths(itr, run.lengths, k);
  RF_CHECK_MSG(valid, name + ": the final lengths satisfy the triangle inequalities");
  if(!valid) return;
  double err = 0;
  for(Index v = 0; v < Index(nv); ++v) if(!itr.is_boundary_vertex(v)) err = (std::max)(err, std::abs(k[v]));
  // at the accuracy itself: the recomputed error is the reported one to 1e-12 (below), and the
  // reported one is at most the accuracy (the flow's stopping rule)
  RF_CHECK_MSG(err <= accuracy, name + ": recomputed interior curvature " + str(err) + " within the accuracy " + str(accuracy));
  RF_CHECK_MSG(run.result.max_curvature_error <= accuracy, name + ": reported error within the accuracy");
  RF_CHECK_MSG(std::abs(err - run.result.max_curvature_error) <= 1e-12, name + ": reported error = recomputed error");
  RF_CHECK_MSG(gauss_bonnet_defect(itr, k) <= gauss_bonnet_tolerance(itr),
               name + ": Gauss-Bonnet at the result, defect " + str(gauss_bonnet_defect(itr, k)));
}

/// Gauss-Bonnet at u = 0, with the package's curvature and with the one recomputed here
static void check_gauss_bonnet_at_zero(const std::string& name, const Itr& itr)
{
  RF::internal::Vertex_scaling_metric m(itr);
  const std::vector<double> zero(itr.number_of_vertices(), 0.0);
  RF_CHECK_MSG(m.evaluate(zero), name + ": the input metric is valid");
  std::vector<double> k;
  RF_CHECK_MSG(curvature_from_lengths(itr, itr.lengths(), k), name + ": the input lengths are triangles");
  RF_CHECK_MSG(gauss_bonnet_defect(itr, m.curvature()) <= gauss_bonnet_tolerance(itr),
               name + ": Gauss-Bonnet at u = 0 (package curvature), defect " + str(gauss_bonnet_defect(itr, m.curvature())));
  RF_CHECK_MSG(gauss_bonnet_defect(itr, k) <= gauss_bonnet_tolerance(itr),
               name + ": Gauss-Bonnet at u = 0 (recomputed), defect " + str(gauss_bonnet_defect(itr, k)));
  double diff = 0;
  for(std::size_t v = 0; v < k.size(); ++v) diff = (std::max)(diff, std::abs(k[v] - m.curvature()[v]));
  RF_CHECK_MSG(diff <= 1e-11, name + ": package curvature = recomputed curvature, " + str(diff));
}

// =============================================================================================
// 2, 3. Gauss-Bonnet and targets on the bundled meshes, mesh-level on both mesh types

template <class Mesh>
struct Mesh_maps
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  std::map<vertex_descriptor, double> u_storage, k_storage;
  std::map<edge_descriptor, double> l_storage;
  std::map<vertex_descriptor, Point_2> vuv_storage;
  std::map<halfedge_descriptor, Point_2> huv_storage;
  boost::associative_property_map<std::map<vertex_descriptor, double> > u, k;
  boost::associative_property_map<std::map<edge_descriptor, double> > l;
  boost::associative_property_map<std::map<vertex_descriptor, Point_2> > vuv;
  boost::associative_property_map<std::map<halfedge_descriptor, Point_2> > huv;

  explicit Mesh_maps(const Mesh& mesh)
    : u(u_storage), k(k_storage), l(l_storage), vuv(vuv_storage), huv(huv_storage)
  {
    for(auto v : vertices(mesh)) { u_storage[v] = SENTINEL; k_storage[v] = 0.0; vuv_storage[v] = Point_2(SENTINEL, SENTINEL); }
    for(auto e : edges(mesh)) l_storage[e] = SENTINEL;
    for(auto h : halfedges(mesh)) huv_storage[h] = Point_2(SENTINEL, SENTINEL);
  }
  Mesh_maps(const Mesh_maps&) = delete;

  bool u_untouched() const { for(const auto& p : u_storage) if(p.second != SENTINEL) return false; return true; }
  bool l_untouched() const { for(const auto& p : l_storage) if(p.second != SENTINEL) return false; return true; }
  bool uv_untouched() const
  {
    for(const auto& p : vuv_storage) if(p.second.x() != SENTINEL) return false;
    for(const auto& p : huv_storage) if(p.second.x() != SENTINEL) return false;
    return true;
  }
  bool all_untouched() const { return u_untouched() && l_untouched() && uv_untouched(); }
};

template <class Mesh>
static std::vector<std::array<double, 3> > mesh_points(const Mesh& mesh)
{
  std::vector<std::array<double, 3> > pts;
  for(auto v : vertices(mesh)) { const Point_3& p = get(CGAL::vertex_point, mesh, v); pts.push_back({{ p.x(), p.y(), p.z() }}); }
  return pts;
}

template <class Mesh>
static double edge_length(const Mesh& mesh, typename boost::graph_traits<Mesh>::edge_descriptor e)
{
  const Point_3& p = get(CGAL::vertex_point, mesh, source(halfedge(e, mesh), mesh));
  const Point_3& q = get(CGAL::vertex_point, mesh, target(halfedge(e, mesh), mesh));
  const double dx = p.x() - q.x(), dy = p.y() - q.y(), dz = p.z() - q.z();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// curvature per vertex of `mesh` from a per-edge length map (recomputed here)
template <class Mesh, class LengthMap>
static std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double>
mesh_curvature(const Mesh& mesh, const LengthMap& lmap, bool& valid)
{
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double> k;
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, long double> sum;
  valid = true;
  for(auto f : faces(mesh)) {
    const auto h0 = halfedge(f, mesh), h1 = next(h0, mesh), h2 = next(h1, mesh);
    const double l0 = get(lmap, edge(h0, mesh)), l1 = get(lmap, edge(h1, mesh)), l2 = get(lmap, edge(h2, mesh));
    double ang[3];
    if(!triangle_angles(l0, l1, l2, ang)) { valid = false; continue; }
    // the corner at target(h0) lies between h0 and h1: it is opposite h2; and so on
    sum[target(h1, mesh)] += ang[0];
    sum[target(h2, mesh)] += ang[1];
    sum[target(h0, mesh)] += ang[2];
  }
  for(auto v : vertices(mesh)) k[v] = double((CGAL::is_border(v, mesh) ? PI : 2 * PI) - sum[v]);
  return k;
}

template <class Mesh>
static void test_bundled_free_boundary(const std::string& label, const std::string& file)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const RF::Polygon_soup soup = read_soup(bundled(file));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  const std::string name = label + " " + file;
  const Itr itr = soup_to_itr(soup);
  check_gauss_bonnet_at_zero(name, itr);

  Mesh_maps<Mesh> maps(mesh);
  // (without flips: the edge length map then holds the metric on the input triangulation)
  const RF::Flow_result r = RF::compute_ricci_flow(mesh, RF::parameters::vertex_conformal_factor_map(maps.u).edge_length_map(maps.l).edge_flips(false));
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
  RF_CHECK_MSG(r.max_curvature_error <= 1e-10, name + ": default accuracy 1e-10, got " + str(r.max_curvature_error));
  bool boundary_zero = true, all_written = true;
  for(vertex_descriptor v : vertices(mesh)) {
    if(CGAL::is_border(v, mesh) && get(maps.u, v) != 0.0) boundary_zero = false;
    if(get(maps.u, v) == SENTINEL) all_written = false;
  }
  RF_CHECK_MSG(boundary_zero, name + ": u == 0 exactly on boundary vertices");
  RF_CHECK_MSG(all_written && !maps.l_untouched(), name + ": every vertex and edge written");
  bool valid = false;
  const auto k = mesh_curvature(mesh, maps.l, valid);
  RF_CHECK_MSG(valid, name + ": the returned lengths are triangles");
  double err = 0;
  long double sum = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    sum += k.at(v);
    if(!CGAL::is_border(v, mesh)) err = (std::max)(err, std::abs(k.at(v)));
  }
  RF_CHECK_MSG(err <= 1e-10, name + ": curvature recomputed from the returned lengths " + str(err) + " within the default accuracy 1e-10");
  RF_CHECK_MSG(std::abs(double(sum - 2.0L * PI)) <= gauss_bonnet_tolerance(itr), name + ": Gauss-Bonnet at the result (chi = 1)");
  // the same through the mesh-independent function
  const Flow_run run = run_free_boundary(itr);
  RF_CHECK(run.result.status == Status::OK);
  check_free_boundary_result(name + " (intrinsic)", itr, run, 1e-10);
}

// =============================================================================================
// cones, prescribed boundary curvature, Moebius oracle

template <class Mesh>
static void test_cones(const std::string& label)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const RF::Polygon_soup soup = read_soup(bundled("nefertiti.off"));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  const Itr itr = soup_to_itr(soup);
  std::vector<vertex_descriptor> vs(vertices(mesh).begin(), vertices(mesh).end());
  const std::vector<Index> cones = spread_interior_vertices(itr, 4);
  Mesh_maps<Mesh> maps(mesh);
  std::vector<double> target(itr.number_of_vertices(), 0.0);
  for(vertex_descriptor v : vs) if(CGAL::is_border(v, mesh)) put(maps.k, v, 0.3); // ignored by FREE
  for(Index c : cones) { target[c] = PI / 2; put(maps.k, vs[itr.input_vertex(c)], PI / 2); }
  const RF::Flow_result r = RF::compute_ricci_flow(mesh,
      RF::parameters::target_curvature_map(maps.k).vertex_conformal_factor_map(maps.u).edge_length_map(maps.l).edge_flips(false));
  const std::string name = label + " nefertiti with 4 cones pi/2";
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
  if(!r) return;
  bool valid = false;
  const auto k = mesh_curvature(mesh, maps.l, valid);
  RF_CHECK(valid);
  double err = 0;
  bool boundary_zero = true;
  for(std::size_t i = 0; i < vs.size(); ++i) {
    if(CGAL::is_border(vs[i], mesh)) { if(get(maps.u, vs[i]) != 0.0) boundary_zero = false; continue; }
    double t = 0;
    for(Index c : cones) if(itr.input_vertex(c) == i) t = PI / 2;
    err = (std::max)(err, std::abs(k.at(vs[i]) - t));
  }
  RF_CHECK_MSG(boundary_zero, name + ": free boundary ignores the map on the boundary (u == 0)");
  RF_CHECK_MSG(err <= 1e-10, name + ": cones and flat interior reached (recomputed), " + str(err));
  // the parameterization cuts the cones: halfedge uv written, vertex uv not
  Mesh_maps<Mesh> pmaps(mesh);
  const RF::Parameterization_result p = RF::ricci_flow_parameterization(mesh,
      RF::parameters::target_curvature_map(maps.k).vertex_uv_map(pmaps.vuv).halfedge_uv_map(pmaps.huv));
  RF_CHECK_MSG(p.status == Status::OK, name + " (parameterization): " + p.message);
  if(p) {
    RF_CHECK_MSG(p.cones.size() == 4 && !p.layout.per_vertex, name + ": 4 cones, cut layout");
    bool vuv_untouched = true;
    for(const auto& e : pmaps.vuv_storage) if(e.second.x() != SENTINEL) vuv_untouched = false;
    RF_CHECK_MSG(vuv_untouched, name + ": vertex_uv_map is not written when a cut was needed");
    bool huv_written = true;
    for(auto f : faces(mesh)) for(auto h : halfedges_around_face(halfedge(f, mesh), mesh)) if(get(pmaps.huv, h).x() == SENTINEL) huv_written = false;
    RF_CHECK_MSG(huv_written, name + ": halfedge_uv_map written for every face corner");
  }
}

/// boundary curvature prescribed so that the boundary becomes roughly a circle
template <class Mesh>
static void test_prescribed_boundary(const std::string& label)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const RF::Polygon_soup soup = read_soup(bundled("nefertiti.off"));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  Mesh_maps<Mesh> maps(mesh);
  double perimeter = 0;
  for(auto h : halfedges(mesh)) if(is_border(h, mesh)) perimeter += edge_length(mesh, edge(h, mesh));
  long double target_sum = 0;
  for(auto h : halfedges(mesh)) if(is_border(h, mesh)) {
    // the border halfedge h contributes half its length to both of its end points
    const double share = PI * edge_length(mesh, edge(h, mesh)) / perimeter;
    put(maps.k, source(h, mesh), get(maps.k, source(h, mesh)) + share);
    put(maps.k, target(h, mesh), get(maps.k, target(h, mesh)) + share);
  }
  for(vertex_descriptor v : vertices(mesh)) target_sum += get(maps.k, v);
  const std::string name = label + " nefertiti, boundary prescribed (circle)";
  RF_CHECK_MSG(std::abs(double(target_sum) - 2 * PI) <= 1e-12, name + ": the target satisfies Gauss-Bonnet");
  const RF::Flow_result r = RF::compute_ricci_flow(mesh,
      RF::parameters::target_curvature_map(maps.k).boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE)
                     .vertex_conformal_factor_map(maps.u).edge_length_map(maps.l).edge_flips(false));
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
  if(!r) return;
  bool valid = false;
  const auto k = mesh_curvature(mesh, maps.l, valid);
  RF_CHECK(valid);
  double err = 0;
  long double sum = 0;
  for(vertex_descriptor v : vertices(mesh)) { err = (std::max)(err, std::abs(k.at(v) - get(maps.k, v))); sum += k.at(v); }
  RF_CHECK_MSG(err <= 1e-10, name + ": every vertex reaches its target (recomputed), " + str(err));
  RF_CHECK_MSG(std::abs(double(sum) - 2 * PI) <= gauss_bonnet_tolerance(soup_to_itr(soup)),
               name + ": Gauss-Bonnet of the result, defect " + str(std::abs(double(sum) - 2 * PI)));
  // the gauge: the first vertex keeps u = 0
  RF_CHECK_MSG(get(maps.u, *vertices(mesh).begin()) == 0.0, name + ": gauge vertex keeps u = 0");
  // without a map PRESCRIBED_CURVATURE is refused
  Mesh_maps<Mesh> none(mesh);
  const RF::Flow_result bad = RF::compute_ricci_flow(mesh,
      RF::parameters::boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE).vertex_conformal_factor_map(none.u));
  RF_CHECK_MSG(bad.status == Status::INVALID_PARAMETER && none.u_untouched(), name + ": PRESCRIBED_CURVATURE without a map");
}

/// a planar disk A and its image B under z -> 1/(z - c): B's lengths are exactly A's scaled by
/// u_i = log |f'(z_i)| = -2 log |z_i - c|, so the flow from A to B's curvature must find that u
static void test_moebius_oracle()
{
  const RF::Polygon_soup A = make_grid_disk(12, 21, [](double x, double y) { return std::array<double, 3>{{ x, y, 0.0 }}; });
  const double cx = 1.3, cy = 0.6;
  RF::Polygon_soup B = A;
  std::vector<double> u_exact(A.points.size());
  for(std::size_t i = 0; i < A.points.size(); ++i) {
    const double x = A.points[i][0] - cx, y = A.points[i][1] - cy, r2 = x * x + y * y;
    B.points[i] = {{ x / r2, -y / r2, 0.0 }};
    u_exact[i] = -std::log(r2);
  }
  const Itr ia = soup_to_itr(A), ib = soup_to_itr(B);
  std::vector<double> kb;
  RF_CHECK(curvature_from_lengths(ib, ib.lengths(), kb));
  // the identity of lengths, exactly up to rounding
  const std::vector<double> la = lengths_from_u(ia, u_exact);
  double worst = 0;
  for(std::size_t e = 0; e < la.size(); ++e) worst = (std::max)(worst, std::abs(la[e] - ib.length(Index(e))) / la[e]);
  RF_CHECK_MSG(worst <= 1e-13, "Moebius: l'_ij = exp((u_i+u_j)/2) l_ij " + str(worst));

  // (a) curvature prescribed everywhere: u - u_0 is the exact one
  {
    RF::Flow_target t = RF::make_curvature_target(ia, kb);
    std::vector<double> u, lengths;
    RF::Flow_geometry g;
    const RF::Flow_result r = RF::compute_ricci_flow(ia, t, u, RF::Flow_settings(), RF::Flow_callbacks(), &lengths, &g);
    RF_CHECK_MSG(r.status == Status::OK, "Moebius, prescribed curvature: " + r.message);
    double du = 0;
    for(std::size_t v = 0; v < u.size(); ++v) du = (std::max)(du, std::abs((u[v] - u[0]) - (u_exact[v] - u_exact[0])));
    RF_CHECK_MSG(u.size() == u_exact.size() && u[0] == 0.0, "Moebius: the gauge vertex keeps its u");
    std::printf("  prescribed curvature: %zu iterations, max |(u - u_0) - exact| = %s\n", r.iterations, str(du).c_str());
    RF_CHECK_MSG(du <= 1e-8, "Moebius, prescribed curvature: u - u_0 exact to " + str(du));
    std::vector<double> k;
    RF_CHECK(curvature_from_lengths(g.triangulation, lengths, k));
    RF_CHECK_MSG(max_target_error(t, k) <= 1e-10, "Moebius: target reached (recomputed on the final triangulation), " + str(max_target_error(t, k)));
    RF_CHECK_MSG(gauss_bonnet_defect(g.triangulation, k) <= gauss_bonnet_tolerance(ia), "Moebius: Gauss-Bonnet at the result");
  }
  // (b) Dirichlet: u prescribed on the boundary, flat inside: u is the exact one
  {
    RF::Flow_target t = RF::make_free_boundary_target(ia);
    for(Index v = 0; v < Index(ia.number_of_vertices()); ++v) if(ia.is_boundary_vertex(v)) t.value[v] = u_exact[v];
    // start from the affine least-squares fit of the boundary values (u = 0 inside would jump
    // across the boundary ring and break triangle inequalities at the initial metric)
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for(Index v = 0; v < Index(ia.number_of_vertices()); ++v)
      if(ia.is_boundary_vertex(v)) {
        const Eigen::Vector3d row(1.0, A.points[ia.input_vertex(v)][0], A.points[ia.input_vertex(v)][1]);
        M += row * row.transpose();
        rhs += row * u_exact[ia.input_vertex(v)];
      }
    const Eigen::Vector3d fit = M.ldlt().solve(rhs);
    std::vector<double> u(ia.number_of_vertices());
    for(Index v = 0; v < Index(u.size()); ++v)
      u[v] = fit[0] + fit[1] * A.points[ia.input_vertex(v)][0] + fit[2] * A.points[ia.input_vertex(v)][1];
    const RF::Flow_result r = RF::compute_ricci_flow(ia, t, u);
    RF_CHECK_MSG(r.status == Status::OK, "Moebius, Dirichlet: " + r.message);
    double du = 0;
    bool kept = true;
    for(Index v = 0; v < Index(u.size()); ++v) {
      du = (std::max)(du, std::abs(u[v] - u_exact[v]));
      if(ia.is_boundary_vertex(v) && u[v] != u_exact[v]) kept = false;
    }
    RF_CHECK_MSG(kept, "Moebius, Dirichlet: SCALE vertices keep their value exactly");
    std::printf("  Dirichlet: %zu iterations, max |u - exact| = %s\n", r.iterations, str(du).c_str());
    RF_CHECK_MSG(du <= 1e-8, "Moebius, Dirichlet: u exact to " + str(du));
  }
}

// =============================================================================================
// settings: one name per setting (the named parameter's), defaults in one place, deprecated aliases

/// every field of `a` and `b` equal (the aliases' own values too)
static bool same_settings(const RF::Flow_settings& a, const RF::Flow_settings& b)
{
  return a.flow_method == b.flow_method && a.accuracy == b.accuracy && a.number_of_iterations == b.number_of_iterations &&
         a.maximum_running_time == b.maximum_running_time && a.time_step == b.time_step && a.sparse_solver == b.sparse_solver &&
         a.edge_flips == b.edge_flips && a.symmetric_double == b.symmetric_double && a.record_flips == b.record_flips &&
         a.self_folded_triangles == b.self_folded_triangles && a.mollification == b.mollification &&
         a.conformal_scheme == b.conformal_scheme && a.thurston_radius_factor == b.thurston_radius_factor &&
         a.dynamic_flips == b.dynamic_flips && a.precision == b.precision;
}

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations" // (this section uses the aliases on purpose)
#endif
static void test_settings()
{
  // the defaults: the named parameters' are the struct's, field by field
  const RF::Flow_settings d;
  RF_CHECK(same_settings(RF::internal::flow_settings_from(RF::parameters::default_values()), d));
  RF_CHECK(d.flow_method == RF::Flow_method::NEWTON && d.accuracy == 1e-10 && d.number_of_iterations == 0 &&
           d.maximum_running_time == std::numeric_limits<double>::infinity() && d.time_step == 0.5 && d.sparse_solver == nullptr &&
           !d.edge_flips && d.conformal_scheme == RF::Conformal_scheme::VERTEX_SCALING && d.precision == RF::Precision::DOUBLE);
  // each named parameter reaches its field of the same name
  RF::Sparse_cholesky_solver solver;
  const RF::Flow_settings n = RF::internal::flow_settings_from(
    RF::parameters::flow_method(RF::Flow_method::GRADIENT_FLOW).accuracy(1e-9).number_of_iterations(7).maximum_running_time(3.0)
      .time_step(0.25).sparse_solver(static_cast<RF::Sparse_symmetric_solver*>(&solver)).edge_flips(true)
      .conformal_scheme(RF::Conformal_scheme::TANGENTIAL));
  RF_CHECK(n.flow_method == RF::Flow_method::GRADIENT_FLOW && n.accuracy == 1e-9 && n.number_of_iterations == 7 &&
           n.maximum_running_time == 3.0 && n.time_step == 0.25 && n.sparse_solver == &solver && n.edge_flips &&
           n.conformal_scheme == RF::Conformal_scheme::TANGENTIAL);
  // each alias compiles and wins over the default of its new field
  {
    RF::Flow_settings a;
    a.method = RF::Flow_method::GRADIENT_FLOW;
    a.max_iterations = 7;
    a.max_seconds = 3.0;
    a.solver = &solver;
    a.flips = true;
    a.scheme = RF::Conformal_scheme::TANGENTIAL;
    RF_CHECK(a.method.is_set() && RF::Flow_method(a.method) == RF::Flow_method::GRADIENT_FLOW && a.flow_method == RF::Flow_method::NEWTON);
    std::string why;
    RF_CHECK(RF::check_flow_settings(a, why) == Status::OK);
    RF_CHECK(a.flow_method == RF::Flow_method::GRADIENT_FLOW && a.number_of_iterations == 7 && a.maximum_running_time == 3.0 &&
             a.sparse_solver == &solver && a.edge_flips && a.conformal_scheme == RF::Conformal_scheme::TANGENTIAL);
    // an alias and its new field set to the same value agree
    RF::Flow_settings b;
    b.flips = true;
    b.edge_flips = true;
    RF_CHECK(RF::check_flow_settings(b, why) == Status::OK && b.edge_flips);
    // an unset alias reads as the default, never as the new field
    RF::Flow_settings c;
    c.edge_flips = true;
    RF_CHECK(!bool(c.flips) && !c.flips.is_set() && RF::check_flow_settings(c, why) == Status::OK && c.edge_flips);
  }
  // a flow through the old names is the flow through the new ones, bit for bit
  const Itr itr = soup_to_itr(read_soup(bundled("nefertiti.off")));
  {
    RF::Flow_settings old_names, new_names;
    old_names.flips = true;
    old_names.max_iterations = 50;
    new_names.edge_flips = true;
    new_names.number_of_iterations = 50;
    const Flow_run a = run_free_boundary(itr, old_names), b = run_free_boundary(itr, new_names);
    RF_CHECK(a.result.status == Status::OK && b.result.status == Status::OK && a.result.flips > 0 && a.result.flips == b.result.flips);
    RF_CHECK(a.u == b.u && a.lengths == b.lengths);
  }
  // an alias that conflicts with its new field is refused, at every entry point
  {
    RF::Flow_settings bad;
    bad.flips = false;
    bad.edge_flips = true;
    const Flow_run r = run_free_boundary(itr, bad);
    RF_CHECK_MSG(r.result.status == Status::INVALID_PARAMETER && r.result.message.find("deprecated") != std::string::npos, r.result.message);
    RF_CHECK(RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr), bad).status == Status::INVALID_PARAMETER);
    RF::Flow_settings bad2;
    bad2.scheme = RF::Conformal_scheme::THURSTON;
    bad2.conformal_scheme = RF::Conformal_scheme::TANGENTIAL;
    RF_CHECK(run_free_boundary(itr, bad2).result.status == Status::INVALID_PARAMETER);
  }
  // the time limit: 0 and +infinity are none (the flow runs to OK); negative and NaN are refused
  for(double t : {0.0, std::numeric_limits<double>::infinity()}) {
    RF::Flow_settings s;
    s.maximum_running_time = t;
    const Flow_run r = run_free_boundary(itr, s);
    RF_CHECK_MSG(r.result.status == Status::OK, "maximum_running_time " + std::to_string(t) + ": " + RF::status_name(r.result.status));
  }
  for(double t : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    RF::Flow_settings s;
    s.maximum_running_time = t;
    RF_CHECK(run_free_boundary(itr, s).result.status == Status::INVALID_PARAMETER);
  }
  {
    Surface_mesh mesh;
    soup_to_mesh(read_soup(bundled("nefertiti.off")), mesh);
    RF_CHECK(RF::compute_ricci_flow(mesh, RF::parameters::maximum_running_time(0.0)).status == Status::OK);
  }
  // the input checks' alias of allow_isolated_vertices
  {
    RF::Input_check_options o;
    RF_CHECK(!o.isolated_vertices_allowed());
    o.allow_unreferenced_vertices = true;
    RF_CHECK(o.isolated_vertices_allowed() && !o.allow_isolated_vertices);
    RF::Input_check_options p;
    p.allow_isolated_vertices = true;
    RF_CHECK(p.isolated_vertices_allowed() && !bool(p.allow_unreferenced_vertices));
  }
}
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

// =============================================================================================
// 3. accuracy, 4. planar meshes

static void test_accuracy()
{
  const Itr itr = soup_to_itr(read_soup(bundled("mushroom.off")));
  RF::Flow_settings loose, tight;
  loose.accuracy = 1e-6;
  tight.accuracy = 1e-12;
  const Flow_run a = run_free_boundary(itr, loose), b = run_free_boundary(itr, tight);
  RF_CHECK(a.result.status == Status::OK && b.result.status == Status::OK);
  RF_CHECK_MSG(a.result.iterations < b.result.iterations,
               "accuracy 1e-6 stops earlier: " + std::to_string(a.result.iterations) + " vs " + std::to_string(b.result.iterations));
  RF_CHECK(a.result.max_curvature_error <= 1e-6 && b.result.max_curvature_error <= 1e-12);
  check_free_boundary_result("mushroom accuracy 1e-12", itr, b, 1e-12);
  check_free_boundary_result("mushroom accuracy 1e-6", itr, a, 1e-6);
  RF::Flow_settings bad;
  bad.accuracy = 0;
  RF_CHECK(run_free_boundary(itr, bad).result.status == Status::INVALID_PARAMETER);
  bad.accuracy = 1e-10; bad.maximum_running_time = -1;
  RF_CHECK(run_free_boundary(itr, bad).result.status == Status::INVALID_PARAMETER);
}

template <class Mesh>
static void test_planar_mesh(const std::string& name, const RF::Polygon_soup& soup)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  for(double accuracy : { 1e-10, 1e-13 }) {
    Mesh_maps<Mesh> maps(mesh);
    const RF::Flow_result r = RF::compute_ricci_flow(mesh,
        RF::parameters::accuracy(accuracy).vertex_conformal_factor_map(maps.u).edge_length_map(maps.l));
    const std::string n = name + " accuracy " + str(accuracy);
    RF_CHECK_MSG(r.status == Status::OK, n + ": " + r.message);
    RF_CHECK_MSG(r.iterations <= 1, n + ": 0 or 1 iterations, got " + std::to_string(r.iterations));
    double umax = 0;
    for(vertex_descriptor v : vertices(mesh)) umax = (std::max)(umax, std::abs(get(maps.u, v)));
    RF_CHECK_MSG(umax <= 1e-12, n + ": u = 0, max |u| = " + str(umax));
    double lmax = 0;
    for(auto e : edges(mesh)) lmax = (std::max)(lmax, std::abs(get(maps.l, e) - edge_length(mesh, e)) / edge_length(mesh, e));
    RF_CHECK_MSG(lmax <= 1e-12, n + ": lengths kept to " + str(lmax));
  }
}

static void test_planar()
{
  const RF::Polygon_soup flat = make_grid_disk(15, 31, [](double x, double y) { return std::array<double, 3>{{ x, y, 0.0 }}; });
  // an arbitrarily rotated and translated plane: orthonormal frame from a fixed rotation
  const double a = 0.7, b = -1.1, c = 0.4;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
  const double R[3][3] = { { cb * cc, -cb * sc, sb },
                           { sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb },
                           { -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb } };
  const RF::Polygon_soup tilted = make_grid_disk(15, 32, [&R](double x, double y) {
    return std::array<double, 3>{{ R[0][0] * x + R[0][1] * y + 0.3, R[1][0] * x + R[1][1] * y - 2.0, R[2][0] * x + R[2][1] * y + 5.0 }};
  });
  test_planar_mesh<Surface_mesh>("planar z=0 (Surface_mesh)", flat);
  test_planar_mesh<Polyhedron>("planar z=0 (Polyhedron_3)", flat);
  test_planar_mesh<Surface_mesh>("planar rotated (Surface_mesh)", tilted);
  test_planar_mesh<Polyhedron>("planar rotated (Polyhedron_3)", tilted);
}

// =============================================================================================
// 5. gradient flow

static void test_gradient_flow()
{
  const Itr itr = soup_to_itr(read_soup(bundled("nefertiti.off")));
  const RF::Flow_target target = RF::make_free_boundary_target(itr);
  const Flow_run newton = run_free_boundary(itr);
  RF_CHECK(newton.result.status == Status::OK);

  RF::Flow_settings gs;
  gs.flow_method = RF::Flow_method::GRADIENT_FLOW;
  gs.time_step = 2.0;
  Recorder rec;
  rec.set_target(target);
  rec.nv = itr.number_of_vertices(); rec.ne = itr.number_of_edges();
  std::vector<double> u;
  const auto t0 = std::chrono::steady_clock::now();
  const RF::Flow_result g = RF::compute_ricci_flow(itr, target, u, gs, callbacks_of(rec));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("  gradient flow nefertiti dt=2: %s, %zu iterations, %zu factorizations, error %s, %.2f s\n",
              RF::status_name(g.status), g.iterations, g.factorizations, str(g.max_curvature_error).c_str(), secs);
  RF_CHECK_MSG(g.status == Status::OK, "gradient flow: " + g.message);
  RF_CHECK(g.max_curvature_error <= 1e-10);
  RF_CHECK_MSG(g.iterations > newton.result.iterations, "the gradient flow takes more steps than Newton");
  RF_CHECK_MSG(g.factorizations < g.iterations, "the factor of (I + dt H) is reused");
  double du = 0;
  for(std::size_t v = 0; v < u.size(); ++v) du = (std::max)(du, std::abs(u[v] - newton.u[v]));
  RF_CHECK_MSG(u.size() == newton.u.size() && du <= 1e-8, "gradient flow and Newton give the same u, " + str(du));
  // the error does not increase (nefertiti is nearly Delaunay: (I + dt H)^-1 contracts the max norm)
  bool non_increasing = true;
  for(std::size_t i = 1; i < rec.errors.size(); ++i) if(rec.errors[i] > rec.errors[i - 1] * (1 + 1e-12)) non_increasing = false;
  RF_CHECK_MSG(non_increasing, "gradient flow error non-increasing over the iterations");
  bool steps_ok = true;
  for(double s : rec.steps) if(!(s > 0 && s <= gs.time_step)) steps_ok = false;
  RF_CHECK_MSG(steps_ok, "gradient flow steps in (0, time_step]");
  RF_CHECK(rec.iterations_in_order() && rec.iterations.size() == g.iterations);

  // small iteration cap, tiny time limit
  RF::Flow_settings capped = gs;
  capped.number_of_iterations = 7;
  std::vector<double> uc;
  const RF::Flow_result c = RF::compute_ricci_flow(itr, target, uc, capped);
  RF_CHECK_MSG(c.status == Status::NOT_CONVERGED && c.iterations == 7, "gradient flow with 7 iterations: NOT_CONVERGED");
  RF_CHECK(!c && c.max_curvature_error > 1e-10);
  RF::Flow_settings timed = gs;
  timed.maximum_running_time = 1e-9;
  std::vector<double> ut;
  const RF::Flow_result t = RF::compute_ricci_flow(itr, target, ut, timed);
  RF_CHECK_MSG(t.status == Status::TIME_LIMIT_REACHED, std::string("gradient flow time limit: ") + RF::status_name(t.status));
  RF::Flow_settings bad = gs;
  bad.time_step = -1;
  std::vector<double> ub;
  RF_CHECK(RF::compute_ricci_flow(itr, target, ub, bad).status == Status::INVALID_PARAMETER);
  // default time step, default cap: converges too (well within 100000 steps)
  RF::Flow_settings defaults;
  defaults.flow_method = RF::Flow_method::GRADIENT_FLOW;
  std::vector<double> ud;
  const RF::Flow_result d = RF::compute_ricci_flow(itr, target, ud, defaults);
  RF_CHECK_MSG(d.status == Status::OK && d.iterations > g.iterations, "gradient flow with dt = 0.5 converges, more slowly");
}

// =============================================================================================
// 6. visitor

static void test_visitor()
{
  const Itr itr = soup_to_itr(read_soup(bundled("mushroom.off")));
  const RF::Flow_target target = RF::make_free_boundary_target(itr);
  Recorder rec;
  rec.set_target(target);
  rec.nv = itr.number_of_vertices(); rec.ne = itr.number_of_edges();
  std::vector<double> u, lengths;
  const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, RF::Flow_settings(), callbacks_of(rec), &lengths);
  RF_CHECK(r.status == Status::OK);
  RF_CHECK_MSG(rec.starts == 1 && rec.start_iteration_zero, "on_start once, iteration 0");
  RF_CHECK_MSG(rec.finishes == 1 && rec.finish_result.status == r.status && rec.finish_result.iterations == r.iterations,
               "on_finish once with the result");
  RF_CHECK_MSG(!rec.calls_after_finish, "no state after on_finish");
  RF_CHECK_MSG(rec.iterations.size() == r.iterations && rec.iterations_in_order(), "iterations 1..n in order");
  RF_CHECK_MSG(rec.sizes_ok, "u, lengths, curvature have the triangulation's sizes");
  RF_CHECK_MSG(rec.worst_error_mismatch == 0.0, "reported error = max |k - k_target| of the curvature given, " + str(rec.worst_error_mismatch));
  RF_CHECK_MSG(rec.last_u == u && rec.last_lengths == lengths, "the last state is the result");
  RF_CHECK(!rec.errors.empty() && rec.errors.back() == r.max_curvature_error);
  bool steps_ok = true;
  for(double s : rec.steps) if(!(s > 0 && s <= 1)) steps_ok = false;
  RF_CHECK_MSG(steps_ok, "Newton steps t in (0, 1]");
  // stopping
  Recorder stop;
  stop.stop_after = 2;
  std::vector<double> us;
  const RF::Flow_result s = RF::compute_ricci_flow(itr, target, us, RF::Flow_settings(), callbacks_of(stop));
  RF_CHECK_MSG(s.status == Status::INTERRUPTED && s.iterations == 2 && stop.iterations.size() == 2, "on_iteration false: INTERRUPTED");
  RF_CHECK(stop.finishes == 1 && stop.finish_result.status == Status::INTERRUPTED);
  RF_CHECK_MSG(stop.last_u == us, "u holds the last accepted iterate after INTERRUPTED");
}

// =============================================================================================
// 7. every documented named parameter is read, for compute_ricci_flow and ricci_flow_parameterization

struct Call_flow
{
  static const char* name() { return "compute_ricci_flow"; }
  template <class Mesh, class NP> RF::Flow_result operator()(const Mesh& m, const NP& np) const { return RF::compute_ricci_flow(m, np); }
};
struct Call_parameterization
{
  static const char* name() { return "ricci_flow_parameterization"; }
  template <class Mesh, class NP> RF::Flow_result operator()(const Mesh& m, const NP& np) const
  {
    const RF::Parameterization_result p = RF::ricci_flow_parameterization(m, np);
    RF::Flow_result r = p.flow;
    r.status = p.status;
    r.message = p.message;
    return r;
  }
};

/// a visitor that counts its calls and stops at a given iteration (copyable, to test by-value passing)
struct Counting_visitor
{
  int calls = 0;
  std::size_t stop_at = 0;
  std::vector<double> first_curvature;
  void on_start(const RF::Flow_state& s) { ++calls; first_curvature = *s.curvature; }
  bool on_iteration(const RF::Flow_state& s) { ++calls; return stop_at == 0 || s.iteration < stop_at; }
  void on_finish(const RF::Flow_result&) { ++calls; }
};

template <class Mesh, class Call>
static void test_named_parameters(const std::string& mesh_name, Call call)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  const std::string tag = std::string(Call::name()) + " on " + mesh_name + ": ";
  const RF::Polygon_soup soup = read_soup(bundled("nefertiti.off"));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  const std::vector<std::array<double, 3> > before = mesh_points(mesh);
  std::vector<vertex_descriptor> vs(vertices(mesh).begin(), vertices(mesh).end());

  // reference run
  Mesh_maps<Mesh> ref(mesh);
  const RF::Flow_result r0 = call(mesh, RF::parameters::vertex_conformal_factor_map(ref.u).edge_length_map(ref.l));
  RF_CHECK_MSG(r0.status == Status::OK, tag + r0.message);
  RF_CHECK_MSG(!ref.u_untouched() && !ref.l_untouched(), tag + "vertex_conformal_factor_map and edge_length_map written");
  bool all_u = true, all_l = true;
  for(const auto& e : ref.u_storage) if(e.second == SENTINEL) all_u = false;
  for(const auto& e : ref.l_storage) if(e.second == SENTINEL) all_l = false;
  RF_CHECK_MSG(all_u && all_l, tag + "every vertex and every edge written");
  // edge_length_map = exp((u_i + u_j)/2) l0_ij with the written u
  double worst = 0;
  for(edge_descriptor e : edges(mesh)) {
    const double expected = std::exp(0.5 * (get(ref.u, source(halfedge(e, mesh), mesh)) + get(ref.u, target(halfedge(e, mesh), mesh)))) * edge_length(mesh, e);
    worst = (std::max)(worst, std::abs(get(ref.l, e) - expected) / expected);
  }
  RF_CHECK_MSG(worst <= 1e-15, tag + "edge_length_map = exp((u_i+u_j)/2) l0_ij, " + str(worst));

  // vertex_point_map: a similar copy (scale s, translation): same u, lengths times s
  {
    const double s = 3.25;
    std::map<vertex_descriptor, Point_3> pos;
    for(vertex_descriptor v : vs) {
      const Point_3& p = get(CGAL::vertex_point, mesh, v);
      pos[v] = Point_3(s * p.x() + 1.5, s * p.y() - 0.25, s * p.z() + 4.0);
    }
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result r = call(mesh, RF::parameters::vertex_point_map(boost::make_assoc_property_map(pos))
                                          .vertex_conformal_factor_map(m.u).edge_length_map(m.l));
    RF_CHECK_MSG(r.status == Status::OK, tag + "vertex_point_map: " + r.message);
    double du = 0, dl = 0;
    for(vertex_descriptor v : vs) du = (std::max)(du, std::abs(get(m.u, v) - get(ref.u, v)));
    for(edge_descriptor e : edges(mesh)) dl = (std::max)(dl, std::abs(get(m.l, e) / (s * get(ref.l, e)) - 1));
    RF_CHECK_MSG(du <= 1e-9, tag + "vertex_point_map: u invariant under similarity, " + str(du));
    RF_CHECK_MSG(dl <= 1e-9, tag + "vertex_point_map: lengths scaled by s, " + str(dl));
  }
  // vertex_index_map: reversed numbering: same result, intrinsic vertices in the reversed order
  {
    std::map<vertex_descriptor, std::size_t> idx;
    for(std::size_t i = 0; i < vs.size(); ++i) idx[vs[i]] = vs.size() - 1 - i;
    Counting_visitor v_def, v_rev;
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result a = call(mesh, RF::parameters::visitor(std::ref(v_def)));
    const RF::Flow_result b = call(mesh, RF::parameters::vertex_index_map(boost::make_assoc_property_map(idx))
                                          .visitor(std::ref(v_rev)).vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(a.status == Status::OK && b.status == Status::OK, tag + "vertex_index_map: " + b.message);
    std::vector<double> reversed(v_def.first_curvature.rbegin(), v_def.first_curvature.rend());
    // (equal up to rounding: the Delaunay flips of the input metric may break ties differently)
    double dk = reversed.size() == v_rev.first_curvature.size() ? 0.0 : 1.0;
    for(std::size_t i = 0; i < reversed.size() && dk < 1; ++i) dk = (std::max)(dk, std::abs(reversed[i] - v_rev.first_curvature[i]));
    RF_CHECK_MSG(!reversed.empty() && dk <= 1e-12, tag + "vertex_index_map numbers the vertices, " + str(dk));
    double du = 0;
    for(vertex_descriptor v : vs) du = (std::max)(du, std::abs(get(m.u, v) - get(ref.u, v)));
    RF_CHECK_MSG(du <= 1e-9, tag + "vertex_index_map: same u per vertex, " + str(du));
  }
  // number_of_iterations, also through a plain CGAL pack
  {
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result r = call(mesh, RF::parameters::number_of_iterations(1).vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(r.status == Status::NOT_CONVERGED && r.iterations == 1 && m.u_untouched(), tag + "number_of_iterations(1): NOT_CONVERGED");
    const RF::Flow_result c = call(mesh, CGAL::parameters::number_of_iterations(2));
    RF_CHECK_MSG(c.status == Status::NOT_CONVERGED && c.iterations == 2, tag + "CGAL's pack is accepted");
  }
  // accuracy
  {
    const RF::Flow_result a = call(mesh, RF::parameters::accuracy(1e-4));
    const RF::Flow_result b = call(mesh, RF::parameters::accuracy(1e-12));
    RF_CHECK_MSG(a.status == Status::OK && b.status == Status::OK && a.iterations < b.iterations && a.max_curvature_error <= 1e-4 &&
                 b.max_curvature_error <= 1e-12 && a.max_curvature_error > 1e-12, tag + "accuracy");
    RF_CHECK_MSG(call(mesh, RF::parameters::accuracy(-1.0)).status == Status::INVALID_PARAMETER, tag + "accuracy must be positive");
  }
  // maximum_running_time
  {
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result r = call(mesh, RF::parameters::maximum_running_time(1e-9).vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(r.status == Status::TIME_LIMIT_REACHED && m.u_untouched(), tag + "maximum_running_time(1e-9): TIME_LIMIT_REACHED");
    RF_CHECK_MSG(call(mesh, RF::parameters::maximum_running_time(100.0)).status == Status::OK, tag + "a generous time limit");
  }
  // visitor: std::ref keeps the state, by value it is copied; false stops with INTERRUPTED
  {
    Counting_visitor by_ref, by_value;
    RF_CHECK(call(mesh, RF::parameters::visitor(std::ref(by_ref))).status == Status::OK);
    RF_CHECK(call(mesh, RF::parameters::visitor(by_value)).status == Status::OK);
    RF_CHECK_MSG(by_ref.calls == int(r0.iterations) + 2 && by_value.calls == 0, tag + "visitor: std::ref and by value");
    Counting_visitor stopper;
    stopper.stop_at = 1;
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result r = call(mesh, RF::parameters::visitor(std::ref(stopper)).vertex_conformal_factor_map(m.u).edge_length_map(m.l));
    RF_CHECK_MSG(r.status == Status::INTERRUPTED && r.iterations == 1 && m.u_untouched() && m.l_untouched(), tag + "visitor stops: INTERRUPTED");
  }
  // target_curvature_map (tested in depth in test_cones): a small cone changes u inside, not on the boundary
  {
    const Itr itr = soup_to_itr(soup);
    const Index cone = spread_interior_vertices(itr, 1)[0];
    Mesh_maps<Mesh> m(mesh);
    put(m.k, vs[itr.input_vertex(cone)], 0.5);
    const RF::Flow_result r = call(mesh, RF::parameters::target_curvature_map(m.k).vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(r.status == Status::OK, tag + "target_curvature_map: " + r.message);
    // a positive cone raises u at the cone above the flat metric's: H = dk/du is an M-matrix on
    // the interior (nefertiti is nearly Delaunay), so du = H^-1 dk >= 0 to first order
    RF_CHECK_MSG(get(m.u, vs[itr.input_vertex(cone)]) > get(ref.u, vs[itr.input_vertex(cone)]) + 1e-3, tag + "target_curvature_map is read");
  }
  // boundary_condition: FREE explicitly = default, PRESCRIBED_CURVATURE tested in test_prescribed_boundary
  {
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result r = call(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::FREE).vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(r.status == Status::OK && m.u_storage == ref.u_storage, tag + "boundary_condition(FREE) = default, bit-identical");
    const RF::Flow_result p = call(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE));
    RF_CHECK_MSG(p.status == Status::INVALID_PARAMETER, tag + "boundary_condition is read (PRESCRIBED_CURVATURE needs a map)");
  }
  // flow_method and time_step
  {
    Recorder rec;
    const RF::Flow_result r = call(mesh, RF::parameters::flow_method(RF::Flow_method::GRADIENT_FLOW).time_step(0.125)
                                          .number_of_iterations(5).visitor(std::ref(rec)));
    RF_CHECK_MSG(r.status == Status::NOT_CONVERGED && r.iterations == 5, tag + "flow_method(GRADIENT_FLOW) with 5 steps");
    bool steps = !rec.steps.empty();
    for(double s : rec.steps) if(!(s > 0 && s <= 0.125 && std::log2(0.125 / s) == std::floor(std::log2(0.125 / s)))) steps = false;
    RF_CHECK_MSG(steps, tag + "time_step(0.125) is the gradient-flow step (halved if needed)");
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result g = call(mesh, RF::parameters::flow_method(RF::Flow_method::GRADIENT_FLOW).time_step(2.0).vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(g.status == Status::OK && g.iterations > r0.iterations, tag + "flow_method(GRADIENT_FLOW) converges in more steps");
    double du = 0;
    for(vertex_descriptor v : vs) du = (std::max)(du, std::abs(get(m.u, v) - get(ref.u, v)));
    RF_CHECK_MSG(du <= 1e-8, tag + "gradient flow u = Newton u, " + str(du));
    RF_CHECK_MSG(call(mesh, RF::parameters::flow_method(RF::Flow_method::GRADIENT_FLOW).time_step(0.0)).status == Status::INVALID_PARAMETER,
                 tag + "time_step must be positive");
  }
  // allow_isolated_vertices: an extra vertex without faces
  {
    Mesh iso = mesh;
    const vertex_descriptor extra = add_vertex(iso);
    put(CGAL::vertex_point, iso, extra, Point_3(10, 10, 10));
    Mesh_maps<Mesh> m(iso);
    const RF::Flow_result refused = call(iso, RF::parameters::vertex_conformal_factor_map(m.u));
    RF_CHECK_MSG(refused.status == Status::UNREFERENCED_VERTICES && m.u_untouched(), tag + "isolated vertex refused by default");
    const RF::Flow_result accepted = call(iso, RF::parameters::allow_isolated_vertices(true).vertex_conformal_factor_map(m.u).edge_length_map(m.l));
    RF_CHECK_MSG(accepted.status == Status::OK, tag + "allow_isolated_vertices(true): " + accepted.message);
    RF_CHECK_MSG(get(m.u, extra) == SENTINEL, tag + "the isolated vertex is left unwritten");
    // the other vertices get the reference values, bit for bit (same intrinsic numbering)
    std::vector<double> a, b;
    for(vertex_descriptor v : vertices(iso)) if(v != extra) a.push_back(get(m.u, v));
    for(vertex_descriptor v : vs) b.push_back(get(ref.u, v));
    RF_CHECK_MSG(a == b, tag + "allow_isolated_vertices: the other vertices are unchanged");
    RF_CHECK(call(iso, RF::parameters::allow_isolated_vertices(false)).status == Status::UNREFERENCED_VERTICES);
  }
  // the mesh is never modified
  RF_CHECK_MSG(mesh_points(mesh) == before && num_faces(mesh) == soup.polygons.size(), tag + "the mesh is unchanged");
}

/// vertex_uv_map and halfedge_uv_map of ricci_flow_parameterization (free boundary: no cut)
/// record_flips at the mesh level: the result of a Riemann map with flips across the boundary
/// (nefertiti's double keeps stuck edges) has its common subdivision with the input rebuilt from
/// the mesh; without the named parameter the subdivision is refused with a message naming it
template <class Mesh>
static void test_record_flips(const std::string& mesh_name)
{
  const std::string tag = "record_flips on " + mesh_name + ": ";
  const RF::Polygon_soup soup = read_soup(bundled("nefertiti.off"));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  const auto np = RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE).edge_flips(true).symmetric_double(true);
  const RF::Parameterization_result pr = RF::ricci_flow_parameterization(mesh, np.record_flips(true));
  const RF::Parameterization_result bare = RF::ricci_flow_parameterization(mesh, np);
  RF_CHECK_MSG(pr.status == Status::OK && pr.symmetric_double && pr.stuck_edges > 0 && pr.double_euclidean_suffix > 0 &&
               !pr.double_flip_sequence.empty() && bare.status == Status::OK && bare.double_flip_sequence.empty(),
               tag + "the flips are recorded exactly when asked: " + pr.message);
  RF::Intrinsic_triangulation itr;
  RF::Mesh_correspondence<Mesh> corr;
  RF_CHECK(bool(RF::make_intrinsic_triangulation(mesh, itr, corr)));
  RF::Common_subdivision cs;
  std::string msg;
  RF_CHECK_MSG(RF::compute_common_subdivision(itr, pr, cs, &msg) == Status::OK, tag + msg);
  // the pieces tile every input face (input metric)
  std::vector<double> area(itr.number_of_faces(), 0.0);
  for(const RF::Common_subdivision::Polygon& P : cs.polygons) {
    const Index f = P.t0_face;
    const double a = itr.length(itr.edge(3 * f)), b = itr.length(itr.edge(3 * f + 1)), c = itr.length(itr.edge(3 * f + 2));
    const double x = (a * a + c * c - b * b) / (2 * a), y = std::sqrt((std::max)(0.0, c * c - x * x));
    double s = 0;
    for(std::size_t k = 0; k < P.vertices.size(); ++k) {
      const auto& p = P.t0_barycentric[k];
      const auto& q = P.t0_barycentric[(k + 1) % P.vertices.size()];
      s += (p[1] * a + p[2] * x) * (q[2] * y) - (q[1] * a + q[2] * x) * (p[2] * y);
    }
    area[f] += 0.5 * s;
  }
  double worst = 0;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    const double a = itr.length(itr.edge(3 * f)), b = itr.length(itr.edge(3 * f + 1)), c = itr.length(itr.edge(3 * f + 2));
    const double x = (a * a + c * c - b * b) / (2 * a), A = 0.5 * a * std::sqrt((std::max)(0.0, c * c - x * x));
    worst = (std::max)(worst, std::abs(area[f] - A) / A);
  }
  RF_CHECK_MSG(!cs.polygons.empty() && worst <= 1e-12, tag + "the subdivision tiles the input faces, " + str(worst));
  RF_CHECK_MSG(RF::compute_common_subdivision(itr, bare, cs, &msg) == Status::INVALID_PARAMETER && msg.find("record_flips") != std::string::npos,
               tag + "without record_flips: refused, " + msg);
}

template <class Mesh>
static void test_uv_maps(const std::string& mesh_name)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const std::string tag = "ricci_flow_parameterization on " + mesh_name + ": ";
  const RF::Polygon_soup soup = read_soup(bundled("nefertiti.off"));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  Mesh_maps<Mesh> m(mesh);
  const RF::Parameterization_result p = RF::ricci_flow_parameterization(mesh,
      RF::parameters::vertex_uv_map(m.vuv).halfedge_uv_map(m.huv).edge_length_map(m.l).vertex_conformal_factor_map(m.u).edge_flips(false));
  RF_CHECK_MSG(p.status == Status::OK && p.layout.per_vertex && p.cones.empty(), tag + p.message);
  if(!p) return;
  bool vuv_written = true, consistent = true, oriented = true;
  for(vertex_descriptor v : vertices(mesh)) if(get(m.vuv, v).x() == SENTINEL) vuv_written = false;
  double worst = 0;
  for(auto f : faces(mesh)) {
    std::vector<Point_2> corner;
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      if(get(m.huv, h) != get(m.vuv, target(h, mesh))) consistent = false;
      corner.push_back(get(m.huv, h));
      // |uv(target) - uv(source)| = final length
      const Point_2& a = get(m.vuv, source(h, mesh));
      const Point_2& b = get(m.vuv, target(h, mesh));
      const double l = get(m.l, edge(h, mesh));
      worst = (std::max)(worst, std::abs(std::sqrt(CGAL::squared_distance(a, b)) - l) / l);
    }
    if(CGAL::orientation(corner[0], corner[1], corner[2]) != CGAL::LEFT_TURN) oriented = false;
  }
  RF_CHECK_MSG(vuv_written, tag + "vertex_uv_map written for every vertex");
  RF_CHECK_MSG(consistent, tag + "halfedge_uv_map(h) = vertex_uv_map(target(h))");
  RF_CHECK_MSG(oriented, tag + "every face positively oriented in the uv plane");
  RF_CHECK_MSG(worst <= 1e-9, tag + "uv edge lengths = final lengths, " + str(worst));
  // the uv of the parameterization and the u of compute_ricci_flow agree
  Mesh_maps<Mesh> f(mesh);
  RF_CHECK(RF::compute_ricci_flow(mesh, RF::parameters::vertex_conformal_factor_map(f.u).edge_flips(false)).status == Status::OK);
  RF_CHECK_MSG(f.u_storage == m.u_storage, tag + "same u as compute_ricci_flow, bit for bit");
}

// =============================================================================================
// 8. bit-identical across mesh types and runs; 9. nothing written on failure

struct Keyed_results
{
  std::vector<double> u;                                        // by vertex position
  std::map<std::pair<std::size_t, std::size_t>, double> lengths; // by sorted end points
  std::vector<std::array<double, 2> > vuv;                      // by vertex position
  std::map<std::pair<std::size_t, std::size_t>, std::array<double, 2> > huv; // by (source, target)
  RF::Flow_result flow;
  bool operator==(const Keyed_results& o) const { return u == o.u && lengths == o.lengths && vuv == o.vuv && huv == o.huv; }
};

template <class Mesh>
static Keyed_results keyed_run(const RF::Polygon_soup& soup)
{
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  Mesh_maps<Mesh> m(mesh);
  const RF::Parameterization_result p = RF::ricci_flow_parameterization(mesh,
      RF::parameters::vertex_uv_map(m.vuv).halfedge_uv_map(m.huv).edge_length_map(m.l).vertex_conformal_factor_map(m.u));
  Keyed_results k;
  k.flow = p.flow;
  k.flow.status = p.status;
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> idx;
  for(auto v : vertices(mesh)) { idx[v] = idx.size(); k.u.push_back(get(m.u, v)); k.vuv.push_back({{ get(m.vuv, v).x(), get(m.vuv, v).y() }}); }
  for(auto e : edges(mesh)) {
    std::size_t a = idx[source(halfedge(e, mesh), mesh)], b = idx[target(halfedge(e, mesh), mesh)];
    k.lengths[std::make_pair((std::min)(a, b), (std::max)(a, b))] = get(m.l, e);
  }
  for(auto h : halfedges(mesh))
    if(!is_border(h, mesh)) k.huv[std::make_pair(idx[source(h, mesh)], idx[target(h, mesh)])] = {{ get(m.huv, h).x(), get(m.huv, h).y() }};
  return k;
}

static void test_bit_identical()
{
  for(const char* file : { "nefertiti.off", "mushroom.off" }) {
    const RF::Polygon_soup soup = read_soup(bundled(file));
    const Keyed_results a = keyed_run<Surface_mesh>(soup);
    const Keyed_results b = keyed_run<Polyhedron>(soup);
    const Keyed_results c = keyed_run<Surface_mesh>(soup);
    const Keyed_results d = keyed_run<Polyhedron>(soup);
    const std::string f = file;
    RF_CHECK_MSG(a.flow.status == Status::OK && b.flow.status == Status::OK, f + ": both mesh types succeed");
    RF_CHECK_MSG(a.u.size() == soup.points.size() && a.huv.size() == 3 * soup.polygons.size(), f + ": complete outputs");
    RF_CHECK_MSG(a.u == b.u, f + ": Surface_mesh and Polyhedron_3 give bit-identical u");
    RF_CHECK_MSG(a.lengths == b.lengths, f + ": bit-identical lengths");
    RF_CHECK_MSG(a.vuv == b.vuv && a.huv == b.huv, f + ": bit-identical uv");
    RF_CHECK_MSG(a.flow.iterations == b.flow.iterations, f + ": same iteration count");
    RF_CHECK_MSG(a == c && b == d, f + ": two runs give bit-identical results");
  }
  // the mesh-independent function, twice
  const Itr itr = soup_to_itr(read_soup(bundled("nefertiti.off")));
  const Flow_run x = run_free_boundary(itr), y = run_free_boundary(itr);
  RF_CHECK_MSG(x.u == y.u && x.lengths == y.lengths && x.result.iterations == y.result.iterations, "mesh-independent flow is deterministic");
}

template <class Mesh>
static void test_failure_leaves_outputs(const std::string& mesh_name)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const std::string tag = mesh_name + " failure: ";
  const RF::Polygon_soup soup = read_soup(bundled("nefertiti.off"));
  Mesh mesh;
  soup_to_mesh(soup, mesh);
  const std::vector<std::array<double, 3> > before = mesh_points(mesh);
  const Itr itr = soup_to_itr(soup);
  auto all_outputs = [](Mesh_maps<Mesh>& m) {
    return RF::parameters::vertex_conformal_factor_map(m.u).edge_length_map(m.l).vertex_uv_map(m.vuv).halfedge_uv_map(m.huv);
  };
  { // iteration cap
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result a = RF::compute_ricci_flow(mesh, all_outputs(m).number_of_iterations(1));
    const RF::Parameterization_result b = RF::ricci_flow_parameterization(mesh, all_outputs(m).number_of_iterations(1));
    RF_CHECK_MSG(a.status == Status::NOT_CONVERGED && b.status == Status::NOT_CONVERGED && m.all_untouched(), tag + "cap 1");
  }
  { // Gauss-Bonnet violated: all targets 0 on a disk (chi = 1)
    Mesh_maps<Mesh> m(mesh);
    const RF::Flow_result a = RF::compute_ricci_flow(mesh, all_outputs(m).target_curvature_map(m.k)
        .boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE));
    const RF::Parameterization_result b = RF::ricci_flow_parameterization(mesh, all_outputs(m).target_curvature_map(m.k)
        .boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE));
    RF_CHECK_MSG(a.status == Status::GAUSS_BONNET_VIOLATED && b.status == Status::GAUSS_BONNET_VIOLATED && m.all_untouched(), tag + "Gauss-Bonnet");
  }
  { // out of bounds: an interior target of 7 > 2 pi
    Mesh_maps<Mesh> m(mesh);
    std::vector<vertex_descriptor> vs(vertices(mesh).begin(), vertices(mesh).end());
    put(m.k, vs[itr.input_vertex(spread_interior_vertices(itr, 1)[0])], 7.0);
    const RF::Flow_result a = RF::compute_ricci_flow(mesh, all_outputs(m).target_curvature_map(m.k));
    const RF::Parameterization_result b = RF::ricci_flow_parameterization(mesh, all_outputs(m).target_curvature_map(m.k));
    RF_CHECK_MSG(a.status == Status::TARGET_CURVATURE_OUT_OF_BOUNDS && b.status == Status::TARGET_CURVATURE_OUT_OF_BOUNDS &&
                 m.all_untouched(), tag + "target out of bounds");
  }
  { // an extreme cone (1.9 pi, angle sum 0.1 pi) at the interior vertex farthest from the
    // boundary, without flips. Expected: OK. The target is admissible (below 2 pi) and the free
    // boundary takes up the rest of Gauss-Bonnet; the faces around the cone become needles but
    // nefertiti's star there stays a set of valid triangles all the way (a change to a failure, or
    // to a wrong result, is noticed here; the failure paths that write nothing are the cases above)
    Mesh_maps<Mesh> m(mesh);
    std::vector<vertex_descriptor> vs(vertices(mesh).begin(), vertices(mesh).end());
    const vertex_descriptor cone = vs[itr.input_vertex(spread_interior_vertices(itr, 1)[0])];
    put(m.k, cone, 1.9 * PI);
    const RF::Flow_result a = RF::compute_ricci_flow(mesh, all_outputs(m).target_curvature_map(m.k));
    std::printf("  %s cone 1.9 pi: %s, %zu iterations\n", mesh_name.c_str(), RF::status_name(a.status), a.iterations);
    RF_CHECK_MSG(a.status == Status::OK, tag + "the 1.9 pi cone: " + RF::status_name(a.status) + " " + a.message);
    bool valid = false;
    const auto k = mesh_curvature(mesh, m.l, valid);
    double err = 0;
    for(vertex_descriptor v : vs)
      if(!CGAL::is_border(v, mesh)) err = (std::max)(err, std::abs(k.at(v) - (v == cone ? 1.9 * PI : 0.0)));
    RF_CHECK_MSG(valid && err <= 1e-10, tag + "the 1.9 pi cone and the flat interior are reached (recomputed), " + str(err));
    RF_CHECK(m.uv_untouched()); // compute_ricci_flow does not write uv maps
  }
  { // time limit, interruption, parameterization of a closed mesh
    Mesh_maps<Mesh> m(mesh);
    Counting_visitor stop;
    stop.stop_at = 1;
    RF_CHECK(RF::ricci_flow_parameterization(mesh, all_outputs(m).maximum_running_time(1e-9)).status == Status::TIME_LIMIT_REACHED);
    RF_CHECK(RF::ricci_flow_parameterization(mesh, all_outputs(m).visitor(std::ref(stop))).status == Status::INTERRUPTED);
    RF_CHECK_MSG(m.all_untouched(), tag + "time limit / interruption");
  }
  RF_CHECK_MSG(mesh_points(mesh) == before && num_faces(mesh) == soup.polygons.size() && num_vertices(mesh) == soup.points.size(),
               tag + "the mesh is unchanged");
}

// =============================================================================================
// 2, 3, 10. the corpus

/// reads a corpus mesh; a file that cannot be read is a failure (inside a present corpus), except a
/// .gz file in a build without zlib (an optional library absent from this machine: a skip)
static bool read_corpus_soup(const std::string& relative, RF::Polygon_soup& soup)
{
  const std::string path = ricci_flow_test::corpus_path(relative);
  std::string detail;
  const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
#ifdef CGAL_RICCI_FLOW_NO_ZLIB
  if(rs == Status::UNSUPPORTED_FILE_FORMAT && relative.size() > 3 && relative.compare(relative.size() - 3, 3, ".gz") == 0) {
    ricci_flow_test::skip(relative + " (built without zlib)");
    return false;
  }
#endif
  RF_CHECK_MSG(rs == Status::OK, path + ": " + RF::status_name(rs) + " " + detail);
  return rs == Status::OK;
}

static void test_corpus_disks()
{
  // the six disks that need no flips converge; the manual (RFMathNewton) states 2 to 5 Newton
  // steps for them. mannequin-devil (needles of 0.03 degrees) and camelhead reach the boundary of
  // the valid metrics of their fixed triangulation: an expected limitation without flips, and OK
  // with edge flips (the flow's intrinsic Delaunay flips; test_flips has their figures)
  struct Entry { const char* file; bool needs_flips; };
  const Entry disks[] = {
    { "bff_face.obj", false }, { "bff_hemisphere.obj", false }, { "cgal_lion-head.off", false },
    { "cgal_mushroom.off", false }, { "cgal_nefertiti.off", false }, { "bff_face_loop1.off.gz", false },
    { "cgal_mannequin-devil.off", true }, { "igl_camelhead.off", true } };
  std::printf("  mesh faces status iterations error seconds\n");
  for(const Entry& d : disks) {
    RF::Polygon_soup soup;
    if(!read_corpus_soup(std::string("disk/") + d.file, soup)) continue;
    const Itr itr = soup_to_itr(soup);
    const std::string name = std::string("disk/") + d.file;
    check_gauss_bonnet_at_zero(name, itr);
    const auto t0 = std::chrono::steady_clock::now();
    const Flow_run run = run_free_boundary(itr);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("  %s %zu %s %zu %.3e %.3f\n", d.file, itr.number_of_faces(), RF::status_name(run.result.status),
                run.result.iterations, run.result.max_curvature_error, secs);
    RF_CHECK_MSG(run.result.iterations <= 100 && secs < 30, name + ": within the iteration cap, no hang");
    if(!d.needs_flips) {
      RF_CHECK_MSG(run.result.status == Status::OK, name + ": " + run.result.message);
      RF_CHECK_MSG(run.result.iterations >= 2 && run.result.iterations <= 5,
                   name + ": 2 to 5 Newton steps (the manual's figure), got " + std::to_string(run.result.iterations));
      if(run.result.status == Status::OK) check_free_boundary_result(name, itr, run, 1e-10);
      continue;
    }
    RF_EXPECT_LIMITATION(name + " without flips",
                         "needle faces: Newton's steps on the fixed triangulation are cut by faces about to degenerate; the disk needs intrinsic flips",
                         "TRIANGLE_INEQUALITY_VIOLATED", RF::status_name(run.result.status));
    RF_CHECK_MSG(run.result.max_curvature_error > 1e-10, name + ": a failure has an error above the accuracy");
    // the last accepted iterate is a valid metric, satisfying Gauss-Bonnet
    std::vector<double> k;
    const bool valid = curvature_from_lengths(itr, lengths_from_u(itr, run.u), k);
    RF_CHECK_MSG(valid, name + ": the last accepted iterate is a valid metric");
    if(valid) RF_CHECK_MSG(gauss_bonnet_defect(itr, k) <= gauss_bonnet_tolerance(itr), name + ": Gauss-Bonnet at the last iterate");
    // with flips it converges, on the Delaunay triangulation of the final metric
    RF::Flow_settings flips;
    flips.edge_flips = true;
    const auto t1 = std::chrono::steady_clock::now();
    const Flow_run with = run_free_boundary(itr, flips);
    std::printf("  %s with flips: %s, %zu iterations, %zu flips, error %.3e, %.3f s\n", d.file, RF::status_name(with.result.status),
                with.result.iterations, with.result.flips, with.result.max_curvature_error,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    RF_CHECK_MSG(with.result.status == Status::OK, name + " with flips: " + with.result.message);
    RF_CHECK_MSG(with.result.flips > 0 && with.geometry.triangulation.has_flips(), name + " with flips: the triangulation changed");
    if(with.result.status == Status::OK) check_free_boundary_result(name + " with flips", itr, with, 1e-10);
  }
}

static void test_corpus_closed()
{
  // uniform curvature 2 pi chi / n on closed meshes of genus 0, 1 and 2 or more. Expected OK for
  // every one without flips: uniform curvature is close to each mesh's own (near-uniform sampling),
  // so the flow stays far from degenerate faces (min angles 1.5 to 24.6 degrees, INDEX.md)
  const char* closed[] = { "genus0/cgal_ellipsoid.off", "genus0/cgal_sphere966.off", "genus1/cgal_knot1.off",
                           "genus1/cgal_pipe.off", "genus2plus/cgal_eight.off", "genus2plus/igl_3holes.off" };
  for(const char* file : closed) {
    RF::Polygon_soup soup;
    if(!read_corpus_soup(file, soup)) continue;
    const Itr itr = soup_to_itr(soup);
    RF_CHECK_MSG(itr.number_of_faces() > 0 && itr.number_of_boundary_loops() == 0, std::string(file) + ": closed");
    if(itr.number_of_faces() == 0) continue;
    check_gauss_bonnet_at_zero(file, itr);
    const double kbar = 2 * PI * double(itr.euler_characteristic()) / double(itr.number_of_vertices());
    const RF::Flow_target t = RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), kbar));
    std::vector<double> u, lengths;
    RF::Flow_geometry g;
    const auto t0 = std::chrono::steady_clock::now();
    const RF::Flow_result r = RF::compute_ricci_flow(itr, t, u, RF::Flow_settings(), RF::Flow_callbacks(), &lengths, &g);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("  %s %zu %s %zu it, %zu flips, %.3e %.3f s\n", file, itr.number_of_faces(), RF::status_name(r.status), r.iterations,
                r.flips, r.max_curvature_error, secs);
    RF_CHECK_MSG(r.status == Status::OK, std::string(file) + ": " + RF::status_name(r.status) + " " + r.message);
    std::vector<double> k;
    // on the final triangulation (the input's: no flips), whose base lengths scale by u
    const bool valid = curvature_from_lengths(g.triangulation, lengths_from_u(g.triangulation, u), k);
    RF_CHECK_MSG(valid, std::string(file) + ": the result is a valid metric");
    if(!valid) continue;
    RF_CHECK_MSG(gauss_bonnet_defect(itr, k) <= gauss_bonnet_tolerance(itr), std::string(file) + ": Gauss-Bonnet at the flow's result");
    RF_CHECK_MSG(max_target_error(t, k) <= 1e-10, std::string(file) + ": uniform curvature reached (recomputed), " + str(max_target_error(t, k)));
  }
}

// =============================================================================================

// =============================================================================================
// a user's sparse solver (Sparse_symmetric_solver) through Flow_settings and the named parameter

struct Counting_llt_solver : RF::Sparse_symmetric_solver
{
  Eigen::SimplicialLLT<Matrix, Eigen::Lower> llt;
  int analyses = 0, factorizations = 0, solves = 0, pattern_changes = 0;
  bool analyze(const Matrix& A, bool) override { ++analyses; llt.analyzePattern(A); return llt.info() == Eigen::Success; }
  bool factorize(const Matrix& A) override { ++factorizations; llt.factorize(A); return llt.info() == Eigen::Success; }
  bool solve(const Vector& b, Vector& x) override { ++solves; x = llt.solve(b); return llt.info() == Eigen::Success && x.allFinite(); }
  void pattern_changed() override { ++pattern_changes; }
  const char* name() const override { return "counting SimplicialLLT"; }
};

static void test_user_sparse_solver()
{
  const RF::Polygon_soup soup = read_soup(bundled("mushroom.off"));
  const Itr itr = soup_to_itr(soup);
  const RF::Flow_target target = RF::make_free_boundary_target(itr);
  std::vector<double> u_default, u_user;
  const RF::Flow_result rd = RF::compute_ricci_flow(itr, target, u_default);
  Counting_llt_solver solver;
  RF::Flow_settings settings;
  settings.sparse_solver = &solver;
  const RF::Flow_result ru = RF::compute_ricci_flow(itr, target, u_user, settings);
  RF_CHECK(rd.status == Status::OK && ru.status == Status::OK);
  RF_CHECK_MSG(ru.max_curvature_error <= 1e-10, "user solver: accuracy reached " + str(ru.max_curvature_error));
  // the flow calls the user's solver, and only it: one analysis, its factorizations and solves
  RF_CHECK(solver.analyses == 1);
  RF_CHECK(solver.factorizations == int(ru.factorizations) && ru.factorizations >= 1);
  RF_CHECK(solver.solves == int(ru.linear_solves));
  double du = 0;
  for(std::size_t v = 0; v < u_user.size(); ++v) du = (std::max)(du, std::abs(u_user[v] - u_default[v]));
  RF_CHECK_MSG(du <= 1e-9, "user solver: same u as the default solver, max diff " + str(du));
  // mesh level, through the named parameter
  Surface_mesh mesh;
  soup_to_mesh(soup, mesh);
  Counting_llt_solver solver2;
  const RF::Flow_result rm = RF::compute_ricci_flow(mesh, RF::parameters::sparse_solver(&solver2));
  RF_CHECK(rm.status == Status::OK);
  RF_CHECK(solver2.analyses == 1 && solver2.factorizations == int(rm.factorizations) && solver2.solves == int(rm.linear_solves));
  // the default model re-analyses after pattern_changed()
  RF::Sparse_cholesky_solver dflt;
  RF::Sparse_symmetric_solver::Matrix A(2, 2);
  A.insert(0, 0) = 2; A.insert(1, 0) = -1; A.insert(1, 1) = 2;
  A.makeCompressed();
  RF::Sparse_symmetric_solver::Vector b(2), x;
  b << 1, 0;
  RF_CHECK(dflt.analyze(A, false) && dflt.factorize(A) && dflt.solve(b, x));
  RF_CHECK_NEAR(x[0], 2.0 / 3.0, 1e-15);
  RF_CHECK_NEAR(x[1], 1.0 / 3.0, 1e-15);
  RF::Sparse_symmetric_solver::Matrix B(3, 3);
  B.insert(0, 0) = 4; B.insert(1, 1) = 4; B.insert(2, 1) = 1; B.insert(2, 2) = 4;
  B.makeCompressed();
  dflt.pattern_changed();
  RF::Sparse_symmetric_solver::Vector c(3);
  c << 4, 5, 5;
  RF_CHECK(dflt.factorize(B) && dflt.solve(c, x));
  RF_CHECK(x.size() == 3);
  RF_CHECK_NEAR(x[0], 1.0, 1e-14);
  RF_CHECK_NEAR(x[1], 1.0, 1e-14);
  RF_CHECK_NEAR(x[2], 1.0, 1e-14);
  // an indefinite analysis factors an indefinite matrix; a definite one refuses it
  RF::Sparse_symmetric_solver::Matrix S(2, 2);
  S.insert(0, 0) = 1; S.insert(1, 0) = 2; S.insert(1, 1) = 1; // eigenvalues 3 and -1
  S.makeCompressed();
  RF::Sparse_cholesky_solver ind, def;
  RF_CHECK(ind.analyze(S, true) && ind.factorize(S));
  RF_CHECK(def.analyze(S, false) && !def.factorize(S));
}

// =============================================================================================
// 11. multithreading: with TBB, meshes above the parallel threshold compute the lengths, angles,
// curvature and Hessian in parallel; the results must not depend on the number of threads, must
// equal the serial loops (those of a build without TBB) bit for bit, and the first invalid face
// must be the smallest invalid face index

/// what the metric computes at u (the Hessian with a shift and a scale, every 7th vertex fixed)
struct Metric_values
{
  bool valid = false;
  Index first_invalid = Itr::null();
  std::vector<double> lengths, angles, half_cot, curvature, hessian;
  RF::internal::Vertex_scaling_metric::Matrix H;
  bool operator==(const Metric_values& o) const
  {
    return valid == o.valid && first_invalid == o.first_invalid && lengths == o.lengths && angles == o.angles &&
           half_cot == o.half_cot && curvature == o.curvature && hessian == o.hessian;
  }
};

static std::vector<int> every_seventh_fixed(const Itr& itr, int& n_free)
{
  std::vector<int> free_index(itr.number_of_vertices(), -1);
  n_free = 0;
  for(std::size_t v = 0; v < free_index.size(); ++v) if(v % 7 != 3) free_index[v] = n_free++;
  return free_index;
}

static const double HESSIAN_SHIFT = 0.25, HESSIAN_SCALE = 1.5;

static Metric_values metric_values(const Itr& itr, const std::vector<double>& u)
{
  RF::internal::Vertex_scaling_metric m(itr);
  Metric_values r;
  r.valid = m.evaluate(u);
  r.first_invalid = m.first_invalid_face();
  r.lengths = m.lengths();
  r.angles = m.angles();
  if(!r.valid) return r;
  r.curvature = m.curvature();
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) r.half_cot.push_back(m.half_cot(h));
  int n_free = 0;
  const std::vector<int> free_index = every_seventh_fixed(itr, n_free);
  m.build_pattern(free_index, n_free, r.H);
  m.assemble(r.H, HESSIAN_SHIFT, HESSIAN_SCALE);
  r.hessian.assign(r.H.valuePtr(), r.H.valuePtr() + r.H.nonZeros());
  // once more: assemble() overwrites the values, it does not accumulate
  m.assemble(r.H, HESSIAN_SHIFT, HESSIAN_SCALE);
  if(!std::equal(r.hessian.begin(), r.hessian.end(), r.H.valuePtr())) r.hessian.clear();
  return r;
}

/// the values against the serial loops of a build without TBB, written out here: curvature =
/// 2 pi (pi on the boundary) minus the corner angles in increasing corner order; Hessian = shift
/// on the diagonal plus scale * half cotangent weights scattered halfedge by halfedge in
/// increasing order; lengths = exp((u_a + u_b)/2) l0
static void check_against_serial_loops(const std::string& name, const Itr& itr, const std::vector<double>& u,
                                       const Metric_values& x)
{
  RF_CHECK_MSG(x.lengths == lengths_from_u(itr, u), name + ": lengths bit-identical to exp((u_a + u_b)/2) l0");
  if(!x.valid) return;
  const std::size_t nv = itr.number_of_vertices(), nh = itr.number_of_halfedges();
  std::vector<double> k(nv);
  for(Index v = 0; v < Index(nv); ++v) k[v] = itr.is_boundary_vertex(v) ? PI : 2 * PI;
  for(Index c = 0; c < Index(nh); ++c) k[itr.origin(c)] -= x.angles[c];
  RF_CHECK_MSG(k == x.curvature, name + ": curvature bit-identical to the serial sum in corner order");
  RF_CHECK_MSG(gauss_bonnet_defect(itr, x.curvature) <= gauss_bonnet_tolerance(itr), name + ": Gauss-Bonnet");

  int n_free = 0;
  const std::vector<int> fi = every_seventh_fixed(itr, n_free);
  const RF::internal::Vertex_scaling_metric::Matrix& H = x.H;
  auto slot = [&H](int row, int col) -> int {
    const int* inner = H.innerIndexPtr();
    const int* end = inner + H.outerIndexPtr()[col + 1];
    const int* p = std::lower_bound(inner + H.outerIndexPtr()[col], end, row);
    return (p != end && *p == row) ? int(p - inner) : -1;
  };
  bool slots_ok = H.rows() == n_free && H.cols() == n_free && !x.hessian.empty();
  std::vector<double> val(std::size_t(H.nonZeros()), 0.0);
  for(int i = 0; i < n_free && slots_ok; ++i) {
    const int s = slot(i, i);
    if(s < 0) slots_ok = false; else val[std::size_t(s)] = HESSIAN_SHIFT;
  }
  for(Index h = 0; h < Index(nh) && slots_ok; ++h) {
    const double w = HESSIAN_SCALE * x.half_cot[h];
    const int i = fi[itr.origin(h)], j = fi[itr.target(h)];
    if(i >= 0) val[std::size_t(slot(i, i))] += w;
    if(j >= 0) val[std::size_t(slot(j, j))] += w;
    if(i >= 0 && j >= 0 && i != j) {
      const int s = slot((std::max)(i, j), (std::min)(i, j));
      if(s < 0) slots_ok = false; else val[std::size_t(s)] -= w;
    } else if(i >= 0 && i == j) val[std::size_t(slot(i, i))] -= 2 * w;
  }
  RF_CHECK_MSG(slots_ok, name + ": the pattern holds every diagonal and edge slot");
  RF_CHECK_MSG(slots_ok && val == x.hessian, name + ": Hessian bit-identical to the serial scatter in halfedge order");
  // and it is the cotangent Laplacian: rows sum to the shift, minus what goes to fixed vertices
  double worst = 0;
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(n_free), y = H.selfadjointView<Eigen::Lower>() * ones;
  std::vector<double> to_fixed(std::size_t(n_free), 0.0);
  for(Index h = 0; h < Index(nh); ++h) {
    const int i = fi[itr.origin(h)], j = fi[itr.target(h)];
    if(i >= 0 && j < 0) to_fixed[std::size_t(i)] += HESSIAN_SCALE * x.half_cot[h];
    if(j >= 0 && i < 0) to_fixed[std::size_t(j)] += HESSIAN_SCALE * x.half_cot[h];
  }
  for(int i = 0; i < n_free; ++i) worst = (std::max)(worst, std::abs(y[i] - HESSIAN_SHIFT - to_fixed[std::size_t(i)]));
  RF_CHECK_MSG(worst <= 1e-9, name + ": Hessian rows sum to the shift plus the weights to fixed vertices, off by " + str(worst));
}

#ifdef CGAL_LINKED_WITH_TBB
/// f() with at most one thread, with the default parallelism, and in an arena of 4 threads
/// (more than this machine may have: the blocks are then interleaved differently)
template <class F>
static auto with_thread_counts(const F& f) -> std::array<decltype(f()), 3>
{
  std::array<decltype(f()), 3> r;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    r[0] = f();
  }
  r[1] = f();
  tbb::task_arena four(4);
  four.execute([&] { r[2] = f(); });
  return r;
}
#endif

/// the smallest face index whose lengths at u are not those of a triangle (checked here)
static Index smallest_invalid_face(const Itr& itr, const std::vector<double>& u)
{
  const std::vector<double> l = lengths_from_u(itr, u);
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double a[3], ang[3];
    for(int c = 0; c < 3; ++c) a[c] = l[itr.edge(Itr::next(3 * f + Index(c)))];
    if(!triangle_angles(a[0], a[1], a[2], ang)) return f;
  }
  return Itr::null();
}

/// what a whole free-boundary flow returns, compared bit for bit across thread counts
struct Flow_outcome
{
  Status status = Status::OK;
  std::string message;
  std::size_t iterations = 0;
  std::vector<double> u, lengths;
  bool operator==(const Flow_outcome& o) const
  { return status == o.status && message == o.message && iterations == o.iterations && u == o.u && lengths == o.lengths; }
};

static Flow_outcome flow_outcome(const Itr& m)
{
  const Flow_run r = run_free_boundary(m);
  Flow_outcome o;
  o.status = r.result.status; o.message = r.result.message; o.iterations = r.result.iterations;
  o.u = r.u; o.lengths = r.lengths;
  return o;
}

static void test_multithreading()
{
  // a bumpy disk above the parallel threshold
  const RF::Polygon_soup soup = make_bumpy_disk(121, 29);
  const Itr itr = soup_to_itr(soup);
  const std::size_t nf = itr.number_of_faces(), nv = itr.number_of_vertices();
  RF_CHECK(nf >= RF::internal::parallel_face_threshold);
#ifdef CGAL_LINKED_WITH_TBB
  RF_CHECK_MSG(RF::internal::runs_in_parallel(nf), "the test mesh takes the parallel path");
  RF_CHECK(!RF::internal::runs_in_parallel(RF::internal::parallel_face_threshold - 1));
#else
  RF_CHECK(!RF::internal::runs_in_parallel(nf));
#endif

  // a metric far from u = 0 (smooth, of both signs), and the flow's solution
  std::vector<double> u0(nv);
  for(Index v = 0; v < Index(nv); ++v) {
    const std::array<double, 3>& p = soup.points[itr.input_vertex(v)];
    u0[v] = 0.4 * std::sin(3 * p[0] + 1) * std::cos(2 * p[1]) + 0.2 * p[0];
  }
  const Flow_run run = run_free_boundary(itr);
  RF_CHECK(run.result.status == Status::OK);
  for(const std::vector<double>* u : { static_cast<const std::vector<double>*>(&u0), &run.u }) {
    const std::string name = u == &u0 ? "bumpy disk, smooth u" : "bumpy disk, flow solution";
    const Metric_values x = metric_values(itr, *u);
    RF_CHECK_MSG(x.valid && x.first_invalid == Itr::null(), name + ": valid metric");
    check_against_serial_loops(name, itr, *u, x);
#ifdef CGAL_LINKED_WITH_TBB
    const std::array<Metric_values, 3> t = with_thread_counts([&] { return metric_values(itr, *u); });
    RF_CHECK_MSG(t[0] == x && t[1] == x && t[2] == x, name + ": lengths, angles, curvature, Hessian bit-identical for 1, default and 4 threads");
#endif
  }

  // invalid metrics: u = -10 on an independent set of vertices breaks the triangle inequality
  // in every face around them (the two sides at the vertex shrink by e^-5) and nowhere else
  std::mt19937 rng(5);
  for(int trial = 0; trial < 4; ++trial) {
    std::vector<double> u(nv, 0.0);
    std::vector<char> blocked(nv, 0);
    const std::size_t lo = trial == 3 ? nv - nv / 50 : nv / 4 + std::size_t(trial) * nv / 8;
    std::uniform_int_distribution<std::size_t> pick(lo, nv - 1);
    for(int n = 0; n < 40; ++n) {
      const Index v = Index(pick(rng));
      if(blocked[v] || itr.is_boundary_vertex(v)) continue;
      u[v] = -10;
      blocked[v] = 1;
      itr.for_each_outgoing(v, [&](Index h) { blocked[itr.target(h)] = 1; blocked[itr.apex(h)] = 1; });
    }
    Index expected = Itr::null();
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
      if(u[itr.origin(c)] < 0) expected = (std::min)(expected, Itr::face(c));
    const std::string name = "invalid metric " + std::to_string(trial);
    RF_CHECK_MSG(expected != Itr::null() && smallest_invalid_face(itr, u) == expected,
                 name + ": the faces at the shrunk vertices are the invalid ones");
    const Metric_values x = metric_values(itr, u);
    RF_CHECK_MSG(!x.valid && x.first_invalid == expected,
                 name + ": first invalid face " + std::to_string(x.first_invalid) + ", the smallest is " + std::to_string(expected));
    check_against_serial_loops(name, itr, u, x);
#ifdef CGAL_LINKED_WITH_TBB
    const std::array<Index, 3> t = with_thread_counts([&] { return metric_values(itr, u).first_invalid; });
    RF_CHECK_MSG(t[0] == expected && t[1] == expected && t[2] == expected, name + ": same first invalid face for 1, default and 4 threads");
#endif
  }

#ifdef CGAL_LINKED_WITH_TBB
  // the whole flow on the test mesh
  {
    const std::array<Flow_outcome, 3> t = with_thread_counts([&] { return flow_outcome(itr); });
    RF_CHECK_MSG(t[0].status == Status::OK && t[0].u == run.u, "bumpy disk flow: 1 thread gives the default run's result");
    RF_CHECK_MSG(t[0] == t[1] && t[0] == t[2], "bumpy disk flow: u, lengths, iterations bit-identical for 1, default and 4 threads");
  }
#else
  ricci_flow_test::skip("thread-count comparisons (built without TBB)");
#endif
}

/// the whole flow on corpus meshes above the parallel threshold: bff_face converges, and
/// mannequin-devil fails on an invalid face without flips (test_corpus_disks): the same outcome,
/// message and iterate whatever the thread count
static void test_multithreading_corpus()
{
#ifdef CGAL_LINKED_WITH_TBB
  struct Case { const char* file; Status expected; };
  for(const Case& c : { Case{ "disk/bff_face.obj", Status::OK }, Case{ "disk/cgal_mannequin-devil.off", Status::TRIANGLE_INEQUALITY_VIOLATED } }) {
    RF::Polygon_soup soup;
    if(!read_corpus_soup(c.file, soup)) continue;
    const Itr m = soup_to_itr(soup);
    RF_CHECK(RF::internal::runs_in_parallel(m.number_of_faces()));
    const std::array<Flow_outcome, 3> t = with_thread_counts([&] { return flow_outcome(m); });
    RF_CHECK_MSG(t[0].status == c.expected, std::string(c.file) + ": " + RF::status_name(t[0].status) + ", expected " + RF::status_name(c.expected));
    RF_CHECK_MSG(t[0] == t[1] && t[0] == t[2], std::string(c.file) + ": status, message, u, lengths bit-identical for 1, default and 4 threads");
    std::printf("  %s %zu faces: %s%s\n", c.file, m.number_of_faces(), RF::status_name(t[0].status),
                t[0].status == Status::OK ? "" : (" (" + t[0].message + ")").c_str());
  }
#else
  ricci_flow_test::skip("thread-count comparisons on corpus meshes (built without TBB)");
#endif
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "hessian", test_hessians, Needs::NOTHING },
    { "bundled free boundary", [] {
        test_bundled_free_boundary<Surface_mesh>("Surface_mesh", "nefertiti.off");
        test_bundled_free_boundary<Polyhedron>("Polyhedron_3", "nefertiti.off");
        test_bundled_free_boundary<Surface_mesh>("Surface_mesh", "mushroom.off");
        test_bundled_free_boundary<Polyhedron>("Polyhedron_3", "mushroom.off");
      }, Needs::NOTHING },
    { "cones", [] { test_cones<Surface_mesh>("Surface_mesh"); test_cones<Polyhedron>("Polyhedron_3"); }, Needs::NOTHING },
    { "prescribed boundary", [] {
        test_prescribed_boundary<Surface_mesh>("Surface_mesh");
        test_prescribed_boundary<Polyhedron>("Polyhedron_3");
      }, Needs::NOTHING },
    { "moebius oracle", test_moebius_oracle, Needs::NOTHING },
    { "accuracy", test_accuracy, Needs::NOTHING },
    { "planar", test_planar, Needs::NOTHING },
    { "gradient flow", test_gradient_flow, Needs::NOTHING },
    { "visitor", test_visitor, Needs::NOTHING },
    { "named parameters", [] {
        test_named_parameters<Surface_mesh>("Surface_mesh", Call_flow());
        test_named_parameters<Polyhedron>("Polyhedron_3", Call_flow());
        test_named_parameters<Surface_mesh>("Surface_mesh", Call_parameterization());
        test_named_parameters<Polyhedron>("Polyhedron_3", Call_parameterization());
        test_uv_maps<Surface_mesh>("Surface_mesh");
        test_uv_maps<Polyhedron>("Polyhedron_3");
      }, Needs::NOTHING },
    { "record flips", [] { test_record_flips<Surface_mesh>("Surface_mesh"); test_record_flips<Polyhedron>("Polyhedron_3"); }, Needs::NOTHING },
    { "bit-identical", test_bit_identical, Needs::NOTHING },
    { "failures", [] {
        test_failure_leaves_outputs<Surface_mesh>("Surface_mesh");
        test_failure_leaves_outputs<Polyhedron>("Polyhedron_3");
      }, Needs::NOTHING },
    { "user sparse solver", test_user_sparse_solver, Needs::NOTHING },
    { "settings", test_settings, Needs::NOTHING },
    { "multithreading", test_multithreading, Needs::NOTHING },
    { "hessian corpus", test_hessian_corpus, Needs::CORPUS },
    { "corpus disks", test_corpus_disks, Needs::CORPUS },
    { "corpus closed", test_corpus_closed, Needs::CORPUS },
    { "multithreading corpus", test_multithreading_corpus, Needs::CORPUS },
  });
}
