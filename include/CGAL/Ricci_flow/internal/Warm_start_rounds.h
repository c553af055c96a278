// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_WARM_START_ROUNDS_H
#define CGAL_RICCI_FLOW_INTERNAL_WARM_START_ROUNDS_H

// The schedule of the Riemann map's warm start, shared by the double flow (compute_ricci_flow())
// and the binary128 flow (Extended_precision_flow.h): Newton's method on the cyclic boundary rule
// is not globally convergent, so fixed-point rounds replace the rule by prescribed boundary
// curvatures, a convex problem. The first round prescribes equal curvatures (2 pi minus the
// interior targets, over the boundary vertices), every later one the rule psi measured at the
// previous round's solution, until psi moves by little. Each flow solves its own rounds; this
// header holds the targets, the measured gap and the stopping rules (a cap on the rounds, and
// divergence: after 5 rounds, a gap above 4 times the best one).

#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/internal/Cyclic_boundary.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// The state of the warm start's rounds: the target of the next round and the gap
/// max |psi - prescribed| of the last one.
struct Warm_start_rounds
{
  static constexpr std::size_t max_rounds = Tolerances::warm_start_max_rounds; ///< the cap on the rounds

  Flow_target fixed;          ///< the next round's target: the cyclic vertices' curvature prescribed
  std::size_t cyclic = 0;     ///< the number of cyclic (boundary) vertices
  std::size_t rounds = 0;     ///< rounds started (the flows count them, a failed round included)
  double gap = std::numeric_limits<double>::infinity();      ///< max |psi - prescribed| of the last round
  double best_gap = std::numeric_limits<double>::infinity(); ///< the smallest gap so far

  /// the first round's target: `target` with every cyclic vertex's curvature prescribed, equal,
  /// (2 pi - the sum of the interior targets) / (the number of cyclic vertices)
  explicit Warm_start_rounds(const Flow_target& target) : fixed(target)
  {
    double interior = 0;
    for(std::size_t v = 0; v < target.kind.size(); ++v) {
      if(target.kind[v] == Flow_target::Kind::CYCLIC) ++cyclic;
      else if(target.kind[v] == Flow_target::Kind::CURVATURE) interior += target.value[v];
    }
    for(std::size_t v = 0; v < target.kind.size(); ++v)
      if(target.kind[v] == Flow_target::Kind::CYCLIC) {
        fixed.kind[v] = Flow_target::Kind::CURVATURE;
        fixed.value[v] = (2 * pi_of<double>() - interior) / double(cyclic);
      }
  }

  /// prescribes the rule psi of `cyc` (updated at the last round's solution) for the next round,
  /// and sets the gap to max |psi - the value the last round prescribed|
  template <class FT>
  void prescribe(const Cyclic_boundary_t<FT>& cyc)
  {
    gap = 0;
    for(std::size_t j = 0; j < cyc.size(); ++j) {
      const std::size_t v = std::size_t(cyc.vertex(j));
      const double psi = to_double(cyc.psi(j));
      gap = (std::max)(gap, std::abs(psi - fixed.value[v]));
      fixed.value[v] = psi;
    }
    best_gap = (std::min)(best_gap, gap);
  }

  /// runs `one_round()` (which solves `fixed`, counts the round and calls prescribe(); false if the
  /// round failed) until the gap is at most `until`; false if a round failed, the rounds reached
  /// their cap or diverge (then `failure` says so)
  template <class Round>
  bool run_until(double until, Round&& one_round, std::string& failure)
  {
    while(gap > until) {
      if(rounds >= max_rounds) { failure = "the fixed-point rounds reached their cap"; return false; }
      if(!one_round()) return false;
      if(rounds > Tolerances::warm_start_divergence_after && gap > Tolerances::warm_start_divergence_factor * best_gap) {
        failure = "the fixed-point rounds diverge";
        return false;
      }
    }
    return true;
  }
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_WARM_START_ROUNDS_H
