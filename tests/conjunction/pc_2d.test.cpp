#include "cavoid/conjunction/pc_2d.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cavoid/core/errors.hpp"
#include "conjunction/pc_reference.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// The required accuracy target for Pc, relative.
constexpr double pc_target_rel = 1e-10;
/// Brute iterated Gauss-Legendre (20 points x 4 sub-panels between sigma-placed cuts) against
/// itself at 24 x 6: agree to ~1e-14 on these cases; 1e-10 is the target it certifies.
constexpr double brute_vs_exact_rel = pc_target_rel;
/// Monte Carlo: 5 binomial standard deviations (a false alarm about once in 3.5 million runs).
constexpr double monte_carlo_sigmas = 5.0;

struct Case {
  const char* what;
  Vector2d miss_m;
  Matrix2d cov_m2;
  double hbr_m;
};

std::vector<Case> geometries() {
  return {
      {"typical: HBR << sigma", {150, 20}, test::rotated_covariance(100, 60, 0.3), 10},
      {"HBR comparable to sigma", {3, 4}, test::rotated_covariance(10, 5, 0.7), 10},
      {"HBR >> sigma", {10, 3}, test::rotated_covariance(2, 1.5, -0.4), 20},
      {"sigma_x / sigma_y = 100, miss along the wide axis", {30, 2}, test::rotated_covariance(100, 1, 0.0), 10},
      {"sigma_x / sigma_y = 1000, miss inside the disk", {1, 5}, test::rotated_covariance(1000, 1, 0.2), 10},
      {"anisotropic, miss along the narrow axis outside the disk", {0, 30}, test::rotated_covariance(100, 1, 0.0), 10},
      {"zero miss", {0, 0}, test::rotated_covariance(30, 10, 1.0), 5},
      {"far tail, Pc ~ 1e-80", {500, 300}, test::rotated_covariance(50, 20, 0.1), 2},
      {"below the smallest double, ln Pc ~ -1000", {900, 100}, test::rotated_covariance(20, 60, 0.0), 3},
  };
}

}  // namespace

TEST_CASE("ln(Phi(b) - Phi(a)) is exact across the normal range", "[conjunction][pc]") {
  // Moderate arguments: direct erf differences are accurate there (no cancellation for b - a >= 0.1).
  for (double a : {-4.0, -1.0, -0.2, 0.0, 0.3, 2.0}) {
    for (double width : {0.1, 0.7, 3.0}) {
      const double b = a + width;
      const double direct = std::log(0.5 * (std::erf(b / std::sqrt(2.0)) - std::erf(a / std::sqrt(2.0))));
      INFO("a = " << a << ", b = " << b);
      CHECK_THAT(detail::log_normal_interval(a, b), WithinRel(direct, 1e-13));
    }
  }
  // Far tail and short intervals against Simpson's rule on exp(-(t^2 - a^2)/2) (independent).
  for (auto [a, b] :
       {std::pair{40.0, 40.5}, std::pair{-80.0, -79.0}, std::pair{3.0, 3.000001}, std::pair{35.0, 36.0}}) {
    const double lo = std::abs(a) < std::abs(b) ? a : b;
    const int n = 20000;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double t = a + (b - a) * i / n;
      const double f = std::exp(-0.5 * (t * t - lo * lo));
      s += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
    }
    const double simpson = -0.5 * lo * lo - 0.91893853320467274178 + std::log(s * (b - a) / (3.0 * n));
    INFO("a = " << a << ", b = " << b);
    CHECK_THAT(detail::log_normal_interval(a, b), WithinRel(simpson, 1e-13));
  }
}

TEST_CASE("2-D Pc matches a brute 2-D quadrature to 1e-10 for every geometry", "[conjunction][pc]") {
  for (const Case& c : geometries()) {
    const Pc2dResult r = pc_2d(c.miss_m, c.cov_m2, c.hbr_m);
    const double brute = test::brute_log_pc(c.miss_m, c.cov_m2, c.hbr_m);
    const double brute_finer = test::brute_log_pc(c.miss_m, c.cov_m2, c.hbr_m, 24, 6);
    INFO(c.what << ": ln Pc = " << r.log_pc << ", brute " << brute << ", brute finer " << brute_finer
                << ", Pc = " << r.pc << ", evaluations " << r.evaluations);
    REQUIRE(r.converged);
    CHECK_FALSE(r.covariance_remediated);
    // The reference must be converged itself for the comparison to mean anything.
    REQUIRE(std::abs(brute - brute_finer) <= 1e-12 * std::max(1.0, std::abs(brute)) + 1e-12);
    // Relative accuracy of Pc is absolute accuracy of ln Pc.
    CHECK_THAT(r.log_pc, WithinAbs(brute, brute_vs_exact_rel));
    if (r.log_pc > -700) CHECK(r.pc > 0.0);
  }
}

TEST_CASE("2-D Pc agrees with Monte Carlo (fixed seed)", "[conjunction][pc]") {
  const long samples = 400000;
  for (const Case& c : geometries()) {
    const double pc = pc_2d(c.miss_m, c.cov_m2, c.hbr_m).pc;
    if (pc < 1e-3) continue;  // too few hits to test
    const double mc = test::monte_carlo_pc(c.miss_m, c.cov_m2, c.hbr_m, samples, 20260314);
    const double sigma = std::sqrt(pc * (1 - pc) / samples);
    INFO(c.what << ": Pc " << pc << ", Monte Carlo " << mc << " +- " << sigma);
    CHECK(std::abs(mc - pc) <= monte_carlo_sigmas * sigma);
  }
}

