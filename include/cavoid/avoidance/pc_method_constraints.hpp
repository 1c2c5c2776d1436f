#pragma once
/// @file pc_method_constraints.hpp
/// The operational constraints (operational_constraints.hpp, fixed_axis_burn.hpp,
/// execution_error.hpp) under a burn sized on Nc2D or Nc3D (pc_method_manoeuvre.hpp), at one
/// burn time, in any combination.
///
///  * Trigger and blackouts: decided before any search. A blacked-out burn time is a plan of
///    status blackout (no evaluation of the method); the trigger compares the method's Pc
///    before the burn (one evaluation): at or below it, not_needed.
///  * Fixed thrust axis u (RTN at the burn): dv = s u. On each sign of s the end of the
///    violating interval is found on g(s) = ln(Pc_method(s u) / max_pc) by
///    detail::line_boundary (fixed_axis_burn.hpp: doubling of |s| from the 2-D fixed-axis
///    plan's end on that side, else initial_scale_mps, until g <= 0; then the Illinois method,
///    numerics/roots.hpp, to scale_tolerance relative; the feasible end kept); the burn is the
///    nearer end. This is the least |s| when Pc_method crosses max_pc once on each side of 0
///    (g > 0 on [0, end)). The 2-D Pc is log-concave along the line, which proves that for the
///    2-D method; for Nc2D / Nc3D it is not proven, and a feasible dip narrower than the
///    doubling bracket could be missed: status uncertified (the tests check the crossing
///    against a fine scan).
///  * Execution error (execution_error.hpp): the burn's covariance C_dv (RTN at the burn) is
///    mapped to TCA by the linear model's 6x3 map G = [M B(t); M D(t)] of the impulse (position
///    and velocity rows, M the RTN-to-inertial rotation of the manoeuvring object at TCA) and
///    added to that object's inertial 6x6 covariance at TCA: P + G C_dv G^T; then the method's
///    Pc with the burn's mean change applied (states_after_burn). Because C_dv grows with |dv|
///    the burn is scaled along the direction of the plan without error (the free-direction
///    search's, or +- the axis): the first crossing of the ray by detail::first_crossing
///    (execution_error_planner.hpp: scan from s_ref / 64 by 2^(1/4), then Illinois), s_ref
///    the plan's |dv| without error. The direction is not optimised with the error (no
///    multistart over directions as ExecutionErrorPlanner does for the 2-D Pc, each ray costs
///    ~30 evaluations of the method): status uncertified.
/// All plans with a burn are uncertified (feasible, re-evaluated; the method's Pc after the
/// burn is checked <= max_pc and not a jump across it, as plan_pc_method_burn does).

#include <optional>

#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/operational_constraints.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"

namespace cavoid {

/// G C_dv G^T of the file comment [m^2, m^2/s, m^2/s^2]: the inertial 6x6 covariance at TCA of
/// the manoeuvring object's state error from the burn's execution error (zero for dv = 0).
Matrix6d burn_state_covariance_at_tca(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                      double t_before_tca_s, const Vector3d& dv_rtn_mps, const ExecutionError& error);

/// pc_after_burn (pc_method_manoeuvre.hpp) with the burn's execution error added to the
/// manoeuvring object's covariance at TCA. method must be nc2d or nc3d (the 2-D Pc with
/// execution error is pc_with_execution_error, execution_error.hpp): throws
/// cavoid::invalid_argument for pc2d or a bad error.
double pc_after_burn_with_error(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                                double t_before_tca_s, const Vector3d& dv_rtn_mps, const ExecutionError& error,
                                const PcMethodManoeuvreOptions& options = {}, bool* converged = nullptr);

/// The constraints of one Nc2D / Nc3D plan (each optional), of one conjunction or of several
/// (PcMethodSeveralConstraints, pc_method_several_constraints.hpp).
struct PcMethodConstraints {
  /// Trigger (compared with the method's Pc before the burn; several conjunctions: the largest or
  /// aggregate) and blackout windows (several: seconds before the earliest TCA).
  OperationalConstraints operations;
  /// Fixed thrust axis in RTN at the burn (normalised by the planner); none: any direction (several
  /// conjunctions: the 2-D plan's direction).
  std::optional<Vector3d> axis;
  /// The burn's 1-sigma execution error; none(): executed exactly.
  ExecutionError error;
};

/// The least |s| burn along `axis_rtn` (the file comment), without execution error. Throws
/// cavoid::invalid_argument for pc2d (FixedAxisPlanner is exact there), a zero axis or a miss
/// requirement; never for a numerical failure (status failed, with the reason).
PcMethodBurn plan_pc_method_axis_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                                      double t_before_tca_s, const Vector3d& axis_rtn,
                                      const PcMethodManoeuvreOptions& options = {});

/// The plan at t_before_tca_s under `constraints` (the file comment): blackout, not_needed,
/// uncertified (a burn) or failed. With an execution error, pc_after includes it and
/// pc_after_without_error is the method's Pc at the same burn without it. A blackout plan has
/// pc_before and pc_after NaN (not evaluated). Throws cavoid::invalid_argument for pc2d (the
/// 2-D planners, operational_constraints.hpp, do it with a certificate), a miss requirement, a
/// bad axis, error, trigger or blackout.
PcMethodBurn plan_pc_method_constrained_burn(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                             PcMethod method, double t_before_tca_s,
                                             const PcMethodConstraints& constraints,
                                             const PcMethodManoeuvreOptions& options = {});

}  // namespace cavoid
