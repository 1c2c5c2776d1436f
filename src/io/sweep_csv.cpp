#include "cavoid/io/sweep_csv.hpp"

#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

std::vector<std::string> sweep_csv_columns(const SweepSettings& settings) {
  std::vector<std::string> columns{"regime",        "t_before_tca_s",        "dv_min_mps",
                                   "dv_radial_mps", "dv_intrack_mps",        "dv_crosstrack_mps",
                                   "exit_axis",     "dv_intrack_theory_mps", "ddv_dt_mps_per_h"};
  if (settings.uses_nlopt()) columns.insert(columns.end(), {"dv_nlopt_mps", "nlopt_rel_gap", "nlopt_status"});
  if (settings.thruster) columns.emplace_back("propellant_kg");
  return columns;
}

void write_sweep_csv_header(std::ostream& out, const SweepSettings& settings) {
  CsvWriter csv(out);
  for (const auto& column : sweep_csv_columns(settings)) csv.field(column);
  csv.end_row();
}

void write_sweep_csv_rows(std::ostream& out, const SweepSettings& settings, const std::vector<SweepRow>& rows) {
  CsvWriter csv(out);
  for (const SweepRow& row : rows) {
    csv.field(row.regime).field(row.t_before_tca_s).field(row.exact.dv_norm_mps);
    for (int i = 0; i < 3; ++i) csv.field(row.exact.dv_mps(i));
    csv.field(std::string(axis_name(row.exact.exit_axis)))
        .field(row.dv_intrack_theory_mps)
        .field(row.exact.ddv_dt_mps_per_s * 3600.0);
    if (settings.uses_nlopt()) {
      if (row.nlopt && row.nlopt->status != SolveStatus::failed) {
        csv.field(row.nlopt->dv_norm_mps).field(row.nlopt->dv_norm_mps / row.exact.dv_norm_mps - 1.0);
      } else {
        csv.empty().empty();
      }
      csv.field(std::string(row.nlopt ? status_name(row.nlopt->status) : "failed"));
    }
    if (settings.thruster) csv.field(*row.propellant_kg);
    csv.end_row();
  }
}

}  // namespace cavoid
