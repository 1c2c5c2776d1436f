#include "cavoid/electrostatic/charge_sweeps.hpp"

#include <cmath>
#include <limits>

namespace cavoid {

const char* sweep_point_status_name(SweepPointStatus status) {
  return status == SweepPointStatus::ok ? "ok" : "no_solution";
}

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Runs one sweep point's plan; a failure other than no_solution is rethrown with the
/// point named (same type, so that the CLI's exit status is unchanged).
template <class F>
auto at_point(const std::string& where, F&& plan) {
  try {
    return plan();
  } catch (const no_solution&) {
    throw;
  } catch (const invalid_argument& e) {
    throw invalid_argument(where + ": " + e.what());
  } catch (const integration_error& e) {
    throw integration_error(where + ": " + e.what());
  } catch (const convergence_error& e) {
    throw convergence_error(where + ": " + e.what());
  }
}

/// The preconditions of sweep_impact_parameter (see its header).
void check_impact_sweep(const ChargedPair& pair, const ScheduleRequest& request, double d_min_m, double d_max_m,
                        int points, const std::vector<double>& q_multiples) {
  pair.validate();
  ScheduleRequest checked = request;
  checked.branch = ScheduleBranch::circular;  // the sweep sets mu_I and the branch itself
  checked.validate();
  detail::require_positive("d_min_m", d_min_m);
  detail::require_positive("d_max_m", d_max_m);
  if (d_min_m > d_max_m) detail::throw_invalid("d_min_m", d_min_m, "must be <= d_max_m");
  if (!(d_max_m < request.gamma * request.r_s_m))
    detail::throw_invalid("d_max_m", d_max_m,
                          "must be below gamma r_s = " + detail::format_value(request.gamma * request.r_s_m) +
                              " m (no collision to avoid beyond it)");
  if (points < 1) detail::throw_invalid("points", points, "must be >= 1");
  if (points > 1 && !(d_max_m > d_min_m))
    detail::throw_invalid("d_max_m", d_max_m, "must exceed d_min_m for more than one point");
  for (double k : q_multiples)
    if (!std::isfinite(k) || !(k >= 1.0)) detail::throw_invalid("Q_I multiple", k, "must be finite and >= 1");
}

}  // namespace

void sweep_impact_parameter(const TwoCraftState& base, const ChargedPair& pair, const ScheduleRequest& request,
                            double d_min_m, double d_max_m, int points, const std::vector<double>& q_multiples,
                            const std::function<void(const ImpactParameterPoint&)>& sink) {
  check_impact_sweep(pair, request, d_min_m, d_max_m, points, q_multiples);
  const KeplerState rel = base.relative();
  const Vector3d v_hat = rel.v_mps.normalized();
  const Vector3d along = rel.r_m.dot(v_hat) * v_hat;
  Vector3d normal = rel.r_m - along;
  if (normal.norm() == 0.0) normal = v_hat.unitOrthogonal();
  normal.normalize();
  for (int i = 0; i < points; ++i) {
    const double d = points == 1 ? d_min_m : d_min_m + (d_max_m - d_min_m) * i / (points - 1);
    if (i > 0 && !(d > d_min_m + (d_max_m - d_min_m) * (i - 1) / (points - 1)))
      detail::throw_invalid("d range", d_max_m - d_min_m,
                            "is too narrow for " + std::to_string(points) + " distinct points in double precision");
    TwoCraftState s = base;
    s.r2_m = base.r1_m + along + d * normal;
    const std::string where = "sweep point d = " + detail::format_value(d) + " m";
    ScheduleRequest circular = request;
    circular.branch = ScheduleBranch::circular;
    double q_c = 0.0;
    std::string circular_reason;
    try {
      const ChargeSchedule c = at_point(where, [&] { return plan_three_phase(s, pair, circular); });
      sink({d, true, c.Q_I_c2, c.Q_II_c2, SweepPointStatus::ok, "", 1.0});
      q_c = c.Q_I_c2;
    } catch (const no_solution& e) {
      circular_reason = e.what();
      sink({d, true, nan, nan, SweepPointStatus::no_solution, circular_reason, 1.0});
    }
    for (double k : q_multiples) {
      if (!circular_reason.empty()) {  // Q_I,c unknown: no periapsis rows either
        sink({d, false, nan, nan, SweepPointStatus::no_solution, "no circular transition: " + circular_reason, k});
        continue;
      }
      ScheduleRequest general = request;
      general.branch = ScheduleBranch::periapsis;
      general.mu_I_m3ps2 = pair.mu_from_charge_product(k * q_c);
      try {
        const ChargeSchedule g = at_point(where + ", Q_I = " + detail::format_value(k) + " Q_I,c",
                                          [&] { return plan_three_phase(s, pair, general); });
        sink({d, false, g.Q_I_c2, g.Q_II_c2, SweepPointStatus::ok, "", k});
      } catch (const no_solution& e) {
        sink({d, false, k * q_c, nan, SweepPointStatus::no_solution, e.what(), k});
      }
    }
  }
}

