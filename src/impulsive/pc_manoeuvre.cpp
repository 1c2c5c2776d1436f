// Planning layer for Pc-sized manoeuvres; see pc_manoeuvre.hpp.
#include "cavoid/impulsive/pc_manoeuvre.hpp"

#include <cmath>

#include "cavoid/conjunction/pc_criterion.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/impulsive/sweep.hpp"

namespace cavoid {

NloptResult solve_avoidance_nlopt(const AvoidanceProblem& problem, const BurnWindow& window, double dv_max_mps,
                                  const NloptOptions& options) {
  window.validate();
  const PcCriterion criterion(problem);
  return solve_nlopt(problem.linear_model(), criterion, ImpulsiveProblem{window, dv_max_mps}, options);
}

double PropellantModel::propellant_kg(double dv_mps) const {
  return propellant_from_initial_mass_kg(dv_mps, thruster.exhaust_velocity_max_mps(), mass_kg);
}

void for_each_sweep_time(const BurnWindow& window, double step_s, const std::optional<PropellantModel>& propellant,
                         const char* reference, const std::function<void(double)>& at) {
  window.validate("--from-h/--to-h");
  detail::require_positive("burn-time step (--step-s) [s]", step_s);
  if (propellant) detail::require_positive("spacecraft mass (--mass-kg) [kg]", propellant->mass_kg);
  const double from = window.t_max_before_tca_s, to = window.t_min_before_tca_s;
  // Refuse, before any work, a sweep beyond the documented row limit (memory would not
  // grow, but time would) and a step too small to move the burn time in double precision.
  const double rows = std::floor((from - to) / step_s) + 1.0;
  if (!(rows <= static_cast<double>(max_sweep_points)))
    throw invalid_argument("--step-s = " + detail::format_value(step_s) + " s over --from-h/--to-h (" +
                           detail::format_value(from) + " s to " + detail::format_value(to) + " s before " + reference +
                           ") implies " + detail::format_value(rows) + " burn times, more than the limit of " +
                           std::to_string(max_sweep_points) + " rows");
  if (from > to && !(from - step_s < from))
    throw invalid_argument("--step-s = " + detail::format_value(step_s) +
                           " s is below the resolution of a burn time of " + detail::format_value(from) + " s");
  for (long i = 0;; ++i) {
    const double t = std::max(to, from - static_cast<double>(i) * step_s);
    at(t);
    if (t <= to) break;
  }
}

void sweep_avoidance(const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s,
                     const std::optional<PropellantModel>& propellant,
                     const std::function<void(const AvoidanceSweepRow&)>& row) {
  for_each_sweep_time(window, step_s, propellant, "TCA", [&](double t) {
    AvoidanceSweepRow r;
    r.burn = planner.plan_at(t);
    if (propellant && r.burn.status != AvoidanceStatus::failed)
      r.propellant_kg = propellant->propellant_kg(r.burn.dv_norm_mps);
    row(r);
  });
}

}  // namespace cavoid
