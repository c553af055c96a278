// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// make_disk_1m OUTDIR [--shared DIR] [--gz]
//
// Writes the two reproducible large disk meshes of the benchmark:
//
//   OUTDIR/face_loop2.off  the corpus disk DIR/meshes/disk/bff_face.obj (DIR defaults to ../shared)
//                          Loop-subdivided twice with CGAL::Subdivision_method_3::Loop_subdivision,
//                          which applies the boundary rules (edge point = midpoint, boundary vertex =
//                          (prev + 6 v + next) / 8), so the result is again a disk; 16 x 34,144 =
//                          546,304 faces.
//   OUTDIR/zz2_1m.off      a synthetic planar disk of 998,784 faces: the unit disk triangulated by
//                          408 concentric rings (ring k has 6k vertices, a random phase, per-vertex
//                          angular jitter of +-0.15 spacing and radial jitter of +-0.1 ring spacing;
//                          boundary vertices exactly on the unit circle, unevenly spaced; angles
//                          about 21..133 degrees), consecutive rings zipped by angle, then every vertex moved by
//                          f(z) = z + z^2/4 (conformal and injective on the closed unit disk, since
//                          f(z) - f(w) = (z - w)(1 + (z + w)/4) and |z + w| / 4 <= 1/2), height 0.
//                          The domain f(D) is not symmetric. Its exact Riemann map onto the unit
//                          disk is f^{-1} followed by the normalisation (the disk automorphism that
//                          sends the chosen centre vertex to 0, then the rotation that puts the
//                          anchor boundary vertex at angle 0); vertex 0 is the origin, f(0) = 0,
//                          so with centre vertex 0 the normalisation is a rotation only.
//
// With --gz the files are written gzip-compressed as .off.gz (needs zlib). The random numbers come
// from std::mt19937_64 with a fixed seed mapped to [0,1) by hand, so the output is identical on
// every platform. Prints vertex and face counts and the topology checks (a valid Surface_mesh, one
// boundary loop, Euler characteristic 1, no face of negative orientation in the plane for zz2_1m);
// exits with status 1 if a check fails.

#include <CLI/CLI.hpp>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <sys/stat.h>
#include <vector>

#ifndef CGAL_RICCI_FLOW_NO_ZLIB
#include <zlib.h>
#endif

namespace RF = CGAL::Ricci_flow;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// A face-vertex mesh as written to OFF.
struct Face_list
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::uint32_t, 3> > faces;
};

// Writes OFF text, gzip-compressed when `gz`; returns false on an I/O error.
bool write_off(const std::string& path, const Face_list& m, bool gz)
{
  std::string buf;
  buf.reserve(1 << 22);
  char line[128];
  bool ok = true;
#ifndef CGAL_RICCI_FLOW_NO_ZLIB
  gzFile zf = nullptr;
#endif
  std::FILE* f = nullptr;
  if(gz) {
#ifndef CGAL_RICCI_FLOW_NO_ZLIB
    zf = gzopen(path.c_str(), "wb6");
    if(zf == nullptr) return false;
#else
    std::cerr << "this build has no zlib: cannot write " << path << "\n";
    return false;
#endif
  } else {
    f = std::fopen(path.c_str(), "wb");
    if(f == nullptr) return false;
  }
  auto flush = [&]() {
    if(buf.empty()) return;
#ifndef CGAL_RICCI_FLOW_NO_ZLIB
    if(gz) ok = ok && gzwrite(zf, buf.data(), unsigned(buf.size())) == int(buf.size());
#endif
    if(!gz) ok = ok && std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
    buf.clear();
  };
  std::snprintf(line, sizeof line, "OFF\n%zu %zu 0\n", m.points.size(), m.faces.size());
  buf += line;
  for(const auto& p : m.points) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    buf += line;
    if(buf.size() > (1u << 22)) flush();
  }
  for(const auto& t : m.faces) {
    std::snprintf(line, sizeof line, "3 %u %u %u\n", unsigned(t[0]), unsigned(t[1]), unsigned(t[2]));
    buf += line;
    if(buf.size() > (1u << 22)) flush();
  }
  flush();
#ifndef CGAL_RICCI_FLOW_NO_ZLIB
  if(gz) ok = (gzclose(zf) == Z_OK) && ok;
#endif
  if(!gz) ok = (std::fclose(f) == 0) && ok;
  return ok;
}

