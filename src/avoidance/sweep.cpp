#include "cavoid/avoidance/sweep.hpp"

#include <cmath>
#include <limits>

#include "cavoid/avoidance/box_exit_criterion.hpp"
#include "cavoid/avoidance/nlopt_cross_check.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

void SweepCase::validate() const {
  orbit.validate();
  box.validate();
  detail::check_box_within_orbit(orbit, box);
}

void SweepSettings::validate() const {
  window.validate("sweep window");
  detail::require_positive("step_s", step_s);
  detail::require_positive("dv_max_mps", dv_max_mps);
  detail::require_positive("mass_kg", mass_kg);
  if (restitution) {
    restitution->validate("return window");
    restitution_options.validate();
  }
  if (optimise_total && !restitution)
    throw invalid_argument("optimise_total needs a return window (restitution): the total is avoidance + return");
  (void)grid();
}

BurnTimeGrid SweepSettings::grid() const { return BurnTimeGrid(window, step_s); }

std::size_t SweepSettings::point_count() const {
  validate();
  return grid().size();
}

std::vector<double> sweep_burn_times_s(const SweepSettings& settings) {
  const std::size_t count = settings.point_count();
  std::vector<double> times;
  times.reserve(count);
  const BurnTimeGrid grid = settings.grid();
  for (std::size_t k = 0; k < count; ++k) times.push_back(grid.time_s(k));
  return times;
}

namespace {

/// The closed form's box exit as a planner burn (burn.hpp), for the NLopt cross-check.
Burn closed_form_burn(const SweepRow& row) {
  Burn burn;
  burn.status = PlanStatus::ok;
  burn.t_before_tca_s = row.t_before_tca_s;
  burn.dv_rtn_mps = row.exact.dv_mps;
  burn.dv_norm_mps = row.exact.dv_norm_mps;
  return burn;
}

SweepRow compute_row(const SweepCase& c, const SweepSettings& settings, const LinearTransitionModel& model,
                     const TcaCriterion& criterion, double t) {
  SweepRow row{c.regime,
               t,
               box_exit_min_dv(c.orbit, t, c.box),
               intrack_theory_dv_mps(c.orbit.mean_motion_radps(), t, c.box.half_size(Axis::intrack)),
               std::nullopt,
               std::nullopt,
               std::nullopt,
               std::nullopt};
  if (settings.uses_nlopt()) {
    // Checked against the minimum-delta-v exit (also with optimise_total: sweep.hpp).
    NloptCrossCheck check =
        nlopt_cross_check(closed_form_burn(row), model, criterion, settings.dv_max_mps, settings.nlopt);
    row.nlopt = std::move(check.nlopt);
    row.nlopt_rel_gap = check.rel_gap;
  }
  if (settings.restitution) {
    row.restitution =
        settings.optimise_total
            ? plan_minimum_total(c.orbit, c.box, t, *settings.restitution, settings.restitution_options)
            : plan_avoidance_then_return(c.orbit, c.box, t, *settings.restitution, settings.restitution_options);
    if (row.restitution->status == SolveStatus::failed)
      throw no_solution("no return to the reference in the window: " + row.restitution->message);
    // Results are checked as the avoidance is: a return window so short that the return
    // needs an impulse at or above the speed of light is not a physical request.
    if (!(row.restitution->dv_total_mps < speed_of_light_mps))
      throw invalid_argument("the return window (restitution) is too short: at " + detail::format_value(t) +
                             " s before TCA the return needs a total of " +
                             detail::format_value(row.restitution->dv_total_mps) +
                             " m/s, at or above the speed of light");
  }
  if (settings.thruster) {  // finite: m0 (1 - exp(-dv / v_e)) with m0 finite and dv >= 0
    const double v_e = settings.thruster->exhaust_velocity_max_mps();
    row.propellant_kg = propellant_from_initial_mass_kg(row.avoidance_dv_norm_mps(), v_e, settings.mass_kg);
    // One exhaust velocity for all three burns: the rocket equation composes, so the total
    // delta-v gives the total propellant.
    if (row.restitution)
      row.propellant_total_kg = propellant_from_initial_mass_kg(row.restitution->dv_total_mps, v_e, settings.mass_kg);
  }
  return row;
}

}  // namespace

std::size_t run_sweep(const SweepCase& sweep_case, const SweepSettings& settings, const SweepRowSink& sink,
                      const SweepProgress& progress) {
  sweep_case.validate();
  const std::size_t count = settings.point_count();
  const BurnTimeGrid grid = settings.grid();
  const auto where = [&sweep_case](double t) {
    return "sweep " + sweep_case.regime + ", burn " + format_shortest(t) + " s before TCA: ";
  };
  // Up front, before any row: the earliest burn's phase and the latest burn's impulse
  // (for t << 1/n, dv ~ p / t is largest at the latest burn).
  for (double t : {settings.window.t_max_before_tca_s, settings.window.t_min_before_tca_s}) {
    try {
      box_exit_min_dv(sweep_case.orbit, t, sweep_case.box);
    } catch (const invalid_argument& e) {
      throw invalid_argument(where(t) + e.what());
    }
  }
  if (settings.restitution) {  // a return window too long for the search's grid, up front
    try {
      return_grid_intervals(sweep_case.orbit, *settings.restitution, settings.restitution_options.return_search);
    } catch (const invalid_argument& e) {
      throw invalid_argument("sweep " + sweep_case.regime + ": " + e.what());
    }
  }
  const BoxExitCriterion criterion(sweep_case.box);
  const CwTransitionModel model(sweep_case.orbit);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = grid.time_s(k);
    SweepRow row;
    try {
      row = compute_row(sweep_case, settings, model, criterion, t);
    } catch (const invalid_argument& e) {
      throw invalid_argument(where(t) + e.what());
    } catch (const no_solution& e) {
      throw no_solution(where(t) + e.what());
    }
    sink(row);
    if (progress) progress(k + 1, count);
  }
  return count;
}

}  // namespace cavoid
