#pragma once
/// @file exact_avoidance.hpp
/// The exact minimum-|dv| burn that avoids one conjunction (avoidance.hpp), by a reduction to
/// a one-dimensional search over the boundary of the convex set S = {m : v(m) > 0}.
///
/// Derivation (docs/conjunction.md): at a fixed burn time the reachable miss vectors are
/// m = m0 + A dv, A = A(t) (2x3). For a target m the least |dv| is |Sigma^-1 U^T (m - m0)|
/// (A = U Sigma V^T, full rank), reached by dv = V Sigma^-1 U^T (m - m0). If m0 is in S, the
/// W-norm (W = U Sigma^-2 U^T) from m0 to any point outside S is at least that to the point
/// where the segment crosses the boundary of S (S convex), so the minimum is over the
/// boundary curve alone (the problem's AvoidanceBoundary, avoidance_boundary.hpp). S is star-shaped about 0
/// (log-concave and centrally symmetric, its maximum at 0), so in whitened coordinates w = L^-1 m (L L^T the
/// covariance) the boundary is w = rho(alpha) (cos alpha, sin alpha) with rho the unique root of v along each ray, and
/// rho(alpha + pi) = rho(alpha). The minimum |dv| is min over alpha of
/// c(alpha) = |Sigma^-1 U^T (L rho(alpha) u(alpha) - m0)|, a one-dimensional problem. The
/// boundary is computed once per conjunction (it does not depend on t): rho and rho' at
/// `boundary_points` angles, rho' by implicit differentiation. Per burn time, in
/// z = Sigma^-1 U^T (m - m0) (cost |z|, S convex around 0): every arc between two boundary
/// points lies beyond its chord, so the chord's distance from 0 bounds the cost on the arc from
/// below. Branch and bound splits the arc of least bound (first at the minimum of the
/// cubic-Hermite boundary, then at midpoints, each split one exact root find) until no arc
/// can beat the best point by more than certificate_gap: a certified global minimum. The
/// point is also checked for the first-order condition W (m - m0) antiparallel to grad v.
/// When A has rank 1 (burn times at whole orbital periods) the reachable set is a line and
/// the minimum is the nearer of its two crossings of the boundary.

#include <memory>
#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/plan_status.hpp"
#include "cavoid/core/burn_window.hpp"

namespace cavoid {

/// A burn for one conjunction (burn.hpp's fields: status, message, t_before_tca_s, dv_rtn_mps,
/// dv_norm_mps), with what it does to the conjunction.
struct AvoidanceBurn : Burn {
  /// Encounter-plane miss vector after the burn [m], its Pc and violation v.
  Vector2d miss_after_m = Vector2d::Zero();
  double pc_after = 0.0;
  double log_pc_after = 0.0;
  double violation_after = 0.0;
};

/// The record of impulse dv_rtn_mps [m/s] (RTN at the burn) t_before_tca_s [s] before TCA,
/// re-evaluated at TCA with `problem`'s Pc kernel: the time, the impulse and its norm, the miss,
/// Pc, log Pc and violation after it. Its status (failed) and message are the caller's to set.
/// t = 0 is a burn at TCA, which does not move the miss. Throws cavoid::invalid_argument for a
/// negative or non-finite t or a phase beyond the limit (AvoidanceProblem::check_burn_time), or
/// a non-finite dv (the Pc kernel refuses a non-finite miss).
AvoidanceBurn avoidance_burn_at(const AvoidanceProblem& problem, double t_before_tca_s, const Vector3d& dv_rtn_mps);

struct ExactAvoidanceOptions {
  // The boundary's angles and margin are the problem's (AvoidanceBoundaryOptions,
  // avoidance_boundary.hpp): the boundary is built once per problem.
  /// Branch and bound stops when no arc of the boundary can hold a burn cheaper than the best
  /// found by more than this fraction (the certificate of the global minimum), ...
  double certificate_gap = 1e-7;
  /// ... or, uncertified, after this many arc splits (each one root find on the boundary).
  int max_splits = 400;
  /// First-order sanity check: largest sine of the angle between W (m - m0) and grad v. The
  /// proof of optimality is the branch-and-bound gap; the cost is second order in this angle
  /// (and W can stretch it by the singular-value ratio of A), so the check is loose.
  double kkt_tolerance = 1e-3;
};

class ExactAvoidancePlanner {
 public:
  /// Holds a copy of `problem` (a value: nothing must outlive the planner).
  explicit ExactAvoidancePlanner(const AvoidanceProblem& problem, const ExactAvoidanceOptions& options = {});
  /// Shares `problem`; throws cavoid::invalid_argument when it is null.
  explicit ExactAvoidancePlanner(std::shared_ptr<const AvoidanceProblem> problem,
                                 const ExactAvoidanceOptions& options = {});

  const AvoidanceProblem& problem() const { return *problem_; }
  const std::shared_ptr<const AvoidanceProblem>& shared_problem() const { return problem_; }

  /// Minimum-|dv| burn t seconds before TCA (t > 0). Never throws for a numerical failure.
  AvoidanceBurn plan_at(double t_before_tca_s) const;

  /// The burn of least |dv| over the window: plan_at on a grid of `step_s` (<= 1/32 of an
  /// orbit if larger), then golden section around the best grid time.
  AvoidanceBurn best_in(const BurnWindow& window, double step_s) const;

  /// The boundary of S, for plots and tests: points in the encounter plane [m].
  std::vector<Vector2d> boundary_m() const;

 private:
  AvoidanceBurn finish(double t, const Vector2d& target, const Matrix23d& a, AvoidanceBurn burn) const;
  /// The burn when the requirement already holds: dv = 0.
  AvoidanceBurn not_needed(double t_before_tca_s) const;
  /// The first-order check of a rank-2 minimum and the certificate's message.
  void certify(AvoidanceBurn& burn, const Matrix2d& reduce, bool certified, int splits, double best_cost,
               double lower_bound) const;

  std::shared_ptr<const AvoidanceProblem> problem_;
  ExactAvoidanceOptions options_;
  bool needed_ = false;
};

}  // namespace cavoid
