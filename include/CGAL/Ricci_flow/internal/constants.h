// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_CONSTANTS_H
#define CGAL_RICCI_FLOW_INTERNAL_CONSTANTS_H

// The one place of pi and of every tolerance the algorithms use. Each constant says why it has
// its value; an algorithm body names the constant, never the number. The values are those the
// code had when they were bare literals, so naming them changed no result.

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <cstddef>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// IEEE binary128 in software (`Precision::QUAD`): 113-bit significand, machine epsilon 1.9e-34
typedef boost::multiprecision::cpp_bin_float_quad Quad;

/// pi in the number type `FT` (`double` or `Quad`); not boost::math::constants, which for
/// binary128 in GCC's GNU mode reads a __float128 literal and would need libquadmath
template <class FT> FT pi_of();
/// pi rounded to double
template <> constexpr double pi_of<double>() { return 3.14159265358979323846; }
/// pi rounded to binary128
template <> inline Quad pi_of<Quad>()
{
  static const Quad pi("3.141592653589793238462643383279502884197169399375105820974944592");
  return pi;
}
/// pi as a double constant, `pi_of<double>()`
constexpr double pi = pi_of<double>();
/// 2 pi (exact doubling of `pi_of()`)
template <class FT> FT two_pi_of() { return FT(2) * pi_of<FT>(); }
/// pi / 2 (exact halving of `pi_of()`)
template <class FT> FT half_pi_of() { return pi_of<FT>() / FT(2); }

/// The tolerances of the package, each with its reason.
struct Tolerances
{
  // ---- flips inside the flow ----
  /// a quad whose lambda-length Delaunay sum (in [-4, 4]) is above -1e-12 is a tie and is not
  /// flipped: either diagonal gives cotangent weights within O(1e-12), and the rounded lengths of
  /// a flipped near-tie can make it non-Delaunay again (a flip cycle)
  static constexpr double delaunay_near_tie = 1e-12;
  /// the imaginary step of the complex-step derivative of the isometric flip length: far below
  /// every length, so the real part is the value to rounding and the derivative exact to rounding
  static constexpr double complex_step = 1e-30;

  // ---- Newton's inner (Krylov) solves ----
  /// inexact Newton: the inner relative tolerance is `inner_tolerance_factor` times the error,
  /// clamped to [`inner_tolerance_floor`, `inner_tolerance_ceiling`] (superlinear convergence; the
  /// factor lets the last step overshoot the accuracy)
  static constexpr double inner_tolerance_factor = 1e-2;
  /// the inner tolerance never goes below this (convex flows): 1e-14 is the reach of double
  /// residuals of the Newton system
  static constexpr double inner_tolerance_floor = 1e-14;
  /// the Riemann map's inner tolerance is the error itself clamped to [1e-13, ceiling]: its
  /// functional is not convex away from the solution, and the looser inner solves of its first
  /// steps were measured to keep it in the basin on the face meshes of the corpus, where exact
  /// early steps drift along the near-kernel of the disk automorphisms
  static constexpr double inner_tolerance_cyclic_floor = 1e-13;
  /// the loosest inner tolerance: a tenth of the residual still gives a descent direction
  static constexpr double inner_tolerance_ceiling = 1e-1;
  /// the inner iteration cap (twice it for MINRES and GMRES): an older factor that needs more no
  /// longer preconditions well, and the step is solved again after refactoring
  static constexpr int inner_max_iterations = 40;
  /// convex flows refactor when a step's inner iterations exceed this (the old factor no longer
  /// preconditions well; measured on the corpus as the break-even of a factorization)
  static constexpr int refactor_after_inner_convex = 15;
  /// the same for the Riemann map (cyclic boundary), whose operator changes faster
  static constexpr int refactor_after_inner_cyclic = 12;
  /// GMRES restarts after this many Arnoldi vectors (memory 30 vectors; the kite operators of the
  /// symmetric double converge within it on the corpus)
  static constexpr int gmres_restart = 30;

  // ---- line searches ----
  /// the merit line search (Riemann map, binary128) halves at most this many times
  static constexpr int merit_line_search_max_halvings = 60;
  /// the directional line search (convex flows) tries at most this many steps
  static constexpr int directional_line_search_max_trials = 80;
  /// a line search gives up below this step (the direction is then useless at double precision)
  static constexpr double line_search_min_step = 1e-12;
  /// Armijo's sufficient decrease on the merit |goal - k|^2: (1 - armijo t) m0
  static constexpr double line_search_armijo = 1e-4;
  /// the directional line search accepts t when phi'(t) <= acceptance |phi'(0)| (strong Wolfe's
  /// curvature condition with a loose constant: Newton steps are accepted at t = 1 near the solution)
  static constexpr double line_search_acceptance = 0.5;
  /// the safeguarded secant step of the directional line search stays in [secant_min, secant_max]
  /// times the current step (never a tiny or a null reduction)
  static constexpr double line_search_secant_min = 0.1;
  /// upper safeguard of the secant step (see `line_search_secant_min`)
  static constexpr double line_search_secant_max = 0.9;
  /// the flow stops with TRIANGLE_INEQUALITY_VIOLATED after `blocked_steps` consecutive Newton
  /// steps cut below `blocked_step` by faces about to degenerate (the solution leaves the valid
  /// metrics of the triangulation)
  static constexpr int blocked_steps = 5;
  /// see `blocked_steps`
  static constexpr double blocked_step = 1e-3;

