#pragma once
/// @file conic.hpp
/// Kepler motion r'' = -mu r / |r|^3 for either sign of mu: attractive (mu > 0: ellipse,
/// parabola, hyperbola) and repulsive (mu < 0: the far-focus branch of a hyperbola, the
/// relative motion of two like-charged craft, Wang & Schaub Eq. 7). SI units.
///
/// Derivations (re-derived, not copied from the paper):
///  * c = v x h - mu r_hat is conserved for both signs; c . r = h^2 - mu r, so
///    r(f) = h^2 / (mu + |c| cos f) with f measured from c: periapsis along c for both signs.
///  * e = |c| / |mu|; p = h^2 / |mu|. Repulsive motion needs e > 1 (|c| > |mu|).
///  * velocity: v = h_hat x (c + mu r_hat) / h.
///  * anomalies: ellipse tan(f/2) = sqrt((1+e)/(1-e)) tan(E/2), M = E - e sin E;
///    attractive hyperbola tan(f/2) = sqrt((e+1)/(e-1)) tanh(H/2), M = e sinh H - H;
///    repulsive hyperbola, r = a (e cosh H + 1): tan(f/2) = sqrt((e-1)/(e+1)) tanh(H/2),
///    M = e sinh H + H (the paper's Eq. 31 prints the attractive factor);
///    M = n (t - t_p) with n = sqrt(|mu| / |a|^3) (the paper's Eq. 29 prints sqrt(mu/a^3),
///    imaginary for mu < 0, and its Eq. 19 sqrt(mu/a), a speed).
///  * parabola (e = 1 within parabolic_eccentricity_tolerance): Barker's equation.

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

enum class ConicType { ellipse, parabola, attractive_hyperbola, repulsive_hyperbola };

inline const char* conic_type_name(ConicType type) {
  switch (type) {
    case ConicType::ellipse:
      return "ellipse";
    case ConicType::parabola:
      return "parabola";
    case ConicType::attractive_hyperbola:
      return "attractive hyperbola";
    case ConicType::repulsive_hyperbola:
      return "repulsive hyperbola";
  }
  return "unknown";
}

/// |e - 1| below which an attractive orbit is treated as a parabola.
inline constexpr double parabolic_eccentricity_tolerance = 1e-10;
/// e below which an ellipse is treated as a circle (periapsis direction taken along r).
inline constexpr double circular_eccentricity_tolerance = 1e-13;

/// A state on a conic: position [m] and velocity [m/s].
struct KeplerState {
  Vector3d r_m;
  Vector3d v_mps;
};

/// Invariants of the conic through a state.
struct Conic {
  double mu_m3ps2;
  Vector3d h_vec;  ///< r x v [m^2/s]
  double h;        ///< |h| [m^2/s]
  Vector3d c_vec;  ///< v x h - mu r_hat [m^3/s^2]
  double e;        ///< |c| / |mu|
  double p_m;      ///< semi-latus rectum h^2 / |mu|
  double energy;   ///< v^2/2 - mu/r [m^2/s^2]
  double a_m;      ///< -mu / (2 energy): > 0 ellipse and repulsive, < 0 attractive hyperbola, inf parabola
  ConicType type;
  Vector3d p_hat, q_hat;  ///< perifocal axes: towards periapsis, and h_hat x p_hat

  double periapsis_radius_m() const { return h * h / (mu_m3ps2 + c_vec.norm()); }
  /// Ellipses only (throws otherwise).
  double apoapsis_radius_m() const {
    if (type != ConicType::ellipse) throw invalid_argument(std::string("apoapsis of a ") + conic_type_name(type));
    return h * h / (mu_m3ps2 - c_vec.norm());
  }
  /// sqrt(|mu| / |a|^3) [rad/s]; not for parabolas.
  double mean_motion_radps() const { return std::sqrt(std::abs(mu_m3ps2) / std::pow(std::abs(a_m), 3)); }
  /// Radius [m] at true anomaly f [rad]; +inf where f is beyond the asymptotes.
  double radius_at(double f) const {
    const double denominator = mu_m3ps2 + c_vec.norm() * std::cos(f);
    return denominator > 0.0 ? h * h / denominator : std::numeric_limits<double>::infinity();
  }
};

