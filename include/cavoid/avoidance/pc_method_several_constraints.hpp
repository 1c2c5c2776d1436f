#pragma once
/// @file pc_method_several_constraints.hpp
/// The operational constraints (operational_constraints.hpp, fixed_axis_burn.hpp,
/// execution_error.hpp) for one burn over several conjunctions sized on Nc2D / Nc3D
/// (pc_method_several.hpp), at one burn time (seconds before the earliest TCA), in any
/// combination: the several-conjunction counterpart of pc_method_constraints.hpp. F(dv) is
/// max_i Pc_i(dv) or, aggregate, 1 - prod_i (1 - Pc_i(dv)), Pc_i conjunction i's method on
/// its states after the burn at its own lead t + offset_i under its own problem's linear map.
///
///  * Blackouts, trigger: decided before any search. A blacked-out burn time is a plan of
///    status blackout (no evaluation). The trigger compares F(0) (the largest Pc_i, or the
///    aggregate) as OperationalConstraints::triggered(F(0), F(0) > max_pc), as the 2-D
///    several-file plan does with its own Pc before: not triggered, not_needed.
///  * Fixed thrust axis u (RTN at the burn): dv = s u; on each sign of s the end of the
///    violating interval of g(s) = ln(F(s u) / max_pc) by detail::line_boundary (doubling of
///    |s| from initial_scale_mps up to the largest escape margin, then Illinois to
///    scale_tolerance relative; the feasible end kept); the burn is the nearer end. The least
///    |s| when F crosses max_pc once on each side (not proven for Nc2D / Nc3D).
///  * Free direction: the search of pc_method_several.hpp (the 2-D several-conjunction
///    plan's direction, first crossing).
///  * Execution error: Pc_i with the burn's covariance mapped to conjunction i's TCA by ITS
///    problem's 6x3 impulse map at its own lead (pc_after_burn_with_error), then the first
///    crossing of F with the error (detail::first_crossing, from s_ref / 64 by 2^(1/4), then
///    Illinois) along the direction of the plan without the error (both signs with an axis),
///    s_ref that plan's |dv|. The direction is not optimised with the error.
/// Every plan with a burn is uncertified (feasible: F re-evaluated <= max_pc and not a jump
/// across it). A failed plan keeps the Pc_i before the burn (pc_before) and has no burn.

#include <optional>
#include <vector>

#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/operational_constraints.hpp"
#include "cavoid/avoidance/pc_method_constraints.hpp"
#include "cavoid/avoidance/pc_method_several.hpp"

namespace cavoid {

/// The constraints of a several-conjunction plan are those of one (pc_method_constraints.hpp):
/// the trigger compares F(0), the blackout windows count before the earliest TCA, no axis is
/// the 2-D several-conjunction plan's direction, and the execution error is mapped to each
/// conjunction's TCA by its own map.
using PcMethodSeveralConstraints = PcMethodConstraints;

struct PcMethodSeveralConstrainedBurn : PcMethodSeveralBurn {
  /// With an execution error and a burn: Pc_i at the burn without the error, in order
  /// (conjunctions[i].pc_after and pc_after include it); empty otherwise.
  std::vector<double> pc_after_without_error;
};

/// The plan t_before_first_tca_s before the earliest TCA under `constraints` (the file
/// comment): blackout, not_needed, uncertified (a burn) or failed. conjunctions[i] is the one
/// planner.problem(i) was built from and methods[i] its method. Throws
/// cavoid::invalid_argument as plan_pc_method_several_burn, and for a bad trigger (outside
/// (0, 1) or below the target), blackout, axis or error, or an execution error with a method
/// pc2d (SeveralExecutionErrorPlanner plans that); never for a numerical failure.
PcMethodSeveralConstrainedBurn plan_pc_method_several_constrained_burn(const MultiConjunctionPlanner& planner,
                                                                       const std::vector<Conjunction>& conjunctions,
                                                                       const std::vector<PcMethod>& methods,
                                                                       double t_before_first_tca_s, bool aggregate,
                                                                       const PcMethodSeveralConstraints& constraints,
                                                                       const PcMethodManoeuvreOptions& options = {});

}  // namespace cavoid
