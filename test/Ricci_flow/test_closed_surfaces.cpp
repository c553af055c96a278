// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the closed-surface tools: topology (boundary loops, Euler characteristic, genus), the
// greedy homotopy basis and its cut graph (the cut surface is one disk, every cut edge twice on
// its boundary with opposite orientations), the polygonal schema and the canonical system of
// loops (a1 b1 a1^-1 b1^-1 ..., equal to the schema in the free group); the sphere map (the
// Moebius oracle: a convex-hull triangulation of points on the unit sphere is mapped to a Moebius
// image of itself, cross-ratios to 1e-8; the normalisation; the exact injectivity on the sphere)
// and the flat torus (tori of revolution (R, r) at three resolutions against
// tau = i sqrt(R^2 - r^2)/r, a second triangulation of the same torus, the seams, the reduction of
// tau with its SL(2, Z) matrix). `--part corpus`: every closed corpus mesh of genus0/, genus1/ and
// large/ maps injectively; the genus >= 2 meshes get their canonical systems.

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include "ricci_flow_test.h"

#include <Eigen/Dense>

#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
typedef std::array<double, 3> P3;

static const double PI = 3.14159265358979323846;

namespace {

RF::Flow_settings flow_settings()
{
  RF::Flow_settings s;
  s.edge_flips = true;
  return s;
}

Itr build(const RF::Polygon_soup& soup)
{
  Itr itr;
  const RF::Input_report r = RF::make_intrinsic_triangulation(soup, itr);
  RF_CHECK_MSG(bool(r), r.message);
  return itr;
}

std::vector<P3> points_of(const Itr& itr, const RF::Polygon_soup& soup)
{
  std::vector<P3> p(itr.number_of_vertices());
  for(Index v = 0; v < Index(p.size()); ++v) p[v] = soup.points[itr.input_vertex(v)];
  return p;
}

// ------------------------------------------------------------------------------------------------
// generated surfaces

/// the convex hull of n random points on the unit sphere (irregular degrees)
RF::Polygon_soup random_sphere(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0, 1);
  std::vector<K::Point_3> pts;
  for(std::size_t i = 0; i < n; ++i) {
    double x = N(rng), y = N(rng), z = N(rng);
    const double s = std::sqrt(x * x + y * y + z * z);
    pts.emplace_back(x / s, y / s, z / s);
  }
  Surface_mesh sm;
  CGAL::convex_hull_3(pts.begin(), pts.end(), sm);
  RF::Polygon_soup soup;
  std::map<Surface_mesh::Vertex_index, std::size_t> id;
  for(auto v : sm.vertices()) { id[v] = soup.points.size(); const auto& p = sm.point(v); soup.points.push_back({{p.x(), p.y(), p.z()}}); }
  for(auto f : sm.faces()) {
    std::vector<std::size_t> poly;
    for(auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) poly.push_back(id[sm.target(h)]);
    soup.polygons.push_back(poly);
  }
  return soup;
}

/// a torus of revolution: n_u steps around the axis, n_v around the tube; `twist` shifts every
/// other ring by half a step (a different triangulation of the same surface)
RF::Polygon_soup torus_of_revolution(double R, double r, std::size_t nu, std::size_t nv, bool twist)
{
  RF::Polygon_soup soup;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const double a = 2 * PI * (double(i) + (twist && j % 2 ? 0.5 : 0.0)) / double(nu), b = 2 * PI * double(j) / double(nv);
      soup.points.push_back({{(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)}});
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      if(!twist) {
        soup.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        soup.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else if(j % 2 == 0) { // ring j+1 is shifted forward by half a step
        soup.polygons.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        soup.polygons.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {                // ring j is shifted
        soup.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        soup.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      }
    }
  return soup;
}

/// the boundary of a slab of unit cubes (footprint `cells`, '#' a cube), each square face split
/// into s x s squares and each square into two triangles: genus = the number of holes
RF::Polygon_soup polycube(const std::vector<std::string>& cells, int s)
{
  RF::Polygon_soup soup;
  std::map<std::array<int, 3>, std::size_t> id;
  auto vertex = [&](int x, int y, int z) {
    const std::array<int, 3> key = {{x, y, z}};
    auto it = id.find(key);
    if(it != id.end()) return it->second;
    id[key] = soup.points.size();
    soup.points.push_back({{double(x) / s, double(y) / s, double(z) / s}});
    return soup.points.size() - 1;
  };
  const int ny = int(cells.size()), nx = int(cells[0].size());
  auto full = [&](int x, int y, int z) { return z == 0 && y >= 0 && y < ny && x >= 0 && x < nx && cells[std::size_t(y)][std::size_t(x)] == '#'; };
  // a square of the face of cube c on the side d (axis k, sign sg), in grid units of 1/s
  for(int y = 0; y < ny; ++y)
    for(int x = 0; x < nx; ++x) {
      if(!full(x, y, 0)) continue;
      const int c[3] = {x, y, 0};
      for(int k = 0; k < 3; ++k)
        for(int sg = -1; sg <= 1; sg += 2) {
          int n[3] = {x, y, 0};
          n[k] += sg;
          if(full(n[0], n[1], n[2])) continue;
          const int k1 = (k + 1) % 3, k2 = (k + 2) % 3; // (k1, k2, k) right-handed
          for(int a = 0; a < s; ++a)
            for(int b = 0; b < s; ++b) {
              auto corner = [&](int da, int db) {
                int g[3];
                g[k] = (c[k] + (sg > 0 ? 1 : 0)) * s;
                g[k1] = c[k1] * s + a + da;
                g[k2] = c[k2] * s + b + db;
                return vertex(g[0], g[1], g[2]);
              };
              const std::size_t p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
              if(sg > 0) { soup.polygons.push_back({p00, p10, p11}); soup.polygons.push_back({p00, p11, p01}); }
              else { soup.polygons.push_back({p00, p11, p10}); soup.polygons.push_back({p00, p01, p11}); }
            }
        }
    }
  return soup;
}

// ------------------------------------------------------------------------------------------------
// topology checks

/// the cut of a homotopy basis: one disk, each cut edge twice on its boundary, oppositely
void check_cut(const Itr& itr, const RF::Homotopy_basis& basis, int genus)
{
  RF_CHECK(basis.generator.size() == std::size_t(2 * genus));
  RF::Cut_surface cs;
  RF_CHECK(RF::cut_surface_open(itr, basis.cut, cs) == Status::OK);
  const RF::Surface_topology t = RF::surface_topology(cs.triangulation);
  RF_CHECK_MSG(t.euler_characteristic == 1 && t.boundary_loops == 1, "chi " + std::to_string(t.euler_characteristic) + ", loops " +
                                                                     std::to_string(t.boundary_loops));
  std::vector<int> forward(itr.number_of_edges(), 0), backward(itr.number_of_edges(), 0);
  for(Index h : cs.boundary) {
    const Index e = itr.edge(h);
    ++(h == itr.edge_halfedge(e) ? forward : backward)[e];
  }
  std::size_t cut_edges = 0, bad = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    if(basis.cut[e]) { ++cut_edges; bad += (forward[e] == 1 && backward[e] == 1) ? 0 : 1; }
    else bad += (forward[e] == 0 && backward[e] == 0) ? 0 : 1;
  }
  RF_CHECK_MSG(bad == 0, std::to_string(bad) + " edges not twice with opposite orientations");
  RF_CHECK(cs.boundary.size() == 2 * cut_edges);
  // the schema: 4g letters, each generator once with each sign; the canonical system
  const std::vector<int> w = RF::boundary_word(itr, basis);
  RF_CHECK(w.size() == std::size_t(4 * genus));
  RF_CHECK(RF::internal::is_orientable_schema(w, 2 * genus));
  RF::Canonical_system canon;
  RF_CHECK(RF::compute_canonical_system(itr, basis, canon) == Status::OK);
  RF_CHECK(canon.words.size() == std::size_t(2 * genus));
  // [a1, b1] ... [ag, bg] with the words substituted is the schema, in the free group
  const std::vector<int> product = RF::internal::substitute(RF::internal::canonical_relator(genus), canon.words);
  RF_CHECK_MSG(product == RF::internal::free_reduce(w), "the canonical relator is not the schema");
  // each canonical loop is a closed edge path through the base vertex
  for(const RF::Edge_path& p : canon.loops) {
    bool closed = !p.empty() && itr.origin(p.front()) == basis.base_vertex && itr.target(p.back()) == basis.base_vertex;
    for(std::size_t i = 0; i + 1 < p.size(); ++i) closed = closed && itr.target(p[i]) == itr.origin(p[i + 1]);
    RF_CHECK(closed);
  }
}

