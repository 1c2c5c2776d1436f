#include "cdm/plan_several_execution_error.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/several_execution_error.hpp"
#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"

namespace cavoid::cli::cdm {

namespace {

/// The execution-error cells of a several-FILE row: the errors as typed (per cent, degrees),
/// the largest Pc_i with the CDM covariance alone, and with the aggregate its 1 - prod(1 - Pc_i);
/// empty without a burn.
void write_error_cells(CsvWriter& csv, const ExecutionError& error, const SeveralExecutionErrorBurn& b,
                       bool aggregate) {
  csv.field(error.magnitude_fraction * 100.0).field(error.pointing_rad * 180.0 / constants::pi);
  const bool has = plan_has_burn(b.status) && !b.pc_after_without_error.empty();
  if (has)
    csv.field(b.pc_after_without_error_max());
  else
    csv.empty();
  if (aggregate) {
    if (has)
      csv.field(b.pc_aggregate_after_without_error());
    else
      csv.empty();
  }
}

/// The CDMs as run_plan_several reads them (warnings printed, HBR resolved).
void read_all(const std::vector<std::string>& files, const std::optional<double>& hbr_m,
              std::vector<Conjunction>& conjunctions, std::vector<double>& hbr) {
  for (const auto& path : files) {
    conjunctions.push_back(read(path));
    hbr.push_back(resolve_hbr(conjunctions.back(), hbr_m));
  }
}

/// kepler, j2: the verifier of each conjunction at its own lead (as run_plan_several_operations);
/// cw: none.
std::unique_ptr<SeveralBurnVerifier> make_several_verifier(const SeveralOperationsInputs& in,
                                                           const std::vector<Conjunction>& conjunctions,
                                                           const std::vector<double>& hbr) {
  if (in.dynamics == Dynamics::cw) return nullptr;
  const SeveralConjunctions several =
      several_conjunctions(conjunctions, hbr, in.requirement, in.object, in.dynamics, in.window.t_max_before_tca_s);
  return std::make_unique<SeveralBurnVerifier>(in.dynamics, conjunctions, hbr, in.requirement, in.object, several,
                                               in.window.t_max_before_tca_s);
}

/// kepler, j2: the burn refined with the error in each verified Pc_i (dv_* become the refined
/// burn; pc_after* stay the linear model's); a failure is reported and makes the exit 3.
std::optional<RefinedSeveralBurn> verify(const SeveralBurnVerifier* verifier, const SeveralOperationsInputs& in,
                                         const ExecutionError& error, SeveralExecutionErrorBurn& b, int& exit_status) {
  if (!verifier || !plan_has_burn(b.status)) return std::nullopt;
  RefinedSeveralBurn r = in.aggregate ? verifier->refine_aggregate_with_execution_error(b.t_before_tca_s, b.dv_rtn_mps,
                                                                                        in.requirement.max_pc, error)
                                      : verifier->refine_with_execution_error(b.t_before_tca_s, b.dv_rtn_mps, error);
  if (!r.converged) {
    exit_status = exit_uncertified;
    std::cerr << program << ": t = " << b.t_before_tca_s << " s: verification: " << r.message << "\n";
  }
  b.dv_rtn_mps = r.dv_rtn_mps;
  b.dv_norm_mps = r.dv_rtn_mps.norm();
  return r;
}

}  // namespace

int run_plan_several_execution_error(const SeveralOperationsInputs& in, const ExecutionError& error) {
  refuse_output_over_inputs(in.out, in.files);
  in.requirement.validate();
  if (in.requirement.kind != AvoidanceRequirement::Kind::max_pc)
    throw invalid_argument("--execution-error-pct/--pointing-error-deg need a Pc target (--max-pc)");
  in.window.validate("--from-h/--to-h");
  detail::require_positive("--step-s", in.step_s);
  check_blackouts(in.constraints, in.window, in.step_s, program);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  read_all(in.files, in.hbr_m, conjunctions, hbr);
  AggregatePcOptions options;
  options.aggregate = in.aggregate;
  options.axis = in.axis;
  options.dynamics = in.dynamics;
  options.t_max_before_first_tca_s = in.window.t_max_before_tca_s;
  const SeveralExecutionErrorPlanner planner(conjunctions, hbr, in.requirement.max_pc, in.object, options, error);
  warn(planner.error_free().warnings());
  const auto verifier = make_several_verifier(in, conjunctions, hbr);
  const double pc_before = planner.error_free().pc_before();
  const bool triggered = in.constraints.triggered(pc_before, pc_before > in.requirement.max_pc);
  const auto cp = constrained(planner, in.constraints, triggered, [&](double t) { return planner.unburnt(t); });

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.conjunctions = in.files.size();
  layout.propellant = in.propellant.has_value();
  layout.aggregate = in.aggregate;
  layout.verification = verifier != nullptr;
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  if (verifier && in.aggregate) csv.field(std::string("pc_aggregate_after_verified"));
  for (const auto& col : execution_error_csv_columns()) csv.field(col);
  if (in.aggregate) csv.field(std::string("pc_aggregate_after_without_execution_error"));
  csv.end_row();
  int exit_status = exit_ok;
  const auto write = [&](SeveralExecutionErrorBurn b) {
    const std::optional<RefinedSeveralBurn> refined = verify(verifier.get(), in, error, b, exit_status);
    if (b.status == PlanStatus::failed || b.status == PlanStatus::uncertified) {
      exit_status = exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << plan_status_name(b.status) << ": " << b.message
                << "\n";
    }
    std::optional<double> prop;
    if (in.propellant && plan_has_burn(b.status)) prop = in.propellant->propellant_kg(b.dv_norm_mps);
    write_plan_csv_cells(csv, layout, b, prop);
    if (in.aggregate) write_plan_csv_aggregate_cell(csv, b);
    if (verifier) write_plan_csv_verification_cells(csv, dynamics_name(in.dynamics), refined ? &*refined : nullptr);
    if (verifier && in.aggregate) write_verified_aggregate_cell(csv, refined ? &*refined : nullptr);
    write_error_cells(csv, error, b, in.aggregate);
    csv.end_row();
  };
  if (in.best) {
    write(best_constrained_feasible_burn_in(cp, in.constraints, in.window, in.step_s, planner.shortest_period_s()));
  } else {
    sweep_plans(cp, in.window, in.step_s, std::nullopt, "the earliest TCA",
                [&](const PlanSweepRow<SeveralExecutionErrorBurn>& r) { write(r.burn); });
  }
  file.commit();
  return exit_status;
}

}  // namespace cavoid::cli::cdm
