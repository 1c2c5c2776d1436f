// The CSV schema of cavoid-cdm tradespace; see trade_space_csv.hpp.
#include "cavoid/io/trade_space_csv.hpp"

namespace cavoid {

std::vector<std::string> trade_space_csv_columns() {
  return {"t_before_tca_s", "dv_mps",     "pc_optimal_direction", "pc_radial", "pc_intrack",
          "pc_crosstrack",  "dv_min_mps", "threshold_pc",         "status"};
}

void write_trade_space_csv_row(CsvWriter& csv, const TradeSpacePoint& p) {
  csv.field(p.t_before_tca_s).field(p.dv_mps).field(p.pc_optimal_direction);
  csv.field(p.pc_radial).field(p.pc_intrack).field(p.pc_crosstrack);
  if (p.minimum->status == PlanStatus::failed) {
    csv.empty();
  } else {
    csv.field(p.minimum->dv_norm_mps);
  }
  csv.field(p.threshold_pc);
  csv.field(std::string(plan_status_name(p.minimum->status)));
  csv.end_row();
}

}  // namespace cavoid
