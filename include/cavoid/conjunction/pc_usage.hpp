#pragma once
/// @file pc_usage.hpp
/// Usage checks of the 2-D (short-encounter) Pc from the full 6x6 covariances: whether the
/// assumptions behind pc_2d (rectilinear relative motion, constant position covariance, an
/// encounter short against the orbit and centred on TCA) hold for a conjunction. CARA's
/// UsageViolationPc2D (Hall, Baars & Casali, AAS 23-398, 2023) is the reference; the method
/// is re-derived here and documented with its thresholds in docs/conjunction.md.
///
/// Derivation. In the small-HBR limit the collision rate through the hard-body disk is
/// pi R^2 |rhodot(t)| N(rho(t); 0, A(t)), with N the trivariate normal density of the relative
/// position, so the expected number of collisions is
///   Nc ~ pi R^2 (2 pi)^(-3/2) int |rhodot| exp(-Q(t) / 2) dt,  Q(t) = rho^T A^-1 rho + ln det A.
/// Near its minimum Q(t) ~ Q(T) + (t - T)^2 / sigma_T^2, so Nc ~ pi R^2 (2 pi)^-1 |rhodot(T)|
/// sigma_T exp(-Q(T) / 2). For rectilinear motion (rho = r0 + v t, A = A0: the 2-D Pc's model)
/// T_RL = -r0^T A0^-1 v / (v^T A0^-1 v) and sigma_RL^2 = 1 / (v^T A0^-1 v). For curvilinear
/// motion, rho(t) follows both objects' two-body orbits and A(t) = G1 P1 G1^T + G2 P2 G2^T with
/// P_i each object's covariance in equinoctial elements (astro/equinoctial_state.hpp) and G_i(t) =
/// d r_i(t) / d elements_i(0) (the elements are constant but the mean longitude, which advances
/// by n t, n depending on a). The ratio of the two Nc gives the log correction factor
///   L = ln(sigma_CL / sigma_RL) + ln(v_CL / v_RL) + (Q_RL(T_RL) - Q_CL(T_CL)) / 2,
/// an estimate of ln(Nc2D / Pc2D) that needs neither integral.
///
/// Indicators and flags (thresholds: CARA's PcMultiStep defaults, except inaccurate):
///  * npd_object1, npd_object2, npd_relative: the 3x3 position covariance of object 1, 2, or
///    their sum (inertial) has an eigenvalue <= 0 (the 2-D Pc clips it);
///  * extended: the encounter's duration T_b - T_a, T_a,b = T_CL -+ sqrt(2) erfcinv(gamma) sigma_CL
///    (gamma = 1e-16), over the shorter orbital period, > 0.02;
///  * offset: max(|T_a|, |T_b|) over the shorter period > 0.01;
///  * inaccurate: 1 - exp(-|L|) > 0.05 (the 2-D Pc off by more than about 5 %). CARA's default
///    is 0.02 (its recommended range 0.01 to 0.10); cavoid's L evaluates Q on the nominal
///    two-body paths, not at CARA's peak-overlap points, and comes out 3.7 % for CARA's
///    000044628... where CARA's own Nc2D / Pc2D is 0.9997, so 0.05 is used;
///  * curvilinear_unconverged: the curvilinear minimum of Q was not found (an unbound orbit, a
///    non-convex Q: counted as a violation, as CARA does).

#include <string>
#include <vector>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/constants.hpp"

namespace cavoid {

struct Pc2dUsageOptions {
  double extended_cutoff = 0.02;
  double offset_cutoff = 0.01;
  double inaccurate_cutoff = 0.05;
  /// Probability left outside the encounter bounds.
  double gamma = 1e-16;
  double mu_m3ps2 = constants::wgs84_earth_mu_m3ps2;
};

struct Pc2dUsage {
  bool npd_object1 = false, npd_object2 = false, npd_relative = false;
  /// Indicators (dimensionless, see pc_usage.hpp) and whether each exceeds its cutoff.
  double extended = 0.0, offset = 0.0, inaccurate = 0.0;
  bool extended_flag = false, offset_flag = false, inaccurate_flag = false;
  bool curvilinear_converged = false;
  /// ln(Nc2D / Pc2D) estimated in the small-HBR limit.
  double log_correction = 0.0;
  /// Rectilinear and curvilinear time of the peak collision rate [s from TCA] and its spread [s].
  double t_rectilinear_s = 0.0, sigma_rectilinear_s = 0.0;
  double t_curvilinear_s = 0.0, sigma_curvilinear_s = 0.0;
  /// Encounter bounds [s from TCA] and the shorter orbital period [s].
  double t_start_s = 0.0, t_end_s = 0.0, period_min_s = 0.0;

  /// The violated checks' names in the order npd_object1, npd_object2, npd_relative, extended,
  /// offset, inaccurate, curvilinear_unconverged.
  std::vector<std::string> flags() const;
  /// flags() joined by ';' ("" when the 2-D Pc may be used).
  std::string flag_list() const;
  bool any() const { return !flags().empty(); }
};

/// The usage checks for a conjunction and combined hard-body radius hbr_m [m]. Throws
/// cavoid::invalid_argument for what encounter_geometry rejects or hbr_m <= 0.
Pc2dUsage pc_2d_usage(const Conjunction& conjunction, double hbr_m, const Pc2dUsageOptions& options = {});

}  // namespace cavoid
