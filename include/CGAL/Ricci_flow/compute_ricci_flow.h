// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_COMPUTE_RICCI_FLOW_H
#define CGAL_RICCI_FLOW_COMPUTE_RICCI_FLOW_H

/// \file compute_ricci_flow.h
/// Vertex-scaling (discrete Yamabe) Ricci flow to a prescribed curvature, by Newton's method or
/// the gradient flow; on an intrinsic triangulation or directly on a `TriangleMesh`.

#include <CGAL/Ricci_flow/Conformal_scheme.h>
#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/parameters.h>
#include <CGAL/Ricci_flow/internal/Cyclic_boundary.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/Extended_precision_flow.h>
#include <CGAL/Ricci_flow/internal/Warm_start_rounds.h>
#include <CGAL/Ricci_flow/internal/flow/curved_flow.h>
#include <CGAL/Ricci_flow/internal/vertex_scaling_flow.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <functional>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

namespace internal {

/// `compute_ricci_flow()`; with `Precision::QUAD`, `extended` (if given) receives u and the
/// final lengths in binary128
inline Flow_result compute_ricci_flow_impl(const Intrinsic_triangulation& itr, const Flow_target& target,
                                           std::vector<double>& u, const Flow_settings& settings_in,
                                           const Flow_callbacks& callbacks, std::vector<double>* final_lengths,
                                           Flow_geometry* geometry, Extended_flow_output<Quad>* extended)
{
  Flow_result r;
  std::string msg;
  std::string detail;
  Flow_settings settings = settings_in; // (the deprecated aliases resolved)
  if(check_flow_settings(settings, detail) != Status::OK) {
    r.status = Status::INVALID_PARAMETER;
    r.message = std::string(status_message(r.status)) + detail;
    return r;
  }
  if(settings.geometry != Geometry::EUCLIDEAN)
    return compute_curved_ricci_flow(itr, target, u, settings, callbacks, final_lengths, geometry);
  if(settings.conformal_scheme != Conformal_scheme::VERTEX_SCALING) {
    auto invalid = [&r](const char* detail) {
      r.status = Status::INVALID_PARAMETER;
      r.message = std::string(status_message(r.status)) + detail;
      return r;
    };
    if(!is_thurston_type(settings.conformal_scheme) && settings.conformal_scheme != Conformal_scheme::INVERSIVE_DISTANCE &&
       settings.conformal_scheme != Conformal_scheme::VIRTUAL_RADIUS)
      return invalid(" (unknown conformal scheme)");
    if(settings.conformal_scheme == Conformal_scheme::THURSTON &&
       !(settings.thurston_radius_factor >= 1 && settings.thurston_radius_factor <= 1.4142135623730951))
      return invalid(" (the Thurston radius factor must be in [1, sqrt 2])");
    if(settings.edge_flips)
      return invalid(" (edge flips are implemented for vertex scaling only: the circle-packing schemes run on the fixed "
                     "input triangulation; Thurston's and the tangential packing need none)");
    if(settings.dynamic_flips && is_thurston_type(settings.conformal_scheme))
      return invalid(" (dynamic flips are for inversive distance and virtual radius: Thurston's and the tangential packing "
                     "keep every triangle valid)");
    if(target.has_cyclic_boundary())
      return invalid(" (the discrete Riemann map with a circle packing is the maximal packing, which needs hyperbolic "
                     "geometry, not implemented yet: use vertex scaling for --boundary circle)");
  }
  const Status ts = check_target(itr, target, Tolerances::target_slack_fraction * settings.accuracy, &msg);
  if(ts != Status::OK) { r.status = ts; r.message = msg; return r; }
  if(settings.precision == Precision::QUAD) {
    try {
      return compute_ricci_flow_extended(itr, target, u, settings, callbacks, final_lengths, geometry, extended);
    } catch(const std::bad_alloc&) {
      r = Flow_result();
      r.status = Status::OUT_OF_MEMORY;
      r.message = status_message(Status::OUT_OF_MEMORY);
      return r;
    }
  }
  try {
    // the Riemann map with Newton's method may restart (below): its visitor hears of the end once
    const bool may_restart = target.has_cyclic_boundary() && settings.flow_method == Flow_method::NEWTON;
    Flow_callbacks first = callbacks;
    if(may_restart) first.on_finish = nullptr;
    const std::vector<double> u_start = u;
    Flow_geometry g1;
    {
      Vertex_scaling_flow flow(itr, target, settings, first);
      r = flow.run(u);
      if(!flow.started()) return r;
      g1 = std::move(flow.geometry());
    } // (the first flow's memory is released before a restart)
    // the failures of Newton's method that the warm start answers
    auto newton_failed = [](Status s) {
      return s == Status::LINE_SEARCH_FAILED || s == Status::TRIANGLE_INEQUALITY_VIOLATED || s == Status::SOLVER_FAILED ||
             s == Status::NOT_CONVERGED;
    };
    const bool restart = may_restart && newton_failed(r.status);
    if(!restart) {
      if(may_restart && callbacks.on_finish) callbacks.on_finish(r);
      if(final_lengths) *final_lengths = g1.lengths;
      if(geometry) *geometry = std::move(g1);
      return r;
    }
    // Warm start: Newton's method on the cyclic rule is not globally convergent (the problem is
    // not convex away from its solution), and fails from u = 0 on elongated disks (strips,
    // rectangles). Fixed-point rounds replace the cyclic rule by prescribed boundary curvatures,
    // a convex problem: the first round prescribes equal curvature (2 pi minus the interior
    // targets, over the boundary vertices), every later one the cyclic rule psi measured at the
    // previous round's solution. Once psi moves by at most 1e-3 the Riemann map restarts from the
    // last solution; if that fails, the rounds go on to the accuracy itself.
    Warm_start_rounds w(target);
    const std::size_t m = w.cyclic;
    Flow_settings later = settings; // (its maximum_running_time: what `spent` leaves of the time limit)
    Flow_callbacks quiet = first;
    quiet.on_start = nullptr;
    std::vector<double> ue = u_start;
    std::size_t warm_iterations = r.iterations;
    double spent = r.seconds, crowding = 1;
    std::string round_failure;
    Status round_status = Status::OK; // the status of the last round that failed
    Cyclic_boundary cyc;
    // one round at `accuracy`: solves `fixed` from ue, measures psi there (gap = max |psi - fixed|)
    // and prescribes it for the next round; false (round_failure says why) if the round failed
    auto one_round = [&](double accuracy) -> bool {
      later.maximum_running_time = settings.time_limit() - spent;
      if(!(later.maximum_running_time > 0)) { round_status = Status::TIME_LIMIT_REACHED; round_failure = "the time limit was reached"; return false; }
      std::string why;
      if(check_target(itr, w.fixed, Tolerances::target_slack_fraction * accuracy, &why) != Status::OK) { round_failure = why; return false; }
      Flow_settings st = later;
      st.accuracy = accuracy;
      Flow_result rr;
      Flow_geometry g;
      {
        Vertex_scaling_flow f(itr, w.fixed, st, quiet);
        rr = f.run(ue);
        g = std::move(f.geometry());
      }
      spent += rr.seconds;
      warm_iterations += rr.iterations;
      ++w.rounds;
      if(rr.status != Status::OK) { round_status = rr.status; round_failure = rr.message; return false; }
      cyc.init(g.triangulation);
      std::vector<double> segment(cyc.size());
      double shortest = std::numeric_limits<double>::infinity(), longest = 0;
      for(std::size_t j = 0; j < cyc.size(); ++j) {
        segment[j] = g.lengths[cyc.edge(j)];
        shortest = (std::min)(shortest, segment[j]);
        longest = (std::max)(longest, segment[j]);
      }
      crowding = shortest / longest;
      if(cyc.size() != m || !cyc.update(segment)) { round_failure = "the boundary polygon has no circumscribed circle with its centre inside"; return false; }
      w.prescribe(cyc);
      return true;
    };
    // rounds until psi moves by at most `until`; false if a round failed, the rounds diverge or
    // their cap is reached
    auto rounds_until = [&](double until, double accuracy) -> bool {
      return w.run_until(until, [&] { return one_round(accuracy); }, round_failure);
    };
    auto fail = [&](Flow_result& rf) -> Flow_result { // the first failure stands, with what the warm start met
      if(round_status == Status::INTERRUPTED || round_status == Status::TIME_LIMIT_REACHED) {
        // unless the visitor or the time limit stopped the warm start
        rf.message = std::string(status_message(round_status)) + " (in the warm start of the Riemann map, after: " + rf.message + ")";
        rf.status = round_status;
      }
      char buf[200];
      if(w.best_gap < std::numeric_limits<double>::infinity())
        std::snprintf(buf, sizeof buf, " (the warm start failed too, in round %zu, after max |psi - k| %.3g and a shortest/longest "
                      "boundary segment of %.3g: ", w.rounds, w.gap, crowding);
      else std::snprintf(buf, sizeof buf, " (the warm start failed too, in round %zu: ", w.rounds);
      rf.message += buf + round_failure + ")";
      if(crowding < Tolerances::crowding_bound)
        rf.message += " (the boundary is crowded: the Riemann map may put whole faces closer together on the circle than double "
                      "precision resolves)";
      rf.warm_start = true;
      rf.warm_start_iterations = warm_iterations;
      rf.warm_start_rounds = w.rounds;
      rf.seconds = spent;
      if(callbacks.on_finish) callbacks.on_finish(rf);
      if(final_lengths) *final_lengths = g1.lengths;
      if(geometry) *geometry = std::move(g1);
      return rf;
    };
    if(!rounds_until(Tolerances::warm_start_gap, settings.accuracy)) return fail(r);
    Flow_callbacks last = quiet;
    last.on_start = callbacks.on_start; // the visitor sees the Riemann map start again
    auto cyclic = [&](std::unique_ptr<Vertex_scaling_flow>& flow, std::vector<double>& uc) {
      later.maximum_running_time = settings.time_limit() - spent;
      flow.reset(new Vertex_scaling_flow(itr, target, later, last));
      Flow_result rc = flow->run(uc);
      spent += rc.seconds;
      rc.seconds = spent;
      return rc;
    };
    std::unique_ptr<Vertex_scaling_flow> again;
    std::vector<double> uc = ue;
    Flow_result rc = cyclic(again, uc);
    if(newton_failed(rc.status)) {
      // Newton failed close to the solution: the rounds go on to the accuracy, and the Riemann map
      // is measured at their solution
      again.reset();
      round_failure.clear();
      if(!rounds_until(Tolerances::warm_start_final_fraction * settings.accuracy, Tolerances::warm_start_final_fraction * settings.accuracy))
        return fail(r);
      uc = ue;
      rc = cyclic(again, uc);
    }
    g1 = Flow_geometry();
    r = rc;
    r.warm_start = true;
    r.warm_start_iterations = warm_iterations;
    r.warm_start_rounds = w.rounds;
    if(callbacks.on_finish) callbacks.on_finish(r);
    u = uc;
    if(final_lengths) *final_lengths = again->geometry().lengths;
    if(geometry) *geometry = std::move(again->geometry());
  } catch(const std::bad_alloc&) {
    r = Flow_result();
    r.status = Status::OUT_OF_MEMORY;
    r.message = status_message(Status::OUT_OF_MEMORY);
  }
  return r;
}

inline Flow_result double_flow(const Intrinsic_triangulation& itr, const Flow_target& target, std::vector<double>& u,
                               const Flow_settings& settings)
{
  return compute_ricci_flow_impl(itr, target, u, settings, Flow_callbacks(), nullptr, nullptr, nullptr);
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

runs the Euclidean vertex-scaling flow l_ij = exp((u_i + u_j)/2) l0_ij on `itr` (whose lengths
are l0) until max |k - k_target| <= `settings.accuracy` over the vertices with a curvature target;
or, with `settings.conformal_scheme` a circle-packing scheme (`Conformal_scheme`), the unified flow
l_ij^2 = eps r_i^2 + eps r_j^2 + 2 eta_ij r_i r_j, r_i = r0_i exp(u_i), with the radii r0 and the
coefficients eta built from l0 as `Conformal_scheme` documents. With `settings.precision` =
`Precision::QUAD` the vertex-scaling flow runs in binary128 (internal/Extended_precision_flow.h:
first in double, then in binary128 from the double solution where that converged, otherwise from
`u`), and `u`, `final_lengths` and `geometry` receive its values rounded to double.

`u` is the starting point on input (resized to the number of vertices and zero-filled if its size
differs) and the result on output; vertices with a `SCALE` target keep their prescribed value.
When no vertex has a `SCALE` target the Hessian has the constant vector as kernel: Newton keeps
the first vertex with a curvature target at its starting value (the gauge). Once the flow has
started, `final_lengths` (if given) receives the edge lengths of the metric of the returned `u`
(the solution on success, the last accepted iterate on failure), per edge of the flow's final
triangulation, and `geometry` (if given) that triangulation with its lengths: it is `itr` when
the result has no flips (`Flow_result::flips == 0`), otherwise the intrinsic Delaunay
triangulation of the final metric on the same vertices (`Flow_geometry`). Both are left untouched
when the call fails before the flow starts (parameter or target checks, `OUT_OF_MEMORY`), and
empty if a flow on the symmetric double could not be cut back.

<b>Flips</b> (`Flow_settings::flips`, named parameter `edge_flips`, off by default): the input metric is first flipped to its
intrinsic Delaunay triangulation (Euclidean flips: the metric, and so the conformal class the flow
starts from, is the input's), then every evaluation of k(u), line-search trial points included,
flips the flow's triangulation to the intrinsic Delaunay triangulation of the metric at u (Ptolemy
flips, `flip_to_delaunay()`), so that the metric does not leave the valid ones: for closed surfaces,
vertex scaling with flips has a solution for every target with k_target < 2 pi that satisfies
Gauss-Bonnet (Gu, Luo, Sun, Wu 2018; Springborn 2020). Boundary edges are not flipped unless `Flow_settings::symmetric_double` is set: the flow then
moves to the symmetric double of a surface with boundary (the surface and its mirror glued along
the boundary) the first time a boundary edge is not Delaunay there, flips in mirror pairs, and
cuts the result back to the surface (boundary edges that a flip crossed are restored by
Euclidean flips, so their length is the true one of the final metric). The discrete Riemann map
(a cyclic boundary) measures its boundary segments in the double's metric (an edge, or the segment
through the kite of the edge that crosses it), and solves its non-symmetric Newton system with
GMRES. Without `symmetric_double` a boundary triangle can still degenerate
(`TRIANGLE_INEQUALITY_VIOLATED`).

Newton: the Hessian is the cotangent Laplacian of the current metric (exact for vertex scaling),
assembled into a pattern analysed once; the line search accepts a step when the directional
derivative of the convex energy has dropped to half its initial magnitude (it never evaluates the
energy, which drowns in round-off near convergence) and halves the step when a face would break
a triangle inequality (exact test). The gradient flow takes linearly implicit steps
(I + dt H) du = dt (k_target - k).

<b>Warm start of the Riemann map.</b> Newton's method on the cyclic rule is not globally
convergent: the problem is not convex in u away from its solution, and from u = 0 it fails on
elongated disks (strips, rectangles). When it fails (`LINE_SEARCH_FAILED`,
`TRIANGLE_INEQUALITY_VIOLATED`, `SOLVER_FAILED` or `NOT_CONVERGED`), the flow runs fixed-point
rounds from the same start: each round solves a convex problem, the boundary vertices with
prescribed curvatures, first equal ones ((2 pi minus the interior targets) / m), then the values
psi of the cyclic rule measured at the previous round's solution. Once psi moves by at most 1e-3
from one round to the next (linear convergence: a factor 0.2 to 0.45 per round on the strips
and rectangles of test_riemann_map), the Riemann map restarts from the last solution
(`Flow_result::warm_start`, `warm_start_rounds`, `warm_start_iterations`). If that restart
fails too, the rounds go on to a quarter of the accuracy and the Riemann map is measured at their
solution. At most 200 rounds, and rounds that diverge stop. The visitor sees the iterations of
every run, `on_start()` again when the Riemann map restarts, and `on_finish()` once. If the rounds
fail, the first failure is returned (`INTERRUPTED` or `TIME_LIMIT_REACHED` instead if the visitor
or the time limit stopped them), its message extended by what the rounds met (and, when the
boundary segments spread by more than 1e6, a note that the map may crowd whole faces below the
resolution of double precision: test_riemann_map, section 8, shows disks where it provably does).

<b>Circle-packing schemes.</b> The Hessian is again a weighted Laplacian, d theta_i / d u_j =
d_ij / l_ij per face with d_ij the signed distance from the power centre of the three vertex
circles to the edge ij (exact for every scheme). One radius per vertex cannot reproduce an
irregular mesh: Thurston's and the tangential packing start from a nearby metric
(`Flow_result::initial_length_deviation`; `Flow_result::clamped_edges` counts the edges whose
intersection angle was clamped into [0, pi/2]) and the flow uniformizes that nearby conformal
structure; inversive distance and virtual radius reproduce l0 at u = 0. With a SCALE target the
radius r0_v exp(u_v), not the boundary length, is kept. Refused with `INVALID_PARAMETER`: `flips`
(the packings run on the fixed triangulation; Thurston's and the tangential packing need no flips,
their angles in [0, pi/2] keep every triangle valid and the energy strictly convex), a cyclic
boundary (the maximal packing needs hyperbolic geometry, not implemented), a Thurston radius factor
outside [1, sqrt 2]. Thurston's and the tangential packing check every curvature target against
Thurston's single-vertex conditions first: 2 pi - sum_f (pi - Phi_opp) < k_v < 2 pi inside,
pi - sum_f (pi - Phi_opp) < k_v < pi on the boundary (Phi_opp the intersection angle of the edge of
the face f opposite v), else `TARGET_NOT_FEASIBLE` naming the first failing vertex; these
conditions are necessary, not sufficient. Inversive distance and virtual radius can leave the
valid metrics (`TRIANGLE_INEQUALITY_VIOLATED`), and the virtual-radius Hessian need not be
positive definite (`SOLVER_FAILED`).

Fails with `check_target()`'s statuses, `TRIANGLE_INEQUALITY_VIOLATED` (the solution lies outside
the metrics of this triangulation: it needs edge flips), `LINE_SEARCH_FAILED`, `SOLVER_FAILED`,
`NOT_CONVERGED`, `TIME_LIMIT_REACHED`, `INTERRUPTED` or `OUT_OF_MEMORY`; `u` then holds the last
accepted iterate.
*/
inline Flow_result compute_ricci_flow(const Intrinsic_triangulation& itr, const Flow_target& target,
                                      std::vector<double>& u, const Flow_settings& settings = Flow_settings(),
                                      const Flow_callbacks& callbacks = Flow_callbacks(),
                                      std::vector<double>* final_lengths = nullptr,
                                      Flow_geometry* geometry = nullptr)
{
  return internal::compute_ricci_flow_impl(itr, target, u, settings, callbacks, final_lengths, geometry, nullptr);
}

