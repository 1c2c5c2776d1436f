#pragma once
// cavoid-cdm plan --pc-method: the Pc a burn is sized on, and the one-row plan sized on Nc2D or
// Nc3D (pc_method_manoeuvre.hpp).
#include <string>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/pc_method.hpp"
#include "cdm/plan_options.hpp"

namespace cavoid::cli::cdm {

/// The method of --pc-method `name` for the conjunction: "auto" is assess_pc's recommendation
/// (the 2-D Pc where its usage checks hold) for a Pc requirement, the 2-D Pc for a miss one.
PcMethod plan_pc_method(const std::string& name, const Conjunction& c, double hbr_m, double pc_2d,
                        const AvoidanceRequirement& requirement);

/// plan sized on Nc2D or Nc3D: one burn time (--from-h = --to-h), the linear model, no
/// verification, no --nlopt, --oem or return; with --trigger-pc, --blackout-h, --thrust-axis
/// and the execution error `error` (pc_method_constraints.hpp). Writes the plan CSV's common
/// columns (pc_before, pc_after under `method`), with an error its columns, and pc_method.
/// Returns the exit status.
int run_plan_on_method(const PlanInputs& in, PcMethod method, const Conjunction& c, const AvoidanceProblem& problem,
                       const ExecutionError& error);

}  // namespace cavoid::cli::cdm
