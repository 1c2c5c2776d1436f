#pragma once
/// @file execution_error_planner.hpp
/// The least-|dv| burn that meets a Pc threshold with the burn's own execution error included
/// (execution_error.hpp): Pc(dv) = Pc2D(m0 + A dv, C0 + A C_dv(dv) A^T) <= max_pc.
///
/// Why a new planner: with C_dv = 0 the violating set {v > 0} is a fixed convex set of miss
/// vectors and ExactAvoidancePlanner certifies a global minimum. Here the covariance depends
/// on dv, so the set of burns with Pc(dv) > max_pc is no longer the preimage of a fixed convex
/// set, and along a ray dv = s u the Pc need not be monotone in s (the miss grows like s, the
/// covariance like s^2).
///
/// Method, at a fixed burn time t:
///  1. Along each unit direction u (RTN at the burn), the least s > 0 with Pc(s u) <= max_pc
///     e^-margin is the ray's first crossing: the ray is scanned from s_ref scan_start_fraction
///     upward by the factor scan_ratio until the first point that meets the threshold (so a
///     later re-entry into the violating set, or an earlier crossing that does not recover,
///     cannot be taken for it; a feasible dip narrower than one scan step can be missed), and
///     the crossing refined by the Illinois method between that point and the previous one;
///     s_ref is |dv| of the plan without execution error.
///  2. The cost f(u) = first crossing (the burn's |dv|) is minimised over the 2-sphere by NLopt
///     BOBYQA in the exponential-map chart of a seed direction, from the direction of the
///     no-error optimum, its opposite, and random_starts uniformly random directions
///     (std::mt19937_64 with a fixed seed, 53-bit uniforms): the best local minimum is kept.
///  3. The burn is f(u*) u*, feasible by construction (its Pc with the error included is
///     recomputed and checked).
/// Certification: none. The multistart is not a proof of the global minimum (no lower bound
/// over directions is computed), so a found burn has status uncertified and its message says
/// so; the tests compare it with a brute force over a Fibonacci grid of directions. With no
/// execution error (ExecutionError::none()) the planner returns ExactAvoidancePlanner's
/// certified plan unchanged.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/direction_search.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

struct ExecutionErrorOptions {
  /// Random seed directions beyond the no-error optimum and its opposite.
  int random_starts = 6;
  /// Seed of the random directions (same seed, same answer).
  std::uint64_t seed = 1;
  /// The ray scan: from s_ref scan_start_fraction, each point scan_ratio times the last
  /// (2^(1/4): 25 points from s_ref / 64 to s_ref).
  double scan_start_fraction = 1.0 / 64.0;
  double scan_ratio = 1.189207115002721;
  /// Relative accuracy of each ray's crossing s.
  double crossing_relative_tolerance = 1e-12;
  /// BOBYQA stops when a step changes the direction by less than this [rad], or the cost by
  /// less than cost_relative_tolerance, or after max_evaluations_per_start rays.
  double direction_tolerance_rad = 1e-9;
  double cost_relative_tolerance = 1e-13;
  int max_evaluations_per_start = 300;
  /// Crossings land at ln(Pc / max_pc) = -margin, so rounding never leaves Pc above max_pc.
  double margin = 1e-9;
  /// Of every Pc with the burn covariance included.
  Pc2dOptions pc_options{};
  /// Of the no-error plan (the seed, and the whole answer when there is no error).
  ExactAvoidanceOptions exact{};

  /// Throws cavoid::invalid_argument naming the value.
  void validate() const;
};

/// One ray's first crossing (see the file comment).
struct RayCrossing {
  bool found = false;                                   ///< false: no point of the scan up to s_max meets the threshold
  double s = std::numeric_limits<double>::quiet_NaN();  ///< |dv| of the crossing [m/s]
  int evaluations = 0;                                  ///< of g
};

namespace detail {
/// The first crossing of g (g(0) > 0 assumed) from above to <= 0 along s > 0: g at s_start
/// ratio^k, k = 0, 1, ..., while s <= s_max, then the Illinois method between the first point
/// with g <= 0 and the one before (0 for k = 0); the crossing returned has g(s) <= 0. A g
/// that is non-finite at a scan point ends the scan (found = false).
template <class G>
RayCrossing first_crossing(G&& g, double s_start, double ratio, double s_max, double relative_tolerance) {
  RayCrossing out;
  double prev = 0.0, s = s_start;
  double g_s = 0.0;
  for (; s <= s_max; prev = s, s *= ratio) {
    g_s = g(s);
    ++out.evaluations;
    if (!std::isfinite(g_s)) return out;
    if (g_s <= 0.0) break;
  }
  if (!(s <= s_max)) return out;
  RootTolerance tol;
  tol.relative_x = relative_tolerance;
  int count = 0;
  auto counted = [&](double x) {
    ++count;
    return g(x);
  };
  const double g_prev = prev == 0.0 ? std::numeric_limits<double>::infinity() : g(prev);
  if (prev != 0.0) ++out.evaluations;
  // g(0) is not evaluated (> 0 by assumption; 1 stands for it): the bracket is [0, s_start].
  const RootResult r = illinois(counted, prev, std::isfinite(g_prev) ? g_prev : 1.0, s, g_s, tol);
  out.evaluations += count;
  // Keep the feasible end: r.x when g(r.x) <= 0, else the bracket's upper end, which the
  // method keeps on the side of s (g <= 0) unless it moved; checked.
  double best = s;
  if (r.f <= 0.0 && r.x > 0.0) best = r.x;
  if (r.hi < best && r.hi > 0.0) {
    const double g_hi = g(r.hi);
    ++out.evaluations;
    if (g_hi <= 0.0) best = r.hi;
  }
  out.found = true;
  out.s = best;
  return out;
}
}  // namespace detail

