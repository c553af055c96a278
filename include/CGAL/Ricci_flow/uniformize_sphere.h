// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_UNIFORMIZE_SPHERE_H
#define CGAL_RICCI_FLOW_UNIFORMIZE_SPHERE_H

/// \file uniformize_sphere.h
/// Discrete uniformization of a closed genus-0 surface onto the unit sphere: one vertex sent to
/// infinity, the rest flattened by vertex scaling with the boundary condition that makes the
/// punctured surface's stereographic image exact, inverse stereographic projection, and the
/// Moebius normalisation (area-weighted centre at the origin, principal axes).

#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/layout_planar.h>
#include <CGAL/Ricci_flow/surface_topology.h>
#include <CGAL/Ricci_flow/internal/topology/mobius_normalization.h>
#include <CGAL/Ricci_flow/internal/topology/sphere_checks.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The map of a closed genus-0 surface onto the unit sphere (`uniformize_sphere()`).
*/
struct Sphere_uniformization_result
{
  typedef Intrinsic_triangulation::Index Index;
  Status status = Status::OK;   ///< the first failing stage's status, or OK
  std::string message;          ///< its message
  Flow_result flow;             ///< the flow of the punctured surface
  Layout_result layout;         ///< its planar layout (before the inverse stereographic projection)
  Index infinity_vertex = Intrinsic_triangulation::null(); ///< the vertex sent to infinity (the south pole before the normalisation)
  /// per vertex of the input triangulation: its position on the unit sphere
  std::vector<std::array<double, 3> > positions;
  /// the final triangulation of the sphere (the flow's flipped triangulation of the punctured
  /// surface and the star of `infinity_vertex`), as vertex triples of the input triangulation
  std::vector<std::array<Index, 3> > faces;
  std::size_t inverted_faces = 0;      ///< faces of `faces` not positively oriented on the sphere (exact sign of det[a, b, c])
  std::size_t input_faces_flipped = 0; ///< input faces not positively oriented when drawn with `positions` (exact)
  double covering_degree = 0;          ///< sum of the spherical areas of `faces` over 4 pi (1 for a map onto the sphere)
  bool injective = false;              ///< no inverted face and covering degree 1: a homeomorphism onto the sphere
  std::size_t infinity_attempts = 0;   ///< vertices tried at infinity (the last is `infinity_vertex`)
  std::size_t mobius_iterations = 0;   ///< Newton steps of the Moebius normalisation
  double mobius_residual = 0;          ///< |area-weighted centre| after it
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

namespace internal {

/// how many vertices `uniformize_sphere()` tries at infinity before it gives up: each failed try
/// costs one flow, and on the corpus meshes where the first fails the next ones fail as well
const std::size_t infinity_attempts = 4;

/// the default vertex at infinity: the one whose edges (spokes) are most nearly of one length
/// (smallest longest/shortest ratio; smallest index on ties), so that its star is round
inline std::vector<Intrinsic_triangulation::Index> infinity_candidates(const Intrinsic_triangulation& itr)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<double> ratio(itr.number_of_vertices());
  std::vector<Index> order(itr.number_of_vertices());
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    itr.for_each_outgoing(v, [&](Index h) { lo = (std::min)(lo, itr.length(itr.edge(h))); hi = (std::max)(hi, itr.length(itr.edge(h))); });
    ratio[v] = hi / lo;
    order[v] = v;
  }
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return ratio[a] < ratio[b]; });
  return order;
}

