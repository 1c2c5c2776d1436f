// The whole encounter: drift, charged flight, coast; see encounter_flight.hpp.
#include "cavoid/electrostatic/encounter_flight.hpp"

#include <cmath>

namespace cavoid {

std::pair<Vector3d, Vector3d> Barycentre::positions_m(double t_s, const Vector3d& relative_r_m) const {
  const double m = m1_kg + m2_kg;
  const Vector3d cm = r0_m + v_mps * t_s;
  return {cm - (m2_kg / m) * relative_r_m, cm + (m1_kg / m) * relative_r_m};
}

Barycentre barycentre_of(const TwoCraftState& s, const ChargedPair& pair) {
  pair.validate();
  const double m1 = pair.m1_kg, m2 = pair.m2_kg, m = m1 + m2;
  return {(m1 * s.r1_m + m2 * s.r2_m) / m, (m1 * s.v1_mps + m2 * s.v2_mps) / m, m1, m2};
}

KeplerState drift(const KeplerState& relative, double dt_s) {
  return {relative.r_m + dt_s * relative.v_mps, relative.v_mps};
}

double encounter_sample_count(const ChargeSchedule& s, double dt) {
  detail::require_positive("sample interval [s]", dt);
  const double drift_samples = std::ceil(s.t_A_s / dt), coast_samples = std::floor(s.t_A_s / dt);
  double charged = 0.0;
  for (double duration : {s.t_B_s, s.t_II_s, s.t_III_s}) charged += std::ceil(duration / dt) + 3.0;
  return drift_samples + charged + coast_samples;
}

SimulationResult fly_encounter(const TwoCraftState& initial, const ChargedPair& pair, const ChargeSchedule& schedule,
                               double debye_length_m, double dt,
                               const std::function<void(const EncounterSample&)>& sink, SimulationOptions options,
                               FlightIntegrator integrator) {
  detail::require_positive("sample interval [s]", dt);
  const Barycentre cm = barycentre_of(initial, pair);
  auto emit = [&](double t, int phase, const KeplerState& relative) {
    const auto [r1, r2] = cm.positions_m(t, relative.r_m);
    sink({t, phase, relative, r1, r2});
  };
  const KeplerState start = initial.relative();
  for (double k = 0.0; k * dt < schedule.t_A_s; k += 1.0) emit(k * dt, 0, drift(start, k * dt));
  options.sample_interval_s = dt;
  options.on_sample = [&](const TrajectorySample& sample) {
    emit(schedule.t_A_s + sample.t_from_A_s, sample.phase, sample.relative);
  };
  const SimulationResult result = integrator == FlightIntegrator::cvode
                                      ? simulate_schedule(schedule, debye_length_m, options)
                                      : sample_schedule_shielded(schedule, debye_length_m, dt, options.on_sample);
  const double t_E = schedule.t_A_s + schedule.t_B_s + schedule.t_II_s + schedule.t_III_s;
  for (double k = 1.0; k * dt <= schedule.t_A_s; k += 1.0) emit(t_E + k * dt, 4, drift(result.at_E, k * dt));
  return result;
}

}  // namespace cavoid
