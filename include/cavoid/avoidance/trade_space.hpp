#pragma once
/// @file trade_space.hpp
/// The operator's trade space of one conjunction: for each burn time of a sweep and each
/// impulse magnitude on [0, dv_max], the Pc after a burn along the time's minimum-|dv|
/// direction and along each RTN axis (the better sign). docs/make_conjunction_figures.py
/// draws it from the CSV of io/trade_space_csv.hpp.

#include <functional>

#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/core/burn_window.hpp"

namespace cavoid {

/// One point of the trade space.
struct TradeSpacePoint {
  double t_before_tca_s = 0.0;
  /// Impulse magnitude [m/s].
  double dv_mps = 0.0;
  /// Pc after dv_mps along the minimum-|dv| direction at this time (radial if no burn is needed).
  double pc_optimal_direction = 0.0;
  /// Pc after a pure radial / in-track / cross-track burn of dv_mps, the better of its two signs.
  double pc_radial = 0.0, pc_intrack = 0.0, pc_crosstrack = 0.0;
  /// The minimum-|dv| burn at this time (the planner's), and the threshold (0 for a miss requirement).
  const AvoidanceBurn* minimum = nullptr;
  double threshold_pc = 0.0;
};

/// The default dv axis: twice the largest certified minimum |dv| over the sweep (1 m/s if
/// there is none). Throws as sweep_avoidance.
double trade_space_dv_max(const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s);

/// The trade space over the burn times of sweep_avoidance (BurnTimeGrid of window and step_s)
/// and dv_points magnitudes from 0 to dv_max_mps, each point handed to `point` as it is
/// computed (the burn times in order, then the magnitudes). Throws cavoid::invalid_argument
/// for dv_points < 2, a bad dv_max_mps, and as sweep_avoidance.
void trade_space(const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s, double dv_max_mps,
                 int dv_points, const std::function<void(const TradeSpacePoint&)>& point);

}  // namespace cavoid