namespace detail {

/// Tolerance of the anomaly solves: four ulps of the anomaly [rad], with an absolute floor
/// of four ulps of 1 rad (the anomalies are O(1) and a root at 0 must still terminate).
inline RootTolerance anomaly_tolerance() {
  RootTolerance tol;
  tol.relative_x = RootTolerance::four_ulps;
  tol.absolute_x = RootTolerance::four_ulps;
  return tol;
}

/// Solves F(x) = target on [lo, hi] for an increasing F (a Kepler equation) by safeguarded
/// Newton (numerics/roots.hpp), starting at the upper end: for the convex anomaly equations
/// used here (x >= 0) Newton from the right then approaches the root monotonically.
/// The brackets below are exact in real arithmetic; when rounding makes an end miss the
/// sign change, that end is the root to rounding and is returned.
template <class F, class DF>
double solve_increasing(F&& f, DF&& df, double target, double lo, double hi) {
  const RootResult r = safeguarded_newton(
      [&](double x) {
        return std::pair<double, double>{f(x) - target, df(x)};
      },
      lo, hi, hi, anomaly_tolerance());
  if (r.converged() || r.status == RootStatus::not_bracketed) return r.x;
  throw convergence_error(std::string("Kepler's equation: safeguarded Newton ended with status ") +
                          root_status_name(r.status) + " at x = " + format_value(r.x) + " (target " +
                          format_value(target) + ")");
}

}  // namespace detail

/// The conic through (r, v) for gravitational parameter mu (either sign, non-zero).
/// Throws cavoid::invalid_argument for r = 0, rectilinear motion (h = 0), mu = 0 or non-finite input.
inline Conic conic_from_state(const KeplerState& s, double mu_m3ps2) {
  for (int i = 0; i < 3; ++i) {
    detail::require_finite("position component [m]", s.r_m(i));
    detail::require_finite("velocity component [m/s]", s.v_mps(i));
  }
  detail::require_finite("mu_m3ps2", mu_m3ps2);
  if (mu_m3ps2 == 0.0) throw invalid_argument("mu_m3ps2 = 0 is invalid: Kepler motion needs mu != 0");
  const double r = s.r_m.norm();
  if (!(r > 0.0)) throw invalid_argument("position is the origin: the conic is undefined");
  Conic k;
  k.mu_m3ps2 = mu_m3ps2;
  k.h_vec = s.r_m.cross(s.v_mps);
  k.h = k.h_vec.norm();
  if (!(k.h > 1e-14 * r * s.v_mps.norm()))
    throw invalid_argument("rectilinear motion (h = " + detail::format_value(k.h) + " m^2/s): no conic plane");
  k.c_vec = s.v_mps.cross(k.h_vec) - mu_m3ps2 * s.r_m / r;
  k.e = k.c_vec.norm() / std::abs(mu_m3ps2);
  k.p_m = k.h * k.h / std::abs(mu_m3ps2);
  k.energy = 0.5 * s.v_mps.squaredNorm() - mu_m3ps2 / r;
  k.a_m = k.energy == 0.0 ? std::numeric_limits<double>::infinity() : -mu_m3ps2 / (2.0 * k.energy);
  if (mu_m3ps2 < 0.0) {
    k.type = ConicType::repulsive_hyperbola;
  } else if (std::abs(k.e - 1.0) <= parabolic_eccentricity_tolerance) {
    k.type = ConicType::parabola;
  } else {
    k.type = k.e < 1.0 ? ConicType::ellipse : ConicType::attractive_hyperbola;
  }
  const Vector3d h_hat = k.h_vec / k.h;
  k.p_hat = (k.type == ConicType::ellipse && k.e < circular_eccentricity_tolerance)
                ? Vector3d(s.r_m / r)
                : Vector3d(k.c_vec / k.c_vec.norm());
  k.q_hat = h_hat.cross(k.p_hat);
  return k;
}

/// True anomaly [rad] of a position on the conic, in (-pi, pi].
inline double true_anomaly(const Conic& k, const Vector3d& r_m) {
  return std::atan2(k.q_hat.dot(r_m), k.p_hat.dot(r_m));
}

/// State at true anomaly f on the conic. Throws if f lies outside the conic's range.
inline KeplerState state_at_true_anomaly(const Conic& k, double f) {
  const double r = k.radius_at(f);
  if (!std::isfinite(r)) detail::throw_invalid("true anomaly f [rad]", f, "lies beyond the hyperbola's asymptotes");
  const Vector3d r_hat = std::cos(f) * k.p_hat + std::sin(f) * k.q_hat;
  const Vector3d h_hat = k.h_vec / k.h;
  // |c| p_hat for the circle limit, where p_hat is a chosen axis and c ~ 0.
  const Vector3d c = k.c_vec.norm() * k.p_hat;
  return {r * r_hat, h_hat.cross(c + k.mu_m3ps2 * r_hat) / k.h};
}

