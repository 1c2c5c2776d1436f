#pragma once
/// @file pc_methods_csv.hpp
/// The columns `cavoid-cdm pc` appends after its 2-D ones: the recommended method
/// and Pc, Nc2D and Nc3D, the 2-D usage flags, the dilution analysis, and with --monte-carlo
/// the Monte Carlo estimate. One schema, in one place.
///
/// Columns: pc_method (2d|nc2d|nc3d), pc_recommended, nc2d, nc3d (empty when not computed),
/// usage_violations (';'-separated flag names of pc_usage.hpp, empty when none),
/// pc_max_dilution, dilution_scale_at_max, diluted (true|false); with Monte Carlo: pc_mc,
/// pc_mc_lo95, pc_mc_hi95 (Clopper-Pearson), mc_hits, mc_trials.

#include <optional>
#include <string>

#include "cavoid/conjunction/pc_dilution.hpp"
#include "cavoid/conjunction/pc_method.hpp"
#include "cavoid/conjunction/pc_monte_carlo.hpp"
#include "cavoid/conjunction/pc_usage.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

struct PcMethodsRow {
  PcRecommendation recommendation;
  std::optional<double> nc2d, nc3d;
  Pc2dUsage usage;
  PcDilution dilution;
  std::optional<PcMonteCarloResult> monte_carlo;
};

/// The appended header cells (the Monte Carlo ones when monte_carlo is true).
void write_pc_methods_header(CsvWriter& csv, bool monte_carlo);

/// One row's appended cells; the Monte Carlo cells when monte_carlo is true (row.monte_carlo
/// must then be set).
void write_pc_methods_fields(CsvWriter& csv, const PcMethodsRow& row, bool monte_carlo);

}  // namespace cavoid
