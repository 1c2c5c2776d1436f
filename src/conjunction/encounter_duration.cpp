// Coppola's encounter time bounds; see encounter_duration.hpp.
#include "cavoid/conjunction/encounter_duration.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

double erfc_inverse(double y) {
  if (!(y > 0.0 && y < 2.0)) detail::throw_invalid("erfc_inverse argument", y, "must be in (0, 2)");
  if (y > 1.0) return -erfc_inverse(2.0 - y);
  // Start from the tail asymptote erfc(x) ~ exp(-x^2) / (x sqrt(pi)), then Newton on
  // ln erfc(x) = ln y (well scaled in the far tail): d/dx ln erfc = -2 exp(-x^2) / (sqrt(pi) erfc).
  double x = y > 0.5 ? (1.0 - y) * 0.886 : std::sqrt(-std::log(y));
  for (int it = 0; it < 100; ++it) {
    const double e = std::erfc(x);
    const double step = (std::log(e) - std::log(y)) / (-2.0 * std::exp(-x * x) / (std::sqrt(constants::pi) * e));
    x -= step;
    if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(x))) break;
  }
  return x;
}

double orbital_period_s(const Vector3d& r_m, const Vector3d& v_mps, double mu_m3ps2) {
  const double alpha = 2.0 / r_m.norm() - v_mps.squaredNorm() / mu_m3ps2;
  if (!(alpha > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 * constants::pi * std::sqrt(1.0 / (alpha * alpha * alpha * mu_m3ps2));
}

EncounterTimeBounds encounter_time_bounds(const Vector3d& r_m, const Vector3d& v_mps, const Matrix3d& a_m2,
                                          double hbr_m, double gamma) {
  for (int i = 0; i < 3; ++i) {
    detail::require_finite("relative position [m]", r_m(i));
    detail::require_finite("relative velocity [m/s]", v_mps(i));
  }
  for (int i = 0; i < 9; ++i) detail::require_finite("relative position covariance [m^2]", a_m2(i));
  detail::require_positive("hard-body radius [m]", hbr_m);
  if (!(gamma > 0.0 && gamma < 1.0)) detail::throw_invalid("encounter gamma", gamma, "must be in (0, 1)");
  EncounterTimeBounds out;
  const double speed = v_mps.norm();
  if (!(speed > 0.0)) {
    out.tau0_s = -std::numeric_limits<double>::infinity();
    out.tau1_s = std::numeric_limits<double>::infinity();
    out.sigma_along_m = std::sqrt(std::max(0.0, a_m2.trace()));
    return out;
  }
  const Vector3d x_hat = v_mps / speed;
  Vector3d y_hat = r_m - x_hat.dot(r_m) * x_hat;
  if (!(y_hat.norm() > 1e-12 * std::max(1.0, r_m.norm()))) {
    // Zero miss in the plane: any in-plane axis (the bounds do not depend on it then).
    y_hat = std::abs(x_hat.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    y_hat -= x_hat.dot(y_hat) * x_hat;
  }
  y_hat.normalize();
  const Vector3d z_hat = x_hat.cross(y_hat);
  Matrix3d rot;
  rot.row(0) = x_hat.transpose();
  rot.row(1) = y_hat.transpose();
  rot.row(2) = z_hat.transpose();
  const Matrix3d sym = 0.5 * (a_m2 + a_m2.transpose());
  const Matrix3d a = rot * sym * rot.transpose();
  const Vector3d m = rot * r_m;
  Eigen::Matrix2d p = a.bottomRightCorner<2, 2>();
  // Clip the plane block as the 2-D Pc does, so that b exists for a degenerate covariance.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(p);
  const double clip = (1e-4 * hbr_m) * (1e-4 * hbr_m);
  const Eigen::Vector2d lam = eig.eigenvalues().cwiseMax(clip);
  p = eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::Vector2d w = a.block<2, 1>(1, 0);
  const Eigen::Vector2d b = p.ldlt().solve(w);
  const double sigma2 = std::max(0.0, a(0, 0) - b.dot(w));
  out.sigma_along_m = std::sqrt(sigma2);
  const double q0 = b.dot(m.tail<2>());
  const double reach = hbr_m * std::sqrt(1.0 + b.squaredNorm());
  const double spread = std::sqrt(2.0) * erfc_inverse(gamma) * out.sigma_along_m;
  out.tau0_s = (q0 - reach - spread) / speed;
  out.tau1_s = (q0 + reach + spread) / speed;
  return out;
}

}  // namespace cavoid
