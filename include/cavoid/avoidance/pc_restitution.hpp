#pragma once
/// @file pc_restitution.hpp
/// Restitution for the Pc (or miss-distance) criterion of a real conjunction: the avoidance
/// burn of conjunction/exact_avoidance.hpp followed by its optimal two-impulse return
/// (restitution.hpp), and the avoidance burn that minimises avoidance + return in total.
///
/// Model: the encounter-plane miss m = m0 + A(t) dv of the AvoidanceProblem
/// (avoidance_problem.hpp, A = P B(t) with the problem's model), the avoidance impulse dv
/// [m/s] in the object's RTN frame t seconds before TCA from rest at its reference; the state
/// at TCA and the return are Clohessy-Wiltshire about the problem's reference orbit
/// (AvoidanceProblem::reference_orbit(), the CW return of restitution.hpp), the return
/// burns t_1 >= 0 and t_2 > t_1 seconds after TCA (a ReturnWindow), after which the CW
/// state relative to the reference is zero.
///
/// Keep-out: as in restitution.hpp, the conjunction is the instant TCA (the short-encounter
/// model), so the only requirement is the Pc (or miss) AT TCA. Return burns are after TCA
/// and do not change the position at TCA; every plan re-evaluates Pc and the violation v at
/// TCA from its avoidance burn with the Pc kernel.
///
/// The joint optimum (plan_pc_minimum_total). J(dv) = |dv| + R(dv), R the least return cost
/// over the window, is positively homogeneous of degree one: the state at TCA is linear in
/// dv and R is a minimum over return times of a norm linear in that state. The infeasible
/// set I = {dv : m0 + A dv in S}, S = {m : v(m) > 0} convex (avoidance.hpp), is a convex
/// cylinder along the null direction of A; it contains dv = 0 when a burn is needed. Along
/// each ray from 0 the cheapest feasible point is therefore where the ray leaves I (J grows
/// linearly along the ray, and beyond the exit the ray stays outside the convex I), so the
/// minimum is on the boundary of I: dv(alpha, zeta) = A^+ (b(alpha) - m0) + zeta n_A, with
/// b(alpha) the boundary of S at the planner's angle alpha (whitened coordinates, the
/// exact_avoidance.hpp parametrisation), A^+ the pseudo-inverse and n_A the unit null
/// vector of A. |dv| >= |zeta|, so |zeta| <= J_0 (the total of the minimum-|dv| burn and its
/// return) bounds the search.

#include <limits>
#include <string>

#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/restitution.hpp"

namespace cavoid {

/// Settings of plan_pc_minimum_total. Defaults are the ones the tests certify.
struct PcRestitutionOptions {
  ReturnSearchOptions return_search;
  /// At least this many grid angles alpha where the minimum-norm impulse dv_p(alpha) is
  /// below J_0 (at least 16): a uniform circle of angles starting with this many is doubled
  /// (up to 65536) until it has that many there (only they can beat J_0), so the arc that
  /// matters is resolved however narrow it is. J is not symmetric in alpha -> alpha + pi (the
  /// miss m0 breaks the symmetry), so the whole circle is scanned.
  int boundary_angles = 48;
  /// Points of the zeta grid over [-zeta_max, zeta_max], zeta_max = sqrt(J_0^2 - |dv_min|^2)
  /// (|zeta|^2 = |dv|^2 - |dv_p|^2 <= J^2 - |dv_min|^2); odd, so that zeta = 0 is on it; >= 5.
  int null_points = 33;
  /// Grid local minima (in alpha x zeta, alpha cyclic) refined, best first.
  int refinements = 3;
  /// Objective evaluations per refinement (NLopt BOBYQA in alpha, zeta, t_1, t_2).
  int max_evaluations_per_refinement = 600;