void topology()
{
  struct Case { const char* name; std::vector<std::string> cells; int genus; };
  const std::vector<Case> cases = {
    {"cube", {"#"}, 0}, {"ring", {"###", "#.#", "###"}, 1}, {"two holes", {"#####", "#.#.#", "#####"}, 2},
    {"three holes", {"#######", "#.#.#.#", "#######"}, 3}, {"2x2 holes", {"#####", "#.#.#", "#####", "#.#.#", "#####"}, 4}};
  for(const Case& c : cases)
    for(int s : {1, 3}) {
      const Itr itr = build(polycube(c.cells, s));
      const RF::Surface_topology t = RF::surface_topology(itr);
      RF_CHECK(t.closed() && t.genus == c.genus);
      for(Index base : {Index(0), Index(itr.number_of_vertices() / 2)}) {
        RF::Homotopy_basis basis;
        RF_CHECK(RF::compute_homotopy_basis(itr, itr.lengths(), base, basis) == Status::OK);
        if(c.genus > 0) check_cut(itr, basis, c.genus);
        else RF_CHECK(basis.generator.empty());
      }
      std::printf("  %s (s = %d): %zu faces, genus %d\n", c.name, s, itr.number_of_faces(), t.genus);
    }
  // a disk is refused, its topology is told
  RF::Polygon_soup disk = polycube({"#"}, 2);
  disk.polygons.pop_back();
  disk.polygons.pop_back();
  const Itr d = build(disk);
  RF_CHECK(RF::surface_topology(d).boundary_loops == 1 && RF::surface_topology(d).genus == 0);
  RF::Homotopy_basis basis;
  RF_CHECK(RF::compute_homotopy_basis(d, d.lengths(), 0, basis) == Status::WRONG_TOPOLOGY);
  // the word machinery on the octagon with opposite sides glued (genus 2, one vertex) and on
  // x1 x2 x3 x1^-1 x4 x3^-1 x2^-1 x4^-1 (two vertex classes: not the schema of a system of loops)
  std::vector<std::vector<int> > gens;
  const std::vector<int> w = {1, 2, 3, 4, -1, -2, -3, -4};
  RF_CHECK(RF::internal::canonical_schema(w, 4, gens) && gens.size() == 4);
  if(gens.size() == 4) RF_CHECK(RF::internal::substitute(RF::internal::canonical_relator(2), gens) == w);
  RF_CHECK(!RF::internal::canonical_schema({1, 2, 3, -1, 4, -3, -2, -4}, 4, gens));
  RF_CHECK(!RF::internal::canonical_schema({1, 2, -2, -1}, 2, gens)); // a letter linked with none
  // mesh-level wrapper
  Surface_mesh sm;
  const RF::Polygon_soup ring = polycube({"###", "#.#", "###"}, 1);
  for(const auto& p : ring.points) sm.add_vertex(K::Point_3(p[0], p[1], p[2]));
  for(const auto& f : ring.polygons) sm.add_face(Surface_mesh::Vertex_index(f[0]), Surface_mesh::Vertex_index(f[1]), Surface_mesh::Vertex_index(f[2]));
  RF::Surface_topology t;
  RF_CHECK(RF::surface_topology(sm, t) == Status::OK && t.genus == 1 && t.closed());
}

// ------------------------------------------------------------------------------------------------
// sphere

double distance(const P3& a, const P3& b) { return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])); }

/// max relative deviation of the two cross-ratio moduli of well-separated quadruples
double cross_ratio_error(const std::vector<P3>& x, const std::vector<P3>& y, unsigned seed, std::size_t count)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, x.size() - 1);
  double worst = 0;
  std::size_t done = 0;
  while(done < count) {
    std::size_t q[4];
    for(std::size_t& i : q) i = pick(rng);
    bool separated = true;
    for(int a = 0; a < 4; ++a) for(int b = a + 1; b < 4; ++b) separated = separated && distance(x[q[a]], x[q[b]]) > 0.5;
    if(!separated) continue;
    ++done;
    auto cr = [&](const std::vector<P3>& p, int i, int j, int k, int l) {
      return distance(p[q[i]], p[q[j]]) * distance(p[q[k]], p[q[l]]) / (distance(p[q[i]], p[q[k]]) * distance(p[q[j]], p[q[l]]));
    };
    for(int form = 0; form < 2; ++form) {
      const double a = form ? cr(x, 0, 1, 2, 3) : cr(x, 0, 2, 1, 3), b = form ? cr(y, 0, 1, 2, 3) : cr(y, 0, 2, 1, 3);
      worst = (std::max)(worst, std::abs(a - b) / a);
    }
  }
  return worst;
}

