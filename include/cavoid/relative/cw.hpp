#pragma once
/// @file cw.hpp
/// Clohessy-Wiltshire (Hill) relative motion about a circular reference orbit.
///
/// Frame (the memo's, Section 2.1): x radial (away from the central body), y in-track
/// (along the reference velocity), z cross-track (along the orbit normal), origin at the
/// reference point. State ordering [x, y, z, xdot, ydot, zdot], SI units (m, m/s).
/// Equations of motion: xddot = 3 n^2 x + 2 n ydot, yddot = -2 n xdot, zddot = -n^2 z.

#include <cmath>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

namespace detail {
/// 1 - cos(theta) without the cancellation of the direct form at small theta.
template <class Scalar>
Scalar one_minus_cos(const Scalar& theta) {
  using std::sin;
  const Scalar half_sin = sin(theta / Scalar(2));
  return Scalar(2) * half_sin * half_sin;
}
}  // namespace detail

/// Position-from-position block Phi_rr(t) of the CW state-transition matrix, memo Eq. (1).
/// @param n mean motion [rad/s] (> 0); @param t elapsed time [s] (any sign).
template <class Scalar>
Matrix3<Scalar> cw_phi_rr(const Scalar& n, const Scalar& t) {
  using std::cos;
  using std::sin;
  const Scalar theta = n * t;
  const Scalar s = sin(theta);
  const Scalar c = cos(theta);
  Matrix3<Scalar> m = Matrix3<Scalar>::Zero();
  m(0, 0) = Scalar(1) + Scalar(3) * detail::one_minus_cos(theta);  // 4 - 3 cos
  m(1, 0) = Scalar(6) * (s - theta);
  m(1, 1) = Scalar(1);
  m(2, 2) = c;
  return m;
}

/// Position-from-velocity block Phi_rv(t) [s]: r(t) = Phi_rv(t) v0 for r0 = 0, memo Eq. (1).
template <class Scalar>
Matrix3<Scalar> cw_phi_rv(const Scalar& n, const Scalar& t) {
  using std::sin;
  const Scalar theta = n * t;
  const Scalar s = sin(theta);
  const Scalar omc = detail::one_minus_cos(theta);
  Matrix3<Scalar> m = Matrix3<Scalar>::Zero();
  m(0, 0) = s / n;
  m(0, 1) = Scalar(2) * omc / n;
  m(1, 0) = -Scalar(2) * omc / n;
  m(1, 1) = (Scalar(4) * s - Scalar(3) * theta) / n;
  m(2, 2) = s / n;
  return m;
}

/// Velocity-from-position block Phi_vr(t) [1/s] = d Phi_rr / dt.
template <class Scalar>
Matrix3<Scalar> cw_phi_vr(const Scalar& n, const Scalar& t) {
  using std::sin;
  const Scalar theta = n * t;
  const Scalar s = sin(theta);
  Matrix3<Scalar> m = Matrix3<Scalar>::Zero();
  m(0, 0) = Scalar(3) * n * s;
  m(1, 0) = -Scalar(6) * n * detail::one_minus_cos(theta);
  m(2, 2) = -n * s;
  return m;
}

/// Velocity-from-velocity block Phi_vv(t) (dimensionless) = d Phi_rv / dt.
template <class Scalar>
Matrix3<Scalar> cw_phi_vv(const Scalar& n, const Scalar& t) {
  using std::cos;
  using std::sin;
  const Scalar theta = n * t;
  const Scalar s = sin(theta);
  const Scalar c = cos(theta);
  Matrix3<Scalar> m = Matrix3<Scalar>::Zero();
  m(0, 0) = c;
  m(0, 1) = Scalar(2) * s;
  m(1, 0) = -Scalar(2) * s;
  m(1, 1) = Scalar(1) - Scalar(4) * detail::one_minus_cos(theta);  // 4 cos - 3
  m(2, 2) = c;
  return m;
}

/// The full 6x6 CW state-transition matrix Phi(t): x(t) = Phi(t) x(0).
/// Group property: Phi(a + b) = Phi(a) Phi(b), Phi(0) = I, Phi(-t) = Phi(t)^-1.
template <class Scalar>
Matrix6<Scalar> cw_stm(const Scalar& n, const Scalar& t) {
  Matrix6<Scalar> phi;
  phi.template block<3, 3>(0, 0) = cw_phi_rr(n, t);
  phi.template block<3, 3>(0, 3) = cw_phi_rv(n, t);
  phi.template block<3, 3>(3, 0) = cw_phi_vr(n, t);
  phi.template block<3, 3>(3, 3) = cw_phi_vv(n, t);
  return phi;
}

/// Propagates a CW state [m, m/s] by t seconds.
template <class Scalar>
Vector6<Scalar> cw_propagate(const Vector6<Scalar>& state, const Scalar& n, const Scalar& t) {
  return cw_stm(n, t) * state;
}

/// Right-hand side of the CW equations: d/dt [r, v] for state [r, v].
template <class Scalar>
Vector6<Scalar> cw_derivative(const Vector6<Scalar>& state, const Scalar& n) {
  Vector6<Scalar> d;
  d.template head<3>() = state.template tail<3>();
  d(3) = Scalar(3) * n * n * state(0) + Scalar(2) * n * state(4);
  d(4) = -Scalar(2) * n * state(3);
  d(5) = -n * n * state(2);
  return d;
}

}  // namespace cavoid
