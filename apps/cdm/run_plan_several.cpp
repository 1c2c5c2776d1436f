#include <optional>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_several.hpp"
#include "cdm/several_rows.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"

namespace cavoid::cli::cdm {

int run_plan_several(const SeveralPlanInputs& in) {
  check_several(in);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  read_several(in, conjunctions, hbr);
  SeveralConjunctions several =
      several_conjunctions(conjunctions, hbr, in.requirement, in.object, in.dynamics, in.window.t_max_before_tca_s);
  warn(several.warnings);
  // kepler, j2: the burn verified per conjunction at its own lead and refined (docs/dynamics.md).
  const auto verifier = several_verifier(in, conjunctions, hbr, several);
  const MultiConjunctionPlanner planner =
      MultiConjunctionPlanner::of(std::move(several.problems), std::move(several.tca_offsets_s));

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  const PlanCsvLayout layout = write_several_header(csv, in, false, verifier != nullptr);
  csv.end_row();
  int exit_status = exit_ok;
  auto write = [&](MultiAvoidanceBurn b, std::optional<double> prop) {
    // kepler, j2: dv_* become the refined burn; pc_after* stay the linear model's.
    std::optional<RefinedSeveralBurn> refined;
    if (verifier && b.status != AvoidanceStatus::failed) {
      refined = refine_several(*verifier, false, in.requirement.max_pc, ExecutionError{}, b, exit_status);
      if (in.propellant) prop = in.propellant->propellant_kg(b.dv_norm_mps);
    }
    report_unfinished(b, exit_status);
    write_plan_csv_cells(csv, layout, b, prop);
    if (verifier) write_plan_csv_verification_cells(csv, dynamics_name(in.dynamics), refined ? &*refined : nullptr);
    csv.end_row();
  };
  if (in.best) {
    const MultiAvoidanceBurn b = planner.best_in(in.window, in.step_s);
    std::optional<double> prop;
    if (in.propellant && b.status != AvoidanceStatus::failed) prop = in.propellant->propellant_kg(b.dv_norm_mps);
    write(b, prop);
  } else {
    sweep_multi_avoidance(planner, in.window, in.step_s, in.propellant,
                          [&](const MultiAvoidanceSweepRow& r) { write(r.burn, r.propellant_kg); });
  }
  file.commit();
  return exit_status;
}

}  // namespace cavoid::cli::cdm
