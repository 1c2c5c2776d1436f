// The CSV schema of cavoid-cdm tradespace; see trade_space_csv.hpp.
#include "cavoid/io/trade_space_csv.hpp"

#include "cavoid/io/plan_csv.hpp"

namespace cavoid {

std::vector<std::string> trade_space_csv_columns() {
  return {"t_before_tca_s", "dv_mps",     "pc_optimal_direction", "pc_radial", "pc_intrack",
          "pc_crosstrack",  "dv_min_mps", "threshold_pc",         "status"};
}

void write_trade_space_csv_row(CsvWriter& csv, const TradeSpacePoint& p) {
  write_trade_space_csv_cells(csv, p);
  csv.end_row();
}

void write_trade_space_csv_cells(CsvWriter& csv, const TradeSpacePoint& p) {
  csv.field(p.t_before_tca_s).field(p.dv_mps).field(p.pc_optimal_direction);
  csv.field(p.pc_radial).field(p.pc_intrack).field(p.pc_crosstrack);
  if (p.minimum->status == PlanStatus::failed) {
    csv.empty();
  } else {
    csv.field(p.minimum->dv_norm_mps);
  }
  csv.field(p.threshold_pc);
  csv.field(std::string(plan_status_name(p.minimum->status)));
}

std::vector<std::string> trade_space_verification_csv_columns() {
  return {"dv_min_verified_mps",   "dynamics",    "pc_after_verified",
          "miss_after_verified_m", "tca_shift_s", "verify_iterations"};
}

void write_trade_space_csv_verification_cells(CsvWriter& csv, const std::string& dynamics, const RefinedBurn* refined) {
  if (refined)
    csv.field(refined->dv_rtn_mps.norm());
  else
    csv.empty();
  write_plan_csv_verification_cells(csv, dynamics, refined);
}

}  // namespace cavoid
