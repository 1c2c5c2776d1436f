// Universal-variable Kepler propagation and its exact transition matrix; see kepler_stm.hpp.
#include "cavoid/astro/kepler_stm.hpp"

#include <cmath>
#include <string>

#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {
namespace {

using Row6 = Eigen::Matrix<double, 1, 6>;

/// Universal functions U_0 ... U_5 of (chi, alpha): U_n = chi^n c_n(alpha chi^2), c_n the
/// Stumpff functions. Below |z| = 1 by their series (no cancellation), above by the closed forms.
struct Universal {
  double u[6];
};

Universal universal_functions(double chi, double alpha) {
  const double z = alpha * chi * chi;
  double c[6];
  if (std::abs(z) < 1.0) {
    // c_n = sum_k (-z)^k / (n + 2k)!; 12 terms leave < z^12 / 24! ~ 2e-24.
    for (int n = 4; n <= 5; ++n) {
      double term = 1.0, sum = 0.0;
      for (int j = 2; j <= n; ++j) term /= j;  // 1 / n!
      for (int k = 0; k < 12; ++k) {
        sum += term;
        term *= -z / ((n + 2 * k + 1) * (n + 2 * k + 2));
      }
      c[n] = sum;
    }
    c[3] = 1.0 / 6.0 - z * c[5];
    c[2] = 0.5 - z * c[4];
    c[1] = 1.0 - z * c[3];
    c[0] = 1.0 - z * c[2];
  } else {
    const double s = std::sqrt(z);  // z > 1: elliptic (alpha > 0) only in this file
    c[0] = std::cos(s);
    c[1] = std::sin(s) / s;
    c[2] = (1.0 - c[0]) / z;
    c[3] = (1.0 - c[1]) / z;
    c[4] = (0.5 - c[2]) / z;
    c[5] = (1.0 / 6.0 - c[3]) / z;
  }
  Universal out;
  double p = 1.0;
  for (int n = 0; n < 6; ++n) {
    out.u[n] = p * c[n];
    p *= chi;
  }
  return out;
}

struct Setup {
  double r0, sigma0, alpha, sqrt_mu;
};

Setup check(const KeplerState& s, double mu, double dt) {
  for (int i = 0; i < 3; ++i) {
    detail::require_finite("position component [m]", s.r_m(i));
    detail::require_finite("velocity component [m/s]", s.v_mps(i));
  }
  detail::require_finite("dt_s", dt);
  detail::require_positive("mu_m3ps2", mu);
  Setup k;
  k.r0 = s.r_m.norm();
  if (!(k.r0 > 0.0)) throw invalid_argument("position is the origin: Kepler motion is undefined");
  k.sqrt_mu = std::sqrt(mu);
  k.sigma0 = s.r_m.dot(s.v_mps) / k.sqrt_mu;
  k.alpha = 2.0 / k.r0 - s.v_mps.squaredNorm() / mu;
  if (!(k.alpha > 0.0))
    detail::throw_invalid("2/r - v^2/mu [1/m]", k.alpha, "must be > 0: the orbit is not an ellipse (e >= 1)");
  return k;
}

/// Solves sqrt(mu) dt = r0 U1 + sigma0 U2 + U3 for chi. dF/dchi = r lies between the
/// periapsis and apoapsis radii, so chi lies between sqrt(mu) dt / r_a and sqrt(mu) dt / r_p.
double solve_chi(const Setup& k, double dt, double mu) {
  if (dt == 0.0) return 0.0;
  const double target = k.sqrt_mu * dt;
  // e from alpha and h^2 = p mu: p = h^2 / mu; e^2 = 1 - p alpha.
  const double h2 = mu * k.r0 * (2.0 - k.r0 * k.alpha) - mu * k.sigma0 * k.sigma0;  // r0^2 v0^2 - (r0.v0)^2
  const double p = h2 / mu;
  const double e = std::sqrt(std::max(0.0, 1.0 - p * k.alpha));
  const double a = 1.0 / k.alpha;
  const double rp = a * (1.0 - e), ra = a * (1.0 + e);
  double lo = target / ra, hi = target / rp;
  if (lo > hi) std::swap(lo, hi);
  // Widen by a few ulps: the bracket is exact in real arithmetic only.
  lo -= 1e-12 * std::abs(lo) + 1e-300;
  hi += 1e-12 * std::abs(hi) + 1e-300;
  const auto fd = [&](double chi) {
    const Universal u = universal_functions(chi, k.alpha);
    const double f = k.r0 * u.u[1] + k.sigma0 * u.u[2] + u.u[3] - target;
    const double r = k.r0 * u.u[0] + k.sigma0 * u.u[1] + u.u[2];
    return std::pair<double, double>{f, r};
  };
  RootTolerance tol;
  tol.relative_x = RootTolerance::four_ulps;
  tol.absolute_x = 1e-300;
  const RootResult root = safeguarded_newton(fd, lo, hi, k.sqrt_mu * k.alpha * dt, tol);
  if (root.converged() || root.status == RootStatus::not_bracketed) return root.x;
  throw convergence_error(std::string("universal Kepler equation: ") + root_status_name(root.status) +
                          " at chi = " + detail::format_value(root.x));
}

}  // namespace

