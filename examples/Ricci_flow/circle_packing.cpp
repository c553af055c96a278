// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Flattening a disk with Thurston's circle packing (the paper's scheme) and, for comparison,
// with the other schemes: tangential packing, inversive distance, virtual radius and vertex
// scaling. Thurston's and the tangential packing put one circle at each vertex (radius: s times
// the smallest face tangency radius there) and so start from a metric near the input's
// (`initial_length_deviation`); their angles Phi are clamped into [0, pi/2] (`clamped_edges`),
// where every triangle stays valid and the energy is strictly convex. Inversive distance and
// virtual radius reproduce the input at u = 0 but can leave their valid radii.
//
// Usage: circle_packing [mesh.off|obj|ply|stl]      (default: data/nefertiti.off)
// Output: circle_packing.obj (Thurston's packing, s = sqrt 2: positions of the input, texture
// coordinates of the flat layout).

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/nefertiti.off";
  RF::Polygon_soup soup;
  std::string detail;
  if(RF::IO::read_polygon_soup(filename, soup, &detail) != RF::Status::OK)
  {
    std::cerr << "Error: cannot read " << filename << " (" << detail << ")" << std::endl;
    return 1;
  }
  RF::Intrinsic_triangulation itr;
  const RF::Input_report input = RF::make_intrinsic_triangulation(soup, itr);
  if(!input)
  {
    std::cerr << "Error: " << input.message << std::endl;
    return 1;
  }

  // Flat interior, u = 0 on the boundary (the boundary keeps its radii).
  const RF::Flow_target target = RF::make_free_boundary_target(itr);
  const RF::Conformal_scheme schemes[] = {RF::Conformal_scheme::THURSTON, RF::Conformal_scheme::TANGENTIAL,
                                          RF::Conformal_scheme::INVERSIVE_DISTANCE, RF::Conformal_scheme::VIRTUAL_RADIUS,
                                          RF::Conformal_scheme::VERTEX_SCALING};
  std::vector<double> thurston_lengths;
  for(RF::Conformal_scheme scheme : schemes)
  {
    RF::Flow_settings settings;
    settings.conformal_scheme = scheme;
    settings.thurston_radius_factor = std::sqrt(2.0); // overlapping circles: Phi up to pi/2
    std::vector<double> u, lengths;
    const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, settings, RF::Flow_callbacks(), &lengths);
    std::cout << RF::conformal_scheme_name(scheme) << ": " << RF::status_name(r.status) << ", " << r.iterations
              << " Newton steps, max |k - target| = " << r.max_curvature_error << ", clamped edges " << r.clamped_edges
              << ", initial length deviation " << r.initial_length_deviation << std::endl;
    if(scheme == RF::Conformal_scheme::THURSTON && r)
      thurston_lengths = lengths;
  }
  if(thurston_lengths.empty())
    return 1;

  // The flat metric of Thurston's packing, laid out in the plane (exact injectivity checks).
  std::vector<std::array<double, 2> > corner_uv;
  const RF::Layout_result layout = RF::layout_planar(itr, thurston_lengths, corner_uv);
  std::cout << "layout: " << RF::status_name(layout.status) << std::endl;
  if(!layout)
    return 1;
  std::vector<std::array<double, 3> > points(soup.points.size());
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    points[v] = {{ soup.points[v][0], soup.points[v][1], soup.points[v][2] }};
  std::vector<std::array<std::size_t, 3> > triangles, uv_triangles;
  for(RF::Intrinsic_triangulation::Index f = 0; f < itr.number_of_faces(); ++f)
  {
    std::array<std::size_t, 3> t, tc;
    for(int k = 0; k < 3; ++k)
    {
      t[std::size_t(k)] = itr.input_vertex(itr.origin(3 * f + RF::Intrinsic_triangulation::Index(k)));
      tc[std::size_t(k)] = std::size_t(3 * f + RF::Intrinsic_triangulation::Index(k));
    }
    triangles.push_back(t);
    uv_triangles.push_back(tc);
  }
  const std::string out = "circle_packing.obj";
  if(RF::IO::write_textured_obj(out, points, triangles, corner_uv, uv_triangles,
                                "Thurston circle packing flattening of " + filename) != RF::Status::OK)
  {
    std::cerr << "Error: cannot write " << out << std::endl;
    return 1;
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}
