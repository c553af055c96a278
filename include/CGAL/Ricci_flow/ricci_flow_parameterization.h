// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_RICCI_FLOW_PARAMETERIZATION_H
#define CGAL_RICCI_FLOW_RICCI_FLOW_PARAMETERIZATION_H

/// \file ricci_flow_parameterization.h
/// Flat conformal parameterization of a disk: flow to a flat metric (free boundary or cones),
/// cut from the cones to the boundary, lay out in the plane, check injectivity exactly.

#include <CGAL/Ricci_flow/common_subdivision.h>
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
  Layout_result layout;               ///< the layout stage (of `triangulation`)
  std::vector<double> u;              ///< conformal factors, per vertex
  /// the flow's final intrinsic triangulation (`Flow_geometry`): the input triangulation without
  /// flips, otherwise the Delaunay triangulation of the final metric on the same vertices
  Intrinsic_triangulation triangulation;
  std::vector<double> lengths;        ///< final edge lengths, per edge of `triangulation`
  std::vector<std::array<double, 2> > corner_uv; ///< per corner (= halfedge) of `triangulation`
  /// per edge of `triangulation`: the input edge it is, or `Intrinsic_triangulation::null()` (flipped)
  std::vector<Intrinsic_triangulation::Index> input_edge;
  /// per corner of the input triangulation: the position of its vertex, on the side of the cut that
  /// the input corner lies on (input vertices keep their positions in the intrinsic layout)
  std::vector<std::array<double, 2> > input_corner_uv;
  /// with `Flow_settings::precision` = `Precision::QUAD`: per corner of `triangulation`, what the
  /// binary128 layout adds to `corner_uv` (the nearest doubles): the exact sums `corner_uv[c] +
  /// corner_uv_low[c]` hold the layout to 106 bits, and they are what the layout's injectivity
  /// checks test (`corner_uv` alone may fold where the map crowds below double precision); empty
  /// with `Precision::DOUBLE`. `u` and `lengths` are rounded to double.
  std::vector<std::array<double, 2> > corner_uv_low;
  /// with `Precision::QUAD`: the same for `input_corner_uv`, which `input_faces_flipped` tests with it
  std::vector<std::array<double, 2> > input_corner_uv_low;
  /// input faces that are not positively oriented when drawn with `input_corner_uv` (exact test);
  /// 0 whenever there were no flips and the layout is injective. Injectivity (`layout`) refers to
  /// `triangulation`; input faces drawn straight between their vertices' positions may fold where
  /// the flips changed the triangulation.
  std::size_t input_faces_flipped = 0;
  std::vector<Intrinsic_triangulation::Index> cones; ///< interior vertices with a non-zero target, cut to the boundary
  /// with `Flow_settings::record_flips`: the flow's flips (`Flow_geometry::flip_sequence`), which
  /// turn the input triangulation into `triangulation`; for `compute_common_subdivision()`
  std::vector<Intrinsic_triangulation::Index> flip_sequence;
  std::size_t euclidean_flips = 0; ///< the Euclidean prefix of `flip_sequence` (`Flow_geometry::euclidean_flips`)
  /// the flow ran on the symmetric double and `triangulation` is its cut (`Flow_geometry::symmetric_double`);
  /// `flip_sequence` is then empty and the fields below replace it, for `compute_common_subdivision_of_double()`
  bool symmetric_double = false;
  /// with `symmetric_double` and `Flow_settings::record_flips`: `Flow_geometry::double_flip_sequence`
  std::vector<Intrinsic_triangulation::Index> double_flip_sequence;
  std::size_t double_euclidean_flips = 0; ///< with `symmetric_double`: `Flow_geometry::double_euclidean_flips`
  std::size_t restoring_flips = 0;        ///< with `symmetric_double`: `Flow_geometry::restoring_flips`
  std::size_t stuck_edges = 0;            ///< with `symmetric_double`: `Flow_geometry::stuck_edges`
  std::size_t double_euclidean_suffix = 0; ///< with `symmetric_double`: `Flow_geometry::double_euclidean_suffix`
  std::vector<double> double_delaunay_lengths; ///< with `symmetric_double`: `Flow_geometry::double_delaunay_lengths`
  std::vector<double> double_lengths;     ///< with `symmetric_double`: `Flow_geometry::double_lengths`
  std::vector<Intrinsic_triangulation::Index> double_edge; ///< with `symmetric_double`: `Flow_geometry::double_edge`
  std::vector<Intrinsic_triangulation::Index> double_face; ///< with `symmetric_double`: `Flow_geometry::double_face`
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

