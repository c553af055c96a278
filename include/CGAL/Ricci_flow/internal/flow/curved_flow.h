// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_FLOW_CURVED_FLOW_H
#define CGAL_RICCI_FLOW_INTERNAL_FLOW_CURVED_FLOW_H

// compute_ricci_flow() in a curved background geometry (Flow_settings::geometry): the checks of
// what the curved flows run, Gauss-Bonnet with area, the start, and Curved_vertex_scaling_flow.

#include <CGAL/Ricci_flow/Background_geometry.h>
#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/internal/flow/curved_vertex_scaling_flow.h>

#include <cmath>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// what the curved flows do not run, as the detail of INVALID_PARAMETER (empty: runnable)
inline std::string curved_flow_refusal(const Flow_settings& s, const Flow_target& target)
{
  if(s.geometry == Geometry::SPHERICAL)
    return " (the spherical flow is not implemented yet: its vertex-scaling energy is not convex, and the gradient flow du/dt = k* - k "
           "was measured to leave the round metric of a sphere triangulation from a start perturbed by 5%; genus 0 goes to the sphere "
           "through the Euclidean route, uniformize_sphere())";
  if(s.geometry != Geometry::HYPERBOLIC) return " (unknown background geometry)";
  if(s.conformal_scheme != Conformal_scheme::VERTEX_SCALING)
    return " (the hyperbolic and spherical flows run vertex scaling; the circle packings in curved geometry are not implemented yet)";
  if(s.precision != Precision::DOUBLE) return " (the hyperbolic and spherical flows run in double precision)";
  if(s.symmetric_double) return " (the hyperbolic and spherical flows have no symmetric double)";
  if(s.mollification > 0) return " (the hyperbolic and spherical flows have no mollification)";
  if(s.record_flips) return " (the hyperbolic and spherical flows do not record their flips)";
  if(target.has_cyclic_boundary()) return " (the cyclic boundary (Riemann map) is a Euclidean target)";
  return std::string();
}

template <class G>
Flow_result run_curved_flow(const Intrinsic_triangulation& itr, const Flow_target& target, std::vector<double>& u,
                            const Flow_settings& settings, const Flow_callbacks& callbacks,
                            std::vector<double>* final_lengths, Flow_geometry* geometry)
{
  typedef Intrinsic_triangulation::Index Index;
  Flow_result r;
  const std::size_t nv = itr.number_of_vertices();
  // Gauss-Bonnet with area where every vertex has a curvature target: sum k = 2 pi chi - K A
  bool all_curvature = true;
  double sum = 0;
  for(Index v = 0; v < Index(nv); ++v) {
    all_curvature = all_curvature && target.kind[v] == Flow_target::Kind::CURVATURE;
    sum += target.value[v];
  }
  double implied_area = -1;
  if(all_curvature) {
    const Gauss_bonnet gb = G::gauss_bonnet(sum, itr.euler_characteristic(), settings.accuracy);
    if(!gb.ok) {
      r.status = Status::GAUSS_BONNET_VIOLATED;
      r.message = std::string(status_message(r.status)) + " (the target curvatures sum to " + std::to_string(sum) +
                  ", which implies the area " + std::to_string(gb.implied_area) + " in " + geometry_name(G::kind) +
                  " geometry: it must be positive)";
      return r;
    }
    implied_area = gb.implied_area;
  }
  // the start: zeros, or with every curvature prescribed and a start of zeros, the constant u
  // that scales the small-triangle area to the implied one (A ~ e^{2u}), capped so that the
  // faces stay far from ideal (each below a tenth of pi)
  bool zero = true;
  for(double x : u) zero = zero && x == 0;
  if(u.size() != nv || zero) {
    u.assign(nv, 0.0);
    if(implied_area > 0) {
      double a0 = 0;
      for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
        double l[3];
        for(int m = 0; m < 3; ++m) l[m] = itr.length(itr.edge(Intrinsic_triangulation::next(3 * f + Index(m))));
        a0 += G::area(l);
      }
      const double wanted = (std::min)(implied_area, 0.1 * pi * double(itr.number_of_faces()));
      if(a0 > 0 && std::isfinite(a0)) u.assign(nv, 0.5 * std::log(wanted / a0));
    }
  }
  Curved_vertex_scaling_flow<G> flow(itr, target, settings, callbacks);
  r = flow.run(u);
  if(final_lengths || geometry) {
    Flow_geometry g = flow.geometry();
    if(final_lengths) *final_lengths = g.lengths;
    if(geometry) *geometry = std::move(g);
  }
  return r;
}

/// `compute_ricci_flow()` when `settings.geometry` is not Euclidean (the settings resolved)
inline Flow_result compute_curved_ricci_flow(const Intrinsic_triangulation& itr, const Flow_target& target, std::vector<double>& u,
                                             const Flow_settings& settings, const Flow_callbacks& callbacks,
                                             std::vector<double>* final_lengths, Flow_geometry* geometry)
{
  Flow_result r;
  const std::string refusal = curved_flow_refusal(settings, target);
  if(!refusal.empty()) {
    r.status = Status::INVALID_PARAMETER;
    r.message = std::string(status_message(r.status)) + refusal;
    return r;
  }
  if(target.kind.size() != itr.number_of_vertices() || target.value.size() != itr.number_of_vertices()) {
    r.status = Status::INVALID_PARAMETER;
    r.message = std::string(status_message(r.status)) + " (the target has the wrong size)";
    return r;
  }
  for(double x : target.value)
    if(!std::isfinite(x)) {
      r.status = Status::INVALID_PARAMETER;
      r.message = std::string(status_message(r.status)) + " (a target value is not finite)";
      return r;
    }
  try {
    if(settings.geometry == Geometry::HYPERBOLIC)
      return run_curved_flow<Hyperbolic_geometry>(itr, target, u, settings, callbacks, final_lengths, geometry);
    return run_curved_flow<Spherical_geometry>(itr, target, u, settings, callbacks, final_lengths, geometry);
  } catch(const std::bad_alloc&) {
    r = Flow_result();
    r.status = Status::OUT_OF_MEMORY;
    r.message = status_message(Status::OUT_OF_MEMORY);
    return r;
  }
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_FLOW_CURVED_FLOW_H
