#pragma once
// cavoid-cdm plan with several CDMs: one burn of the manoeuvring object that keeps every
// conjunction within the requirement (library: conjunction/multi_conjunction_avoidance.hpp).
// Kept apart from cavoid_cdm.cpp, which only dispatches here when given more than one FILE.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_exit.hpp"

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
  in.requirement.validate();
  in.window.validate("--from-h/--to-h");
  detail::require_positive("--step-s", in.step_s);
  const std::size_t n = in.files.size();
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr, tca_s;
  conjunctions.reserve(n);
  for (const auto& path : in.files) {
    Conjunction c = read_conjunction(path);
    c.source = path;
    warn(c.warnings);
    const HardBodyRadius h = resolve_hard_body_radius(c, in.hbr_m);
    warn(h.warnings);
    hbr.push_back(h.hbr_m);
    try {
      tca_s.push_back(utc_seconds_since_2000(c.tca_utc));
    } catch (const invalid_argument& e) {
      throw invalid_argument(path + ": TCA: " + e.what());
    }
    conjunctions.push_back(std::move(c));
  }
  // The same manoeuvring object in every file (by its OBJECT_DESIGNATOR).
  const auto designator = [&](const Conjunction& c) {
    return in.object == 1 ? c.object1.designator : c.object2.designator;
  };
  for (std::size_t i = 1; i < n; ++i)
    if (designator(conjunctions[i]) != designator(conjunctions[0]))
      throw invalid_argument("plan with several CDMs needs the same manoeuvring object (--manoeuvring-object " +
                             std::to_string(in.object) + ") in all: " + in.files[0] + " has OBJECT_DESIGNATOR '" +
                             designator(conjunctions[0]) + "' but " + in.files[i] + " has '" +
                             designator(conjunctions[i]) + "'");
  if (designator(conjunctions[0]).empty())
    std::cerr << program << ": warning: the manoeuvring object has no OBJECT_DESIGNATOR: cannot check that the "
              << "files are of the same object\n";
  const double first = *std::min_element(tca_s.begin(), tca_s.end());
  std::vector<double> offsets;
  for (double t : tca_s) offsets.push_back(t - first);
  std::vector<AvoidanceProblem> problems;
  problems.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      problems.emplace_back(conjunctions[i], hbr[i], in.requirement, in.object);
    } catch (const invalid_argument& e) {
      throw invalid_argument(in.files[i] + ": " + e.what());
    }
  }
  std::vector<const AvoidanceProblem*> pointers;
  for (const auto& p : problems) pointers.push_back(&p);
  const MultiConjunctionPlanner planner(pointers, offsets);

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  std::vector<std::string> columns{"t_before_tca_s",    "dv_min_mps", "dv_radial_mps", "dv_intrack_mps",
                                   "dv_crosstrack_mps", "pc_before",  "pc_after",      "miss_before_m",
                                   "miss_after_m",      "status"};
  if (in.propellant) columns.emplace_back("propellant_kg");
  columns.insert(columns.end(), {"certified_global", "dv_lower_bound_mps"});
  for (std::size_t k = 1; k <= n; ++k) columns.push_back("pc_after_" + std::to_string(k));
  for (const auto& col : columns) csv.field(col);
  csv.end_row();
  int exit_status = exit_ok;
  auto write = [&](const MultiAvoidanceBurn& b, std::optional<double> prop) {
    const bool has_burn = b.status != AvoidanceStatus::failed;
    if (b.status == AvoidanceStatus::failed || b.status == AvoidanceStatus::uncertified) {
      exit_status = exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << avoidance_status_name(b.status) << ": "
                << b.message << "\n";
    }
    csv.field(b.t_before_tca_s);
    if (has_burn) {
      csv.field(b.dv_norm_mps).field(b.dv_rtn_mps(0)).field(b.dv_rtn_mps(1)).field(b.dv_rtn_mps(2));
    } else {
      csv.empty().empty().empty().empty();
    }
    csv.field(b.pc_before_max());
    if (has_burn) {
      csv.field(b.pc_after_max());
    } else {
      csv.empty();
    }
    csv.field(b.miss_before_min_m());
    if (has_burn) {
      csv.field(b.miss_after_min_m());
    } else {
      csv.empty();
    }
    csv.field(std::string(avoidance_status_name(b.status)));
    if (in.propellant) {
      if (prop) {
        csv.field(*prop);
      } else {
        csv.empty();
      }
    }
    csv.field(std::string(has_burn && b.certified_global ? "true" : "false"));
    if (std::isfinite(b.lower_bound_mps)) {
      csv.field(b.lower_bound_mps);
    } else {
      csv.empty();
    }
    for (const auto& o : b.conjunctions) {
      if (has_burn) {
        csv.field(o.pc_after);
      } else {
        csv.empty();
      }
    }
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
