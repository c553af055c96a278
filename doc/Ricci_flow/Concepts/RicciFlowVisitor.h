// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Concept documentation only: this file is read by Doxygen and never compiled.

/*!
\ingroup PkgRicciFlowConcepts
\cgalConcept

The concept `RicciFlowVisitor` describes what the flow functions of the package call while they
run: once before the first step, once after every accepted step, and once at the end. A visitor
can record the states of the flow (for a curve of the error, for animation frames, for a progress
bar) and can stop the flow early. It never changes the flow: every state it receives is
read-only.

<b>Where it is used.</b> The mesh-level functions
`CGAL::Ricci_flow::compute_ricci_flow(const TriangleMesh&, const NamedParameters&)` and
`CGAL::Ricci_flow::ricci_flow_parameterization(const TriangleMesh&, const NamedParameters&)` take
a model of this concept as the named parameter `visitor`. The mesh-independent overloads on an
`CGAL::Ricci_flow::Intrinsic_triangulation` take a `CGAL::Ricci_flow::Flow_callbacks` instead,
whose three `std::function` members have exactly the meaning of the three functions below (an
empty member is not called).

<b>Copies.</b> The visitor is passed by value and the function works on its own copy, so the
caller's object does not see what happened. Pass `std::ref(v)` (a `std::reference_wrapper`) to
have the function call `v` itself, for example to read the recorded states after the call:
\code
My_recorder recorder;
CGAL::Ricci_flow::compute_ricci_flow(mesh, CGAL::Ricci_flow::parameters::visitor(std::ref(recorder)));
// recorder now holds what it saw
\endcode

<b>Order of the calls.</b> For one flow: `on_start()` once (iteration 0, the starting metric),
then `on_iteration()` after each accepted Newton or gradient-flow step (iterations 1, 2, ...),
then `on_finish()` once, whatever the outcome. Nothing is called when the flow does not start:
when the input mesh is refused by the input checks, when the target is refused (by
`check_target()`, or `Boundary_condition::PRESCRIBED_CURVATURE` without a `target_curvature_map`),
when a parameter is out of range (`Status::INVALID_PARAMETER`: an accuracy that is not positive
and finite, a time limit that is not positive, or, for the gradient flow, a time step that is not
positive and finite), or, for `ricci_flow_parameterization()`, when the mesh is not a
topological disk. When the starting metric itself violates a triangle inequality (possible only
with a user-given starting `u` on an intrinsic triangulation), `on_finish()` is called without a
preceding `on_start()`.
A parameterization calls the visitor for its flow stage only; the layout that follows is not
visited.

<b>The state.</b> Each call receives a `CGAL::Ricci_flow::Flow_state`: the iteration number, the
step, the max curvature error over the vertices with a curvature target, and pointers to the
conformal factors `u` and the curvature `k` per vertex and the current lengths per edge. The
arrays are indexed by the vertex and edge indices of the intrinsic triangulation and are valid
only during the call: copy what you want to keep. Through the mesh-level functions, intrinsic
vertex `v` is the `v`-th vertex of the mesh (in the order of its vertex index map) that belongs
to a face; for a mesh without isolated vertices, that is the vertex with index `v`.

\cgalHasModel `CGAL::Ricci_flow::Default_flow_visitor` (empty bodies; derive from it and hide
the functions you need)

\sa `CGAL::Ricci_flow::Flow_state`
\sa `CGAL::Ricci_flow::Flow_result`
\sa `CGAL::Ricci_flow::Flow_callbacks`
*/
class RicciFlowVisitor
{
public:
  /// \name Operations
  /// @{

  /*!
  is called once, before the first step, with the starting state: `s.iteration == 0`,
  `s.step == 0`, and `s.max_curvature_error` the error of the starting metric (u = 0 through the
  mesh-level functions, so the curvature of the input mesh).
  */
  void on_start(const CGAL::Ricci_flow::Flow_state& s);

  /*!
  is called after every accepted step, with `s.iteration` = 1, 2, ... and `s.step` the step
  length actually taken: the line-search parameter t in (0, 1] for Newton's method, the time
  actually advanced (the time step, halved as often as needed to keep every face a valid
  triangle) for the gradient flow. The state is the one after the step.

  \return `false` to stop the flow now: it then ends with `Status::INTERRUPTED`, and the
  conformal factors of the intrinsic overload hold the state `s`. `true` to go on. The return
  type may be anything convertible to `bool`.
  */
  bool on_iteration(const CGAL::Ricci_flow::Flow_state& s);

  /*!
  is called once at the end of every flow that started, also when it failed or was interrupted,
  with the result the function is about to return (`r.status`, `r.iterations`, `r.seconds`, ...).
  */
  void on_finish(const CGAL::Ricci_flow::Flow_result& r);

  /*!
  called after every intrinsic edge flip of a flow with flips (`Flow_settings::flips`). Optional:
  a visitor without this member is accepted, and its flips are not reported.
  */
  void on_flip(const CGAL::Ricci_flow::Flip_event& e);

  /// @}
};
