// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H
#define CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H

/// \file convex_cap_embedding.h
/// Isometric embedding of a disk with a convex polyhedral metric as a convex cap in R^3
/// (Alexandrov's convex cap theorem, by Izmestiev's variational method).

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
How `convex_cap_embedding()` updates the heights.
*/
enum class Cap_method
{
  /// Newton's method on the concave functional S(h) with the exact Hessian, a line search on
  /// the directional derivative, and flips that keep the triangulation convex
  NEWTON,
  /// gradient ascent h <- h + t kappa (the paper's Algorithm 2), with a backtracking step t
  /// (halved until S increases and the heights stay in the domain, then grown by 1.5);
  /// slow, meant for animations (see `Cap_settings::visitor`)
  GRADIENT_ASCENT
};

/*!
\ingroup PkgRicciFlowRef
The shape of the starting heights h = c g of `convex_cap_embedding()` (the Hessian vanishes at
h = 0, so the iteration cannot start there). The start must lie in the domain of generalized
convex caps: the prisms exist and flips make every interior dihedral angle <= pi; for small c
this asks g to be concave across the edges of some triangulation of the metric.

The flips can get stuck at a reflex edge whose quad is not convex, as Lawson flips towards a
weighted Delaunay triangulation do: a vertex, typically left by the flips in a sliver with
three neighbours, lies below them. Such a vertex is then raised, by bisection, just enough that
its edges become convex while its prisms still exist, and the flips go on (the edges of its
link may now be flipped, which removes the sliver); at most 20 rounds, counted in
`Cap_result::start_raised_vertices`. Raising a vertex makes an edge at it more convex when the
edge's quad is non-convex at that vertex, but more reflex when it is non-convex at the other
end; the default start (`TORSION_ENVELOPE`) therefore raises for one edge at a time.
*/
enum class Cap_start
{
  /// g = the discrete torsion function: L g = -A, g = 0 on the boundary (L the cotangent
  /// Laplacian of the intrinsic Delaunay triangulation of the metric, A the vertex areas); smooth
  /// and close to concave on convex disks. Scaled so that |g_i - g_j| <= l_ij on every edge.
  TORSION,
  /// g = the edge-path distance to the boundary (Dijkstra), so |g_i - g_j| <= l_ij. Its kinks
  /// along the shortest-path tree are reflex edges that flips usually cannot remove (measured on
  /// paraboloid caps: about a third of the edges, the flips get stuck): kept as a fallback.
  BOUNDARY_DISTANCE,
  /// the default: the torsion shape raised to its concave envelope. The torsion function is not
  /// concave where the metric concentrates curvature in a small region (flowed metrics whose
  /// target follows the input's areas: igl_camelhead leaves about 875 reflex edges that flips
  /// cannot remove, at every scale c, since convexity at small c does not depend on c). So the
  /// shape is first taken at the scale 1e-6, where convexity is concavity of the interpolant in
  /// the flat unfoldings, and the reflex end of every edge that flips cannot make convex is
  /// raised just enough for that edge (one edge at a time: raising a vertex makes an edge more
  /// reflex when its quad is non-convex at the other end), flipping again, until no reflex edge
  /// is left; this builds the missing tips. The raised shape is then scaled as for `TORSION`
  /// (the same pass run on the actual prisms, at most 300 rounds). The raises are counted in
  /// `Cap_result::envelope_raises`. If it fails, `TORSION` and then `BOUNDARY_DISTANCE` are tried.
  TORSION_ENVELOPE
};

/*!
\ingroup PkgRicciFlowRef
The state passed to `Cap_settings::visitor` after the start and after every accepted step.
*/
struct Cap_progress
{
  std::size_t iteration = 0;                 ///< accepted steps so far (0: the starting heights)
  double max_defect = 0;                     ///< max over interior vertices of |kappa_i| (radians)
  double step = 0;                           ///< the accepted step length t (0 at the start)
  std::size_t flips = 0;                     ///< flips so far
  const std::vector<double>* heights = nullptr; ///< current heights per vertex (boundary: 0)
};

