// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_RICCI_FLOW_PARAMETERIZATION_H
#define CGAL_RICCI_FLOW_RICCI_FLOW_PARAMETERIZATION_H

/// \file ricci_flow_parameterization.h
/// Flat conformal parameterization of a disk: flow to a flat metric (free boundary or cones),
/// cut from the cones to the boundary, lay out in the plane, check injectivity exactly.

#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/layout_planar.h>

#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <new>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
Everything a parameterization produced, per stage, indexed by the intrinsic triangulation.
*/
struct Parameterization_result
{
  Status status = Status::OK;         ///< the first failing stage's status, or OK
  std::string message;                ///< its message
  Flow_result flow;                   ///< the flow stage
  Layout_result layout;               ///< the layout stage
  std::vector<double> u;              ///< conformal factors, per intrinsic vertex
  std::vector<double> lengths;        ///< final edge lengths, per intrinsic edge
  std::vector<std::array<double, 2> > corner_uv; ///< per intrinsic corner (= halfedge)
  std::vector<Intrinsic_triangulation::Index> cones; ///< interior vertices with a non-zero target, cut to the boundary
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

/*!
\ingroup PkgRicciFlowRef

flat conformal parameterization of the disk `itr`: runs `compute_ricci_flow()` to `target`,
cuts every interior vertex whose target curvature is not 0 (a cone) to the boundary along shortest
edge paths (`cut_cones_to_boundary()`), and lays the metric out with `layout_planar()`.
`target` must be flat away from the cones (interior targets 0, boundary free or prescribed).

Fails with `WRONG_TOPOLOGY` if `itr` is not a topological disk, with the flow's statuses, or
with the layout's (`LAYOUT_NOT_INJECTIVE`, `LAYOUT_BOUNDARY_NOT_SIMPLE`; the result then still
holds the layout).
*/
inline Parameterization_result ricci_flow_parameterization(const Intrinsic_triangulation& itr, const Flow_target& target,
                                                           const Flow_settings& settings = Flow_settings(),
                                                           const Flow_callbacks& callbacks = Flow_callbacks())
{
  typedef Intrinsic_triangulation::Index Index;
  Parameterization_result r;
  auto fail = [&r](Status s, const std::string& m) { r.status = s; r.message = m; return r; };
  if(itr.number_of_faces() == 0) return fail(Status::EMPTY_MESH, status_message(Status::EMPTY_MESH));
  const std::size_t loops = itr.number_of_boundary_loops();
  if(loops != 1 || itr.euler_characteristic() != 1)
    return fail(Status::WRONG_TOPOLOGY, std::string(status_message(Status::WRONG_TOPOLOGY)) +
                (loops == 0 ? " (a closed surface was given; a disk map needs exactly one boundary loop)"
                            : " (a disk map needs genus 0 and exactly one boundary loop; found " + std::to_string(loops) +
                              " boundary loops and Euler characteristic " + std::to_string(itr.euler_characteristic()) + ")"));
  r.flow = compute_ricci_flow(itr, target, r.u, settings, callbacks, &r.lengths);
  if(!r.flow) return fail(r.flow.status, r.flow.message);
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    if(!itr.is_boundary_vertex(v) && target.kind[v] == Flow_target::Kind::CURVATURE && target.value[v] != 0.0)
      r.cones.push_back(v);
  try {
    std::vector<char> cut;
    if(!r.cones.empty()) cut = cut_cones_to_boundary(itr, r.lengths, r.cones);
    r.layout = layout_planar(itr, r.lengths, r.corner_uv, cut);
  } catch(const std::bad_alloc&) {
    r.corner_uv.clear();
    return fail(Status::OUT_OF_MEMORY, status_message(Status::OUT_OF_MEMORY));
  }
  if(!r.layout) return fail(r.layout.status, r.layout.message);
  r.status = Status::OK;
  r.message = status_message(Status::OK);
  return r;
}

/*!
\ingroup PkgRicciFlowRef

checks `tm`, computes its flat conformal parameterization with `ricci_flow_parameterization()`
and writes the results into the output maps given as named parameters; `tm` is never modified
and nothing is written unless the status is `OK` (the layout then is injective, exactly checked).

Named parameters: all those of `compute_ricci_flow(const TriangleMesh&, const NamedParameters&)`, plus
\cgalNamedParamsBegin
  \cgalParamNBegin{halfedge_uv_map} \cgalParamDescription{writable halfedge map to a 2D point type:
     the position of `target(h)` in `face(h)`, as in `CGAL::Seam_mesh` (corners; always valid)} \cgalParamDefault{not written} \cgalParamNEnd
  \cgalParamNBegin{vertex_uv_map} \cgalParamDescription{writable vertex map to a 2D point type; written only
     when no cut was needed (`layout.per_vertex`)} \cgalParamDefault{not written} \cgalParamNEnd
\cgalNamedParamsEnd
The 2D point type must be constructible from two doubles.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Parameterization_result ricci_flow_parameterization(const TriangleMesh& tm,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::get_parameter;
  typedef Intrinsic_triangulation::Index Index;
  Parameterization_result r;
  Intrinsic_triangulation itr;
  Mesh_correspondence<TriangleMesh> corr;
  const Input_report in = make_intrinsic_triangulation(tm, itr, corr, np);
  if(!in) { r.status = in.status; r.message = in.message; return r; }
  Flow_target target;
  std::string msg;
  const Status ts = internal::flow_target_from(tm, itr, corr, np, target, msg);
  if(ts != Status::OK) { r.status = ts; r.message = msg; return r; }
  auto visitor = internal::visitor_from(np);
  const Flow_callbacks cb = internal::make_callbacks(visitor);
  r = ricci_flow_parameterization(itr, target, internal::flow_settings_from(np), cb);
  if(!r) return r;
  internal::write_metric(tm, itr, corr, r.u, r.lengths, np);
  if constexpr(internal::Has_parameter<NamedParameters, internal_np::halfedge_uv_map_t>::value) {
    auto hmap = get_parameter(np, internal_np::halfedge_uv_map);
    typedef typename boost::property_traits<decltype(hmap)>::value_type Point_2;
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
      put(hmap, corr.corner_halfedges[c], Point_2(r.corner_uv[c][0], r.corner_uv[c][1]));
  }
  if constexpr(internal::Has_parameter<NamedParameters, internal_np::vertex_uv_map_t>::value) {
    if(r.layout.per_vertex) {
      auto vmap = get_parameter(np, internal_np::vertex_uv_map);
      typedef typename boost::property_traits<decltype(vmap)>::value_type Point_2;
      for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
        put(vmap, corr.vertices[itr.input_vertex(itr.origin(c))], Point_2(r.corner_uv[c][0], r.corner_uv[c][1]));
    }
  }
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_RICCI_FLOW_PARAMETERIZATION_H