/// the surface without the open star of `w`, as a triangulation whose vertex v has input_vertex(v)
/// the vertex of `itr` and face f input_face(f) the face of `itr`; false if it is not a disk
inline bool puncture(const Intrinsic_triangulation& itr, Intrinsic_triangulation::Index w, Intrinsic_triangulation& D)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  std::vector<Index> new_face(itr.number_of_faces(), null), new_vertex(itr.number_of_vertices(), null);
  std::vector<Index> origin, twin, input_vertex, input_face;
  std::vector<double> length;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    bool star = false;
    for(int k = 0; k < 3; ++k) star = star || itr.origin(3 * f + Index(k)) == w;
    if(star) continue;
    new_face[f] = Index(input_face.size());
    input_face.push_back(f);
  }
  for(Index f : input_face)
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k), v = itr.origin(h);
      if(new_vertex[v] == null) { new_vertex[v] = Index(input_vertex.size()); input_vertex.push_back(v); }
      origin.push_back(new_vertex[v]);
      const Index t = itr.twin(h);
      twin.push_back(new_face[Intrinsic_triangulation::face(t)] == null ? null : 3 * new_face[Intrinsic_triangulation::face(t)] + t % 3);
      length.push_back(itr.length(itr.edge(h)));
    }
  if(D.assign(origin, twin, length, input_vertex, input_face, false) != Status::OK) return false;
  return D.number_of_boundary_loops() == 1 && D.euler_characteristic() == 1;
}

/// the area of a triangle from its side lengths (Kahan's form of Heron's formula)
inline double triangle_area(double a, double b, double c)
{
  if(a < b) std::swap(a, b);
  if(a < c) std::swap(a, c);
  if(b < c) std::swap(b, c);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? 0.25 * std::sqrt(p) : 0.0;
}

