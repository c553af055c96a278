// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the input checks: every input Status of check_polygon_soup() and
// make_intrinsic_triangulation() on small soups built here and (`--part corpus`) on the
// robustness meshes of the corpus, each with the one status INDEX.md and the documented order of
// the checks imply; the exactness of the degenerate-triangle test (checked against CGAL::Gmpq here); the
// topology fields of Input_report; the flow-level statuses reachable from input (WRONG_TOPOLOGY,
// GAUSS_BONNET_VIOLATED, TARGET_CURVATURE_OUT_OF_BOUNDS, INVALID_PARAMETER), on the
// mesh-independent and the mesh-level functions; and that a refused call leaves the user's
// Surface_mesh / Polyhedron_3 and its output maps untouched.

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;

static const double PI = 3.14159265358979323846;
static const double NaN = std::numeric_limits<double>::quiet_NaN();
static const double INF = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// small soups

static RF::Polygon_soup soup(const std::vector<std::array<double, 3> >& pts,
                             const std::vector<std::vector<std::size_t> >& faces)
{
  RF::Polygon_soup s;
  s.points = pts;
  s.polygons = faces;
  return s;
}

/// a single triangle
static RF::Polygon_soup triangle()
{ return soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, {{0, 1, 2}}); }

/// an n x n vertex grid on the paraboloid z = 0.2 (x^2 + y^2), a disk
static RF::Polygon_soup grid_disk(int n)
{
  RF::Polygon_soup s;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const double x = double(i) / (n - 1) - 0.5, y = double(j) / (n - 1) - 0.5;
      s.points.push_back({{x, y, 0.2 * (x * x + y * y)}});
    }
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const std::size_t a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      s.polygons.push_back({a, b, c});
      s.polygons.push_back({a, c, d});
    }
  return s;
}

/// the regular octahedron, outward oriented (closed, genus 0)
static RF::Polygon_soup octahedron()
{
  return soup({{{1, 0, 0}}, {{-1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -1}}},
              {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

/// a square torus grid (closed, genus 1)
static RF::Polygon_soup torus(int n, int m)
{
  RF::Polygon_soup s;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double a = 2 * PI * i / n, b = 2 * PI * j / m;
      s.points.push_back({{(3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b)}});
    }
  auto V = [&](int i, int j) { return std::size_t((i % n) * m + (j % m)); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      s.polygons.push_back({V(i, j), V(i + 1, j), V(i + 1, j + 1)});
      s.polygons.push_back({V(i, j), V(i + 1, j + 1), V(i, j + 1)});
    }
  return s;
}

/// an annulus (two boundary loops)
static RF::Polygon_soup annulus(int n)
{
  RF::Polygon_soup s;
  for(int i = 0; i < n; ++i) {
    const double a = 2 * PI * i / n;
    s.points.push_back({{std::cos(a), std::sin(a), 0}});
    s.points.push_back({{2 * std::cos(a), 2 * std::sin(a), 0}});
  }
  for(int i = 0; i < n; ++i) {
    const std::size_t in0 = 2 * i, out0 = 2 * i + 1, in1 = 2 * ((i + 1) % n), out1 = in1 + 1;
    s.polygons.push_back({in0, out0, out1});
    s.polygons.push_back({in0, out1, in1});
  }
  return s;
}

/// a Moebius strip of n quads (split into triangles), embedded with a half twist
static RF::Polygon_soup moebius(int n)
{
  RF::Polygon_soup s;
  for(int i = 0; i < n; ++i) {
    const double a = 2 * PI * i / n;
    for(int side = 0; side < 2; ++side) {
      const double w = side == 0 ? 0.4 : -0.4;
      const double r = 2 + w * std::cos(a / 2);
      s.points.push_back({{r * std::cos(a), r * std::sin(a), w * std::sin(a / 2)}});
    }
  }
  auto T = [&](int i) { return i < n ? std::size_t(2 * i) : std::size_t(1); };     // t_n = b_0
  auto B = [&](int i) { return i < n ? std::size_t(2 * i + 1) : std::size_t(0); }; // b_n = t_0
  for(int i = 0; i < n; ++i) {
    s.polygons.push_back({T(i), B(i), B(i + 1)});
    s.polygons.push_back({T(i), B(i + 1), T(i + 1)});
  }
  return s;
}

/// a Klein bottle (figure-8 immersion) on an n x m grid, glued with a reflection
static RF::Polygon_soup klein_bottle(int n, int m)
{
  RF::Polygon_soup s;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double t = 2 * PI * i / n, v = 2 * PI * j / m;
      const double r = 3 + std::cos(t / 2) * std::sin(v) - std::sin(t / 2) * std::sin(2 * v);
      s.points.push_back({{r * std::cos(t), r * std::sin(t), std::sin(t / 2) * std::sin(v) + std::cos(t / 2) * std::sin(2 * v)}});
    }
  auto V = [&](int i, int j) {
    if(i == n) { i = 0; j = (m - j % m) % m; }
    return std::size_t(i * m + j % m);
  };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      s.polygons.push_back({V(i, j), V(i + 1, j), V(i + 1, j + 1)});
      s.polygons.push_back({V(i, j), V(i + 1, j + 1), V(i, j + 1)});
    }
  return s;
}

// ---------------------------------------------------------------------------------------------
// checking one soup

static bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// checks the status of check_polygon_soup() and make_intrinsic_triangulation(); `element` is the
/// face/vertex the message must name ("" for none)
static RF::Input_report expect(const RF::Polygon_soup& s, Status expected, const std::string& name,
                               const std::string& element = std::string(),
                               const RF::Input_check_options& opt = RF::Input_check_options())
{
  const RF::Input_report r = RF::check_polygon_soup(s, opt);
  RF_CHECK_MSG(r.status == expected, name + ": got " + RF::status_name(r.status) + ", expected " + RF::status_name(expected));
  RF_CHECK_MSG(bool(r) == (expected == Status::OK), name);
  RF_CHECK_MSG(!r.message.empty(), name);
  RF_CHECK_MSG(contains(r.message, RF::status_message(expected)), name + ": message '" + r.message + "'");
  if(!element.empty())
    RF_CHECK_MSG(contains(r.message, element), name + ": message '" + r.message + "' does not name " + element);
  RF_CHECK_MSG(r.vertices == s.points.size() && r.faces == s.polygons.size(), name);
  // the intrinsic triangulation gets the same verdict and is empty on failure
  RF::Intrinsic_triangulation itr;
  const RF::Input_report r2 = RF::make_intrinsic_triangulation(s, itr, opt);
  RF_CHECK_MSG(r2.status == expected && r2.message == r.message, name + ": make_intrinsic_triangulation " + RF::status_name(r2.status));
  if(expected != Status::OK) RF_CHECK_MSG(itr.number_of_faces() == 0 && itr.number_of_vertices() == 0, name);
  else RF_CHECK_MSG(itr.number_of_faces() == s.polygons.size() && itr.number_of_vertices() == r.referenced_vertices, name);
  return r;
}

// ---------------------------------------------------------------------------------------------
// exact helpers for the degenerate-triangle tests

