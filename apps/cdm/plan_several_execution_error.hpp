#pragma once
// cavoid-cdm plan with several FILEs and the burn's execution error (--execution-error-pct,
// --pointing-error-deg), with or without --aggregate-pc, --trigger-pc, --blackout-h and
// --thrust-axis (library: avoidance/several_execution_error.hpp). With kepler or j2 the plan is
// made on each conjunction's model map and every burn is verified and refined by
// SeveralBurnVerifier with the burn's covariance in each verified Pc_i (several_verification.hpp).
#include "cavoid/avoidance/execution_error.hpp"
#include "cdm/plan_several.hpp"

namespace cavoid::cli::cdm {

/// Writes the several-FILE plan CSV (plan_several_help()) with, under kepler or j2, the
/// verification columns of today's several-FILE plan (and pc_aggregate_after_verified with
/// --aggregate-pc), the verified Pc including the execution error; then the execution-error
/// columns appended (execution_error_pct, pointing_error_deg, pc_after_without_execution_error,
/// then with --aggregate-pc pc_aggregate_after_without_execution_error); returns the exit status
/// (3 when any row is uncertified or failed, as every execution-error plan, or not verified).
int run_plan_several_execution_error(const SeveralOperationsInputs& in, const ExecutionError& error);

}  // namespace cavoid::cli::cdm
