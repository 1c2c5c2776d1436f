// Burn-time sweeps of one burn for several conjunctions; see multi_pc_manoeuvre.hpp.
#include "cavoid/avoidance/multi_pc_manoeuvre.hpp"

#include "cavoid/avoidance/pc_manoeuvre.hpp"

namespace cavoid {

void sweep_multi_avoidance(const MultiConjunctionPlanner& planner, const BurnWindow& window, double step_s,
                           const std::optional<PropellantModel>& propellant,
                           const std::function<void(const MultiAvoidanceSweepRow&)>& row) {
  sweep_plans(planner, window, step_s, propellant, "the earliest TCA", row);
}

}  // namespace cavoid
