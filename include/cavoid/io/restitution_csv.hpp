#pragma once
/// @file restitution_csv.hpp
/// The return (restitution) columns shared by cavoid-sweep and cavoid-cdm plan: their names
/// and one row's cells, so both tools write the same schema.

#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/avoidance/restitution.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

/// In order: t_return_1_after_tca_s,dv_return_1_radial_mps,dv_return_1_intrack_mps,
/// dv_return_1_crosstrack_mps,t_return_2_after_tca_s,dv_return_2_radial_mps,
/// dv_return_2_intrack_mps,dv_return_2_crosstrack_mps,dv_return_total_mps,dv_total_mps,
/// return_status, then with_propellant propellant_total_kg.
std::vector<std::string> restitution_csv_columns(bool with_propellant);

/// Appends those cells to the row being written by `csv`: the return's burns (CW frame at
/// each burn), the total avoidance + return and `status`, then propellant_total_kg if
/// `propellant_total_kg` is set. Every number must be finite: throws cavoid::io_error, naming
/// the column and `row_description` (e.g. "regime leo, t_before_tca_s = 3600"), rather than
/// write a non-finite one.
void write_restitution_csv_cells(CsvWriter& csv, const CwReturn& manoeuvre, double dv_total_mps, SolveStatus status,
                                 const std::optional<double>& propellant_total_kg, const std::string& row_description);

/// The message of that io_error, for writers that check their other columns the same way.
std::string non_finite_cell_message(const char* column, double value, const std::string& row_description);

}  // namespace cavoid
