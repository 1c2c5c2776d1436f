#pragma once
/// @file circular_orbit.hpp
/// The circular reference orbit about which Clohessy-Wiltshire relative motion is written.

#include <cmath>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// A circular reference orbit: semi-major axis [m] and central-body gravitational parameter
/// [m^3/s^2] (default WGS-84 Earth; the memo's cases use gavigan_cases.hpp's value).
struct CircularOrbit {
  double semi_major_axis_m;
  double mu_m3ps2 = constants::wgs84_earth_mu_m3ps2;

  /// Mean motion n = sqrt(mu / a^3) [rad/s], the memo's omega in Eq. (1).
  double mean_motion_radps() const {
    return std::sqrt(mu_m3ps2 / (semi_major_axis_m * semi_major_axis_m * semi_major_axis_m));
  }

  /// Orbital period 2 pi / n [s].
  double period_s() const { return 2.0 * constants::pi / mean_motion_radps(); }

  /// Throws cavoid::invalid_argument if a or mu is not finite and positive.
  void validate() const {
    detail::require_positive("semi_major_axis_m", semi_major_axis_m);
    detail::require_positive("mu_m3ps2", mu_m3ps2);
  }

  /// Circular orbit at an altitude [m] above a spherical body of the given radius [m].
  static CircularOrbit from_altitude(double altitude_m, double body_radius_m = constants::earth_equatorial_radius_m,
                                     double mu_m3ps2 = constants::wgs84_earth_mu_m3ps2) {
    detail::require_positive("altitude_m", altitude_m);
    detail::require_positive("body_radius_m", body_radius_m);
    CircularOrbit orbit{body_radius_m + altitude_m, mu_m3ps2};
    orbit.validate();
    return orbit;
  }
};

}  // namespace cavoid
