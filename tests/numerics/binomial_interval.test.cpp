// Clopper-Pearson interval (numerics/binomial_interval.hpp) against closed forms, exact binomial
// sums and the intervals CARA's Pc_SDMC (MATLAB binofit) printed for Alfano's cases.
#include "cavoid/numerics/binomial_interval.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/core/errors.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// Small n: the bisection stops at 1e-15 relative width and the log-prefactor (lgamma of
/// n ~ 300) rounds at ~1e-13: 1e-8 leaves a wide margin.
constexpr double interval_rel = 1e-8;
/// Large n: lgamma(3.7e7) ~ 6e8 carries ~1e-7 absolute rounding into the log-prefactor,
/// i.e. ~1e-7 relative into the tail and the bound (binomial_interval.hpp).
constexpr double large_n_interval_rel = 2e-7;
/// CARA's bounds are printed with 15 significant digits and come from MATLAB's betaincinv;
/// with 1e8 trials our log-prefactor's rounding (above) dominates: 1e-7 relative.
constexpr double cara_interval_rel = 1e-7;

/// P(X >= x) and P(X <= x) for X ~ Binomial(n, p) by direct summation (small n).
double binomial_upper_tail(int x, int n, double p) {
  double sum = 0.0;
  for (int k = x; k <= n; ++k)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                    (n - k) * std::log1p(-p));
  return sum;
}
}  // namespace

TEST_CASE("Clopper-Pearson: closed forms at zero and all hits", "[numerics][binomial]") {
  for (std::uint64_t n : {1ULL, 10ULL, 1000ULL, 37000000ULL}) {
    const BinomialInterval none = clopper_pearson_interval(0, n);
    CHECK(none.lower == 0.0);
    // P(X = 0 | p) = (1 - p)^n = 0.025.
    const double rel = n > 1000 ? large_n_interval_rel : interval_rel;
    CHECK(test::close(none.upper, -std::expm1(std::log(0.025) / static_cast<double>(n)), rel));
    const BinomialInterval all = clopper_pearson_interval(n, n);
    CHECK(all.upper == 1.0);
    CHECK(test::close(all.lower, std::pow(0.025, 1.0 / static_cast<double>(n)), rel));
  }
}

TEST_CASE("Clopper-Pearson: bounds solve the binomial tail equations", "[numerics][binomial]") {
  for (int n : {20, 57, 300}) {
    for (int x : {1, 5, n / 2, n - 1}) {
      const BinomialInterval ci = clopper_pearson_interval(x, n);
      INFO("n = " << n << ", x = " << x << ": [" << ci.lower << ", " << ci.upper << "]");
      CHECK(test::close(binomial_upper_tail(x, n, ci.lower), 0.025, interval_rel));
      CHECK(test::close(1.0 - binomial_upper_tail(x + 1, n, ci.upper), 0.025, interval_rel));
      CHECK(ci.lower < static_cast<double>(x) / n);
      CHECK(ci.upper > static_cast<double>(x) / n);
    }
  }
}

TEST_CASE("Clopper-Pearson reproduces CARA's Monte Carlo intervals (Alfano cases, 1e8 trials)",
          "[numerics][binomial]") {
  std::ifstream in(std::string(CAVOID_CDM_DATA_DIR) + "/alfano-2009/cara_pc3d_monte_carlo.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) c.push_back(cell);
    REQUIRE(c.size() == 12);
    const auto hits = std::stoull(c[10]), trials = std::stoull(c[11]);
    const BinomialInterval ci = clopper_pearson_interval(hits, trials);
    INFO("case " << c[0] << ": [" << ci.lower << ", " << ci.upper << "] vs CARA [" << c[8] << ", " << c[9] << "]");
    CHECK(test::close(ci.lower, std::stod(c[8]), cara_interval_rel));
    CHECK(test::close(ci.upper, std::stod(c[9]), cara_interval_rel));
    ++rows;
  }
  CHECK(rows == 12);
}

TEST_CASE("Clopper-Pearson: invalid input", "[numerics][binomial]") {
  CHECK_THROWS_AS(clopper_pearson_interval(0, 0), invalid_argument);
  CHECK_THROWS_AS(clopper_pearson_interval(3, 2), invalid_argument);
  CHECK_THROWS_AS(clopper_pearson_interval(1, 2, 1.0), invalid_argument);
  CHECK_THROWS_AS(regularized_incomplete_beta(0.5, -1.0, 1.0), invalid_argument);
}