namespace internal {

template <class V> V& unwrap_visitor(V& v) { return v; }
template <class V> V& unwrap_visitor(std::reference_wrapper<V>& v) { return v.get(); }
template <class V> V& unwrap_visitor(const std::reference_wrapper<V>& v) { return v.get(); }

/// true if V has on_flip(const Flip_event&) (visitors written before flips existed need not)
template <class V, class = void> struct Has_on_flip : std::false_type {};
template <class V>
struct Has_on_flip<V, std::void_t<decltype(std::declval<V&>().on_flip(std::declval<const Flip_event&>()))> > : std::true_type {};

/// wraps a visitor (or a `std::reference_wrapper` to one) into type-erased callbacks
template <class Visitor>
Flow_callbacks make_callbacks(Visitor& visitor)
{
  Flow_callbacks cb;
  cb.on_start = [&visitor](const Flow_state& s) { unwrap_visitor(visitor).on_start(s); };
  cb.on_iteration = [&visitor](const Flow_state& s) { return bool(unwrap_visitor(visitor).on_iteration(s)); };
  cb.on_finish = [&visitor](const Flow_result& r) { unwrap_visitor(visitor).on_finish(r); };
  typedef std::remove_reference_t<decltype(unwrap_visitor(visitor))> V;
  if constexpr(Has_on_flip<V>::value)
    cb.on_flip = [&visitor](const Flip_event& e) { unwrap_visitor(visitor).on_flip(e); };
  return cb;
}

/// per input edge: the final length without flips; after flips the vertex-scaled length
/// exp((u_i + u_j)/2) l_ij of the input edge (its lambda-length in the final discrete conformal
/// metric, not the length of a curve of the flipped triangulation). The one place where the
/// mesh-level functions turn a flow's result into input edge lengths.
inline std::vector<double> vertex_scaled_input_lengths(const Intrinsic_triangulation& in, const Intrinsic_triangulation& T,
                                                       const std::vector<double>& lengths, const std::vector<double>& u,
                                                       Geometry geometry = Geometry::EUCLIDEAN)
{
  if(!T.has_flips() && T.number_of_edges() == in.number_of_edges()) return lengths;
  std::vector<double> l(in.number_of_edges());
  for(Intrinsic_triangulation::Index e = 0; e < Intrinsic_triangulation::Index(in.number_of_edges()); ++e) {
    const Intrinsic_triangulation::Index h = in.edge_halfedge(e);
    const double s = std::exp(0.5 * (u[in.origin(h)] + u[in.target(h)]));
    // the Ptolemy coordinate scales: l (E), sinh(l/2) (H), sin(l/2) (S)
    if(geometry == Geometry::HYPERBOLIC) l[e] = Hyperbolic_geometry::length_from_ptolemy(s * Hyperbolic_geometry::ptolemy_coordinate(in.length(e)));
    else if(geometry == Geometry::SPHERICAL) l[e] = Spherical_geometry::length_from_ptolemy(s * Spherical_geometry::ptolemy_coordinate(in.length(e)));
    else l[e] = s * in.length(e);
  }
  return l;
}

/// reads the flow settings from named parameters
template <class NamedParameters>
Flow_settings flow_settings_from(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Flow_settings s; // the defaults, from their one place
  s.flow_method = choose_parameter(get_parameter(np, Ricci_flow::internal_np::flow_method), s.flow_method);
  s.accuracy = choose_parameter(get_parameter(np, CGAL::internal_np::accuracy), s.accuracy);
  s.number_of_iterations = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), s.number_of_iterations));
  s.maximum_running_time = choose_parameter(get_parameter(np, CGAL::internal_np::maximum_running_time), s.maximum_running_time);
  s.time_step = choose_parameter(get_parameter(np, Ricci_flow::internal_np::time_step), s.time_step);
  s.sparse_solver = choose_parameter(get_parameter(np, Ricci_flow::internal_np::sparse_solver), s.sparse_solver);
  s.edge_flips = choose_parameter(get_parameter(np, Ricci_flow::internal_np::edge_flips), s.edge_flips);
  s.mollification = choose_parameter(get_parameter(np, Ricci_flow::internal_np::mollification), s.mollification);
  s.symmetric_double = choose_parameter(get_parameter(np, Ricci_flow::internal_np::symmetric_double), s.symmetric_double);
  s.conformal_scheme = choose_parameter(get_parameter(np, Ricci_flow::internal_np::conformal_scheme), s.conformal_scheme);
  s.thurston_radius_factor = choose_parameter(get_parameter(np, Ricci_flow::internal_np::thurston_radius_factor), s.thurston_radius_factor);
  s.dynamic_flips = choose_parameter(get_parameter(np, Ricci_flow::internal_np::dynamic_flips), s.dynamic_flips);
  s.record_flips = choose_parameter(get_parameter(np, Ricci_flow::internal_np::record_flips), s.record_flips);
  s.self_folded_triangles = choose_parameter(get_parameter(np, Ricci_flow::internal_np::self_folded_triangles), s.self_folded_triangles);
  s.precision = choose_parameter(get_parameter(np, Ricci_flow::internal_np::precision), s.precision);
  s.geometry = choose_parameter(get_parameter(np, Ricci_flow::internal_np::background_geometry), s.geometry);
  return s;
}

