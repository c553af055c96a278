// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// disk_corpus_benchmark [FOLDER] [-o OUT.csv]
//
// Runs, on every disk mesh of FOLDER (default ../shared/meshes/disk), the free-boundary
// vertex-scaling flow with its layout, and, in the same run and on the same Surface_mesh, CGAL's
// Discrete_conformal_map (circular border), LSCM and mean-value-coordinates parameterizers.
// CSV columns: mesh, faces, method, status, seconds_call, seconds_total, iterations,
// factorizations, final_error, qc_mean, qc_p95, qc_max (per-face singular-value ratio of the map
// from the input triangle to its uv triangle), flipped_faces, peak_rss_mb (process peak so far).
// Figures are meant to be read as ratios against the peers of the same run.

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/resource.h>
#include <vector>

typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index VI;
typedef Mesh::Halfedge_index HI;
namespace RF = CGAL::Ricci_flow;
namespace SMP = CGAL::Surface_mesh_parameterization;

static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
static double peak_rss_mb() { rusage u; getrusage(RUSAGE_SELF, &u); return double(u.ru_maxrss) / 1024.0; }

struct Quality { double mean = 0, p95 = 0, max = 0; std::size_t flipped = 0; };

// uv per corner (halfedge h: position of target(h) in face(h))
template <class UVOfHalfedge>
Quality quality(const Mesh& m, UVOfHalfedge uv)
{
  std::vector<double> ratios;
  Quality q;
  for(auto f : m.faces()) {
    HI h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const K::Point_3 &p0 = m.point(m.target(h0)), &p1 = m.point(m.target(h1)), &p2 = m.point(m.target(h2));
    const K::Point_2 a = uv(h0), b = uv(h1), c = uv(h2);
    // local frame of the 3D triangle
    K::Vector_3 e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = std::sqrt(e1.squared_length());
    K::Vector_3 x = e1 / l1;
    const double e2x = e2 * x;
    K::Vector_3 yv = e2 - e2x * x;
    const double e2y = std::sqrt(yv.squared_length());
    // J maps (l1,0)->(b-a), (e2x,e2y)->(c-a)
    const double ux = (b.x() - a.x()) / l1, uy = (b.y() - a.y()) / l1;
    const double vx = ((c.x() - a.x()) - e2x * ux) / e2y, vy = ((c.y() - a.y()) - e2x * uy) / e2y;
    // J = [[ux, vx],[uy, vy]]
    const double det = ux * vy - vx * uy;
    if(!(det > 0)) ++q.flipped;
    const double fro2 = ux * ux + vx * vx + uy * uy + vy * vy;
    const double disc = std::sqrt(std::max(0.0, fro2 * fro2 - 4 * det * det));
    const double s1 = std::sqrt(0.5 * (fro2 + disc)), s2 = std::sqrt(std::max(0.0, 0.5 * (fro2 - disc)));
    ratios.push_back(s2 > 0 ? s1 / s2 : std::numeric_limits<double>::infinity());
  }
  std::sort(ratios.begin(), ratios.end());
  double s = 0; for(double r : ratios) s += r;
  q.mean = s / double(ratios.size());
  q.p95 = ratios[std::min(ratios.size() - 1, std::size_t(0.95 * double(ratios.size())))];
  q.max = ratios.back();
  return q;
}

