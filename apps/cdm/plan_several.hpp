#pragma once
// cavoid-cdm plan with several CDMs: one burn of the manoeuvring object that keeps every
// conjunction within the requirement (library: avoidance/multi_conjunction_avoidance.hpp,
// avoidance/several_conjunctions.hpp), and with the operational options (--aggregate-pc,
// --thrust-axis, --trigger-pc, --blackout-h; library: avoidance/aggregate_pc.hpp).
// run_plan (run_plan.cpp) dispatches here when given more than one FILE.
#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/operational_constraints.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/impulsive/propellant.hpp"

namespace cavoid::cli::cdm {

struct SeveralPlanInputs {
  std::vector<std::string> files;
  std::optional<double> hbr_m;
  AvoidanceRequirement requirement;
  /// Burn times before the EARLIEST TCA of the files [s].
  BurnWindow window;
  double step_s = 60.0;
  int object = 1;
  std::string out = "-";
  bool best = false;
  std::optional<PropellantModel> propellant;
  /// kepler, j2: each conjunction's map from its own CDM, the burn verified per conjunction
  /// and refined (SeveralBurnVerifier); cw: the CW plan, not verified.
  Dynamics dynamics = Dynamics::cw;
};

/// The several-FILE plan with --aggregate-pc or --thrust-axis (and any --trigger-pc, --blackout-h).
struct SeveralOperationsInputs : SeveralPlanInputs {
  OperationalConstraints constraints;
  bool aggregate = false;
  std::optional<Vector3d> axis;
};

/// Writes the plan CSV of several CDMs (plan_several_help()); returns the exit status.
int run_plan_several(const SeveralPlanInputs& in);

/// The AggregatePcPlanner's rows in the several-file schema, plus pc_aggregate_after with
/// --aggregate-pc. With kepler or j2 each conjunction's linear map is that model's and every
/// burn is verified and refined by SeveralBurnVerifier (on the verified aggregate with
/// --aggregate-pc), the verification columns appended, then pc_aggregate_after_verified.
/// Returns the exit status.
int run_plan_several_operations(const SeveralOperationsInputs& in);

}  // namespace cavoid::cli::cdm
