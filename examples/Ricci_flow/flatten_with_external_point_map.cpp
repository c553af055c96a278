// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The positions the flow uses need not be the mesh's own points: here they come from an
// external std::vector (a scaled and translated copy of the mesh's points), indexed by vertex
// index and passed with the named parameter `vertex_point_map`.
//
// Discrete conformal maps with a free boundary are invariant under similarities of the input:
// the conformal factors u are the same and the layout is the original one scaled by the same
// factor. The program checks this by flattening both and comparing.
//
// Usage: flatten_with_external_point_map [mesh.off]      (default: data/nefertiti.off)
// Output: flatten_with_external_point_map.obj in the current directory (the scaled copy).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2                                          Point_2;
typedef K::Point_3                                          Point_3;
typedef K::Vector_3                                         Vector_3;
typedef CGAL::Surface_mesh<Point_3>                         Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;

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

  // External positions: position[i] belongs to the vertex of index i; s * p + t.
  const double s = 3.5;
  const Vector_3 t(10, -20, 30);
  std::vector<Point_3> position(num_vertices(mesh));
  for(vertex_descriptor v : vertices(mesh))
    position[std::size_t(v)] = CGAL::ORIGIN + s * (mesh.point(v) - CGAL::ORIGIN) + t;

  // A readable vertex property map over the vector: vertex -> index -> point.
  typedef boost::property_map<Mesh, boost::vertex_index_t>::const_type Vertex_index_map;
  typedef boost::iterator_property_map<std::vector<Point_3>::iterator, Vertex_index_map> External_point_map;
  External_point_map vpm(position.begin(), get(boost::vertex_index, mesh));

  // Flatten with the external positions ...
  Mesh::Property_map<vertex_descriptor, Point_2> uv =
    mesh.add_property_map<vertex_descriptor, Point_2>("v:uv", Point_2(0, 0)).first;
  Mesh::Property_map<vertex_descriptor, double> u =
    mesh.add_property_map<vertex_descriptor, double>("v:u", 0.).first;
  const RF::Parameterization_result result =
    RF::ricci_flow_parameterization(mesh, RF::parameters::vertex_point_map(vpm)
                                                         .vertex_uv_map(uv)
                                                         .vertex_conformal_factor_map(u));
  std::cout << "status: " << RF::status_name(result.status) << " (" << result.message << ")" << std::endl;
  if(!result)
    return 1;
  std::cout << "Newton iterations: " << result.flow.iterations
            << ", max |k - k_target|: " << result.flow.max_curvature_error << std::endl;

  // ... and with the mesh's own points, for comparison.
  Mesh::Property_map<vertex_descriptor, Point_2> uv0 =
    mesh.add_property_map<vertex_descriptor, Point_2>("v:uv0", Point_2(0, 0)).first;
  Mesh::Property_map<vertex_descriptor, double> u0 =
    mesh.add_property_map<vertex_descriptor, double>("v:u0", 0.).first;
  const RF::Parameterization_result reference =
    RF::ricci_flow_parameterization(mesh, RF::parameters::vertex_uv_map(uv0).vertex_conformal_factor_map(u0));
  if(!reference)
  {
    std::cerr << "Error: the reference flattening failed: " << reference.message << std::endl;
    return 1;
  }

  // Same u; layouts related by the scale s (up to a rigid motion, so compare distances to the
  // image of one vertex).
  const vertex_descriptor v0 = *vertices(mesh).begin();
  double du = 0, dscale = 0;
  for(vertex_descriptor v : vertices(mesh))
  {
    du = (std::max)(du, std::abs(get(u, v) - get(u0, v)));
    const double d = std::sqrt(CGAL::squared_distance(get(uv, v), get(uv, v0)));
    const double d0 = std::sqrt(CGAL::squared_distance(get(uv0, v), get(uv0, v0)));
    if(d0 > 0)
      dscale = (std::max)(dscale, std::abs(d / d0 - s));
  }
  std::cout << "scale " << s << ": max |u - u_reference| = " << du
            << ", max |distance ratio - " << s << "| = " << dscale << std::endl;
  if(!(du < 1e-8 && dscale < 1e-8))
  {
    std::cerr << "Error: the two flattenings disagree" << std::endl;
    return 1;
  }

  // Write the scaled copy with its uvs.
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<double, 2> > uvs;
  for(vertex_descriptor v : vertices(mesh))
  {
    const Point_3& p = get(vpm, v);
    points.push_back({{ p.x(), p.y(), p.z() }});
    uvs.push_back({{ get(uv, v).x(), get(uv, v).y() }});
  }
  std::vector<std::array<std::size_t, 3> > triangles;
  for(Mesh::Face_index f : faces(mesh))
  {
    std::array<std::size_t, 3> tri;
    std::size_t k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh))
      tri[k++] = std::size_t(v);
    triangles.push_back(tri);
  }
  const std::string out = "flatten_with_external_point_map.obj";
  if(RF::IO::write_textured_obj(out, points, triangles, uvs,
                                "flat conformal map of a scaled copy of " + filename) != RF::Status::OK)
  {
    std::cerr << "Error: cannot write " << out << std::endl;
    return 1;
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}
