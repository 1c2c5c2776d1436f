#include "cavoid/electrostatic/charge_cost.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cavoid/numerics/minimise_1d.hpp"

namespace cavoid {

namespace {
/// Log-spaced scan cells over (|mu_I,c|, mu_I_max_abs] that bracket the minimum.
constexpr int mu_I_scan_cells = 48;
/// Width [in log|mu_I|] at which the golden section stops: a relative 1e-10 in |mu_I|.
constexpr double mu_I_log_tolerance = 1e-10;
/// The cost of an infeasible mu_I (finite, so that golden section keeps going).
constexpr double infeasible_cost = std::numeric_limits<double>::max();
/// The lower end of the range sits this relative amount above |mu_I,c|: at |mu_I,c| itself
/// the periapsis branch degenerates into the circular transition.
constexpr double mu_I_lower_offset = 1e-9;
/// An optimum within this fraction of a scan cell of the first/last feasible point is "on the edge".
constexpr double edge_fraction_of_cell = 1e-6;
}  // namespace

MuIOptimum optimise_mu_I(const TwoCraftState& initial, const ChargedPair& pair, ScheduleRequest request,
                         ChargeCost cost, double mu_I_max_abs) {
  if (request.branch == ScheduleBranch::circular)
    throw invalid_argument("optimise_mu_I: the circular branch has no free parameter (mu_I = mu_I,c)");
  pair.validate();
  request.validate();
  if (std::isnan(mu_I_max_abs))
    detail::throw_invalid("mu_I_max_abs", mu_I_max_abs, "must be a number (<= 0 for the default)");
  const TriggerPoint trigger = find_trigger_point(initial.relative(), request.r_o_m);
  const double mu_c_abs = std::abs(circular_mu_I(trigger.at_A, request.gamma * request.r_s_m));
  const double hi = mu_I_max_abs > 0.0 ? mu_I_max_abs : 100.0 * mu_c_abs;
  const double lo = mu_c_abs * (1.0 + mu_I_lower_offset);
  if (!(hi > lo))
    detail::throw_invalid("mu_I_max_abs", mu_I_max_abs, "must exceed |mu_I,c| = " + detail::format_value(mu_c_abs));

  int evaluations = 0;
  std::optional<std::pair<double, ChargeSchedule>> best;  // the best schedule evaluated anywhere
  // The cost at log|mu_I|; infeasible values (no schedule of this branch) cost the largest
  // double, so that the golden section (which stops on non-finite values) steps away from them.
  auto cost_at = [&](double log_mu) {
    ++evaluations;
    request.mu_I_m3ps2 = -std::exp(log_mu);
    try {
      ChargeSchedule s = plan_three_phase(initial, pair, request);
      const double j = cost == ChargeCost::j1 ? s.J1_c2() : s.J2_c2();
      if (!best || j < best->first) best.emplace(j, std::move(s));
      return j;
    } catch (const no_solution&) {
      return infeasible_cost;
    }
  };

  std::vector<double> xs(mu_I_scan_cells + 1), fs(mu_I_scan_cells + 1, infeasible_cost);
  int best_k = -1;
  for (int k = 0; k <= mu_I_scan_cells; ++k) {
    xs[k] = std::log(lo) + (std::log(hi) - std::log(lo)) * k / mu_I_scan_cells;
    fs[k] = cost_at(xs[k]);
    if (fs[k] < infeasible_cost && (best_k < 0 || fs[k] < fs[best_k])) best_k = k;
  }
  if (best_k < 0)
    throw no_solution(std::string("no ") + branch_name(request.branch) + "-branch schedule for any |mu_I| in [" +
                      detail::format_value(lo) + ", " + detail::format_value(hi) + "] m^3/s^2");
  // Golden section on the scan cell(s) around the best point (numerics/minimise_1d.hpp).
  MinimiseTolerance tol;
  tol.relative_x = mu_I_log_tolerance;
  tol.absolute_x = mu_I_log_tolerance;
  golden_section_minimise(cost_at, xs[std::max(best_k - 1, 0)], xs[std::min(best_k + 1, mu_I_scan_cells)], tol);
  MuIOptimum result{best->second, best->first, false, false, evaluations};
  const double found = std::log(std::abs(result.schedule.mu_I_m3ps2));
  const double cell = (std::log(hi) - std::log(lo)) / mu_I_scan_cells;
  // Edge: the first/last feasible scan point is the best one and the refinement did not move inside.
  int first_feasible = 0, last_feasible = mu_I_scan_cells;
  while (first_feasible < mu_I_scan_cells && !(fs[first_feasible] < infeasible_cost)) ++first_feasible;
  while (last_feasible > 0 && !(fs[last_feasible] < infeasible_cost)) --last_feasible;
  result.on_lower_edge = best_k == first_feasible && found - xs[first_feasible] < edge_fraction_of_cell * cell;
  result.on_upper_edge = best_k == last_feasible && xs[last_feasible] - found < edge_fraction_of_cell * cell;
  return result;
}

}  // namespace cavoid
