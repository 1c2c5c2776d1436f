#include "cavoid/electrostatic/charge_sweeps.hpp"

#include <cmath>

namespace cavoid {

std::vector<ImpactParameterPoint> sweep_impact_parameter(const TwoCraftState& base, const ChargedPair& pair,
                                                         const ScheduleRequest& request, double d_min_m, double d_max_m,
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
  const KeplerState rel = base.relative();
  const Vector3d v_hat = rel.v_mps.normalized();
  const Vector3d along = rel.r_m.dot(v_hat) * v_hat;
  Vector3d normal = rel.r_m - along;
  if (normal.norm() == 0.0) normal = v_hat.unitOrthogonal();
  normal.normalize();
  std::vector<ImpactParameterPoint> out;
  for (int i = 0; i < points; ++i) {
    const double d = points == 1 ? d_min_m : d_min_m + (d_max_m - d_min_m) * i / (points - 1);
    TwoCraftState s = base;
    s.r2_m = base.r1_m + along + d * normal;
    ScheduleRequest circular = request;
    circular.branch = ScheduleBranch::circular;
    double q_c = 0.0;
    try {
      const ChargeSchedule c = plan_three_phase(s, pair, circular);
      out.push_back({d, true, c.Q_I_c2, c.Q_II_c2});
      q_c = c.Q_I_c2;
    } catch (const no_solution&) {
      continue;
    }
    for (double k : q_multiples) {
      ScheduleRequest general = request;
      general.branch = ScheduleBranch::periapsis;
      general.mu_I_m3ps2 = pair.mu_from_charge_product(k * q_c);
      try {
        const ChargeSchedule g = plan_three_phase(s, pair, general);
        out.push_back({d, false, g.Q_I_c2, g.Q_II_c2});
      } catch (const no_solution&) {
      }
    }
  }
  return out;
}

std::vector<MuIPoint> sweep_mu_I(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request,
                                 double mu_min_abs, double mu_max_abs, int points) {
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
                          "is below the minimum |mu_I,c| = " + detail::format_value(mu_c) +
                              " m^3/s^2 for this geometry (Eq. 24): no schedule exists there");
  const double lo = mu_min_abs > 0.0 ? mu_min_abs : mu_c * (1.0 + 1e-9);
  const double hi = mu_max_abs > 0.0 ? mu_max_abs : 20.0 * mu_c;
  if (!(hi > lo)) detail::throw_invalid("mu_max_abs", hi, "must exceed the lower end " + detail::format_value(lo));
  std::vector<MuIPoint> out;
  out.reserve(static_cast<std::size_t>(points));
  ScheduleRequest r = request;
  for (int i = 0; i < points; ++i) {
    const double mu = lo * std::pow(hi / lo, static_cast<double>(i) / (points - 1));
    r.mu_I_m3ps2 = -mu;
    try {
      out.push_back({mu, plan_three_phase(initial, pair, r)});
    } catch (const no_solution&) {
    }
  }
  return out;
}

}  // namespace cavoid
