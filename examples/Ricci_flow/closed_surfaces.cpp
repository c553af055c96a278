// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed surfaces: the topology tools, the sphere and the flat torus, on meshes built here as
// CGAL::Surface_mesh.
// - An ellipsoid (semi-axes 2, 1, 0.5; the convex hull of 1000 random points of the unit sphere,
//   stretched) is mapped onto the unit sphere by uniformize_sphere(): a vertex sent to infinity,
//   the rest flattened by vertex scaling, the inverse stereographic projection, the Moebius
//   normalisation (area-weighted centre at the origin) and the principal axes. The sphere
//   positions go to a vertex property map, and to sphere_map.obj.
// - A torus of revolution (R, r) = (3, 1) is uniformized by uniformize_torus(): the flat metric,
//   the greedy homotopy basis, the cut into a fundamental domain, the periods and tau, whose
//   exact value for a torus of revolution is i sqrt(R^2 - r^2) / r. The per-corner layout goes to a
//   halfedge property map, and to torus_map.obj (the fundamental domain as vt).
// - The same torus's topology: genus, the cut graph, the boundary word of the cut surface and the
//   canonical system a1 b1 a1^-1 b1^-1.
// - A double torus (the boundary of a 5 x 3 slab of cubes with two holes, each square in 2 x 2)
//   is uniformized by uniformize_hyperbolic(): the hyperbolic flow to curvature -1 (area 4 pi),
//   the fundamental domain in the Poincare disk, the side pairings of the four generators as
//   SU(1,1) matrices and their translation lengths; the domain goes to genus2_domain.obj (vt).
//
// Usage: closed_surfaces
// Output: sphere_map.obj, torus_map.obj and genus2_domain.obj in the current directory.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace RF = CGAL::Ricci_flow;

static const double PI = 3.14159265358979323846;

/// the convex hull of n random points of the unit sphere, scaled by (a, b, c)
Mesh ellipsoid(std::size_t n, double a, double b, double c)
{
  std::mt19937 rng(1);
  std::normal_distribution<double> N(0, 1);
  std::vector<Point_3> points;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = N(rng), y = N(rng), z = N(rng), s = std::sqrt(x * x + y * y + z * z);
    points.emplace_back(x / s, y / s, z / s);
  }
  Mesh m;
  CGAL::convex_hull_3(points.begin(), points.end(), m);
  for(Mesh::Vertex_index v : m.vertices()) {
    const Point_3& p = m.point(v);
    m.point(v) = Point_3(a * p.x(), b * p.y(), c * p.z());
  }
  return m;
}

/// a torus of revolution: nu steps around the axis, nv around the tube
Mesh torus(double R, double r, std::size_t nu, std::size_t nv)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const double a = 2 * PI * double(i) / double(nu), b = 2 * PI * double(j) / double(nv);
      v.push_back(m.add_vertex(Point_3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b))));
    }
  auto id = [&](std::size_t i, std::size_t j) { return v[(i % nu) * nv + (j % nv)]; };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

std::string letters(const std::vector<int>& word)
{
  std::string s;
  for(int x : word) s += (s.empty() ? "" : " ") + std::string(x > 0 ? "x" : "X") + std::to_string(std::abs(x));
  return s;
}

