#include "cavoid/electrostatic/debye_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace cavoid {

void DebyeSweepGrid::validate() const {
  detail::require_positive("Debye sweep start [m]", from_m);
  detail::require_positive("Debye sweep end [m]", to_m);
  if (!(from_m <= to_m))
    throw invalid_argument("Debye sweep start " + detail::format_value(from_m) + " m is above its end " +
                           detail::format_value(to_m) + " m");
  if (points < 1 || points > max_debye_sweep_points)
    detail::throw_invalid("points", points, "must be in [1, " + std::to_string(max_debye_sweep_points) + "]");
}

double DebyeSweepGrid::at(int k) const {
  if (points == 1 || k == 0) return from_m;
  if (k == points - 1) return to_m;
  const double f = static_cast<double>(k) / (points - 1);
  // Log spacing in logarithms: to_m / from_m overflows for a range such as 1e-30 .. 1.7e308
  // (which wrote debye_m = inf); the result stays within [from_m, to_m].
  if (log_spacing) {
    const double v = std::exp(std::log(from_m) + f * (std::log(to_m) - std::log(from_m)));
    return std::min(std::max(v, from_m), to_m);
  }
  return from_m + (to_m - from_m) * f;
}

void sweep_debye_length(const ChargeSchedule& schedule, const ChargedPair& pair, double r_o_m, double rho_m,
                        const DebyeSweepGrid& grid, const DebyeSweepOptions& options,
                        const std::function<void(const DebyeSweepPoint&)>& sink) {
  grid.validate();
  pair.validate();
  CompensationOptions compensation;
  compensation.integrator = options.integrator;
  for (int k = 0; k < grid.points; ++k) {
    DebyeSweepPoint p;
    p.debye_m = grid.at(k);
    p.flight = fly_schedule(schedule, p.debye_m, options.integrator);
    if (options.compensate) p.compensated = compensate_debye(schedule, pair, r_o_m, rho_m, p.debye_m, compensation);
    sink(p);
  }
}

}  // namespace cavoid
