// Burn-time sweeps of one burn for several conjunctions; see multi_pc_manoeuvre.hpp.
#include "cavoid/avoidance/multi_pc_manoeuvre.hpp"

#include "cavoid/avoidance/pc_manoeuvre.hpp"

namespace cavoid {

void sweep_multi_avoidance(const MultiConjunctionPlanner& planner, const BurnWindow& window, double step_s,
                           const std::optional<PropellantModel>& propellant,
                           const std::function<void(const MultiAvoidanceSweepRow&)>& row) {
  for_each_sweep_time(window, step_s, propellant, "the earliest TCA", [&](double t) {
    MultiAvoidanceSweepRow r;
    r.burn = planner.plan_at(t);
    if (propellant && r.burn.status != AvoidanceStatus::failed)
      r.propellant_kg = propellant->propellant_kg(r.burn.dv_norm_mps);
    row(r);
  });
}

}  // namespace cavoid
