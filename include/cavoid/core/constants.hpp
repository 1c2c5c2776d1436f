#pragma once
/// @file constants.hpp
/// Physical constants, SI units. Values that come from the Gavigan (2013) memo say so.

#include <cstddef>

namespace cavoid::constants {

/// pi to double precision (M_PI is not standard C++).
inline constexpr double pi = 3.14159265358979323846;

/// Earth's gravitational parameter [m^3/s^2], WGS-84 / EGM-96 (NIMA TR8350.2, 3rd ed.):
/// the value for real orbits and conjunction data. cavoid's default.
inline constexpr double wgs84_earth_mu_m3ps2 = 3.986004418e14;

/// The Gavigan (2013) memo's value, 3.986004356e5 km^3/s^2 (Annex A): 8th digit off
/// WGS-84. Used only to reproduce the memo (gavigan_cases.hpp, cavoid-sweep's default).
inline constexpr double gavigan_memo_earth_mu_m3ps2 = 3.986004356e14;

/// Earth equatorial radius [m] (WGS-84), used to turn altitudes into semi-major axes.
inline constexpr double earth_equatorial_radius_m = 6378137.0;

/// Earth polar radius [m] (WGS-84, b = a (1 - f)): a geocentric distance below it is inside
/// the Earth at every latitude.
inline constexpr double earth_polar_radius_m = 6356752.314245;

/// Standard gravity used by the memo to convert specific impulse to exhaust velocity,
/// Eq. (2): v_e = I_sp g_0 with g_0 = 9.81 m/s^2 (Annex A), not the exact 9.80665.
inline constexpr double memo_g0_mps2 = 9.81;

/// Speed of light in vacuum [m/s] (SI, exact). An impulse at or above it is refused: the
/// burn is too close to TCA for Newtonian (let alone linearised) dynamics.
inline constexpr double speed_of_light_mps = 299792458.0;

/// The one limit on how much work one call or run may ask for: at most this many rows
/// written by a CLI run, burn times in a sweep or scan, or grid intervals of a window
/// search. At about 200 bytes a CSV row that is 2 GB of output; a typo (--step-s 0.0026)
/// is refused before any work instead of running for hours.
inline constexpr std::size_t max_rows = 10'000'000;

}  // namespace cavoid::constants
