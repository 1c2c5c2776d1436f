#pragma once
/// @file charged_simulation.hpp
/// Verification of a three-phase charge schedule by integrating the charged relative
/// dynamics (Wang & Schaub Eq. 5, Debye shielding) with CVODE: the open-loop schedule is
/// flown as planned (same charge products, same switch times) from the trigger point A.

#include <functional>

#include "cavoid/electrostatic/charge_schedule.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"

namespace cavoid {

/// How the equations of motion are posed to CVODE.
///  * encke: per phase, integrate only the deviation delta = r - r_conic(t) from the
///    analytic conic of that phase's charge product (Encke's method): delta'' =
///    a(r_conic + delta) - a_kepler(r_conic). Without shielding delta stays exactly zero;
///    with it, delta is smooth and ~1 % of the motion, so CVODE takes few steps.
///  * cowell: integrate r'' = a(r) directly (the independent check of encke).
enum class Formulation { encke, cowell };

struct TrajectorySample {
  double t_from_A_s;
  int phase;  ///< 1, 2 or 3
  KeplerState relative;
};

struct SimulationOptions {
  Formulation formulation = Formulation::encke;
  /// Tolerances of the CVODE (Adams) integration: relative, and absolute [m, m/s]. The
  /// defaults keep the final position within 1e-9 m of a tighter-tolerance reference at
  /// lambda_d = 50 m (tests/charged_simulation.test.cpp).
  CvodeOptions cvode{1e-10, 1e-13, 1000000, 0};
  /// If > 0, on_sample receives the state every sample_interval_s [s] of each phase, at
  /// each phase start and at every closest or farthest approach (r . v = 0), in time order.
  double sample_interval_s = 0.0;
  /// Receives the samples as they are computed (nothing is kept in memory).
  std::function<void(const TrajectorySample&)> on_sample;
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
};

/// Relative acceleration right-hand side for the state [r (m), v (m/s)].
void charged_relative_derivative(double mu_m3ps2, double debye_length_m, const Eigen::Ref<const Eigen::VectorXd>& y,
                                 Eigen::Ref<Eigen::VectorXd> ydot);

/// Flies `schedule` from its point A under Debye length lambda_d [m] (inf: no shielding).
/// Throws cavoid::invalid_argument for a non-positive or NaN Debye length.
SimulationResult simulate_schedule(const ChargeSchedule& schedule, double debye_length_m,
                                   const SimulationOptions& options = {});

}  // namespace cavoid
