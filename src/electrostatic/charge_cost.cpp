#include "cavoid/electrostatic/charge_cost.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace cavoid {

MuIOptimum optimize_mu_I(const TwoCraftState& initial, const ChargedPair& pair, ScheduleRequest request,
                         ChargeCost cost, double mu_I_max_abs) {
  if (request.branch == ScheduleBranch::circular)
    throw invalid_argument("optimize_mu_I: the circular branch has no free parameter (mu_I = mu_I,c)");
  pair.validate();
  request.validate();
  if (std::isnan(mu_I_max_abs))
    detail::throw_invalid("mu_I_max_abs", mu_I_max_abs, "must be a number (<= 0 for the default)");
  const TriggerPoint trigger = find_trigger_point(initial.relative(), request.r_o_m);
  const double mu_c_abs = std::abs(circular_mu_I(trigger.at_A, request.gamma * request.r_s_m));
  const double hi = mu_I_max_abs > 0.0 ? mu_I_max_abs : 100.0 * mu_c_abs;
  const double lo = mu_c_abs * (1.0 + 1e-9);
  if (!(hi > lo))
    detail::throw_invalid("mu_I_max_abs", mu_I_max_abs, "must exceed |mu_I,c| = " + detail::format_value(mu_c_abs));

  int evaluations = 0;
  auto evaluate = [&](double log_mu) -> std::optional<std::pair<double, ChargeSchedule>> {
    ++evaluations;
    request.mu_I_m3ps2 = -std::exp(log_mu);
    try {
      ChargeSchedule s = plan_three_phase(initial, pair, request);
      return std::make_pair(cost == ChargeCost::j1 ? s.J1_c2() : s.J2_c2(), s);
    } catch (const no_solution&) {
      return std::nullopt;  // no schedule of this branch for this mu_I
    }
  };

  const int scan = 48;
  std::vector<double> xs(scan + 1), fs(scan + 1, std::numeric_limits<double>::infinity());
  std::optional<std::pair<double, ChargeSchedule>> best;
  int best_k = -1;
  for (int k = 0; k <= scan; ++k) {
    xs[k] = std::log(lo) + (std::log(hi) - std::log(lo)) * k / scan;
    if (auto v = evaluate(xs[k])) {
      fs[k] = v->first;
      if (!best || v->first < best->first) best = v, best_k = k;
    }
  }
  if (!best)
    throw invalid_argument(std::string("no ") + branch_name(request.branch) + "-branch schedule for any |mu_I| in [" +
                           detail::format_value(lo) + ", " + detail::format_value(hi) + "] m^3/s^2");
  // Golden section on the scan cell(s) around the best point.
  double a = xs[std::max(best_k - 1, 0)], b = xs[std::min(best_k + 1, scan)];
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - phi * (b - a), d = a + phi * (b - a);
  auto fc = evaluate(c), fd = evaluate(d);
  auto value = [](const auto& v) { return v ? v->first : std::numeric_limits<double>::infinity(); };
  while (std::abs(b - a) > 1e-10 * std::max(1.0, std::abs(a))) {
    if (value(fc) < value(fd)) {
      b = d, d = c, fd = fc, c = b - phi * (b - a), fc = evaluate(c);
    } else {
      a = c, c = d, fc = fd, d = a + phi * (b - a), fd = evaluate(d);
    }
  }
  for (const auto& v : {fc, fd})
    if (v && v->first < best->first) best = v;
  MuIOptimum result{best->second, best->first, false, false, evaluations};
  const double found = std::log(std::abs(result.schedule.mu_I_m3ps2));
  const double cell = (std::log(hi) - std::log(lo)) / scan;
  // Edge: the first/last feasible scan point is the best one and the refinement did not move inside.
  int first_feasible = 0, last_feasible = scan;
  while (first_feasible < scan && !std::isfinite(fs[first_feasible])) ++first_feasible;
  while (last_feasible > 0 && !std::isfinite(fs[last_feasible])) --last_feasible;
  result.on_lower_edge = best_k == first_feasible && found - xs[first_feasible] < 1e-6 * cell;
  result.on_upper_edge = best_k == last_feasible && xs[last_feasible] - found < 1e-6 * cell;
  return result;
}

}  // namespace cavoid
