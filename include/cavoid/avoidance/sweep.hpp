#pragma once
/// @file sweep.hpp
/// Sweeps of the minimum box-exit delta-v over burn times before TCA (what cavoid-sweep
/// writes), kept in the library so that other programs get the same rows and columns.
///
/// A sweep streams: run_sweep computes one row, hands it to a callback and forgets it, so
/// its memory does not depend on the number of rows. The number of burn times is bounded
/// by max_sweep_points, refused up front.

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/avoidance/restitution.hpp"
#include "cavoid/core/burn_time_grid.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/impulsive/thrusters.hpp"

namespace cavoid {

/// Largest number of burn times one sweep may have. At about 200 bytes a CSV row that is
/// 2 GB of output, and with NLopt at every point about 3 minutes: beyond what anyone asks
/// for by intent, and a typo (--step-s 0.0026) is refused before any work.
inline constexpr std::size_t max_sweep_points = constants::max_rows;

/// closed: exact closed form only. nlopt / both: the closed form plus an NLopt multistart
/// solve at every point, reported against it (nlopt_rel_gap); the two are the same output,
/// because the gap is only meaningful against the exact answer.
enum class SweepMethod { closed, nlopt, both };

/// One orbit and box to sweep.
struct SweepCase {
  std::string regime;
  CircularOrbit orbit;
  ProximityBox box;

  /// Throws cavoid::invalid_argument for a bad orbit or box, or a box not smaller than the
  /// orbit radius (box_exit.hpp).
  void validate() const;
};

struct SweepSettings {
  /// Burn times [s before TCA] from window.t_max_before_tca_s (the earliest burn) down to
  /// window.t_min_before_tca_s in steps of step_s [s], t_min always included (grid()): 72 h
  /// to 3 min by default.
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
  /// If set, every row also carries the optimal two-impulse return to the reference with
  /// burns in this window (seconds AFTER TCA; restitution.hpp) and the total delta-v ...
  std::optional<ReturnWindow> restitution;
  /// ... and, when true, the avoidance burn is the one that minimises avoidance + return
  /// (plan_minimum_total) rather than the minimum-delta-v box exit. Needs restitution.
  bool optimise_total = false;
  RestitutionOptions restitution_options;

  bool uses_nlopt() const { return method != SweepMethod::closed; }
  /// Throws cavoid::invalid_argument naming the first bad value: a bad window, step,
  /// dv_max or mass, a step too small to separate consecutive burn times in double
  /// precision, or more than max_sweep_points burn times (the message gives the count), a
  /// bad return window or restitution options, optimise_total without a return window.
  void validate() const;
  /// The burn times: window and step_s as a BurnTimeGrid (core/burn_time_grid.hpp: from
  /// t_max down in steps of step_s, t_min always last). Throws as BurnTimeGrid.
  BurnTimeGrid grid() const;
  /// Number of burn times (validates first).
  std::size_t point_count() const;
  /// Burn time k [s before TCA], k = 0 (the earliest) .. point_count() - 1.
  double burn_time_s(std::size_t k) const { return grid().time_s(k); }
};

struct SweepRow {
  std::string regime;
  double t_before_tca_s;
  BoxExitManoeuvre<double> exact;
  /// Memo Eq. (6); +inf where in-track thrust cannot move y at TCA (written as an empty cell).
  double dv_intrack_theory_mps;
  std::optional<NloptResult> nlopt;
  /// Propellant of the avoidance burn written in the row (with optimise_total, the joint one).
  std::optional<double> propellant_kg;
  /// With SweepSettings::restitution: the avoidance burn (exact's, or the joint optimum's
  /// with optimise_total), its return and the total. Its status is never failed (such a
  /// point throws cavoid::no_solution).
  std::optional<RestitutionPlan> restitution;
  /// With restitution and a thruster: propellant for the total delta-v [kg].
  std::optional<double> propellant_total_kg;
  /// With NLopt: |dv_nlopt| / dv_min - 1 against the minimum-delta-v exit (nlopt_cross_check.hpp);
  /// NaN when NLopt failed.
  double nlopt_rel_gap = std::numeric_limits<double>::quiet_NaN();

  /// The avoidance impulse [m/s] written in the row's avoidance columns, its norm and face.
  const Vector3d& avoidance_dv_mps() const { return restitution ? restitution->dv_avoid_mps : exact.dv_mps; }
  double avoidance_dv_norm_mps() const { return restitution ? restitution->dv_avoid_norm_mps : exact.dv_norm_mps; }
  Axis avoidance_exit_axis() const { return restitution ? restitution->exit_axis : exact.exit_axis; }
};

/// The burn times of a sweep, descending (furthest from TCA first). Holds them all: for
/// tests and small sweeps; run_sweep does not use it.
std::vector<double> sweep_burn_times_s(const SweepSettings& settings);

/// Receives each row as soon as it is computed; the row is not kept afterwards.
using SweepRowSink = std::function<void(const SweepRow&)>;
/// Called after each point with (points done, points total).
using SweepProgress = std::function<void(std::size_t, std::size_t)>;

/// Computes the sweep row by row, calling `sink` with each; returns the number of rows.
/// Memory does not depend on the number of rows. Everything is checked before the first
/// row (case, settings, the phase n t at the earliest burn and the impulse at the latest,
/// which must stay below the speed of light), and every row's closed form is computed by
/// the checked box_exit_min_dv, so each number in a row is finite (an empty optional, or
/// an NLopt result whose status is failed, carries no number). Throws
/// cavoid::invalid_argument naming the regime and burn time of a point that fails.
/// Per-point NLopt failures are not exceptions: they are in row.nlopt->status. With
/// restitution, the return window is checked up front against the grid limit
/// (return_grid_intervals); an uncertified return search is in row.restitution->status, a
/// point with no usable return throws cavoid::no_solution naming the point.
std::size_t run_sweep(const SweepCase& sweep_case, const SweepSettings& settings, const SweepRowSink& sink,
                      const SweepProgress& progress = {});

}  // namespace cavoid