/*!
\ingroup PkgRicciFlowRef
The parameters of `convex_cap_embedding()`.
*/
struct Cap_settings
{
  Cap_method method = Cap_method::NEWTON; ///< how the heights are updated
  /// stop when max_i |kappa_i| <= accuracy over the interior vertices (radians)
  double accuracy = 1e-11;
  /// accepted steps at most (Newton steps, or gradient steps); the start-up is not counted
  std::size_t max_iterations = 100;
  /// the shape g of the start h = c g; if it fails (for every c) the other shapes are tried
  Cap_start start = Cap_start::TORSION_ENVELOPE;
  /// the factor c of the start h = c g, in (0, 1) (then |h_i - h_j| < l_ij on every edge). If the
  /// prisms at this start do not exist or flips and vertex raising (see `Cap_start`) cannot make
  /// the triangulation convex, c is halved (at most 30 times)
  double initial_height_factor = 0.5;
  /// optional warm start, one height per vertex of the triangulation (boundary entries are
  /// ignored and set to 0), for example the heights of a previous, nearby metric; used if it
  /// lies in the domain, else scaled by 0.95, 0.9 and 0.8 (the first of these in the domain is
  /// used), otherwise the shape start below is used (each try counts in `Cap_result::start_attempts`)
  std::vector<double> initial_heights;
  /// GRADIENT_ASCENT only: the first trial step t (h <- h + t kappa); 0 means the mean edge length
  double gradient_step = 0;
  /// an interior edge is flipped when its dihedral angle theta_ij exceeds pi + flip_angle_tolerance
  /// (radians); edges within the tolerance are kept (at theta = pi both diagonals give the same cap)
  double flip_angle_tolerance = 1e-12;
  /// input checks: an interior vertex with metric curvature K_i < -curvature_tolerance makes the
  /// metric non-convex; a boundary vertex with angle sum beta_v >= pi - curvature_tolerance makes
  /// the boundary not strictly convex (radians; the angles are rounded, so no exact test exists)
  double curvature_tolerance = 1e-12;
  /// stop with `Status::TIME_LIMIT_REACHED` after this many seconds (0: no limit)
  double maximum_running_time = 0;
  /// called after the start and after every accepted step; returning false stops with
  /// `Status::INTERRUPTED`
  std::function<bool(const Cap_progress&)> visitor;
};

/*!
\ingroup PkgRicciFlowRef
The outcome of `convex_cap_embedding()`.

On success the cap is the polyhedral surface over `triangulation` with vertex positions
`positions`: the boundary vertices lie in the plane z = 0, the interior vertices above it, and
the faces of `triangulation` (the convex triangulation found by the flips, which may differ from
the input's) are the planar pieces of the cap (up to edges with dihedral angle pi).

On failure after the start, `heights`, `triangulation`, `lengths` and `max_defect` describe the
last accepted heights consistently (a generalized convex cap: its prisms exist and all interior
dihedral angles are <= pi + `flip_angle_tolerance`, but its defects kappa are not all zero);
`positions` is then empty. On an input refusal everything but `status`/`message` is empty.
*/
struct Cap_result
{
  /// `OK`, or: `WRONG_TOPOLOGY` (not a disk), `INVALID_PARAMETER` (lengths or settings),
  /// `TRIANGLE_INEQUALITY_VIOLATED` (an input face), `METRIC_NOT_CONVEX`,
  /// `BOUNDARY_NOT_STRICTLY_CONVEX`, `CAP_OVERHANGS` (see `convex_cap_embedding()`), `NOT_CONVERGED`, `LINE_SEARCH_FAILED`, `SOLVER_FAILED`,
  /// `TIME_LIMIT_REACHED`, `INTERRUPTED`, `OUT_OF_MEMORY`, or a status of `layout_planar()` for
  /// the final planar layout
  Status status = Status::OK;
  std::string message;                     ///< `status_message(status)` with details
  std::size_t iterations = 0;              ///< accepted Newton (or gradient) steps, start-up excluded
  std::size_t start_attempts = 0;          ///< starting heights tried (1 if the first start was in the domain)
  /// vertices raised during the start-up to free flips stuck at non-convex quads (see `Cap_start`)
  std::size_t start_raised_vertices = 0;
  /// raises of single vertices by the concave-envelope start (`Cap_start::TORSION_ENVELOPE`)
  std::size_t envelope_raises = 0;
  double max_defect = 0;                   ///< max over interior vertices of |kappa_i| at `heights`
  std::size_t flips = 0;                   ///< edge flips done (start-up included)
  double seconds = 0;                      ///< wall-clock time of the call
  double max_relative_length_error = 0;    ///< max over edges of `triangulation` of | |p_i - p_j| - l_ij | / l_ij
  std::vector<double> heights;             ///< per vertex of the input triangulation (intrinsic index)
  std::vector<std::array<double, 3> > positions; ///< per vertex: (x, y, h); empty unless `OK`
  Intrinsic_triangulation triangulation;   ///< the convex triangulation at `heights` (same vertex indices)
  std::vector<double> lengths;             ///< the lengths of the edges of `triangulation` (the metric)
  /// with `Status::CAP_OVERHANGS`: the interior vertices held at a vertical boundary face whose
  /// defect kappa_i is still positive (they would have to rise past the vertical); else empty
  std::vector<std::size_t> overhang_vertices;
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

} // namespace Ricci_flow
} // namespace CGAL

