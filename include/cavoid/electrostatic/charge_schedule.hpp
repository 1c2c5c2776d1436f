#pragma once
/// @file charge_schedule.hpp
/// Wang & Schaub (2009) three-phase repel-attract-repel charge schedule: two craft that
/// would pass closer than r_s switch their charge product so that the relative path is
/// three patched conics, symmetric about the axis OD (through craft 1, perpendicular to
/// the initial relative velocity), with closest approach gamma r_s and the original exit
/// velocity. SI units; charge products in C^2 (the CSV reports uC^2 = 1e-12 C^2).
///
/// Phase I (repulsive, mu_I < 0) from the trigger point A (separation r_o) for t_B;
/// Phase II (attractive, mu_II > 0) for t_II, symmetric about D, its periapsis (or
/// apoapsis); Phase III = Phase I mirrored (mu_III = mu_I, t_III = t_B), ending at E.

#include <string>

#include "cavoid/astro/conic.hpp"
#include "cavoid/electrostatic/coulomb.hpp"

namespace cavoid {

/// Inertial states of both craft [m, m/s].
struct TwoCraftState {
  Vector3d r1_m, v1_mps, r2_m, v2_mps;
  /// Relative state of craft 2 with respect to craft 1.
  KeplerState relative() const { return {r2_m - r1_m, v2_mps - v1_mps}; }
};

/// Where the Phase II symmetry point D lies: its periapsis (the paper's preferred, shorter
/// path), its apoapsis (longer, conservative), or a circular Phase II (analytic, mu_I fixed
/// by the geometry; Eqs. 24-27).
enum class ScheduleBranch { periapsis, apoapsis, circular };

const char* branch_name(ScheduleBranch branch);

/// The largest |mu_I| / |mu_I,c| plan_three_phase accepts (an invalid_argument beyond).
/// The property test covers ratios up to 1e4 over random geometries; the paper's
/// mu_I = -100 case of Eq. (65) (4.7e4) is tested on its own; near 1e6, t_B falls to ~1e-7
/// of t_p,I and the root of r_p,II = gamma r_s drowns in rounding. The schedule has long
/// converged to its strong-Phase-I limit by then.
inline constexpr double max_mu_I_over_mu_I_c = 1e5;

struct ScheduleRequest {
  /// Trigger separation r_o [m]: the schedule starts when the free drift reaches it.
  double r_o_m = 15.0;
  /// Safety distance r_s [m] and factor gamma >= 1: closest approach gamma r_s (Eq. 13).
  double r_s_m = 7.0;
  double gamma = 1.0;
  /// Phase I parameter mu_I < 0 [m^3/s^2]; ignored by the circular branch.
  double mu_I_m3ps2 = -0.01;
  ScheduleBranch branch = ScheduleBranch::periapsis;
  /// The t_B search stops when |r_p,II - gamma r_s| <= relative_tolerance gamma r_s, or when
  /// its bracket on t_B has shrunk to a few ulps (double precision can do no better; the
  /// residual, at most 1e-6 gamma r_s and in practice ~1e-11, is then reported in
  /// ChargeSchedule::residual_m). Relative to the geometry, so
  /// that metres and kilometres, |mu_I| of 1e-4 or 1e4, converge alike. The default,
  /// 1e-11, is 7e-11 m for the paper's r_s = 7 m.
  double relative_tolerance = 1e-11;

  void validate() const;
};

struct ChargeSchedule {
  ScheduleBranch branch;
  /// Time from the given initial state to A [s] (free drift).
  double t_A_s;
  /// Phase durations [s], Phase I starting at A.
  double t_B_s, t_II_s, t_III_s;
  double mu_I_m3ps2, mu_II_m3ps2, mu_III_m3ps2;
  /// Charge products [C^2], Eq. (6).
  double Q_I_c2, Q_II_c2, Q_III_c2;
  /// Radius at D [m]: periapsis (periapsis and circular branches) or apoapsis of Phase II.
  double r_D_m;
  /// Closest approach of the unshielded trajectory [m] (Theorem 1).
  double r_min_ideal_m;
  /// Angles AOD and BOD [rad], and the Phase I periapsis time from A [s].
  double angle_AOD_rad, angle_BOD_rad, t_periapsis_I_s;
  /// States at the switch points (relative, [m, m/s]); E is where charges turn off.
  KeplerState at_A, at_B, at_C, at_E;
  /// Conic-propagated check of symmetry: | |r_E| - r_o | [m] and angle of v_E from v_A [rad].
  double exit_radius_error_m, exit_direction_error_rad;
  /// Root-finder iterations and final |r_p,II - gamma r_s| [m] (0 for the circular branch).
  int iterations;
  double residual_m;