namespace internal {

/// the interior vertex farthest from the boundary in edge hops (smallest index on ties), or null()
inline Intrinsic_triangulation::Index default_center_vertex(const Intrinsic_triangulation& itr)
{
  typedef Intrinsic_triangulation::Index Index;
  const Index null = Intrinsic_triangulation::null();
  const std::size_t nv = itr.number_of_vertices();
  std::vector<Index> hops(nv, null), queue;
  for(Index v = 0; v < Index(nv); ++v) if(itr.is_boundary_vertex(v)) { hops[v] = 0; queue.push_back(v); }
  for(std::size_t q = 0; q < queue.size(); ++q)
    itr.for_each_outgoing(queue[q], [&](Index h) {
      const Index w = itr.target(h);
      if(hops[w] == null) { hops[w] = hops[queue[q]] + 1; queue.push_back(w); }
    });
  Index best = null;
  for(Index v = 0; v < Index(nv); ++v)
    if(!itr.is_boundary_vertex(v) && hops[v] != null && (best == null || hops[v] > hops[best])) best = v;
  return best;
}

/// the boundary vertex with the smallest input index, or null()
inline Intrinsic_triangulation::Index default_anchor_vertex(const Intrinsic_triangulation& itr)
{
  typedef Intrinsic_triangulation::Index Index;
  Index best = Intrinsic_triangulation::null();
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    if(itr.is_boundary_vertex(v) && (best == Intrinsic_triangulation::null() || itr.input_vertex(v) < itr.input_vertex(best))) best = v;
  return best;
}

/// circumcentre of three points
template <class FT>
std::array<FT, 2> circumcenter(const std::array<FT, 2>& a, const std::array<FT, 2>& b, const std::array<FT, 2>& c)
{
  const FT bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
  const FT d = 2 * (bx * cy - by * cx);
  const FT b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return {{FT(a[0] + (cy * b2 - by * c2) / d), FT(a[1] + (bx * c2 - cx * b2) / d)}};
}

/*
The position of every input corner in a layout of the flipped triangulation T of the same
vertices: a vertex off the cut has one position; around a vertex on the cut, the cut edges (input
edges: the cut uses only edges that were never flipped) split the corners into sectors in the same
rotational order in both triangulations, and an input corner takes the position of T's corners of
its sector. Returns false if a sector of the input is not found in T.
*/
template <class FT>
bool input_corner_positions(const Intrinsic_triangulation& in, const Intrinsic_triangulation& T,
                            const std::vector<Intrinsic_triangulation::Index>& input_edge,
                            const std::vector<char>& cut, const std::vector<std::array<FT, 2> >& corner_uv,
                            std::vector<std::array<FT, 2> >& out)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index null = Itr::null();
  out.assign(in.number_of_halfedges(), std::array<FT, 2>{{FT(0), FT(0)}});
  if(!T.has_flips()) { out = corner_uv; return out.size() == in.number_of_halfedges(); }
  std::vector<char> input_cut(in.number_of_edges(), 0);
  for(Index e = 0; e < Index(T.number_of_edges()); ++e)
    if(!cut.empty() && cut[e]) {
      if(input_edge[e] == null) return false;
      input_cut[input_edge[e]] = 1;
    }
  // label of each outgoing halfedge (= corner): the input edge of the last cut edge at or before it
  // in rotational order (wrapping around interior vertices), or null before the first (boundary)
  auto labels = [](const Itr& t, Index v, auto is_cut_edge, auto edge_id, std::vector<std::pair<Index, Index> >& out_labels) {
    std::vector<Index> hs;
    t.for_each_outgoing(v, [&](Index h) { hs.push_back(h); });
    Index label = null;
    if(!t.is_boundary_vertex(v))
      for(Index h : hs) if(is_cut_edge(t.edge(h))) label = edge_id(t.edge(h)); // the last one, for the wrap-around
    for(Index h : hs) {
      if(is_cut_edge(t.edge(h))) label = edge_id(t.edge(h));
      out_labels.emplace_back(h, label);
    }
  };
  std::vector<std::pair<Index, Index> > lt, li;
  for(Index v = 0; v < Index(T.number_of_vertices()); ++v) {
    lt.clear(); li.clear();
    labels(T, v, [&](Index e) { return !cut.empty() && cut[e] != 0; }, [&](Index e) { return input_edge[e]; }, lt);
    labels(in, v, [&](Index e) { return input_cut[e] != 0; }, [](Index e) { return e; }, li);
    for(const auto& a : li) {
      bool found = false;
      for(const auto& b : lt)
        if(b.second == a.second) { out[a.first] = corner_uv[b.first]; found = true; break; }
      if(!found) return false;
    }
  }
  return true;
}

