#pragma once
/// @file encounter_flight.hpp
/// The whole encounter of two charged craft, from the given inertial state to well after
/// the charges switch off: the free drift to the trigger point A (phase 0), the three
/// charged phases flown with CVODE (1-3, charged_simulation.hpp), and the coast after E
/// (phase 4), with both craft's inertial positions rebuilt from the relative motion about
/// the centre of mass. The samples are streamed to a callback: memory does not grow with
/// their number.

#include <functional>
#include <utility>

#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"

namespace cavoid {

/// The centre of mass of the pair. The Coulomb forces are internal, so it moves uniformly.
struct Barycentre {
  Vector3d r0_m;   ///< position at t = 0 [m]
  Vector3d v_mps;  ///< velocity [m/s]
  double m1_kg, m2_kg;

  /// Inertial positions of craft 1 and 2 [m] at time t [s] for the relative position r
  /// (craft 2 minus craft 1): R1 = R_cm - m2/(m1+m2) r, R2 = R_cm + m1/(m1+m2) r.
  std::pair<Vector3d, Vector3d> positions_m(double t_s, const Vector3d& relative_r_m) const;
};

/// The barycentre of `initial` for the masses of `pair`.
Barycentre barycentre_of(const TwoCraftState& initial, const ChargedPair& pair);

/// Straight-line relative motion (no charges) for dt [s].
KeplerState drift(const KeplerState& relative, double dt_s);

/// One sample of the encounter.
struct EncounterSample {
  double t_s;  ///< from the given initial state [s]
  int phase;   ///< 0 drift to A, 1-3 charged phases, 4 coast after E
  KeplerState relative;
  Vector3d r1_m, r2_m;  ///< inertial positions [m]
};

/// Number of samples fly_encounter delivers for this schedule and interval: drift
/// ceil(t_A / dt), charged phases (each phase's duration / dt, rounded up, plus its start
/// and up to two closest/farthest approaches), coast floor(t_A / dt). A double, since a
/// tiny interval can exceed every integer type; an upper bound within a few samples.
double encounter_sample_count(const ChargeSchedule& schedule, double sample_interval_s);

/// Flies the encounter: drift samples at t = k dt for t < t_A, the charged flight of
/// `schedule` at Debye length lambda_d [m] (simulate_schedule, sampled every dt), then
/// coast samples at t_E + k dt for k dt <= t_A (the coast lasts as long as the drift).
/// `integrator` chooses the charged flight: CVODE with `options`, or the quadrature
/// (sample_schedule_shielded; `options` is then unused).
/// `initial` and `pair` must be those the schedule was planned from. Returns the flight's
/// result. Throws cavoid::invalid_argument for a sample interval that is not finite and > 0.
SimulationResult fly_encounter(const TwoCraftState& initial, const ChargedPair& pair, const ChargeSchedule& schedule,
                               double debye_length_m, double sample_interval_s,
                               const std::function<void(const EncounterSample&)>& sink, SimulationOptions options = {},
                               FlightIntegrator integrator = FlightIntegrator::cvode);

}  // namespace cavoid
