// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target over the mesh readers, the input checks, and a few steps of the flow and the
// layout on what passes them: whatever the bytes, no crash, no hang, no sanitizer report, and
// every failure is a Status with a message.
//
// The first byte selects the format (value % 4: OFF, OBJ, PLY, STL), the rest is the file.
// Build with clang: cmake -DRICCI_FLOW_BUILD_FUZZERS=ON (see README); run
//   build-fuzz/bin/fuzz_polygon_soup -max_total_time=60 test/Ricci_flow/fuzz/seeds

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;

static void require(bool ok)
{
  if(!ok) std::abort(); // a broken contract is a finding
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1 || size > (1u << 20)) return 0;
  const char* b = reinterpret_cast<const char*>(data + 1);
  const char* e = reinterpret_cast<const char*>(data + size);
  RF::Polygon_soup soup;
  std::string detail;
  RF::Status s = RF::Status::OK;
  switch(data[0] % 4) {
  case 0: s = RF::IO::internal::parse_off(b, e, soup, &detail); break;
  case 1: s = RF::IO::internal::parse_obj(b, e, soup, &detail); break;
  case 2: s = RF::IO::internal::parse_ply(b, e, soup, &detail); break;
  default: s = RF::IO::internal::parse_stl(b, e, soup, &detail); break;
  }
  require(s == RF::Status::OK || std::string(RF::status_message(s)).size() > 0);
  if(s != RF::Status::OK) return 0;
  RF::Input_check_options options;
  options.allow_isolated_vertices = true;
  RF::Intrinsic_triangulation itr;
  const RF::Input_report in = RF::make_intrinsic_triangulation(soup, itr, options);
  require(!in.message.empty());
  if(!in) { require(itr.number_of_faces() == 0); return 0; }
  require(itr.number_of_faces() == soup.polygons.size());
  if(itr.number_of_faces() > 5000) return 0;
  // a few steps of every flow the disk program offers; the statuses are whatever they are, but
  // an OK result must meet the accuracy and an OK layout must be injective
  RF::Flow_settings settings;
  settings.number_of_iterations = 4;
  const bool disk = itr.number_of_boundary_loops() == 1 && itr.euler_characteristic() == 1;
  for(int mode = 0; mode < 3; ++mode) {
    RF::Flow_target target = mode == 0 ? RF::make_free_boundary_target(itr)
                           : mode == 1 ? RF::make_riemann_map_target(itr)
                                       : RF::make_free_boundary_target(itr);
    settings.flow_method = mode == 2 ? RF::Flow_method::GRADIENT_FLOW : RF::Flow_method::NEWTON;
    if(disk) {
      const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, target, settings);
      require(!r.message.empty());
      if(r) {
        require(r.flow.max_curvature_error <= settings.accuracy);
        require(r.layout.injective && r.corner_uv.size() == itr.number_of_halfedges());
        for(const auto& p : r.corner_uv) require(std::isfinite(p[0]) && std::isfinite(p[1]));
      }
    } else if(mode != 1) {
      std::vector<double> u;
      const RF::Flow_result r = RF::compute_ricci_flow(itr, target, u, settings);
      require(!r.message.empty());
      if(r) require(r.max_curvature_error <= settings.accuracy);
    }
  }
  return 0;
}
