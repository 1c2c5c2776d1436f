#pragma once
/// @file execution_error.hpp
/// A burn's execution error and what it does to the Pc after the burn.
///
/// Model: the executed burn is dv + e, e ~ N(0, C_dv), with C_dv (RTN at the burn) [m^2/s^2]
///   C_dv = sigma_m^2 u u^T + sigma_p^2 (I - u u^T),  u = dv / |dv|,
///   sigma_m = magnitude_fraction |dv| (1-sigma magnitude error, along the burn),
///   sigma_p = pointing_rad |dv| (1-sigma pointing error, the first-order displacement in each
///   of the two directions across the burn).
/// So C_dv = p^2 dv dv^T + d^2 (|dv|^2 I - dv dv^T): quadratic in dv, zero at dv = 0. The
/// linear model that maps the burn to TCA (AvoidanceProblem::miss_from_impulse, A = P B(t))
/// maps e to an encounter-plane miss error A e ~ N(0, A C_dv A^T), independent of the
/// position uncertainty at TCA, so the relative position after the burn is
///   N(m0 + A dv, C0 + A C_dv A^T)
/// and the 2-D Pc after the burn is the Gaussian integral over the hard-body disk with that
/// covariance. It equals the expectation over execution errors of the Pc with C0 alone at
/// the executed burn's miss (the convolution of two Gaussians): the Monte Carlo check of the
/// tests.

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// 1-sigma execution errors of an impulsive burn, relative to its size.
struct ExecutionError {
  /// 1-sigma magnitude error as a fraction of |dv| (the CLI's per cent / 100).
  double magnitude_fraction = 0.0;
  /// 1-sigma pointing error [rad], in each of the two directions across the burn.
  double pointing_rad = 0.0;

  /// Largest magnitude_fraction: 1 (a 100 % error).
  static constexpr double max_magnitude_fraction = 1.0;
  /// Largest pointing_rad: 0.5 rad (28.6 deg). The model takes the first-order displacement
  /// |dv| theta across the burn; at 0.5 rad its neglected second-order shortfall along the
  /// burn, 1 - cos theta, is 12 % of |dv|.
  static constexpr double max_pointing_rad = 0.5;

  /// True when both errors are zero: the burn is executed exactly.
  bool none() const { return magnitude_fraction == 0.0 && pointing_rad == 0.0; }
  /// Throws cavoid::invalid_argument naming the value: both must be finite, >= 0 and at most
  /// their maximum (a negative or NaN error is bad input).
  void validate() const;
};

/// C_dv of the file comment [m^2/s^2], RTN at the burn (zero for dv = 0).
Matrix3d burn_covariance_rtn(const Vector3d& dv_rtn_mps, const ExecutionError& error);

/// A C_dv A^T [m^2]: the burn's covariance in the encounter plane, for the miss map A
/// (AvoidanceProblem::miss_from_impulse) [m / (m/s)].
Matrix2d plane_burn_covariance_m2(const Matrix23d& miss_from_impulse, const Vector3d& dv_rtn_mps,
                                  const ExecutionError& error);

/// The Pc after the burn dv_rtn_mps t_before_tca_s seconds before TCA with its execution
/// error: miss m0 + A dv, covariance C0 + A C_dv A^T (C0 the problem's encounter-plane
/// covariance after its clipping). Throws cavoid::convergence_error (naming the problem's
/// source) when the Pc integral did not converge, cavoid::invalid_argument for a bad error
/// or burn time.
Pc2dResult pc_with_execution_error(const AvoidanceProblem& problem, double t_before_tca_s, const Vector3d& dv_rtn_mps,
                                   const ExecutionError& error, const Pc2dOptions& pc_options = {});

}  // namespace cavoid
