#pragma once
// Independent references for the 2-D Pc used by the tests: a brute iterated Gauss-Legendre
// quadrature of the bivariate normal density itself (no erf, no series), in log space, and a
// fixed-seed Monte Carlo estimate.

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/constants.hpp"

namespace cavoid::test {

/// Gauss-Legendre nodes and weights on [-1, 1] by Newton on P_n (Golub-Welsch not needed for n <= 64).
inline void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(constants::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

/// Splits [lo, hi] at centre + k * scale for the given multiples (clipped), for peaked
/// integrands; when the centre is outside, also at geometric distances from the nearer end
/// scaled by the decay length scale^2 / distance there.
inline std::vector<double> panel_cuts(double lo, double hi, double centre, double scale) {
  std::vector<double> cuts{lo, hi};
  for (double k : {-40.0, -20.0, -10.0, -6.0, -3.0, -1.5, -0.5, 0.0, 0.5, 1.5, 3.0, 6.0, 10.0, 20.0, 40.0}) {
    const double c = centre + k * scale;
    if (c > lo && c < hi) cuts.push_back(c);
  }
  if (centre <= lo || centre >= hi) {
    const double end = centre <= lo ? lo : hi, inward = centre <= lo ? 1.0 : -1.0;
    const double decay = scale * scale / std::abs(centre - end);
    for (double k = 0.125; k < 1e6; k *= 2) {
      const double c = end + inward * k * decay;
      if (c > lo && c < hi) cuts.push_back(c);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

/// ln Pc by brute iterated quadrature: x = R sin(theta) outer, y in [-h, h] inner, both
/// composite Gauss-Legendre (`points` per panel, `split` sub-panels between cuts placed at the
/// density's peak +- multiples of sigma), density exp'd relative to the largest node value.
inline double brute_log_pc(const Vector2d& miss, const Matrix2d& cov, double hbr, int points = 20, int split = 4) {
  const Matrix2d inv = cov.inverse();
  const double log_norm = std::log(2.0 * constants::pi * std::sqrt(cov.determinant()));
  std::vector<double> gx, gw;
  gauss_legendre(points, gx, gw);
  // Conditional mean and spread of y given x, for the inner cuts; marginal of x for the outer.
  const double sx = std::sqrt(cov(0, 0)), sy_cond = std::sqrt(1.0 / inv(1, 1));
  std::vector<double> logs;
  std::vector<double> outer = panel_cuts(-hbr, hbr, miss(0), sx);
  for (double& c : outer) c = std::asin(std::clamp(c / hbr, -1.0, 1.0));
  for (std::size_t i = 0; i + 1 < outer.size(); ++i) {
    for (int s = 0; s < split; ++s) {
      const double lo = outer[i] + (outer[i + 1] - outer[i]) * s / split;
      const double hi = outer[i] + (outer[i + 1] - outer[i]) * (s + 1) / split;
      for (int p = 0; p < points; ++p) {
        const double theta = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[p];
        const double x = hbr * std::sin(theta), h = hbr * std::cos(theta);
        const double log_outer_w = std::log(0.5 * (hi - lo) * gw[p] * h);
        // y | x ~ N(my + cov01/cov00 (x - mx), ...): cut the inner range around it.
        const double y_centre = miss(1) - inv(0, 1) / inv(1, 1) * (x - miss(0));
        const std::vector<double> inner = panel_cuts(-h, h, y_centre, sy_cond);
        for (std::size_t j = 0; j + 1 < inner.size(); ++j) {
          for (int t = 0; t < split; ++t) {
            const double a = inner[j] + (inner[j + 1] - inner[j]) * t / split;
            const double b = inner[j] + (inner[j + 1] - inner[j]) * (t + 1) / split;
            for (int q = 0; q < points; ++q) {
              const double y = 0.5 * (a + b) + 0.5 * (b - a) * gx[q];
              const Vector2d d(x - miss(0), y - miss(1));
              logs.push_back(log_outer_w + std::log(0.5 * (b - a) * gw[q]) - 0.5 * d.dot(inv * d) - log_norm);
            }
          }
        }
      }
    }
  }
  const double peak = *std::max_element(logs.begin(), logs.end());
  double sum = 0.0;
  for (double l : logs) sum += std::exp(l - peak);
  return peak + std::log(sum);
}

/// Fraction of `samples` draws of N(miss, cov) inside the disk (fixed seed).
inline double monte_carlo_pc(const Vector2d& miss, const Matrix2d& cov, double hbr, long samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const Matrix2d l = cov.llt().matrixL();
  long hits = 0;
  for (long i = 0; i < samples; ++i) {
    const Vector2d x = miss + l * Vector2d(normal(rng), normal(rng));
    if (x.squaredNorm() <= hbr * hbr) ++hits;
  }
  return static_cast<double>(hits) / static_cast<double>(samples);
}

/// A 2x2 covariance with standard deviations s1, s2 along axes rotated by angle_rad.
inline Matrix2d rotated_covariance(double s1, double s2, double angle_rad) {
  Matrix2d r;
  r << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  return r * Vector2d(s1 * s1, s2 * s2).asDiagonal() * r.transpose();
}

}  // namespace cavoid::test