typedef CGAL::Gmpq Q;

static Q exact_sq_dist(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  Q s(0);
  for(int i = 0; i < 3; ++i) { const Q d = Q(p[i]) - Q(q[i]); s += d * d; }
  return s;
}

static Q exact_sixteen_area_squared(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r)
{
  const Q a = exact_sq_dist(q, r), b = exact_sq_dist(r, p), c = exact_sq_dist(p, q);
  return Q(2) * (a * b + b * c + c * a) - (a * a + b * b + c * c);
}

static bool exactly_collinear(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r)
{
  Q u[3], v[3];
  for(int i = 0; i < 3; ++i) { u[i] = Q(q[i]) - Q(p[i]); v[i] = Q(r[i]) - Q(p[i]); }
  return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 && u[0] * v[1] - u[1] * v[0] == 0;
}

static double naive_sixteen_area_squared(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r)
{
  auto d2 = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
    const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
    return dx * dx + dy * dy + dz * dz;
  };
  const double a = d2(q, r), b = d2(r, p), c = d2(p, q);
  return 2 * (a * b + b * c + c * a) - (a * a + b * b + c * c);
}

static void test_degenerate_exactness()
{
  // p, p + d, p + 3d with integer multiples of 2^-20 below 2^34 * 2^-20: every coordinate, every
  // difference is exact in double, so the three points are exactly collinear; the squared
  // differences need ~60 bits and are rounded, which spoils the naive formula (p + 2d would not
  // do: the rounded squares then scale by exactly 4 and the naive formula cancels to 0)
  const double s = std::ldexp(1.0, -20);
  const double P[3] = {1234567891.0, 2345678901.0, 3456789012.0}, D[3] = {987654321.0, 123456789.0, 555555555.0};
  std::array<double, 3> p, q, r;
  for(int i = 0; i < 3; ++i) { p[i] = P[i] * s; q[i] = (P[i] + D[i]) * s; r[i] = (P[i] + 3 * D[i]) * s; }
  RF_CHECK(exactly_collinear(p, q, r));
  RF_CHECK(exact_sixteen_area_squared(p, q, r) == 0);
  RF_CHECK_MSG(naive_sixteen_area_squared(p, q, r) != 0, "the construction must defeat the naive double formula");
  RF_CHECK(RF::internal::sign_of_sixteen_area_squared(p, q, r) == CGAL::ZERO);
  expect(soup({p, q, r}, {{0, 1, 2}}), Status::DEGENERATE_TRIANGLE, "collinear (dyadic, large)", "face 0");
  // the same triangle inside a two-face disk, as the second face
  {
    std::array<double, 3> t = {{p[0] + 1.0, p[1] - 3.0, p[2] + 2.0}};
    RF_CHECK(exact_sixteen_area_squared(r, t, p) > 0);
    expect(soup({p, q, r, t}, {{2, 3, 0}, {0, 1, 2}}), Status::DEGENERATE_TRIANGLE, "collinear second face", "face 1");
  }
  // the point order must not matter
  expect(soup({q, r, p}, {{0, 2, 1}}), Status::DEGENERATE_TRIANGLE, "collinear permuted", "face 0");

  // nearly degenerate but valid: height 1e-30 over a base of 1; in double the squared lengths
  // round to 1, 1/4, 1/4 and the naive formula gives exactly 0, but 16A^2 = 4e-60 > 0
  const std::array<double, 3> a = {{0, 0, 0}}, b = {{1, 0, 0}}, c = {{0.5, 1e-30, 0}};
  RF_CHECK(exact_sixteen_area_squared(a, b, c) > 0);
  RF_CHECK(!exactly_collinear(a, b, c));
  RF_CHECK(naive_sixteen_area_squared(a, b, c) <= 0);
  RF_CHECK(RF::internal::sign_of_sixteen_area_squared(a, b, c) == CGAL::POSITIVE);
  expect(soup({a, b, c}, {{0, 1, 2}}), Status::OK, "nearly degenerate valid");
  // nearly degenerate in 3D, with large offsets: c' = midpoint + (tiny) normal offset
  {
    const double off = 1024.0;
    const std::array<double, 3> a3 = {{off, off, off}}, b3 = {{off + 2, off, off}}, c3 = {{off + 1, off, off + std::ldexp(1.0, -40)}};
    RF_CHECK(exact_sixteen_area_squared(a3, b3, c3) > 0);
    expect(soup({a3, b3, c3}, {{0, 1, 2}}), Status::OK, "nearly degenerate with offset");
    const std::array<double, 3> c4 = {{off + 1, off, off}};
    RF_CHECK(exactly_collinear(a3, b3, c4));
    expect(soup({a3, b3, c4}, {{0, 1, 2}}), Status::DEGENERATE_TRIANGLE, "collinear with offset", "face 0");
  }
}

// ---------------------------------------------------------------------------------------------
// every input status on synthetic soups

