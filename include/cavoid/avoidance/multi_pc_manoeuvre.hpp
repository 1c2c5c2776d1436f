#pragma once
/// @file multi_pc_manoeuvre.hpp
/// Burn-time sweeps of one burn for several conjunctions (conjunction/multi_conjunction_avoidance.hpp)
/// with the propellant of a thruster, as sweep_avoidance (pc_manoeuvre.hpp) for one.

#include <functional>
#include <optional>

#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/avoidance/pc_manoeuvre.hpp"

namespace cavoid {

/// One burn time of a several-conjunction sweep.
using MultiAvoidanceSweepRow = PlanSweepRow<MultiAvoidanceBurn>;

/// Burn times (seconds before the EARLIEST TCA) from window.t_max_before_tca_s down to t_min
/// in steps of step_s (the last step may be shorter; a fixed window gives one row), each
/// planned by `planner` and handed to `row` as it is computed. The same limits as
/// sweep_avoidance: cavoid::invalid_argument, before any work, for more than max_sweep_points
/// rows or a step below the resolution of the burn time.
void sweep_multi_avoidance(const MultiConjunctionPlanner& planner, const BurnWindow& window, double step_s,
                           const std::optional<PropellantModel>& propellant,
                           const std::function<void(const MultiAvoidanceSweepRow&)>& row);

}  // namespace cavoid
