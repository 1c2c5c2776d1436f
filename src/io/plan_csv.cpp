// The CSV schema of cavoid-cdm plan; see plan_csv.hpp.
#include "cavoid/io/plan_csv.hpp"

#include <algorithm>
#include <cmath>

#include "cavoid/io/restitution_csv.hpp"

namespace cavoid {

namespace {

void optional_cell(CsvWriter& csv, bool present, double value) {
  if (present) {
    csv.field(value);
  } else {
    csv.empty();
  }
}

/// The columns every plan row has, up to propellant_kg.
void common_cells(CsvWriter& csv, const PlanCsvLayout& layout, const Burn& burn, double pc_before, double pc_after,
                  double miss_before_m, double miss_after_m, const std::optional<double>& propellant_kg) {
  const bool has_burn = plan_has_burn(burn.status);
  csv.field(burn.t_before_tca_s);
  if (has_burn) {
    csv.field(burn.dv_norm_mps).field(burn.dv_rtn_mps(0)).field(burn.dv_rtn_mps(1)).field(burn.dv_rtn_mps(2));
  } else {
    csv.empty().empty().empty().empty();
  }
  // A before-burn value not known (a failed row of a Pc method that did not converge, or no
  // conjunction outcome) is an empty cell, never nan / inf.
  optional_cell(csv, std::isfinite(pc_before), pc_before);
  optional_cell(csv, has_burn, pc_after);
  optional_cell(csv, std::isfinite(miss_before_m), miss_before_m);
  optional_cell(csv, has_burn, miss_after_m);
  csv.field(std::string(plan_status_name(burn.status)));
  if (layout.propellant) optional_cell(csv, propellant_kg.has_value(), propellant_kg.value_or(0.0));
}

}  // namespace

std::vector<std::string> plan_csv_columns(const PlanCsvLayout& layout) {
  std::vector<std::string> columns{"t_before_tca_s",    "dv_min_mps", "dv_radial_mps", "dv_intrack_mps",
                                   "dv_crosstrack_mps", "pc_before",  "pc_after",      "miss_before_m",
                                   "miss_after_m",      "status"};
  if (layout.propellant) columns.emplace_back("propellant_kg");
  if (layout.conjunctions > 1) {
    columns.insert(columns.end(), {"certified_global", "dv_lower_bound_mps"});
    for (std::size_t k = 1; k <= layout.conjunctions; ++k) columns.push_back("pc_after_" + std::to_string(k));
    if (layout.aggregate) columns.emplace_back("pc_aggregate_after");
    if (layout.verification)
      columns.insert(columns.end(),
                     {"dynamics", "pc_after_verified", "miss_after_verified_m", "tca_shift_s", "verify_iterations"});
    return columns;
  }
  if (layout.nlopt) columns.insert(columns.end(), {"dv_nlopt_mps", "nlopt_status"});
  if (layout.restitution) {
    const auto more = restitution_csv_columns(layout.propellant);
    columns.insert(columns.end(), more.begin(), more.end());
  }
  if (layout.verification)
    columns.insert(columns.end(),
                   {"dynamics", "pc_after_verified", "miss_after_verified_m", "tca_shift_s", "verify_iterations"});
  return columns;
}

void write_plan_csv_verification_cells(CsvWriter& csv, const std::string& dynamics, const RefinedBurn* refined) {
  csv.field(dynamics);
  if (refined && refined->encounter.found) {
    csv.field(refined->encounter.pc).field(refined->encounter.miss_m.norm()).field(refined->encounter.tca_shift_s);
    csv.field(static_cast<double>(refined->iterations));
  } else {
    csv.empty().empty().empty().empty();
  }
}

void write_plan_csv_verification_cells(CsvWriter& csv, const std::string& dynamics, const RefinedSeveralBurn* refined) {
  csv.field(dynamics);
  const auto found = [](const VerifiedEncounter& e) { return e.found; };
  if (refined && !refined->encounters.empty() &&
      std::all_of(refined->encounters.begin(), refined->encounters.end(), found)) {
    csv.field(refined->pc_max()).field(refined->miss_min_m()).field(refined->binding().tca_shift_s);
    csv.field(static_cast<double>(refined->iterations));
  } else {
    csv.empty().empty().empty().empty();
  }
}

void write_plan_csv_cells(CsvWriter& csv, const PlanCsvLayout& layout, const AvoidanceBurn& burn, double pc_before,
                          double miss_before_m, const std::optional<double>& propellant_kg) {
  common_cells(csv, layout, burn, pc_before, burn.pc_after, miss_before_m, burn.miss_after_m.norm(), propellant_kg);
}

void write_plan_csv_cells(CsvWriter& csv, const PlanCsvLayout& layout, const MultiAvoidanceBurn& burn,
                          const std::optional<double>& propellant_kg) {
  const bool has_burn = plan_has_burn(burn.status);
  common_cells(csv, layout, burn, burn.pc_before_max(), burn.pc_after_max(), burn.miss_before_min_m(),
               burn.miss_after_min_m(), propellant_kg);
  csv.field(std::string(has_burn && burn.certified_global ? "true" : "false"));
  optional_cell(csv, std::isfinite(burn.lower_bound_mps), burn.lower_bound_mps);
  // One cell per FILE of the layout, also when a failed burn has no outcomes.
  for (std::size_t k = 0; k < layout.conjunctions; ++k)
    optional_cell(csv, has_burn && k < burn.conjunctions.size(),
                  k < burn.conjunctions.size() ? burn.conjunctions[k].pc_after : 0.0);
}

void write_plan_csv_aggregate_cell(CsvWriter& csv, const AggregateAvoidanceBurn& burn) {
  optional_cell(csv, plan_has_burn(burn.status), burn.pc_aggregate_after);
}

void write_plan_csv_nlopt_cells(CsvWriter& csv, const AvoidanceBurn& burn, const NloptResult& nlopt) {
  if (burn.status == PlanStatus::not_needed) {
    csv.field(0.0).field(std::string("not_needed"));
  } else if (nlopt.status == PlanStatus::failed) {
    csv.empty().field(std::string("failed"));
  } else {
    csv.field(nlopt.dv_norm_mps).field(std::string(plan_status_name(nlopt.status)));
  }
}

}  // namespace cavoid
