#pragma once
/// @file debye_sweep.hpp
/// The Debye length is not known in advance (tens of metres to over a kilometre at GEO), so
/// a schedule is judged over a range of it: one flight per lambda_d (the paper's Fig. 11
/// extended over lambda_d), optionally with the schedule re-targeted at each (compensated).
/// Rows are streamed to a callback: memory does not grow with the number of points.

#include <functional>
#include <optional>

#include "cavoid/electrostatic/debye_compensation.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"

namespace cavoid {

/// The most points a Debye-length sweep accepts (each costs a flight: ~5 us by quadrature).
inline constexpr int max_debye_sweep_points = 1000000;

/// lambda_d from from_m to to_m [m] (0 < from <= to, both finite) in `points` values, evenly
/// or (log_spacing) geometrically spaced; points = 1 gives from_m alone.
struct DebyeSweepGrid {
  double from_m = 10.0;
  double to_m = 1000.0;
  int points = 200;
  bool log_spacing = false;

  /// Throws cavoid::invalid_argument naming the value (non-positive or NaN lengths,
  /// from > to, points outside [1, max_debye_sweep_points]).
  void validate() const;
  /// The k-th value, k in [0, points).
  double at(int k) const;
};

struct DebyeSweepPoint {
  double debye_m;
  /// The given schedule flown at debye_m.
  SimulationResult flight;
  /// With compensation: the schedule re-targeted at debye_m (converged or not).
  std::optional<CompensatedSchedule> compensated;
};

struct DebyeSweepOptions {
  FlightIntegrator integrator = FlightIntegrator::quadrature;
  /// Also re-target the schedule at each lambda_d (compensate_debye).
  bool compensate = false;
};

/// Flies `schedule` at every lambda_d of `grid`, in order, handing each point to `sink`.
/// r_o_m and rho_m (gamma r_s) are the targets of the compensation. Throws as
/// DebyeSweepGrid::validate and as the flights do; a compensation that does not converge is
/// reported in its point, not thrown.
void sweep_debye_length(const ChargeSchedule& schedule, const ChargedPair& pair, double r_o_m, double rho_m,
                        const DebyeSweepGrid& grid, const DebyeSweepOptions& options,
                        const std::function<void(const DebyeSweepPoint&)>& sink);

}  // namespace cavoid
