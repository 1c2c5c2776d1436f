#include "cavoid/io/restitution_csv.hpp"

#include <cmath>

#include "cavoid/core/errors.hpp"

namespace cavoid {

std::vector<std::string> restitution_csv_columns(bool with_propellant) {
  std::vector<std::string> columns{"t_return_1_after_tca_s",
                                   "dv_return_1_radial_mps",
                                   "dv_return_1_intrack_mps",
                                   "dv_return_1_crosstrack_mps",
                                   "t_return_2_after_tca_s",
                                   "dv_return_2_radial_mps",
                                   "dv_return_2_intrack_mps",
                                   "dv_return_2_crosstrack_mps",
                                   "dv_return_total_mps",
                                   "dv_total_mps",
                                   "return_status"};
  if (with_propellant) columns.emplace_back("propellant_total_kg");
  return columns;
}

std::string non_finite_cell_message(const char* column, double value, const std::string& row_description) {
  return std::string("refusing to write ") + column + " = " + detail::format_value(value) + " (" + row_description +
         "): every number in the CSV must be finite";
}

void write_restitution_csv_cells(CsvWriter& csv, const CwReturn& manoeuvre, double dv_total_mps, SolveStatus status,
                                 const std::optional<double>& propellant_total_kg, const std::string& row_description) {
  const auto number = [&](const char* column, double value) {
    if (!std::isfinite(value)) throw io_error(non_finite_cell_message(column, value, row_description));
    csv.field(value);
  };
  number("t_return_1_after_tca_s", manoeuvre.t_1_after_tca_s);
  number("dv_return_1_radial_mps", manoeuvre.dv_1_mps(0));
  number("dv_return_1_intrack_mps", manoeuvre.dv_1_mps(1));
  number("dv_return_1_crosstrack_mps", manoeuvre.dv_1_mps(2));
  number("t_return_2_after_tca_s", manoeuvre.t_2_after_tca_s);
  number("dv_return_2_radial_mps", manoeuvre.dv_2_mps(0));
  number("dv_return_2_intrack_mps", manoeuvre.dv_2_mps(1));
  number("dv_return_2_crosstrack_mps", manoeuvre.dv_2_mps(2));
  number("dv_return_total_mps", manoeuvre.dv_total_mps);
  number("dv_total_mps", dv_total_mps);
  csv.field(std::string(status_name(status)));
  if (propellant_total_kg) number("propellant_total_kg", *propellant_total_kg);
}

}  // namespace cavoid