static void test_synthetic_soups()
{
  // EMPTY_MESH
  expect(RF::Polygon_soup(), Status::EMPTY_MESH, "empty");
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}}, {}), Status::EMPTY_MESH, "points, no faces");
  // INVALID_FACE_INDEX
  {
    RF::Polygon_soup s = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 0}}}, {{0, 1, 2}, {1, 3, 4}});
    const RF::Input_report r = expect(s, Status::INVALID_FACE_INDEX, "index out of range", "face 1");
    RF_CHECK(r.offending_element == 1);
    s.polygons[1] = {1, std::size_t(-1), 2};
    expect(s, Status::INVALID_FACE_INDEX, "index size_t(-1)", "face 1");
  }
  // NOT_TRIANGLE_MESH
  {
    RF::Polygon_soup s = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{2, 0, 0}}}, {{0, 1, 2}, {1, 4, 2, 3}});
    expect(s, Status::NOT_TRIANGLE_MESH, "quad", "face 1");
    s.polygons[1] = {1, 4};
    expect(s, Status::NOT_TRIANGLE_MESH, "2-gon", "face 1");
    s.polygons[1] = {};
    expect(s, Status::NOT_TRIANGLE_MESH, "empty polygon", "face 1");
  }
  // REPEATED_FACE_VERTEX
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, {{0, 1, 2}, {2, 1, 2}}), Status::REPEATED_FACE_VERTEX, "repeated", "face 1");
  // NON_FINITE_COORDINATES (referenced or not)
  for(double bad : {NaN, INF, -INF}) {
    RF::Polygon_soup s = triangle();
    s.points[2][1] = bad;
    const RF::Input_report r = expect(s, Status::NON_FINITE_COORDINATES, "non-finite", "vertex 2");
    RF_CHECK(r.offending_element == 2);
    RF::Polygon_soup t = triangle();
    t.points.push_back({{0, 0, bad}});
    expect(t, Status::NON_FINITE_COORDINATES, "non-finite unreferenced", "vertex 3");
  }
  // NOT_MANIFOLD_EDGE: a fin (three faces on edge 0-1), a duplicate face
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0.5, 1, 0}}, {{0.5, -1, 0}}, {{0.5, 0, 1}}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}),
         Status::NOT_MANIFOLD_EDGE, "fin", "face");
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, {{0, 1, 2}, {0, 1, 2}, {1, 0, 2}}), Status::NOT_MANIFOLD_EDGE, "duplicate faces");
  // NOT_MANIFOLD_VERTEX: a bowtie; two tetrahedra glued at a vertex
  {
    const RF::Input_report r = expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{-1, 0, 0}}, {{-1, -1, 0}}}, {{0, 1, 2}, {0, 3, 4}}),
                                      Status::NOT_MANIFOLD_VERTEX, "bowtie", "vertex 0");
    RF_CHECK(r.offending_element == 0);
    RF::Polygon_soup s = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{-1, 0, 0}}, {{0, -1, 0}}, {{0, 0, -1}}},
                              {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}});
    expect(s, Status::NOT_MANIFOLD_VERTEX, "two tetrahedra at a vertex", "vertex 0");
  }
  // INCONSISTENT_ORIENTATION: two triangles on the same edge direction; a tetrahedron with one
  // face flipped
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}}, {{0, 1, 2}, {0, 1, 3}}), Status::INCONSISTENT_ORIENTATION, "two faces");
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}}),
         Status::INCONSISTENT_ORIENTATION, "tetrahedron flipped face");
  {
    RF::Polygon_soup s = octahedron();
    std::swap(s.polygons[5][0], s.polygons[5][1]);
    expect(s, Status::INCONSISTENT_ORIENTATION, "octahedron flipped face", "face");
  }
  // NOT_ORIENTABLE
  {
    const RF::Polygon_soup m = moebius(12);
    expect(m, Status::NOT_ORIENTABLE, "moebius", "face");
    // with every face re-oriented the strip is still not orientable
    RF::Polygon_soup m2 = m;
    for(auto& f : m2.polygons) std::swap(f[1], f[2]);
    expect(m2, Status::NOT_ORIENTABLE, "moebius reversed", "face");
    expect(klein_bottle(8, 6), Status::NOT_ORIENTABLE, "klein bottle", "face");
    // a control: the same gluing without the twist is an orientable annulus / torus
    const RF::Input_report t = expect(torus(8, 6), Status::OK, "torus control");
    RF_CHECK(t.genus == 1 && t.euler_characteristic == 0 && t.boundary_loops == 0);
  }
  // MULTIPLE_COMPONENTS, and its acceptance
  {
    RF::Polygon_soup s = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{5, 0, 0}}, {{6, 0, 0}}, {{5, 1, 0}}, {{9, 0, 0}}, {{10, 0, 0}}, {{9, 1, 0}}},
                              {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}});
    const RF::Input_report r = expect(s, Status::MULTIPLE_COMPONENTS, "three triangles", "3 components");
    RF_CHECK(r.components == 3);
    RF::Input_check_options opt;
    opt.allow_multiple_components = true;
    const RF::Input_report a = expect(s, Status::OK, "three triangles allowed", "", opt);
    RF_CHECK(a.components == 3 && a.boundary_loops == 3 && a.euler_characteristic == 3 && a.genus == -1);
    RF::Intrinsic_triangulation itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr, opt) && itr.number_of_faces() == 3 && itr.number_of_boundary_loops() == 3);
  }
  // UNREFERENCED_VERTICES, and its acceptance
  {
    RF::Polygon_soup s = triangle();
    s.points.insert(s.points.begin() + 1, {{7, 7, 7}});
    s.polygons = {{0, 2, 3}};
    const RF::Input_report r = expect(s, Status::UNREFERENCED_VERTICES, "unreferenced", "vertex 1");
    RF_CHECK(r.offending_element == 1 && r.unreferenced_vertices == 1 && r.referenced_vertices == 3);
    RF::Input_check_options opt;
    opt.allow_isolated_vertices = true;
    const RF::Input_report a = expect(s, Status::OK, "unreferenced allowed", "", opt);
    RF_CHECK(a.unreferenced_vertices == 1 && a.referenced_vertices == 3 && a.vertices == 4 && a.euler_characteristic == 1);
    RF::Intrinsic_triangulation itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr, opt));
    RF_CHECK(itr.number_of_vertices() == 3 && itr.input_vertex(0) == 0 && itr.input_vertex(1) == 2 && itr.input_vertex(2) == 3);
    // both allowances at once
    opt.allow_multiple_components = true;
    s.points.push_back({{10, 0, 0}}); s.points.push_back({{11, 0, 0}}); s.points.push_back({{10, 1, 0}});
    s.polygons.push_back({4, 5, 6});
    const RF::Input_report b = expect(s, Status::OK, "both allowed", "", opt);
    RF_CHECK(b.components == 2 && b.unreferenced_vertices == 1);
  }
  // ZERO_LENGTH_EDGE: distinct indices, identical points (also -0 vs +0)
  expect(soup({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 0, 0}}}, {{0, 1, 2}, {2, 1, 3}}), Status::ZERO_LENGTH_EDGE, "coinciding points", "face 1");
  expect(soup({{{0, 0, 0}}, {{-0.0, 0, -0.0}}, {{0, 1, 0}}}, {{0, 1, 2}}), Status::ZERO_LENGTH_EDGE, "signed zeros", "face 0");
  // DEGENERATE_TRIANGLE
  expect(soup({{{0, 0, 0}}, {{1, 1, 1}}, {{3, 3, 3}}}, {{0, 1, 2}}), Status::DEGENERATE_TRIANGLE, "collinear simple", "face 0");
  test_degenerate_exactness();

  // checks run in the documented order: the first failing check wins
  {
    RF::Polygon_soup s = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{NaN, 1, 0}}}, {{0, 1, 2, 0}});
    expect(s, Status::NOT_TRIANGLE_MESH, "quad before NaN");
    s.polygons = {{0, 1, 9}, {0, 1}};
    expect(s, Status::INVALID_FACE_INDEX, "index before polygon");
  }
}

// ---------------------------------------------------------------------------------------------
// topology fields

static void check_topology(const RF::Input_report& r, const std::string& name, std::size_t v, std::size_t f,
                           std::size_t b, long chi, int genus)
{
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
  RF_CHECK_MSG(r.vertices == v && r.faces == f, name + ": V " + std::to_string(r.vertices) + " F " + std::to_string(r.faces));
  RF_CHECK_MSG(r.boundary_loops == b, name + ": b " + std::to_string(r.boundary_loops));
  RF_CHECK_MSG(r.euler_characteristic == chi, name + ": chi " + std::to_string(r.euler_characteristic));
  RF_CHECK_MSG(r.genus == genus, name + ": genus " + std::to_string(r.genus));
  RF_CHECK_MSG(r.components == 1, name);
  // consistency: 3F = 2E - boundary edges, chi = V - E + F, chi = 2 - 2g - b
  RF_CHECK_MSG(3 * r.faces == 2 * r.edges - r.boundary_edges, name);
  RF_CHECK_MSG(r.euler_characteristic == long(r.referenced_vertices) - long(r.edges) + long(r.faces), name);
  RF_CHECK_MSG(r.euler_characteristic == 2 - 2 * long(r.genus) - long(r.boundary_loops), name);
  RF_CHECK_MSG((b == 0) == (r.boundary_edges == 0), name);
}

