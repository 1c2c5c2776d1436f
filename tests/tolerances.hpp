#pragma once
// Named tolerances of the test suite, each with where it comes from.

#include <algorithm>
#include <cmath>

namespace cavoid::test {

/// Element-wise agreement of two evaluations of the same CW matrix (a few ulps of entries
/// that reach 6 n t ~ 1600 over 3 days of LEO).
inline constexpr double identity_rel = 1e-12;

/// Rounding of a 6x6 matrix product in Frobenius norm: |fl(AB) - AB| <= 6 eps |A| |B|,
/// with a factor 10 of margin for the rounding of the factors themselves.
inline constexpr double product_rounding = 60 * 2.220446049250313e-16;

/// CVODE (Adams, rtol = atol-scale 1e-13) against the analytic STM: the target.
inline constexpr double cvode_vs_stm_rel = 1e-9;

/// NLopt multistart against the closed form: the target.
inline constexpr double nlopt_vs_exact_rel = 1e-6;

/// Closed-form results re-derived a second way (e.g. Eq. 6 vs Phi_rv): rounding only.
inline constexpr double closed_form_rel = 1e-12;

/// |a - b| <= rel * max(|a|, |b|) + abs.
inline bool close(double a, double b, double rel, double abs = 0.0) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs;
}

}  // namespace cavoid::test
