#pragma once
/// @file cw_validity.hpp
/// Where the circular (Clohessy-Wiltshire) model may stand for an eccentric orbit: an
/// eccentricity limit derived from the model's error in the along-track drift that a burn
/// causes, which is what sizes a collision-avoidance burn hours before TCA.
///
/// Derivation (two-body, small impulse dv along the transverse direction T at true anomaly
/// nu_b; TCA at true anomaly nu). Energy: da = 2 a^2 (v . dv) / mu, so da = 2 a^2 v_T(nu_b)
/// dv / mu, against the CW model's (circular orbit of the same vis-viva a, speed n a)
/// da_cw = 2 dv / n. The mean motion changes by dn = -3/2 n da / a; after t the mean anomaly
/// lags by dM = dn t (the secular drift), which moves the object along its velocity by
/// (dr/dM) dM = (v(nu) / n) dM, against CW's a dM_cw along T. Per unit CW drift the true
/// displacement is therefore k(nu_b) u(nu), with, in the (R, T) axes of the TCA point,
///   k(nu_b) = v_T(nu_b) / (n a) = (1 + e cos nu_b) / sqrt(1 - e^2),
///   u(nu)   = v(nu) / (n a)     = (e sin nu, 1 + e cos nu) / sqrt(1 - e^2):
/// the flight-path angle (radial part e sin nu) tilts the drift and the speed stretches it.
/// The model's relative error in the miss change per unit drift is
///   epsilon(e) = max over nu_b, nu of |k(nu_b) u(nu) - (0, 1)|,
/// which is 2 e / (1 - e) (burn and TCA at periapsis) and 2 e to first order.
/// The CW model is used only where epsilon(e) <= cw_drift_error_fraction (10%: the burn
/// displaces the object by the planned amount to within a tenth), i.e. e <= f / (2 + f).
/// The periodic (non-secular) terms and J2 are outside this bound; dynamics models that
/// represent eccentric orbits exactly (Kepler, J2) do not need the limit.

#include <cmath>
#include <string>

#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// The tolerated relative error of the CW model in the miss change per unit along-track drift.
inline constexpr double cw_drift_error_fraction = 0.1;

/// epsilon(e) of the file comment, by maximising over both anomalies on a grid (the maximum
/// over k is at an end of its range: |k u - t| is convex in k). Throws invalid_argument
/// unless 0 <= e < 1.
inline double cw_drift_error(double eccentricity) {
  if (!(eccentricity >= 0.0 && eccentricity < 1.0))
    detail::throw_invalid("eccentricity", eccentricity, "must be in [0, 1) (a bound orbit)");
  const double e = eccentricity, s = std::sqrt(1.0 - e * e);
  double worst = 0.0;
  constexpr int steps = 3600;
  for (const double k : {(1.0 - e) / s, (1.0 + e) / s}) {
    for (int i = 0; i <= steps; ++i) {
      const double nu = 2.0 * 3.14159265358979323846 * i / steps;
      const double r = k * e * std::sin(nu) / s, t = k * (1.0 + e * std::cos(nu)) / s - 1.0;
      worst = std::max(worst, std::hypot(r, t));
    }
  }
  return worst;
}

/// The largest eccentricity for the CW model: epsilon(e) = 2 e / (1 - e) = f at e = f / (2 + f)
/// (0.0476 for f = 0.1).
inline constexpr double cw_max_eccentricity = cw_drift_error_fraction / (2.0 + cw_drift_error_fraction);

/// Eccentricity of the two-body orbit of (r [m], v [m/s]) about mu [m^3/s^2].
inline double orbit_eccentricity(const Vector3d& r_m, const Vector3d& v_mps, double mu_m3ps2) {
  const double r = r_m.norm();
  const Vector3d e = ((v_mps.squaredNorm() - mu_m3ps2 / r) * r_m - r_m.dot(v_mps) * v_mps) / mu_m3ps2;
  return e.norm();
}

/// Throws cavoid::invalid_argument, naming `which` (e.g. "object 1 of event.cdm") and the
/// eccentricity, when the CW model is to plan a burn for an orbit above cw_max_eccentricity.
inline void require_cw_model_valid(const Vector3d& r_m, const Vector3d& v_mps, double mu_m3ps2,
                                   const std::string& which) {
  const double e = orbit_eccentricity(r_m, v_mps, mu_m3ps2);
  if (!(e <= cw_max_eccentricity))
    detail::throw_invalid(which + " orbit eccentricity", e,
                          "must be <= " + detail::format_value(cw_max_eccentricity) +
                              " for the circular (CW) model: its drift error 2e/(1-e) would exceed 10% "
                              "(docs/conjunction.md, relative/cw_validity.hpp)");
}

}  // namespace cavoid