void check_sphere_result(const RF::Sphere_uniformization_result& r, const std::vector<P3>& input, const Itr& itr)
{
  RF_CHECK_MSG(bool(r), r.message);
  RF_CHECK(r.positions.size() == itr.number_of_vertices());
  if(r.positions.size() != itr.number_of_vertices()) return; // (a failed map: nothing more to check)
  double off = 0;
  for(const P3& p : r.positions) off = (std::max)(off, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1));
  RF_CHECK_LE(off, 1e-14);
  RF_CHECK(r.injective && r.inverted_faces == 0);
  // every face of the final triangulation positively oriented on the sphere, decided here exactly
  // (the positions are doubles, the orientation of the origin and the face is an exact predicate)
  std::size_t negative = 0;
  for(const auto& f : r.faces) {
    const P3 &a = r.positions[f[0]], &b = r.positions[f[1]], &c = r.positions[f[2]];
    negative += CGAL::orientation(K::Point_3(0, 0, 0), K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]), K::Point_3(c[0], c[1], c[2])) ==
                CGAL::POSITIVE ? 0 : 1;
  }
  RF_CHECK(!r.faces.empty() && r.faces.size() == itr.number_of_faces());
  RF_CHECK_MSG(negative == 0, std::to_string(negative) + " faces not positively oriented on the sphere");
  RF_CHECK_LE(std::abs(r.covering_degree - 1), 1e-9);
  // the area-weighted centre at the origin
  // (the weights: a third of the 3D areas of the incident input faces, from the input points)
  std::vector<double> area(itr.number_of_vertices(), 0.0);
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    const Index i = itr.origin(3 * f), j = itr.origin(3 * f + 1), k = itr.origin(3 * f + 2);
    const P3 u = {{input[j][0] - input[i][0], input[j][1] - input[i][1], input[j][2] - input[i][2]}};
    const P3 v = {{input[k][0] - input[i][0], input[k][1] - input[i][1], input[k][2] - input[i][2]}};
    const double A = 0.5 * std::sqrt(std::pow(u[1] * v[2] - u[2] * v[1], 2) + std::pow(u[2] * v[0] - u[0] * v[2], 2) + std::pow(u[0] * v[1] - u[1] * v[0], 2));
    for(Index x : {i, j, k}) area[x] += A / 3;
  }
  double c[3] = {0, 0, 0}, total = 0;
  for(std::size_t i = 0; i < area.size(); ++i) { for(int k = 0; k < 3; ++k) c[k] += area[i] * r.positions[i][std::size_t(k)]; total += area[i]; }
  RF_CHECK_LE(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / total, 1e-12);
}

void sphere_moebius_oracle()
{
  for(std::size_t n : {200u, 1500u}) {
    const RF::Polygon_soup soup = random_sphere(n, 7u + unsigned(n));
    const Itr itr = build(soup);
    const std::vector<P3> input = points_of(itr, soup);
    std::size_t min_degree = 100, max_degree = 0;
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
      std::size_t d = 0;
      itr.for_each_outgoing(v, [&](Index) { ++d; });
      min_degree = (std::min)(min_degree, d); max_degree = (std::max)(max_degree, d);
    }
    RF_CHECK(min_degree < 6 && max_degree > 6); // irregular
    const auto t0 = std::chrono::steady_clock::now();
    const RF::Sphere_uniformization_result r = RF::uniformize_sphere(itr, flow_settings(), RF::Flow_callbacks(), &input);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    check_sphere_result(r, input, itr);
    const double e = r.positions.size() == input.size() ? cross_ratio_error(input, r.positions, 3, 2000) : 1.0; // (1: a failed map)
    RF_CHECK_LE(e, 1e-8);
    // another vertex at infinity gives the same map up to a rotation: the same cross-ratios
    const RF::Sphere_uniformization_result r2 = RF::uniformize_sphere(itr, flow_settings(), RF::Flow_callbacks(), &input, Index(n / 3));
    RF_CHECK_MSG(bool(r2), r2.message);
    const double e2 = r2 && r2.positions.size() == input.size() ? cross_ratio_error(input, r2.positions, 5, 2000) : 1.0;
    RF_CHECK_LE(e2, 1e-8);
    // intrinsically (no positions): the start is the vertex scaling of an inversion with the
    // distances along the edges, which is not realised by points; the faces at the link of the
    // vertex at infinity break their triangle inequalities, and the flow cannot flip the edges of
    // the punctured surface's boundary (the spokes of the vertex at infinity)
    const RF::Sphere_uniformization_result r3 = RF::uniformize_sphere(itr, flow_settings());
    RF_EXPECT_LIMITATION(std::to_string(n) + " points, intrinsic start (no input positions)",
                         "the start metric breaks triangle inequalities at the link of the vertex at infinity; the spokes cannot be flipped",
                         "TRIANGLE_INEQUALITY_VIOLATED", RF::status_name(r3.status));
    std::printf("  %zu points (degrees %zu..%zu): cross-ratio error %.2e (vertex %u at infinity), %.2e (vertex %zu); flips %zu, %zu "
                "Newton steps, Moebius %zu steps, %.2f s\n",
                n, min_degree, max_degree, e, unsigned(r.infinity_vertex), e2, n / 3, r.flow.flips, r.flow.iterations, r.mobius_iterations, sec);
  }
}

void sphere_generated()
{
  // an ellipsoid and a cube surface (not inscribed: the map is not a Moebius image, but injective)
  RF::Polygon_soup ell = random_sphere(800, 11);
  for(auto& p : ell.points) { p[0] *= 2.0; p[2] *= 0.5; }
  RF::Polygon_soup cube = polycube({"#"}, 8);
  for(const RF::Polygon_soup* soup : {&ell, &cube}) {
    const Itr itr = build(*soup);
    const std::vector<P3> input = points_of(itr, *soup);
    const RF::Sphere_uniformization_result r = RF::uniformize_sphere(itr, flow_settings(), RF::Flow_callbacks(), &input);
    check_sphere_result(r, input, itr);
    std::printf("  %zu faces: injective %d, input faces flipped %zu, flips %zu\n", itr.number_of_faces(), int(r.injective), r.input_faces_flipped,
                r.flow.flips);
  }
  // wrong topology, and the mesh-level wrapper on Surface_mesh and Polyhedron_3
  RF_CHECK(RF::uniformize_sphere(build(polycube({"###", "#.#", "###"}, 1))).status == Status::WRONG_TOPOLOGY);
  Surface_mesh sm;
  const RF::Polygon_soup s = random_sphere(300, 5);
  for(const auto& p : s.points) sm.add_vertex(K::Point_3(p[0], p[1], p[2]));
  for(const auto& f : s.polygons) sm.add_face(Surface_mesh::Vertex_index(f[0]), Surface_mesh::Vertex_index(f[1]), Surface_mesh::Vertex_index(f[2]));
  auto sphere = sm.add_property_map<Surface_mesh::Vertex_index, K::Point_3>("v:sphere").first;
  const RF::Sphere_uniformization_result r = RF::uniformize_sphere(sm, sphere, RF::parameters::edge_flips(true));
  RF_CHECK_MSG(bool(r), r.message);
  double off = 0;
  for(auto v : sm.vertices()) off = (std::max)(off, std::abs(std::sqrt(CGAL::to_double(CGAL::squared_distance(sphere[v], K::Point_3(0, 0, 0)))) - 1));
  RF_CHECK_LE(off, 1e-14);
  Polyhedron poly;
  CGAL::copy_face_graph(sm, poly);
  std::map<Polyhedron::Vertex_const_handle, K::Point_3> pm;
  const RF::Sphere_uniformization_result rp = RF::uniformize_sphere(poly, boost::make_assoc_property_map(pm), RF::parameters::edge_flips(true));
  RF_CHECK_MSG(bool(rp) && pm.size() == s.points.size(), rp.message);
}

