// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// cap_common.h: what the commands `cap` and `deform` share: reading a disk, the report's input
// fields, the flow to a convex target, comparing the cap's triangulation with the input's, and
// writing positions as OBJ.

#ifndef RICCI_FLOW_PROGRAM_CAP_COMMON_H
#define RICCI_FLOW_PROGRAM_CAP_COMMON_H

#include "program.h"
#include "visual_outputs.h"

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ricci_flow_cli {
namespace cap_common {

typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;

const double default_epsilon = 0.05;

/// a disk read and checked
struct Disk_input
{
  Mesh_input mesh;
  RF::Input_report check;
  bool checked = false;
  Itr itr;
};

/// reads `path` and builds its intrinsic triangulation (unreferenced vertices allowed, one
/// component, a topological disk); `OK` or the refusal with its message
inline RF::Status read_disk(const Run_paths& paths, Disk_input& in, std::string& message)
{
  const RF::Status rs = read_input(paths, in.mesh, message);
  if(rs != RF::Status::OK) return rs;
  RF::Input_check_options options;
  options.allow_isolated_vertices = true;
  options.allow_multiple_components = false;
  in.check = RF::make_intrinsic_triangulation(in.mesh.soup, in.itr, options);
  in.checked = true;
  if(!in.check) { message = in.check.message; return in.check.status; }
  if(in.itr.euler_characteristic() != 1 || in.itr.number_of_boundary_loops() != 1) {
    message = std::string(RF::status_message(RF::Status::WRONG_TOPOLOGY)) + " (a topological disk is needed: " +
              std::to_string(in.itr.number_of_boundary_loops()) + " boundary loops, Euler characteristic " +
              std::to_string(in.itr.euler_characteristic()) + ")";
    return RF::Status::WRONG_TOPOLOGY;
  }
  return RF::Status::OK;
}

/// the report's `vertices`, `faces`, `genus`, `boundaries`, `unreferenced_vertices`
inline void set_input_fields(Json& j, const Disk_input& in)
{
  if(in.mesh.have_soup) { j["vertices"] = in.mesh.file_vertices; j["faces"] = in.mesh.file_faces; }
  else { j["vertices"] = nullptr; j["faces"] = nullptr; }
  j["genus"] = in.checked && in.check.genus >= 0 ? Json(in.check.genus) : Json(nullptr);
  j["boundaries"] = in.checked && in.check.status == RF::Status::OK ? Json(in.check.boundary_loops) : Json(nullptr);
  j["unreferenced_vertices"] = in.mesh.have_soup ? Json(in.mesh.unreferenced) : Json(nullptr);
}

/// the flow of one target with flips, scaled to the area `area0`: fills `geometry` (lengths
/// scaled) and `scale`; `u` is the warm start on input and the flow's u (unscaled) on output
inline RF::Flow_result flow_to(const Itr& itr, const std::vector<double>& k, std::vector<double>& u,
                               const RF::Flow_callbacks& callbacks, RF::Flow_geometry& geometry, double& scale)
{
  RF::Flow_settings settings;
  settings.edge_flips = true;
  const RF::Flow_target target = RF::make_curvature_target(itr, k);
  RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, settings, callbacks, nullptr, &geometry);
  scale = 1;
  if(r.status == RF::Status::OK && geometry.lengths.size() == geometry.triangulation.number_of_edges())
    scale = RF::scale_to_area(geometry, RF::total_area(itr, itr.lengths()));
  return r;
}

/// the cap iteration's progress lines, and Ctrl-C
inline std::function<bool(const RF::Cap_progress&)> cap_visitor(Progress& progress, const std::string& prefix)
{
  return [&progress, prefix](const RF::Cap_progress& p) {
    if(progress.due()) {
      std::fprintf(stderr, "%scap step %zu  max|kappa| = %.2g  step %.3g  flips %zu\n", prefix.c_str(), p.iteration,
                   p.max_defect, p.step, p.flips);
      std::fflush(stderr);
    }
    return !interrupt_requested();
  };
}

/// the input faces (vertex triples, up to rotation) that are not faces of `tri`, and the input
/// edges (vertex pairs) that are not edges of `tri`
inline void count_input_elements_not_in(const Itr& itr, const Itr& tri, std::size_t& faces, std::size_t& edges)
{
  typedef std::array<Index, 3> T;
  auto canonical = [](T t) {
    while(!(t[0] <= t[1] && t[0] <= t[2])) t = T{{t[1], t[2], t[0]}};
    return t;
  };
  std::set<T> tri_faces;
  std::set<std::pair<Index, Index> > tri_edges;
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    tri_faces.insert(canonical(T{{tri.origin(3 * f), tri.origin(3 * f + 1), tri.origin(3 * f + 2)}}));
    for(int k = 0; k < 3; ++k) {
      const Index a = tri.origin(3 * f + Index(k)), b = tri.target(3 * f + Index(k));
      tri_edges.insert(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    }
  }
  faces = edges = 0;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f)
    faces += tri_faces.count(canonical(T{{itr.origin(3 * f), itr.origin(3 * f + 1), itr.origin(3 * f + 2)}})) == 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    const Index h = itr.edge_halfedge(e), a = itr.origin(h), b = itr.target(h);
    edges += tri_edges.count(std::make_pair((std::min)(a, b), (std::max)(a, b))) == 0;
  }
}