/// Time [s] from periapsis to true anomaly f (negative before periapsis; for an ellipse,
/// within half a period).
inline double time_from_periapsis_s(const Conic& k, double f) {
  if (!std::isfinite(k.radius_at(f))) detail::throw_invalid("true anomaly f [rad]", f, "lies beyond the asymptotes");
  const double e = k.e;
  const double half = std::tan(0.5 * f);
  switch (k.type) {
    case ConicType::ellipse: {
      const double E = 2.0 * std::atan(std::sqrt((1.0 - e) / (1.0 + e)) * half);
      return (E - e * std::sin(E)) / k.mean_motion_radps();
    }
    case ConicType::attractive_hyperbola: {
      const double H = 2.0 * std::atanh(std::sqrt((e - 1.0) / (e + 1.0)) * half);
      return (e * std::sinh(H) - H) / k.mean_motion_radps();
    }
    case ConicType::repulsive_hyperbola: {
      const double H = 2.0 * std::atanh(std::sqrt((e + 1.0) / (e - 1.0)) * half);
      return (e * std::sinh(H) + H) / k.mean_motion_radps();
    }
    case ConicType::parabola: {
      const double q = k.p_m / 2.0;  // periapsis radius
      return std::sqrt(2.0 * q * q * q / k.mu_m3ps2) * (half + half * half * half / 3.0);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// True anomaly [rad] reached t seconds after periapsis (t may be negative).
inline double true_anomaly_at_time(const Conic& k, double t_from_periapsis_s) {
  detail::require_finite("t_from_periapsis_s", t_from_periapsis_s);
  const double e = k.e;
  if (k.type == ConicType::parabola) {
    // Barker: D + D^3/3 = B, solved in closed form.
    const double q = k.p_m / 2.0;
    const double B = t_from_periapsis_s / std::sqrt(2.0 * q * q * q / k.mu_m3ps2);
    // D(B) is odd: solve for |B|, where the cube root has no cancellation.
    const double w = std::cbrt(1.5 * std::abs(B) + std::sqrt(1.0 + 2.25 * B * B));
    return (B < 0.0 ? -2.0 : 2.0) * std::atan(w - 1.0 / w);
  }
  const double M = k.mean_motion_radps() * t_from_periapsis_s;
  const double sign = M < 0.0 ? -1.0 : 1.0;
  const double m = std::abs(M);
  switch (k.type) {
    case ConicType::ellipse: {
      // Reduce to [0, pi] (odd symmetry); one revolution adds 2 pi.
      const double revolutions = std::floor((m + constants::pi) / (2.0 * constants::pi));
      const double m_red = m - 2.0 * constants::pi * revolutions;  // in [-pi, pi)
      const double s2 = m_red < 0.0 ? -1.0 : 1.0;
      const double E = s2 * detail::solve_increasing([e](double x) { return x - e * std::sin(x); },
                                                     [e](double x) { return 1.0 - e * std::cos(x); }, std::abs(m_red),
                                                     0.0, constants::pi);
      const double f = 2.0 * std::atan(std::sqrt((1.0 + e) / (1.0 - e)) * std::tan(0.5 * E));
      return sign * (f + 2.0 * constants::pi * revolutions);
    }
    case ConicType::attractive_hyperbola: {
      // e sinh H - H = M brackets H: (e-1) sinh H <= M and e sinh H >= M.
      const double H = detail::solve_increasing([e](double x) { return e * std::sinh(x) - x; },
                                                [e](double x) { return e * std::cosh(x) - 1.0; }, m, std::asinh(m / e),
                                                std::asinh(m / (e - 1.0)));
      return sign * 2.0 * std::atan(std::sqrt((e + 1.0) / (e - 1.0)) * std::tanh(0.5 * H));
    }
    case ConicType::repulsive_hyperbola: {
      // e sinh H + H = M brackets H: (e+1) sinh H >= M and e sinh H <= M.
      const double H = detail::solve_increasing([e](double x) { return e * std::sinh(x) + x; },
                                                [e](double x) { return e * std::cosh(x) + 1.0; }, m,
                                                std::asinh(m / (e + 1.0)), std::asinh(m / e));
      return sign * 2.0 * std::atan(std::sqrt((e - 1.0) / (e + 1.0)) * std::tanh(0.5 * H));
    }
    case ConicType::parabola:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Propagates a state by dt seconds along its conic (Kepler's equation, no integration).
inline KeplerState propagate_conic(const KeplerState& s, double mu_m3ps2, double dt_s) {
  detail::require_finite("dt_s", dt_s);
  const Conic k = conic_from_state(s, mu_m3ps2);
  const double t0 = time_from_periapsis_s(k, true_anomaly(k, s.r_m));
  return state_at_true_anomaly(k, true_anomaly_at_time(k, t0 + dt_s));
}

}  // namespace cavoid
