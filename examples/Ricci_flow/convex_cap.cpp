// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Convex cap from intrinsic edge lengths (Alexandrov's convex cap theorem, Izmestiev's variational
// method): the mesh is read only to get a triangulated disk and its edge lengths; the positions
// are then forgotten, and convex_cap_embedding() rebuilds a convex cap with exactly these edge
// lengths (boundary in the plane z = 0, interior above it). The metric must be convex (angle sum
// <= 2 pi at interior vertices) and its boundary strictly convex (angle sum < pi at boundary
// vertices); other meshes are refused with a status that says which test failed. A convex
// metric whose cap would lean out over its base (try data/overhanging_cap.off) ends with
// Status::CAP_OVERHANGS and the vertices held at vertical boundary faces.
//
// Usage: convex_cap [mesh.off|obj|ply|stl]      (default: data/paraboloid_cap.off)
// Output: convex_cap.obj in the current directory (texture coordinates: the cap's vertical
// projection, scaled into [0, 1]^2).

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/paraboloid_cap.off";

  RF::Polygon_soup soup;
  std::string detail;
  if(RF::IO::read_polygon_soup(filename, soup, &detail) != RF::Status::OK)
  {
    std::cerr << "Error: cannot read " << filename << " (" << detail << ")" << std::endl;
    return 1;
  }

  // The triangulation with the edge lengths of the input (the input checks come first).
  RF::Intrinsic_triangulation itr;
  const RF::Input_report input = RF::make_intrinsic_triangulation(soup, itr);
  if(!input)
  {
    std::cerr << "Error: " << input.message << std::endl;
    return 1;
  }
  const std::vector<double> lengths = itr.lengths();

  // Newton's method on Izmestiev's concave functional; the visitor reports every step.
  RF::Cap_settings settings;
  settings.visitor = [](const RF::Cap_progress& p) {
    std::cout << "  step " << p.iteration << ": max |kappa| = " << p.max_defect << ", step length " << p.step
              << ", flips so far " << p.flips << std::endl;
    return true; // false would stop with Status::INTERRUPTED
  };
  const RF::Cap_result cap = RF::convex_cap_embedding(itr, lengths, settings);

  std::cout << "status: " << RF::status_name(cap.status) << " (" << cap.message << ")" << std::endl;
  if(cap.status == RF::Status::CAP_OVERHANGS)
  {
    // the heights reached are a consistent generalized cap with these vertices at the vertical
    std::cout << "held at vertical boundary faces:";
    for(std::size_t v : cap.overhang_vertices)
      std::cout << " " << v << " (height " << cap.heights[v] << ")";
    std::cout << std::endl;
  }
  if(!cap)
    return 1;

  double height = 0;
  for(const std::array<double, 3>& p : cap.positions)
    height = (std::max)(height, p[2]);
  std::cout << "vertices: " << itr.number_of_vertices() << ", faces: " << itr.number_of_faces() << std::endl;
  std::cout << "Newton steps: " << cap.iterations << " (start-up: " << cap.start_attempts << " attempt(s), "
            << cap.start_raised_vertices << " vertex raise(s)), flips: " << cap.flips
            << ", max |kappa|: " << cap.max_defect << ", seconds: " << cap.seconds << std::endl;
  std::cout << "cap height: " << height << ", max relative edge length error: " << cap.max_relative_length_error
            << std::endl;

  // The cap's faces are those of the convex triangulation found by the flips, which may differ
  // from the input's; its vertices keep the indices of `itr`.
  std::vector<std::array<std::size_t, 3> > triangles;
  for(RF::Intrinsic_triangulation::Index f = 0; f < cap.triangulation.number_of_faces(); ++f)
    triangles.push_back({{ std::size_t(cap.triangulation.origin(3 * f)),
                           std::size_t(cap.triangulation.origin(3 * f + 1)),
                           std::size_t(cap.triangulation.origin(3 * f + 2)) }});
  std::array<double, 2> lo = {{ cap.positions[0][0], cap.positions[0][1] }}, hi = lo;
  for(const std::array<double, 3>& p : cap.positions)
    for(int k = 0; k < 2; ++k)
    {
      lo[k] = (std::min)(lo[k], p[k]);
      hi[k] = (std::max)(hi[k], p[k]);
    }
  const double size = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  std::vector<std::array<double, 2> > uvs;
  for(const std::array<double, 3>& p : cap.positions)
    uvs.push_back({{ (p[0] - lo[0]) / size, (p[1] - lo[1]) / size }});

  const std::string out = "convex_cap.obj";
  if(RF::IO::write_textured_obj(out, cap.positions, triangles, uvs,
                                "convex cap (Alexandrov) with the edge lengths of " + filename) != RF::Status::OK)
  {
    std::cerr << "Error: cannot write " << out << std::endl;
    return 1;
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}
