#pragma once
/// @file nlopt_planner.hpp
/// Minimum impulsive delta-v by NLopt multistart constrained minimisation: the memo's
/// method (Section 3, fmincon + GlobalSearch) made deterministic and self-checking.
///
/// Decision variables: the impulse dv [m/s] (in the model's frame at the burn; CW: radial,
/// in-track, cross-track) and, when the burn window is not a single time, the burn time t
/// [s before TCA]. Objective |dv|^2 / 2 (same minimiser as the memo's Eq. 3, smooth at 0).
/// Constraint: the criterion at TCA on r_tca = B(t) dv from a LinearTransitionModel,
/// solved branch by branch (for the box, each of its six faces; a face that mirrors
/// another through r -> -r is not solved again: r is linear, hence odd, in dv for any
/// linear model) with SLSQP and analytic gradients, from several seeded starts. Every
/// returned point is re-checked: it must satisfy the criterion and the first-order
/// optimality (KKT) conditions of its branch.
///
/// The planner knows nothing of CW: it calls only model.position_from_impulse,
/// position_from_impulse_rate and time_scale_s. The CircularOrbit overload is a
/// convenience that builds a CwTransitionModel.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/avoidance/plan_status.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

/// What to minimise: one impulse, given in `window` (seconds before TCA), with each
/// component bounded by dv_max_mps. The dynamics and the criterion are solve_nlopt's
/// other arguments, so a problem holds no pointer and no orbit.
struct ImpulsiveProblem {
  /// Burn times [s before TCA], 0 < t_min <= t_max; a fixed burn time when equal.
  BurnWindow window;
  /// Bound on each impulse component [m/s] (the memo's dv_max).
  double dv_max_mps = 100.0;

  /// Throws cavoid::invalid_argument naming the first bad field.
  void validate() const;
};

/// Caps on the work of one solve_nlopt call: starts (per branch, per burn time, burn-time
/// starts) and a criterion's branches.
inline constexpr int nlopt_max_starts = 10000;
inline constexpr std::size_t nlopt_max_branches = 1000;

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

  /// Throws cavoid::invalid_argument naming the first bad setting.
  void validate() const;
};

/// Outcome of a solve: PlanStatus (plan_status.hpp; never not_needed here): ok, the best
/// point feasible and KKT-certified for its branch; uncertified, the best feasible point failed
/// the KKT check; failed, no start produced a feasible point.

struct NloptResult {
  SolveStatus status = SolveStatus::failed;
  /// Why, when status is not ok; otherwise a summary of the starts.
  std::string message;
  /// Best impulse [m/s] (the model's frame at the burn) and its norm; NaN when failed.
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

  /// True when the answer is proven: no branch can be reached within the impulse bound
  /// (decided exactly, before any local solve; fixed burn time and affine branches only).
  /// A valid problem without a solution, not an optimiser failure.
  bool proven_unreachable() const { return status == SolveStatus::failed && starts == 0 && unreachable_branches > 0; }
};

/// Minimum |dv| reaching `criterion` at TCA under the linear dynamics `model`, by NLopt
/// multistart. Both are used only during the call (nothing keeps a reference). Never
/// throws for a numerical failure: the result's status says what happened. Throws
/// cavoid::invalid_argument for a bad problem or options.
NloptResult solve_nlopt(const LinearTransitionModel& model, const TcaCriterion& criterion,
                        const ImpulsiveProblem& problem, const NloptOptions& options = {});

/// Convenience: the same with Clohessy-Wiltshire dynamics about `orbit` (CwTransitionModel).
NloptResult solve_nlopt(const CircularOrbit& orbit, const TcaCriterion& criterion, const ImpulsiveProblem& problem,
                        const NloptOptions& options = {});

}  // namespace cavoid
