#pragma once
/// @file binomial_interval.hpp
/// Confidence interval of a binomial proportion (hits out of trials), for Monte Carlo
/// probabilities: the exact Clopper-Pearson interval (Clopper & Pearson, Biometrika 26, 1934),
/// the one MATLAB's binofit (and so CARA's Pc_SDMC) reports.
///
/// With x hits in n trials and confidence 1 - a, the bounds solve
///   P(X >= x | p_lo) = a/2,   P(X <= x | p_hi) = a/2,   X ~ Binomial(n, p),
/// and, by the identity P(X >= x | p) = I_p(x, n - x + 1) between the binomial tail and the
/// regularised incomplete beta function, p_lo = I^-1_{a/2}(x, n - x + 1) (0 when x = 0) and
/// p_hi = I^-1_{1 - a/2}(x + 1, n - x) (1 when x = n). I_p(a, b) is evaluated by its continued
/// fraction (modified Lentz) and inverted by bisection, in log p where p is small.

#include <cstdint>

namespace cavoid {

struct BinomialInterval {
  double estimate = 0.0;  ///< x / n
  double lower = 0.0;
  double upper = 1.0;
};

/// Clopper-Pearson interval of x hits in n trials at the given confidence (0 < c < 1).
/// Throws cavoid::invalid_argument for n = 0, x > n or a confidence outside (0, 1).
BinomialInterval clopper_pearson_interval(std::uint64_t hits, std::uint64_t trials, double confidence = 0.95);

/// Regularised incomplete beta function I_x(a, b) for a, b > 0 and 0 <= x <= 1. Its accuracy
/// is set by the rounding of the log-prefactor a ln x + b ln(1-x) - ln B(a, b) (lgamma): about
/// 1e-16 lgamma(a + b) relative, i.e. 1e-13 for a + b ~ 1e3, 1e-7 for 4e7, 2e-5 for 1e10.
/// Throws cavoid::invalid_argument outside the domain.
double regularized_incomplete_beta(double x, double a, double b);

}  // namespace cavoid
