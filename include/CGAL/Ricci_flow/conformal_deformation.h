// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_CONFORMAL_DEFORMATION_H
#define CGAL_RICCI_FLOW_CONFORMAL_DEFORMATION_H

/// \file conformal_deformation.h
/// Conformal deformation sequences (the paper's Algorithm 3): a disk flowed from a flat target
/// k0 to a convex target k1 along k(t) = (1 - t) k0 + t k1, every frame embedded as a convex cap.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/convex_cap_embedding.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h> // internal::four_area
#include <CGAL/Ricci_flow/layout_planar.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
Per vertex of `tri`, one third of the areas of its incident faces in the metric `lengths` (one
length per edge of `tri`; Kahan's stable Heron formula, 0 for a degenerate face).
*/
inline std::vector<double> barycentric_vertex_areas(const Intrinsic_triangulation& tri, const std::vector<double>& lengths)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<double> area(tri.number_of_vertices(), 0.0);
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    const double A = 0.25 * internal::four_area(lengths[tri.edge(3 * f)], lengths[tri.edge(3 * f + 1)], lengths[tri.edge(3 * f + 2)]);
    for(int k = 0; k < 3; ++k) area[tri.origin(3 * f + Index(k))] += A / 3;
  }
  return area;
}

/*!
\ingroup PkgRicciFlowRef
The total area of the metric `lengths` on `tri` (the sum of `barycentric_vertex_areas()`).
*/
inline double total_area(const Intrinsic_triangulation& tri, const std::vector<double>& lengths)
{
  double a = 0;
  for(double x : barycentric_vertex_areas(tri, lengths)) a += x;
  return a;
}

/*!
\ingroup PkgRicciFlowRef
Scales the lengths of `geometry` so that its metric has the area `area` (the flow fixes the scale
at its gauge vertex only) and returns the factor applied; 1 (nothing changed) if either area is
not positive.
*/
inline double scale_to_area(Flow_geometry& geometry, double area)
{
  const double a = total_area(geometry.triangulation, geometry.lengths);
  if(!(a > 0) || !(area > 0)) return 1;
  const double scale = std::sqrt(area / a);
  for(double& l : geometry.lengths) l *= scale;
  return scale;
}

/*!
\ingroup PkgRicciFlowRef
The flat target of a disk: 0 at the interior vertices and 2 pi / m at each of its m boundary
vertices (the start k0 of a deformation sequence).
*/
inline std::vector<double> flat_disk_curvature(const Intrinsic_triangulation& itr)
{
  const double pi = internal::pi_of<double>();
  typedef Intrinsic_triangulation::Index Index;
  std::size_t m = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) m += itr.is_boundary_vertex(v);
  std::vector<double> k(itr.number_of_vertices(), 0.0);
  if(m == 0) return k;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    if(itr.is_boundary_vertex(v)) k[v] = 2 * pi / double(m);
  return k;
}

/*!
\ingroup PkgRicciFlowRef
The convex target of a disk for a cap with parameter `eps` in (0, 1): the interior curvature is
proportional to the vertex areas of the input metric and sums to (1 - eps) 2 pi; the boundary
geodesic curvature eps 2 pi is shared in proportion to boundary length (half of each incident
boundary edge). Gauss-Bonnet holds for a disk; every interior target is positive and every
boundary angle sum pi - k_v is below pi, so the flowed metric is convex with a strictly convex
boundary (the input of `convex_cap_embedding()`). Small eps gives caps with nearly vertical walls.
A disk without interior vertices has no interior curvature to carry: its only convex cap is a
flat convex polygon, so the whole 2 pi goes to the boundary, in proportion to length (Gauss-Bonnet
again), whatever eps.
*/
inline std::vector<double> convex_cap_curvature(const Intrinsic_triangulation& itr, double eps)
{
  const double pi = internal::pi_of<double>();
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t nv = itr.number_of_vertices();
  const std::vector<double> area = barycentric_vertex_areas(itr, itr.lengths());
  std::vector<double> half_boundary(nv, 0.0);
  double perimeter = 0, interior_area = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h)
    if(itr.is_boundary_halfedge(h)) {
      const double l = itr.length(itr.edge(h));
      perimeter += l;
      half_boundary[itr.origin(h)] += l / 2;
      half_boundary[itr.target(h)] += l / 2;
    }
  bool has_interior = false;
  for(Index v = 0; v < Index(nv); ++v)
    if(!itr.is_boundary_vertex(v)) { interior_area += area[v]; has_interior = true; }
  const double boundary_share = has_interior ? eps : 1.0; // no interior vertex: a flat convex polygon
  std::vector<double> k(nv, 0.0);
  for(Index v = 0; v < Index(nv); ++v)
    k[v] = itr.is_boundary_vertex(v) ? (perimeter > 0 ? boundary_share * 2 * pi * half_boundary[v] / perimeter : 0.0)
                                     : (interior_area > 0 ? (1 - eps) * 2 * pi * area[v] / interior_area : 0.0);
  return k;
}