/*
Normalises a discrete Riemann map (the flow reached a cyclic boundary): rescales to the unit
circle and, without cones, applies the disk automorphism that sends the centre vertex to 0 (exact
for vertex scaling: a Moebius map changes the vertex-scaled lengths by sqrt(|f'(z_i)| |f'(z_j)|)),
so u and the lengths are updated and the metric is laid out again; then the rigid motion that
puts the centre vertex at 0 (with cones: the circle's centre) and the anchor vertex at angle 0.
The exact layout checks are redone on the final coordinates.
*/
template <class Result>
void normalise_riemann_map(const Intrinsic_triangulation& itr, const Flow_target& target,
                           const std::vector<char>& cut, Result& r)
{
  typedef Intrinsic_triangulation::Index Index;
  typedef typename std::decay<decltype(r.lengths)>::type::value_type FT; // the number type (or Quad)
  typedef std::array<FT, 2> P;
  using std::hypot; using std::log; using std::sqrt; using std::atan2; using std::cos; using std::sin;
  const Index null = Intrinsic_triangulation::null();
  const std::vector<Index> loop = itr.boundary_loops()[0];
  const std::size_t m = loop.size();
  const Index center = target.center_vertex != null ? target.center_vertex : default_center_vertex(itr);
  const Index anchor = target.anchor_vertex != null ? target.anchor_vertex : default_anchor_vertex(itr);
  auto position = [&](Index v) { return r.corner_uv[itr.vertex_halfedge(v)]; };
  auto circle_center = [&]() {
    return circumcenter(r.corner_uv[loop[0]], r.corner_uv[loop[m / 3]], r.corner_uv[loop[(2 * m) / 3]]);
  };
  // 1. unit circle and (without cones) the automorphism sending the centre to 0
  const P c = circle_center();
  const FT R = hypot(FT(r.corner_uv[loop[0]][0] - c[0]), FT(r.corner_uv[loop[0]][1] - c[1]));
  FT ax = 0, ay = 0;
  const bool moebius = r.cones.empty() && center != null;
  if(moebius) { const P z = position(center); ax = (z[0] - c[0]) / R; ay = (z[1] - c[1]) / R; }
  const std::size_t nv = itr.number_of_vertices();
  std::vector<FT> scale(nv, FT(1) / R);
  if(moebius)
    for(Index v = 0; v < Index(nv); ++v) {
      const P z = position(v);
      const FT zx = (z[0] - c[0]) / R, zy = (z[1] - c[1]) / R;
      // |f'(z)| = (1 - |a|^2) / |1 - conj(a) z|^2 for f(z) = (z - a) / (1 - conj(a) z)
      const FT dx = 1 - (ax * zx + ay * zy), dy = -(ax * zy - ay * zx);
      scale[v] = (1 - ax * ax - ay * ay) / (dx * dx + dy * dy) / R;
    }
  for(Index v = 0; v < Index(nv); ++v) r.u[v] += log(scale[v]);
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    const Index h = itr.edge_halfedge(e);
    r.lengths[e] *= sqrt(FT(scale[itr.origin(h)] * scale[itr.target(h)]));
  }
  r.layout = layout_planar_t<FT>(itr, r.lengths, r.corner_uv, cut);
  if(!r.layout) return;
  // 2. rigid motion: centre (or the circle's centre) at 0, anchor at angle 0
  const P o = moebius ? position(center) : circle_center();
  const P a = position(anchor);
  const FT theta = atan2(FT(a[1] - o[1]), FT(a[0] - o[0]));
  const FT cs = cos(theta), sn = sin(theta);
  for(P& p : r.corner_uv) {
    const FT x = p[0] - o[0], y = p[1] - o[1];
    p = P{{FT(cs * x + sn * y), FT(-sn * x + cs * y)}};
  }
  // 3. the exact checks again, on the final coordinates
  recheck_injectivity(r.layout, r.corner_uv, itr.number_of_faces(), false, "after the normalisation of the disk map");
}

/// the binary128 state of a layout (normalise_riemann_map() runs on it as on a result)
template <class FT>
struct Extended_layout
{
  std::vector<FT> u, lengths;
  std::vector<std::array<FT, 2> > corner_uv;
  std::vector<Intrinsic_triangulation::Index> cones;
  Layout_result layout;
};

