// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLOW_SETTINGS_H
#define CGAL_RICCI_FLOW_FLOW_SETTINGS_H

/// \file Flow_settings.h
/// The numerical settings of a flow, as the mesh-independent functions take them.

#include <CGAL/Ricci_flow/Sparse_symmetric_solver.h>
#include <cstddef>
#include <functional>
#include <limits>

#include <CGAL/Ricci_flow/Flow_result.h>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The method that drives u to the target.
*/
enum class Flow_method
{
  NEWTON,        ///< Newton's method on the convex Ricci energy with the exact Hessian (default)
  GRADIENT_FLOW  ///< the paper's flow du/dt = k_target - k, linearly implicit time steps (for animation)
};

/*!
\ingroup PkgRicciFlowRef
Settings of a flow. The named parameters of `compute_ricci_flow()` fill this struct; the
mesh-independent overload takes it directly.
*/
struct Flow_settings
{
  Flow_method method = Flow_method::NEWTON;  ///< Newton or the gradient flow
  double accuracy = 1e-10;                   ///< stop when max |k - k_target| <= accuracy (radians)
  std::size_t max_iterations = 0;            ///< 0: 100 for Newton, 100000 for the gradient flow
  double max_seconds = std::numeric_limits<double>::infinity(); ///< wall-clock cap
  /// time step of the gradient flow: each step solves (I + step H) du = step (k_target - k),
  /// the factor of (I + step H) being refreshed every 10 steps. Must be positive.
  double time_step = 0.5;
  /// the sparse solver (not owned); `nullptr`: a `Sparse_cholesky_solver` of the flow's own
  Sparse_symmetric_solver* solver = nullptr;
  /// `true`: intrinsic Delaunay flips inside the flow: the input metric is first flipped to its intrinsic
  /// Delaunay triangulation (Euclidean flips, which keep it), then every evaluation of k(u),
  /// line-search trial points included, flips the triangulation to the Delaunay triangulation of
  /// the metric at u (Ptolemy flips, exact Delaunay test; quads within 1e-12 of cocircular are
  /// ties and stay). Boundary edges are never flipped.
  /// `false` (the default for now): the triangulation is fixed, and a metric leaving it is
  /// `Status::TRIANGLE_INEQUALITY_VIOLATED`.
  bool flips = false;
  /// keep the sequence of flips (`Flow_geometry::flip_sequence`), for the common subdivision
  bool record_flips = false;
  /// effective iteration cap
  std::size_t iteration_cap() const
  { return max_iterations != 0 ? max_iterations : (method == Flow_method::NEWTON ? 100 : 100000); }
};

/*!
\ingroup PkgRicciFlowRef
The type-erased visitor of the mesh-independent flow: empty functions are not called.
*/
struct Flow_callbacks
{
  std::function<void(const Flow_state&)> on_start;      ///< initial state
  std::function<bool(const Flow_state&)> on_iteration;  ///< after each step; false stops the flow
  std::function<void(const Flow_result&)> on_finish;    ///< at the end, also on failure
  std::function<void(const Flip_event&)> on_flip;       ///< after every intrinsic edge flip
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_SETTINGS_H
