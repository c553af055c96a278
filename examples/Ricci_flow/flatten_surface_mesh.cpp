// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Flat conformal parameterization of a disk given as a CGAL::Surface_mesh: Ricci flow to a flat
// interior with a free boundary (u = 0 on the boundary, so the boundary lengths are kept), then a
// planar layout whose injectivity is checked exactly. All results go into Surface_mesh property
// maps; the program writes an OBJ file with one texture coordinate per vertex.
//
// Usage: flatten_surface_mesh [mesh.off]      (default: data/nefertiti.off)
// Output: flatten_surface_mesh.obj in the current directory.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2                                          Point_2;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;
typedef Mesh::Halfedge_index                                halfedge_descriptor;
typedef Mesh::Edge_index                                    edge_descriptor;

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

  // The outputs: texture coordinates per corner (halfedge) and per vertex, the conformal
  // factor u per vertex and the final (flat) edge length per edge.
  Mesh::Property_map<halfedge_descriptor, Point_2> corner_uv =
    mesh.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(0, 0)).first;
  Mesh::Property_map<vertex_descriptor, Point_2> vertex_uv =
    mesh.add_property_map<vertex_descriptor, Point_2>("v:uv", Point_2(0, 0)).first;
  Mesh::Property_map<vertex_descriptor, double> u =
    mesh.add_property_map<vertex_descriptor, double>("v:conformal_factor", 0.).first;
  Mesh::Property_map<edge_descriptor, double> length =
    mesh.add_property_map<edge_descriptor, double>("e:flat_length", 0.).first;

  // One call: input checks, Newton's method on the Ricci energy, planar layout, exact checks.
  // Nothing is written into the maps unless the status is OK.
  const RF::Parameterization_result result =
    RF::ricci_flow_parameterization(mesh, RF::parameters::halfedge_uv_map(corner_uv)
                                                         .vertex_uv_map(vertex_uv)
                                                         .vertex_conformal_factor_map(u)
                                                         .edge_length_map(length));

  std::cout << "status: " << RF::status_name(result.status) << " (" << result.message << ")" << std::endl;
  if(!result)
    return 1;

  // A few numbers: the flow, the layout, and a look at the output maps.
  double u_min = 0, u_max = 0;
  for(vertex_descriptor v : vertices(mesh))
  {
    u_min = (std::min)(u_min, get(u, v));
    u_max = (std::max)(u_max, get(u, v));
  }
  double max_length_ratio = 0; // how much the flow stretched an edge, as flat / input length
  for(edge_descriptor e : edges(mesh))
  {
    const halfedge_descriptor h = halfedge(e, mesh);
    const double l0 = std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(source(h, mesh)),
                                                                        mesh.point(target(h, mesh)))));
    max_length_ratio = (std::max)(max_length_ratio, get(length, e) / l0);
  }
  std::cout << "vertices: " << num_vertices(mesh) << ", faces: " << num_faces(mesh) << std::endl;
  std::cout << "Newton iterations: " << result.flow.iterations
            << ", factorizations: " << result.flow.factorizations
            << ", max |k - k_target|: " << result.flow.max_curvature_error
            << ", seconds: " << result.flow.seconds << std::endl;
  std::cout << "u in [" << u_min << ", " << u_max << "], max flat/input edge length ratio: " << max_length_ratio
            << std::endl;
  std::cout << "layout: injective = " << (result.layout.injective ? "yes" : "no")
            << ", max relative edge length error = " << result.layout.max_relative_length_error << std::endl;

  // Write the OBJ: positions and per-vertex uvs, in the mesh's vertex order.
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<double, 2> > uvs;
  for(vertex_descriptor v : vertices(mesh))
  {
    const Point_3& p = mesh.point(v);
    points.push_back({{ p.x(), p.y(), p.z() }});
    uvs.push_back({{ get(vertex_uv, v).x(), get(vertex_uv, v).y() }});
  }
  std::vector<std::array<std::size_t, 3> > triangles;
  for(Mesh::Face_index f : faces(mesh))
  {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh))
      t[k++] = std::size_t(v);
    triangles.push_back(t);
  }
  const std::string out = "flatten_surface_mesh.obj";
  if(RF::IO::write_textured_obj(out, points, triangles, uvs,
                                "flat conformal map (Ricci flow, free boundary) of " + filename) != RF::Status::OK)
  {
    std::cerr << "Error: cannot write " << out << std::endl;
    return 1;
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}
