#pragma once
// The steps the several-FILE plans of cavoid-cdm share (run_plan_several.cpp,
// plan_several_operations.cpp, plan_several_execution_error.cpp): the checks, the CDMs read,
// the verifier of kepler and j2, the CSV header, and each row's refinement, report and cells.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cdm/plan_several.hpp"

namespace cavoid::cli::cdm {

/// The checks every several-FILE plan makes first: the output is not an input, the
/// requirement (a Pc target, else bad input saying `needs_pc`, when that is not null), the
/// window and --step-s.
void check_several(const SeveralPlanInputs& in, const char* needs_pc = nullptr);

/// The CDMs in order (each one's warnings printed) and their hard-body radii.
void read_several(const SeveralPlanInputs& in, std::vector<Conjunction>& conjunctions, std::vector<double>& hbr);

/// kepler, j2: the verifier of each conjunction at its own lead (docs/dynamics.md), on the
/// problems of `several`; cw: none.
std::unique_ptr<SeveralBurnVerifier> several_verifier(const SeveralPlanInputs& in,
                                                      const std::vector<Conjunction>& conjunctions,
                                                      const std::vector<double>& hbr,
                                                      const SeveralConjunctions& several);
/// The same with the problems made here.
std::unique_ptr<SeveralBurnVerifier> several_verifier(const SeveralPlanInputs& in,
                                                      const std::vector<Conjunction>& conjunctions,
                                                      const std::vector<double>& hbr);

/// The AggregatePcPlanner's options of the inputs (the aggregate, the axis, the dynamics, the window).
AggregatePcOptions aggregate_pc_options(const SeveralOperationsInputs& in);

/// The plan columns of the header (then pc_aggregate_after_verified when verified with the
/// aggregate), the row not ended; returns the rows' layout.
PlanCsvLayout write_several_header(CsvWriter& csv, const SeveralPlanInputs& in, bool aggregate, bool verified);

/// kepler, j2: b refined by the verifier (on the verified aggregate against max_pc when
/// `aggregate`; with the error in each verified Pc_i): dv_* become the refined burn, pc_after*
/// stay the linear model's. A refinement that did not converge is said and makes the exit 3,
/// except a not_needed row under `trigger_pc` whose verified Pc (the largest, or the aggregate)
/// is at or below the trigger: between the target and the trigger no burn is needed.
RefinedSeveralBurn refine_several(const SeveralBurnVerifier& verifier, bool aggregate, double max_pc,
                                  const ExecutionError& error, Burn& b, int& exit_status,
                                  std::optional<double> trigger_pc = std::nullopt);

/// A failed or uncertified row: said on standard error, and the exit 3.
void report_unfinished(const Burn& b, int& exit_status);

/// The cells of a row of the constrained plans: the plan's (propellant of the burn), with the
/// aggregate pc_aggregate_after, verified the verification cells (empty without `refined`),
/// verified with the aggregate pc_aggregate_after_verified.
void write_several_cells(CsvWriter& csv, const PlanCsvLayout& layout, const SeveralOperationsInputs& in, bool verified,
                         const AggregateAvoidanceBurn& b, const std::optional<RefinedSeveralBurn>& refined);

/// The rows of a constrained several-FILE plan `cp` (constrained(), plan_operations.hpp): with
/// --best the burn `best()` returns, else one per grid time. Each is refined with `error` when
/// verified (refine_several), reported (report_unfinished) and written: the plan's cells
/// (write_several_cells), then `extra_cells(b)`, then the end of the row.
template <class B, class Constrained, class Best, class ExtraCells>
void write_several_rows(CsvWriter& csv, const PlanCsvLayout& layout, const SeveralOperationsInputs& in,
                        const SeveralBurnVerifier* verifier, const ExecutionError& error, const Constrained& cp,
                        const Best& best, const ExtraCells& extra_cells, int& exit_status) {
  const auto write = [&](B b) {
    std::optional<RefinedSeveralBurn> refined;
    if (verifier && plan_has_burn(b.status))
      refined = refine_several(*verifier, in.aggregate, in.requirement.max_pc, error, b, exit_status,
                               in.constraints.trigger_pc);
    report_unfinished(b, exit_status);
    write_several_cells(csv, layout, in, verifier != nullptr, b, refined);
    extra_cells(b);
    csv.end_row();
  };
  if (in.best) {
    write(best());
  } else {
    sweep_plans(cp, in.window, in.step_s, std::nullopt, "the earliest TCA",
                [&](const PlanSweepRow<B>& r) { write(r.burn); });
  }
}

}  // namespace cavoid::cli::cdm