/// builds the target of the mesh-level functions from named parameters
template <class TriangleMesh, class NamedParameters>
Status flow_target_from(const TriangleMesh& tm, const Intrinsic_triangulation& itr,
                        const Mesh_correspondence<TriangleMesh>& corr, const NamedParameters& np,
                        Flow_target& target, std::string& message)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  (void)tm;
  const Boundary_condition bc = choose_parameter(get_parameter(np, Ricci_flow::internal_np::boundary_condition), Boundary_condition::FREE);
  constexpr bool has_map = !CGAL::parameters::is_default_parameter<NamedParameters, Ricci_flow::internal_np::target_curvature_map_t>::value;
  std::vector<double> k(itr.number_of_vertices(), 0.0);
  if constexpr(has_map) {
    auto kmap = get_parameter(np, Ricci_flow::internal_np::target_curvature_map);
    for(std::size_t v = 0; v < k.size(); ++v)
      k[v] = double(get(kmap, corr.vertices[itr.input_vertex(Intrinsic_triangulation::Index(v))]));
  }
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  // intrinsic index of a vertex descriptor (null() if the vertex has no face)
  auto intrinsic_index = [&](const vertex_descriptor& vd) {
    for(std::size_t v = 0; v < k.size(); ++v)
      if(corr.vertices[itr.input_vertex(Intrinsic_triangulation::Index(v))] == vd) return Intrinsic_triangulation::Index(v);
    return Intrinsic_triangulation::null();
  };
  auto invalid = [&](const char* what) {
    message = std::string(status_message(Status::INVALID_PARAMETER)) + " (" + what + ")";
    return Status::INVALID_PARAMETER;
  };
  constexpr bool has_scale_constraints = !CGAL::parameters::is_default_parameter<NamedParameters, Ricci_flow::internal_np::scale_constraint_map_t>::value;
  constexpr bool has_scale_values = !CGAL::parameters::is_default_parameter<NamedParameters, Ricci_flow::internal_np::target_scale_map_t>::value;
  switch(bc) {
  case Boundary_condition::PRESCRIBED_CURVATURE:
    if(!has_map) return invalid("PRESCRIBED_CURVATURE needs a target_curvature_map");
    target = make_curvature_target(itr, k);
    break;
  case Boundary_condition::CIRCLE:
    target = make_riemann_map_target(itr, k);
    break;
  case Boundary_condition::MIXED:
    if constexpr(!has_scale_constraints) {
      return invalid("MIXED needs a scale_constraint_map");
    } else {
      target = make_curvature_target(itr, k);
      auto cmap = get_parameter(np, Ricci_flow::internal_np::scale_constraint_map);
      for(std::size_t v = 0; v < k.size(); ++v) {
        const vertex_descriptor vd = corr.vertices[itr.input_vertex(Intrinsic_triangulation::Index(v))];
        if(!bool(get(cmap, vd))) continue;
        target.kind[v] = Flow_target::Kind::SCALE;
        target.value[v] = 0.0;
        if constexpr(has_scale_values)
          target.value[v] = double(get(get_parameter(np, Ricci_flow::internal_np::target_scale_map), vd));
      }
    }
    break;
  case Boundary_condition::FREE:
    target = make_free_boundary_target(itr, k);
    break;
  }
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, Ricci_flow::internal_np::center_vertex_t>::value) {
    target.center_vertex = intrinsic_index(vertex_descriptor(get_parameter(np, Ricci_flow::internal_np::center_vertex)));
    if(target.center_vertex == Intrinsic_triangulation::null()) return invalid("the center_vertex belongs to no face");
  }
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, Ricci_flow::internal_np::anchor_vertex_t>::value) {
    target.anchor_vertex = intrinsic_index(vertex_descriptor(get_parameter(np, Ricci_flow::internal_np::anchor_vertex)));
    if(target.anchor_vertex == Intrinsic_triangulation::null()) return invalid("the anchor_vertex belongs to no face");
  }
  return Status::OK;
}