/*!
\ingroup PkgRicciFlowRef
How far the polyhedral surface over `tri` with vertex positions `positions` (one per vertex of
`tri`, with the cap above its base: counterclockwise faces seen from above) is from being convex:
the largest theta_e - pi over the interior edges, theta_e the interior dihedral angle of edge e
computed from the positions (negative: every edge strictly convex). `NaN` if a face is
degenerate or the sizes do not match.
*/
inline double max_dihedral_excess(const Intrinsic_triangulation& tri, const std::vector<std::array<double, 3> >& positions)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const double pi = internal::pi_of<double>();
  if(positions.size() != tri.number_of_vertices()) return std::numeric_limits<double>::quiet_NaN();
  auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
  };
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  double worst = -std::numeric_limits<double>::infinity();
  for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
    if(tri.is_boundary_edge(e)) continue;
    const Index g = tri.edge_halfedge(e), t = tri.twin(g);
    const auto& a = positions[tri.origin(g)];
    const auto& b = positions[tri.target(g)];
    const auto& c = positions[tri.origin(Itr::prev(g))];
    const auto& d = positions[tri.origin(Itr::prev(t))];
    const std::array<double, 3> n1 = cross(sub(b, a), sub(c, a)); // face (a, b, c)
    const std::array<double, 3> n2 = cross(sub(a, b), sub(d, b)); // face (b, a, d)
    const double m1 = std::sqrt(dot(n1, n1)), m2 = std::sqrt(dot(n2, n2));
    if(!(m1 > 0) || !(m2 > 0)) return std::numeric_limits<double>::quiet_NaN();
    const std::array<double, 3> ab = sub(b, a);
    const double lab = std::sqrt(dot(ab, ab));
    // angle between the outward normals, signed: positive when d lies below the plane of (a, b, c)
    // (the edge bends down, convex), negative when the edge is reflex
    const double sin_phi = dot(cross(n1, n2), ab) / (m1 * m2 * lab);
    const double cos_phi = dot(n1, n2) / (m1 * m2);
    const double phi = std::atan2(sin_phi, cos_phi); // turning angle of the normal across e
    const double theta = pi - phi;                     // interior dihedral angle
    worst = (std::max)(worst, theta - pi);
  }
  return worst;
}

/*!
\ingroup PkgRicciFlowRef
Settings of `compute_conformal_deformation()`.
*/
struct Deformation_settings
{
  /// the number N >= 2 of frames; frame i has t_i = (i / (N - 1))^2 (dense near t = 0, where the
  /// heights grow like sqrt(t): then they grow about linearly with i)
  std::size_t frames = 10;
  /// the flow of every frame (warm-started from the previous frame's u). The default has flips
  /// on: the targets move the metric far from the input's triangulation
  Flow_settings flow = [] { Flow_settings s; s.edge_flips = true; return s; }();
  /// the cap embedding of every frame t > 0 (`initial_heights` is set by the sequence: the
  /// heights of the previous frame; its `visitor` is called within every frame)
  Cap_settings cap;
  /// scale every frame's metric to the area of the input metric (the flow fixes the scale at the
  /// gauge vertex only; without this the frames shrink or grow)
  bool normalize_area = true;
  /// stop with `Status::TIME_LIMIT_REACHED` after this many seconds in all (0: no limit)
  double maximum_running_time = 0;
  /// the visitor of every frame's flow (progress within long frames); empty functions are not called
  Flow_callbacks flow_callbacks;
};

