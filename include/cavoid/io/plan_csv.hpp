#pragma once
/// @file plan_csv.hpp
/// The CSV schema of cavoid-cdm plan, one writer for one conjunction and for several:
/// t_before_tca_s, dv_min_mps, dv_radial_mps, dv_intrack_mps, dv_crosstrack_mps, pc_before,
/// pc_after, miss_before_m, miss_after_m, status, then propellant_kg (with a propellant
/// model); with several conjunctions certified_global, dv_lower_bound_mps, pc_after_1..N;
/// with one, dv_nlopt_mps, nlopt_status (with the NLopt check) and the return columns
/// (restitution_csv.hpp). A failed burn has empty dv, pc_after and miss_after cells (and
/// pc_after_1..N); a pc_before or miss_before_m not known (NaN / inf, e.g. a Pc method that
/// did not converge before the burn) is an empty cell. cavoid-cdm appends pc_method
/// (apps/cdm/plan_pc_method.hpp): the method's name (2d, nc2d, nc3d), or with several FILEs
/// whose methods differ their names in FILE order joined by ';' (e.g. 2d;nc3d).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/avoidance/several_verification.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

/// Which columns a plan CSV has.
struct PlanCsvLayout {
  /// Number of conjunctions planned for at once (>= 1).
  std::size_t conjunctions = 1;
  bool propellant = false;
  /// One conjunction only: the NLopt cross-check columns.
  bool nlopt = false;
  /// One conjunction only: the return columns.
  bool restitution = false;
  /// Several conjunctions with the aggregate Pc (avoidance/aggregate_pc.hpp): pc_aggregate_after
  /// after pc_after_N.
  bool aggregate = false;
  /// Last: dynamics, pc_after_verified, miss_after_verified_m,
  /// tca_shift_s, verify_iterations (the nonlinear verification, docs/dynamics.md; after
  /// pc_after_N, and pc_aggregate_after, for several conjunctions).
  bool verification = false;
};

std::vector<std::string> plan_csv_columns(const PlanCsvLayout& layout);

/// The cells of one conjunction's burn up to propellant_kg; pc_before and miss_before_m are
/// the conjunction's before any burn.
void write_plan_csv_cells(CsvWriter& csv, const PlanCsvLayout& layout, const AvoidanceBurn& burn, double pc_before,
                          double miss_before_m, const std::optional<double>& propellant_kg);

/// The cells of a several-conjunction burn up to pc_after_N (the row is then complete):
/// pc_before / pc_after the largest, miss_before_m / miss_after_m the smallest over the
/// conjunctions.
void write_plan_csv_cells(CsvWriter& csv, const PlanCsvLayout& layout, const MultiAvoidanceBurn& burn,
                          const std::optional<double>& propellant_kg);

/// The pc_aggregate_after cell (layout.aggregate): 1 - prod(1 - pc_after_i), empty without a burn.
void write_plan_csv_aggregate_cell(CsvWriter& csv, const AggregateAvoidanceBurn& burn);
/// dv_nlopt_mps, nlopt_status of the NLopt cross-check of `burn` (0 and not_needed when no
/// burn is needed, an empty cell and failed when NLopt failed).
void write_plan_csv_nlopt_cells(CsvWriter& csv, const AvoidanceBurn& burn, const NloptResult& nlopt);

/// dynamics, pc_after_verified, miss_after_verified_m, tca_shift_s, verify_iterations (empty
/// cells but the first when there is no verified encounter: no burn, or no TCA found).
void write_plan_csv_verification_cells(CsvWriter& csv, const std::string& dynamics, const RefinedBurn* refined);

/// The same for one burn over several conjunctions (after pc_after_N): the largest verified
/// Pc, the smallest verified miss, the TCA shift of the conjunction with the largest
/// violation, and the refinement steps (empty cells but the first when some conjunction's
/// verification failed or there is no burn).
void write_plan_csv_verification_cells(CsvWriter& csv, const std::string& dynamics, const RefinedSeveralBurn* refined);

}  // namespace cavoid