/// per vertex, one third of the areas of its faces in the metric of `itr`
inline std::vector<double> vertex_areas(const Intrinsic_triangulation& itr)
{
  std::vector<double> a(itr.number_of_vertices(), 0.0);
  for(Intrinsic_triangulation::Index f = 0; f < Intrinsic_triangulation::Index(itr.number_of_faces()); ++f) {
    const double A = triangle_area(itr.length(itr.edge(3 * f)), itr.length(itr.edge(3 * f + 1)), itr.length(itr.edge(3 * f + 2)));
    for(int k = 0; k < 3; ++k) a[itr.origin(3 * f + Intrinsic_triangulation::Index(k))] += A / 3;
  }
  return a;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

maps the closed genus-0 surface `itr` onto the unit sphere by vertex scaling, with the flow's
flips (`settings.edge_flips`; recommended). The vertex w = `infinity_vertex` (default: the vertex
whose edges are most nearly of one length) is sent to infinity: the rest D, the surface without the
open star of w, is flattened with the Dirichlet condition u_a = -2 log l_wa (up to one constant) at
the neighbours a of w and curvature 0 inside. That is the vertex-scaled image of the input under a
stereographic projection from w: an inversion centred at w scales every length by
r^2/(|x_i - w| |x_j - w|), a vertex scaling with exp(u_i/2) = r/l_wi, and the boundary edges of D
are Delaunay in the limit (their opposite angle in the star tends to 0). D is laid out in the
plane (`layout_planar()`), mapped to the sphere by the inverse stereographic projection (w at the
south pole), and normalised by the Moebius transformation that puts the area-weighted centre
(weights: the input's vertex areas, a third of the incident face areas) at the origin, a hyperbolic
translation of the ball found by Newton's method (`internal::centre_on_sphere()`); it exists and
is unique up to rotation (Hersch). With `input_points` (per vertex of `itr`, its 3D position) the
rotation is then fixed by the area-weighted principal axes (`internal::align_principal_axes()`).

When the input's vertices lie on a sphere and its triangulation is their convex hull, the result
is a Moebius image of the input (vertex scaling is Moebius invariant): the tests check the
cross-ratios to 1e-8.

The checks are exact: every face of the final triangulation positively oriented on the sphere
(sign of det[a, b, c]), and the spherical areas summing to 4 pi (degree 1); the map is then a
homeomorphism (`injective`). Fails with `WRONG_TOPOLOGY` (not a closed genus-0 surface, or the star
of the vertex at infinity does not leave a disk), the flow's statuses, the layout's, or
`LAYOUT_NOT_INJECTIVE` when a face is inverted on the sphere (the result then holds the map).
*/
inline Sphere_uniformization_result uniformize_sphere(const Intrinsic_triangulation& itr, const Flow_settings& settings = Flow_settings(),
                                                      const Flow_callbacks& callbacks = Flow_callbacks(),
                                                      const std::vector<std::array<double, 3> >* input_points = nullptr,
                                                      Intrinsic_triangulation::Index infinity_vertex = Intrinsic_triangulation::null())
{
  typedef Intrinsic_triangulation::Index Index;
  Sphere_uniformization_result r;
  auto fail = [&r](Status s, const std::string& detail) {
    r.status = s; r.message = std::string(status_message(s)) + detail; return r;
  };
  auto fail_with = [&r](Status s, const std::string& message) { r.status = s; r.message = message; return r; };
  const Surface_topology top = surface_topology(itr);
  if(top.faces == 0) return fail(Status::EMPTY_MESH, "");
  if(!top.closed() || top.genus != 0)
    return fail(Status::WRONG_TOPOLOGY, " (the sphere map needs a closed genus-0 surface; found genus " + std::to_string(top.genus) +
                                        " and " + std::to_string(top.boundary_loops) + " boundary loops)");
  try {
    // the vertices tried at infinity: the given one, or the first candidates whose star leaves a
    // disk. The flat image of the punctured surface must be convex at the link of the vertex at
    // infinity (the faces at infinity are half-planes) and the flow cannot flip the spokes, so a
    // flow stopped by a degenerating face is tried again from the next candidate
    std::vector<Index> tries;
    if(infinity_vertex != Intrinsic_triangulation::null()) {
      if(infinity_vertex >= itr.number_of_vertices()) return fail(Status::INVALID_PARAMETER, " (the vertex at infinity does not exist)");
      tries.push_back(infinity_vertex);
    } else {
      Intrinsic_triangulation probe;
      for(Index w : internal::infinity_candidates(itr)) {
        if(tries.size() == internal::infinity_attempts) break;
        if(internal::puncture(itr, w, probe)) tries.push_back(w);
      }
      if(tries.empty()) return fail(Status::WRONG_TOPOLOGY, " (no vertex whose star leaves a disk)");
    }
    Intrinsic_triangulation D;
    Flow_geometry g;
    std::size_t earlier_flips = 0, earlier_iterations = 0;
    for(std::size_t attempt = 0; attempt < tries.size(); ++attempt) {
      const Index w = tries[attempt];
      if(!internal::puncture(itr, w, D))
        return fail(Status::WRONG_TOPOLOGY, " (the surface without the star of the vertex at infinity is not a disk)");
      r.infinity_vertex = infinity_vertex = w;
      r.infinity_attempts = attempt + 1;
      // Dirichlet condition u_a = -2 log l_wa + c on the link of w (c: u near 0), flat inside
      std::vector<double> spoke(D.number_of_vertices(), 0.0);
      {
        std::vector<double> by_vertex(itr.number_of_vertices(), 0.0);
        itr.for_each_outgoing(w, [&](Index h) { by_vertex[itr.target(h)] = itr.length(itr.edge(h)); });
        for(Index d = 0; d < Index(D.number_of_vertices()); ++d) spoke[d] = by_vertex[D.input_vertex(d)];
      }
      double log_mean = 0;
      std::size_t m = 0;
      for(Index d = 0; d < Index(D.number_of_vertices()); ++d) if(D.is_boundary_vertex(d)) { log_mean += std::log(spoke[d]); ++m; }
      log_mean /= double(m);
      Flow_target target = make_free_boundary_target(D);
      for(Index d = 0; d < Index(D.number_of_vertices()); ++d)
        if(D.is_boundary_vertex(d)) target.value[d] = -2 * (std::log(spoke[d]) - log_mean);
      // the start: the vertex scaling of an inversion centred at w, exp(u_i/2) = 1/d_i with d_i the
      // distance to w (Euclidean with `input_points`: the inverted points then realise the start, so
      // every triangle inequality holds; else along the edges); it meets the Dirichlet values on the link
      std::vector<double> u(D.number_of_vertices(), 0.0);
      {
        std::vector<double> d(itr.number_of_vertices(), std::numeric_limits<double>::infinity());
        if(input_points && input_points->size() == itr.number_of_vertices()) {
          const std::array<double, 3>& o = (*input_points)[w];
          for(Index v = 0; v < Index(d.size()); ++v) {
            const std::array<double, 3>& p = (*input_points)[v];
            d[v] = std::sqrt((p[0] - o[0]) * (p[0] - o[0]) + (p[1] - o[1]) * (p[1] - o[1]) + (p[2] - o[2]) * (p[2] - o[2]));
          }
        } else {
          Homotopy_basis tree; // (only its shortest-path distances; the surface is closed)
          if(compute_homotopy_basis(itr, itr.lengths(), w, tree) == Status::OK) d = tree.distance;
        }
        for(Index v = 0; v < Index(D.number_of_vertices()); ++v) {
          const double dv = D.is_boundary_vertex(v) ? spoke[v] : d[D.input_vertex(v)];
          u[v] = (dv > 0 && std::isfinite(dv)) ? -2 * (std::log(dv) - log_mean) : 0.0;
        }
      }
      g = Flow_geometry();
      r.flow = compute_ricci_flow(D, target, u, settings, callbacks, nullptr, &g);
      r.flow.flips += earlier_flips;
      r.flow.iterations += earlier_iterations;
      earlier_flips = r.flow.flips;
      earlier_iterations = r.flow.iterations;
      if(r.flow.status != Status::TRIANGLE_INEQUALITY_VIOLATED) break;
    }
    const Index w = infinity_vertex;
    if(!r.flow) return fail_with(r.flow.status, r.flow.message);
    const Intrinsic_triangulation& T = g.triangulation;
    std::vector<std::array<double, 2> > corner_uv;
    r.layout = layout_planar(T, g.lengths, corner_uv);
    if(r.layout.status != Status::OK && r.layout.status != Status::LAYOUT_NOT_INJECTIVE && r.layout.status != Status::LAYOUT_BOUNDARY_NOT_SIMPLE)
      return fail_with(r.layout.status, r.layout.message);
    // planar positions, centred and scaled so that half of the input's area lies inside the unit circle
    const std::vector<double> area = internal::vertex_areas(itr);
    const std::size_t nv = itr.number_of_vertices();
    std::vector<std::array<double, 2> > z(nv, std::array<double, 2>{{0.0, 0.0}});
    for(Index c = 0; c < Index(T.number_of_halfedges()); ++c) z[D.input_vertex(T.origin(c))] = corner_uv[c];
    {
      double cx = 0, cy = 0, tw = 0;
      for(Index v = 0; v < Index(nv); ++v) if(v != w) { cx += area[v] * z[v][0]; cy += area[v] * z[v][1]; tw += area[v]; }
      cx /= tw; cy /= tw;
      std::vector<std::pair<double, double> > radius; // (|z - c|, area)
      for(Index v = 0; v < Index(nv); ++v) if(v != w) radius.emplace_back(std::hypot(z[v][0] - cx, z[v][1] - cy), area[v]);
      std::sort(radius.begin(), radius.end());
      double acc = 0, median = 1;
      for(const auto& p : radius) { acc += p.second; if(acc >= 0.5 * tw) { median = p.first; break; } }
      if(!(median > 0)) median = 1;
      for(auto& p : z) { p[0] = (p[0] - cx) / median; p[1] = (p[1] - cy) / median; }
    }
    // inverse stereographic projection from the south pole (orientation-preserving: the plane
    // seen from above, the sphere from outside): z -> (2z, 1 - |z|^2) / (1 + |z|^2), w at the south pole
    std::vector<internal::Point3> x(nv);
    for(Index v = 0; v < Index(nv); ++v) {
      if(v == w) { x[v] = {{0.0, 0.0, -1.0}}; continue; }
      const double s = z[v][0] * z[v][0] + z[v][1] * z[v][1];
      x[v] = {{2 * z[v][0] / (s + 1), 2 * z[v][1] / (s + 1), (1 - s) / (1 + s)}};
    }
    const internal::Mobius_normalization_report mr = internal::centre_on_sphere(x, area);
    r.mobius_iterations = mr.iterations;
    r.mobius_residual = mr.residual;
    if(input_points && input_points->size() == nv) internal::align_principal_axes(x, *input_points, area);
    r.positions = x;
    // the final triangulation of the sphere and the exact checks
    for(Index f = 0; f < Index(T.number_of_faces()); ++f)
      r.faces.push_back({{D.input_vertex(T.origin(3 * f)), D.input_vertex(T.origin(3 * f + 1)), D.input_vertex(T.origin(3 * f + 2))}});
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      const Index a = itr.origin(3 * f), b = itr.origin(3 * f + 1), c = itr.origin(3 * f + 2);
      if(a == w || b == w || c == w) r.faces.push_back({{a, b, c}});
    }
    const internal::Sphere_check sc = internal::check_on_sphere(r.positions, r.faces);
    r.inverted_faces = sc.inverted;
    r.covering_degree = sc.degree;
    r.injective = sc.inverted == 0 && std::abs(sc.degree - 1) < 1e-6;
    std::vector<std::array<Index, 3> > input_faces(itr.number_of_faces());
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) input_faces[f] = {{itr.origin(3 * f), itr.origin(3 * f + 1), itr.origin(3 * f + 2)}};
    r.input_faces_flipped = internal::check_on_sphere(r.positions, input_faces).inverted;
  } catch(const std::bad_alloc&) {
    r.positions.clear();
    return fail(Status::OUT_OF_MEMORY, "");
  }
  if(!r.layout) return fail_with(r.layout.status, r.layout.message);
  if(!r.injective)
    return fail(Status::LAYOUT_NOT_INJECTIVE, " (on the sphere: " + std::to_string(r.inverted_faces) + " inverted faces, covering degree " +
                                              std::to_string(r.covering_degree) + ")");
  r.status = Status::OK;
  r.message = status_message(Status::OK);
  return r;
}