/// A plan with execution error: AvoidanceBurn's fields (pc_after, log_pc_after,
/// violation_after with the burn covariance included; miss_after_m the mean miss), and:
struct ExecutionErrorBurn : AvoidanceBurn {
  /// Pc after the burn without its execution error (C0 alone) [-].
  double pc_after_without_error = 0.0;
  /// A C_dv A^T, the burn's covariance in the encounter plane [m^2].
  Matrix2d burn_covariance_m2 = Matrix2d::Zero();
  /// |dv| of the plan without execution error at the same time [m/s] (NaN if it failed).
  double dv_without_error_mps = std::numeric_limits<double>::quiet_NaN();
  /// Ray crossings computed (the cost of the direction search).
  int rays = 0;
};

/// The plan without execution error as an execution-error burn (a zero error, or the
/// starting point of a plan with one): its fields, pc_after_without_error its Pc, and
/// dv_without_error_mps its |dv| (NaN when it failed).
ExecutionErrorBurn as_execution_error_burn(const AvoidanceBurn& plan_without_error);

/// A failed execution-error burn t_before_tca_s [s] before TCA saying `why`, with the no-error
/// plan's |dv| [m/s] (NaN when that failed too).
ExecutionErrorBurn failed_execution_error_burn(double t_before_tca_s, double dv_without_error_mps, std::string why);

class ExecutionErrorPlanner {
 public:
  /// Shares `problem` (a Pc requirement: max_pc). Throws cavoid::invalid_argument for a null
  /// problem, a bad error or options, or a miss-distance requirement with a nonzero error
  /// (a miss distance has no covariance to add the error to).
  ExecutionErrorPlanner(std::shared_ptr<const AvoidanceProblem> problem, const ExecutionError& error,
                        const ExecutionErrorOptions& options = {});
  /// Holds a copy of `problem`.
  ExecutionErrorPlanner(const AvoidanceProblem& problem, const ExecutionError& error,
                        const ExecutionErrorOptions& options = {});

  const AvoidanceProblem& problem() const { return exact_.problem(); }
  const ExecutionError& error() const { return error_; }
  const ExactAvoidancePlanner& exact_planner() const { return exact_; }

  /// The least-|dv| burn found t seconds before TCA (see the file comment): uncertified when
  /// found (with error), ok/not_needed/... as ExactAvoidancePlanner without error, failed when
  /// no direction reaches the threshold below the escape margin. Never throws for a numerical
  /// failure.
  ExecutionErrorBurn plan_at(double t_before_tca_s) const;

  /// The burn of least |dv| over the window: plan_at on the grid of step_s (at most 1/32 of an
  /// orbit), then golden section about the best grid time (numerics/burn_time_search.hpp);
  /// ok, not_needed and uncertified (feasible) plans count.
  ExecutionErrorBurn best_in(const BurnWindow& window, double step_s) const;

  /// The first crossing along unit direction u at t (see the file comment), the scan from
  /// s_ref scan_start_fraction with factor `ratio` up to the escape margin: for tests and
  /// brute force.
  RayCrossing ray(double t_before_tca_s, const Vector3d& u, double s_ref, double ratio) const;

  /// `burn` with impulse dv [m/s] t seconds before TCA re-evaluated with the execution error:
  /// dv and its norm, the mean miss, the burn covariance, Pc, log Pc and violation with the
  /// error (ln(Pc / max_pc); with a zero error the problem's own violation, also for a miss
  /// distance), Pc without it. The status, message and search fields are left as they are.
  /// Throws cavoid::invalid_argument for a bad t or a non-finite dv, as the Pc kernel does.
  ExecutionErrorBurn evaluate(double t_before_tca_s, const Vector3d& dv, ExecutionErrorBurn burn) const;

 private:
  /// The direction search's outcome: the best ray crossing, its seeds and rays counted.
  struct Search {
    DirectionSearchResult found;
    std::size_t starts = 0;
    int rays = 0;
  };
  /// min over burn directions of the first ray crossing, seeded by the no-error plan `exact`.
  Search search_directions(double t, const AvoidanceBurn& exact) const;
  /// The burn of the search: failed (no direction below the escape margin, or infeasible at
  /// the evaluation), else uncertified with the search's account.
  ExecutionErrorBurn burn_of(double t, ExecutionErrorBurn burn, const Search& search) const;

  ExactAvoidancePlanner exact_;
  ExecutionError error_;
  ExecutionErrorOptions options_;
};

}  // namespace cavoid
