#pragma once
/// @file operational_constraints.hpp
/// Constraints an operator flies with, wrapped around any planner (burn.hpp's concept
/// plan_at(t) -> B):
///  * a trigger apart from the remediation target: a conjunction whose Pc before any burn is
///    at or below trigger_pc is not_needed (dv 0); above it, the planner brings Pc to its own
///    requirement's max_pc (the target). The target must not exceed the trigger (CARA's
///    practice: act at 1e-4, fly to 1e-5, so that the next CDM does not trigger again).
///  * blackout windows: burn times [s before TCA] at which no burn is possible (ground
///    passes, eclipse, attitude). A burn time inside one (ends included) is a plan of status
///    PlanStatus::blackout with no burn numbers; best_burn_in scores it as unusable, so it is
///    never the best burn.
/// The decisions are taken before the planner runs (the planner is not called at a blacked-out
/// time, nor when the trigger does not fire), so the cost per burn time is one comparison.

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/plan_status.hpp"
#include "cavoid/core/burn_window.hpp"

namespace cavoid {

/// Burn times from_s..to_s seconds before TCA (from_s >= to_s >= 0, ends included) at which no
/// burn is possible. For several conjunctions the times count back from the earliest TCA, as
/// the several-conjunction planner's burn times do.
struct BlackoutWindow {
  double from_s = 0.0;  ///< earliest blacked-out time [s before TCA]
  double to_s = 0.0;    ///< latest blacked-out time [s before TCA] (<= from_s)

  /// The window between two times in hours before TCA, given in either order (a, b finite,
  /// >= 0). Throws cavoid::invalid_argument naming the value otherwise.
  static BlackoutWindow hours(double a_h, double b_h);
  bool contains(double t_before_tca_s) const { return t_before_tca_s <= from_s && t_before_tca_s >= to_s; }
  /// Throws cavoid::invalid_argument unless both ends are finite, >= 0 and from_s >= to_s.
  void validate() const;
};

/// The trigger, the blackouts, and the checks of them against a requirement and a window.
struct OperationalConstraints {
  /// A burn is planned only when the Pc before any burn exceeds this (none: the planner's own
  /// max_pc, i.e. the trigger is the target). In (0, 1).
  std::optional<double> trigger_pc;
  std::vector<BlackoutWindow> blackouts;

  bool blacked_out(double t_before_tca_s) const;
  /// Throws cavoid::invalid_argument for a trigger outside (0, 1), a target_pc above the
  /// trigger (both named), or a bad blackout window.
  void validate(double target_pc) const;
  /// True when a burn is needed: pc_before > trigger_pc (or, without a trigger, when
  /// `needed_by_target`, the planner's own decision).
  bool triggered(double pc_before, bool needed_by_target) const {
    return trigger_pc ? pc_before > *trigger_pc : needed_by_target;
  }
  /// Throws cavoid::no_solution when every burn time of the sweep grid of window and step_s
  /// (core/burn_time_grid.hpp) and every time of the window is blacked out (the window lies
  /// inside one blackout); returns a warning per blackout that covers no time of the window.
  std::vector<std::string> check_window(const BurnWindow& window, double step_s) const;
};

/// Any planner with the operational constraints: plan_at(t) is a blackout plan at a
/// blacked-out time, the planner's not-needed plan (`unburnt(t)`) when the trigger does not
/// fire, and the planner's plan otherwise. `unburnt` returns the planner's burn type with
/// status not_needed, dv 0 and the after-burn fields equal to the before-burn ones (or a base
/// of that type).
template <class Planner, class Unburnt>
class ConstrainedPlanner {
 public:
  /// `triggered`: OperationalConstraints::triggered of the conjunction(s) before any burn.
  ConstrainedPlanner(const Planner& planner, OperationalConstraints constraints, bool triggered, Unburnt unburnt)
      : planner_(&planner), constraints_(std::move(constraints)), triggered_(triggered), unburnt_(std::move(unburnt)) {}

