#pragma once
/// @file burn.hpp
/// What every planner returns, and the algorithms written once over every planner: the
/// planner concept is `plan_at(t) -> B` with B derived from Burn (ExactAvoidancePlanner:
/// AvoidanceBurn, one Pc; MultiConjunctionPlanner: MultiAvoidanceBurn, several Pc).

#include <limits>
#include <string>

#include "cavoid/avoidance/plan_status.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/burn_time_search.hpp"

namespace cavoid {

/// The fields every plan has.
struct Burn {
  PlanStatus status = PlanStatus::failed;
  /// Why, when status is not ok; otherwise what the planner certified.
  std::string message;
  /// Burn time [s] before TCA (several conjunctions: before the earliest TCA).
  double t_before_tca_s = 0.0;
  /// Burn in the manoeuvring object's RTN frame at the burn (radial, in-track, cross-track)
  /// [m/s], and its norm.
  Vector3d dv_rtn_mps = Vector3d::Zero();
  double dv_norm_mps = 0.0;

  /// A burn to use: ok or not_needed (dv = 0).
  bool usable() const { return status == PlanStatus::ok || status == PlanStatus::not_needed; }
};

/// The burn of least |dv| over `window` for any planner (plan_at(t) returning a Burn):
/// plan_at on the grid of burn_time_scan (step_s, at most period_s / 32), then golden section
/// around the best grid time (numerics/burn_time_search.hpp); only usable burns count. If
/// no burn is needed at the first time, that burn is returned at once. Throws
/// cavoid::invalid_argument for a bad window or step, or a scan beyond the row limit.
template <class Planner>
auto best_burn_in(const Planner& planner, const BurnWindow& window, double step_s, double period_s)
    -> decltype(planner.plan_at(0.0)) {
  window.validate();
  detail::require_positive("burn-time step [s]", step_s);
  if (window.is_fixed()) return planner.plan_at(window.t_min_before_tca_s);
  const BurnTimeScan scan = burn_time_scan(window, step_s, period_s);
  const auto score = [](const Burn& b) {
    return b.usable() ? b.dv_norm_mps : std::numeric_limits<double>::infinity();
  };
  return best_over_burn_times(
      scan, [&](double t) { return planner.plan_at(t); }, score,
      [](const Burn& b) { return b.status == PlanStatus::not_needed; });
}

}  // namespace cavoid