  /// The charge costs of Eq. (66) [C^2], the one definition in cavoid (the CSV's J1_uC2,
  /// J2_uC2), written for three independent phases so that they also cover a re-targeted
  /// schedule whose Phase III differs from Phase I (debye_compensation.hpp):
  ///  * J1, the peak charge product: max(|Q_I|, |Q_II|, |Q_III|);
  ///  * J2, the time average of |Q| over the charged flight from A to E:
  ///    (t_B |Q_I| + t_II |Q_II| + t_III |Q_III|) / (t_B + t_II + t_III).
  /// For a planned schedule (Q_III = Q_I > 0, t_III = t_B) they are the paper's
  /// J1 = max(Q_I, |Q_II|) and J2 = (2 t_B Q_I + t_II |Q_II|) / (2 t_B + t_II).
  double J1_c2() const;
  double J2_c2() const;
};

/// Plans the schedule.
/// Throws cavoid::invalid_argument, naming the value, for bad input: masses or distances
/// not positive or not finite, gamma r_s >= r_o, gamma < 1, mu_I >= 0, |mu_I| above
/// max_mu_I_over_mu_I_c |mu_I,c|, an initial separation not outside r_o.
/// Throws cavoid::no_solution, saying which condition fails with its numbers, for valid
/// input without a schedule: a drift that never reaches r_o or passes at d >= gamma r_s
/// (no collision to avoid), |mu_I| below the minimum |mu_I,c| that keeps r_p,I >= gamma r_s
/// (Eq. 24), no root of r_p,II = gamma r_s on the branch's admissible t_B range.
/// Throws cavoid::convergence_error if the t_B search does not reach its tolerance.
ChargeSchedule plan_three_phase(const TwoCraftState& initial, const ChargedPair& pair, const ScheduleRequest& request);

/// Geometry of the free drift: time to A [s], state at A, impact parameter d [m].
struct TriggerPoint {
  double t_A_s;
  KeplerState at_A;
  double impact_parameter_m;
};
/// Throws cavoid::no_solution if the drift never reaches r_o, cavoid::invalid_argument if
/// the state is not finite or already inside r_o.
TriggerPoint find_trigger_point(const KeplerState& relative, double r_o_m);

/// Eq. (24) re-derived (r_p,I = rho with rho = gamma r_s): the circular-transition mu_I,c
/// [m^3/s^2] for the state at A; |mu_I| must be at least |mu_I,c|. In the Eq. (52) frame it
/// reduces to Eq. (53): mu_I,c = r_o v0^2 (d^2 - rho^2) / (2 rho (r_o - rho)).
double circular_mu_I(const KeplerState& at_A, double rho_m);

/// Theorem 3, corrected: |mu_I,c| > mu_II,c if and only if d < d* = r_s sqrt(r_o / (3 r_o - 2 r_s))
/// (the paper prints mu_I,c > |mu_II,c|, never true for mu_I,c < 0). Units of r_s and r_o.
double critical_impact_parameter_m(double r_o_m, double r_s_m);

/// Eq. (61): lower bound of Q_I [C^2] (circular transition, gamma = 1).
double minimum_phase_I_charge_product_c2(const ChargedPair& pair, double r_o_m, double r_s_m, double d_m,
                                         double v0_mps);

/// Eq. (63) corrected: the largest approach speed [m/s] that Q_I,max [C^2] can turn,
/// v0 = sqrt(2 Q k_c (m1 + m2) r_s (r_o - r_s) / (m1 m2 r_o (r_s^2 - d^2))).
double maximum_relative_speed_mps(const ChargedPair& pair, double q_max_c2, double r_o_m, double r_s_m, double d_m);

}  // namespace cavoid
