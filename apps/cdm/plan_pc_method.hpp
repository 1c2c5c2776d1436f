#pragma once
// cavoid-cdm plan --pc-method: the Pc a burn is sized on, and the one-row plan sized on Nc2D or
// Nc3D (pc_method_manoeuvre.hpp).
#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/pc_method.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cdm/plan_options.hpp"

namespace cavoid::cli::cdm {

/// The method of --pc-method `name` for the conjunction: "auto" is assess_pc's recommendation
/// (the 2-D Pc where its usage checks hold) for a Pc requirement, the 2-D Pc for a miss one.
PcMethod plan_pc_method(const std::string& name, const Conjunction& c, double hbr_m, double pc_2d,
                        const AvoidanceRequirement& requirement);

/// The methods of several FILEs, one per FILE in order: the given --pc-method for every FILE,
/// or with auto each FILE's plan_pc_method on its 2-D Pc before the burn.
std::vector<PcMethod> plan_pc_methods_several(const PlanInputs& in);

/// The refusals of a plan sized on Nc2D / Nc3D (`what` names the method as chosen): more than
/// one burn time, --nlopt, --oem, a return.
void check_method_plan(const PlanInputs& in, const BurnWindow& w, PcMethod method, const std::string& what);

/// plan of several FILEs sized on Nc2D or Nc3D (methods[i] for FILE i, one per FILE: the
/// given --pc-method, or with auto each FILE's plan_pc_method; pc_method_several.hpp): one
/// burn time, each conjunction's linear map of the --dynamics model, not verified;
/// --aggregate-pc taken, the other operational constraints refused. The several-file CSV
/// (pc_before, pc_after, pc_after_1..N the methods'; pc_aggregate_after with --aggregate-pc),
/// then pc_method (pc_method_column). Returns the exit status.
int run_plan_several_on_method(const PlanInputs& in, const std::vector<PcMethod>& methods);

/// The pc_method cell of a several-file plan: the method's name when every FILE has it,
/// otherwise the FILEs' names in FILE order joined by ';' (e.g. "2d;nc3d").
std::string pc_method_column(const std::vector<PcMethod>& methods);

/// The tail of a plan sized on Nc2D / Nc3D: "note: " `note` on standard error, then for a
/// failed or uncertified burn its time, status and message. Returns exit_uncertified for
/// those, else exit_ok.
int finish_method_plan(const std::string& note, const Burn& burn);

/// plan sized on Nc2D or Nc3D: one burn time (--from-h = --to-h), the linear model, no
/// verification, no --nlopt, --oem or return; with --trigger-pc, --blackout-h, --thrust-axis
/// and the execution error `error` (pc_method_constraints.hpp). Writes the plan CSV's common
/// columns (pc_before, pc_after under `method`), with an error its columns, and pc_method.
/// Returns the exit status.
int run_plan_on_method(const PlanInputs& in, PcMethod method, const Conjunction& c, const AvoidanceProblem& problem,
                       const ExecutionError& error);

}  // namespace cavoid::cli::cdm
