#pragma once
/// @file debye_compensation.hpp
/// Beyond the paper: re-targets a three-phase schedule with CVODE in the loop so that the
/// Debye-shielded trajectory keeps r_min = gamma r_s, returns to |r_E| = r_o when the
/// charges switch off, and leaves in the original direction. The paper's open-loop
/// schedule undershoots under shielding (its Fig. 11); shielding only weakens the force,
/// so the fix costs charge, which is reported.
///
/// Shooting problem: unknowns t_B, mu_II, t_II, mu_III, t_III (mu_I, the charge already
/// chosen for Phase I, is kept); residuals (r_min - gamma r_s) / (gamma r_s), the signed
/// exit angle [rad] about h, (|r_E| - r_o) / r_o. Three equations in five unknowns: each
/// Gauss-Newton step is the minimum-norm correction (in variables scaled by the ideal
/// plan), so the answer is the compensated schedule nearest the ideal one.

#include <string>

#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"

namespace cavoid {

struct CompensationOptions {
  /// How each trial schedule is flown: the quadrature (default: exact, ~4 us a flight) or
  /// CVODE with `simulation`.
  FlightIntegrator integrator = FlightIntegrator::quadrature;
  SimulationOptions simulation;
  /// Stop when every scaled residual is below this.
  double tolerance = 1e-9;
  int max_iterations = 40;
  /// Relative step of the forward-difference Jacobian.
  double jacobian_step = 1e-6;
};

struct CompensatedSchedule {
  ChargeSchedule schedule;  ///< durations and mu_II, mu_III (and Q_II, Q_III) re-targeted
  SimulationResult check;   ///< flight of it under the Debye length (by options.integrator)
  bool converged;
  int iterations;
  double residual;  ///< largest scaled residual at the end
  /// J1, J2 (ChargeSchedule::J1_c2, J2_c2) of the compensated schedule minus those of the
  /// ideal one [C^2].
  double extra_J1_c2, extra_J2_c2;
  /// Why it did not converge (empty when converged).
  std::string message;
  /// The shielding screens the force at gamma r_s (Debye factor < 1e-12): no schedule can
  /// be compensated (a no-solution, not a convergence failure).
  bool force_vanishes = false;
};

/// Throws cavoid::invalid_argument for a non-positive Debye length or gamma r_s. Any
/// failure of the shooting itself (CVODE, a rejected trial schedule, no descent) is
/// returned as converged = false with a message, never thrown.
CompensatedSchedule compensate_debye(const ChargeSchedule& ideal, const ChargedPair& pair, double r_o_m, double rho_m,
                                     double debye_length_m, const CompensationOptions& options = {});

}  // namespace cavoid
