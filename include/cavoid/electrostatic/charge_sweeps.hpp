#pragma once
/// @file charge_sweeps.hpp
/// Design-trade sweeps of the three-phase charge schedule (Wang & Schaub Figs. 8 and 10).

#include <functional>
#include <string>
#include <vector>

#include "cavoid/electrostatic/charge_schedule.hpp"

namespace cavoid {

/// Whether a sweep point has a schedule (the CSV's `status` column).
enum class SweepPointStatus { ok, no_solution };
/// "ok" or "no_solution".
const char* sweep_point_status_name(SweepPointStatus status);

/// One point of the Fig. 8 sweep: charge products against the impact parameter d.
struct ImpactParameterPoint {
  double d_m;
  bool circular;           ///< circular transition (Fig. 8a) or general periapsis solution (Fig. 8b)
  double Q_I_c2, Q_II_c2;  ///< NaN when status is no_solution
  SweepPointStatus status = SweepPointStatus::ok;
  /// Why there is no schedule (the no_solution message), empty when ok.
  std::string reason;
  /// The multiple k of Q_I = k Q_I,c (1 for the circular row).
  double q_multiple = 1.0;
};

/// For each d in [d_min, d_max] (points values, both ends included; the offset replaces the
/// component of the initial relative position along the axis normal to the drift, as
/// R2 = (x, d, 0) in Eq. 62): the circular solution, and the periapsis solution for
/// Q_I = k Q_I,c with k on q_multiples (k = 1: the circular transition, the periapsis
/// branch's limit). Every (d, k) gives one point, in that order, passed to `sink` as it is
/// computed: points (1 + q_multiples.size()) in all. A point without a schedule has status
/// no_solution (and its reason); any other failure throws, naming the point.
void sweep_impact_parameter(const TwoCraftState& base, const ChargedPair& pair, const ScheduleRequest& request,
                            double d_min_m, double d_max_m, int points, const std::vector<double>& q_multiples,
                            const std::function<void(const ImpactParameterPoint&)>& sink);
/// The same, collected; `feasible_only` drops the no_solution points.
std::vector<ImpactParameterPoint> sweep_impact_parameter(const TwoCraftState& base, const ChargedPair& pair,
                                                         const ScheduleRequest& request, double d_min_m, double d_max_m,
                                                         int points, const std::vector<double>& q_multiples,
                                                         bool feasible_only = true);

/// One point of the Fig. 10 sweep.
struct MuIPoint {
  double mu_I_abs_m3ps2;
  ChargeSchedule schedule;  ///< meaningful only when status is ok
  SweepPointStatus status = SweepPointStatus::ok;
  std::string reason;
};

/// |mu_I| log-spaced over [mu_min_abs, mu_max_abs] (points values, both ends included);
/// mu_min_abs <= 0 means just above |mu_I,c|, mu_max_abs <= 0 means 20 |mu_I,c|; a
/// mu_min_abs below |mu_I,c| is an invalid_argument. Every value gives one point, passed to
/// `sink` as computed; one without a schedule has status no_solution; any other failure
/// throws, naming the point.
void sweep_mu_I(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request,
                double mu_min_abs, double mu_max_abs, int points, const std::function<void(const MuIPoint&)>& sink);
/// The same, collected; `feasible_only` drops the no_solution points.
std::vector<MuIPoint> sweep_mu_I(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request,
                                 double mu_min_abs, double mu_max_abs, int points, bool feasible_only = true);

}  // namespace cavoid
