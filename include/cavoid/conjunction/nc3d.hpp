#pragma once
/// @file nc3d.hpp
/// The 3-D collision expectation Nc of a conjunction (Hall, "Expected Collision Rates for
/// Tracked Satellites", JSR 58(3) 715-728, 2021, "H21"; NASA CARA's Pc3D_Hall): the collision
/// rate dNc/dt of collision_rate.hpp, with position and velocity uncertainty and two-body
/// curvilinear motion of both objects, integrated over the encounter's time bounds:
///     Nc = \int_{Ta}^{Tb} dNc/dt dt        (H21 Eq. 22)
/// For one isolated conjunction Nc is the collision probability (H21 Sec. II).
///
/// Time bounds (re-derived; see docs/conjunction.md "3-D collision expectation"):
///  1. Coppola's linear-motion bounds (AAS 12-248, Eqs. 12-16) for gamma (default 1e-16);
///  2. clipped to the encounter segment: the maxima of the two-body mean separation
///     |r2(t) - r1(t)| that bracket TCA (or +-half the shorter period when there are none);
///  3. widened towards the segment limits while the rate at an end of the window is above
///     edge_fraction of its peak; then integrated by adaptive Gauss-Kronrod on panels of the
///     sampling grid (CARA integrates its refined grid by the trapezoid rule).

#include <string>
#include <vector>

#include "cavoid/conjunction/collision_rate.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// Coppola's (AAS 12-248) time bounds of a linear encounter, relative to TCA [s].
struct CoppolaBounds {
  double tau0_s = 0.0, tau1_s = 0.0;
};

/// For relative position r [m] and velocity v [m/s] at TCA (object 2 - object 1), their
/// 3x3 combined position covariance [m^2], HBR [m] and gamma in (0, 1): the window outside
/// which the linear-motion Pc accumulates less than ~gamma. Infinite for v = 0.
CoppolaBounds coppola_bounds(const Vector3d& r_m, const Vector3d& v_mps, const Matrix3d& covariance_m2, double hbr_m,
                             double gamma);

enum class Nc3dStatus {
  converged,
  /// The peak-overlap iteration failed (unbound expansion orbit or no convergence) at a
  /// time where the rate is not negligible: nc is a lower estimate, not certified.
  overlap_not_converged,
  /// The time quadrature did not meet its tolerance in its budget.
  quadrature_not_converged,
  /// An object's mean orbit is unbound (no equinoctial elements): nc is not computed (0).
  unbound_orbit,
};

inline const char* nc3d_status_name(Nc3dStatus s) {
  switch (s) {
    case Nc3dStatus::converged:
      return "converged";
    case Nc3dStatus::overlap_not_converged:
      return "overlap_not_converged";
    case Nc3dStatus::quadrature_not_converged:
      return "quadrature_not_converged";
    case Nc3dStatus::unbound_orbit:
      return "unbound_orbit";
  }
  return "unknown";
}

struct Nc3dOptions {
  /// Gravitational parameter of the two-body motion [m^3/s^2] (CARA: EGM-96's 3.986004418e14).
  double mu_m3ps2 = constants::wgs84_earth_mu_m3ps2;
  /// Coppola's gamma for the initial window (CARA's default).
  double gamma = 1e-16;
  /// Relative accuracy of the time integral.
  double relative_tolerance = 1e-6;
  /// Rate samples across the initial window (CARA: 101 ephemeris points).
  int samples = 101;
  /// The window is widened while the rate at an end exceeds this fraction of the peak.
  double edge_fraction = 1e-9;
  PeakOverlapOptions overlap;
  CollisionRateOptions rate;
};

struct Nc3dResult {
  /// Expected number of collisions = Pc for one isolated conjunction; min(1, .) is not applied.
  double nc = 0.0;
  Nc3dStatus status = Nc3dStatus::converged;
  bool converged() const { return status == Nc3dStatus::converged; }
  /// Integration window relative to TCA [s].
  double t_begin_s = 0.0, t_end_s = 0.0;
  /// Coppola's bounds for gamma (before clipping), and the encounter segment limits [s].
  CoppolaBounds coppola;
  double segment_begin_s = 0.0, segment_end_s = 0.0;
  /// Time of the largest rate evaluated, relative to TCA [s], and that rate [1/s].
  double t_peak_s = 0.0;
  double peak_rate_per_s = 0.0;
  /// Rate evaluations (each a peak-overlap iteration and a unit-sphere integral), and how
  /// many of them had a failed peak-overlap iteration (counted as rate 0).
  int rate_evaluations = 0;
  int overlap_failures = 0;
  /// The frame was rotated (x, y, z) -> (y, z, x) because an orbit was within 1e-6 of
  /// retrograde-equatorial (as CARA's RetrogradeReorientation does).
  bool frame_rotated = false;
  /// The rate is still above edge_fraction of its peak at an end of the window, which is then
  /// an end of the encounter segment: the conjunction is not isolated in time (objects in
  /// nearly the same orbit, a rate that lasts the whole orbit) and nc depends on where the
  /// segment is cut. A usage violation of the method; nc is the integral over the window.
  bool window_limited = false;
  /// Estimated absolute error of nc from the quadrature.
  double error_estimate = 0.0;
};

/// Nc for inertial states (x1, x2) [m, m/s] with inertial 6x6 covariances [m^2, m^2/s,
/// m^2/s^2] at TCA and combined hard-body radius hbr_m. Throws cavoid::invalid_argument for
/// non-finite input or hbr_m <= 0.
Nc3dResult nc3d(const Vector6d& x1, const Matrix6d& p1_inertial, const Vector6d& x2, const Matrix6d& p2_inertial,
                double hbr_m, const Nc3dOptions& options = {});

/// The same for a Conjunction (each object's RTN covariance rotated into the inertial frame,
/// position and velocity blocks alike, as CARA does).
Nc3dResult nc3d(const Conjunction& conjunction, double hbr_m, const Nc3dOptions& options = {});

/// An object's 6x6 RTN covariance rotated into the inertial frame of its (r, v): M P M^T with
/// M = diag(R, R), R = rtn_to_inertial(r, v).
Matrix6d covariance_rtn_to_inertial(const ConjunctionObject& object);

/// An object's inertial state at TCA [m, m/s]: (r_m, v_mps), the CDM's frame.
Vector6d inertial_state(const ConjunctionObject& object);

}  // namespace cavoid