std::vector<ImpactParameterPoint> sweep_impact_parameter(const TwoCraftState& base, const ChargedPair& pair,
                                                         const ScheduleRequest& request, double d_min_m, double d_max_m,
                                                         int points, const std::vector<double>& q_multiples,
                                                         bool feasible_only) {
  std::vector<ImpactParameterPoint> out;
  sweep_impact_parameter(base, pair, request, d_min_m, d_max_m, points, q_multiples,
                         [&](const ImpactParameterPoint& p) {
                           if (!feasible_only || p.status == SweepPointStatus::ok) out.push_back(p);
                         });
  return out;
}

void sweep_mu_I(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request,
                double mu_min_abs, double mu_max_abs, int points, const std::function<void(const MuIPoint&)>& sink) {
  if (points < 2) detail::throw_invalid("points", points, "must be >= 2");
  pair.validate();
  request.validate();
  if (std::isnan(mu_min_abs))
    detail::throw_invalid("mu_min_abs", mu_min_abs, "must be a number (<= 0 for the default)");
  if (std::isnan(mu_max_abs))
    detail::throw_invalid("mu_max_abs", mu_max_abs, "must be a number (<= 0 for the default)");
  const TriggerPoint trigger = find_trigger_point(initial.relative(), request.r_o_m);
  const double mu_c = std::abs(circular_mu_I(trigger.at_A, request.gamma * request.r_s_m));
  // The range must lie where schedules can exist: |mu_I| >= |mu_I,c| (Eq. 24), known
  // before the sweep, so a range below it is a mistake in the request, not a sweep result.
  if (mu_min_abs > 0.0 && !(mu_min_abs >= mu_c))
    detail::throw_invalid("mu_min_abs", mu_min_abs,
                          "must not be below the minimum |mu_I,c| = " + detail::format_value(mu_c) +
                              " m^3/s^2 for this geometry (Eq. 24): no schedule exists below it");
  // The default lower end: |mu_I,c| itself, where the periapsis schedule is the circular
  // transition (plan_three_phase's limit), so the first point always has a schedule.
  const double lo = mu_min_abs > 0.0 ? mu_min_abs : mu_c;
  const double hi = mu_max_abs > 0.0 ? mu_max_abs : 20.0 * mu_c;
  if (!(hi <= max_mu_I_over_mu_I_c * mu_c))
    detail::throw_invalid("mu_max_abs", hi,
                          "must be at most " + detail::format_value(max_mu_I_over_mu_I_c) +
                              " |mu_I,c| = " + detail::format_value(max_mu_I_over_mu_I_c * mu_c) +
                              " m^3/s^2, the planner's range (charge_schedule.hpp)");
  if (!(hi > lo)) detail::throw_invalid("mu_max_abs", hi, "must exceed the lower end " + detail::format_value(lo));
  const double ratio = hi / lo;
  if (!std::isfinite(ratio) || !std::isfinite(std::log(ratio)))
    detail::throw_invalid("mu_max_abs / mu_min_abs", ratio, "must be a finite ratio");
  ScheduleRequest r = request;
  double previous = 0.0;
  for (int i = 0; i < points; ++i) {
    const double mu = i == points - 1 ? hi : lo * std::pow(ratio, static_cast<double>(i) / (points - 1));
    if (i > 0 && !(mu > previous))
      detail::throw_invalid("|mu_I| range", hi - lo,
                            "is too narrow for " + std::to_string(points) + " distinct points in double precision");
    previous = mu;
    r.mu_I_m3ps2 = -mu;
    try {
      sink({mu,
            at_point("sweep point |mu_I| = " + detail::format_value(mu) + " m^3/s^2",
                     [&] { return plan_three_phase(initial, pair, r); }),
            SweepPointStatus::ok, ""});
    } catch (const no_solution& e) {
      sink({mu, ChargeSchedule{}, SweepPointStatus::no_solution, e.what()});
    }
  }
}

std::vector<MuIPoint> sweep_mu_I(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request,
                                 double mu_min_abs, double mu_max_abs, int points, bool feasible_only) {
  std::vector<MuIPoint> out;
  sweep_mu_I(initial, pair, request, mu_min_abs, mu_max_abs, points, [&](const MuIPoint& p) {
    if (!feasible_only || p.status == SweepPointStatus::ok) out.push_back(p);
  });
  return out;
}

}  // namespace cavoid
