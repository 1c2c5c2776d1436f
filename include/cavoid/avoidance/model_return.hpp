#pragma once
/// @file model_return.hpp
/// The two-impulse return to the nominal trajectory under the kepler / j2 dynamics
/// (docs/dynamics.md): from the manoeuvred state at the CDM's TCA (the
/// avoidance burn propagated nonlinearly, BurnVerifier), burns t_1 and t_2 seconds after TCA
/// after which the object is back on its nominal trajectory (the one through the CDM's TCA
/// state), under the same gravity (point mass, or point mass + J2).
///
/// Times: the linear two-impulse cost of the deviation d = x - x_nominal at TCA with the
/// model's transition matrix about the nominal trajectory (ReferenceTrajectory, forward from
/// TCA: Phi(tau, 0) from the 6x6 variational equations), with
///   y = Phi(t_2, 0) d,  Phi(t_2, t_1) = Phi(t_2, 0) Phi(t_1, 0)^-1
///   (Phi^-1 = [D^T, -B^T; -C^T, A^T] for the symplectic Phi = [A, B; C, D]),
///   dv_1 = -Phi_rv(t_2, t_1)^-1 y_r,  dv_2 = -(y_v + Phi_vv(t_2, t_1) dv_1),
/// the CW return's algebra (restitution.hpp) with the real map. |dv_1| + |dv_2| is scored on the
/// (t_1, t_2) grid of optimise_return (ReturnSearchOptions: spacing <= period /
/// grid_points_per_period of the osculating period at TCA) and refined by BOBYQA within one grid
/// step of the best grid point: global to the grid's resolution, as optimise_return.
/// Burns: at those times dv_1 is corrected by Newton on the nonlinear position error at t_2
/// (the deviation from the nominal integrated with the full nonlinear gravity difference, as
/// BurnVerifier does before TCA; Jacobian Phi_rv(t_2, t_1)) until
/// |r(t_2) - r_nominal(t_2)| <= position_tolerance_m, and dv_2 = v_nominal(t_2) - v(t_2^-), so
/// the state after t_2 is the nominal one to that tolerance (and the integrator's).

#include <string>

#include "cavoid/astro/gravity.hpp"
#include "cavoid/avoidance/plan_status.hpp"
#include "cavoid/avoidance/restitution.hpp"

namespace cavoid {

struct ModelReturnOptions {
  ReturnSearchOptions search{};
  PropagationOptions propagation{};
  /// Node spacing of the nominal trajectory's stored transition matrices [s].
  double node_step_s = 30.0;
  /// Of the deviation from the nominal (CVODE on the 6-vector of position [m] and velocity
  /// [m/s] differences), as VerificationOptions.
  double deviation_relative_tolerance = 1e-9;
  double deviation_absolute_tolerance_m = 1e-9;
  /// Accepted |r(t_2) - r_nominal(t_2)| of the nonlinear propagation [m].
  double position_tolerance_m = 1e-3;
  int max_newton_iterations = 10;
  /// Throws cavoid::invalid_argument naming the first bad setting.
  void validate() const;
};

/// The return under the nonlinear dynamics. status ok: the Newton correction met
/// position_tolerance_m; uncertified: it did not (message says by how much); failed: no grid
/// point was a usable transfer. manoeuvre: t_1, t_2 after TCA [s]; dv_1, dv_2 [m/s] in the
/// manoeuvring object's own RTN frame at each burn (from its state just before the burn);
/// dv_total_mps = |dv_1| + |dv_2|.
struct ModelReturn : TwoImpulseReturn {
  /// The linear model's |dv_1| + |dv_2| at the chosen times (before the Newton correction).
  double linear_total_mps = 0.0;
  /// |r(t_2) - r_nominal(t_2)| of the nonlinear propagation with the final dv_1 [m].
  double arrival_position_error_m = 0.0;
  int newton_iterations = 0;
};

class ModelReturnPlanner {
 public:
  /// The nominal trajectory through `nominal_at_tca` (the CDM's TCA state of the manoeuvring
  /// object) under g, its transition matrices stored over the window. Throws
  /// cavoid::invalid_argument for a bad window or options, an unbound orbit, or a window needing
  /// more than search.max_grid_intervals.
  ModelReturnPlanner(const GravityModel& g, const KeplerState& nominal_at_tca, const ReturnWindow& window,
                     const ModelReturnOptions& options = {});

  /// The return from `manoeuvred_at_tca` (same frame and time as nominal_at_tca). A state equal
  /// to the nominal one returns zero burns at the window's ends. Never throws for a numerical
  /// failure (status failed or uncertified and the message say why).
  ModelReturn plan(const KeplerState& manoeuvred_at_tca) const;

  int grid_intervals() const { return intervals_; }

 private:
  GravityModel gravity_;
  KeplerState nominal_;
  ReturnWindow window_;
  ModelReturnOptions options_;
  ReferenceTrajectory reference_;
  int intervals_ = 0;
  std::vector<Matrix6d> phi_;  ///< Phi(t_k, 0) at the grid times t_k = start + k h
};

}  // namespace cavoid
