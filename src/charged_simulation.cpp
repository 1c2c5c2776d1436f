#include "cavoid/charged_simulation.hpp"

#include <cmath>

namespace cavoid {

void charged_relative_derivative(double mu, double debye, const Eigen::Ref<const Eigen::VectorXd>& y,
                                 Eigen::Ref<Eigen::VectorXd> ydot) {
  const Vector3d r = y.head<3>();
  ydot.head<3>() = y.tail<3>();
  ydot.tail<3>() = charged_relative_acceleration<double>(r, mu, debye);
}

SimulationResult simulate_schedule(const ChargeSchedule& schedule, double debye_length_m, const SimulationOptions& options) {
  if (std::isnan(debye_length_m) || !(debye_length_m > 0.0))
    detail::throw_invalid("debye_length_m", debye_length_m, "must be > 0 (inf for no shielding)");
  const struct {
    double mu, duration;
  } phases[3] = {{schedule.mu_I_m3ps2, schedule.t_B_s},
                 {schedule.mu_II_m3ps2, schedule.t_II_s},
                 {schedule.mu_III_m3ps2, schedule.t_III_s}};

  double mu = phases[0].mu;
  Eigen::VectorXd y(6);
  y << schedule.at_A.r_m, schedule.at_A.v_mps;
  CvodeIntegrator integrator(
      [&mu, debye_length_m](double, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> d) {
        charged_relative_derivative(mu, debye_length_m, s, d);
      },
      y, 0.0, options.cvode);
  integrator.set_root_functions(1, [](double, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = s.head<3>().dot(s.tail<3>());  // r . v = 0 at closest (and farthest) approach
  });

  SimulationResult result{};
  result.r_min_m = schedule.at_A.r_m.norm();
  auto note = [&](int phase) {
    const auto state = integrator.state();
    const double r = state.head<3>().norm();
    if (r < result.r_min_m) result.r_min_m = r, result.t_r_min_from_A_s = integrator.time();
    if (options.sample_interval_s > 0.0)
      result.samples.push_back({integrator.time(), phase, {state.head<3>(), state.tail<3>()}});
  };
  double t = 0.0;
  long steps = 0;
  for (int k = 0; k < 3; ++k) {
    mu = phases[k].mu;
    if (k > 0) integrator.reinitialise(t, Eigen::VectorXd(integrator.state()));  // the force switches here
    note(k + 1);
    const double t_end = t + phases[k].duration;
    double next_sample = options.sample_interval_s > 0.0 ? t + options.sample_interval_s : t_end;
    while (integrator.time() < t_end) {
      const double target = std::min(next_sample, t_end);
      const bool at_root = integrator.advance_to_root_or(target);
      note(k + 1);
      if (!at_root && target == next_sample) next_sample += options.sample_interval_s;
    }
    steps += integrator.steps();
    t = t_end;
  }
  const auto end = integrator.state();
  result.at_E = {end.head<3>(), end.tail<3>()};
  const Vector3d v0 = schedule.at_A.v_mps, v1 = result.at_E.v_mps;
  result.exit_angle_deg = std::atan2(v1.cross(v0).norm(), v1.dot(v0)) * 180.0 / constants::pi;
  result.exit_speed_change_mps = v1.norm() - v0.norm();
  result.steps = steps;
  return result;
}

}  // namespace cavoid
