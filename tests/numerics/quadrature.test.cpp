#include "cavoid/numerics/quadrature.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "cavoid/core/constants.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
/// A few ulps of a sum of O(1) terms: what an exact rule leaves on a polynomial.
constexpr double rounding_abs = 1e-15;
/// Rounding floor of the QUADPACK estimate (50 eps |I|) with a factor 2 of margin: the
/// estimate of a rule that is exact for the integrand must not exceed it.
constexpr double exact_error_bound = 2.0 * quadrature_rounding_floor;

/// Integral of x^k (k even) over [-1, 1] by one application of the rule, with its error estimate.
template <class Rule>
QuadratureResult<double> monomial(int k) {
  return gauss_kronrod<Rule>([k](double x) { return std::pow(x, k); }, -1.0, 1.0);
}
double exact_monomial(int k) { return k % 2 == 1 ? 0.0 : 2.0 / (k + 1); }

/// Checks the Kronrod degree (exact up to kronrod_degree) and the Gauss degree (the error
/// estimate |K - G| is at the rounding floor up to gauss_degree, above it one beyond).
template <class Rule>
void check_degrees(int gauss_degree, int kronrod_degree) {
  // Odd powers vanish by the rules' symmetry whatever the weights; the even ones test them.
  for (int k = 0; k <= kronrod_degree; ++k) {
    const auto r = monomial<Rule>(k);
    INFO("x^" << k << ": " << r.value << " vs " << exact_monomial(k) << ", error estimate " << r.error);
    CHECK_THAT(r.value, WithinAbs(exact_monomial(k), rounding_abs));
    if (k <= gauss_degree) CHECK(r.error <= exact_error_bound * 2.0);
  }
  // One (even) degree past the Gauss part: G is no longer exact, and the estimate must see it.
  const auto past = monomial<Rule>(gauss_degree + 1);
  INFO("x^" << gauss_degree + 1 << " error estimate " << past.error);
  CHECK(past.error > 10.0 * exact_error_bound);
  // One (even) degree past Kronrod: not exact any more (not a higher rule by accident).
  const int next_even = kronrod_degree + 1 + (kronrod_degree + 1) % 2;
  const auto beyond = monomial<Rule>(next_even);
  INFO("x^" << next_even << ": " << beyond.value << " vs " << exact_monomial(next_even));
  CHECK(std::abs(beyond.value - exact_monomial(next_even)) > 1e3 * rounding_abs);
}
}  // namespace

TEST_CASE("Gauss-Kronrod tables integrate polynomials exactly to their degree", "[numerics][quadrature]") {
  // n-point Gauss: exact to degree 2n - 1; its 2n + 1 point Kronrod extension to 3n + 1.
  SECTION("G3-K7") { check_degrees<detail::GaussKronrod7>(5, 10); }
  SECTION("G7-K15") { check_degrees<detail::GaussKronrod15>(13, 22); }
  SECTION("G10-K21") { check_degrees<detail::GaussKronrod21>(19, 31); }
}

TEST_CASE("adaptive Gauss-Kronrod meets its tolerance on smooth and singular integrands", "[numerics][quadrature]") {
  QuadratureTolerance tol;
  tol.relative = 1e-12;
  const auto sine = integrate_adaptive([](double x) { return std::sin(x); }, 0.0, constants::pi);
  CHECK(sine.converged());
  CHECK_THAT(sine.value, WithinRel(2.0, 1e-14));
  // sqrt(x): derivative singular at 0, so the driver must bisect towards it.
  const auto root = integrate_adaptive([](double x) { return std::sqrt(x); }, 0.0, 1.0, tol);
  INFO("sqrt: " << root.value << " in " << root.subintervals << " pieces, error " << root.error);
  CHECK(root.converged());
  CHECK(root.subintervals > 1);
  CHECK_THAT(root.value, WithinRel(2.0 / 3.0, tol.relative));
  // Reversed limits change the sign.
  const auto reversed = integrate_adaptive([](double x) { return std::sqrt(x); }, 1.0, 0.0, tol);
  CHECK_THAT(reversed.value, WithinRel(-2.0 / 3.0, tol.relative));
}

TEST_CASE("vector-valued integrands are controlled component by component", "[numerics][quadrature]") {
  // int_0^1 (e^x, 1e-8 cos x): the small component must meet its own relative tolerance.
  const auto r =
      integrate_adaptive([](double x) { return Eigen::Vector2d(std::exp(x), 1e-8 * std::cos(x)); }, 0.0, 1.0);
  CHECK(r.converged());
  CHECK_THAT(r.value(0), WithinRel(std::exp(1.0) - 1.0, 1e-13));
  CHECK_THAT(r.value(1), WithinRel(1e-8 * std::sin(1.0), 1e-13));
}

TEST_CASE("adaptive quadrature reports, not throws, what it cannot do", "[numerics][quadrature]") {
  // 1/x on (0, 1] diverges: the budget runs out.
  QuadratureTolerance tol;
  tol.max_subintervals = 20;
  const auto divergent = integrate_adaptive([](double x) { return 1.0 / x; }, 0.0, 1.0, tol);
  CHECK(divergent.status == QuadratureStatus::max_subintervals);
  CHECK(divergent.subintervals == 20);
  const auto nan = integrate_adaptive([](double x) { return x > 0.5 ? std::nan("") : x; }, 0.0, 1.0);
  CHECK(nan.status == QuadratureStatus::non_finite);
  // Tolerances that cannot be met, and non-finite limits, are bad input.
  tol.relative = 1e-16;
  CHECK_THROWS_AS(integrate_adaptive([](double x) { return x; }, 0.0, 1.0, tol), invalid_argument);
  CHECK_THROWS_AS(integrate_adaptive([](double x) { return x; }, 0.0, std::nan("")), invalid_argument);
}