  auto plan_at(double t_before_tca_s) const -> decltype(std::declval<const Planner&>().plan_at(0.0)) {
    if (constraints_.blacked_out(t_before_tca_s)) {
      auto b = unburnt_at(t_before_tca_s);
      b.status = PlanStatus::blackout;
      b.message = "burn time inside a blackout window";
      return b;
    }
    if (!triggered_) {
      auto b = unburnt_at(t_before_tca_s);
      b.message = "Pc before the burn is at or below the trigger";
      return b;
    }
    return planner_->plan_at(t_before_tca_s);
  }
  const Planner& planner() const { return *planner_; }
  bool triggered() const { return triggered_; }

 private:
  /// unburnt(t) as the planner's burn type (which may derive from unburnt's, e.g. FixedAxisBurn
  /// from AvoidanceBurn: the extra fields keep their defaults).
  auto unburnt_at(double t) const -> decltype(std::declval<const Planner&>().plan_at(0.0)) {
    decltype(std::declval<const Planner&>().plan_at(0.0)) b{};
    static_cast<decltype(unburnt_(t))&>(b) = unburnt_(t);
    return b;
  }
  const Planner* planner_;  // not owned: the wrapper lives for one sweep or search
  OperationalConstraints constraints_;
  bool triggered_;
  Unburnt unburnt_;
};

template <class Planner, class Unburnt>
ConstrainedPlanner<Planner, Unburnt> constrained(const Planner& planner, const OperationalConstraints& constraints,
                                                 bool triggered, Unburnt unburnt) {
  return ConstrainedPlanner<Planner, Unburnt>(planner, constraints, triggered, std::move(unburnt));
}

/// best_burn_in (burn.hpp) over a constrained planner: never a blackout time (a blacked-out
/// time scores as unusable). When the trigger does not fire, a not-needed burn at a time
/// outside every blackout. Throws cavoid::no_solution when the whole window is blacked out.
template <class Planner, class Unburnt>
auto best_constrained_burn_in(const ConstrainedPlanner<Planner, Unburnt>& planner,
                              const OperationalConstraints& constraints, const BurnWindow& window, double step_s,
                              double period_s) -> decltype(planner.plan_at(0.0)) {
  constraints.check_window(window, step_s);
  auto best = best_burn_in(planner, window, step_s, period_s);
  if (best.status != PlanStatus::blackout) return best;
  // best_burn_in returns its first grid time when nothing there is usable (e.g. it is blacked
  // out and every other time failed): say so rather than hand back a blackout as the best.
  best.status = PlanStatus::failed;
  best.message = "no usable burn outside the blackout windows";
  return best;
}

/// best_constrained_burn_in for the planners whose found burns are feasible but uncertified
/// (the execution-error planners, execution_error_planner.hpp): ok, not_needed and uncertified
/// plans count; failed and blacked-out times do not. Throws cavoid::no_solution when the whole
/// window is blacked out.
template <class Planner, class Unburnt>
auto best_constrained_feasible_burn_in(const ConstrainedPlanner<Planner, Unburnt>& planner,
                                       const OperationalConstraints& constraints, const BurnWindow& window,
                                       double step_s, double period_s) -> decltype(planner.plan_at(0.0)) {
  constraints.check_window(window, step_s);
  window.validate();
  detail::require_positive("burn-time step [s]", step_s);
  if (window.is_fixed()) return planner.plan_at(window.t_min_before_tca_s);
  const BurnTimeScan scan = burn_time_scan(window, step_s, period_s);
  const auto score = [](const Burn& b) {
    return plan_has_burn(b.status) ? b.dv_norm_mps : std::numeric_limits<double>::infinity();
  };
  auto best = best_over_burn_times(
      scan, [&](double t) { return planner.plan_at(t); }, score,
      [](const Burn& b) { return b.status == PlanStatus::not_needed; });
  if (plan_has_burn(best.status) || best.status == PlanStatus::failed) return best;
  best.status = PlanStatus::failed;
  best.message = "no usable burn outside the blackout windows";
  return best;
}

}  // namespace cavoid
