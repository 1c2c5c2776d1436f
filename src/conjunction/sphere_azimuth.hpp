#pragma once
// The unit sphere's coordinates for Hall's flux integral (H21 Eqs. 14-20) and the periodic
// trapezoid rule in their azimuth, shared by collision_rate (collision_rate.cpp) and the
// curvilinear 2-D Nc (nc2d.cpp). Private to src/conjunction/.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid::detail {

/// The pole w of the sphere's coordinates (e1, e2 complete the frame), along the sharper
/// feature of the integrand: the kink of nu (about the great circle perpendicular to
/// kink_normal = v_u - B A^-1 r_u, angular width ~ sigma / |kink_normal|) or the Gaussian's
/// peak towards peak_direction = A^-1 r_u (angular width ~ 1 / sqrt(kappa), kappa = R |A^-1
/// r_u|; then at_peak).
struct SpherePole {
  Vector3d w, e1, e2;
  double kappa = 0.0;
  bool at_peak = false;
};

inline SpherePole sphere_pole(const Vector3d& kink_normal, const Vector3d& peak_direction, double r_hbr,
                              const Matrix3d& csp) {
  SpherePole p;
  p.w = kink_normal;
  p.kappa = r_hbr * peak_direction.norm();
  const double sigma_typical = std::sqrt(std::max(0.0, csp.trace() / 3.0));
  const double kink_width = p.w.norm() > 0.0 ? sigma_typical / p.w.norm() : std::numeric_limits<double>::infinity();
  p.at_peak = p.kappa > 1.0 && 1.0 / std::sqrt(p.kappa) < kink_width;
  if (p.at_peak) p.w = peak_direction;
  if (!(p.w.norm() > 0.0)) p.w = Vector3d::UnitZ();
  p.w.normalize();
  p.e1 = std::abs(p.w.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  p.e1 = (p.e1 - p.e1.dot(p.w) * p.w).normalized();
  p.e2 = p.w.cross(p.e1);
  return p;
}

/// The azimuth integral of f(r_hat) at cos(theta) = u by the periodic trapezoid rule, doubled
/// from 16 points until two levels agree to `tol` relative (clears `converged` at 4096
/// points without).
template <class Integrand>
double azimuth_trapezoid(const Integrand& f, const SpherePole& p, double u, double tol, bool& converged) {
  constexpr double two_pi = 2.0 * constants::pi;
  const double s = std::sqrt(std::max(0.0, 1.0 - u * u));
  auto at = [&](double phi) { return f(u * p.w + s * (std::cos(phi) * p.e1 + std::sin(phi) * p.e2)); };
  int n = 16;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += at(two_pi * k / n);
  double value = two_pi * sum / n;
  while (true) {
    double added = 0.0;
    for (int k = 0; k < n; ++k) added += at(two_pi * (k + 0.5) / n);
    sum += added;
    n *= 2;
    const double refined = two_pi * sum / n;
    const bool settled = std::abs(refined - value) <= tol * std::abs(refined);
    value = refined;
    if (settled || refined == 0.0) break;
    if (n >= 4096) {
      converged = false;
      break;
    }
  }
  return value;
}

}  // namespace cavoid::detail