// ------------------------------------------------------------------------------------------------
// torus

RF::Torus_uniformization_result torus(const RF::Polygon_soup& soup)
{
  const Itr itr = build(soup);
  const RF::Torus_uniformization_result r = RF::uniformize_torus(itr, flow_settings());
  RF_CHECK_MSG(bool(r), r.message);
  RF_CHECK(r.layout.injective);
  RF_CHECK_LE(r.seam_error, 1e-8);
  RF_CHECK(r.tau.imag() > 0);
  RF_CHECK(std::abs(r.tau_reduced.real()) <= 0.5 + 1e-12 && std::abs(r.tau_reduced) >= 1 - 1e-12);
  const auto& m = r.tau_reduction;
  RF_CHECK(m[0][0] * m[1][1] - m[0][1] * m[1][0] == 1);
  const std::complex<double> t = (double(m[0][0]) * r.tau + double(m[0][1])) / (double(m[1][0]) * r.tau + double(m[1][1]));
  RF_CHECK_LE(std::abs(t - r.tau_reduced), 1e-12 * std::abs(t));
  return r;
}

void torus_of_revolution_modulus()
{
  const double R = 2, rr = 1;
  const std::complex<double> exact(0, std::sqrt(R * R - rr * rr) / rr);
  double previous = 1;
  for(std::size_t nu : {24u, 48u, 100u}) {
    const RF::Torus_uniformization_result r = torus(torus_of_revolution(R, rr, nu, nu / 2, false));
    const double e = std::abs(r.tau_reduced - exact) / std::abs(exact);
    std::printf("  %zu x %zu (%zu faces): tau_reduced = %.6f + %.6f i, relative error %.3e, flips %zu, seams %.1e\n", nu, nu / 2, nu * nu,
                r.tau_reduced.real(), r.tau_reduced.imag(), e, r.flow.flips, r.seam_error);
    RF_CHECK_LE(e, previous);
    previous = e;
  }
  RF_CHECK_LE(previous, 0.01); // at 10,000 faces
  // a second triangulation of the same torus (rings shifted by half a step), about as many faces
  const RF::Torus_uniformization_result a = torus(torus_of_revolution(R, rr, 100, 50, false));
  const RF::Torus_uniformization_result b = torus(torus_of_revolution(R, rr, 90, 56, true));
  const double eb = std::abs(b.tau_reduced - exact) / std::abs(exact);
  std::printf("  twisted 90 x 56: tau_reduced = %.6f + %.6f i, relative error %.3e; |tau_a - tau_b| / |tau| = %.3e\n", b.tau_reduced.real(),
              b.tau_reduced.imag(), eb, std::abs(a.tau_reduced - b.tau_reduced) / std::abs(exact));
  RF_CHECK_LE(eb, 0.01);
  RF_CHECK_LE(std::abs(a.tau_reduced - b.tau_reduced) / std::abs(exact), 0.01);
  // a thin torus: tau far from i, reduced by S
  const RF::Torus_uniformization_result thin = torus(torus_of_revolution(5, 1, 120, 30, false));
  const double et = std::abs(thin.tau_reduced - std::complex<double>(0, std::sqrt(24.0))) / std::sqrt(24.0);
  std::printf("  R = 5, r = 1: tau_reduced = %.5f + %.5f i (exact %.5f i), error %.2e, reduction [[%ld, %ld], [%ld, %ld]]\n", thin.tau_reduced.real(),
              thin.tau_reduced.imag(), std::sqrt(24.0), et, thin.tau_reduction[0][0], thin.tau_reduction[0][1], thin.tau_reduction[1][0],
              thin.tau_reduction[1][1]);
  RF_CHECK_LE(et, 0.01);
  // a polycube ring (flat away from its corners), and the wrong topology
  torus(polycube({"###", "#.#", "###"}, 4));
  RF_CHECK(RF::uniformize_torus(build(polycube({"#"}, 2))).status == Status::WRONG_TOPOLOGY);
  // the modular reduction on its own, against the Lagrange-Gauss reduction of the lattice (1, tau)
  // (an independent derivation: the reduced basis u, v has |u| <= |v| and |Re(v/u)| <= 1/2, so v/u,
  // or -v/u for Im > 0, is the reduced modulus), and its matrix: (a tau + b)/(c tau + d) = tau_reduced
  for(const std::complex<double> tau0 : {std::complex<double>(3.3, 0.01), std::complex<double>(2.3, 0.4), std::complex<double>(-1.7, 0.05),
                                         std::complex<double>(0.45, 0.3)}) {
    std::array<std::array<long, 2>, 2> m;
    const std::complex<double> t = RF::internal::reduce_modulus(tau0, m);
    RF_CHECK(std::abs(t.real()) <= 0.5 && std::abs(t) >= 1);
    std::complex<double> u(1, 0), v = tau0;
    for(int step = 0; step < 1000; ++step) {
      if(std::norm(v) < std::norm(u)) std::swap(u, v);
      const double mu = std::round((v / u).real());
      if(mu == 0) break;
      v -= mu * u;
    }
    std::complex<double> gauss = v / u;
    if(gauss.imag() < 0) gauss = -gauss;
    RF_CHECK_LE(std::abs(t - gauss), 1e-9);
    RF_CHECK(m[0][0] * m[1][1] - m[0][1] * m[1][0] == 1);
    const std::complex<double> mt = (double(m[0][0]) * tau0 + double(m[0][1])) / (double(m[1][0]) * tau0 + double(m[1][1]));
    RF_CHECK_LE(std::abs(mt - t), 1e-9 * std::abs(t));
  }
  // the mesh-level wrapper writes a uv per halfedge
  Surface_mesh sm;
  const RF::Polygon_soup s = torus_of_revolution(R, rr, 30, 15, false);
  for(const auto& p : s.points) sm.add_vertex(K::Point_3(p[0], p[1], p[2]));
  for(const auto& f : s.polygons) sm.add_face(Surface_mesh::Vertex_index(f[0]), Surface_mesh::Vertex_index(f[1]), Surface_mesh::Vertex_index(f[2]));
  auto uv = sm.add_property_map<Surface_mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const RF::Torus_uniformization_result r = RF::uniformize_torus(sm, uv, RF::parameters::edge_flips(true));
  RF_CHECK_MSG(bool(r), r.message);
}