static void test_topology_fields()
{
  check_topology(RF::check_polygon_soup(triangle()), "triangle", 3, 1, 1, 1, 0);
  check_topology(RF::check_polygon_soup(grid_disk(5)), "grid disk", 25, 32, 1, 1, 0);
  check_topology(RF::check_polygon_soup(octahedron()), "octahedron", 6, 8, 0, 2, 0);
  check_topology(RF::check_polygon_soup(torus(7, 5)), "torus", 35, 70, 0, 0, 1);
  check_topology(RF::check_polygon_soup(annulus(9)), "annulus", 18, 18, 2, 0, 0);
  {
    const RF::Input_report r = RF::check_polygon_soup(grid_disk(5));
    RF_CHECK(r.boundary_edges == 16 && r.edges == 25 + 32 - 1 && r.referenced_vertices == 25 && r.unreferenced_vertices == 0);
  }
  // the bundled data meshes (repository only): disks of genus 0
  for(const char* name : {"nefertiti.off", "mushroom.off"}) {
    RF::Polygon_soup s;
    const std::string file = std::string(RICCI_FLOW_DATA_DIR) + "/" + name;
    RF_CHECK_MSG(RF::IO::read_polygon_soup(file, s) == Status::OK, file);
    const RF::Input_report r = RF::check_polygon_soup(s);
    check_topology(r, name, s.points.size(), s.polygons.size(), 1, 1, 0);
    RF::Intrinsic_triangulation itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    RF_CHECK(itr.number_of_boundary_loops() == 1 && itr.euler_characteristic() == 1 && itr.number_of_edges() == r.edges);
  }
}

/// corpus meshes with the topology INDEX.md gives (inventory.py, independent of the package)
static void test_corpus_topology()
{
  const std::string dir = ricci_flow_test::shared_meshes();
  struct Known { const char* file; std::size_t v, f, b; long chi; int genus; };
  const Known known[] = {
    {"disk/cgal_nefertiti.off", 299, 562, 1, 1, 0},
    {"disk/bff_hemisphere.obj", 2051, 4000, 1, 1, 0},
    {"genus0/cgal_icosahedron.off", 12, 20, 0, 2, 0},
    {"genus0/cgal_ellipsoid.off", 162, 320, 0, 2, 0},
    {"genus1/cgal_pipe.off", 160, 320, 0, 0, 1},
    {"genus1/cgal_elk.off", 1645, 3290, 0, 0, 1},
    {"genus2plus/cgal_eight.off", 315, 634, 0, -2, 2},
    {"genus2plus/cgal_elephant.off", 2775, 5558, 0, -4, 3},
    {"multiconnected/knot1_2holes.off", 3198, 6388, 2, -2, 1},
    {"multiconnected/cgal_head.off", 1487, 2918, 3, -1, 0},
  };
  for(const Known& k : known) {
    RF::Polygon_soup s;
    const std::string file = dir + "/" + k.file;
    const Status rs = RF::IO::read_polygon_soup(file, s);
    RF_CHECK_MSG(rs == Status::OK, file + ": " + RF::status_name(rs)); // in a present corpus, unreadable is a failure
    if(rs != Status::OK) continue;
    check_topology(RF::check_polygon_soup(s), k.file, k.v, k.f, k.b, k.chi, k.genus);
  }
}

// ---------------------------------------------------------------------------------------------
// the robustness corpus

