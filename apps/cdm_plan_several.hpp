#pragma once
// cavoid-cdm plan with several CDMs: one burn of the manoeuvring object that keeps every
// conjunction within the requirement (library: conjunction/multi_conjunction_avoidance.hpp).
// Kept apart from cavoid_cdm.cpp, which only dispatches here when given more than one FILE.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"

namespace cavoid::cli {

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
};

/// The --help paragraph of plan with several FILEs.
inline const char* plan_several_help() {
  return "Several FILEs (conjunctions of the same manoeuvring object, e.g. with different secondaries):\n"
         "one burn that keeps every conjunction within the requirement, each at its own lead time.\n"
         "--from-h/--to-h and t_before_tca_s are then hours/seconds before the EARLIEST TCA (so every\n"
         "burn is before every TCA); pc_before and pc_after are the largest over the conjunctions,\n"
         "miss_before_m and miss_after_m the smallest, and after status (and propellant_kg) come\n"
         "certified_global, dv_lower_bound_mps and pc_after_1..pc_after_N, one per FILE in the order\n"
         "given. The object designator of --manoeuvring-object must be the same in every FILE.\n"
         "dv_lower_bound_mps is the largest single-conjunction minimum: no burn avoiding all is\n"
         "smaller. Without a conflict between the conjunctions the minimum attains it and is\n"
         "certified global (certified_global true); when the single-conjunction optima conflict it\n"
         "is the best over a dense grid of each conjunction's avoidance boundary, feasible and\n"
         "first-order optimal (status ok) but global only to the grid's resolution\n"
         "(certified_global false; docs/conjunction.md, \"Several conjunctions, one burn\").\n"
         "--nlopt takes one FILE.";
}

inline int run_plan_several(const SeveralPlanInputs& in, const char* program) {
  const auto warn = [&](const std::vector<std::string>& warnings) {
    for (const auto& w : warnings) std::cerr << program << ": warning: " << w << "\n";
  };
  refuse_output_over_inputs(in.out, in.files);
  in.requirement.validate();
  in.window.validate("--from-h/--to-h");
  detail::require_positive("--step-s", in.step_s);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  for (const auto& path : in.files) {
    Conjunction c = read_conjunction(path);
    c.source = path;
    warn(c.warnings);
    const HardBodyRadius h = resolve_hard_body_radius(c, in.hbr_m);
    warn(h.warnings);
    hbr.push_back(h.hbr_m);
    conjunctions.push_back(std::move(c));
  }
  SeveralConjunctions several = several_conjunctions(conjunctions, hbr, in.requirement, in.object);
  warn(several.warnings);
  const MultiConjunctionPlanner planner =
      MultiConjunctionPlanner::of(std::move(several.problems), std::move(several.tca_offsets_s));

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.conjunctions = in.files.size();
  layout.propellant = in.propellant.has_value();
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  csv.end_row();
  int exit_status = exit_ok;
  auto write = [&](const MultiAvoidanceBurn& b, std::optional<double> prop) {
    if (b.status == AvoidanceStatus::failed || b.status == AvoidanceStatus::uncertified) {
      exit_status = exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << plan_status_name(b.status) << ": " << b.message
                << "\n";
    }
    write_plan_csv_cells(csv, layout, b, prop);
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

}  // namespace cavoid::cli
