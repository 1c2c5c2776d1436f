#pragma once
/// @file restitution.hpp
/// Restitution: the two burns after TCA that bring the spacecraft back to its reference
/// (relative state exactly zero), their optimum over a window of return times, and the
/// avoidance burn that minimises avoidance + return in total (Clohessy-Wiltshire, circular
/// reference orbit; the memo's box-exit criterion at TCA).
///
/// Sequence, times in seconds: the avoidance impulse dv_avoid t_avoid before TCA (from rest
/// at the reference), TCA, the first return burn t_1 >= 0 after TCA, the second t_2 > t_1
/// after TCA, after which the state is zero. All impulses are in the CW frame at their burn.
///
/// Keep-out: in this model the conjunction is the instant TCA, so the only keep-out is the
/// proximity box AT TCA. Return burns are at t_1 >= 0 after TCA and do not change the
/// position at TCA (a burn at TCA itself changes only the velocity); every plan re-checks
/// that the position at TCA from its burns is outside the box. Before and after TCA the
/// spacecraft may be inside the box (it starts and ends at the box centre by definition).

#include <limits>
#include <string>
#include <vector>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/relative/cw_rendezvous.hpp"

namespace cavoid {

/// Return-burn times in seconds AFTER TCA (BurnWindow counts before TCA, so it does not
/// fit): the first return burn no earlier than start_after_tca_s, the second no later than
/// end_after_tca_s; both are free in between. The CLI's --restitution-after-h A
/// --restitution-within-h W is {A, A + W} hours.
struct ReturnWindow {
  double start_after_tca_s = 0.0;
  double end_after_tca_s = 0.0;

  /// {after_s, after_s + within_s}.
  static ReturnWindow after_within(double after_s, double within_s) { return {after_s, after_s + within_s}; }
  double length_s() const { return end_after_tca_s - start_after_tca_s; }

  /// Throws cavoid::invalid_argument unless 0 <= start (a return cannot start before TCA)
  /// and start < end, both finite. `what` names the window in the message.
  void validate(const std::string& what = "return window") const;
};

/// A two-impulse return: the relative state is zero after the second burn.
struct CwReturn {
  double t_1_after_tca_s = std::numeric_limits<double>::quiet_NaN();
  double t_2_after_tca_s = std::numeric_limits<double>::quiet_NaN();
  Vector3d dv_1_mps = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Vector3d dv_2_mps = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// |dv_1| + |dv_2| [m/s].
  double dv_total_mps = std::numeric_limits<double>::quiet_NaN();
  /// |r| + |v| / n of the state the spacecraft would have at t_2 without the return [m]:
  /// the size of the drift the return removes (tests measure the arrival error against it).
  double drift_scale_m = std::numeric_limits<double>::quiet_NaN();
};

/// The CW state at TCA [m, m/s] after an impulse dv_mps t_before_tca_s seconds before TCA
/// from rest at the reference: [Phi_rv(t) dv, Phi_vv(t) dv].
inline Vector6d cw_state_at_tca_after_impulse(double n_radps, const Vector3d& dv_mps, double t_before_tca_s) {
  Vector6d x;
  x.head<3>() = cw_phi_rv(n_radps, t_before_tca_s) * dv_mps;
  x.tail<3>() = cw_phi_vv(n_radps, t_before_tca_s) * dv_mps;
  return x;
}

/// The return with burns at t_1 and t_2 seconds after TCA, from the state at TCA.
/// Throws cavoid::invalid_argument for t_1 < 0, t_2 <= t_1, non-finite input, or a
/// singular transfer time t_2 - t_1 (cw_rendezvous.hpp: in-plane at whole orbits and where
/// tan(nT/2) = 3nT/8, out-of-plane every half orbit, each only for a plane whose state is
/// not zero).
CwReturn cw_return(const CircularOrbit& orbit, const Vector6d& state_at_tca, double t_1_after_tca_s,
                   double t_2_after_tca_s);

/// Settings of the global search over return times. Defaults are the ones the tests certify.
struct ReturnSearchOptions {
  /// Grid points per orbital period in t_1 and in the transfer time (at least 8): the cost
  /// varies on the scale of an orbit, with its local minima about half an orbit apart.
  int grid_points_per_period = 24;
  /// At least this many grid intervals across the window, however short it is.
  int min_grid_intervals = 32;
  /// At most this many (the grid has about half its square points): longer windows are
  /// rejected rather than searched slowly.
  int max_grid_intervals = 3000;
  /// Grid local minima refined (best first).
  int refine_candidates = 4;
  /// Objective evaluations per local refinement (NLopt BOBYQA).
  int max_evaluations_per_refinement = 400;

