#pragma once
// cavoid-cdm plan with one FILE: the returns of each row (CW, or kepler / j2 from the refined
// burn) and the row writer, which verifies and refines a burn (kepler, j2), plans its return
// and writes its cells. run_plan.cpp builds them and hands the rows over.
#include <iosfwd>
#include <optional>

#include "cavoid/cavoid.hpp"
#include "cdm/plan_restitution.hpp"
#include "cli_exit.hpp"

namespace cavoid::cli::cdm {

/// The return after each row's burn: CW (cw) or from the refined burn (kepler, j2); neither
/// without --restitution-*.
struct OnePlanReturns {
  std::optional<CdmRestitutionRows> cw;
  std::optional<CdmModelReturnRows> model;

  bool any() const { return cw.has_value() || model.has_value(); }
};

/// What the rows of a one-FILE plan share (all of it outlives the writer).
struct OnePlanContext {
  const AvoidanceProblem& problem;
  Dynamics dynamics;
  const BurnVerifier* verifier;  ///< kepler, j2; nullptr under cw
  const ExecutionError& exec_error;
  bool with_exec;  ///< the execution-error columns (an ExecutionErrorPlanner plans the rows)
  bool with_nlopt;
  /// Under --trigger-pc, --blackout-h or --thrust-axis: a row with no burn (not_needed,
  /// blackout) has no return (write_no_return_cells).
  bool operations;
  /// --trigger-pc: a not_needed row is verified against it, not the target (Pc between the two
  /// needs no burn).
  std::optional<double> trigger_pc;
  const std::optional<PropellantModel>& propellant;
  const OnePlanReturns& returns;
  double pc_before;
};

/// The CSV of a one-FILE plan: its header on construction, then one row per write.
class OnePlanRows {
 public:
  OnePlanRows(const OnePlanContext& context, std::ostream& out);

  /// A row: the burn b (refined under kepler / j2), its propellant, the return `plan` (CW;
  /// nullptr: kepler / j2 plan it here, or the row has none) and `exec_burn` (the row's plan
  /// with its execution error, for its columns; nullptr without).
  void write(AvoidanceBurn b, std::optional<double> prop, const PcRestitutionPlan* plan,
             const ExecutionErrorBurn* exec_burn);
  /// A row whose plan has a return: the plan's burn (the joint one with --optimise-total).
  void write_with_return(const PcRestitutionPlan& plan);
  /// A row of the operational constraints' planner (plan_one_with_operations), with the return
  /// after its burn when one was asked for.
  void write_constrained(const AvoidanceBurn& b, std::optional<double> prop, const ExecutionErrorBurn* exec_burn);

  int exit_status() const { return exit_status_; }
  /// The last row's burn (refined), for --oem; none when no row had one.
  const std::optional<AvoidanceBurn>& oem_burn() const { return oem_burn_; }

 private:
  std::optional<RefinedBurn> refine(AvoidanceBurn& b, std::optional<double>& prop);
  void write_return(const AvoidanceBurn& b, const PcRestitutionPlan* plan);
  bool without_return(const AvoidanceBurn& b) const;

  const OnePlanContext& c_;
  CsvWriter csv_;
  PlanCsvLayout layout_;
  int exit_status_ = exit_ok;
  std::optional<AvoidanceBurn> oem_burn_;
};

}  // namespace cavoid::cli::cdm
