#pragma once
/// @file execution_error_csv.hpp
/// The columns cavoid-cdm plan appends, last, when a burn is planned with its execution error
/// (avoidance/execution_error_planner.hpp): execution_error_pct (1-sigma magnitude error,
/// per cent of |dv|), pointing_error_deg (1-sigma pointing error, degrees), and
/// pc_after_without_execution_error (the row's burn with the CDM covariance alone; pc_after
/// then includes the burn's covariance). Empty last cell for a failed or blacked-out burn.

#include <string>
#include <vector>

#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

std::vector<std::string> execution_error_csv_columns();

void write_execution_error_csv_cells(CsvWriter& csv, const ExecutionError& error, const ExecutionErrorBurn& burn);

}  // namespace cavoid
