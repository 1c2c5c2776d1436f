#pragma once
/// @file nlopt_planner.hpp
/// Minimum impulsive delta-v by NLopt multistart constrained minimisation: the memo's
/// method (Section 3, fmincon + GlobalSearch) made deterministic and self-checking.
///
/// Decision variables: the impulse dv [m/s] (CW frame at the burn) and, when the burn
/// window has t_min < t_max, the burn time t [s before TCA]. Objective |dv|^2 / 2 (same
/// minimiser as the memo's Eq. 3, smooth at 0). Constraint: the criterion at TCA, solved
/// branch by branch (for the box, each of its six faces; a face that mirrors another
/// through dv -> -dv is not solved again) with SLSQP and analytic
/// gradients, from several seeded starts. Every returned point is re-checked: it must
/// satisfy the criterion and the first-order optimality (KKT) conditions of its branch.

#include <cstdint>
#include <limits>
#include <string>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/conjunction/tca_criterion.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// What to minimise: reach `criterion` at TCA with one impulse in [t_min, t_max] before TCA.
struct ImpulsiveProblem {
  CircularOrbit orbit;
  /// Not owned; must outlive the solve.
  const TcaCriterion* criterion = nullptr;
  /// Burn window [s before TCA], 0 < t_min <= t_max; equal means a fixed burn time.
  double t_min_before_tca_s = 0.0;
  double t_max_before_tca_s = 0.0;
  /// Bound on each impulse component [m/s] (the memo's dv_max).
  double dv_max_mps = 100.0;

  /// Throws cavoid::invalid_argument naming the first bad field.
  void validate() const;
};

/// Multistart and tolerance settings. Defaults are the ones the test suite certifies.
struct NloptOptions {
  /// Seed of the start-point generator (std::mt19937_64): same seed, same answer.
  std::uint64_t seed = 20131101;
  /// Random impulse starts per branch at a fixed burn time.
  int starts_per_branch = 2;
  /// Random impulse starts per branch and burn-time start when the burn time is free
  /// (the burn-time grid already spreads the starts).
  int starts_per_burn_time = 1;
  /// Burn-time starts per orbital period when the burn time is free (plus both ends):
  /// the local minima in burn time are about one period apart.
  int burn_time_starts_per_period = 4;
  /// Hard cap on burn-time starts for very long windows.
  int max_burn_time_starts = 2000;
  /// SLSQP stopping tolerances on the scaled variables and objective.
  double xtol_rel = 1e-12;
  double ftol_rel = 0.0;
  int max_evaluations_per_start = 200;
  /// Restarts of SLSQP from its own end point when that point fails the certificate.
  int restarts = 2;
  /// A point is feasible when its branch constraint g <= this (g is relative to the box size).
  double constraint_tolerance = 1e-9;
  /// KKT check: largest allowed sine of the angle between dv and the constraint normal,
  /// and largest allowed relative burn-time gradient of the Lagrangian at an interior time.
  double kkt_tolerance = 1e-6;
};

/// Outcome of a solve.
enum class SolveStatus {
  ok,           ///< best point feasible and KKT-certified for its branch
  uncertified,  ///< best feasible point failed the KKT check: do not trust it as a minimum
  failed,       ///< no start produced a feasible point
};

/// "ok", "uncertified" or "failed": the spelling used in CSV output.
const char* status_name(SolveStatus status);

struct NloptResult {
  SolveStatus status = SolveStatus::failed;
  /// Why, when status is not ok; otherwise a summary of the starts.
  std::string message;
  /// Best impulse [m/s] (CW frame at the burn) and its norm; NaN when failed.
  Vector3d dv_mps = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double dv_norm_mps = std::numeric_limits<double>::quiet_NaN();
  /// Burn time of the best point [s before TCA].
  double t_before_tca_s = std::numeric_limits<double>::quiet_NaN();
  /// Branch of the criterion the best point satisfies.
  std::size_t branch = 0;
  /// Local solves run, and those that ended without a certified feasible point.
  int starts = 0;
  int failed_starts = 0;
  /// Branches skipped because they are provably unreachable within dv_max (fixed burn time).
  int unreachable_branches = 0;
  /// Objective evaluations over all starts.
  long evaluations = 0;
};

/// Solves `problem` by NLopt multistart. Never throws for a numerical failure: the
/// result's status says what happened. Throws cavoid::invalid_argument for bad input.
NloptResult solve_nlopt(const ImpulsiveProblem& problem, const NloptOptions& options = {});

}  // namespace cavoid
