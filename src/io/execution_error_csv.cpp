// The execution-error columns of cavoid-cdm plan; see execution_error_csv.hpp.
#include "cavoid/io/execution_error_csv.hpp"

#include <cmath>

#include "cavoid/core/constants.hpp"

namespace cavoid {

std::vector<std::string> execution_error_csv_columns() {
  return {"execution_error_pct", "pointing_error_deg", "pc_after_without_execution_error"};
}

void write_execution_error_csv_cells(CsvWriter& csv, const ExecutionError& error, const ExecutionErrorBurn& burn) {
  csv.field(error.magnitude_fraction * 100.0).field(error.pointing_rad * 180.0 / constants::pi);
  // failed, blackout: no burn, no Pc after it; a value not known is an empty cell, never nan.
  if (!plan_has_burn(burn.status) || !std::isfinite(burn.pc_after_without_error)) {
    csv.empty();
  } else {
    csv.field(burn.pc_after_without_error);
  }
}

}  // namespace cavoid