  /// Throws cavoid::invalid_argument naming the first bad setting.
  void validate() const;
};

/// An avoidance burn for the Pc criterion, its optimal return and the total.
struct PcRestitutionPlan {
  /// Worst of the avoidance burn's status (uncertified -> uncertified, failed -> failed), the
  /// return search's and, for the joint optimum, the search's own (see plan_pc_minimum_total).
  SolveStatus status = SolveStatus::failed;
  std::string message;
  /// The avoidance burn (dv, Pc, miss and violation after it, re-evaluated at TCA). For the
  /// joint optimum its status is ok when the burn meets the requirement (it is not the
  /// minimum-|dv| burn, so the planner's certificate does not apply), not_needed when no burn
  /// is needed.
  AvoidanceBurn burn;
  ReturnOptimum return_optimum;
  /// |dv_avoid| + |dv_return_1| + |dv_return_2| [m/s].
  double dv_total_mps = std::numeric_limits<double>::quiet_NaN();
  /// Joint search only: candidates scored on the grid, and the grid spacing in alpha [rad]
  /// and zeta [m/s] (the resolution to which the result is global).
  long grid_candidates = 0;
  double alpha_step_rad = 0.0;
  double zeta_step_mps = 0.0;
};

/// The planner's minimum-|dv| burn t_before_tca_s seconds before TCA followed by its optimal
/// return in `window`. No burn needed: zero burns, total 0. A failed planner burn gives a
/// failed plan (message says why); never throws for a numerical failure. Throws
/// cavoid::invalid_argument for t <= 0 or a bad window or options (restitution.hpp).
PcRestitutionPlan plan_pc_avoidance_then_return(const ExactAvoidancePlanner& planner, double t_before_tca_s,
                                                const ReturnWindow& window, const ReturnSearchOptions& options = {});

/// The optimal return in `window` after a given avoidance burn of `problem` (one the caller
/// planned, e.g. along a fixed axis, fixed_axis_burn.hpp, or under operational constraints):
/// the burn's CW state at TCA (cw_state_at_tca_after_impulse about the problem's reference
/// orbit), then optimise_return; the plan's status is the return's, worsened by an uncertified
/// burn, failed when the burn leaves the requirement violated at TCA. A not_needed burn is no
/// impulse (a zero return); a failed or blackout burn gives a failed plan. The return burns are free in
/// direction. plan_pc_avoidance_then_return is this after the planner's minimum-|dv| burn.
/// Throws cavoid::invalid_argument for burn.t_before_tca_s <= 0 or a bad window or options.
PcRestitutionPlan plan_pc_return_after_burn(const AvoidanceProblem& problem, const AvoidanceBurn& burn,
                                            const ReturnWindow& window, const ReturnSearchOptions& options = {});

/// The avoidance burn at t_before_tca_s that minimises the total avoidance + return among the
/// burns meeting the requirement, and its return (see the file comment for why the search is
/// over the boundary dv(alpha, zeta)).
///
/// Search: the total is scored for every (alpha, zeta) of the grid (options) with
/// return_grid_minima (one pass over the return-time grid for all candidates); the
/// `refinements` best grid local minima (alpha cyclic) are refined by NLopt BOBYQA in
/// (alpha, zeta, t_1, t_2) within two grid steps of each (closed-form return at fixed times;
/// re-centred, up to 50 times, while the refined point sits on its neighbourhood's edge), and
/// each refined burn is finished with the full optimise_return. The minimum-|dv| burn with
/// its return (zeta = 0 at the planner's alpha) is a candidate, so the result never costs
/// more in total than plan_pc_avoidance_then_return. Every candidate's feasibility is
/// re-checked exactly (v <= 0 from the Pc kernel) and an infeasible one is dropped.
/// Global to the grid's resolution (alpha_step_rad, zeta_step_mps in the result; for the
/// cara-pc CDM of the tests about 0.002 to 0.008 rad and J_0 / 16): a basin narrower than
/// that could be missed; the tests compare with an independent brute force over random
/// directions on the sphere. Cost: about 0.2 to 0.3 s per burn time for a 12 h return window in
/// LEO (bench/bench_restitution.cpp). When A(t) has rank one (burn times at whole orbits:
/// the boundary is two planes, not a cylinder) the joint search is not done: the result is
/// the minimum-|dv| plan, uncertified, and the message says so.
PcRestitutionPlan plan_pc_minimum_total(const ExactAvoidancePlanner& planner, double t_before_tca_s,
                                        const ReturnWindow& window, const PcRestitutionOptions& options = {});

/// The burn time in `window` at which the minimum-|dv| burn plus its optimal return costs
/// least: plan_pc_avoidance_then_return on the burn-time grid of ExactAvoidancePlanner::best_in
/// (step_s, at most 1/32 of an orbit), then golden section around the best grid time; returns
/// that plan. Used by cavoid-cdm plan --best --optimise-total to choose the time at which the
/// joint optimum is then computed (scoring the joint optimum itself, 0.2-0.3 s per time,
/// at every grid time would take hours). Throws cavoid::invalid_argument for a bad window or
/// step, or more than 10000000 grid times (the limit of best_in).
PcRestitutionPlan plan_pc_best_time_by_total(const ExactAvoidancePlanner& planner, const BurnWindow& window,
                                             double step_s, const ReturnWindow& return_window,
                                             const ReturnSearchOptions& options = {});

}  // namespace cavoid
