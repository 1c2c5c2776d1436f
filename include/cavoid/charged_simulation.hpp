#pragma once
/// @file charged_simulation.hpp
/// Verification of a three-phase charge schedule by integrating the charged relative
/// dynamics (Wang & Schaub Eq. 5, Debye shielding) with CVODE: the open-loop schedule is
/// flown as planned (same charge products, same switch times) from the trigger point A.

#include <vector>

#include "cavoid/charge_schedule.hpp"
#include "cavoid/cvode_integrator.hpp"

namespace cavoid {

struct SimulationOptions {
  /// Tolerances of the CVODE (Adams) integration; the defaults reproduce the conic
  /// propagation to 1e-9 m at E when lambda_d = inf (tests/charged_simulation.test.cpp).
  CvodeOptions cvode{1e-13, 1e-13, 1000000, 0};
  /// If > 0, record the state every sample_interval_s [s] (and at every switch).
  double sample_interval_s = 0.0;
};

struct TrajectorySample {
  double t_from_A_s;
  int phase;  ///< 1, 2 or 3
  KeplerState relative;
};

struct SimulationResult {
  /// Closest approach [m] over the three phases (CVODE root finding on r . v) and when.
  double r_min_m;
  double t_r_min_from_A_s;
  /// Relative state at E, where the charges switch off.
  KeplerState at_E;
  /// Angle between the velocity at E and the velocity at A [deg]: after E the craft coast.
  double exit_angle_deg;
  /// |v_E| - |v_A| [m/s].
  double exit_speed_change_mps;
  long steps;
  std::vector<TrajectorySample> samples;
};

/// Relative acceleration right-hand side for the state [r (m), v (m/s)].
void charged_relative_derivative(double mu_m3ps2, double debye_length_m, const Eigen::Ref<const Eigen::VectorXd>& y,
                                 Eigen::Ref<Eigen::VectorXd> ydot);

/// Flies `schedule` from its point A under Debye length lambda_d [m] (inf: no shielding).
/// Throws cavoid::invalid_argument for a non-positive or NaN Debye length.
SimulationResult simulate_schedule(const ChargeSchedule& schedule, double debye_length_m,
                                   const SimulationOptions& options = {});

}  // namespace cavoid