/*!
\ingroup PkgRicciFlowRef
One frame of a deformation sequence, as the visitor of `compute_conformal_deformation()` sees it
(the references are valid during the call only).
*/
struct Deformation_frame
{
  std::size_t index = 0;                  ///< frame number, 0 .. N - 1
  double t = 0;                           ///< the parameter of k(t) = (1 - t) k0 + t k1
  const std::vector<double>* target = nullptr; ///< k(t), per vertex of the input triangulation
  Flow_result flow;                       ///< the flow to k(t)
  double area_scale = 1;                  ///< the factor applied to the flowed lengths
  /// the flowed metric (scaled): the triangulation the flow ended on and its lengths
  const Flow_geometry* geometry = nullptr;
  /// frame 0 (t = 0, flat): the planar layout at z = 0 (`cap` is then empty: `cap.iterations` 0,
  /// `cap.max_defect` 0); frames t > 0: the cap embedding of the flowed metric
  Cap_result cap;
  /// one position per vertex: the cap (or, at t = 0, the planar layout)
  const std::vector<std::array<double, 3> >* positions = nullptr;
  /// the triangulation whose faces are the planar pieces of `positions` (the cap's, or the flow's at t = 0)
  const Intrinsic_triangulation* triangulation = nullptr;
  /// `max_dihedral_excess()` of the frame: <= the cap's flip tolerance (plus rounding) on success
  double max_dihedral_excess = 0;
  double seconds = 0;                     ///< time spent on this frame
};