  /// Throws cavoid::invalid_argument naming the first bad setting.
  void validate() const;
};

/// Grid intervals optimise_return uses across `window`: ceil(length / period *
/// grid_points_per_period), at least min_grid_intervals. Throws cavoid::invalid_argument
/// (with the window's length in orbits) when it exceeds max_grid_intervals, and for a bad
/// orbit, window or options.
int return_grid_intervals(const CircularOrbit& orbit, const ReturnWindow& window, const ReturnSearchOptions& options);

/// What every return search gives (optimise_return under CW, ModelReturnPlanner under kepler
/// and j2, model_return.hpp): its status, why, and the two burns.
struct TwoImpulseReturn {
  SolveStatus status = SolveStatus::failed;
  std::string message;
  CwReturn manoeuvre;
};

/// The optimum return over a window. status ok: the best refined minimum is a local minimum
/// inside its (re-centred) neighbourhood or on the window's edge; uncertified: it did not settle
/// (see optimise_return); failed: no grid point was a usable transfer.
struct ReturnOptimum : TwoImpulseReturn {
  /// Grid intervals across the window, grid points evaluated, refinement evaluations.
  int grid_intervals = 0;
  long grid_evaluations = 0;
  long refinement_evaluations = 0;
};

/// Minimum |dv_1| + |dv_2| over return burns t_1 in [start, end), t_2 in (t_1, end] after
/// TCA, from the state at TCA.
///
/// How the global minimum is established: the cost is evaluated in closed form on a grid
/// of (t_1, T = t_2 - t_1) with spacing h <= period / grid_points_per_period, skipping the
/// singular transfer times (cw_rendezvous.hpp; the cost grows without bound towards them,
/// so no minimum lies there). Every grid local minimum (no lower valid 8-neighbour) is a
/// candidate; the refine_candidates best are refined by NLopt BOBYQA in (t_1, t_2) inside
/// their own cell neighbourhood (+-h, clipped to the window); a minimum that reaches the edge
/// of its neighbourhood (a valley running across cells) is followed by re-centring the
/// neighbourhood on it, up to 50 times. A refined minimum still on the edge of its
/// neighbourhood (not the window's) is reported uncertified. The result is
/// global to the grid's resolution: a basin narrower than h could be missed; the tests
/// compare with a grid eight times denser and an independent NLopt multistart.
/// Throws cavoid::invalid_argument for a bad orbit, state, window or options, or a window
/// needing more than max_grid_intervals. A zero state returns zero impulses at the window's ends.
ReturnOptimum optimise_return(const CircularOrbit& orbit, const Vector6d& state_at_tca, const ReturnWindow& window,
                              const ReturnSearchOptions& options = {});

/// The least |dv_1| + |dv_2| of one state on optimise_return's (t_1, T) grid, and where.
struct ReturnGridMinimum {
  /// +inf when no grid point is a usable (non-singular) transfer.
  double cost_mps = std::numeric_limits<double>::infinity();
  double t_1_after_tca_s = std::numeric_limits<double>::quiet_NaN();
  double t_2_after_tca_s = std::numeric_limits<double>::quiet_NaN();
};

/// optimise_return's first, global stage (the closed-form cost on its grid of return times,
/// no refinement) for many states at TCA in one pass: the transfer maps are built once and
/// shared, so the joint searches can score thousands of candidate avoidance burns. Memory
/// O(states + grid intervals). A singular transfer time is skipped for every state when it
/// is singular for the plane of any state that is not zero in that plane. Throws
/// cavoid::invalid_argument as optimise_return does.
std::vector<ReturnGridMinimum> return_grid_minima(const CircularOrbit& orbit,
                                                  const std::vector<Vector6d>& states_at_tca,
                                                  const ReturnWindow& window, const ReturnSearchOptions& options = {});

/// The optimal return after one avoidance burn of any planner (burn.hpp: the box exit of this
/// file, one Pc, several Pc), written once for all of them.
struct ReturnAfterBurn {
  /// The CW state at TCA [m, m/s] after the burn (cw_state_at_tca_after_impulse).
  Vector6d state_at_tca = Vector6d::Zero();
  ReturnOptimum return_optimum;
  /// |dv_rtn_mps| of the burn + the return's |dv_1| + |dv_2| [m/s].
  double dv_total_mps = std::numeric_limits<double>::quiet_NaN();
};

/// The return in `window` after `burn`: its impulse dv_rtn_mps (none when not_needed)
/// t_before_tca_s before TCA, from rest at the reference, propagated with CW about `reference`
/// to TCA, then optimise_return. `window` counts from the TCA the burn time counts back to (for
/// several conjunctions, the earliest). The keep-out, the criterion at TCA, is the caller's to
/// check: return burns after TCA do not change the position at TCA. Throws
/// cavoid::invalid_argument for a burn without an impulse (failed, blackout), a burn time <= 0
/// or with a phase n t beyond max_burn_phase_rad (impulsive/box_exit.hpp), a non-finite
/// impulse, or a bad window or options. The return's own failure (no usable transfer time) is
/// return_optimum.status, not an exception.
ReturnAfterBurn return_after_burn(const CircularOrbit& reference, const Burn& burn, const ReturnWindow& window,
                                  const ReturnSearchOptions& options = {});

/// Settings of the joint (avoidance + return) search.
struct RestitutionOptions {
  ReturnSearchOptions return_search;
  /// In-plane avoidance directions on the grid over [0, pi) (at least 12): the total is
  /// even in the direction, J(-u) = J(u).
  int direction_grid_points = 48;
  /// Grid local minima in direction refined (BOBYQA in direction and return times).
  int direction_refinements = 3;

