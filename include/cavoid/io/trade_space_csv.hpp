#pragma once
/// @file trade_space_csv.hpp
/// The CSV schema of cavoid-cdm tradespace: t_before_tca_s, dv_mps, pc_optimal_direction,
/// pc_radial, pc_intrack, pc_crosstrack, dv_min_mps (empty for a failed minimum),
/// threshold_pc, status (of the minimum-|dv| solve), one row per TradeSpacePoint; with
/// kepler/j2 dynamics (cavoid-cdm tradespace) each row then ends with the verified minimum
/// burn of its time: dv_min_verified_mps, dynamics, pc_after_verified, miss_after_verified_m,
/// tca_shift_s, verify_iterations (docs/dynamics.md).

#include <string>
#include <vector>

#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/trade_space.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

std::vector<std::string> trade_space_csv_columns();
/// The row of `point`, ended.
void write_trade_space_csv_row(CsvWriter& csv, const TradeSpacePoint& point);
/// The cells of trade_space_csv_columns for `point`, the row left open.
void write_trade_space_csv_cells(CsvWriter& csv, const TradeSpacePoint& point);

/// The columns appended with kepler/j2 dynamics: the time's minimum burn verified by nonlinear
/// propagation and refined (avoidance/burn_verification.hpp), as cavoid-cdm plan reports it.
std::vector<std::string> trade_space_verification_csv_columns();
/// dv_min_verified_mps (|dv| of the refined burn [m/s]; empty when `refined` is null: no
/// burn), then the plan's verification cells (write_plan_csv_verification_cells).
void write_trade_space_csv_verification_cells(CsvWriter& csv, const std::string& dynamics, const RefinedBurn* refined);

}  // namespace cavoid