int main(int argc, char** argv)
{
  std::string folder = "../shared/meshes/disk", out = "disk_corpus_benchmark.csv";
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "-o" && i + 1 < argc) out = argv[++i]; else folder = a;
  }
  std::vector<std::string> files;
  if(DIR* d = opendir(folder.c_str())) {
    while(dirent* e = readdir(d)) { std::string n = e->d_name; if(n[0] != '.') files.push_back(n); }
    closedir(d);
  } else { std::cerr << "cannot open " << folder << "\n"; return 2; }
  std::sort(files.begin(), files.end());
  std::ofstream csv(out);
  csv << "mesh,faces,method,status,seconds_call,seconds_total,iterations,factorizations,final_error,qc_mean,qc_p95,qc_max,flipped_faces,peak_rss_mb\n";
  auto row = [&](const std::string& mesh, std::size_t nf, const std::string& method, const std::string& status,
                 double call, double total, std::size_t it, std::size_t fac, double err, const Quality& q) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s,%zu,%s,%s,%.6f,%.6f,%zu,%zu,%.3e,%.6f,%.6f,%.6f,%zu,%.1f\n", mesh.c_str(), nf, method.c_str(),
                  status.c_str(), call, total, it, fac, err, q.mean, q.p95, q.max, q.flipped, peak_rss_mb());
    csv << buf; std::cout << buf << std::flush;
  };
  for(const std::string& name : files) {
    const std::string path = folder + "/" + name;
    const double t0 = now();
    RF::Polygon_soup soup;
    std::string detail;
    if(RF::IO::read_polygon_soup(path, soup, &detail) != RF::Status::OK) { std::cerr << name << ": " << detail << "\n"; continue; }
    const double t_read = now() - t0;
    // ours (mesh-independent layer, straight from the soup)
    {
      const double s0 = now();
      RF::Intrinsic_triangulation itr;
      RF::Input_report in = RF::make_intrinsic_triangulation(soup, itr);
      RF::Parameterization_result r;
      if(in) r = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr));
      const double call = now() - s0;
      Quality q;
      if(r || r.layout.status == RF::Status::LAYOUT_NOT_INJECTIVE || r.layout.status == RF::Status::LAYOUT_BOUNDARY_NOT_SIMPLE) {
        // quality against the input triangles: corner k of face f = soup.polygons[f][k]
        Mesh m;
        for(const auto& p : soup.points) m.add_vertex(K::Point_3(p[0], p[1], p[2]));
        std::vector<std::array<double, 2> > uvh;
        for(std::size_t f = 0; f < soup.polygons.size(); ++f) {
          const auto& t = soup.polygons[f];
          m.add_face(VI(std::uint32_t(t[0])), VI(std::uint32_t(t[1])), VI(std::uint32_t(t[2])));
        }
        auto map = m.add_property_map<HI, K::Point_2>("h:uv").first;
        for(auto f : m.faces()) {
          HI h = m.halfedge(f);
          for(int k = 0; k < 3; ++k, h = m.next(h)) {
            // find corner of target(h) in face f
            const std::size_t vi = std::size_t(m.target(h));
            for(int c = 0; c < 3; ++c)
              if(soup.polygons[std::size_t(f)][c] == vi) map[h] = K::Point_2(r.corner_uv[3 * std::size_t(f) + c][0], r.corner_uv[3 * std::size_t(f) + c][1]);
          }
        }
        q = quality(m, [&](HI h) { return map[h]; });
      }
      row(name, soup.polygons.size(), "ricci_flow_vertex_scaling_free", RF::status_name(in ? r.status : in.status), call,
          call + t_read, r.flow.iterations, r.flow.factorizations, r.flow.max_curvature_error, q);
    }
    // CGAL peers
    Mesh m;
    {
      std::vector<K::Point_3> pts; std::vector<std::vector<std::size_t> > polys = soup.polygons;
      for(const auto& p : soup.points) pts.emplace_back(p[0], p[1], p[2]);
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
    }
    HI bhd;
    for(HI h : m.halfedges()) if(m.is_border(h)) { bhd = h; break; }
    auto run_peer = [&](const std::string& method, auto parameterizer) {
      auto uvmap = m.add_property_map<VI, K::Point_2>("v:uv_" + method).first;
      const double s0 = now();
      SMP::Error_code e = SMP::parameterize(m, parameterizer, bhd, uvmap);
      const double call = now() - s0;
      Quality q;
      if(e == SMP::OK) q = quality(m, [&](HI h) { return uvmap[m.target(h)]; });
      row(name, soup.polygons.size(), method, e == SMP::OK ? "OK" : SMP::get_error_message(e), call, call + t_read, 1, 1, 0.0, q);
    };
    typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Border;
    run_peer("cgal_discrete_conformal_map", SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border>());
    run_peer("cgal_lscm", SMP::LSCM_parameterizer_3<Mesh>());
    run_peer("cgal_mean_value", SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border>());
  }
  std::cout << "wrote " << out << "\n";
  return 0;
}
