#pragma once
/// @file pc_2d.hpp
/// Two-dimensional (short-term encounter) probability of collision: the integral of the
/// Gaussian density of the relative position over the hard-body disk in the encounter plane
/// (Foster 1992; Chan 2008, Ch. 2), computed to a stated relative accuracy for every geometry.
///
/// Method. In the eigenframe of the 2x2 encounter-plane covariance (sigma_x >= sigma_y) the
/// inner integral over y of the disk chord [-h, h], h = sqrt(R^2 - x^2), is a difference of
/// normal CDFs, Phi(b) - Phi(a); the outer integral is over x = R sin(theta) (which removes the
/// square-root end singularity: dx = h dtheta). The outer integrand g(theta) = h (Phi(b) -
/// Phi(a)) phi_x, continued to theta in [pi/2, 3 pi/2] by the same formula (h < 0 reverses the
/// chord and the sign of Phi(b) - Phi(a) together), is analytic and 2 pi-periodic with
/// g(pi - theta) = g(theta), so the integral over [-pi/2, pi/2] is half the integral over a
/// whole period and the trapezoid rule with zero end values converges geometrically. It is
/// used (nodes doubling from a spacing that resolves the narrowest feature, sigma_y /
/// sqrt(R max(R, |m|)), until two successive sums agree to the tolerance) whenever that
/// needs at most max_trapezoid_nodes nodes. Otherwise (and whenever it does not settle)
/// Gauss-Kronrod G10-K21 (numerics/quadrature.hpp) integrates pieces placed around the
/// integrand's peak: g is unimodal in theta (the x-marginal of the density restricted to the
/// disk is log-concave), its peak theta* is found by golden section, and break points at
/// theta* -+ w (2^k - 1), w the narrowest feature, resolve a peak of any width at any
/// position (HBR >> sigma: a spike of width sigma / R; a far miss: a narrow bump at the
/// disk's edge); the piece with the largest error is bisected until the tolerance is met.
/// Pc is at most 1 (the quadrature's rounding above it is removed). Every factor is
/// carried as a logarithm plus a bounded mantissa (normal tails by erfc or the asymptotic
/// erfcx series, short chords by a Hermite series), so Pc down to the smallest double and
/// log Pc below it come out with full relative accuracy.

#include <Eigen/Core>
#include <limits>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// Largest |C_xy - C_yx| / sqrt(C_xx C_yy) of an encounter-plane covariance averaged as
/// rounding (a projection E^T C E of a symmetric C leaves a few ulps); more is rejected.
inline constexpr double pc_covariance_asymmetry_tolerance = 1e-9;

struct Pc2dOptions {
  /// Relative accuracy requested of Pc: on the change between the last two trapezoid levels,
  /// or on the Gauss-Kronrod error estimate (QUADPACK's, from |K21 - G10|); for these analytic integrands both
  /// overestimate the true error by orders of magnitude.
  double relative_tolerance = 1e-12;
  /// Subdivision budget of the adaptive quadrature.
  int max_intervals = 400;
  /// Largest number of trapezoid nodes over [-pi/2, pi/2] before Gauss-Kronrod takes over
  /// (0: Gauss-Kronrod only, for tests comparing the two).
  int max_trapezoid_nodes = 256;
  /// CARA's eigenvalue clipping (PcCircle, Hall et al. 2017): an eigenvalue of the 2x2
  /// covariance below (clip_factor * HBR)^2 is raised to it, and the result says so.
  double clip_factor = 1e-4;
};

struct Pc2dResult {
  /// Probability of collision; may be subnormal, and 0 only when below the smallest double.
  double pc = 0.0;
  /// ln(Pc), accurate even where pc underflows.
  double log_pc = -std::numeric_limits<double>::infinity();
  /// Gradient of ln(Pc) with respect to the miss vector [1/m] (encounter-plane frame of the input).
  Vector2d grad_log_pc = Vector2d::Zero();
  /// True when an eigenvalue of the covariance was clipped (non-positive-definite input).
  bool covariance_remediated = false;
  /// Quadrature's estimate of |error| / Pc, and whether it met the tolerance.
  double relative_error_estimate = 0.0;
  bool converged = false;
  /// Integrand evaluations.
  int evaluations = 0;
  /// True when the periodic trapezoid rule settled; false when Gauss-Kronrod was used.
  bool periodic_trapezoid = false;
};

/// Pc for a hard-body disk of radius hbr_m centred at the origin of the encounter plane and
/// a relative position ~ N(miss_m, covariance_m2). Throws cavoid::invalid_argument for a
/// non-finite input, a negative or zero HBR, an asymmetric covariance (beyond
/// pc_covariance_asymmetry_tolerance), or a covariance whose largest eigenvalue is not
/// positive (nothing to clip to); clips smaller non-positive eigenvalues as CARA does
/// (standard deviations below clip_factor * HBR are raised to it). Pc below the smallest
/// double is 0 with log_pc exact; converged is false only if the quadrature budget is spent.
Pc2dResult pc_2d(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m, const Pc2dOptions& options = {});

/// The same, precomputed for one covariance and HBR and evaluated at many miss vectors
/// (the manoeuvre planner's inner loop). Construction validates and remediates.
class Pc2dKernel {
 public:
  Pc2dKernel(const Matrix2d& covariance_m2, double hbr_m, const Pc2dOptions& options = {});

  Pc2dResult operator()(const Vector2d& miss_m) const;

  double hbr_m() const { return hbr_m_; }
  /// The covariance actually used (after clipping).
  const Matrix2d& covariance_m2() const { return covariance_; }
  bool covariance_remediated() const { return remediated_; }
  /// Eigen decomposition of covariance_m2(): columns of axes() are unit eigenvectors,
  /// sigma_m() the standard deviations along them, sigma(0) >= sigma(1).
  const Matrix2d& axes() const { return axes_; }
  const Vector2d& sigma_m() const { return sigma_; }

 private:
  double hbr_m_;
  Pc2dOptions options_;
  Matrix2d covariance_;
  Matrix2d axes_;
  Vector2d sigma_;
  bool remediated_ = false;
};

namespace detail {
/// ln(Phi(b) - Phi(a)) for a <= b, standard normal (exact in the far tails); exposed for tests.
double log_normal_interval(double a, double b);
}  // namespace detail

}  // namespace cavoid