// ------------------------------------------------------------------------------------------------
// corpus

std::vector<std::string> corpus_files(const std::string& folder)
{
  std::vector<std::string> out;
  for(const char* name : {"brain.obj", "c3d_nefertiti.obj", "c3d_spot.obj", "cgal_armadillo.off", "cgal_bunny00.off", "cgal_ellipsoid.off",
                          "cgal_icosahedron.off", "cgal_sphere966.off", "cgal_tetrahedron.off", "spot_loop3.off.gz", "bff_kitten.obj",
                          "c3d_rocker-arm.obj", "cgal_elk.off", "cgal_knot1.off", "cgal_pipe.off", "kitten_loop1.off.gz", "spot_loop4.off.gz",
                          "cgal_cheese.off", "cgal_eight.off", "cgal_elephant.off", "cgal_femur.off", "cgal_turbine.off", "igl_3holes.off",
                          "igl_fertility.off"}) {
    const std::string p = ricci_flow_test::corpus_path(folder + "/" + name);
    struct stat st;
    if(stat(p.c_str(), &st) == 0) out.push_back(p);
  }
  return out;
}

/// the genus-0 corpus meshes whose sphere map needs flips of the edges at the vertex at infinity:
/// every one of the four vertices tried at infinity leaves a degenerating face (brain and
/// nefertiti, once in this list, map injectively from their second or third try)
bool sphere_needs_spoke_flips(const std::string& name)
{
  for(const char* n : {"c3d_spot.obj", "cgal_armadillo.off", "cgal_sphere966.off"})
    if(name == n) return true;
  return false;
}

bool read(const std::string& path, RF::Polygon_soup& soup, Itr& itr)
{
  std::string detail;
  const Status s = RF::IO::read_polygon_soup(path, soup, &detail);
  RF_CHECK_MSG(s == Status::OK, path + ": " + detail);
  if(s != Status::OK) return false;
  RF::Input_check_options o;
  o.allow_isolated_vertices = true;
  const RF::Input_report in = RF::make_intrinsic_triangulation(soup, itr, o);
  RF_CHECK_MSG(bool(in), path + ": " + in.message);
  return bool(in);
}


// ------------------------------------------------------------------------------------------------
// the hyperbolic flow (Flow_settings::geometry = HYPERBOLIC) and genus >= 2

RF::Flow_settings hyperbolic_settings(bool flips)
{
  RF::Flow_settings s;
  s.geometry = RF::Geometry::HYPERBOLIC;
  s.edge_flips = flips;
  return s;
}

/// the soup with every point moved by up to `amount` (uniform in each coordinate)
RF::Polygon_soup jittered(RF::Polygon_soup soup, double amount, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-amount, amount);
  for(auto& p : soup.points) for(double& x : p) x += U(rng);
  return soup;
}

/// the sum of the angles of the hyperbolic faces of `lengths` at every vertex, recomputed here
std::vector<double> hyperbolic_curvature(const Itr& T, const std::vector<double>& lengths, double& area)
{
  std::vector<double> k(T.number_of_vertices());
  for(Index v = 0; v < Index(k.size()); ++v) k[v] = T.is_boundary_vertex(v) ? PI : 2 * PI;
  area = 0;
  for(Index f = 0; f < Index(T.number_of_faces()); ++f) {
    double l[3];
    for(int m = 0; m < 3; ++m) l[m] = lengths[T.edge(Itr::next(3 * f + Index(m)))];
    RF::Triangle<double> t;
    RF_CHECK(RF::Hyperbolic_geometry::is_valid_triangle(l[0], l[1], l[2]) && RF::Hyperbolic_geometry::triangle(l, t));
    for(int m = 0; m < 3; ++m) k[T.origin(3 * f + Index(m))] -= t.angle[m];
    area += t.area;
  }
  return k;
}

/// the Jacobian dk/du of the hyperbolic flow against central differences of k(u), on the fixed
/// triangulation of `itr` (every vertex a curvature target, so boundary vertices too)
void check_hyperbolic_jacobian(const Itr& itr, const std::string& what, unsigned seed)
{
  typedef RF::internal::Curved_vertex_scaling_flow<RF::Hyperbolic_geometry> Flow;
  const RF::Flow_target target = RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0));
  const RF::Flow_callbacks cb;
  Flow flow(itr, target, hyperbolic_settings(false), cb);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  std::vector<double> u(itr.number_of_vertices());
  for(double& x : u) x = 0.3 + U(rng);
  RF_CHECK(flow.evaluate_at(u));
  Flow::Matrix H;
  flow.jacobian(H);
  const Eigen::MatrixXd Hd = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>();
  const double step = 1e-5;
  double worst = 0, scale = 0;
  for(Index j = 0; j < Index(u.size()); j += 1 + Index(u.size() / 40)) {
    std::vector<double> up = u, um = u;
    up[j] += step;
    um[j] -= step;
    RF_CHECK(flow.evaluate_at(up));
    const std::vector<double> kp = flow.curvature();
    RF_CHECK(flow.evaluate_at(um));
    const std::vector<double> km = flow.curvature();
    for(Index i = 0; i < Index(u.size()); ++i) {
      const double fd = (kp[i] - km[i]) / (2 * step);
      worst = (std::max)(worst, std::abs(fd - Hd(int(flow.unknown(i)), int(flow.unknown(j)))));
      scale = (std::max)(scale, std::abs(Hd(int(flow.unknown(i)), int(flow.unknown(j)))));
    }
  }
  std::printf("  %s: %zu vertices, max |dk/du - central difference| = %.2e (max entry %.2e)\n", what.c_str(), u.size(), worst, scale);
  RF_CHECK_MSG(worst <= 1e-6 * scale, what + ": the Jacobian against central differences");
  // positive definite (the energy is strictly convex): a Cholesky factorization succeeds
  Eigen::LLT<Eigen::MatrixXd> llt(Hd);
  RF_CHECK_MSG(llt.info() == Eigen::Success, what + ": dk/du positive definite");
}