/*!
\ingroup PkgRicciFlowRef
The outcome of `compute_conformal_deformation()`.
*/
struct Deformation_result
{
  /// `OK`, or the status of the first frame that failed (its flow's, its layout's or its cap's),
  /// `INVALID_PARAMETER` (settings, target sizes), `EMPTY_MESH`, `WRONG_TOPOLOGY` (not a disk),
  /// `TIME_LIMIT_REACHED`, `INTERRUPTED` (the visitor returned false), `OUT_OF_MEMORY`
  Status status = Status::OK;
  std::string message;                     ///< details (the failing frame and t)
  std::size_t frames_done = 0;             ///< frames passed to the visitor
  std::size_t failed_frame = std::size_t(-1); ///< the frame that failed, if one did
  std::size_t flow_iterations = 0;         ///< over all frames
  std::size_t cap_iterations = 0;          ///< over all frames
  std::size_t cap_flips = 0;               ///< over all frames
  double max_defect = 0;                   ///< the largest final max |kappa| over the frames
  double max_dihedral_excess = -std::numeric_limits<double>::infinity(); ///< over the frames t > 0
  double seconds = 0;                      ///< in all
  /// the frame that failed (if one did): its flow, and its cap embedding (the partial state that
  /// `Cap_result` documents) if the flow succeeded
  Flow_result failed_flow;
  Cap_result failed_cap; ///< see `failed_flow`
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

/*!
\ingroup PkgRicciFlowRef
The conformal deformation sequence of the paper's Algorithm 3 on the disk `itr`: for the frames
t_i of `settings.frames`, the metric of target k(t_i) = (1 - t_i) `k0` + t_i `k1` (conformal to
the input: a vertex-scaling flow with flips, warm-started from the previous frame's u), scaled to
the input's area, and its embedding as a convex cap (`convex_cap_embedding()`, warm-started from
the previous frame's heights), every frame passed to `visitor` (which may be empty; returning
false stops with `Status::INTERRUPTED`). Frame 0 must be flat, `k0` zero inside (for example
`flat_disk_curvature()`); it is laid out in the plane (`layout_planar()`) at z = 0. `k1` must give
a convex metric with a strictly convex boundary (for example `convex_cap_curvature()`); so does
every k(t), t > 0. The sequence stops at the first frame that fails, with that frame's status.
*/
inline Deformation_result compute_conformal_deformation(const Intrinsic_triangulation& itr,
                                                        const std::vector<double>& k0, const std::vector<double>& k1,
                                                        const Deformation_settings& settings,
                                                        const std::function<bool(const Deformation_frame&)>& visitor)
{
  typedef Intrinsic_triangulation::Index Index;
  typedef std::chrono::steady_clock Clock;
  const Clock::time_point start = Clock::now();
  auto elapsed = [&start]() { return std::chrono::duration<double>(Clock::now() - start).count(); };
  Deformation_result r;
  auto fail = [&](Status s, const std::string& detail) {
    r.status = s;
    r.message = std::string(status_message(s)) + (detail.empty() ? std::string() : " (" + detail + ")");
    r.seconds = elapsed();
    return r;
  };
  try {
    const std::size_t nv = itr.number_of_vertices();
    if(settings.frames < 2) return fail(Status::INVALID_PARAMETER, "frames must be at least 2");
    if(k0.size() != nv || k1.size() != nv) return fail(Status::INVALID_PARAMETER, "k0 and k1 need one value per vertex");
    if(!(settings.maximum_running_time >= 0)) return fail(Status::INVALID_PARAMETER, "maximum_running_time must be >= 0");
    if(itr.number_of_faces() == 0) return fail(Status::EMPTY_MESH, "");
    if(itr.number_of_boundary_loops() != 1 || itr.euler_characteristic() != 1) return fail(Status::WRONG_TOPOLOGY, "a deformation to a convex cap needs a disk");
    for(Index v = 0; v < Index(nv); ++v)
      if(!itr.is_boundary_vertex(v) && k0[v] != 0) return fail(Status::INVALID_PARAMETER, "k0 must be flat (0) at the interior vertices");

    const double a0 = total_area(itr, itr.lengths());
    std::vector<double> u, heights, k(nv);
    for(std::size_t i = 0; i < settings.frames; ++i) {
      const Clock::time_point frame_start = Clock::now();
      if(settings.maximum_running_time > 0 && elapsed() > settings.maximum_running_time) {
        r.failed_frame = i;
        return fail(Status::TIME_LIMIT_REACHED, "before frame " + std::to_string(i));
      }
      Deformation_frame f;
      f.index = i;
      const double x = double(i) / double(settings.frames - 1);
      f.t = x * x;
      for(std::size_t v = 0; v < nv; ++v) k[v] = (1 - f.t) * k0[v] + f.t * k1[v];
      f.target = &k;
      const std::string where = "frame " + std::to_string(i) + ", t = " + std::to_string(f.t);
      auto frame_fail = [&](Status s, const std::string& what) {
        r.failed_frame = i;
        return fail(s, where + ": " + what);
      };
      Flow_geometry geometry;
      f.flow = compute_ricci_flow(itr, make_curvature_target(itr, k), u, settings.flow, settings.flow_callbacks, nullptr, &geometry);
      r.flow_iterations += f.flow.iterations;
      if(f.flow.status != Status::OK) { r.failed_flow = f.flow; return frame_fail(f.flow.status, "flow: " + f.flow.message); }
      if(settings.normalize_area) f.area_scale = scale_to_area(geometry, a0);
      f.geometry = &geometry;
      std::vector<std::array<double, 3> > positions;
      if(i == 0 && f.t == 0) {
        std::vector<std::array<double, 2> > corner_uv;
        const Layout_result lr = layout_planar(geometry.triangulation, geometry.lengths, corner_uv);
        if(lr.status != Status::OK) { r.failed_flow = f.flow; return frame_fail(lr.status, "layout: " + lr.message); }
        positions.assign(nv, std::array<double, 3>{{0.0, 0.0, 0.0}});
        for(Index c = 0; c < Index(geometry.triangulation.number_of_halfedges()); ++c) {
          positions[geometry.triangulation.origin(c)][0] = corner_uv[c][0];
          positions[geometry.triangulation.origin(c)][1] = corner_uv[c][1];
        }
        f.triangulation = &geometry.triangulation;
        f.max_dihedral_excess = max_dihedral_excess(geometry.triangulation, positions);
      } else {
        Cap_settings cs = settings.cap;
        cs.initial_heights = heights;
        if(settings.maximum_running_time > 0) {
          const double left = settings.maximum_running_time - elapsed();
          cs.maximum_running_time = cs.maximum_running_time > 0 ? (std::min)(cs.maximum_running_time, left) : left;
          if(!(cs.maximum_running_time > 0)) cs.maximum_running_time = 1e-9;
        }
        f.cap = convex_cap_embedding(geometry.triangulation, geometry.lengths, cs);
        r.cap_iterations += f.cap.iterations;
        r.cap_flips += f.cap.flips;
        if(f.cap.status != Status::OK) {
          r.failed_flow = f.flow;
          r.failed_cap = std::move(f.cap);
          return frame_fail(r.failed_cap.status, "cap: " + r.failed_cap.message);
        }
        heights = f.cap.heights;
        positions = f.cap.positions;
        f.triangulation = &f.cap.triangulation;
        f.max_dihedral_excess = max_dihedral_excess(f.cap.triangulation, positions);
        r.max_defect = (std::max)(r.max_defect, f.cap.max_defect);
        r.max_dihedral_excess = (std::max)(r.max_dihedral_excess, f.max_dihedral_excess);
      }
      f.positions = &positions;
      f.seconds = std::chrono::duration<double>(Clock::now() - frame_start).count();
      ++r.frames_done;
      if(visitor && !visitor(f)) { r.failed_frame = i; return fail(Status::INTERRUPTED, where); }
    }
    r.status = Status::OK;
    r.message = status_message(Status::OK);
    r.seconds = elapsed();
    return r;
  } catch(const std::bad_alloc&) {
    return fail(Status::OUT_OF_MEMORY, "");
  }
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_CONFORMAL_DEFORMATION_H
