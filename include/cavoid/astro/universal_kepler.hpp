#pragma once
/// @file universal_kepler.hpp
/// Two-body propagation of one state by Kepler's equation in universal variables (Battin
/// 1999, Sec. 4.5; Vallado, Alg. 8): one formula for ellipses, parabolas and hyperbolas,
/// attractive mu > 0 only, SI units. Built for inner loops (the Monte Carlo Pc propagates
/// every trial with it): construction stores the invariants of the state, state_at(dt) solves
/// the universal Kepler equation by Newton from the previous solution.
///
/// Derivation (re-derived). With alpha = 2 / r0 - v0^2 / mu (1/a; 0 for a parabola), the
/// universal anomaly chi, d chi / dt = sqrt(mu) / r, and the Stumpff functions
/// C(z) = (1 - cos sqrt z) / z, S(z) = (sqrt z - sin sqrt z) / z^(3/2) (continued to z < 0 by
/// cosh/sinh, both analytic at z = 0), z = alpha chi^2, the time since the epoch is
///   sqrt(mu) dt = sigma0 chi^2 C + (1 - alpha r0) chi^3 S + r0 chi,   sigma0 = r0 . v0 / sqrt(mu),
/// whose chi-derivative is the radius r(chi) = chi^2 C + sigma0 chi (1 - z S) + r0 (1 - z C) > 0,
/// so the equation is increasing in chi and Newton converges from any start on the convex side.
/// Lagrange coefficients: f = 1 - chi^2 C / r0, g = dt - chi^3 S / sqrt(mu),
/// fdot = sqrt(mu) chi (z S - 1) / (r r0), gdot = 1 - chi^2 C / r.

#include <cmath>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// Stumpff functions C(z) and S(z) (universal_kepler.hpp), by series near z = 0.
inline void stumpff(double z, double& c, double& s) {
  if (std::abs(z) < 1e-3) {
    // Series: C = 1/2 - z/24 + z^2/720 - z^3/40320, S = 1/6 - z/120 + z^2/5040 - z^3/362880;
    // the next terms are below 1e-3^4 / 3.6e6 ~ 3e-19 relative.
    c = 0.5 - z * (1.0 / 24.0 - z * (1.0 / 720.0 - z / 40320.0));
    s = 1.0 / 6.0 - z * (1.0 / 120.0 - z * (1.0 / 5040.0 - z / 362880.0));
  } else if (z > 0.0) {
    const double q = std::sqrt(z);
    c = (1.0 - std::cos(q)) / z;
    s = (q - std::sin(q)) / (z * q);
  } else {
    const double q = std::sqrt(-z);
    c = (std::cosh(q) - 1.0) / (-z);
    s = (std::sinh(q) - q) / (-z * q);
  }
}

/// A state [m], [m/s] at its epoch, propagated by two-body motion about mu [m^3/s^2] > 0.
class UniversalKepler {
 public:
  /// No checks here (inner loop): r0 must be non-zero and finite, mu > 0.
  UniversalKepler(const Vector3d& r0_m, const Vector3d& v0_mps, double mu_m3ps2)
      : r0_(r0_m), v0_(v0_mps), mu_(mu_m3ps2), sqrt_mu_(std::sqrt(mu_m3ps2)) {
    r0n_ = r0_.norm();
    sigma0_ = r0_.dot(v0_) / sqrt_mu_;
    alpha_ = 2.0 / r0n_ - v0_.squaredNorm() / mu_;
  }

  /// Position [m] and velocity [m/s] dt [s] after (or before, dt < 0) the epoch. Returns
  /// false if Newton did not reach |d chi| <= 1e-13 |chi| (+ 1e-13 sqrt(m)) in 50 steps.
  bool state_at(double dt_s, Vector3d& r_m, Vector3d& v_mps) {
    // Start: the previous chi scaled to the new time when there was one, else the
    // near-epoch estimate chi ~ sqrt(mu) dt / r0 (exact to first order in dt).
    double chi = (last_dt_ != 0.0) ? last_chi_ * (dt_s / last_dt_) : sqrt_mu_ * dt_s / r0n_;
    const double target = sqrt_mu_ * dt_s;
    double c = 0.5, s = 1.0 / 6.0, r = r0n_;
    bool converged = false;
    for (int it = 0; it < 50; ++it) {
      const double chi2 = chi * chi, z = alpha_ * chi2;
      stumpff(z, c, s);
      const double t_of_chi = sigma0_ * chi2 * c + (1.0 - alpha_ * r0n_) * chi2 * chi * s + r0n_ * chi;
      r = chi2 * c + sigma0_ * chi * (1.0 - z * s) + r0n_ * (1.0 - z * c);
      const double step = (t_of_chi - target) / r;
      chi -= step;
      if (std::abs(step) <= 1e-13 * (std::abs(chi) + 1.0)) {
        converged = true;
        break;
      }
    }
    const double chi2 = chi * chi, z = alpha_ * chi2;
    stumpff(z, c, s);
    r = chi2 * c + sigma0_ * chi * (1.0 - z * s) + r0n_ * (1.0 - z * c);
    const double f = 1.0 - chi2 * c / r0n_;
    const double g = dt_s - chi2 * chi * s / sqrt_mu_;
    const double fdot = sqrt_mu_ * chi * (z * s - 1.0) / (r * r0n_);
    const double gdot = 1.0 - chi2 * c / r;
    r_m = f * r0_ + g * v0_;
    v_mps = fdot * r0_ + gdot * v0_;
    last_chi_ = chi;
    last_dt_ = dt_s;
    return converged;
  }

  /// 1 / a [1/m] (> 0 ellipse, 0 parabola, < 0 hyperbola).
  double alpha_per_m() const { return alpha_; }
  /// Periapsis radius [m]: p / (1 + e) with p = h^2 / mu, for every conic.
  double periapsis_radius_m() const {
    const double h2 = r0_.cross(v0_).squaredNorm();
    const double p = h2 / mu_;
    const double e2 = std::max(0.0, 1.0 - p * alpha_);  // e^2 = 1 - p / a
    return p / (1.0 + std::sqrt(e2));
  }

 private:
  Vector3d r0_, v0_;
  double mu_, sqrt_mu_;
  double r0n_ = 0.0, sigma0_ = 0.0, alpha_ = 0.0;
  double last_chi_ = 0.0, last_dt_ = 0.0;
};

}  // namespace cavoid