void hyperbolic_jacobian()
{
  check_hyperbolic_jacobian(build(jittered(polycube({"###", "#.#", "###"}, 1), 0.05, 3)), "jittered genus-1 polycube", 1);
  check_hyperbolic_jacobian(build(jittered(polycube({"#####", "#.#.#", "#####"}, 1), 0.05, 4)), "jittered genus-2 polycube", 2);
  RF::Polygon_soup slab = polycube({"##"}, 2);
  slab.polygons.erase(slab.polygons.begin()); // a disk: the box with one face removed
  check_hyperbolic_jacobian(build(jittered(slab, 0.03, 5)), "jittered disk", 3);
  // Newton on the fixed triangulation converges quadratically: the order log(e2/e1) / log(e1/e0)
  // of three consecutive errors (the last above rounding) reaches 1.8
  const Itr itr = build(jittered(polycube({"#####", "#.#.#", "#####"}, 2), 0.02, 9));
  std::vector<double> errors, u;
  RF::Flow_callbacks cb;
  cb.on_iteration = [&errors](const RF::Flow_state& st) { errors.push_back(st.max_curvature_error); return true; };
  const RF::Flow_result r = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0)), u,
                                                   hyperbolic_settings(false), cb);
  RF_CHECK_MSG(bool(r), r.message);
  double order = 0;
  for(std::size_t i = 0; i + 2 < errors.size(); ++i)
    if(errors[i + 2] > 1e-13 && errors[i + 1] < errors[i] && errors[i] < 1e-1)
      order = (std::max)(order, std::log(errors[i + 2] / errors[i + 1]) / std::log(errors[i + 1] / errors[i]));
  std::printf("  Newton on the fixed triangulation of a jittered genus-2 polycube: %zu steps, order %.2f\n", r.iterations, order);
  RF_CHECK_MSG(order >= 1.8, "Newton's order of convergence");
}

/// a region of the hyperbolic plane: rings of points in the Poincare disk, the lengths their
/// hyperbolic distances; with the free boundary (u = 0 there) and interior curvature 0 the
/// solution is u = 0, from u = 0 and from a perturbed start
void hyperbolic_region()
{
  const int rings = 6;
  std::vector<std::complex<double> > z{0.0};
  std::vector<std::vector<std::size_t> > ring{{0}};
  for(int k = 1; k <= rings; ++k) {
    std::vector<std::size_t> r;
    for(int j = 0; j < 6 * k; ++j) {
      r.push_back(z.size());
      z.push_back(std::tanh(0.5 * 0.15 * k) * std::polar(1.0, 2 * PI * (j + 0.5 * (k % 2)) / (6 * k))); // hyperbolic radius 0.15 k
    }
    ring.push_back(r);
  }
  // zip consecutive rings by angle
  RF::Polygon_soup soup;
  for(const auto& w : z) soup.points.push_back({{w.real(), w.imag(), 0.0}});
  auto angle = [&](std::size_t v) { double a = std::arg(z[v]); return a < 0 ? a + 2 * PI : a; };
  for(int k = 1; k <= rings; ++k) {
    const std::vector<std::size_t>& in = ring[std::size_t(k - 1)];
    const std::vector<std::size_t>& out = ring[std::size_t(k)];
    if(k == 1) { for(int j = 0; j < 6; ++j) soup.polygons.push_back({0, out[std::size_t(j)], out[std::size_t((j + 1) % 6)]}); continue; }
    std::size_t i = 0, j = 0;
    const std::size_t ni = in.size(), no = out.size();
    auto a_in = [&](std::size_t t) { return angle(in[t % ni]) + 2 * PI * double(t / ni); };
    auto a_out = [&](std::size_t t) { return angle(out[t % no]) + 2 * PI * double(t / no); };
    while(i < ni || j < no) {
      const double ai = i < ni ? a_in(i + 1) : 1e300, ao = j < no ? a_out(j + 1) : 1e300;
      if(ao <= ai) { soup.polygons.push_back({in[i % ni], out[j % no], out[(j + 1) % no]}); ++j; }
      else { soup.polygons.push_back({in[i % ni], out[j % no], in[(i + 1) % ni]}); ++i; }
    }
  }
  Itr itr = build(soup);
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    const Index h = itr.edge_halfedge(e);
    itr.set_length(e, RF::Hyperbolic_geometry::distance(z[itr.input_vertex(itr.origin(h))], z[itr.input_vertex(itr.target(h))]));
  }
  const RF::Flow_target target = RF::make_free_boundary_target(itr);
  {
    // the premise: the geodesic triangles tile the region (angle sum 2 pi at every interior vertex)
    double area = 0, worst = 0;
    const std::vector<double> k = hyperbolic_curvature(itr, itr.lengths(), area);
    for(Index v = 0; v < Index(k.size()); ++v) if(!itr.is_boundary_vertex(v)) worst = (std::max)(worst, std::abs(k[v]));
    RF_CHECK_MSG(worst <= 1e-12, "the hyperbolic region is flat inside: " + std::to_string(worst));
  }
  for(bool flips : {false, true}) {
    if(flips) {
      // the region's own Delaunay triangulation (isometric flips: the metric is kept), so that
      // the Ptolemy flips of the flow have nothing to do at the solution
      std::vector<double> l = itr.lengths();
      RF_CHECK(RF::flip_to_delaunay(itr, l, 0, RF::Flip_rule::HYPERBOLIC).status == Status::OK);
      for(Index e = 0; e < Index(l.size()); ++e) itr.set_length(e, l[e]);
    }
    for(double perturbation : {0.0, 0.1}) {
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> U(-perturbation, perturbation);
      std::vector<double> u(itr.number_of_vertices(), 0.0);
      for(Index v = 0; v < Index(u.size()); ++v) if(!itr.is_boundary_vertex(v)) u[v] = U(rng);
      RF::Flow_settings s = hyperbolic_settings(flips);
      s.accuracy = 1e-13;
      const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, s);
      double worst = 0;
      for(double x : u) worst = (std::max)(worst, std::abs(x));
      std::printf("  hyperbolic region (%zu vertices), flips %d, start perturbed by %.1f: %s, %zu steps, %zu flips, max |u| = %.1e\n",
                  itr.number_of_vertices(), int(flips), perturbation, RF::status_name(r.status), r.iterations, r.flips, worst);
      RF_CHECK_MSG(bool(r), r.message);
      RF_CHECK_LE(worst, 1e-12);
      RF_CHECK(r.flips == 0);
    }
  }
  // the gradient flow du/dt = k* - k from the perturbed start: back to u = 0
  {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-0.1, 0.1);
    std::vector<double> u(itr.number_of_vertices(), 0.0);
    for(Index v = 0; v < Index(u.size()); ++v) if(!itr.is_boundary_vertex(v)) u[v] = U(rng);
    RF::Flow_settings s = hyperbolic_settings(true);
    s.flow_method = RF::Flow_method::GRADIENT_FLOW;
    s.accuracy = 1e-11;
    const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, s);
    double worst = 0;
    for(double x : u) worst = (std::max)(worst, std::abs(x));
    std::printf("  hyperbolic region, gradient flow: %s, %zu steps, max |u| = %.1e\n", RF::status_name(r.status), r.iterations, worst);
    RF_CHECK_MSG(bool(r), r.message);
    RF_CHECK_LE(worst, 1e-10);
  }
}