/// the boundary of a 5 x 3 slab of unit cubes with two holes, each square split into s x s
/// squares of two triangles: a double torus
RF::Polygon_soup double_torus(int s)
{
  const char* cells[3] = {"#####", "#.#.#", "#####"};
  RF::Polygon_soup soup;
  std::map<std::array<int, 3>, std::size_t> id;
  auto vertex = [&](const std::array<int, 3>& g) {
    const auto it = id.find(g);
    if(it != id.end()) return it->second;
    id[g] = soup.points.size();
    soup.points.push_back({{double(g[0]) / s, double(g[1]) / s, double(g[2]) / s}});
    return soup.points.size() - 1;
  };
  auto full = [&](int x, int y, int z) { return z == 0 && y >= 0 && y < 3 && x >= 0 && x < 5 && cells[y][x] == '#'; };
  for(int y = 0; y < 3; ++y)
    for(int x = 0; x < 5; ++x) {
      if(!full(x, y, 0)) continue;
      const int c[3] = {x, y, 0};
      for(int k = 0; k < 3; ++k)
        for(int sg = -1; sg <= 1; sg += 2) {
          int n[3] = {x, y, 0};
          n[k] += sg;
          if(full(n[0], n[1], n[2])) continue;
          const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
          for(int a = 0; a < s; ++a)
            for(int b = 0; b < s; ++b) {
              std::size_t q[4];
              const int d[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
              for(int m = 0; m < 4; ++m) {
                std::array<int, 3> g;
                g[std::size_t(k)] = (c[k] + (sg > 0 ? 1 : 0)) * s;
                g[std::size_t(k1)] = c[k1] * s + a + d[m][0];
                g[std::size_t(k2)] = c[k2] * s + b + d[m][1];
                q[m] = vertex(g);
              }
              if(sg < 0) std::swap(q[1], q[3]); // outwards
              soup.polygons.push_back({q[0], q[1], q[2]});
              soup.polygons.push_back({q[0], q[2], q[3]});
            }
        }
    }
  return soup;
}

int main()
{
  // ---- the sphere
  Mesh e = ellipsoid(1000, 2, 1, 0.5);
  RF::Surface_topology te;
  RF::surface_topology(e, te);
  std::printf("ellipsoid: %zu vertices, %zu faces, Euler characteristic %ld, genus %d\n", te.vertices, te.faces, te.euler_characteristic,
              te.genus);
  Mesh::Property_map<Mesh::Vertex_index, Point_3> sphere = e.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
  const RF::Sphere_uniformization_result rs = RF::uniformize_sphere(e, sphere, RF::parameters::edge_flips(true));
  if(!rs) {
    std::fprintf(stderr, "uniformize_sphere: %s\n", rs.message.c_str());
    return 1;
  }
  std::printf("  onto the unit sphere: %zu Newton steps, %zu flips, %zu faces inverted, covering degree %.12f, |centre| %.1e\n",
              rs.flow.iterations, rs.flow.flips, rs.inverted_faces, rs.covering_degree, rs.mobius_residual);
  {
    std::vector<std::array<double, 3> > points;
    std::vector<std::array<std::size_t, 3> > faces;
    for(Mesh::Vertex_index v : e.vertices()) points.push_back({{sphere[v].x(), sphere[v].y(), sphere[v].z()}});
    for(Mesh::Face_index f : e.faces()) {
      std::array<std::size_t, 3> t;
      std::size_t k = 0;
      for(Mesh::Vertex_index v : CGAL::vertices_around_face(e.halfedge(f), e)) t[k++] = std::size_t(v);
      faces.push_back(t);
    }
    const std::vector<std::array<double, 2> > no_uvs;
    const std::vector<std::array<std::size_t, 3> > no_uv_faces;
    if(RF::IO::write_textured_obj("sphere_map.obj", points, faces, no_uvs, no_uv_faces, "the ellipsoid mapped onto the unit sphere") ==
       RF::Status::OK)
      std::printf("  wrote sphere_map.obj\n");
  }

  // ---- the flat torus
  const double R = 3, r = 1;
  Mesh t = torus(R, r, 120, 40);
  RF::Surface_topology tt;
  RF::surface_topology(t, tt);
  std::printf("torus (R = %g, r = %g): %zu faces, genus %d\n", R, r, tt.faces, tt.genus);
  Mesh::Property_map<Mesh::Halfedge_index, Point_2> uv = t.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  const RF::Torus_uniformization_result rt = RF::uniformize_torus(t, uv, RF::parameters::edge_flips(true));
  if(!rt) {
    std::fprintf(stderr, "uniformize_torus: %s\n", rt.message.c_str());
    return 1;
  }
  const std::complex<double> exact(0, std::sqrt(R * R - r * r) / r);
  std::printf("  periods (%.6f, %.6f), (%.6f, %.6f); tau = %.6f + %.6f i\n", rt.periods[0].real(), rt.periods[0].imag(), rt.periods[1].real(),
              rt.periods[1].imag(), rt.tau.real(), rt.tau.imag());
  std::printf("  tau reduced = %.6f + %.6f i by [[%ld, %ld], [%ld, %ld]]; exact i sqrt(R^2 - r^2) / r = %.6f i, relative error %.1e\n",
              rt.tau_reduced.real(), rt.tau_reduced.imag(), rt.tau_reduction[0][0], rt.tau_reduction[0][1], rt.tau_reduction[1][0],
              rt.tau_reduction[1][1], exact.imag(), std::abs(rt.tau_reduced - exact) / std::abs(exact));
  std::printf("  seams match up to the periods to %.1e; %zu input faces not positively oriented in the layout\n", rt.seam_error,
              rt.input_faces_flipped);
  {
    // the input positions as v, the fundamental domain as vt (uv[h]: the corner at target(h) in face(h))
    std::vector<std::array<double, 3> > points;
    for(Mesh::Vertex_index v : t.vertices()) points.push_back({{t.point(v).x(), t.point(v).y(), t.point(v).z()}});
    std::vector<std::array<double, 2> > corners;
    std::vector<std::array<std::size_t, 3> > faces, corner_index;
    for(Mesh::Face_index f : t.faces()) {
      std::array<std::size_t, 3> a, c;
      std::size_t k = 0;
      for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(t.halfedge(f), t)) {
        a[k] = std::size_t(t.target(h));
        c[k++] = corners.size();
        corners.push_back({{uv[h].x(), uv[h].y()}});
      }
      faces.push_back(a);
      corner_index.push_back(c);
    }
    if(RF::IO::write_textured_obj("torus_map.obj", points, faces, corners, corner_index, "a fundamental domain of the flat torus") ==
       RF::Status::OK)
      std::printf("  wrote torus_map.obj\n");
  }

  // ---- the torus's topology: the cut graph, its boundary word, the canonical system
  RF::Intrinsic_triangulation itr;
  RF::Mesh_correspondence<Mesh> correspondence;
  if(!RF::make_intrinsic_triangulation(t, itr, correspondence)) return 1;
  RF::Homotopy_basis basis;
  RF::compute_homotopy_basis(itr, itr.lengths(), 0, basis);
  RF::Cut_surface cut;
  RF::cut_surface_open(itr, basis.cut, cut);
  const RF::Surface_topology tc = RF::surface_topology(cut.triangulation);
  RF::Canonical_system canon;
  RF::compute_canonical_system(itr, basis, canon);
  std::printf("  homotopy basis: %zu loops of lengths %.4f, %.4f; the cut surface: Euler characteristic %ld, %zu boundary loop\n",
              basis.generator.size(), basis.loop_length[0], basis.loop_length[1], tc.euler_characteristic, tc.boundary_loops);
  std::printf("  boundary word %s; canonical a1 = %s, b1 = %s\n", letters(canon.schema).c_str(), letters(canon.words[0]).c_str(),
              letters(canon.words[1]).c_str());

  // ---- genus 2: the hyperbolic metric and its fundamental domain in the Poincare disk
  const RF::Polygon_soup slab = double_torus(2);
  RF::Intrinsic_triangulation g2;
  const RF::Input_report in2 = RF::make_intrinsic_triangulation(slab, g2);
  if(!in2) { std::fprintf(stderr, "double torus: %s\n", in2.message.c_str()); return 1; }
  RF::Flow_settings settings;
  settings.edge_flips = true;
  const RF::Hyperbolic_uniformization_result h = RF::uniformize_hyperbolic(g2, settings);
  if(!h) { std::fprintf(stderr, "uniformize_hyperbolic: %s\n", h.message.c_str()); return 1; }
  std::printf("double torus: %zu faces, genus %d: %zu Newton steps, %zu flips, area %.12f (4 pi = %.12f)\n", g2.number_of_faces(), h.genus,
              h.flow.iterations, h.flow.flips, h.area, 4 * 3.14159265358979323846);
  std::printf("  boundary word %s; relations at %zu cut vertices to %.1e, cut edges' copies equal to %.1e\n", letters(h.word).c_str(),
              h.relations, h.relation_error, h.side_length_error);
  for(std::size_t j = 0; j < h.generators.size(); ++j) {
    const RF::Disk_isometry& m = h.generators[j].isometry;
    std::printf("  x%zu: a = %.6f%+.6fi, b = %.6f%+.6fi, translation length %.6f\n", j + 1, m.a.real(), m.a.imag(), m.b.real(), m.b.imag(),
                h.translation_lengths[j]);
  }
  {
    std::vector<std::array<std::size_t, 3> > faces(slab.polygons.size()), corner_index(slab.polygons.size());
    std::vector<std::array<double, 2> > corners(h.input_corner_z.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int k = 0; k < 3; ++k) faces[f][std::size_t(k)] = slab.polygons[f][std::size_t(k)];
    for(std::size_t f = 0; f < g2.number_of_faces(); ++f)
      for(int k = 0; k < 3; ++k) corner_index[g2.input_face(RF::Intrinsic_triangulation::Index(f))][std::size_t(k)] = 3 * f + std::size_t(k);
    for(std::size_t c = 0; c < corners.size(); ++c) corners[c] = {{h.input_corner_z[c].real(), h.input_corner_z[c].imag()}};
    if(RF::IO::write_textured_obj("genus2_domain.obj", slab.points, faces, corners, corner_index,
                                  "a fundamental domain of the double torus in the Poincare disk") == RF::Status::OK)
      std::printf("  wrote genus2_domain.obj\n");
  }
  return 0;
}