  void validate() const;
};

/// An avoidance burn, its optimal return, and the total.
struct RestitutionPlan {
  /// Worst of the return search's status and the checks below; message says why.
  SolveStatus status = SolveStatus::failed;
  std::string message;
  double t_avoid_before_tca_s = std::numeric_limits<double>::quiet_NaN();
  /// Avoidance impulse [m/s], CW frame at its burn, and its norm.
  Vector3d dv_avoid_mps = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double dv_avoid_norm_mps = std::numeric_limits<double>::quiet_NaN();
  /// The box face reached at TCA (the largest |r_i| / p_i).
  Axis exit_axis = Axis::intrack;
  /// Position at TCA [m] from the burns (outside the box: the keep-out, re-checked).
  Vector3d r_tca_m = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  ReturnOptimum return_optimum;
  /// |dv_avoid| + |dv_return_1| + |dv_return_2| [m/s].
  double dv_total_mps = std::numeric_limits<double>::quiet_NaN();
};

/// The minimum-delta-v box exit at t_avoid_before_tca_s (box_exit.hpp, closed form) followed
/// by its optimal return in `window`. Throws cavoid::invalid_argument for bad input.
RestitutionPlan plan_avoidance_then_return(const CircularOrbit& orbit, const ProximityBox& box,
                                           double t_avoid_before_tca_s, const ReturnWindow& window,
                                           const RestitutionOptions& options = {});

/// The avoidance burn at t_avoid_before_tca_s that minimises the total avoidance + return,
/// among those that leave the box at TCA.
///
/// The total J(dv) = |dv| + R(dv) is positively homogeneous of degree one (the dynamics are
/// linear, R the minimum over return times of a norm linear in dv), so on each face the
/// minimum is on the face's boundary, dv = u p_i / |a_i . u| (a_i: row i of Phi_rv(t)):
/// the search is over directions u only. The cross-track face needs only z (an in-plane part
/// adds to every norm and reaches no other face), the radial and in-track faces only
/// in-plane u = (cos phi, sin phi, 0), phi in [0, pi). The total is evaluated for every phi
/// of a grid of direction_grid_points and every point of optimise_return's return-time grid
/// (one pass: the return impulses are linear in u); the direction_refinements best local
/// minima in phi are refined by NLopt BOBYQA in (phi, t_1, t_2) within one grid step, and
/// every refined direction is finished with the full optimise_return (global over return
/// times). The minimum-delta-v box exit's own direction and the cross-track burn are
/// candidates too, so the result never costs more in total than plan_avoidance_then_return.
/// Global to the resolution of the direction grid (3.75 degrees by default): the tests
/// compare it with an independent scan of 720 directions.
RestitutionPlan plan_minimum_total(const CircularOrbit& orbit, const ProximityBox& box, double t_avoid_before_tca_s,
                                   const ReturnWindow& window, const RestitutionOptions& options = {});

}  // namespace cavoid
