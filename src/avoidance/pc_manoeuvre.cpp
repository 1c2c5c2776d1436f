// Planning layer for Pc-sized manoeuvres; see pc_manoeuvre.hpp.
#include "cavoid/avoidance/pc_manoeuvre.hpp"

#include <cmath>

#include "cavoid/avoidance/pc_criterion.hpp"
#include "cavoid/core/burn_time_grid.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/avoidance/sweep.hpp"

namespace cavoid {

NloptResult solve_avoidance_nlopt(const AvoidanceProblem& problem, const BurnWindow& window, double dv_max_mps,
                                  const NloptOptions& options) {
  window.validate();
  const PcCriterion criterion(problem);
  return solve_nlopt(problem.model(), criterion, ImpulsiveProblem{window, dv_max_mps}, options);
}

void for_each_sweep_time(const BurnWindow& window, double step_s, const std::optional<PropellantModel>& propellant,
                         const char* reference, const std::function<void(double)>& at) {
  if (propellant) detail::require_positive("spacecraft mass mass_kg [kg]", propellant->mass_kg);
  const BurnTimeGrid grid = [&] {
    try {
      return BurnTimeGrid(window, step_s);
    } catch (const invalid_argument& e) {
      throw invalid_argument(std::string("burn times before ") + reference + ": " + e.what());
    }
  }();
  grid.for_each(at);
}

void sweep_avoidance(const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s,
                     const std::optional<PropellantModel>& propellant,
                     const std::function<void(const AvoidanceSweepRow&)>& row) {
  sweep_plans(planner, window, step_s, propellant, "TCA", row);
}

}  // namespace cavoid
