#pragma once
/// @file coulomb.hpp
/// Partially shielded Coulomb interaction of two point-charge spacecraft in a plasma
/// (Wang & Schaub 2009, Eqs. 1-7). SI units: m, s, kg, C, V.
///
/// Relative position r = R2 - R1 points from spacecraft 1 to spacecraft 2. The charge
/// product Q = q1 q2 > 0 repels; the effective gravitational parameter
/// mu = -k_c Q (m1 + m2) / (m1 m2) (Eq. 6) is then negative, and with no shielding the
/// relative motion is Kepler motion with that mu (Eq. 7).

#include <cmath>
#include <limits>

#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace constants {
/// Coulomb constant 1/(4 pi eps0) as used by Wang & Schaub [N m^2 / C^2]. CODATA gives
/// 8.9875517923e9; the paper's 8.99e9 is the default so that its numbers reproduce.
inline constexpr double wang_schaub_coulomb_constant = 8.99e9;
/// CODATA 2018 value of 1/(4 pi eps0) [N m^2 / C^2].
inline constexpr double coulomb_constant_codata = 8.9875517923e9;
/// Debye length meaning "no plasma shielding".
inline constexpr double no_shielding = std::numeric_limits<double>::infinity();
}  // namespace constants

/// Masses of the two craft and the Coulomb constant used for them.
struct ChargedPair {
  double m1_kg;
  double m2_kg;
  double coulomb_constant = constants::wang_schaub_coulomb_constant;

  void validate() const {
    detail::require_positive("m1_kg", m1_kg);
    detail::require_positive("m2_kg", m2_kg);
    detail::require_positive("coulomb_constant", coulomb_constant);
    const double factor = mu_per_charge_product();
    if (!std::isnormal(factor))
      throw invalid_argument("k_c (1/m1 + 1/m2) = " + detail::format_value(factor) + " for m1_kg = " +
                             detail::format_value(m1_kg) + ", m2_kg = " + detail::format_value(m2_kg) +
                             ", coulomb_constant = " + detail::format_value(coulomb_constant) +
                             " is outside double precision: Eq. (6) cannot be evaluated");
  }
  /// k_c (m1 + m2) / (m1 m2) = k_c (1/m1 + 1/m2) [m^3/s^2 per C^2], written so that it
  /// neither overflows nor underflows for masses anywhere in double range.
  double mu_per_charge_product() const { return coulomb_constant * (1.0 / m1_kg + 1.0 / m2_kg); }
  /// Eq. (6): mu [m^3/s^2] for the charge product Q [C^2].
  double mu_from_charge_product(double q_c2) const { return -q_c2 * mu_per_charge_product(); }
  /// Inverse of Eq. (6): Q [C^2] for mu [m^3/s^2].
  double charge_product_from_mu(double mu_m3ps2) const { return -mu_m3ps2 / mu_per_charge_product(); }
};

/// r / lambda beyond which (1 + x) exp(-x) is below the smallest double (exp(-746) = 0):
/// the shielded force is exactly zero there.
inline constexpr double debye_factor_zero_beyond = 746.0;

/// Debye shielding factor of Eqs. (2)-(5): (1 + r/lambda) exp(-r/lambda); 1 for lambda = inf.
/// Correct for every lambda > 0: it is 0 (the force vanishes: straight-line motion) once
/// r/lambda exceeds debye_factor_zero_beyond, including r/lambda = inf for a tiny lambda
/// (where the product (1 + inf) * 0 would be NaN).
template <class Scalar>
Scalar debye_factor(const Scalar& r_m, double debye_length_m) {
  using std::exp;
  if (std::isinf(debye_length_m)) return Scalar(1);
  const Scalar x = r_m / Scalar(debye_length_m);
  if (x > Scalar(debye_factor_zero_beyond)) return Scalar(0);
  return (Scalar(1) + x) * exp(-x);
}

