// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Flat conformal parameterization of a disk given as a CGAL::Polyhedron_3. A Polyhedron_3 has no
// built-in property maps, so the outputs go into associative containers wrapped with
// boost::make_assoc_property_map: a std::map for the texture coordinates, a std::unordered_map
// for the conformal factors. No vertex ids are needed (the package numbers the vertices itself).
//
// Usage: flatten_polyhedron [mesh.off]      (default: data/nefertiti.off)
// Output: flatten_polyhedron.obj in the current directory.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstddef>
#include <iostream>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel       K;
typedef K::Point_2                                                Point_2;
typedef K::Point_3                                                Point_3;
typedef CGAL::Polyhedron_3<K>                                     Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor        vertex_descriptor;
typedef boost::graph_traits<Polyhedron>::face_descriptor          face_descriptor;

namespace RF = CGAL::Ricci_flow;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/nefertiti.off";

  Polyhedron mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || is_empty(mesh))
  {
    std::cerr << "Error: cannot read a mesh from " << filename << std::endl;
    return 1;
  }

  // Output containers and their property-map views.
  std::map<vertex_descriptor, Point_2> uv_storage;        // ordered by handle
  std::unordered_map<vertex_descriptor, double> u_storage; // hashed handles
  auto uv = boost::make_assoc_property_map(uv_storage);
  auto u = boost::make_assoc_property_map(u_storage);

  const RF::Parameterization_result result =
    RF::ricci_flow_parameterization(mesh, RF::parameters::vertex_uv_map(uv).vertex_conformal_factor_map(u));

  std::cout << "status: " << RF::status_name(result.status) << " (" << result.message << ")" << std::endl;
  if(!result)
    return 1;

  std::cout << "vertices: " << num_vertices(mesh) << ", faces: " << num_faces(mesh) << std::endl;
  std::cout << "Newton iterations: " << result.flow.iterations
            << ", max |k - k_target|: " << result.flow.max_curvature_error << std::endl;
  std::cout << "entries written: " << uv_storage.size() << " uvs, " << u_storage.size() << " conformal factors"
            << std::endl;

  // Number the vertices in iteration order for the OBJ file.
  std::map<vertex_descriptor, std::size_t> index;
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<double, 2> > uvs;
  for(vertex_descriptor v : vertices(mesh))
  {
    index[v] = points.size();
    points.push_back({{ v->point().x(), v->point().y(), v->point().z() }});
    uvs.push_back({{ get(uv, v).x(), get(uv, v).y() }});
  }
  std::vector<std::array<std::size_t, 3> > triangles;
  for(face_descriptor f : faces(mesh))
  {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh))
      t[k++] = index[v];
    triangles.push_back(t);
  }
  const std::string out = "flatten_polyhedron.obj";
  if(RF::IO::write_textured_obj(out, points, triangles, uvs,
                                "flat conformal map (Ricci flow, free boundary) of " + filename) != RF::Status::OK)
  {
    std::cerr << "Error: cannot write " << out << std::endl;
    return 1;
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}
