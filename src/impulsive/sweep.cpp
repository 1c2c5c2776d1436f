#include "cavoid/impulsive/sweep.hpp"

#include <cmath>

#include "cavoid/conjunction/box_exit_criterion.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

void SweepSettings::validate() const {
  window.validate("sweep window");
  detail::require_positive("step_s", step_s);
  detail::require_positive("dv_max_mps", dv_max_mps);
  detail::require_positive("mass_kg", mass_kg);
  if (window.length_s() / step_s > 1e8) detail::throw_invalid("step_s", step_s, "gives more than 1e8 sweep points");
}

std::vector<double> sweep_burn_times_s(const SweepSettings& settings) {
  settings.validate();
  std::vector<double> times;
  const double span = settings.window.length_s();
  // Tolerate round-off so that a step dividing the span exactly reaches t_min_before_tca_s.
  const auto steps = static_cast<long long>(std::floor(span / settings.step_s * (1.0 + 1e-12)));
  times.reserve(static_cast<std::size_t>(steps + 1));
  for (long long k = 0; k <= steps; ++k)
    times.push_back(settings.window.t_max_before_tca_s - static_cast<double>(k) * settings.step_s);
  return times;
}

std::vector<SweepRow> run_sweep(const SweepCase& sweep_case, const SweepSettings& settings,
                                const SweepProgress& progress) {
  sweep_case.orbit.validate();
  sweep_case.box.validate();
  const std::vector<double> times = sweep_burn_times_s(settings);
  const double n = sweep_case.orbit.mean_motion_radps();
  const BoxExitCriterion criterion(sweep_case.box);
  const CwTransitionModel model(sweep_case.orbit);
  std::vector<SweepRow> rows;
  rows.reserve(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    SweepRow row{sweep_case.regime,
                 t,
                 box_exit_min_dv_unchecked(n, t, sweep_case.box),
                 intrack_theory_dv_mps(n, t, sweep_case.box.half_size(Axis::intrack)),
                 std::nullopt,
                 std::nullopt};
    if (settings.uses_nlopt()) {
      const ImpulsiveProblem problem{BurnWindow::at(t), settings.dv_max_mps};
      row.nlopt = solve_nlopt(model, criterion, problem, settings.nlopt);
    }
    if (settings.thruster)
      row.propellant_kg = propellant_from_initial_mass_kg(
          row.exact.dv_norm_mps, settings.thruster->exhaust_velocity_max_mps(), settings.mass_kg);
    rows.push_back(std::move(row));
    if (progress) progress(i + 1, times.size());
  }
  return rows;
}

}  // namespace cavoid
