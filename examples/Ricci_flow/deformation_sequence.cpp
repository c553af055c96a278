// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A conformal deformation sequence (the paper's Algorithm 3): the disk is flowed from its flat
// metric (frame 0, laid out in the plane) to a convex target (interior curvature in proportion
// to the vertex areas, summing to (1 - EPS) 2 pi; boundary curvature EPS 2 pi) along
// k(t) = (1 - t) k0 + t k1, and every frame is embedded as a convex cap (Izmestiev). The visitor
// receives each frame and writes it.
//
// Usage: deformation_sequence [mesh] [frames] [EPS]   (default: data/nefertiti.off 6 0.2)
// Output: deformation_0000.obj, ... in the current directory (the cap's own triangulation).

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/nefertiti.off";
  const int frames = (argc > 2) ? std::atoi(argv[2]) : 6;
  const double eps = (argc > 3) ? std::atof(argv[3]) : 0.2;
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

  RF::Deformation_settings settings;
  settings.frames = frames < 2 ? 2 : std::size_t(frames);
  const std::vector<double> k0 = RF::flat_disk_curvature(itr);
  const std::vector<double> k1 = RF::convex_cap_curvature(itr, eps);
  bool written = true;
  auto visitor = [&](const RF::Deformation_frame& f) {
    std::cout << "frame " << f.index << ": t = " << f.t << ", flow " << f.flow.iterations << " steps, cap "
              << f.cap.iterations << " steps, max |kappa| = " << f.cap.max_defect
              << ", max dihedral - pi = " << f.max_dihedral_excess << std::endl;
    std::vector<std::array<std::size_t, 3> > triangles;
    for(RF::Intrinsic_triangulation::Index g = 0; g < f.triangulation->number_of_faces(); ++g)
      triangles.push_back({{ std::size_t(f.triangulation->origin(3 * g)), std::size_t(f.triangulation->origin(3 * g + 1)),
                             std::size_t(f.triangulation->origin(3 * g + 2)) }});
    char name[64];
    std::snprintf(name, sizeof(name), "deformation_%04zu.obj", f.index);
    const std::vector<std::array<double, 2> > no_uvs;
    const std::vector<std::array<std::size_t, 3> > no_uv_indices;
    written = RF::IO::write_textured_obj(name, *f.positions, triangles, no_uvs, no_uv_indices,
                                         "conformal deformation frame, t = " + std::to_string(f.t)) == RF::Status::OK;
    return written; // false stops the sequence (Status::INTERRUPTED)
  };
  const RF::Deformation_result r = RF::compute_conformal_deformation(itr, k0, k1, settings, visitor);
  std::cout << "status: " << RF::status_name(r.status) << " (" << r.message << "), " << r.frames_done << " frames, "
            << r.seconds << " s" << std::endl;
  return (r && written) ? 0 : 1;
}
