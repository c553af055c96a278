// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLOW_RESULT_H
#define CGAL_RICCI_FLOW_FLOW_RESULT_H

/// \file Flow_result.h
/// What a flow returns, what its visitor sees, and the default (empty) visitor.

#include <CGAL/Ricci_flow/Status.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

class Intrinsic_triangulation;

/*!
\ingroup PkgRicciFlowRef
The outcome of a Ricci flow.
*/
struct Flow_result
{
  Status status = Status::OK;          ///< `Status::OK` when max |k - k_target| <= accuracy
  std::string message;                 ///< `status_message(status)`, with details
  std::size_t iterations = 0;          ///< Newton steps or gradient-flow steps taken
  std::size_t factorizations = 0;      ///< numerical sparse factorizations
  std::size_t linear_solves = 0;       ///< triangular solves with a factor
  std::size_t evaluations = 0;         ///< evaluations of k(u), line-search trial points included
  std::size_t conjugate_gradient_iterations = 0; ///< inner iterations of the preconditioned conjugate gradients (steps that reuse an older factor)
  /// radius R of the circle through the boundary before normalisation (discrete Riemann map,
  /// `Flow_target::Kind::CYCLIC`); NaN otherwise
  double circle_radius = std::numeric_limits<double>::quiet_NaN();
  double max_curvature_error = std::numeric_limits<double>::quiet_NaN(); ///< final max |k - k_target| over vertices with a curvature target
  double seconds = 0;                  ///< wall-clock seconds of the flow
  /// intrinsic edge flips done by the flow (`Flow_settings::flips`): the Euclidean flips to the
  /// intrinsic Delaunay triangulation of the input metric, then the Ptolemy flips to the Delaunay
  /// triangulation of the metric at every evaluation, line-search trial points included
  std::size_t flips = 0;
  /// the flips among `flips` that made a self-folded triangle (`Flow_settings::self_folded_triangles`;
  /// a vertex of degree 1 inside a loop), line-search trial points included
  std::size_t self_folded_flips = 0;
  std::size_t mollified_edges = 0;     ///< edges whose length the intrinsic mollification changed (`Flow_settings::mollification`)
  double mollification_delta = 0;      ///< the length added to every edge by the mollification (0: none)
  /// Thurston's circle packing: the edges whose intersection angle Phi, from the cosine law of the
  /// initial radii and the input length, fell outside [0, pi/2] and was clamped (0 otherwise)
  std::size_t clamped_edges = 0;
  /// max over the edges of |l_ij(u = 0) - l0_ij| / l0_ij: how far the scheme's initial metric is
  /// from the input (0 for vertex scaling, round-off for inversive distance and virtual radius;
  /// for Thurston's and the tangential packing one radius per vertex cannot reproduce an irregular
  /// mesh, and the flow uniformizes this nearby conformal structure)
  double initial_length_deviation = 0;
  /// inversive distance and virtual radius: Newton steps taken with a shifted matrix H + mu I
  /// because H was not positive definite (their energies need not be convex); 0 otherwise
  std::size_t shifted_steps = 0;
  /// the discrete Riemann map (a cyclic boundary) failed from its start, and was restarted from
  /// the solution of fixed-point rounds of convex maps with prescribed boundary curvature (see
  /// `compute_ricci_flow()`); the counts above are those of the restarted flow
  bool warm_start = false;
  /// with `warm_start`: the Newton steps of the failed first attempt and of the warm start's rounds
  std::size_t warm_start_iterations = 0;
  /// with `warm_start`: the fixed-point rounds (convex maps with prescribed boundary curvature)
  /// solved before the Riemann map restarted; the first one has equal boundary curvature
  std::size_t warm_start_rounds = 0;
  /// `Flow_settings::precision` = `Precision::QUAD`: the Newton steps (warm start included) of the
  /// double-precision flow that ran first; where it converged, binary128 started from its
  /// solution, and the counts above are binary128's (0: not run, or binary128 started from u)
  std::size_t double_iterations = 0;
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

/*!
\ingroup PkgRicciFlowRef
The state of a flow as the visitor sees it after each iteration. All arrays are indexed by the
intrinsic triangulation's vertex and edge indices and are valid only during the call.
*/
struct Flow_state
{
  /// the triangulation the arrays refer to: the flow's current one, which has the input's vertices
  /// and differs from the input triangulation once edges were flipped; valid only during the call
  const Intrinsic_triangulation* triangulation = nullptr;
  std::size_t iteration = 0;                 ///< 0 for the initial state, then 1, 2, ...
  double step = 0;                           ///< accepted step length t (Newton) or time step (gradient flow)
  double max_curvature_error = 0;            ///< max |k - k_target| over vertices with a curvature target
  const std::vector<double>* u = nullptr;           ///< conformal factors, per vertex of the input triangulation
  const std::vector<double>* lengths = nullptr;     ///< current edge lengths, per edge of `triangulation`
  const std::vector<double>* curvature = nullptr;   ///< current curvature k, per vertex of the input triangulation
};

/*!
\ingroup PkgRicciFlowRef
One intrinsic edge flip of a flow, as the visitor sees it (`on_flip()`).
*/
struct Flip_event
{
  std::size_t edge = 0;           ///< the flipped edge, in the flow's current triangulation
  std::size_t from = 0, to = 0;   ///< input vertex indices of the new edge's end points
  std::size_t evaluation = 0;     ///< the evaluation of k(u) that flipped it (0: the input metric, before the flow)
  bool euclidean = false;         ///< a Euclidean flip of the input metric (before the flow), not a Ptolemy flip
};

/*!
\ingroup PkgRicciFlowRef
\cgalModels `RicciFlowVisitor`

The default visitor: does nothing and never stops the flow. Derive from it and hide the
functions you need. The visitor is passed by value; pass `std::ref(v)` to keep its state.
*/
struct Default_flow_visitor
{
  /// called once with the initial state (iteration 0)
  void on_start(const Flow_state&) {}
  /// called after every iteration; return `false` to stop the flow with `Status::INTERRUPTED`
  bool on_iteration(const Flow_state&) { return true; }
  /// called once at the end, also on failure
  void on_finish(const Flow_result&) {}
  /// called after every intrinsic edge flip
  void on_flip(const Flip_event&) {}
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_RESULT_H
