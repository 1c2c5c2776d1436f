#include "cavoid/io/sweep_csv.hpp"

#include <cmath>

#include "cavoid/core/errors.hpp"
#include "cavoid/io/csv_writer.hpp"
#include "cavoid/io/restitution_csv.hpp"

namespace cavoid {

std::vector<std::string> sweep_csv_columns(const SweepSettings& settings) {
  std::vector<std::string> columns{"regime",        "t_before_tca_s",        "dv_min_mps",
                                   "dv_radial_mps", "dv_intrack_mps",        "dv_crosstrack_mps",
                                   "exit_axis",     "dv_intrack_theory_mps", "ddv_dt_mps_per_h"};
  if (settings.uses_nlopt()) columns.insert(columns.end(), {"dv_nlopt_mps", "nlopt_rel_gap", "nlopt_status"});
  if (settings.thruster) columns.emplace_back("propellant_kg");
  if (settings.restitution) {
    const auto r = restitution_csv_columns(settings.thruster.has_value());
    columns.insert(columns.end(), r.begin(), r.end());
  }
  return columns;
}

void write_sweep_csv_header(std::ostream& out, const SweepSettings& settings) {
  CsvWriter csv(out);
  for (const auto& column : sweep_csv_columns(settings)) csv.field(column);
  csv.end_row();
}

namespace {

/// A CsvWriter that refuses non-finite numbers, naming the column and the row.
class FiniteRow {
 public:
  FiniteRow(std::ostream& out, const SweepRow& row) : csv_(out), row_(row) {}
  FiniteRow& number(const char* column, double value) {
    if (!std::isfinite(value)) throw io_error(non_finite_cell_message(column, value, description()));
    csv_.field(value);
    return *this;
  }
  FiniteRow& text(const std::string& value) {
    csv_.field(value);
    return *this;
  }
  FiniteRow& empty() {
    csv_.empty();
    return *this;
  }
  void end() { csv_.end_row(); }
  CsvWriter& writer() { return csv_; }
  std::string description() const {
    return "regime " + row_.regime + ", t_before_tca_s = " + detail::format_value(row_.t_before_tca_s);
  }

 private:
  CsvWriter csv_;
  const SweepRow& row_;
};

}  // namespace

void write_sweep_csv_row(std::ostream& out, const SweepSettings& settings, const SweepRow& row) {
  FiniteRow csv(out, row);
  if (settings.restitution && !row.restitution)
    throw io_error("sweep row without its return although one is asked for");
  // The avoidance columns: the minimum-delta-v exit, or with optimise_total the joint optimum's burn.
  const Vector3d& dv = row.avoidance_dv_mps();
  csv.text(row.regime).number("t_before_tca_s", row.t_before_tca_s).number("dv_min_mps", row.avoidance_dv_norm_mps());
  csv.number("dv_radial_mps", dv(0))
      .number("dv_intrack_mps", dv(1))
      .number("dv_crosstrack_mps", dv(2))
      .text(axis_name(row.avoidance_exit_axis()));
  // +inf exactly where 4 sin(nt) = 3 nt: in-track thrust cannot reach the face at all.
  if (std::isinf(row.dv_intrack_theory_mps) && row.dv_intrack_theory_mps > 0)
    csv.empty();
  else
    csv.number("dv_intrack_theory_mps", row.dv_intrack_theory_mps);
  // The rate of change of the minimum: it does not describe the joint optimum's burn.
  if (settings.optimise_total)
    csv.empty();
  else
    csv.number("ddv_dt_mps_per_h", row.exact.ddv_dt_mps_per_s * 3600.0);
  if (settings.uses_nlopt()) {
    if (row.nlopt && row.nlopt->status != SolveStatus::failed) {
      csv.number("dv_nlopt_mps", row.nlopt->dv_norm_mps).number("nlopt_rel_gap", row.nlopt_rel_gap);
    } else {
      csv.empty().empty();
    }
    csv.text(row.nlopt ? status_name(row.nlopt->status) : "failed");
  }
  if (settings.thruster) {
    if (!row.propellant_kg) throw io_error("sweep row without propellant_kg although a thruster is set");
    csv.number("propellant_kg", *row.propellant_kg);
  }
  if (settings.restitution) {
    if (settings.thruster && !row.propellant_total_kg)
      throw io_error("sweep row without propellant_total_kg although a thruster is set");
    write_restitution_csv_cells(
        csv.writer(), row.restitution->return_optimum.manoeuvre, row.restitution->dv_total_mps, row.restitution->status,
        settings.thruster ? row.propellant_total_kg : std::optional<double>(), csv.description());
  }
  csv.end();
}

void write_sweep_csv_rows(std::ostream& out, const SweepSettings& settings, const std::vector<SweepRow>& rows) {
  for (const SweepRow& row : rows) write_sweep_csv_row(out, settings, row);
}

}  // namespace cavoid