// Builds a Surface_mesh and checks it is a valid triangulated disk: every face added (manifold),
// one boundary loop, Euler characteristic 1. Prints the findings.
bool check_disk(const std::string& name, const Face_list& fl)
{
  Mesh m;
  m.reserve(Mesh::size_type(fl.points.size()), Mesh::size_type(3 * fl.faces.size() / 2 + fl.points.size()),
            Mesh::size_type(fl.faces.size()));
  for(const auto& p : fl.points) m.add_vertex(K::Point_3(p[0], p[1], p[2]));
  std::size_t rejected = 0;
  for(const auto& t : fl.faces)
    if(m.add_face(Mesh::Vertex_index(t[0]), Mesh::Vertex_index(t[1]), Mesh::Vertex_index(t[2])) == Mesh::null_face())
      ++rejected;
  std::size_t loops = 0, isolated = 0;
  std::vector<char> seen(m.number_of_halfedges(), 0);
  for(Mesh::Halfedge_index h : m.halfedges()) {
    if(!m.is_border(h) || seen[std::size_t(h)]) continue;
    ++loops;
    Mesh::Halfedge_index g = h;
    do { seen[std::size_t(g)] = 1; g = m.next(g); } while(g != h);
  }
  for(Mesh::Vertex_index v : m.vertices())
    if(m.is_isolated(v)) ++isolated;
  const long long chi = (long long)(m.number_of_vertices() - isolated) - (long long)m.number_of_edges() + (long long)m.number_of_faces();
  const bool valid = m.is_valid(false);
  const bool ok = rejected == 0 && isolated == 0 && valid && loops == 1 && chi == 1;
  std::cout << name << ": " << m.number_of_vertices() << " vertices, " << m.number_of_faces() << " faces, "
            << m.number_of_edges() << " edges; boundary loops " << loops << ", Euler characteristic " << chi
            << ", rejected faces " << rejected << ", isolated vertices " << isolated << ", valid " << (valid ? "yes" : "no")
            << " -> " << (ok ? "disk OK" : "NOT A DISK") << "\n";
  return ok;
}

// (a) bff_face.obj, Loop-subdivided twice
bool make_face_loop2(const std::string& shared, Face_list& out)
{
  const std::string path = shared + "/meshes/disk/bff_face.obj";
  RF::Polygon_soup soup;
  std::string detail;
  if(RF::IO::read_polygon_soup(path, soup, &detail) != RF::Status::OK) {
    std::cerr << "cannot read " << path << ": " << detail << "\n";
    return false;
  }
  std::vector<K::Point_3> pts;
  pts.reserve(soup.points.size());
  for(const auto& p : soup.points) pts.emplace_back(p[0], p[1], p[2]);
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, soup.polygons, m);
  std::cout << "bff_face.obj: " << m.number_of_vertices() << " vertices, " << m.number_of_faces() << " faces\n";
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(2));
  // compact indices (the subdivision only adds elements, but be safe)
  if(m.has_garbage()) m.collect_garbage();
  out.points.clear();
  out.faces.clear();
  out.points.reserve(m.number_of_vertices());
  for(Mesh::Vertex_index v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    out.points.push_back({p.x(), p.y(), p.z()});
  }
  out.faces.reserve(m.number_of_faces());
  for(Mesh::Face_index f : m.faces()) {
    Mesh::Halfedge_index h = m.halfedge(f);
    out.faces.push_back({std::uint32_t(m.target(h)), std::uint32_t(m.target(m.next(h))),
                         std::uint32_t(m.target(m.next(m.next(h))))});
  }
  return true;
}