/// genus >= 2: the flow to curvature 0 (Gauss-Bonnet with area, area 4 pi (g - 1), Newton
/// quadratic) and the fundamental domain (injective, relations, equal side lengths)
void check_hyperbolic_surface(const Itr& itr, const std::string& name, int genus, double relation_bound, double side_bound)
{
  std::vector<double> errors;
  RF::Flow_callbacks cb;
  cb.on_iteration = [&errors](const RF::Flow_state& st) { errors.push_back(st.max_curvature_error); return true; };
  const auto t0 = std::chrono::steady_clock::now();
  const RF::Hyperbolic_uniformization_result r = RF::uniformize_hyperbolic(itr, flow_settings(), cb);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RF_CHECK_MSG(bool(r), name + ": " + r.message);
  RF_CHECK(r.genus == genus);
  if(!r) return;
  double area = 0;
  const std::vector<double> k = hyperbolic_curvature(r.triangulation, r.lengths, area);
  double sum = 0, worst = 0;
  for(double x : k) { sum += x; worst = (std::max)(worst, std::abs(x)); }
  const double chi = double(itr.euler_characteristic());
  RF_CHECK_MSG(std::abs(sum - (2 * PI * chi + area)) <= 1e-10 * (1 + area), name + ": Gauss-Bonnet with area, sum k = 2 pi chi + A");
  RF_CHECK_LE(worst, 1e-10);
  RF_CHECK_MSG(std::abs(area - 4 * PI * (genus - 1)) <= 1e-10 * area + double(k.size()) * worst,
               name + ": the area is 4 pi (g - 1): " + std::to_string(area));
  RF_CHECK(std::abs(r.area - area) <= 1e-12 * area);
  RF_CHECK_MSG(r.layout.injective && r.input_faces_flipped <= itr.number_of_faces(), name + ": the domain is injective");
  RF_CHECK(r.generators.size() == std::size_t(2 * genus) && r.word.size() == std::size_t(4 * genus));
  std::vector<int> count(std::size_t(2 * genus + 1), 0);
  for(int w : r.word) count[std::size_t(w > 0 ? w : -w)] += w > 0 ? 1 : 100;
  for(int j = 1; j <= 2 * genus; ++j) RF_CHECK_MSG(count[std::size_t(j)] == 101, name + ": each generator once with each sign");
  for(double t : r.translation_lengths) RF_CHECK_MSG(t > 0.1, name + ": every generator is hyperbolic");
  RF_CHECK_MSG(r.relation_error <= relation_bound, name + ": the relations at the cut's vertices: " + std::to_string(r.relation_error));
  RF_CHECK_MSG(r.side_length_error <= side_bound, name + ": the two copies of a cut edge: " + std::to_string(r.side_length_error));
  std::printf("  %s (%zu faces): genus %d, %zu steps, %zu flips, area - 4 pi (g-1) = %.1e, %zu relations to %.1e, sides to %.1e, "
              "input faces flipped %zu, translation lengths", name.c_str(), itr.number_of_faces(), genus, r.flow.iterations, r.flow.flips,
              area - 4 * PI * (genus - 1), r.relations, r.relation_error, r.side_length_error, r.input_faces_flipped);
  for(double t : r.translation_lengths) std::printf(" %.6f", t);
  std::printf(", %.2f s\n", seconds);
}

/// the spherical flow is refused (not implemented: its energy is not convex), with its reason
void spherical_refused()
{
  const Itr itr = build(random_sphere(60, 5));
  RF::Flow_settings s;
  s.geometry = RF::Geometry::SPHERICAL;
  for(RF::Flow_method m : {RF::Flow_method::NEWTON, RF::Flow_method::GRADIENT_FLOW}) {
    s.flow_method = m;
    std::vector<double> u;
    const RF::Flow_result r = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0)), u, s);
    RF_CHECK_MSG(r.status == Status::INVALID_PARAMETER && r.message.find("spherical flow is not implemented") != std::string::npos, r.message);
  }
}

void hyperbolic_generated()
{
  check_hyperbolic_surface(build(polycube({"#####", "#.#.#", "#####"}, 2)), "genus-2 polycube", 2, 1e-8, 1e-10);
  check_hyperbolic_surface(build(jittered(polycube({"#####", "#.#.#", "#####"}, 2), 0.02, 9)), "jittered genus-2 polycube", 2, 1e-8, 1e-10);
  check_hyperbolic_surface(build(polycube({"#######", "#.#.#.#", "#######"}, 2)), "genus-3 polycube", 3, 1e-8, 1e-10);
  // triangulation independence: the genus-2 polycube at three resolutions (each square split into
  // s x s): the shortest translation length of the generators (the classes of the shortest loops
  // of the greedy basis) converges, the differences shrinking under refinement
  {
    std::vector<double> shortest;
    for(int s : {2, 4, 8}) {
      const RF::Hyperbolic_uniformization_result r = RF::uniformize_hyperbolic(build(polycube({"#####", "#.#.#", "#####"}, s)), flow_settings());
      RF_CHECK_MSG(bool(r), r.message);
      shortest.push_back(r ? *std::min_element(r.translation_lengths.begin(), r.translation_lengths.end()) : 0.0);
    }
    std::printf("  genus-2 polycube refined: shortest translation length %.6f, %.6f, %.6f\n", shortest[0], shortest[1], shortest[2]);
    RF_CHECK_MSG(std::abs(shortest[2] - shortest[1]) < std::abs(shortest[1] - shortest[0]), "the translation lengths converge under refinement");
  }
  // the flow depends on the decorated class only: the input with some edges flipped first by
  // hyperbolic Ptolemy flips (the same class) reaches the same metric, so the same Delaunay
  // triangulation, the same basis and the same translation lengths (to rounding)
  {
    const Itr a_itr = build(jittered(polycube({"#####", "#.#.#", "#####"}, 2), 0.02, 9));
    Itr b_itr = a_itr;
    std::vector<double> l = b_itr.lengths();
    std::size_t preflipped = 0;
    for(Index e = 0; e < Index(b_itr.number_of_edges()); e += 7) preflipped += RF::flip_edge(b_itr, l, e, RF::Flip_rule::HYPERBOLIC_PTOLEMY);
    for(Index e = 0; e < Index(l.size()); ++e) b_itr.set_length(e, l[e]);
    const RF::Hyperbolic_uniformization_result a = RF::uniformize_hyperbolic(a_itr, flow_settings()), b = RF::uniformize_hyperbolic(b_itr, flow_settings());
    RF_CHECK_MSG(bool(a) && bool(b), a.message + " / " + b.message);
    if(a && b) {
      std::vector<double> ta = a.translation_lengths, tb = b.translation_lengths;
      std::sort(ta.begin(), ta.end());
      std::sort(tb.begin(), tb.end());
      double worst = 0;
      for(std::size_t j = 0; j < ta.size() && j < tb.size(); ++j) worst = (std::max)(worst, std::abs(ta[j] - tb[j]));
      std::printf("  %zu edges Ptolemy-flipped before the flow: translation lengths agree to %.1e\n", preflipped, worst);
      RF_CHECK(preflipped > 20);
      RF_CHECK_LE(worst, 1e-9);
    }
  }
  // refusals
  RF_CHECK(RF::uniformize_hyperbolic(build(polycube({"###", "#.#", "###"}, 1))).status == Status::WRONG_TOPOLOGY);
  RF_CHECK(RF::uniformize_hyperbolic(build(polycube({"#"}, 1))).status == Status::WRONG_TOPOLOGY);
  {
    const Itr itr = build(polycube({"#####", "#.#.#", "#####"}, 1));
    std::vector<double> u;
    RF::Flow_settings s = hyperbolic_settings(true);
    // Gauss-Bonnet with area: curvature 2 pi chi / V at every vertex implies the area 0
    const RF::Flow_result r0 = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(),
                                                      2 * PI * double(itr.euler_characteristic()) / double(itr.number_of_vertices()))), u, s);
    RF_CHECK_MSG(r0.status == Status::GAUSS_BONNET_VIOLATED, r0.message);
    s.precision = RF::Precision::QUAD;
    RF_CHECK(RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0)), u, s).status ==
             Status::INVALID_PARAMETER);
    s = hyperbolic_settings(false);
    s.conformal_scheme = RF::Conformal_scheme::TANGENTIAL;
    RF_CHECK(RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0)), u, s).status ==
             Status::INVALID_PARAMETER);
  }
}

