#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_operations.hpp"
#include "cdm/plan_several.hpp"
#include "cdm/several_rows.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"

namespace cavoid::cli::cdm {

int run_plan_several_operations(const SeveralOperationsInputs& in) {
  check_several(in,
                "--trigger-pc, --blackout-h, --thrust-axis and --aggregate-pc with several FILEs need a Pc target "
                "(--max-pc), not --min-miss-m");
  check_blackouts(in.constraints, in.window, in.step_s, program);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  read_several(in, conjunctions, hbr);
  const AggregatePcPlanner planner(conjunctions, hbr, in.requirement.max_pc, in.object, aggregate_pc_options(in));
  // kepler, j2: the burn verified per conjunction at its own lead and refined (docs/dynamics.md).
  const auto verifier = several_verifier(in, conjunctions, hbr);
  warn(planner.warnings());
  const bool triggered = in.constraints.triggered(planner.pc_before(), planner.pc_before() > in.requirement.max_pc);
  const auto cp = constrained(planner, in.constraints, triggered, [&](double t) { return planner.unburnt(t); });

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  const bool verified = verifier != nullptr;
  const PlanCsvLayout layout = write_several_header(csv, in, in.aggregate, verified);
  csv.end_row();
  int exit_status = exit_ok;
  // kepler, j2: dv_* become the refined burn; pc_after* stay the linear model's.
  write_several_rows<AggregateAvoidanceBurn>(
      csv, layout, in, verifier.get(), ExecutionError{}, cp,
      [&] { return best_constrained_burn_in(cp, in.constraints, in.window, in.step_s, planner.shortest_period_s()); },
      [](const AggregateAvoidanceBurn&) {}, exit_status);
  file.commit();
  return exit_status;
}

}  // namespace cavoid::cli::cdm