TEST_CASE("the gradient of ln Pc matches central differences", "[conjunction][pc]") {
  // Central differences with step 1e-4 sigma: truncation ~1e-8 relative; the quadrature's own
  // error (~1e-13 in ln Pc, below its 1e-12 tolerance) divided by the step adds an absolute part.
  constexpr double fd_rel = 1e-6, quadrature_abs = 1e-12;
  for (const Case& c : geometries()) {
    const Pc2dKernel kernel(c.cov_m2, c.hbr_m);
    const Pc2dResult r = kernel(c.miss_m);
    const double step = 1e-4 * kernel.sigma_m()(1);
    for (int i = 0; i < 2; ++i) {
      Vector2d e = Vector2d::Zero();
      e(i) = step;
      const double fd = (kernel(c.miss_m + e).log_pc - kernel(c.miss_m - e).log_pc) / (2 * step);
      INFO(c.what << ", component " << i << ": analytic " << r.grad_log_pc(i) << ", finite difference " << fd);
      CHECK_THAT(r.grad_log_pc(i), test::IsClose(fd, fd_rel, quadrature_abs / step));
    }
  }
}

TEST_CASE("a non-positive-definite covariance is clipped as CARA does, and flagged", "[conjunction][pc]") {
  const double hbr = 10;
  Matrix2d npd;
  npd << 400, 0, 0, -3;  // one negative eigenvalue
  const Pc2dResult r = pc_2d(Vector2d(5, 0.0), npd, hbr);
  CHECK(r.covariance_remediated);
  // Clipped to (1e-4 HBR)^2 = 1e-6 m^2: the same as that covariance given directly.
  Matrix2d clipped;
  clipped << 400, 0, 0, 1e-6;
  const Pc2dResult direct = pc_2d(Vector2d(5, 0.0), clipped, hbr);
  CHECK_THAT(r.pc, WithinRel(direct.pc, 1e-14));
  CHECK_FALSE(direct.covariance_remediated);
  Matrix2d negative;
  negative << -1, 0, 0, -2;
  CHECK_THROWS_AS(pc_2d(Vector2d(1, 1), negative, hbr), cavoid::invalid_argument);
  CHECK_THROWS_AS(pc_2d(Vector2d(1, 1), clipped, -1.0), cavoid::invalid_argument);
  CHECK_THROWS_AS(pc_2d(Vector2d(NAN, 1), clipped, 1.0), cavoid::invalid_argument);
}

TEST_CASE("the periodic trapezoid and adaptive Gauss-Kronrod agree on random geometries", "[conjunction][pc]") {
  // Two different rules for the same outer integral: where the trapezoid settles (most
  // conjunctions), Gauss-Kronrod alone must give the same Pc to the 1e-10 target.
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Pc2dOptions gauss_kronrod_only;
  gauss_kronrod_only.max_trapezoid_nodes = 0;
  int trapezoid = 0, cases = 0;
  for (int i = 0; i < 3000; ++i) {
    const double sx = std::pow(10.0, -1.0 + 5.0 * unit(rng));        // 0.1 m .. 10 km
    const double sy = sx / std::pow(10.0, 3.0 * unit(rng));          // aspect 1 .. 1000
    const double hbr = sy * std::pow(10.0, -3.0 + 5.0 * unit(rng));  // 1e-3 .. 100 sigma_y
    const double angle = constants::pi * unit(rng);
    // Miss up to ~12 sigma along each axis (Pc down to ~1e-30 and below).
    const Vector2d eig_miss(sx * 12.0 * (2.0 * unit(rng) - 1.0), sy * 12.0 * (2.0 * unit(rng) - 1.0));
    const Matrix2d cov = test::rotated_covariance(sx, sy, angle);
    const Vector2d miss = Eigen::Rotation2Dd(angle) * eig_miss;
    const Pc2dResult fast = pc_2d(miss, cov, hbr);
    const Pc2dResult gk = pc_2d(miss, cov, hbr, gauss_kronrod_only);
    ++cases;
    if (fast.periodic_trapezoid) ++trapezoid;
    INFO("case " << i << ": sigma " << sx << " x " << sy << " m, HBR " << hbr << " m, miss " << miss.transpose()
                 << ": ln Pc " << fast.log_pc << " (" << fast.evaluations << " evaluations, trapezoid "
                 << fast.periodic_trapezoid << ") vs Gauss-Kronrod " << gk.log_pc);
    REQUIRE(fast.converged);
    REQUIRE(gk.converged);
    CHECK_FALSE(gk.periodic_trapezoid);
    CHECK_THAT(fast.log_pc, WithinAbs(gk.log_pc, pc_target_rel));
    CHECK_THAT(fast.grad_log_pc(0), WithinAbs(gk.grad_log_pc(0), 1e-9 * (gk.grad_log_pc.norm() + 1.0 / sy)));
    CHECK_THAT(fast.grad_log_pc(1), WithinAbs(gk.grad_log_pc(1), 1e-9 * (gk.grad_log_pc.norm() + 1.0 / sy)));
  }
  INFO(trapezoid << " of " << cases << " by the trapezoid rule");
  // Both paths must be exercised for the comparison to mean anything.
  CHECK(trapezoid > cases / 2);
  CHECK(trapezoid < cases);
}