/*!
\ingroup PkgRicciFlowRef
checks `tm` (a closed genus-0 triangle mesh, any `FaceGraph`), maps it onto the unit sphere with
`uniformize_sphere()` (the rotation fixed by the input's principal axes) and writes the sphere
position of every vertex into `sphere_map` (a writable vertex property map whose value type is
constructible from three doubles); nothing is written unless the status is `OK`. Named
parameters: those of `compute_ricci_flow(const TriangleMesh&, const NamedParameters&)` that set
the flow (`edge_flips`, `accuracy`, ...).
*/
template <class TriangleMesh, class SphereMap, class NamedParameters = parameters::Default_named_parameters>
Sphere_uniformization_result uniformize_sphere(const TriangleMesh& tm, SphereMap sphere_map,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  Sphere_uniformization_result r;
  Intrinsic_triangulation itr;
  Mesh_correspondence<TriangleMesh> corr;
  Polygon_soup soup;
  mesh_to_polygon_soup(tm, soup, corr, np);
  const Input_report in = make_intrinsic_triangulation(tm, itr, corr, np);
  if(!in) { r.status = in.status; r.message = in.message; return r; }
  std::vector<std::array<double, 3> > points(itr.number_of_vertices());
  for(Intrinsic_triangulation::Index v = 0; v < Intrinsic_triangulation::Index(points.size()); ++v) points[v] = soup.points[itr.input_vertex(v)];
  auto visitor = internal::visitor_from(np);
  r = uniformize_sphere(itr, internal::flow_settings_from(np), internal::make_callbacks(visitor), &points);
  if(!r) return r;
  typedef typename boost::property_traits<SphereMap>::value_type Point;
  for(Intrinsic_triangulation::Index v = 0; v < Intrinsic_triangulation::Index(points.size()); ++v)
    put(sphere_map, corr.vertices[itr.input_vertex(v)], Point(r.positions[v][0], r.positions[v][1], r.positions[v][2]));
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_UNIFORMIZE_SPHERE_H