template <class NamedParameters, class Tag>
struct Has_parameter : std::integral_constant<bool, !CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value> {};

/// writes u (per vertex) and lengths (per edge) into the optional output maps
template <class TriangleMesh, class NamedParameters>
void write_metric(const TriangleMesh& tm, const Intrinsic_triangulation& itr,
                  const Mesh_correspondence<TriangleMesh>& corr,
                  const std::vector<double>& u, const std::vector<double>& lengths, const NamedParameters& np)
{
  using CGAL::parameters::get_parameter;
  typedef Intrinsic_triangulation::Index Index;
  if constexpr(Has_parameter<NamedParameters, Ricci_flow::internal_np::vertex_conformal_factor_map_t>::value) {
    auto umap = get_parameter(np, Ricci_flow::internal_np::vertex_conformal_factor_map);
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) put(umap, corr.vertices[itr.input_vertex(v)], u[v]);
  }
  if constexpr(Has_parameter<NamedParameters, Ricci_flow::internal_np::edge_length_map_t>::value) {
    auto lmap = get_parameter(np, Ricci_flow::internal_np::edge_length_map);
    for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
      // intrinsic halfedge 3f+k is input halfedge corner_halfedges[3f+(k+1)%3] (no flips yet)
      put(lmap, edge(corr.corner_halfedges[Intrinsic_triangulation::next(h)], tm), lengths[itr.edge(h)]);
    }
  }
}