// the parts of the implementation (they use Cap_settings and Cap_result)
#include <CGAL/Ricci_flow/internal/cap/cap_state.h>
#include <CGAL/Ricci_flow/internal/cap/cap_start.h>
#include <CGAL/Ricci_flow/internal/cap/cap_newton.h>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

embeds the disk `itr` with the per-edge metric `lengths` (indexed like the edges of `itr`) as a
convex cap: a convex polyhedral surface in R^3, the graph of a concave piecewise linear
function over a convex polygon, zero on the polygon's boundary, isometric to the metric
(Alexandrov's convex cap theorem; the cap is unique up to rigid motions).

<b>Admissible metrics.</b> The metric must be convex: metric curvature K_i = 2 pi - (sum of the
angles at i) >= 0 at every interior vertex; and its boundary strictly convex: angle sum
beta_v < pi at every boundary vertex. A boundary angle sum equal to pi would need vertical walls
(degenerate prisms) and is refused. Both tests use `Cap_settings::curvature_tolerance`.

<b>Caps that overhang.</b> These conditions do not make the cap a graph over its base: the
convex polytope bounded by the cap and its base polygon may lean outward at a boundary face
(such a face has an obtuse dihedral angle with the base), and the metric of its upper surface is
still convex with a strictly convex boundary (test_convex_cap builds one). Heights over the base
cannot describe such a cap: an interior vertex v of a face whose two other corners are on the
boundary can rise at most to its altitude over their side (the face is then vertical; any
embedding with the boundary at height 0 has h_v at most the distance from v to the boundary).
The iteration holds such vertices at that bound while they push upwards (kappa_v > 0; projected
Newton), and likewise the interior corners of a vertical face with one boundary corner; when
every other defect is below the accuracy and held vertices keep kappa_v > 0, the maximum of S
lies on the vertical: the result is `Status::CAP_OVERHANGS`, the held vertices are listed in
`Cap_result::overhang_vertices`, and the partial state is kept as for the other failures.
Metrics flowed to nearly vertical walls (`convex_cap_curvature()` with a small eps on a coarse or
irregular mesh) often overhang; a larger eps gives a graph.

<b>Method</b> (Izmestiev, "A variational proof of Alexandrov's convex cap theorem", Geom.
Dedicata 2008; paper section 6, Algorithms 1 and 2). The unknowns are the heights h_i of the
interior vertices (boundary heights are 0). Every triangle with the heights of its vertices
spans a prism (`internal/Prism.h`); the projected lengths are lbar_ij = sqrt(l_ij^2 - (h_i - h_j)^2).
The defect of the generalized cap at vertex i is kappa_i = 2 pi - (sum of the projected angles
around i), not to be confused with the metric curvature K_i. The concave functional
  S(h) = sum_int h_i kappa_i + sum_int.edges l_ij (pi - theta_ij) + sum_bd.edges l_ij (pi/2 - eta_ij)
(theta: dihedral angle of the cap at an interior edge, eta: at a boundary edge, between the cap
and its vertical wall) has the gradient kappa and the Hessian
d kappa_i / d h_j = l_ij (cot alpha_ij + cot alpha'_ij) / lbar_ij^2 (i != j, the two prisms on ij),
d kappa_i / d h_i = -(sum over the other vertices); it is maximised where kappa = 0, which is the cap.
The Hessian vanishes at h = 0 (all prisms flat), so the iteration starts from h = c g (see
`Cap_start`, `Cap_settings::initial_height_factor`) or from `Cap_settings::initial_heights`;
the start-up is not counted in `Cap_result::iterations`. Newton steps are
damped by a line search that stays in the domain of generalized convex caps (all prisms exist,
decided exactly; theta_ij <= pi on every interior edge after flips) and accepts a step t when
the directional derivative kappa(h + t p) . p >= -1/2 kappa(h) . p and S did not decrease
(beyond rounding). After every trial step, interior edges with theta_ij > pi +
`Cap_settings::flip_angle_tolerance` are flipped (the new diagonal gets its intrinsic length in
the metric), which keeps the triangulation convex, i.e. the weighted Delaunay triangulation of
Bobenko and Izmestiev. Finally the projected metric lbar is laid out in the plane
(`layout_planar()`) and the positions are (x, y, h).

The input is not modified; the flips are done on a copy, returned in `Cap_result::triangulation`.

\param itr a topological disk (one boundary loop, Euler characteristic 1)
\param lengths one length per edge of `itr`, positive and finite
\param settings the parameters
*/
inline Cap_result convex_cap_embedding(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                       const Cap_settings& settings = Cap_settings());
/// A self-folded face (a vertex of degree 1 inside a loop, which a flow with
/// `Flow_settings::self_folded_triangles` may leave) is not a face of a cap. The embedding works on
/// a copy that refuses self-folded flips, so that its own flips make none, and first unfolds the
/// input's self-folded faces by Euclidean flips of their loops where the loop's quad is convex
/// (the metric is kept); a loop that cannot flip stays, for the embedding's flips to remove.
inline Cap_result convex_cap_embedding(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                                       const Cap_settings& settings)
{
  typedef Intrinsic_triangulation::Index Index;
  // (invalid lengths are refused by the embedding; a flip never uses them: flip_edge() refuses a
  // quad whose faces are not triangles)
  if(lengths.size() != itr.number_of_edges() || (!itr.self_folded_triangles() && itr.number_of_self_folded_faces() == 0))
    return internal::convex_cap_embedding_impl(itr, lengths, settings);
  Intrinsic_triangulation tri = itr;
  tri.set_self_folded_triangles(false);
  std::vector<double> len = lengths;
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    if(!tri.is_self_folded_face(f)) continue;
    for(int k = 0; k < 3; ++k) {
      const Index h = 3 * f + Index(k), t = tri.twin(h);
      if(t != Intrinsic_triangulation::null() && Intrinsic_triangulation::face(t) != f) { // the loop
        flip_edge(tri, len, tri.edge(h), Flip_rule::EUCLIDEAN); // (refused, changing nothing, if its quad is not convex)
        break;
      }
    }
  }
  return internal::convex_cap_embedding_impl(tri, len, settings);
}

/*!
\ingroup PkgRicciFlowRef

embeds the topological disk `tm`, with the metric of its edge lengths (measured between the
points of its vertex point map), as a convex cap (`convex_cap_embedding()` on its intrinsic
triangulation) and writes the cap position (x, y, h) of every vertex into `cap_point_map`: the
boundary in the plane z = 0, the interior above it. `tm` is never modified, and nothing is
written unless the status is `OK`. The input checks of `make_intrinsic_triangulation()` come
first (their statuses are returned as they are). `Cap_result` indexes the intrinsic vertices in
`vertices(tm)` order.

\tparam TriangleMesh a model of `FaceListGraph` (for example `CGAL::Surface_mesh` or
`CGAL::Polyhedron_3`)
\tparam VertexCapPointMap a writable property map from `vertex_descriptor` to a 3D point type
constructible from three doubles

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the input positions (only their distances are used)}
    \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map} \cgalParamDescription{an index map used to number the vertices}
    \cgalParamDefault{the mesh's own index, or an initialized dynamic map} \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations} \cgalParamDescription{`Cap_settings::max_iterations`}
    \cgalParamDefault{100} \cgalParamNEnd
  \cgalParamNBegin{accuracy} \cgalParamDescription{`Cap_settings::accuracy` (max |kappa|, radians)}
    \cgalParamDefault{1e-11} \cgalParamNEnd
  \cgalParamNBegin{maximum_running_time} \cgalParamDescription{`Cap_settings::maximum_running_time` (seconds, 0: none)}
    \cgalParamDefault{0} \cgalParamNEnd
\cgalNamedParamsEnd
*/
template <class TriangleMesh, class VertexCapPointMap, class NamedParameters = parameters::Default_named_parameters>
Cap_result convex_cap_embedding(const TriangleMesh& tm, VertexCapPointMap cap_point_map,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Intrinsic_triangulation::Index Index;
  Cap_result r;
  Intrinsic_triangulation itr;
  Mesh_correspondence<TriangleMesh> corr;
  const Input_report in = make_intrinsic_triangulation(tm, itr, corr, np);
  if(!in) { r.status = in.status; r.message = in.message; return r; }
  Cap_settings settings;
  settings.max_iterations = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), settings.max_iterations));
  settings.accuracy = choose_parameter(get_parameter(np, CGAL::internal_np::accuracy), settings.accuracy);
  settings.maximum_running_time = choose_parameter(get_parameter(np, CGAL::internal_np::maximum_running_time), settings.maximum_running_time);
  r = convex_cap_embedding(itr, itr.lengths(), settings);
  if(!r) return r;
  typedef typename boost::property_traits<VertexCapPointMap>::value_type Point_3;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    put(cap_point_map, corr.vertices[itr.input_vertex(v)], Point_3(r.positions[v][0], r.positions[v][1], r.positions[v][2]));
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_CONVEX_CAP_EMBEDDING_H
