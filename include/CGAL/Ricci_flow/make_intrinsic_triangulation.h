// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_MAKE_INTRINSIC_TRIANGULATION_H
#define CGAL_RICCI_FLOW_MAKE_INTRINSIC_TRIANGULATION_H

/// \file make_intrinsic_triangulation.h
/// From a polygon soup or a `TriangleMesh` to a checked `Intrinsic_triangulation`: the only place
/// (with the write-back of results) that is templated on the input mesh type.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/check_polygon_soup.h>
#include <CGAL/Ricci_flow/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
checks `soup` with `check_polygon_soup()` and, if it passes, builds `itr` from it, with edge
lengths computed from the coordinates. On failure `itr` is left empty.
*/
inline Input_report make_intrinsic_triangulation(const Polygon_soup& soup, Intrinsic_triangulation& itr,
                                                 const Input_check_options& options = Input_check_options())
{
  itr.clear();
  Input_report r = check_polygon_soup(soup, options);
  if(!r) return r;
  std::vector<std::array<std::size_t, 3> > tris(soup.polygons.size());
  std::vector<double> lengths(3 * tris.size());
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      tris[f][k] = soup.polygons[f][k];
      const auto& p = soup.points[soup.polygons[f][k]];
      const auto& q = soup.points[soup.polygons[f][(k + 1) % 3]];
      const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
      lengths[3 * f + k] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  const Status s = itr.build(soup.points.size(), tris, lengths);
  if(s != Status::OK) { r.status = s; r.message = status_message(s); }
  return r;
}

/*!
\ingroup PkgRicciFlowRef

The correspondence between a `TriangleMesh` and the soup / intrinsic triangulation built from it.
Intrinsic vertex `v` is `vertices[itr.input_vertex(v)]`; corner `k` of intrinsic face `f` is the
target of `corner_halfedges[3f+k]` (a halfedge of input face `faces[f]`), and intrinsic halfedge
`3f+k` (from corner `k` to corner `k+1`) is `corner_halfedges[3f+(k+1)%3]`.
*/
template <class TriangleMesh>
struct Mesh_correspondence
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;     ///< input vertex
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor; ///< input halfedge
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;         ///< input face
  std::vector<vertex_descriptor> vertices;           ///< input vertices in `vertices(tm)` order
  std::vector<face_descriptor> faces;                ///< input faces in `faces(tm)` order
  std::vector<halfedge_descriptor> corner_halfedges; ///< per corner; empty entries for non-triangles
};

/*!
\ingroup PkgRicciFlowRef

copies `tm` into a soup (points from the vertex point map, faces in `faces(tm)` order) and fills
the correspondence. Polygons are kept as they are, so that the checks report them.

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the input positions}
    \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map} \cgalParamDescription{an index map used to number the vertices}
    \cgalParamDefault{the mesh's own index, or an initialized dynamic map} \cgalParamNEnd
\cgalNamedParamsEnd
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void mesh_to_polygon_soup(const TriangleMesh& tm, Polygon_soup& soup, Mesh_correspondence<TriangleMesh>& corr,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  soup.points.clear(); soup.polygons.clear();
  corr.vertices.clear(); corr.faces.clear(); corr.corner_halfedges.clear();
  const std::size_t nv = std::size_t(num_vertices(tm));
  corr.vertices.resize(nv);
  soup.points.resize(nv);
  for(auto v : vertices(tm)) {
    const std::size_t i = std::size_t(get(vim, v));
    corr.vertices[i] = v;
    const auto& p = get(vpm, v);
    soup.points[i] = {{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) }};
  }
  for(auto f : faces(tm)) {
    corr.faces.push_back(f);
    std::vector<std::size_t> poly;
    std::array<typename Mesh_correspondence<TriangleMesh>::halfedge_descriptor, 3> hs;
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      if(k < 3) hs[k] = h;
      ++k;
      poly.push_back(std::size_t(get(vim, target(h, tm))));
    }
    for(int j = 0; j < 3; ++j)
      corr.corner_halfedges.push_back(k == 3 ? hs[j] : typename Mesh_correspondence<TriangleMesh>::halfedge_descriptor());
    soup.polygons.push_back(std::move(poly));
  }
}

/*!
\ingroup PkgRicciFlowRef
checks `tm` and builds `itr` from it; see `mesh_to_polygon_soup()` for the named parameters, plus
`allow_isolated_vertices` (bool, default `false`): accept vertices without faces.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Input_report make_intrinsic_triangulation(const TriangleMesh& tm, Intrinsic_triangulation& itr,
                                          Mesh_correspondence<TriangleMesh>& corr,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Polygon_soup soup;
  mesh_to_polygon_soup(tm, soup, corr, np);
  Input_check_options opt;
  opt.allow_isolated_vertices = choose_parameter(get_parameter(np, internal_np::allow_isolated_vertices), opt.allow_isolated_vertices);
  // a flow with mollification accepts degenerate triangles (it makes them strict)
  opt.allow_degenerate_triangles = choose_parameter(get_parameter(np, internal_np::mollification), 0.0) > 0;
  return make_intrinsic_triangulation(soup, itr, opt);
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_MAKE_INTRINSIC_TRIANGULATION_H
