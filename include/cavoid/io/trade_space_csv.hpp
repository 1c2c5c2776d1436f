#pragma once
/// @file trade_space_csv.hpp
/// The CSV schema of cavoid-cdm tradespace: t_before_tca_s, dv_mps, pc_optimal_direction,
/// pc_radial, pc_intrack, pc_crosstrack, dv_min_mps (empty for a failed minimum),
/// threshold_pc, status (of the minimum-|dv| solve), one row per TradeSpacePoint.

#include <string>
#include <vector>

#include "cavoid/avoidance/trade_space.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

std::vector<std::string> trade_space_csv_columns();
void write_trade_space_csv_row(CsvWriter& csv, const TradeSpacePoint& point);

}  // namespace cavoid
