#pragma once
/// @file equinoctial_state.hpp
/// Equinoctial orbital elements (Broucke & Cefola 1972; Vallado, "Fundamentals of
/// Astrodynamics", Sec. 2.4 and Alg. 9-10 re-derived) for bound two-body orbits, SI units:
/// (a [m], af, ag, chi, psi, lambda [rad]) with the retrograde factor fr = +1 for prograde
/// (h_z >= 0) and -1 for retrograde orbits, so that neither an equatorial nor a retrograde
/// equatorial orbit is singular. Used to sample a state's uncertainty as Gaussian in elements
/// (the curvilinear covariance of Hall's Nc methods) rather than in Cartesian coordinates.
///
///  * frame: with D = 1 + chi^2 + psi^2, f = (1 - chi^2 + psi^2, 2 chi psi, -2 fr chi) / D,
///    g = (2 fr chi psi, (1 + chi^2 - psi^2) fr, 2 psi) / D, w = (2 chi, -2 psi, (1 - chi^2 - psi^2) fr) / D;
///    from w = h / |h|: chi = w_x / (1 + fr w_z), psi = -w_y / (1 + fr w_z);
///  * af, ag: the eccentricity vector's components on f and g;
///  * lambda = F + ag cos F - af sin F (F the eccentric longitude), the mean longitude.

#include <cmath>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct EquinoctialFrame {
  Vector3d f, g, w;
};

inline EquinoctialFrame equinoctial_frame(double chi, double psi, double fr) {
  const double d = 1.0 + chi * chi + psi * psi;
  EquinoctialFrame e;
  e.f = Vector3d(1.0 - chi * chi + psi * psi, 2.0 * chi * psi, -2.0 * fr * chi) / d;
  e.g = Vector3d(2.0 * fr * chi * psi, (1.0 + chi * chi - psi * psi) * fr, 2.0 * psi) / d;
  e.w = Vector3d(2.0 * chi, -2.0 * psi, (1.0 - chi * chi - psi * psi) * fr) / d;
  return e;
}

/// Elements (a, af, ag, chi, psi, lambda) of the bound orbit through (r, v); fr = +1 or -1.
/// No checks (the caller guarantees an ellipse: 2 / r - v^2 / mu > 0, r x v != 0).
inline Vector6d equinoctial_from_cartesian(const Vector3d& r, const Vector3d& v, double mu, double fr) {
  const Vector3d h = r.cross(v);
  const Vector3d w = h / h.norm();
  const double chi = w.x() / (1.0 + fr * w.z()), psi = -w.y() / (1.0 + fr * w.z());
  const EquinoctialFrame fr_axes = equinoctial_frame(chi, psi, fr);
  const double rn = r.norm();
  const double a = 1.0 / (2.0 / rn - v.squaredNorm() / mu);
  const Vector3d e = v.cross(h) / mu - r / rn;
  const double af = e.dot(fr_axes.f), ag = e.dot(fr_axes.g);
  const double x = r.dot(fr_axes.f), y = r.dot(fr_axes.g);
  const double root = std::sqrt(1.0 - af * af - ag * ag), b = 1.0 / (1.0 + root);
  const double sin_f = ag + ((1.0 - ag * ag * b) * y - ag * af * b * x) / (a * root);
  const double cos_f = af + ((1.0 - af * af * b) * x - af * ag * b * y) / (a * root);
  const double big_f = std::atan2(sin_f, cos_f);
  Vector6d out;
  out << a, af, ag, chi, psi, big_f + ag * std::cos(big_f) - af * std::sin(big_f);
  return out;
}

/// Position [m] and velocity [m/s] from elements (a, af, ag, chi, psi, lambda). Solves
/// lambda = F + ag cos F - af sin F by Newton; returns false if it did not converge (or the
/// elements are not an ellipse: a <= 0 or af^2 + ag^2 >= 1).
inline bool cartesian_from_equinoctial(const Vector6d& el, double mu, double fr, Vector3d& r, Vector3d& v) {
  const double a = el(0), af = el(1), ag = el(2), lambda = el(5);
  const double e2 = af * af + ag * ag;
  if (!(a > 0.0) || !(e2 < 1.0)) return false;
  // Start one fixed-point step in: F = lambda - ag cos F + af sin F at F = lambda.
  double big_f = lambda - ag * std::cos(lambda) + af * std::sin(lambda);
  bool converged = false;
  for (int it = 0; it < 50; ++it) {
    const double c = std::cos(big_f), s = std::sin(big_f);
    const double step = (big_f + ag * c - af * s - lambda) / (1.0 - ag * s - af * c);
    big_f -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(big_f))) {
      converged = true;
      break;
    }
  }
  const double c = std::cos(big_f), s = std::sin(big_f);
  const double root = std::sqrt(1.0 - e2), b = 1.0 / (1.0 + root);
  const double x = a * ((1.0 - ag * ag * b) * c + af * ag * b * s - af);
  const double y = a * ((1.0 - af * af * b) * s + af * ag * b * c - ag);
  const double rn = a * (1.0 - af * c - ag * s);
  const double n = std::sqrt(mu / (a * a * a));
  const double xdot = n * a * a / rn * (af * ag * b * c - (1.0 - ag * ag * b) * s);
  const double ydot = n * a * a / rn * ((1.0 - af * af * b) * c - af * ag * b * s);
  const EquinoctialFrame axes = equinoctial_frame(el(3), el(4), fr);
  r = x * axes.f + y * axes.g;
  v = xdot * axes.f + ydot * axes.g;
  return converged;
}

}  // namespace cavoid

namespace cavoid {

/// d(elements) / d(state) at (r, v) by central differences (steps 1e-6 of |r| and |v|; the
/// elements are smooth there, truncation ~1e-12 relative), the mean longitude's difference
/// wrapped to (-pi, pi]. Columns: x, y, z, vx, vy, vz.
inline Matrix6d equinoctial_jacobian(const Vector3d& r, const Vector3d& v, double mu, double fr) {
  Vector6d x;
  x << r, v;
  Matrix6d jac;
  for (int j = 0; j < 6; ++j) {
    const double step = 1e-6 * (j < 3 ? r.norm() : v.norm());
    Vector6d plus = x, minus = x;
    plus(j) += step;
    minus(j) -= step;
    Vector6d diff = equinoctial_from_cartesian(plus.head<3>(), plus.tail<3>(), mu, fr) -
                    equinoctial_from_cartesian(minus.head<3>(), minus.tail<3>(), mu, fr);
    diff(5) = std::remainder(diff(5), 2.0 * 3.14159265358979323846);
    jac.col(j) = diff / (2.0 * step);
  }
  return jac;
}

/// d(position) / d(elements) at the elements el (central differences, steps 1e-7 of a for a,
/// 1e-7 for the others).
inline Eigen::Matrix<double, 3, 6> position_jacobian_equinoctial(const Vector6d& el, double mu, double fr) {
  Eigen::Matrix<double, 3, 6> jac;
  for (int j = 0; j < 6; ++j) {
    const double step = j == 0 ? 1e-7 * el(0) : 1e-7;
    Vector6d plus = el, minus = el;
    plus(j) += step;
    minus(j) -= step;
    Vector3d rp = Vector3d::Zero(), rm = Vector3d::Zero(), v = Vector3d::Zero();
    cartesian_from_equinoctial(plus, mu, fr, rp, v);
    cartesian_from_equinoctial(minus, mu, fr, rm, v);
    jac.col(j) = (rp - rm) / (2.0 * step);
  }
  return jac;
}

}  // namespace cavoid