/// debye_factor - 1 without cancellation: (1 + x) expm1(-x) + x for x = r/lambda < 1 (where
/// the factor is close to 1), the factor minus 1 otherwise (where the expm1 form would
/// cancel 1 + x against x and lose everything: for x ~ 1e17 it returned 0, "no shielding").
inline double debye_factor_minus_one(double r_m, double debye_length_m) {
  if (std::isinf(debye_length_m)) return 0.0;
  const double x = r_m / debye_length_m;
  if (x < 1.0) return (1.0 + x) * std::expm1(-x) + x;
  return debye_factor(r_m, debye_length_m) - 1.0;
}

/// Relative acceleration rddot [m/s^2] of Eq. (5) written with mu (Eq. 6):
/// rddot = -mu r / |r|^3 (1 + r/lambda) exp(-r/lambda).
template <class Scalar>
Vector3<Scalar> charged_relative_acceleration(const Vector3<Scalar>& r_m, const Scalar& mu_m3ps2,
                                              double debye_length_m) {
  using std::sqrt;
  const Scalar r2 = r_m.squaredNorm();
  const Scalar r = sqrt(r2);
  return (-mu_m3ps2 * debye_factor(r, debye_length_m) / (r2 * r)) * r_m;
}

/// Coulomb force on spacecraft 1 [N], Eq. (3)/(4a), for charges q1 q2 = Q [C^2]; the force
/// on spacecraft 2 is its negative (Eq. 4b).
template <class Scalar>
Vector3<Scalar> coulomb_force_on_first(const Vector3<Scalar>& r12_m, const Scalar& q_c2, double debye_length_m,
                                       double coulomb_constant = constants::wang_schaub_coulomb_constant) {
  using std::sqrt;
  const Scalar r2 = r12_m.squaredNorm();
  const Scalar r = sqrt(r2);
  return (-Scalar(coulomb_constant) * q_c2 * debye_factor(r, debye_length_m) / (r2 * r)) * r12_m;
}

/// Potential [V] of an isolated conducting sphere of radius R [m] carrying charge q [C]:
/// V = k_c q / R (a sphere much smaller than the Debye length).
inline double sphere_potential_v(double charge_c, double radius_m,
                                 double coulomb_constant = constants::wang_schaub_coulomb_constant) {
  detail::require_finite("charge_c", charge_c);
  detail::require_positive("sphere radius_m", radius_m);
  return coulomb_constant * charge_c / radius_m;
}

/// Magnitude [C] of each charge when the product Q is split equally, |q1| = |q2| = sqrt(|Q|)
/// (same signs for Q > 0, opposite for Q < 0).
inline double equal_split_charge_c(double q_c2) {
  detail::require_finite("charge product Q [C^2]", q_c2);
  return std::sqrt(std::abs(q_c2));
}

}  // namespace cavoid

namespace cavoid {

/// Inertial two-craft equations of motion, Eqs. (4a)-(4b): state [R1, R2, V1, V2] (12)
/// [m, m/s], charge product Q [C^2]; returns its time derivative.
template <class Scalar>
Eigen::Matrix<Scalar, 12, 1> charged_two_body_derivative(const Eigen::Matrix<Scalar, 12, 1>& state, const Scalar& q_c2,
                                                         const ChargedPair& pair, double debye_length_m) {
  const Vector3<Scalar> r12 = state.template segment<3>(3) - state.template segment<3>(0);
  const Vector3<Scalar> force_on_1 = coulomb_force_on_first(r12, q_c2, debye_length_m, pair.coulomb_constant);
  Eigen::Matrix<Scalar, 12, 1> d;
  d.template head<6>() = state.template tail<6>();
  d.template segment<3>(6) = force_on_1 / Scalar(pair.m1_kg);
  d.template segment<3>(9) = -force_on_1 / Scalar(pair.m2_kg);
  return d;
}

}  // namespace cavoid