/// the visitor of the named parameters, or the default one
template <class NamedParameters>
auto visitor_from(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_flow_visitor());
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

checks `tm`, builds its intrinsic triangulation and runs `compute_ricci_flow()` on it with the
target given by the named parameters; writes the conformal factors and the final edge lengths
into the output maps. `tm` is never modified; on failure nothing is written.

Works for every connected, orientable, manifold triangle mesh (closed or with boundary) whose
target is admissible: with the free boundary (default) u = 0 on the boundary and the interior
targets are the map's values (0, flat, without a map); with
`Boundary_condition::PRESCRIBED_CURVATURE` the map gives every vertex's target, which must
satisfy Gauss-Bonnet.

\tparam TriangleMesh a model of `FaceListGraph` (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`, ...)

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map} \cgalParamDescription{input positions} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map} \cgalParamDescription{vertex numbering} \cgalParamDefault{the mesh's, or a dynamic one} \cgalParamNEnd
  \cgalParamNBegin{target_curvature_map} \cgalParamDescription{readable vertex map to `double`: target curvature (radians)} \cgalParamDefault{0 inside} \cgalParamNEnd
  \cgalParamNBegin{boundary_condition} \cgalParamDescription{`Boundary_condition::FREE`, `PRESCRIBED_CURVATURE`, `CIRCLE` (the discrete Riemann map) or `MIXED`} \cgalParamDefault{`FREE`} \cgalParamNEnd
  \cgalParamNBegin{scale_constraint_map} \cgalParamDescription{with `MIXED`: readable vertex map to `bool`, `true` where u is prescribed instead of the curvature} \cgalParamDefault{none (required by `MIXED`)} \cgalParamNEnd
  \cgalParamNBegin{target_scale_map} \cgalParamDescription{with `MIXED`: readable vertex map to `double`, the prescribed u} \cgalParamDefault{0} \cgalParamNEnd
  \cgalParamNBegin{center_vertex} \cgalParamDescription{with `CIRCLE`: the interior vertex mapped to the centre of the disk} \cgalParamDefault{the interior vertex farthest from the boundary} \cgalParamNEnd
  \cgalParamNBegin{anchor_vertex} \cgalParamDescription{with `CIRCLE`: the boundary vertex mapped to angle 0} \cgalParamDefault{the boundary vertex of smallest index} \cgalParamNEnd
  \cgalParamNBegin{flow_method} \cgalParamDescription{`Flow_method::NEWTON` or `GRADIENT_FLOW`} \cgalParamDefault{`NEWTON`} \cgalParamNEnd
  \cgalParamNBegin{accuracy} \cgalParamDescription{max |k - k_target| to reach} \cgalParamDefault{1e-10} \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations} \cgalParamDescription{iteration cap} \cgalParamDefault{100 (Newton), 100000 (gradient flow)} \cgalParamNEnd
  \cgalParamNBegin{maximum_running_time} \cgalParamDescription{seconds} \cgalParamDefault{no limit} \cgalParamNEnd
  \cgalParamNBegin{time_step} \cgalParamDescription{gradient-flow time step} \cgalParamDefault{0.5} \cgalParamNEnd
  \cgalParamNBegin{edge_flips} \cgalParamDescription{`bool`: intrinsic Delaunay flips inside the flow (`Flow_settings::flips`)} \cgalParamDefault{`false`} \cgalParamNEnd
  \cgalParamNBegin{symmetric_double} \cgalParamDescription{`bool`: with `edge_flips`, flips may cross the boundary, through the symmetric double (`Flow_settings::symmetric_double`)} \cgalParamDefault{`false`} \cgalParamNEnd
  \cgalParamNBegin{conformal_scheme} \cgalParamDescription{a `Conformal_scheme` (`Flow_settings::scheme`)} \cgalParamDefault{`Conformal_scheme::VERTEX_SCALING`} \cgalParamNEnd
  \cgalParamNBegin{dynamic_flips} \cgalParamDescription{`bool`: experimental, with `INVERSIVE_DISTANCE` or `VIRTUAL_RADIUS`: Delaunay flips at every evaluation with the new edge's eta from its current length (path-dependent, changes the conformal structure; `Flow_settings::dynamic_flips`)} \cgalParamDefault{`false`} \cgalParamNEnd
  \cgalParamNBegin{record_flips} \cgalParamDescription{`bool`: with `edge_flips`, record the flips (`Flow_settings::record_flips`) in the `Parameterization_result`, for its common subdivision with the input: `compute_common_subdivision(t0, result)` with `t0` rebuilt by `make_intrinsic_triangulation(tm, t0, corr, np)`} \cgalParamDefault{`false`} \cgalParamNEnd
  \cgalParamNBegin{self_folded_triangles} \cgalParamDescription{`bool`: with `edge_flips` and without `symmetric_double`, the flips may make self-folded triangles, which the Delaunay triangulation of a metric with a sharp cone needs (`Flow_settings::self_folded_triangles`)} \cgalParamDefault{`true`} \cgalParamNEnd
  \cgalParamNBegin{precision} \cgalParamDescription{`Precision::DOUBLE` or `QUAD`: the number type of the flow and the layout (`Flow_settings::precision`); `QUAD` for maps that double precision cannot hold} \cgalParamDefault{`DOUBLE`} \cgalParamNEnd
  \cgalParamNBegin{thurston_radius_factor} \cgalParamDescription{`double` in [1, sqrt 2]: with `THURSTON`, the factor s of the initial radii (`Flow_settings::thurston_radius_factor`)} \cgalParamDefault{1} \cgalParamNEnd
  \cgalParamNBegin{mollification} \cgalParamDescription{`double` in [0, 1): intrinsic mollification relative to the mean edge length (`Flow_settings::mollification`)} \cgalParamDefault{0 (off)} \cgalParamNEnd
  \cgalParamNBegin{sparse_solver} \cgalParamDescription{a pointer to a `Sparse_symmetric_solver` (not owned) that factors the flow's matrices} \cgalParamDefault{a `Sparse_cholesky_solver` of the flow's own} \cgalParamNEnd
  \cgalParamNBegin{visitor} \cgalParamDescription{a model of `RicciFlowVisitor` (or `std::ref` to one)} \cgalParamDefault{`Default_flow_visitor`} \cgalParamNEnd
  \cgalParamNBegin{vertex_conformal_factor_map} \cgalParamDescription{writable vertex map to `double`: u} \cgalParamDefault{not written} \cgalParamNEnd
  \cgalParamNBegin{edge_length_map} \cgalParamDescription{writable edge map to `double`: final lengths (after flips: the vertex-scaled length exp((u_i + u_j)/2) l_ij of each input edge, its lambda-length, which is not the length of a curve of the flipped triangulation)} \cgalParamDefault{not written} \cgalParamNEnd
  \cgalParamNBegin{allow_isolated_vertices} \cgalParamDescription{accept vertices without faces (left unwritten)} \cgalParamDefault{`false`} \cgalParamNEnd
\cgalNamedParamsEnd
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Flow_result compute_ricci_flow(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  Flow_result r;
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
  std::vector<double> u;
  Flow_geometry g;
  r = compute_ricci_flow(itr, target, u, internal::flow_settings_from(np), cb, nullptr, &g);
  if(r) {
    internal::write_metric(tm, itr, corr, u, internal::vertex_scaled_input_lengths(itr, g.triangulation, g.lengths, u,
                                                                                   internal::flow_settings_from(np).geometry), np);
  }
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_COMPUTE_RICCI_FLOW_H