static void test_robustness_corpus()
{
  const std::string dir = ricci_flow_test::shared_meshes();
  // the status implied by INDEX.md (columns and notes) and the documented order of the checks
  // (check_polygon_soup(): ..., manifold vertices, ..., zero-length edges, degenerate triangles)
  struct Case { const char* file; Status read; Status check; };
  const Status OK = Status::OK;
  const Case cases[] = {
    {"bff_inverted_triangles.obj", OK, Status::INCONSISTENT_ORIENTATION},      // yes*
    {"bff_triple_vierbein.obj", OK, Status::NOT_MANIFOLD_EDGE},                // 20 nm edges
    {"c3d_cow.obj", OK, Status::NOT_MANIFOLD_VERTEX},                          // 1 nm vertex
    {"cgal_all_degen.off", OK, Status::NOT_MANIFOLD_VERTEX},                   // 1 nm vertex (before degeneracy)
    {"cgal_blobby-shuffled.off", OK, Status::INCONSISTENT_ORIENTATION},        // yes*
    {"cgal_boeing.off", OK, Status::MULTIPLE_COMPONENTS},                      // 122 components
    // zero-area triangles of three distinct collinear points (dupV 0: no two points coincide, so
    // no zero-length edge comes first)
    {"cgal_degtri_four.off", OK, Status::DEGENERATE_TRIANGLE},
    {"cgal_degtri_sliding.off", OK, Status::DEGENERATE_TRIANGLE},
    {"cgal_elephant-with-holes.off", OK, OK},                                  // manifold, orientable, 1 comp.
    {"cgal_man.off", OK, OK},                                                  // slivers, not degenerate
    {"cgal_non_manifold_face_graph.off", OK, Status::NOT_TRIANGLE_MESH},       // non-triangle faces
    {"cgal_oblong-shuffled.off", OK, Status::INCONSISTENT_ORIENTATION},        // yes*
    {"cgal_polygon_mesh.off", OK, Status::NOT_MANIFOLD_VERTEX},                // 2 nm vertices
    {"cgal_triceratops.off", OK, OK},                                          // needles, not degenerate
    {"igl_truck.obj", OK, Status::NOT_MANIFOLD_EDGE},                          // 54 nm edges
    {"synthetic_bad_index.off", OK, Status::INVALID_FACE_INDEX},
    {"synthetic_bowtie.off", OK, Status::NOT_MANIFOLD_VERTEX},
    {"synthetic_cube_dupface.off", OK, Status::NOT_MANIFOLD_EDGE},
    {"synthetic_cube_flipped.off", OK, Status::INCONSISTENT_ORIENTATION},
    {"synthetic_empty.off", OK, Status::EMPTY_MESH},
    {"synthetic_fin.off", OK, Status::NOT_MANIFOLD_EDGE},
    {"synthetic_klein_bottle.off", OK, Status::NOT_ORIENTABLE},
    {"synthetic_moebius.off", OK, Status::NOT_ORIENTABLE},
    {"synthetic_nan_coord.off", OK, Status::NON_FINITE_COORDINATES},
    {"synthetic_needle_fan.off", OK, OK},
    {"synthetic_sliver_strip.off", OK, OK},
    {"synthetic_truncated.off", Status::FILE_PARSE_ERROR, OK},
  };
  for(const Case& c : cases) {
    const std::string file = dir + "/robustness/" + c.file;
    RF::Polygon_soup s;
    std::string detail;
    const Status rs = RF::IO::read_polygon_soup(file, s, &detail);
    RF_CHECK_MSG(rs == c.read, std::string(c.file) + ": read " + RF::status_name(rs) + " " + detail);
    if(rs != Status::OK) { RF_CHECK_MSG(!detail.empty(), c.file); continue; }
    RF::Intrinsic_triangulation itr;
    const RF::Input_report r = RF::make_intrinsic_triangulation(s, itr);
    RF_CHECK_MSG(r.status == c.check, std::string(c.file) + ": " + RF::status_name(r.status) + " (" + r.message + ")");
    RF_CHECK_MSG(!r.message.empty() && contains(r.message, RF::status_message(r.status)), c.file);
    if(r.status != Status::OK && r.status != Status::EMPTY_MESH && r.status != Status::MULTIPLE_COMPONENTS) {
      // the element named in the message is the offending one, and in range
      RF_CHECK_MSG(r.offending_element != std::size_t(-1), c.file);
      RF_CHECK_MSG(contains(r.message, std::to_string(r.offending_element)), c.file);
    }
    if(r.status == Status::OK) RF_CHECK_MSG(itr.number_of_faces() == s.polygons.size(), c.file);
    else RF_CHECK_MSG(itr.number_of_faces() == 0, c.file);
  }
  // a few of them in more detail
  // (a file that cannot be read is a failure)
  auto load = [&](const char* f, RF::Polygon_soup& s) {
    const Status rs = RF::IO::read_polygon_soup(dir + "/robustness/" + f, s);
    RF_CHECK_MSG(rs == Status::OK, std::string(f) + ": " + RF::status_name(rs));
    return rs == Status::OK;
  };
  {
    RF::Polygon_soup s;
    if(load("synthetic_nan_coord.off", s)) {
      const RF::Input_report r = RF::check_polygon_soup(s);
      RF_CHECK(r.offending_element == 2 && contains(r.message, "vertex 2")); // the file's third vertex holds the NaN
    }
    if(load("synthetic_bad_index.off", s)) {
      const RF::Input_report r = RF::check_polygon_soup(s);
      RF_CHECK(r.offending_element == 3 && contains(r.message, "face 3")); // the fourth face refers to vertex 7
    }
    if(load("synthetic_cube_flipped.off", s)) { // orientable: re-orienting faces fixes it
      const RF::Input_report r = RF::check_polygon_soup(s);
      RF_CHECK(r.status == Status::INCONSISTENT_ORIENTATION);
    }
    if(load("cgal_boeing.off", s)) {
      const RF::Input_report r = RF::check_polygon_soup(s);
      RF_CHECK(r.components == 122 && contains(r.message, "122 components"));
    }
    if(load("cgal_elephant-with-holes.off", s)) // V 2798, F 4463, b 106, chi -110, genus 3
      check_topology(RF::check_polygon_soup(s), "elephant-with-holes", 2798, 4463, 106, -110, 3);
    if(load("synthetic_needle_fan.off", s)) check_topology(RF::check_polygon_soup(s), "needle_fan", 30, 29, 1, 1, 0);
    if(load("synthetic_sliver_strip.off", s)) check_topology(RF::check_polygon_soup(s), "sliver_strip", 42, 40, 1, 1, 0);
    if(load("cgal_triceratops.off", s)) check_topology(RF::check_polygon_soup(s), "triceratops", 2832, 5660, 0, 2, 0);
    if(load("cgal_man.off", s)) check_topology(RF::check_polygon_soup(s), "man", 17495, 34986, 0, 2, 0);
    if(load("synthetic_cube_dupface.off", s)) {
      // without its repeated face the cube is closed and manifold; its unused duplicate vertex
      // is then the first failure, and allowing it leaves a valid closed genus-0 surface
      RF::Polygon_soup t = s;
      std::vector<std::vector<std::size_t> > seen, kept;
      for(const auto& f : t.polygons) {
        std::vector<std::size_t> key = f;
        std::sort(key.begin(), key.end());
        if(std::find(seen.begin(), seen.end(), key) == seen.end()) { seen.push_back(key); kept.push_back(f); }
      }
      RF_CHECK(kept.size() + 1 == t.polygons.size());
      t.polygons = kept;
      RF_CHECK(RF::check_polygon_soup(t).status == Status::UNREFERENCED_VERTICES);
      RF::Input_check_options opt;
      opt.allow_isolated_vertices = true;
      const RF::Input_report r = RF::check_polygon_soup(t, opt);
      RF_CHECK_MSG(r.status == Status::OK && r.genus == 0 && r.euler_characteristic == 2 && r.unreferenced_vertices == 1, r.message);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// flow-level statuses on the mesh-independent functions

static void test_flow_level_statuses()
{
  RF::Intrinsic_triangulation oct, disk, ann;
  RF_CHECK(RF::make_intrinsic_triangulation(octahedron(), oct));
  RF_CHECK(RF::make_intrinsic_triangulation(grid_disk(5), disk));
  RF_CHECK(RF::make_intrinsic_triangulation(annulus(8), ann));
  std::string msg;

  // WRONG_TOPOLOGY: a closed mesh (and an annulus) asked for a disk map
  {
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(oct, RF::make_free_boundary_target(oct));
    RF_CHECK_MSG(r.status == Status::WRONG_TOPOLOGY, RF::status_name(r.status));
    RF_CHECK(contains(r.message, RF::status_message(Status::WRONG_TOPOLOGY)) && contains(r.message, "closed"));
    RF_CHECK(r.corner_uv.empty() && r.u.empty());
    const RF::Parameterization_result a = RF::ricci_flow_parameterization(ann, RF::make_free_boundary_target(ann));
    RF_CHECK_MSG(a.status == Status::WRONG_TOPOLOGY, RF::status_name(a.status));
    RF_CHECK(contains(a.message, "2 boundary loops"));
    // the layout alone refuses a closed surface without a cut
    std::vector<std::array<double, 2> > uv;
    RF_CHECK(RF::layout_planar(oct, oct.lengths(), uv).status == Status::WRONG_TOPOLOGY);
  }
  // GAUSS_BONNET_VIOLATED: all-curvature targets must sum to 2 pi chi
  {
    std::vector<double> k(oct.number_of_vertices(), 0.0);
    RF::Flow_target t = RF::make_curvature_target(oct, k);
    RF_CHECK(RF::check_target(oct, t, 1e-10, &msg) == Status::GAUSS_BONNET_VIOLATED);
    RF_CHECK(contains(msg, RF::status_message(Status::GAUSS_BONNET_VIOLATED)));
    std::vector<double> u;
    RF_CHECK(RF::compute_ricci_flow(oct, t, u).status == Status::GAUSS_BONNET_VIOLATED);
    // 4 pi / 6 at each vertex is admissible (sum 4 pi = 2 pi chi); off by 1e-6 is not
    k.assign(oct.number_of_vertices(), 4 * PI / 6);
    t = RF::make_curvature_target(oct, k);
    RF_CHECK(RF::check_target(oct, t, 1e-10) == Status::OK);
    RF_CHECK(RF::compute_ricci_flow(oct, t, u).status == Status::OK);
    k[3] += 1e-6;
    t = RF::make_curvature_target(oct, k);
    RF_CHECK(RF::check_target(oct, t, 1e-10) == Status::GAUSS_BONNET_VIOLATED);
    RF_CHECK(RF::check_target(oct, t, 1e-5) == Status::OK); // within the given tolerance
    // on a disk: boundary curvatures must bring the sum to 2 pi
    std::vector<double> kd(disk.number_of_vertices(), 0.0);
    RF_CHECK(RF::check_target(disk, RF::make_curvature_target(disk, kd), 1e-10) == Status::GAUSS_BONNET_VIOLATED);
    RF::Flow_target fb = RF::make_free_boundary_target(disk);
    RF_CHECK(RF::check_target(disk, fb, 1e-10) == Status::OK); // SCALE vertices: no Gauss-Bonnet constraint
  }
  // TARGET_CURVATURE_OUT_OF_BOUNDS: interior >= 2 pi, boundary >= pi, non-finite
  {
    typedef RF::Intrinsic_triangulation::Index Index;
    Index inner = 0, bnd = 0;
    for(Index v = 0; v < Index(disk.number_of_vertices()); ++v) { if(!disk.is_boundary_vertex(v)) inner = v; }
    for(Index v = 0; v < Index(disk.number_of_vertices()); ++v) { if(disk.is_boundary_vertex(v)) { bnd = v; break; } }
    RF_CHECK(!disk.is_boundary_vertex(inner) && disk.is_boundary_vertex(bnd));
    std::vector<double> u;
    for(double k : {2 * PI, 2 * PI + 1, INF, NaN}) {
      std::vector<double> ki(disk.number_of_vertices(), 0.0);
      ki[inner] = k;
      const RF::Flow_target t = RF::make_free_boundary_target(disk, ki);
      RF_CHECK_MSG(RF::check_target(disk, t, 1e-10, &msg) == Status::TARGET_CURVATURE_OUT_OF_BOUNDS, std::to_string(k));
      RF_CHECK_MSG(contains(msg, "vertex " + std::to_string(inner)), msg);
      RF_CHECK(RF::compute_ricci_flow(disk, t, u).status == Status::TARGET_CURVATURE_OUT_OF_BOUNDS);
      RF_CHECK(RF::ricci_flow_parameterization(disk, t).status == Status::TARGET_CURVATURE_OUT_OF_BOUNDS);
      // also with every curvature prescribed (the bound is tested before Gauss-Bonnet)
      RF_CHECK(RF::check_target(disk, RF::make_curvature_target(disk, ki), 1e-10) == Status::TARGET_CURVATURE_OUT_OF_BOUNDS);
    }
    {
      std::vector<double> ki(disk.number_of_vertices(), 0.0);
      ki[inner] = std::nextafter(2 * PI, 0.0); // just below 2 pi: admissible bound
      RF_CHECK(RF::check_target(disk, RF::make_free_boundary_target(disk, ki), 1e-10) == Status::OK);
    }
    for(double k : {PI, PI + 0.5, INF, NaN}) {
      std::vector<double> kb(disk.number_of_vertices(), 0.0);
      kb[bnd] = k;
      const RF::Flow_target t = RF::make_curvature_target(disk, kb);
      RF_CHECK(RF::check_target(disk, t, 1e-10, &msg) == Status::TARGET_CURVATURE_OUT_OF_BOUNDS);
      RF_CHECK_MSG(contains(msg, "vertex " + std::to_string(bnd)), msg);
      RF_CHECK(RF::compute_ricci_flow(disk, t, u).status == Status::TARGET_CURVATURE_OUT_OF_BOUNDS);
    }
    // a boundary target just below pi passes the bound (then fails Gauss-Bonnet: sum != 2 pi)
    std::vector<double> kb(disk.number_of_vertices(), 0.0);
    kb[bnd] = std::nextafter(PI, 0.0);
    RF_CHECK(RF::check_target(disk, RF::make_curvature_target(disk, kb), 1e-10) == Status::GAUSS_BONNET_VIOLATED);
    // a NaN in a SCALE entry is out of bounds too
    RF::Flow_target fb = RF::make_free_boundary_target(disk);
    fb.value[bnd] = NaN;
    RF_CHECK(RF::check_target(disk, fb, 1e-10) == Status::TARGET_CURVATURE_OUT_OF_BOUNDS);
  }
  // INVALID_PARAMETER
  {
    const RF::Flow_target t = RF::make_free_boundary_target(disk);
    std::vector<double> u;
    RF_CHECK(RF::compute_ricci_flow(disk, t, u).status == Status::OK);
    RF::Flow_target bad = t;
    bad.kind.pop_back();
    RF_CHECK(RF::check_target(disk, bad, 1e-10) == Status::INVALID_PARAMETER);
    RF_CHECK(RF::compute_ricci_flow(disk, bad, u).status == Status::INVALID_PARAMETER);
    for(double acc : {0.0, -1e-10, NaN, INF}) {
      RF::Flow_settings s;
      s.accuracy = acc;
      const RF::Flow_result r = RF::compute_ricci_flow(disk, t, u, s);
      RF_CHECK_MSG(r.status == Status::INVALID_PARAMETER, "accuracy " + std::to_string(acc) + ": " + RF::status_name(r.status));
      RF_CHECK(!r.message.empty());
      RF_CHECK(RF::ricci_flow_parameterization(disk, t, s).status == Status::INVALID_PARAMETER);
    }
    for(double sec : {-1.0, NaN}) { // (0 is no limit)
      RF::Flow_settings s;
      s.maximum_running_time = sec;
      RF_CHECK(RF::compute_ricci_flow(disk, t, u, s).status == Status::INVALID_PARAMETER);
    }
    for(double dt : {0.0, -0.5, NaN, INF}) {
      RF::Flow_settings s;
      s.flow_method = RF::Flow_method::GRADIENT_FLOW;
      s.time_step = dt;
      int starts = 0;
      RF::Flow_callbacks cb;
      cb.on_start = [&starts](const RF::Flow_state&) { ++starts; };
      u.clear();
      const RF::Flow_result r = RF::compute_ricci_flow(disk, t, u, s, cb);
      RF_CHECK_MSG(r.status == Status::INVALID_PARAMETER, "time step " + std::to_string(dt) + ": " + RF::status_name(r.status));
      RF_CHECK(r.iterations == 0);
      // a target whose only free vertices are all SCALE: nothing to iterate, still refused
      RF::Flow_target all_scale = t;
      for(auto& kd : all_scale.kind) kd = RF::Flow_target::Kind::SCALE;
      RF_CHECK_MSG(RF::compute_ricci_flow(disk, all_scale, u, s).status == Status::INVALID_PARAMETER, "all SCALE, time step " + std::to_string(dt));
    }
    // a good gradient-flow time step works
    RF::Flow_settings g;
    g.flow_method = RF::Flow_method::GRADIENT_FLOW;
    g.accuracy = 1e-9;
    u.clear();
    RF_CHECK(RF::compute_ricci_flow(disk, t, u, g).status == Status::OK);
  }
}

// ---------------------------------------------------------------------------------------------
// the mesh-level functions: statuses, the user's mesh unchanged, output maps unwritten

template <class Mesh>
struct Snapshot
{
  std::vector<std::uint64_t> points; // bit patterns (NaN-safe comparison)
  std::vector<std::vector<std::size_t> > faces;
  std::size_t halfedges = 0, border_halfedges = 0;
  bool operator==(const Snapshot& o) const
  { return points == o.points && faces == o.faces && halfedges == o.halfedges && border_halfedges == o.border_halfedges; }
};

template <class Mesh>
Snapshot<Mesh> snapshot(const Mesh& m)
{
  Snapshot<Mesh> s;
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(m)) {
    id.emplace(v, id.size());
    const auto& p = get(CGAL::vertex_point, m, v);
    for(double c : {p.x(), p.y(), p.z()}) { std::uint64_t b; std::memcpy(&b, &c, sizeof b); s.points.push_back(b); }
  }
  for(auto f : faces(m)) {
    std::vector<std::size_t> fv;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) fv.push_back(id[target(h, m)]);
    s.faces.push_back(fv);
  }
  for(auto h : halfedges(m)) { ++s.halfedges; if(is_border(h, m)) ++s.border_halfedges; }
  return s;
}

// the NaN-safe "same as the sentinel" test
static bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

template <class Mesh> void build(const RF::Polygon_soup& s, Mesh& m);

template <> void build<Surface_mesh>(const RF::Polygon_soup& s, Surface_mesh& m)
{
  std::vector<Surface_mesh::Vertex_index> vs;
  for(const auto& p : s.points) vs.push_back(m.add_vertex(Point_3(p[0], p[1], p[2])));
  for(const auto& f : s.polygons) {
    std::vector<Surface_mesh::Vertex_index> fv;
    for(std::size_t i : f) fv.push_back(vs[i]);
    const auto fd = m.add_face(fv);
    RF_CHECK(fd != Surface_mesh::null_face());
  }
}

template <> void build<Polyhedron>(const RF::Polygon_soup& s, Polyhedron& m)
{
  std::vector<Point_3> pts;
  for(const auto& p : s.points) pts.emplace_back(p[0], p[1], p[2]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, s.polygons, m);
  RF_CHECK(num_faces(m) == s.polygons.size());
}

/// runs `call(np-maps)` on a mesh built from `s`; checks the status, the mesh unchanged and the
/// output maps unwritten (they are filled with a sentinel before)
template <class Mesh, class Call>
void refused(const RF::Polygon_soup& s, Status expected, const std::string& name, Call call)
{
  Mesh m;
  build(s, m);
  const Snapshot<Mesh> before = snapshot(m);
  auto umap = get(CGAL::dynamic_vertex_property_t<double>(), m);
  auto uvmap = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
  auto huvmap = get(CGAL::dynamic_halfedge_property_t<Point_2>(), m);
  auto lmap = get(CGAL::dynamic_edge_property_t<double>(), m);
  const double sentinel = -12345.678;
  const Point_2 psentinel(-777.5, 333.25);
  for(auto v : vertices(m)) { put(umap, v, sentinel); put(uvmap, v, psentinel); }
  for(auto h : halfedges(m)) put(huvmap, h, psentinel);
  for(auto e : edges(m)) put(lmap, e, sentinel);
  const Status st = call(m, umap, uvmap, huvmap, lmap);
  RF_CHECK_MSG(st == expected, name + ": got " + RF::status_name(st) + ", expected " + RF::status_name(expected));
  RF_CHECK_MSG(snapshot(m) == before, name + ": the mesh was modified");
  bool untouched = true;
  for(auto v : vertices(m)) untouched = untouched && same(get(umap, v), sentinel) && get(uvmap, v) == psentinel;
  for(auto h : halfedges(m)) untouched = untouched && get(huvmap, h) == psentinel;
  for(auto e : edges(m)) untouched = untouched && same(get(lmap, e), sentinel);
  if(expected != Status::OK) RF_CHECK_MSG(untouched, name + ": an output map was written on failure");
  else RF_CHECK_MSG(!untouched, name + ": nothing written on success");
}

template <class Mesh>
void test_mesh_level(const std::string& mesh_name)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vd;
  const std::string P = mesh_name + ": ";

  auto run_param = [](Mesh& m, auto np) { return RF::ricci_flow_parameterization(m, np).status; };
  auto run_flow = [](Mesh& m, auto np) { return RF::compute_ricci_flow(m, np).status; };

  // a valid call first: everything written (the check that the sentinel test can fail)
  refused<Mesh>(grid_disk(4), Status::OK, P + "valid disk", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
    return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)); });
  // WRONG_TOPOLOGY: closed octahedron asked for a disk map
  refused<Mesh>(octahedron(), Status::WRONG_TOPOLOGY, P + "octahedron", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
    return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)); });
  refused<Mesh>(annulus(8), Status::WRONG_TOPOLOGY, P + "annulus", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
    return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)); });
  // input statuses through the mesh-level functions
  {
    RF::Polygon_soup s = grid_disk(4);
    s.points[5][2] = NaN;
    refused<Mesh>(s, Status::NON_FINITE_COORDINATES, P + "NaN", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
      return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)); });
    refused<Mesh>(s, Status::NON_FINITE_COORDINATES, P + "NaN flow", [&](Mesh& m, auto u, auto, auto, auto l) {
      return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l)); });
  }
  {
    RF::Polygon_soup d = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}}, {{1, 1, 0.5}}}, {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}});
    // (0,2,1) is collinear; the three faces form a disk (a triangle split from its edge midpoint)
    refused<Mesh>(d, Status::DEGENERATE_TRIANGLE, P + "degenerate", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
      return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)); });
  }
  {
    RF::Polygon_soup d = soup({{{0, 0, 0}}, {{1, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, {{0, 1, 3}, {1, 2, 3}});
    refused<Mesh>(d, Status::ZERO_LENGTH_EDGE, P + "zero-length edge", [&](Mesh& m, auto u, auto, auto, auto l) {
      return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l)); });
  }
  if(std::is_same<Mesh, Surface_mesh>::value) { // Polyhedron_3 cannot hold an isolated vertex through the soup builder
    RF::Polygon_soup s = grid_disk(4);
    s.points.push_back({{3, 3, 3}});
    refused<Mesh>(s, Status::UNREFERENCED_VERTICES, P + "isolated vertex", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
      return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)); });
    // accepted with allow_isolated_vertices; the isolated vertex is left unwritten
    Mesh m;
    build(s, m);
    auto umap = get(CGAL::dynamic_vertex_property_t<double>(), m);
    for(auto v : vertices(m)) put(umap, v, -1.0);
    const RF::Flow_result r = RF::compute_ricci_flow(m, RF::parameters::vertex_conformal_factor_map(umap).allow_isolated_vertices(true));
    RF_CHECK_MSG(r.status == Status::OK, r.message);
    std::size_t unwritten = 0;
    for(auto v : vertices(m)) if(get(umap, v) == -1.0) ++unwritten;
    RF_CHECK(unwritten == 1);
  }
  // flow-level statuses
  const RF::Polygon_soup disk = grid_disk(4);
  refused<Mesh>(disk, Status::INVALID_PARAMETER, P + "PRESCRIBED_CURVATURE without a map", [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
    return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)
                          .boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE)); });
  refused<Mesh>(disk, Status::INVALID_PARAMETER, P + "PRESCRIBED_CURVATURE without a map (flow)", [&](Mesh& m, auto u, auto, auto, auto l) {
    return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l)
                          .boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE)); });
  for(double acc : {0.0, -1.0, NaN}) {
    refused<Mesh>(disk, Status::INVALID_PARAMETER, P + "accuracy " + std::to_string(acc), [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
      return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l).accuracy(acc)); });
    refused<Mesh>(disk, Status::INVALID_PARAMETER, P + "accuracy (flow) " + std::to_string(acc), [&](Mesh& m, auto u, auto, auto, auto l) {
      return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l).accuracy(acc)); });
  }
  for(double dt : {0.0, -1.0, NaN}) {
    refused<Mesh>(disk, Status::INVALID_PARAMETER, P + "time step " + std::to_string(dt), [&](Mesh& m, auto u, auto, auto, auto l) {
      return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l)
                            .flow_method(RF::Flow_method::GRADIENT_FLOW).time_step(dt)); });
  }
  refused<Mesh>(disk, Status::INVALID_PARAMETER, P + "negative time limit", [&](Mesh& m, auto u, auto, auto, auto l) {
    return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l).maximum_running_time(-1.0)); });

  // target maps (a dynamic map on the mesh to build; filled per vertex index order)
  auto with_target = [&](const RF::Polygon_soup& s, Status expected, const std::string& name, bool prescribed,
                         std::function<double(std::size_t, bool)> k_of, bool parameterization) {
    refused<Mesh>(s, expected, name, [&](Mesh& m, auto u, auto uv, auto huv, auto l) {
      auto kmap = get(CGAL::dynamic_vertex_property_t<double>(), m);
      std::size_t i = 0;
      for(vd v : vertices(m)) put(kmap, v, k_of(i++, bool(is_border(v, m))));
      const RF::Boundary_condition bc = prescribed ? RF::Boundary_condition::PRESCRIBED_CURVATURE : RF::Boundary_condition::FREE;
      if(parameterization)
        return run_param(m, RF::parameters::vertex_conformal_factor_map(u).vertex_uv_map(uv).halfedge_uv_map(huv).edge_length_map(l)
                              .target_curvature_map(kmap).boundary_condition(bc));
      return run_flow(m, RF::parameters::vertex_conformal_factor_map(u).edge_length_map(l).target_curvature_map(kmap).boundary_condition(bc));
    });
  };
  // grid_disk(4): interior vertices 5, 6, 9, 10
  for(bool p : {false, true}) {
    with_target(disk, Status::GAUSS_BONNET_VIOLATED, P + "GB all zero", true, [](std::size_t, bool) { return 0.0; }, p);
    with_target(octahedron(), Status::GAUSS_BONNET_VIOLATED, P + "GB octahedron", true, [](std::size_t, bool) { return 1.0; }, false);
    with_target(disk, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, P + "interior 2 pi, free", false,
                [](std::size_t i, bool) { return i == 5 ? 2 * PI : 0.0; }, p);
    with_target(disk, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, P + "interior 2 pi, prescribed", true,
                [](std::size_t i, bool) { return i == 6 ? 2 * PI : 0.0; }, p);
    with_target(disk, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, P + "boundary pi, prescribed", true,
                [](std::size_t i, bool b) { return b ? (i == 0 ? PI : 0.1) : 0.0; }, p);
    with_target(disk, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, P + "NaN target", false,
                [](std::size_t i, bool) { return i == 9 ? NaN : 0.0; }, p);
    // admissible prescribed boundary curvature: 2 pi / 12 at each of the 12 boundary vertices
    with_target(disk, Status::OK, P + "prescribed admissible", true, [](std::size_t, bool b) { return b ? 2 * PI / 12 : 0.0; }, p);
  }
  // the closed octahedron with an admissible target flows fine (the flow is not limited to disks)
  with_target(octahedron(), Status::OK, P + "octahedron flow", true, [](std::size_t, bool) { return 4 * PI / 6; }, false);
}

