// Burn-time sweeps of one burn for several conjunctions; see multi_pc_manoeuvre.hpp.
#include "cavoid/impulsive/multi_pc_manoeuvre.hpp"

#include <cmath>

#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/sweep.hpp"

namespace cavoid {

void sweep_multi_avoidance(const MultiConjunctionPlanner& planner, const BurnWindow& window, double step_s,
                           const std::optional<PropellantModel>& propellant,
                           const std::function<void(const MultiAvoidanceSweepRow&)>& row) {
  window.validate("--from-h/--to-h");
  detail::require_positive("burn-time step (--step-s) [s]", step_s);
  if (propellant) detail::require_positive("spacecraft mass (--mass-kg) [kg]", propellant->mass_kg);
  const double from = window.t_max_before_tca_s, to = window.t_min_before_tca_s;
  const double rows = std::floor((from - to) / step_s) + 1.0;
  if (!(rows <= static_cast<double>(max_sweep_points)))
    throw invalid_argument("--step-s = " + detail::format_value(step_s) + " s over --from-h/--to-h (" +
                           detail::format_value(from) + " s to " + detail::format_value(to) +
                           " s before the earliest TCA) implies " + detail::format_value(rows) +
                           " burn times, more than the limit of " + std::to_string(max_sweep_points) + " rows");
  if (from > to && !(from - step_s < from))
    throw invalid_argument("--step-s = " + detail::format_value(step_s) +
                           " s is below the resolution of a burn time of " + detail::format_value(from) + " s");
  for (long i = 0;; ++i) {
    const double t = std::max(to, from - static_cast<double>(i) * step_s);
    MultiAvoidanceSweepRow r;
    r.burn = planner.plan_at(t);
    if (propellant && r.burn.status != AvoidanceStatus::failed)
      r.propellant_kg = propellant->propellant_kg(r.burn.dv_norm_mps);
    row(r);
    if (t <= to) break;
  }
}

}  // namespace cavoid