/// per vertex of the file: the position of its intrinsic vertex (the origin for unreferenced ones)
inline std::vector<std::array<double, 3> > input_order(const Itr& itr, const Mesh_input& in,
                                                       const std::vector<std::array<double, 3> >& per_vertex)
{
  std::vector<std::array<double, 3> > soup(in.soup.points.size(), std::array<double, 3>{{0.0, 0.0, 0.0}});
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) soup[itr.input_vertex(v)] = per_vertex[v];
  std::vector<std::array<double, 3> > p(in.output_soup().points.size());
  for(std::size_t i = 0; i < p.size(); ++i) p[i] = soup[in.soup_vertex_of(i)];
  return p;
}

/// the file's faces
inline std::vector<std::array<std::size_t, 3> > file_triangles(const Mesh_input& in)
{
  const RF::Polygon_soup& out = in.output_soup();
  std::vector<std::array<std::size_t, 3> > triangles(out.polygons.size());
  for(std::size_t f = 0; f < out.polygons.size(); ++f)
    for(int k = 0; k < 3; ++k) triangles[f][std::size_t(k)] = out.polygons[f][std::size_t(k)];
  return triangles;
}

/// writes the file's faces with `points` (per file vertex) and, if `uvs` is not empty, one
/// texture coordinate per file vertex and the material `material` (null: none), atomically
inline RF::Status write_mesh_obj(const Run_paths& paths, const std::string& path, const Mesh_input& in,
                                 const std::vector<std::array<double, 3> >& points, const std::string& header,
                                 const std::vector<std::array<double, 2> >& uvs = std::vector<std::array<double, 2> >(),
                                 const RF::IO::Obj_material* material = nullptr)
{
  Mesh_output m;
  m.points = points;
  m.triangles = file_triangles(in);
  m.uv = uvs;
  return write_run_obj(paths, path, std::move(m), header, nullptr, material);
}

/// per vertex of the file, the (x, y) of `per_vertex` (one point per intrinsic vertex) moved and
/// scaled into the unit square (unreferenced vertices: (0, 0))
inline std::vector<std::array<double, 2> > unit_square_vertex_uvs(const Itr& itr, const Mesh_input& in,
                                                                  const std::vector<std::array<double, 3> >& per_vertex)
{
  std::vector<std::array<double, 2> > xy(itr.number_of_vertices());
  for(Index v = 0; v < Index(xy.size()); ++v) xy[v] = std::array<double, 2>{{per_vertex[v][0], per_vertex[v][1]}};
  const std::vector<std::array<double, 2> > t = unit_square_uv(xy);
  std::vector<std::array<double, 2> > soup(in.soup.points.size(), std::array<double, 2>{{0.0, 0.0}});
  for(Index v = 0; v < Index(t.size()); ++v) soup[itr.input_vertex(v)] = t[v];
  std::vector<std::array<double, 2> > uv(in.output_soup().points.size());
  for(std::size_t i = 0; i < uv.size(); ++i) uv[i] = soup[in.soup_vertex_of(i)];
  return uv;
}

/// per vertex of the file, the flat conformal map of the disk `itr` (vertex-scaling flow with
/// flips, free boundary: u = 0 on the boundary), moved and scaled into the unit square: texture
/// coordinates that are conformal for every metric conformal to the input's (the caps of `cap
/// --flow` and the frames of `deform`); unreferenced vertices get (0, 0). Empty if the map failed
/// or `callbacks` stopped it.
inline std::vector<std::array<double, 2> > flat_map_uvs(const Itr& itr, const Mesh_input& in,
                                                        const RF::Flow_callbacks& callbacks = RF::Flow_callbacks())
{
  RF::Flow_settings settings;
  settings.edge_flips = true;
  const RF::Parameterization_result pr = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr), settings, callbacks);
  if(!pr || pr.input_corner_uv.size() != itr.number_of_halfedges()) return std::vector<std::array<double, 2> >();
  std::vector<std::array<double, 3> > per_vertex(itr.number_of_vertices(), std::array<double, 3>{{0.0, 0.0, 0.0}});
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
    per_vertex[itr.origin(c)] = std::array<double, 3>{{pr.input_corner_uv[c][0], pr.input_corner_uv[c][1], 0.0}};
  return unit_square_vertex_uvs(itr, in, per_vertex);
}

/// `x` in the shortest decimal form that reads back to the same double
inline std::string shortest(double x) { return Json(x).dump(); }

} // namespace cap_common
} // namespace ricci_flow_cli

#endif // RICCI_FLOW_PROGRAM_CAP_COMMON_H
