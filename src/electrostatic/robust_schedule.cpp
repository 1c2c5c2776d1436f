#include "cavoid/electrostatic/robust_schedule.hpp"

#include <cmath>
#include <string>

#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

namespace {
/// For to = inf the finite part of the search ends at this multiple of from_m: there
/// r / lambda ~ 1e-6 and the shielding changes r_min by ~1e-13 relative.
constexpr double unbounded_search_span = 1e6;
/// r_min may fall short of gamma r_s by this fraction: the compensation's own tolerance
/// (CompensationOptions::tolerance, scaled residuals 1e-9).
constexpr double feasibility_rel = 1e-9;
}  // namespace

void RobustDebyeRequest::validate() const {
  detail::require_positive("robust Debye range start [m]", from_m);
  if (std::isnan(to_m) || !(to_m >= from_m))
    throw invalid_argument("robust Debye range [" + detail::format_value(from_m) + ", " + detail::format_value(to_m) +
                           "] m is invalid: the end must be >= the start (inf allowed)");
  if (grid_points < 3 || grid_points > 10000)
    detail::throw_invalid("robust search grid_points", grid_points, "must be in [3, 10000]");
  if (!(max_design_ratio >= 1.0) || !std::isfinite(max_design_ratio))
    detail::throw_invalid("max_design_ratio", max_design_ratio, "must be finite and >= 1");
}

WorstDebye worst_debye_length(const ChargeSchedule& schedule, const RobustDebyeRequest& request) {
  request.validate();
  WorstDebye worst{request.from_m, constants::no_shielding, 0};
  auto r_min = [&](double debye) {
    ++worst.flights;
    const double r = fly_schedule(schedule, debye, request.integrator).r_min_m;
    if (r < worst.r_min_m) worst.r_min_m = r, worst.debye_m = debye;
    return r;
  };
  const bool unbounded = std::isinf(request.to_m);
  const double z0 = std::log(request.from_m);
  const double z1 = unbounded ? std::log(request.from_m * unbounded_search_span) : std::log(request.to_m);
  if (z1 == z0) {
    r_min(request.from_m);
    return worst;
  }
  const int n = request.grid_points;
  int best = 0;
  double best_r = constants::no_shielding;
  const double end = unbounded ? request.from_m * unbounded_search_span : request.to_m;
  for (int k = 0; k < n; ++k) {
    const double r = r_min(k == 0 ? request.from_m : k == n - 1 ? end : std::exp(z0 + (z1 - z0) * k / (n - 1)));
    if (r < best_r) best_r = r, best = k;
  }
  if (unbounded) r_min(constants::no_shielding);
  // Golden section on log lambda between the neighbours of the smallest grid value (its
  // ends are grid points, already compared).
  const double lo = z0 + (z1 - z0) * std::max(best - 1, 0) / (n - 1);
  const double hi = z0 + (z1 - z0) * std::min(best + 1, n - 1) / (n - 1);
  MinimiseTolerance tol;
  tol.absolute_x = 1e-9;  // in log lambda: relative 1e-9 in lambda
  golden_section_minimise([&](double z) { return r_min(std::exp(z)); }, lo, hi, tol);
  return worst;
}

RobustSchedule plan_debye_robust(const ChargeSchedule& ideal, const ChargedPair& pair, double r_o_m, double rho_m,
                                 const RobustDebyeRequest& request) {
  request.validate();
  pair.validate();
  detail::require_positive("r_o_m", r_o_m);
  detail::require_positive("gamma r_s [m]", rho_m);
  CompensationOptions compensation;
  compensation.integrator = request.integrator;
  struct Candidate {
    CompensatedSchedule compensated;
    WorstDebye worst;
  };
  auto candidate = [&](double design) {
    Candidate c{compensate_debye(ideal, pair, r_o_m, rho_m, design, compensation), {}};
    if (!c.compensated.converged)
      throw no_solution("no robust schedule: the compensation at lambda_d = " + detail::format_value(design) +
                        " m fails (" + c.compensated.message + ")");
    c.worst = worst_debye_length(c.compensated.schedule, request);
    return c;
  };
  const double floor = rho_m * (1.0 - feasibility_rel);
  auto finish = [&](const Candidate& c, double design) {
    RobustSchedule out;
    out.schedule = c.compensated.schedule;
    out.design_debye_m = design;
    out.worst = c.worst;
    out.check_at_worst = fly_schedule(out.schedule, c.worst.debye_m, request.integrator);
    out.extra_J1_c2 = out.schedule.J1_c2() - ideal.J1_c2();
    out.extra_J2_c2 = out.schedule.J2_c2() - ideal.J2_c2();
    return out;
  };
  Candidate at_start = candidate(request.from_m);
  if (at_start.worst.r_min_m >= floor) return finish(at_start, request.from_m);
  // S(L0) dips below gamma r_s somewhere in the range: design for a shorter lambda_c.
  const double lowest = request.from_m / request.max_design_ratio;
  Candidate at_lowest = candidate(lowest);
  if (at_lowest.worst.r_min_m < floor)
    throw no_solution("no robust schedule: even compensated at lambda_d = " + detail::format_value(lowest) +
                      " m the closest approach falls to " + detail::format_value(at_lowest.worst.r_min_m) +
                      " m < gamma r_s = " + detail::format_value(rho_m) +
                      " m at lambda_d = " + detail::format_value(at_lowest.worst.debye_m) + " m");
  Candidate last = at_lowest;
  double last_design = lowest;
  auto g = [&](double z) {
    const double design = std::exp(z);
    const Candidate c = candidate(design);
    if (c.worst.r_min_m >= floor) last = c, last_design = design;
    return c.worst.r_min_m - floor;
  };
  RootTolerance tol;
  tol.absolute_x = 1e-6;  // in log lambda_c
  illinois(g, std::log(lowest), at_lowest.worst.r_min_m - floor, std::log(request.from_m),
           at_start.worst.r_min_m - floor, tol);
  return finish(last, last_design);  // the feasible candidate nearest L0 (least J2) seen
}

}  // namespace cavoid