KeplerState kepler_propagate(const KeplerState& s, double mu, double dt) {
  const Setup k = check(s, mu, dt);
  const double chi = solve_chi(k, dt, mu);
  const Universal u = universal_functions(chi, k.alpha);
  const double r = k.r0 * u.u[0] + k.sigma0 * u.u[1] + u.u[2];
  const double f = 1.0 - u.u[2] / k.r0, g = (k.r0 * u.u[1] + k.sigma0 * u.u[2]) / k.sqrt_mu;
  const double fdot = -k.sqrt_mu * u.u[1] / (r * k.r0), gdot = 1.0 - u.u[2] / r;
  return {f * s.r_m + g * s.v_mps, fdot * s.r_m + gdot * s.v_mps};
}

KeplerStm kepler_stm(const KeplerState& s, double mu, double dt) {
  const Setup k = check(s, mu, dt);
  const double chi = solve_chi(k, dt, mu);
  const Universal uf = universal_functions(chi, k.alpha);
  const double* u = uf.u;
  const double alpha = k.alpha, r0 = k.r0, sigma0 = k.sigma0, smu = k.sqrt_mu;
  const double r = r0 * u[0] + sigma0 * u[1] + u[2];
  const double f = 1.0 - u[2] / r0, g = (r0 * u[1] + sigma0 * u[2]) / smu;
  const double fdot = -smu * u[1] / (r * r0), gdot = 1.0 - u[2] / r;

  // dU_n / dalpha = -(chi U_{n+1} - n U_{n+2}) / 2, n = 0 ... 3.
  const double ua0 = -0.5 * chi * u[1];
  const double ua1 = -0.5 * (chi * u[2] - u[3]);
  const double ua2 = -0.5 * (chi * u[3] - 2.0 * u[4]);
  const double ua3 = -0.5 * (chi * u[4] - 3.0 * u[5]);

  // Gradients of the scalars with respect to (r0, v0).
  Row6 g_r0, g_sigma0, g_alpha;
  g_r0 << s.r_m.transpose() / r0, 0.0, 0.0, 0.0;
  g_sigma0 << s.v_mps.transpose() / smu, s.r_m.transpose() / smu;
  g_alpha << -2.0 * s.r_m.transpose() / (r0 * r0 * r0), -2.0 * s.v_mps.transpose() / (smu * smu);
  // Kepler's equation F = r0 U1 + sigma0 U2 + U3 - sqrt(mu) dt = 0, dF/dchi = r.
  const double f_alpha = r0 * ua1 + sigma0 * ua2 + ua3;
  const Row6 g_chi = -(u[1] * g_r0 + u[2] * g_sigma0 + f_alpha * g_alpha) / r;
  // r = r0 U0 + sigma0 U1 + U2; dr/dchi = -alpha r0 U1 + sigma0 U0 + U1.
  const Row6 g_r = u[0] * g_r0 + u[1] * g_sigma0 + (-alpha * r0 * u[1] + sigma0 * u[0] + u[1]) * g_chi +
                   (r0 * ua0 + sigma0 * ua1 + ua2) * g_alpha;
  const Row6 g_f = -(u[1] * g_chi + ua2 * g_alpha) / r0 + (u[2] / (r0 * r0)) * g_r0;
  const Row6 g_g =
      (u[1] * g_r0 + u[2] * g_sigma0 + (r0 * u[0] + sigma0 * u[1]) * g_chi + (r0 * ua1 + sigma0 * ua2) * g_alpha) / smu;
  const Row6 g_fdot = -smu * ((u[0] * g_chi + ua1 * g_alpha) / (r * r0) - (u[1] / (r * r0)) * (g_r / r + g_r0 / r0));
  const Row6 g_gdot = -(u[1] * g_chi + ua2 * g_alpha) / r + (u[2] / (r * r)) * g_r;

  KeplerStm out;
  out.chi = chi;
  out.state = {f * s.r_m + g * s.v_mps, fdot * s.r_m + gdot * s.v_mps};
  const Matrix3d id = Matrix3d::Identity();
  out.phi.topLeftCorner<3, 3>() = f * id;
  out.phi.topRightCorner<3, 3>() = g * id;
  out.phi.bottomLeftCorner<3, 3>() = fdot * id;
  out.phi.bottomRightCorner<3, 3>() = gdot * id;
  out.phi.topRows<3>() += s.r_m * g_f + s.v_mps * g_g;
  out.phi.bottomRows<3>() += s.r_m * g_fdot + s.v_mps * g_gdot;
  return out;
}

}  // namespace cavoid
