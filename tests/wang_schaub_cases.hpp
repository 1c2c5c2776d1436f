#pragma once
// The paper's test cases (Wang & Schaub 2009), shared by the electrostatic tests.
#include "cavoid/electrostatic/charge_schedule.hpp"

namespace cavoid::test {

/// Eq. (64): two 50 kg craft.
inline const ChargedPair pair50{50, 50};
/// Eq. (65): craft 2 at (-16, 3, 0) m drifting at (0.02, 0, 0) m/s towards craft 1 at rest.
inline const TwoCraftState eq65{Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(-16, 3, 0), Vector3d(0.02, 0, 0)};
/// Eq. (67): the Fig. 10 case, d = 6 m > d* = 4.87 m.
inline const TwoCraftState eq67{Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(-16, 6, 0), Vector3d(0.03, 0, 0)};

/// Eq. (64)'s r_o = 15 m, r_s = 7 m, gamma = 1 with the given mu_I and branch.
inline ScheduleRequest request(double mu_I, ScheduleBranch branch = ScheduleBranch::periapsis) {
  ScheduleRequest q;
  q.r_o_m = 15, q.r_s_m = 7, q.gamma = 1, q.mu_I_m3ps2 = mu_I, q.branch = branch;
  return q;
}

}  // namespace cavoid::test
