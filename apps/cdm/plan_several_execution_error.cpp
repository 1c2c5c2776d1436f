#include "cdm/plan_several_execution_error.hpp"

#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/several_execution_error.hpp"
#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_operations.hpp"
#include "cdm/several_rows.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"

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

}  // namespace

int run_plan_several_execution_error(const SeveralOperationsInputs& in, const ExecutionError& error) {
  check_several(in, "--execution-error-pct/--pointing-error-deg need a Pc target (--max-pc)");
  check_blackouts(in.constraints, in.window, in.step_s, program);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  read_several(in, conjunctions, hbr);
  const SeveralExecutionErrorPlanner planner(conjunctions, hbr, in.requirement.max_pc, in.object,
                                             aggregate_pc_options(in), error);
  warn(planner.error_free().warnings());
  const auto verifier = several_verifier(in, conjunctions, hbr);
  const double pc_before = planner.error_free().pc_before();
  const bool triggered = in.constraints.triggered(pc_before, pc_before > in.requirement.max_pc);
  const auto cp = constrained(planner, in.constraints, triggered, [&](double t) { return planner.unburnt(t); });

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  const bool verified = verifier != nullptr;
  const PlanCsvLayout layout = write_several_header(csv, in, in.aggregate, verified);
  for (const auto& col : execution_error_csv_columns()) csv.field(col);
  if (in.aggregate) csv.field(std::string("pc_aggregate_after_without_execution_error"));
  csv.end_row();
  int exit_status = exit_ok;
  // kepler, j2: the burn refined with the error in each verified Pc_i.
  write_several_rows<SeveralExecutionErrorBurn>(
      csv, layout, in, verifier.get(), error, cp,
      [&] {
        return best_constrained_feasible_burn_in(cp, in.constraints, in.window, in.step_s, planner.shortest_period_s());
      },
      [&](const SeveralExecutionErrorBurn& b) { write_error_cells(csv, error, b, in.aggregate); }, exit_status);
  file.commit();
  return exit_status;
}

}  // namespace cavoid::cli::cdm