// bowtie / non-manifold vertex through a Surface_mesh (Surface_mesh can store it)
static void test_surface_mesh_non_manifold_vertex()
{
  Surface_mesh m;
  auto v0 = m.add_vertex(Point_3(0, 0, 0)), v1 = m.add_vertex(Point_3(1, 0, 0)), v2 = m.add_vertex(Point_3(1, 1, 0));
  auto v3 = m.add_vertex(Point_3(-1, 0, 0)), v4 = m.add_vertex(Point_3(-1, -1, 0));
  m.add_face(v0, v1, v2);
  // Surface_mesh (CGAL 5.5) links a second fan at a boundary vertex into the gap of its border
  // halfedges: the bowtie is stored, with v0 a non-manifold vertex
  const bool stored = m.add_face(v0, v3, v4) != Surface_mesh::null_face();
  RF_CHECK_MSG(stored, "Surface_mesh stores a bowtie");
  if(!stored) return;
  RF::Intrinsic_triangulation itr;
  RF::Mesh_correspondence<Surface_mesh> corr;
  const RF::Input_report r = RF::make_intrinsic_triangulation(m, itr, corr);
  RF_CHECK_MSG(r.status == Status::NOT_MANIFOLD_VERTEX, RF::status_name(r.status));
  // a quad face through the mesh-level builder
  Surface_mesh q;
  auto a = q.add_vertex(Point_3(0, 0, 0)), b = q.add_vertex(Point_3(1, 0, 0)), c = q.add_vertex(Point_3(1, 1, 0)), d = q.add_vertex(Point_3(0, 1, 0));
  q.add_face(a, b, c, d);
  RF_CHECK(RF::make_intrinsic_triangulation(q, itr, corr).status == Status::NOT_TRIANGLE_MESH);
  RF_CHECK(RF::compute_ricci_flow(q).status == Status::NOT_TRIANGLE_MESH);
  Surface_mesh e;
  RF_CHECK(RF::compute_ricci_flow(e).status == Status::EMPTY_MESH);
  RF_CHECK(RF::ricci_flow_parameterization(e).status == Status::EMPTY_MESH);
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "synthetic soups", test_synthetic_soups, Needs::NOTHING },
    { "topology fields", test_topology_fields, Needs::NOTHING },
    { "flow-level statuses", test_flow_level_statuses, Needs::NOTHING },
    { "mesh level", [] { test_mesh_level<Surface_mesh>("Surface_mesh"); test_mesh_level<Polyhedron>("Polyhedron_3"); }, Needs::NOTHING },
    { "Surface_mesh non-manifold vertex", test_surface_mesh_non_manifold_vertex, Needs::NOTHING },
    { "corpus topology", test_corpus_topology, Needs::CORPUS },
    { "robustness corpus", test_robustness_corpus, Needs::CORPUS },
  });
}