  // ---- shifted Newton steps (circle packings whose Hessian does not factor) ----
  /// the first shift mu, relative to the largest diagonal entry of H
  static constexpr double shift_initial = 1e-8;
  /// the shift grows by this factor until H + mu I factors
  static constexpr double shift_growth = 10;
  /// at most this many shifts (1e-8 to 1e7 of the diagonal)
  static constexpr int shift_tries = 16;
  /// non-convex packings start from this fraction of the last shift that worked (fewer
  /// factorizations over their runs of many shifted steps)
  static constexpr double shift_reuse = 0.01;

  // ---- gradient flow ----
  /// the factor of (I + dt H) is refreshed every this many steps (the metric moves slowly)
  static constexpr std::size_t gradient_refactor_steps = 10;

  // ---- circle packings ----
  /// Thurston's packing counts an edge as clamped when its intersection angle Phi left
  /// [0, pi/2] by more than this (rounding of the cosine law)
  static constexpr double thurston_clamp_count = 1e-12;

  // ---- the Riemann map's warm start ----
  /// rounds of prescribed boundary curvature go on until the psi gap is below this
  static constexpr double warm_start_gap = 1e-3;
  /// after a failed restart, the rounds go on until the gap is below this fraction of the accuracy
  static constexpr double warm_start_final_fraction = 0.25;
  /// the cap on the fixed-point rounds of the warm start
  static constexpr std::size_t warm_start_max_rounds = 200;
  /// after this many rounds, a gap above `warm_start_divergence_factor` times the best gap so far
  /// means the rounds diverge (they stop)
  static constexpr std::size_t warm_start_divergence_after = 5;
  /// see `warm_start_divergence_after`
  static constexpr double warm_start_divergence_factor = 4;
  /// a boundary whose shortest segment is below this fraction of its longest crowds beyond what
  /// double precision can lay out (the failure message suggests binary128)
  static constexpr double crowding_bound = 1e-6;
  /// the binary128 flow gets at least this many seconds after the double flow that ran first
  static constexpr double binary128_time_floor = 1e-3;

  // ---- the circle of the Riemann map ----
  /// the circumradius equation is solved to this relative accuracy (a few ulps of double)
  static constexpr double circle_radius_tolerance = 4e-16;
  /// the safeguarded Newton iteration for the radius stops after this many steps (it converges in
  /// a few; the bracket guarantees the result is within it)
  static constexpr int circle_radius_max_iterations = 200;
  /// the floor of 1 - x^2 under the square root of the radius equation's derivative (a side equal
  /// to the diameter, x = 1, would divide by 0)
  static constexpr double circle_radius_tiny = 1e-300;

  // ---- factorizations and exact predicates ----
  /// an indefinite LDL^T factor is refused when a pivot's magnitude is below this fraction of the
  /// largest pivot's (the matrix is then numerically singular)
  static constexpr double ldlt_pivot = 1e-13;
  /// the triangle inequalities with this relative slack imply 16A^2 > 0 on double lengths (far
  /// above the rounding of the sums), so the exact test runs only near degenerate triangles
  static constexpr double fast_accept_margin_double = 1e-10;
  /// the same on binary128 lengths
  static constexpr double fast_accept_margin_binary128 = 1e-28;

  // ---- targets ----
  /// Gauss-Bonnet of a target holds to this fraction of the accuracy per vertex (a target the
  /// flow cannot reach within the accuracy is refused)
  static constexpr double target_slack_fraction = 0.5;
  /// plus this many ulps of the curvature sum (its rounding)
  static constexpr double target_slack_ulps = 64;

  // ---- the common subdivision (Euclidean charts of double coordinates) ----
  /// a point within this fraction of the diagonal's squared length of the diagonal's line (the
  /// orientation value) is on it: a vertex of T0 or a crossing, computed from two charts, agrees to
  /// far less, while distinct points are at least a face's height apart
  static constexpr double subdivision_on_diagonal = 1e-10;
  /// two crossings of one edge within this fraction of the diagonal's length are the same point
  static constexpr double subdivision_same_point = 1e-9;
  /// barycentric coordinates sum to 1, and are non-negative, to this (the rounding of the charts)
  static constexpr double subdivision_barycentric = 1e-9;
  /// the final metric of the double is a vertex scaling of its replayed flips when the scale
  /// factors of each vertex agree to this (a stuck edge's Delaunay metric differs by O(1))
  static constexpr double subdivision_scale_factor_spread = 1e-6;
  /// the Euclidean suffix reproduces the final lengths to this relative deviation
  static constexpr double subdivision_suffix_deviation = 1e-9;

  // ---- layouts ----
  /// the face-growing order adds this to the cost of every dual edge, so that among paths of
  /// equal lever cost the shorter one wins (fewer placement steps)
  static constexpr double layout_crossing_cost = 1e-3;
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_CONSTANTS_H