/// positions rounded to the pairs (nearest double, remainder) that the result delivers, and the
/// binary128 values of those pairs (exact: 106 bits)
inline void split_positions(const std::vector<std::array<Quad, 2> >& p, std::vector<std::array<double, 2> >& hi,
                            std::vector<std::array<double, 2> >& lo, std::vector<std::array<Quad, 2> >& delivered)
{
  hi.resize(p.size()); lo.resize(p.size()); delivered.resize(p.size());
  for(std::size_t c = 0; c < p.size(); ++c)
    for(int k = 0; k < 2; ++k) {
      split(p[c][k], hi[c][k], lo[c][k]);
      delivered[c][k] = Quad(hi[c][k]) + Quad(lo[c][k]);
    }
}

/// the layout stage of ricci_flow_parameterization() in binary128: the layout of the flow's
/// binary128 metric `ext` on `r.triangulation`, the Riemann map's normalisation, the positions
/// as pairs of doubles, and the exact checks on those pairs; false if the input corners could
/// not be matched to the sides of the cut
inline bool extended_layout(const Intrinsic_triangulation& itr, const Flow_target& target, const std::vector<char>& cut,
                            const Extended_flow_output<Quad>& ext, Parameterization_result& r)
{
  const Intrinsic_triangulation& T = r.triangulation;
  Extended_layout<Quad> x;
  x.u = ext.u;
  x.lengths = ext.lengths;
  x.cones = r.cones;
  x.layout = layout_planar_t<Quad>(T, x.lengths, x.corner_uv, cut);
  if(x.layout && target.has_cyclic_boundary()) normalise_riemann_map(T, target, cut, x);
  r.layout = x.layout;
  for(std::size_t v = 0; v < x.u.size(); ++v) r.u[v] = to_double(x.u[v]);
  for(std::size_t e = 0; e < x.lengths.size(); ++e) r.lengths[e] = to_double(x.lengths[e]);
  std::vector<std::array<Quad, 2> > delivered, input_delivered, input_q;
  split_positions(x.corner_uv, r.corner_uv, r.corner_uv_low, delivered);
  if(r.layout.status == Status::OK || r.layout.status == Status::LAYOUT_NOT_INJECTIVE ||
     r.layout.status == Status::LAYOUT_BOUNDARY_NOT_SIMPLE) {
    recheck_injectivity(r.layout, delivered, T.number_of_faces(), true, "in binary128"); // on what is delivered
  }
  if(!input_corner_positions(itr, T, r.input_edge, cut, delivered, input_q)) {
    r.input_corner_uv.clear();
    r.input_corner_uv_low.clear();
    return false;
  }
  split_positions(input_q, r.input_corner_uv, r.input_corner_uv_low, input_delivered);
  r.input_faces_flipped = count_non_positive_faces(input_delivered, itr.number_of_faces());
  return true;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

flat conformal parameterization of the disk `itr`: runs `compute_ricci_flow()` to `target`,
cuts every interior vertex whose target curvature is not 0 (a cone) to the boundary along shortest
edge paths (`cut_cones_to_boundary()`), and lays the metric out with `layout_planar()`.
`target` must be flat away from the cones (interior targets 0, boundary free or prescribed).

With a cyclic boundary (`make_riemann_map_target()`, the discrete Riemann map) the result is
normalised: the boundary on the unit circle, `target.center_vertex` (default: the interior vertex
farthest from the boundary) at 0 by the disk automorphism z -> (z - a)/(1 - conj(a) z), which is
exact for vertex scaling (`u` and `lengths` are updated to match), and `target.anchor_vertex`
(default: the boundary vertex of smallest input index) at angle 0. With interior cones only the
similarity is applied (the circle's centre at 0).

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
  Flow_geometry g;
  internal::Extended_flow_output<internal::Quad> ext;
  r.flow = internal::compute_ricci_flow_impl(itr, target, r.u, settings, callbacks, nullptr, &g, &ext);
  if(!r.flow) return fail(r.flow.status, r.flow.message);
  r.triangulation = std::move(g.triangulation);
  r.lengths = std::move(g.lengths);
  r.input_edge = std::move(g.input_edge);
  r.flip_sequence = std::move(g.flip_sequence);
  r.euclidean_flips = g.euclidean_flips;
  r.symmetric_double = g.symmetric_double;
  r.double_flip_sequence = std::move(g.double_flip_sequence);
  r.double_euclidean_flips = g.double_euclidean_flips;
  r.restoring_flips = g.restoring_flips;
  r.stuck_edges = g.stuck_edges;
  r.double_euclidean_suffix = g.double_euclidean_suffix;
  r.double_delaunay_lengths = std::move(g.double_delaunay_lengths);
  r.double_lengths = std::move(g.double_lengths);
  r.double_edge = std::move(g.double_edge);
  r.double_face = std::move(g.double_face);
  const Intrinsic_triangulation& T = r.triangulation;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    if(!itr.is_boundary_vertex(v) && target.kind[v] == Flow_target::Kind::CURVATURE && target.value[v] != 0.0)
      r.cones.push_back(v);
  try {
    std::vector<char> cut, allowed;
    if(T.has_flips()) { // cut along input edges only, so that input corners know their side
      allowed.resize(T.number_of_edges());
      for(std::size_t e = 0; e < allowed.size(); ++e) allowed[e] = r.input_edge[e] != Intrinsic_triangulation::null();
    }
    if(!r.cones.empty()) cut = cut_cones_to_boundary(T, r.lengths, r.cones, allowed);
    if(settings.precision == Precision::QUAD) {
      if(!internal::extended_layout(itr, target, cut, ext, r))
        return fail(Status::INTERNAL_ERROR, std::string(status_message(Status::INTERNAL_ERROR)) +
                                            " (the input corners could not be matched to the sides of the cut)");
      if(!r.layout) return fail(r.layout.status, r.layout.message);
      r.status = Status::OK;
      r.message = status_message(Status::OK);
      return r;
    }
    r.layout = layout_planar(T, r.lengths, r.corner_uv, cut);
    if(r.layout && target.has_cyclic_boundary()) internal::normalise_riemann_map(T, target, cut, r);
    if(!internal::input_corner_positions(itr, T, r.input_edge, cut, r.corner_uv, r.input_corner_uv)) {
      r.input_corner_uv.clear();
      return fail(Status::INTERNAL_ERROR, std::string(status_message(Status::INTERNAL_ERROR)) +
                                          " (the input corners could not be matched to the sides of the cut)");
    }
    r.input_faces_flipped = internal::count_non_positive_faces(r.input_corner_uv, itr.number_of_faces());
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
  internal::write_metric(tm, itr, corr, r.u, internal::vertex_scaled_input_lengths(itr, r.triangulation, r.lengths, r.u), np);
  if constexpr(internal::Has_parameter<NamedParameters, internal_np::halfedge_uv_map_t>::value) {
    auto hmap = get_parameter(np, internal_np::halfedge_uv_map);
    typedef typename boost::property_traits<decltype(hmap)>::value_type Point_2;
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
      put(hmap, corr.corner_halfedges[c], Point_2(r.input_corner_uv[c][0], r.input_corner_uv[c][1]));
  }
  if constexpr(internal::Has_parameter<NamedParameters, internal_np::vertex_uv_map_t>::value) {
    if(r.layout.per_vertex) {
      auto vmap = get_parameter(np, internal_np::vertex_uv_map);
      typedef typename boost::property_traits<decltype(vmap)>::value_type Point_2;
      for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
        put(vmap, corr.vertices[itr.input_vertex(itr.origin(c))], Point_2(r.input_corner_uv[c][0], r.input_corner_uv[c][1]));
    }
  }
  return r;
}

/*!
\ingroup PkgRicciFlowRef
the common subdivision of the input `t0` of a parameterization and of its triangulation
`pr.triangulation`: `compute_common_subdivision()` with the recorded flips, or, when the flow ran
on the symmetric double (`pr.symmetric_double`), `compute_common_subdivision_of_double()` with the
double's flips, its Euclidean suffix and its Delaunay lengths. The flow must have run with
`Flow_settings::record_flips`.

\return `Status::OK`; `Status::INVALID_PARAMETER` (and `*message` says why) if the flow flipped
without recording its flips, or as the two functions above.
*/
inline Status compute_common_subdivision(const Intrinsic_triangulation& t0, const Parameterization_result& pr,
                                         Common_subdivision& out, std::string* message = nullptr)
{
  if(pr.flow.flips > 0 && pr.flip_sequence.empty() && pr.double_flip_sequence.empty()) {
    out = Common_subdivision();
    if(message) *message = "compute_common_subdivision: the flow flipped " + std::to_string(pr.flow.flips) +
                           " edges without recording them (Flow_settings::record_flips)";
    return Status::INVALID_PARAMETER;
  }
  if(pr.symmetric_double)
    return compute_common_subdivision_of_double(t0, pr.triangulation, pr.double_flip_sequence, pr.double_euclidean_flips, pr.restoring_flips,
                                                pr.double_lengths, pr.double_edge, pr.double_face, out, message, pr.double_euclidean_suffix,
                                                pr.double_delaunay_lengths);
  return compute_common_subdivision(t0, pr.flip_sequence, pr.lengths, out, message, pr.euclidean_flips);
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_RICCI_FLOW_PARAMETERIZATION_H
