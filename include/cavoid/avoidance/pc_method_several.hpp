#pragma once
/// @file pc_method_several.hpp
/// One burn for several conjunctions sized on Nc2D / Nc3D: the burn
/// direction of the 2-D several-conjunction plan (MultiConjunctionPlanner::plan_at) at one
/// burn time, then the first crossing along it of max_i Pc_i(s) <= max_pc (or, aggregate,
/// 1 - prod_i (1 - Pc_i(s)) <= max_pc, aggregate_pc.hpp), Pc_i conjunction i's method (Nc2D
/// or Nc3D; the 2-D Pc for pc2d) on its states after the burn: position and velocity change
/// at its own TCA from its own problem's linear map at its own lead t + offset_i
/// (states_after_burn, as the one-conjunction plan of pc_method_manoeuvre.hpp).
///
/// Search: g(s) = ln(F(s) / max_pc) by detail::first_crossing (execution_error_planner.hpp),
/// the scan from s_2d / 64 by the ratio of ExecutionErrorOptions' defaults up to the largest
/// escape margin, then Illinois to scale_tolerance (relative). The direction is not optimised
/// for the method and a crossing between scan points could be missed: status uncertified (a
/// feasible burn, minimality not proven), not_needed (F(0) <= max_pc), or failed (with the
/// reason: no 2-D direction, no crossing, a method that did not converge, a jump across max_pc).

#include <vector>

#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"

namespace cavoid {

struct PcMethodSeveralBurn {
  /// The burn; conjunctions[i].pc_before / pc_after are conjunction i's METHOD Pc, miss_* and
  /// log_pc_after / violation_after the 2-D model's; lower_bound_mps NaN (none is known for
  /// Nc2D / Nc3D), certified_global false. A failed burn has dv = 0 and every conjunction's
  /// before-burn outcomes (pc_before NaN where its method did not converge), as the 2-D
  /// several-conjunction plan's failed burn.
  MultiAvoidanceBurn burn;
  std::vector<PcMethod> methods;
  /// F before and after the burn (the largest Pc_i, or the aggregate).
  double pc_before = 0.0;
  double pc_after = 0.0;
  int evaluations = 0;
};

/// The burn t_before_first_tca_s before the earliest TCA (see the file comment).
/// conjunctions[i] is the one planner.problem(i) was built from and methods[i] its method.
/// Throws cavoid::invalid_argument for mismatched sizes, a miss requirement with a method
/// other than pc2d, or a bad burn time; never for a numerical failure (status failed).
PcMethodSeveralBurn plan_pc_method_several_burn(const MultiConjunctionPlanner& planner,
                                                const std::vector<Conjunction>& conjunctions,
                                                const std::vector<PcMethod>& methods, double t_before_first_tca_s,
                                                bool aggregate, const PcMethodManoeuvreOptions& options = {});

}  // namespace cavoid
