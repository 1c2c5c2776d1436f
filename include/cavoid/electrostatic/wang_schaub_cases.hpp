#pragma once
/// @file wang_schaub_cases.hpp
/// The test cases of Wang & Schaub (2009) as named presets: the one place their numbers
/// are written (the CLI's defaults, the tests and the benchmarks use these). SI units.

#include "cavoid/electrostatic/charge_schedule.hpp"
#include "cavoid/electrostatic/coulomb.hpp"

namespace cavoid::wang_schaub {

/// Eq. (64): two 50 kg craft, k_c = 8.99e9 N m^2/C^2.
inline ChargedPair eq64_pair() { return {50.0, 50.0, constants::wang_schaub_coulomb_constant}; }

/// Eq. (64): r_o = 15 m, r_s = 7 m, gamma = 1, with Phase I parameter mu_I [m^3/s^2]
/// (the text's -0.01 by default; its Table 1 needs -0.008, see tests/electrostatic).
inline ScheduleRequest eq64_request(double mu_I_m3ps2 = -0.01, ScheduleBranch branch = ScheduleBranch::periapsis) {
  ScheduleRequest q;
  q.r_o_m = 15.0, q.r_s_m = 7.0, q.gamma = 1.0, q.mu_I_m3ps2 = mu_I_m3ps2, q.branch = branch;
  return q;
}

/// Eq. (65): craft 1 at rest at the origin, craft 2 at (-16, 3, 0) m drifting at
/// (0.02, 0, 0) m/s (impact parameter d = 3 m).
inline TwoCraftState eq65_state() {
  return {Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(-16, 3, 0), Vector3d(0.02, 0, 0)};
}

/// Eq. (67), the Fig. 10 case: craft 2 at (-16, 6, 0) m at (0.03, 0, 0) m/s (d = 6 m > d* = 4.87 m).
inline TwoCraftState eq67_state() {
  return {Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(-16, 6, 0), Vector3d(0.03, 0, 0)};
}

/// Eq. (62), the Fig. 8 case: craft 2 at (20, d, 0) m at (-0.03, 0, 0) m/s.
inline TwoCraftState eq62_state(double d_m) {
  return {Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(20, d_m, 0), Vector3d(-0.03, 0, 0)};
}
/// Eq. (62)'s safety distance r_s = 5 m (r_o = 15 m, gamma = 1 as in Eq. 64).
inline constexpr double eq62_r_s_m = 5.0;
/// The impact parameter of Eq. (62)'s default state in cavoid-charge (d = 1 m).
inline constexpr double eq62_default_d_m = 1.0;

}  // namespace cavoid::wang_schaub