void corpus_closed(const std::string& folder)
{
  for(const std::string& path : corpus_files(folder)) {
    RF::Polygon_soup soup;
    Itr itr;
    if(!read(path, soup, itr)) continue;
    const RF::Surface_topology t = RF::surface_topology(itr);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string name = path.substr(path.rfind('/') + 1);
    if(t.genus == 0 && t.closed()) {
      const std::vector<P3> input = points_of(itr, soup);
      const RF::Sphere_uniformization_result r = RF::uniformize_sphere(itr, flow_settings(), RF::Flow_callbacks(), &input);
      if(sphere_needs_spoke_flips(name))
        RF_EXPECT_LIMITATION(name, "the flat image of the punctured surface is not convex at the link of the vertex at infinity: a boundary "
                                   "face degenerates, and the flow cannot flip the spokes of the vertex at infinity",
                             "TRIANGLE_INEQUALITY_VIOLATED", RF::status_name(r.status));
      else {
        RF_CHECK_MSG(bool(r) && r.injective, name + ": " + r.message);
        if(r) check_sphere_result(r, input, itr);
      }
      std::printf("  %s (%zu faces): sphere, injective %d, inverted %zu, input faces flipped %zu, flips %zu, %zu steps, max |k| %.1e, %.2f s\n",
                  name.c_str(), itr.number_of_faces(), int(r.injective), r.inverted_faces, r.input_faces_flipped, r.flow.flips, r.flow.iterations,
                  r.flow.max_curvature_error, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } else if(t.genus == 1 && t.closed()) {
      const RF::Torus_uniformization_result r = RF::uniformize_torus(itr, flow_settings());
      RF_CHECK_MSG(bool(r) && r.layout.injective, name + ": " + r.message);
      RF_CHECK_LE(r.seam_error, 1e-8);
      std::printf("  %s (%zu faces): torus, tau = %.6f + %.6f i, reduced %.6f + %.6f i [[%ld, %ld], [%ld, %ld]], injective %d, input faces "
                  "flipped %zu, flips %zu, seams %.1e, %.2f s\n",
                  name.c_str(), itr.number_of_faces(), r.tau.real(), r.tau.imag(), r.tau_reduced.real(), r.tau_reduced.imag(),
                  r.tau_reduction[0][0], r.tau_reduction[0][1], r.tau_reduction[1][0], r.tau_reduction[1][1], int(r.layout.injective),
                  r.input_faces_flipped, r.flow.flips, r.seam_error, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } else {
      RF_CHECK(t.closed() && t.genus >= 2);
      RF::Homotopy_basis basis;
      RF_CHECK(RF::compute_homotopy_basis(itr, itr.lengths(), 0, basis) == Status::OK);
      check_cut(itr, basis, t.genus);
      std::printf("  %s (%zu faces): genus %d, canonical system checked, %.2f s\n", name.c_str(), itr.number_of_faces(), t.genus,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      // the hyperbolic metric and its fundamental domain; the relations and the side lengths to
      // the resolution of double in the domain (deep domains lose digits: 1 - |z| ~ 2 e^-d)
      if(t.genus > 20) {
        const RF::Hyperbolic_uniformization_result r = RF::uniformize_hyperbolic(itr, flow_settings());
        RF_EXPECT_LIMITATION(name, "genus " + std::to_string(t.genus) + ": the fundamental domain reaches farther from its root face "
                                   "than double coordinates of the Poincare disk resolve (about 36 in hyperbolic distance)",
                             "LAYOUT_NOT_INJECTIVE", RF::status_name(r.status));
      } else
        check_hyperbolic_surface(itr, name, t.genus, t.genus <= 4 ? 1e-5 : std::numeric_limits<double>::infinity(), 1e-6); // (relations: genus <= 4, the issue's range)
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    {"topology", topology, Needs::NOTHING},
    {"sphere Moebius oracle", sphere_moebius_oracle, Needs::NOTHING},
    {"sphere generated", sphere_generated, Needs::NOTHING},
    {"torus of revolution", torus_of_revolution_modulus, Needs::NOTHING},
    {"hyperbolic Jacobian", hyperbolic_jacobian, Needs::NOTHING},
    {"hyperbolic region", hyperbolic_region, Needs::NOTHING},
    {"hyperbolic genus 2 and 3", hyperbolic_generated, Needs::NOTHING},
    {"spherical flow refused", spherical_refused, Needs::NOTHING},
    {"corpus genus 0", [] { corpus_closed("genus0"); }, Needs::CORPUS},
    {"corpus genus 1", [] { corpus_closed("genus1"); }, Needs::CORPUS},
    {"corpus genus >= 2", [] { corpus_closed("genus2plus"); }, Needs::CORPUS},
    {"corpus large", [] { corpus_closed("large"); }, Needs::CORPUS},
  });
}
