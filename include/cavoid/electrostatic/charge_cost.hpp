#pragma once
/// @file charge_cost.hpp
/// The free parameter mu_I of the three-phase schedule chosen to minimise a charge cost
/// (Wang & Schaub Eq. 66): J1 = max(Q_I, |Q_II|) (peak charge, what sets the voltage) or
/// J2 = (2 t_B Q_I + t_II |Q_II|) / (2 t_B + t_II) (time-averaged charge).

#include "cavoid/electrostatic/charge_schedule.hpp"

namespace cavoid {

enum class ChargeCost { j1, j2 };

struct MuIOptimum {
  ChargeSchedule schedule;  ///< the plan at the optimum
  double cost_c2;           ///< J1 or J2 there [C^2]
  /// The optimum is at the edge of the searched range rather than inside it: at the lower
  /// edge, the minimum feasible |mu_I| (just above |mu_I,c|, where the schedule becomes the
  /// circular transition); at the upper edge, mu_I_max_abs.
  bool on_lower_edge;
  bool on_upper_edge;
  int evaluations;
};

/// Minimises `cost` over |mu_I| in (|mu_I,c|, mu_I_max_abs] for the request's branch
/// (periapsis or apoapsis): a log-spaced scan brackets the minimum, then golden-section
/// search refines it to a relative width of 1e-10. J1 has a kink at Q_I = |Q_II|, which
/// golden section handles (it needs unimodality, not smoothness). mu_I_max_abs <= 0 means
/// 100 |mu_I,c|. Throws cavoid::invalid_argument for the circular branch or a bad range,
/// cavoid::no_solution (as plan_three_phase) if no mu_I in the range gives a schedule.
MuIOptimum optimise_mu_I(const TwoCraftState& initial, const ChargedPair& pair, ScheduleRequest request,
                         ChargeCost cost, double mu_I_max_abs = 0.0);

/// The former spelling of optimise_mu_I (cavoid spells -ise everywhere).
inline MuIOptimum optimize_mu_I(const TwoCraftState& initial, const ChargedPair& pair, ScheduleRequest request,
                                ChargeCost cost, double mu_I_max_abs = 0.0) {
  return optimise_mu_I(initial, pair, request, cost, mu_I_max_abs);
}

}  // namespace cavoid