// (b) the synthetic disk: rings on the unit disk, zipped, mapped by f(z) = z + z^2/4
bool make_zz2(Face_list& out, std::size_t rings)
{
  const double pi = 3.14159265358979323846;
  const double angular_jitter = 0.3; // total width, in units of the ring's angular spacing
  const double radial_jitter = 0.2;  // total width, in units of the ring spacing 1/rings
  std::mt19937_64 rng(20260101u);
  auto uniform = [&rng]() { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }; // [0,1), portable
  out.points.clear();
  out.faces.clear();
  // ring k: first index, count, unwrapped angles
  std::vector<std::size_t> first(rings + 1), count(rings + 1);
  std::vector<double> angle;  // per vertex, in [phase, phase + 2 pi)
  out.points.push_back({0.0, 0.0, 0.0});
  angle.push_back(0.0);
  first[0] = 0;
  count[0] = 1;
  for(std::size_t k = 1; k <= rings; ++k) {
    const std::size_t n = 6 * k;
    const double spacing = 2 * pi / double(n);
    const double phase = spacing * uniform();
    first[k] = out.points.size();
    count[k] = n;
    for(std::size_t i = 0; i < n; ++i) {
      const double a = phase + spacing * (double(i) + angular_jitter * (uniform() - 0.5));
      const double r = (k == rings) ? 1.0 : (double(k) + radial_jitter * (uniform() - 0.5)) / double(rings);
      out.points.push_back({r * std::cos(a), r * std::sin(a), 0.0});
      angle.push_back(a);
    }
  }
  // centre fan
  for(std::size_t i = 0; i < 6; ++i)
    out.faces.push_back({0u, std::uint32_t(first[1] + i), std::uint32_t(first[1] + (i + 1) % 6)});
  // zip ring k-1 (inner) with ring k (outer) by angle, counterclockwise
  for(std::size_t k = 2; k <= rings; ++k) {
    const std::size_t na = count[k - 1], nb = count[k], fa = first[k - 1], fb = first[k];
    auto ang_a = [&](std::size_t i) { return angle[fa + i % na] + (i >= na ? 2 * pi : 0.0); };
    auto ang_b = [&](std::size_t j) { return angle[fb + j % nb] + (j >= nb ? 2 * pi : 0.0); };
    std::size_t i = 0, j = 0;
    while(i < na || j < nb) {
      const bool outer = (i == na) || (j < nb && ang_b(j + 1) < ang_a(i + 1));
      const std::uint32_t a = std::uint32_t(fa + i % na), b = std::uint32_t(fb + j % nb);
      if(outer) { out.faces.push_back({a, b, std::uint32_t(fb + (j + 1) % nb)}); ++j; }
      else      { out.faces.push_back({a, b, std::uint32_t(fa + (i + 1) % na)}); ++i; }
    }
  }
  // f(z) = z + z^2 / 4
  for(auto& p : out.points) {
    const double x = p[0], y = p[1];
    p[0] = x + 0.25 * (x * x - y * y);
    p[1] = y + 0.25 * (2 * x * y);
  }
  return true;
}

// number of faces of non-positive signed area in the xy plane; smallest and largest angle (degrees)
std::size_t non_positive_faces(const Face_list& m, double& min_angle, double& max_angle)
{
  std::size_t n = 0;
  min_angle = 180;
  max_angle = 0;
  for(const auto& t : m.faces) {
    const auto &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    if(!((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0)) ++n;
    for(int k = 0; k < 3; ++k) {
      const auto &p = m.points[t[k]], &q = m.points[t[(k + 1) % 3]], &r = m.points[t[(k + 2) % 3]];
      const double ux = q[0] - p[0], uy = q[1] - p[1], vx = r[0] - p[0], vy = r[1] - p[1];
      const double deg = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * (180.0 / 3.14159265358979323846);
      min_angle = std::min(min_angle, deg);
      max_angle = std::max(max_angle, deg);
    }
  }
  return n;
}

} // namespace

int main(int argc, char** argv)
{
  std::string outdir, shared = "../shared";
  bool gz = false;
  CLI::App app("make_disk_1m: writes OUTDIR/face_loop2.off (DIR/meshes/disk/bff_face.obj, Loop x2) and OUTDIR/zz2_1m.off",
               "make_disk_1m");
  app.add_option("OUTDIR", outdir, "the output folder")->required();
  app.add_option("--shared", shared, "the shared corpus folder (default ../shared)")->type_name("DIR");
  app.add_flag("--gz", gz, "write .off.gz");
  try {
    app.parse(argc, argv);
  } catch(const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch(const CLI::ParseError& e) {
    std::cerr << "make_disk_1m: " << e.what() << "\nsee 'make_disk_1m --help'\n";
    return 2;
  }
  mkdir(outdir.c_str(), 0777); // may exist already
  const std::string ext = gz ? ".off.gz" : ".off";
  bool ok = true;
  const double t0 = now();
  {
    Face_list m;
    if(!make_face_loop2(shared, m)) return 1;
    const double t1 = now();
    ok = check_disk("face_loop2", m) && ok;
    const std::string path = outdir + "/face_loop2" + ext;
    if(!write_off(path, m, gz)) { std::cerr << "cannot write " << path << "\n"; return 1; }
    std::cout << "  wrote " << path << " (subdivision " << t1 - t0 << " s, total " << now() - t0 << " s)\n";
  }
  {
    const double t1 = now();
    Face_list m;
    make_zz2(m, 408);
    double amin = 0, amax = 0;
    const std::size_t bad = non_positive_faces(m, amin, amax);
    std::cout << "zz2_1m: faces of non-positive area in the plane: " << bad << "; angles " << amin << " .. " << amax << " degrees\n";
    ok = bad == 0 && ok;
    ok = check_disk("zz2_1m", m) && ok;
    const std::string path = outdir + "/zz2_1m" + ext;
    if(!write_off(path, m, gz)) { std::cerr << "cannot write " << path << "\n"; return 1; }
    std::cout << "  wrote " << path << " (" << now() - t1 << " s)\n";
  }
  std::cout << "total " << now() - t0 << " s\n";
  return ok ? 0 : 1;
}
