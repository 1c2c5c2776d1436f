#pragma once
/// @file charge_sweeps.hpp
/// Design-trade sweeps of the three-phase charge schedule (Wang & Schaub Figs. 8 and 10).

#include <vector>

#include "cavoid/electrostatic/charge_schedule.hpp"

namespace cavoid {

/// One point of the Fig. 8 sweep: charge products against the impact parameter d.
struct ImpactParameterPoint {
  double d_m;
  bool circular;  ///< circular transition (Fig. 8a) or general periapsis solution (Fig. 8b)
  double Q_I_c2, Q_II_c2;
};

/// For each d in [d_min, d_max] (points values; the offset replaces the component of the
/// initial relative position along the axis normal to the drift, as R2 = (x, d, 0) in
/// Eq. 62): the circular solution, and the periapsis solution for Q_I = k Q_I,c with k on
/// q_multiples (values that give no schedule are skipped).
std::vector<ImpactParameterPoint> sweep_impact_parameter(const TwoCraftState& base, const ChargedPair& pair,
                                                         const ScheduleRequest& request, double d_min_m, double d_max_m,
                                                         int points, const std::vector<double>& q_multiples);

/// One point of the Fig. 10 sweep.
struct MuIPoint {
  double mu_I_abs_m3ps2;
  ChargeSchedule schedule;
};

/// |mu_I| log-spaced over [mu_min_abs, mu_max_abs] (points values); mu_min_abs <= 0 means
/// just above |mu_I,c|, mu_max_abs <= 0 means 20 |mu_I,c|; a mu_min_abs below |mu_I,c| is
/// an invalid_argument. Infeasible values are skipped.
std::vector<MuIPoint> sweep_mu_I(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request,
                                 double mu_min_abs, double mu_max_abs, int points);

}  // namespace cavoid
