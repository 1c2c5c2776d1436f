#pragma once
// Named tolerances of the test suite, each with where it comes from.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

namespace cavoid::test {

/// Element-wise agreement of two evaluations of the same CW matrix (a few ulps of entries
/// that reach 6 n t ~ 1600 over 3 days of LEO).
inline constexpr double identity_rel = 1e-12;

/// Rounding of a 6x6 matrix product in Frobenius norm: |fl(AB) - AB| <= 6 eps |A| |B|,
/// with a factor 10 of margin for the rounding of the factors themselves.
inline constexpr double product_rounding = 60 * 2.220446049250313e-16;

/// CVODE (Adams, rtol = atol-scale 1e-13) against the analytic STM: the required target.
inline constexpr double cvode_vs_stm_rel = 1e-9;

/// NLopt multistart against the closed form: the required target.
inline constexpr double nlopt_vs_exact_rel = 1e-6;

/// Closed-form results re-derived a second way (e.g. Eq. 6 vs Phi_rv): rounding only.
inline constexpr double closed_form_rel = 1e-12;

/// |a - b| <= rel * max(|a|, |b|) + abs.
inline bool close(double a, double b, double rel, double abs = 0.0) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs;
}

/// CHECK_THAT(actual, test::IsClose(expected, rel, abs)): close() as a Catch matcher, so a
/// failure prints both sides, their difference and the allowed margin.
class IsClose : public Catch::MatcherBase<double> {
 public:
  IsClose(double expected, double rel, double abs = 0.0) : expected_(expected), rel_(rel), abs_(abs) {}
  bool match(const double& actual) const override {
    actual_ = actual;
    return close(actual, expected_, rel_, abs_);
  }
  std::string describe() const override {
    std::ostringstream out;
    out.precision(17);
    out << "is close to " << expected_ << " (difference " << std::abs(actual_ - expected_) << ", allowed "
        << rel_ * std::max(std::abs(actual_), std::abs(expected_)) + abs_ << " = " << rel_ << " relative + " << abs_
        << " absolute)";
    return out.str();
  }

 private:
  double expected_, rel_, abs_;
  mutable double actual_ = 0.0;
};

}  // namespace cavoid::test
