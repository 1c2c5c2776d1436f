#pragma once
/// @file sweep.hpp
/// Sweeps of the minimum box-exit delta-v over burn times before TCA (what cavoid-sweep
/// writes), kept in the library so that other programs get the same rows and columns.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/conjunction/proximity_box.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/nlopt_planner.hpp"
#include "cavoid/impulsive/thrusters.hpp"

namespace cavoid {

/// closed: exact closed form only. nlopt / both: the closed form plus an NLopt multistart
/// solve at every point, reported against it (nlopt_rel_gap); the two are the same output,
/// because the gap is only meaningful against the exact answer.
enum class SweepMethod { closed, nlopt, both };

/// One orbit and box to sweep.
struct SweepCase {
  std::string regime;
  CircularOrbit orbit;
  ProximityBox box;
};

struct SweepSettings {
  /// Burn times [s before TCA] from window.t_max_before_tca_s (the earliest burn) down to
  /// window.t_min_before_tca_s in steps of step_s [s]: 72 h to 3 min by default.
  BurnWindow window{180.0, 72.0 * 3600.0};
  double step_s = 60.0;
  SweepMethod method = SweepMethod::closed;
  /// Impulse component bound for NLopt [m/s].
  double dv_max_mps = 100.0;
  NloptOptions nlopt;
  /// If set, propellant_kg is computed for this thruster at its best (maximum) I_sp ...
  std::optional<Thruster> thruster;
  /// ... for a spacecraft of this mass before the burn [kg].
  double mass_kg = 1.0;

  bool uses_nlopt() const { return method != SweepMethod::closed; }
  /// Throws cavoid::invalid_argument naming the first bad value.
  void validate() const;
};

struct SweepRow {
  std::string regime;
  double t_before_tca_s;
  BoxExitManoeuvre<double> exact;
  double dv_intrack_theory_mps;
  std::optional<NloptResult> nlopt;
  std::optional<double> propellant_kg;
};

/// The burn times of a sweep, descending (furthest from TCA first).
std::vector<double> sweep_burn_times_s(const SweepSettings& settings);

/// Called after each point with (points done, points total).
using SweepProgress = std::function<void(std::size_t, std::size_t)>;

std::vector<SweepRow> run_sweep(const SweepCase& sweep_case, const SweepSettings& settings,
                                const SweepProgress& progress = {});

}  // namespace cavoid
