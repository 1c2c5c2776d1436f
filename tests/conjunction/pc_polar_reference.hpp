#pragma once
// An independent reference for the 2-D Pc, built differently from pc_2d.cpp: in whitened
// coordinates u = L^-1 (x - m) (C = L L^T) about the density's mean, the density is the
// standard normal and the disk an ellipse; in polar coordinates (r, phi) about the mean the
// radial integral is closed-form, int r exp(-r^2 / 2) dr = exp(-r1^2/2) - exp(-r2^2/2), between
// the ray's entry and exit distances r1 < r2 (r1 = 0 when the mean is inside the disk). The
// angular integral is composite Gauss-Legendre on pieces placed geometrically around the
// integrand's peak, in log space. No erf, no normal-interval series, no Gauss-Kronrod.

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "conjunction/pc_reference.hpp"

namespace cavoid::test {

/// ln Pc for the disk of radius hbr at the origin and x ~ N(miss, cov) (cov positive definite).
inline double polar_log_pc(const Vector2d& miss, const Matrix2d& cov, double hbr) {
  // Cholesky by hand (cov may be badly scaled: 1e-12 .. 1e20 m^2).
  const double l00 = std::sqrt(cov(0, 0)), l10 = cov(1, 0) / l00;
  const double l11 = std::sqrt(cov(1, 1) - l10 * l10);
  Matrix2d l;
  l << l00, 0, l10, l11;
  const double mnorm = miss.norm();
  // Along u = r d: |m + r L d|^2 = R^2  <=>  A r^2 + 2 B r + C = 0.
  const double c_term = (mnorm - hbr) * (mnorm + hbr);
  const bool inside = c_term < 0.0;
  std::vector<double> gx, gw;
  gauss_legendre(20, gx, gw);
  constexpr double minus_inf = -std::numeric_limits<double>::infinity();

  // B^2 - A C = R^2 |Ld|^2 - (m x Ld)^2 (Lagrange's identity), factored: the direct form
  // cancels to eps B^2 / disc (5e-7 relative for a 479 km miss of a 10 m disk).
  const auto discriminant = [=](const Vector2d& ld) {
    const double ra = hbr * ld.norm(), cross = std::abs(miss(0) * ld(1) - miss(1) * ld(0));
    return (ra - cross) * (ra + cross);
  };
  // The angular integrand, ln of the radial integral, at direction phi (inside: -expm1(-r2^2/2)).
  std::function<double(double)> log_integrand;
  double lo = 0.0, hi = 0.0;  // the angular range in the integration variable
  std::function<double(double)> jacobian = [](double) { return 1.0; };
  if (inside) {
    log_integrand = [=](double phi) {
      const Vector2d ld = l * Vector2d(std::cos(phi), std::sin(phi));
      const double a = ld.squaredNorm(), b = miss.dot(ld);
      const double r2 = (-b + std::sqrt(discriminant(ld))) / a;  // c_term < 0: one positive root
      return std::log(-std::expm1(-0.5 * r2 * r2));
    };
    lo = -constants::pi, hi = constants::pi;
  } else {
    // The directions that meet the disk: d^T Q d >= 0 with Q = L^T m m^T L - C L^T L, and
    // B < 0. Q is indefinite (eigenvalues q1 > 0 > q2); in its eigenframe the cone is
    // |psi| <= psi0 = atan(sqrt(q1 / -q2)) about the eigenvector e1 pointing towards the disk.
    const Vector2d ltm = l.transpose() * miss;
    const Matrix2d q = ltm * ltm.transpose() - c_term * (l.transpose() * l);
    const Eigen::SelfAdjointEigenSolver<Matrix2d> eig(q);
    const double q1 = eig.eigenvalues()(1), q2 = eig.eigenvalues()(0);
    Vector2d e1 = eig.eigenvectors().col(1), e2 = eig.eigenvectors().col(0);
    if (e1.dot(ltm) > 0.0) e1 = -e1;  // B = m . L d < 0 towards the disk
    const double psi0 = std::atan(std::sqrt(q1 / -q2));
    // psi = psi0 sin(t): removes the square-root behaviour of r2 - r1 at the cone's edges.
    log_integrand = [=](double t) {
      const double psi = psi0 * std::sin(t);
      const Vector2d d = std::cos(psi) * e1 + std::sin(psi) * e2;
      const Vector2d ld = l * d;
      const double a = ld.squaredNorm(), b = miss.dot(ld);
      const double disc = discriminant(ld);
      if (!(disc > 0.0) || !(b < 0.0)) return minus_inf;
      const double s = std::sqrt(disc);
      const double r1 = c_term / (-b + s), r2 = (-b + s) / a;  // stable roots
      // exp(-r1^2/2) - exp(-r2^2/2) = exp(-r1^2/2) (1 - exp(-(r2 - r1)(r2 + r1)/2)), r2 - r1 = 2 s / a
      return -0.5 * r1 * r1 + std::log(-std::expm1(-0.5 * (2.0 * s / a) * (r2 + r1))) + std::log(psi0 * std::cos(t));
    };
    lo = -constants::pi / 2, hi = constants::pi / 2;
  }
  (void)jacobian;
  // The peak: a dense scan, then golden section in the best cell.
  const int scan = 4096;
  double best = lo, best_v = minus_inf;
  for (int i = 0; i <= scan; ++i) {
    const double p = lo + (hi - lo) * i / scan;
    const double v = log_integrand(p);
    if (v > best_v) best_v = v, best = p;
  }
  double a = std::max(lo, best - (hi - lo) / scan), b = std::min(hi, best + (hi - lo) / scan);
  for (int it = 0; it < 200 && b - a > 1e-16; ++it) {
    const double m1 = a + 0.381966 * (b - a), m2 = b - 0.381966 * (b - a);
    if (log_integrand(m1) < log_integrand(m2)) {
      a = m1;
    } else {
      b = m2;
    }
  }
  const double peak = 0.5 * (a + b);
  const double scale = std::max(log_integrand(peak), best_v);
  // Pieces at peak -+ 1e-13 (2^k - 1), each 4 panels of 20-point Gauss-Legendre.
  // Plus 512 uniform panels: an elongated whitened ellipse has sharp features away from the peak.
  std::vector<double> cuts{lo, hi, peak};
  for (int i = 1; i < 512; ++i) cuts.push_back(lo + (hi - lo) * i / 512);
  for (double w = 1e-13; w < hi - lo; w *= 2) {
    if (peak - w > lo) cuts.push_back(peak - w);
    if (peak + w < hi) cuts.push_back(peak + w);
  }
  std::sort(cuts.begin(), cuts.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    for (int p = 0; p < 4; ++p) {
      const double x0 = cuts[i] + (cuts[i + 1] - cuts[i]) * p / 4, x1 = cuts[i] + (cuts[i + 1] - cuts[i]) * (p + 1) / 4;
      for (int k = 0; k < 20; ++k) {
        const double x = 0.5 * (x0 + x1) + 0.5 * (x1 - x0) * gx[k];
        const double v = log_integrand(x);
        if (v > minus_inf) sum += 0.5 * (x1 - x0) * gw[k] * std::exp(v - scale);
      }
    }
  }
  return scale + std::log(sum) - std::log(2.0 * constants::pi);
}

}  // namespace cavoid::test
