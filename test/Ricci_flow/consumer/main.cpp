// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A user's project: uses the installed package (find_package) or the source tree
// (add_subdirectory) and flattens the mesh given on the command line. Exits 0 only if the flow
// reaches the default accuracy and u vanishes on the boundary (the free-boundary condition).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Ricci_flow.h>

#include <cmath>
#include <fstream>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RF = CGAL::Ricci_flow;

int main(int argc, char** argv)
{
  if(argc < 2) return 2;
  Mesh mesh;
  std::ifstream in(argv[1]);
  if(!(in >> mesh)) return 2;
  auto u = mesh.add_property_map<Mesh::Vertex_index, double>("v:u", 1.0).first;
  const RF::Flow_result r = RF::compute_ricci_flow(mesh, RF::parameters::vertex_conformal_factor_map(u));
  std::cout << RF::status_name(r.status) << ", " << r.iterations << " iterations, error " << r.max_curvature_error << "\n";
  if(!r || !(r.max_curvature_error <= 1e-10)) return 1;
  for(Mesh::Vertex_index v : mesh.vertices())
    if(mesh.is_border(v) && u[v] != 0.0) return 1;
  return 0;
}
