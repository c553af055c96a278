// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Flat conformal parameterization of a disk with four cone singularities. The target curvature
// is pi/2 at four interior vertices (a cone of angle 3 pi/2 each) and 0 at every other interior
// vertex; the boundary is free (u = 0). The flat metric has angle defects at the cones, so the
// surface is cut from every cone to the boundary before the layout: a vertex on a cut has one
// texture coordinate per side, and the uvs are written per corner (halfedge).
//
// The cones are chosen deterministically: the interior vertices nearest to the four points at
// 30 % and 70 % of the bounding box along its two longest axes (at mid-height of the third).
//
// Then a sharp cone: the first cone alone, of curvature 6 (an angle of 16 degrees), with intrinsic
// Delaunay flips. The Delaunay triangulation of that metric holds the cone in a self-folded
// triangle (its single edge inside a loop), which the flips make (Flow_settings::
// self_folded_triangles, on by default); without them the flow stops on a non-Delaunay edge.
//
// Usage: flatten_with_cones [mesh.off]      (default: data/nefertiti.off)
// Output: flatten_with_cones.obj and flatten_with_sharp_cone.obj in the current directory
//         (per-corner uvs: f v/vt with one vt per face corner).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2                                          Point_2;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;
typedef Mesh::Halfedge_index                                halfedge_descriptor;

namespace RF = CGAL::Ricci_flow;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/nefertiti.off";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || is_empty(mesh))
  {
    std::cerr << "Error: cannot read a mesh from " << filename << std::endl;
    return 1;
  }

  // The four anchor points, in the plane of the two longest bounding-box axes.
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  std::array<int, 3> axis = {{ 0, 1, 2 }};
  std::sort(axis.begin(), axis.end(), [&box](int a, int b) {
    return (box.max(a) - box.min(a)) > (box.max(b) - box.min(b)) || ((box.max(a) - box.min(a)) == (box.max(b) - box.min(b)) && a < b); });
  const double fractions[4][2] = { { 0.3, 0.3 }, { 0.7, 0.3 }, { 0.3, 0.7 }, { 0.7, 0.7 } };

  // Target curvature: pi/2 at the interior vertex nearest to each anchor, 0 elsewhere.
  const double pi = 3.14159265358979323846;
  Mesh::Property_map<vertex_descriptor, double> k_target =
    mesh.add_property_map<vertex_descriptor, double>("v:target_curvature", 0.).first;
  std::vector<vertex_descriptor> cones;
  for(const auto& fr : fractions)
  {
    double anchor[3];
    anchor[axis[0]] = box.min(axis[0]) + fr[0] * (box.max(axis[0]) - box.min(axis[0]));
    anchor[axis[1]] = box.min(axis[1]) + fr[1] * (box.max(axis[1]) - box.min(axis[1]));
    anchor[axis[2]] = 0.5 * (box.min(axis[2]) + box.max(axis[2]));
    const Point_3 a(anchor[0], anchor[1], anchor[2]);
    vertex_descriptor best;
    double best_d = std::numeric_limits<double>::infinity();
    for(vertex_descriptor v : vertices(mesh)) // vertex order breaks ties: deterministic
    {
      if(is_border(v, mesh) || std::find(cones.begin(), cones.end(), v) != cones.end())
        continue;
      const double d = CGAL::squared_distance(mesh.point(v), a);
      if(d < best_d) { best_d = d; best = v; }
    }
    if(best == Mesh::null_vertex())
    {
      std::cerr << "Error: the mesh has fewer than four interior vertices" << std::endl;
      return 1;
    }
    cones.push_back(best);
    put(k_target, best, pi / 2);
  }

  // Flow (free boundary, the map's interior targets), cut from the cones to the boundary,
  // layout. Corner uvs are always written; vertex uvs would be written only without a cut.
  Mesh::Property_map<halfedge_descriptor, Point_2> corner_uv =
    mesh.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(0, 0)).first;
  const RF::Parameterization_result result =
    RF::ricci_flow_parameterization(mesh, RF::parameters::target_curvature_map(k_target)
                                                         .halfedge_uv_map(corner_uv));

  std::cout << "status: " << RF::status_name(result.status) << " (" << result.message << ")" << std::endl;
  if(!result)
    return 1;
  std::cout << "cones at vertices";
  for(vertex_descriptor c : cones)
    std::cout << " " << std::size_t(c);
  std::cout << " (target curvature pi/2 each)" << std::endl;
  std::cout << "Newton iterations: " << result.flow.iterations
            << ", max |k - k_target|: " << result.flow.max_curvature_error << std::endl;
  std::cout << "layout: " << result.layout.cut_edges << " cut edges, injective = "
            << (result.layout.injective ? "yes" : "no") << ", one uv per vertex = "
            << (result.layout.per_vertex ? "yes" : "no") << std::endl;

  // Per-corner OBJ: one vt per face corner, corner h being target(h) in face(h).
  auto write_obj = [&](const std::string& out, const std::string& comment) {
    std::vector<std::array<double, 3> > points;
    for(vertex_descriptor v : vertices(mesh))
      points.push_back({{ mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z() }});
    std::vector<std::array<double, 2> > uvs;
    std::vector<std::array<std::size_t, 3> > triangles, triangle_uvs;
    for(Mesh::Face_index f : faces(mesh))
    {
      std::array<std::size_t, 3> t, tuv;
      std::size_t k = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, mesh), mesh))
      {
        t[k] = std::size_t(target(h, mesh));
        tuv[k] = uvs.size();
        uvs.push_back({{ get(corner_uv, h).x(), get(corner_uv, h).y() }});
        ++k;
      }
      triangles.push_back(t);
      triangle_uvs.push_back(tuv);
    }
    if(RF::IO::write_textured_obj(out, points, triangles, uvs, triangle_uvs, comment + " of " + filename) != RF::Status::OK)
    {
      std::cerr << "Error: cannot write " << out << std::endl;
      return false;
    }
    std::cout << "wrote " << out << std::endl;
    return true;
  };
  if(!write_obj("flatten_with_cones.obj", "flat conformal map with four cones (pi/2)"))
    return 1;

  // A sharp cone: the first cone only, curvature 6 (angle 2 pi - 6, 16 degrees), with flips.
  for(std::size_t c = 1; c < cones.size(); ++c)
    put(k_target, cones[c], 0.);
  put(k_target, cones[0], 6.0);
  const RF::Parameterization_result sharp =
    RF::ricci_flow_parameterization(mesh, RF::parameters::target_curvature_map(k_target)
                                                         .edge_flips(true)
                                                         .halfedge_uv_map(corner_uv));
  std::cout << "sharp cone at vertex " << std::size_t(cones[0]) << " (curvature 6): " << RF::status_name(sharp.status)
            << ", Newton iterations: " << sharp.flow.iterations << ", flips: " << sharp.flow.flips
            << " (" << sharp.flow.self_folded_flips << " made a self-folded triangle), self-folded faces at the end: "
            << sharp.triangulation.number_of_self_folded_faces() << ", max |k - k_target|: " << sharp.flow.max_curvature_error
            << ", layout injective = " << (sharp.layout.injective ? "yes" : "no") << std::endl;
  if(!sharp)
    return 1;
  if(!write_obj("flatten_with_sharp_cone.obj", "flat conformal map with one sharp cone (curvature 6)"))
    return 1;
  return 0;
}
