#pragma once
/// @file robust_schedule.hpp
/// A charge schedule robust to the plasma: one schedule that keeps the closest approach at
/// or above gamma r_s for every Debye length in [L0, L1] (L1 may be +inf: the unshielded
/// case too), at the least mean charge J2 found.
///
/// The candidates are the Debye-compensated schedules S(lambda_c) (debye_compensation.hpp:
/// the ideal schedule re-targeted so that at lambda_c it reaches gamma r_s and leaves from
/// r_o in the original direction); J2 falls as lambda_c grows (less shielding to overcome).
/// For each candidate the worst Debye length is found by a 1-D global search over
/// log lambda (worst_debye_length); the design lambda_c is L0 when S(L0) is robust, else
/// the largest lambda_c in [L0 / max_design_ratio, L0] whose worst case just meets gamma r_s
/// (Illinois root find on log lambda_c).

#include "cavoid/electrostatic/debye_compensation.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"

namespace cavoid {

struct RobustDebyeRequest {
  /// The Debye-length range [m]: 0 < from_m <= to_m; to_m = +inf includes no shielding.
  double from_m = 30.0;
  double to_m = constants::no_shielding;
  /// Grid of the worst-case search (log-spaced), refined by golden section.
  int grid_points = 24;
  /// The design Debye length is searched down to from_m / max_design_ratio.
  double max_design_ratio = 100.0;
  FlightIntegrator integrator = FlightIntegrator::quadrature;

  /// Throws cavoid::invalid_argument naming the value.
  void validate() const;
};

/// The smallest closest approach over [from_m, to_m] and where it is.
struct WorstDebye {
  double debye_m;  ///< +inf when the unshielded case is the worst
  double r_min_m;
  int flights;  ///< schedule flights the search used
};

/// 1-D global search: r_min(lambda) on grid_points log-spaced lambda in [from, to] (for
/// to = inf, [from, 1e6 from] and the unshielded case), then golden section on log lambda
/// between the neighbours of the smallest grid value; the ends are compared as well.
WorstDebye worst_debye_length(const ChargeSchedule& schedule, const RobustDebyeRequest& request);

struct RobustSchedule {
  ChargeSchedule schedule;
  double design_debye_m;  ///< lambda_c of the compensation that produced it
  WorstDebye worst;
  SimulationResult check_at_worst;  ///< its flight at the worst Debye length
  /// J1, J2 over the nominal (ideal) schedule [C^2].
  double extra_J1_c2, extra_J2_c2;
};

/// Throws cavoid::invalid_argument for a bad request, pair, r_o or gamma r_s, and
/// cavoid::no_solution ("no robust schedule", with the Debye length where it fails) when no
/// candidate keeps r_min >= gamma r_s over the range, or the compensation fails at a design
/// length the search needs.
RobustSchedule plan_debye_robust(const ChargeSchedule& ideal, const ChargedPair& pair, double r_o_m, double rho_m,
                                 const RobustDebyeRequest& request);

}  // namespace cavoid
