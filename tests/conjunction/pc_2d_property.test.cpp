// Property test of the 2-D Pc over HBR / sigma from 1e-3 to 1e8 against an independent
// quadrature (whitened polar coordinates, pc_polar_reference.hpp), and the inputs where the
// integral used to fail: HBR >> sigma, placeholder covariances, rank-1 covariances, far misses.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>

#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/pc_polar_reference.hpp"
#include "conjunction/pc_reference.hpp"

using namespace cavoid;

namespace {

/// Agreement of ln Pc with the polar reference: the library's 1e-12 relative tolerance on Pc
/// plus the reference's own (20-point Gauss-Legendre panels: ~1e-14) leave 1e-9 of margin
/// for the ill-conditioned geometries (aspect 1e3, ratio 1e8), absolute in ln Pc = relative in
/// Pc. Far in the tail ln Pc itself carries the rounding of its exponent ~|ln Pc| eps.
constexpr double log_pc_abs_tolerance = 1e-9;
constexpr double log_pc_rel_tolerance = 1e-12;
/// Plus the conditioning of the integrand on the rounding of its double inputs (pc_2d.cpp's
/// conditioning_floor): eps (R + |m|) (|grad ln Pc| + 1 / sigma_min), which both methods carry
/// (dominant only far in the tail next to a huge disk, a density 5000 sigma from the edge of a
/// 200 km disk, and for R / sigma ~ 1e8).
constexpr double conditioning_multiple = 64.0;
/// And of the covariance: a double 2x2 matrix fixes its small eigenvalue only to eps times
/// the large one, so ln Pc (~ 1 / sigma_min^2 in the tail) only to |ln Pc| eps
/// (sigma_max / sigma_min)^2: 1e-10 relative at aspect 700 (Eigen's eigenvalues and the
/// reference's Cholesky both lose exactly that; seen as 1e-11 .. 4e-11 |ln Pc| apart).
constexpr double covariance_conditioning_multiple = 4.0;

bool log_pc_agrees(const Pc2dResult& r, double reference, double hbr, const Vector2d& miss, double sigma_min,
                   double sigma_max) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double conditioning = eps * (hbr + miss.norm()) * (r.grad_log_pc.norm() + 1.0 / sigma_min);
  const double aspect = sigma_max / sigma_min;
  return std::abs(r.log_pc - reference) <=
         log_pc_abs_tolerance + log_pc_rel_tolerance * std::abs(reference) + conditioning_multiple * conditioning +
             covariance_conditioning_multiple * eps * aspect * aspect * std::abs(reference);
}

Pc2dOptions no_clipping() {
  Pc2dOptions o;
  o.clip_factor = 0.0;  // the ratio HBR / sigma is what is tested, not CARA's clipping
  return o;
}

}  // namespace

TEST_CASE("2-D Pc agrees with an independent polar quadrature for HBR / sigma from 1e-3 to 1e8",
          "[conjunction][pc][property]") {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int inside = 0, tail = 0, cases = 0;
  for (int i = 0; i < 400; ++i) {
    const double sx = std::pow(10.0, -2.0 + 4.0 * unit(rng));         // 1 cm .. 100 m
    const double sy = sx / std::pow(10.0, 3.0 * unit(rng));           // aspect 1 .. 1000
    const double hbr = sx * std::pow(10.0, -3.0 + 11.0 * unit(rng));  // HBR / sigma_x 1e-3 .. 1e8
    const double angle = constants::pi * unit(rng);
    const double direction = 2.0 * constants::pi * unit(rng);
    // Half the misses scaled to the disk (inside and across its edge), half to sigma beyond it.
    const double distance = i % 2 == 0 ? hbr * 1.5 * unit(rng) : hbr + sx * std::pow(10.0, -1.0 + 2.5 * unit(rng));
    const Vector2d miss = distance * Vector2d(std::cos(direction), std::sin(direction));
    const Matrix2d cov = test::rotated_covariance(sx, sy, angle);
    const Pc2dResult r = pc_2d(miss, cov, hbr, no_clipping());
    const double reference = test::polar_log_pc(miss, cov, hbr);
    ++cases;
    if (distance < hbr) ++inside;
    if (reference < -700) ++tail;
    INFO(std::setprecision(16) << "case " << i << ": sigma " << sx << " x " << sy << " m at " << angle << " rad, HBR "
                               << hbr << " m, miss " << miss.transpose() << ": ln Pc " << r.log_pc << " (converged "
                               << r.converged << ", " << r.evaluations << " evaluations), reference " << reference);
    REQUIRE(r.converged);
    CHECK(log_pc_agrees(r, reference, hbr, miss, sy, sx));
    CHECK(r.pc <= 1.0);
    CHECK(r.log_pc <= 0.0);
  }
  // The sample must cover both regimes for the comparison to mean anything.
  INFO(inside << " misses inside the disk, " << tail << " with Pc below 1e-304, of " << cases);
  CHECK(inside > cases / 5);
  CHECK(tail > 0);
}

TEST_CASE("HBR >> sigma: Pc is 1 when the density sits inside the disk, never above", "[conjunction][pc]") {
  // Ratios >= ~2000 once returned exactly 0.5, flagged converged.
  for (double ratio : {2e3, 1e4, 1e6, 1e8}) {
    const Pc2dResult r = pc_2d(Vector2d(0, 0), Matrix2d::Identity(), ratio, no_clipping());
    INFO("HBR / sigma = " << ratio << ": Pc " << r.pc);
    REQUIRE(r.converged);
    CHECK(r.pc == 1.0);
  }
  // Python's pc_2d(np.zeros(2), np.eye(2), 1e4) with the default (CARA) clipping.
  CHECK(pc_2d(Vector2d(0, 0), Matrix2d::Identity(), 1e4).pc == 1.0);
  // A 1 mm placeholder covariance, a 5 m miss and a 10 m HBR.
  const Pc2dResult placeholder = pc_2d(Vector2d(5, 0), 1e-6 * Matrix2d::Identity(), 10.0);
  REQUIRE(placeholder.converged);
  CHECK(placeholder.pc == 1.0);
  // The density straddling the edge of a huge disk: half inside.
  const Pc2dResult edge = pc_2d(Vector2d(1e6, 0), Matrix2d::Identity(), 1e6, no_clipping());
  REQUIRE(edge.converged);
  CHECK(std::abs(edge.pc - 0.5) < 1e-6);
}

TEST_CASE("Pc below the smallest double converges, reported as 0 with its logarithm", "[conjunction][pc]") {
  Matrix2d rank1;
  rank1 << 100, 0, 0, 0;
  struct Case {
    const char* what;
    Vector2d miss;
    Matrix2d cov;
    double hbr;
  };
  const Case cases[] = {
      {"479 km miss", Vector2d(479e3, 1e3), test::rotated_covariance(200, 50, 0.4), 10.0},
      {"HBR 1e-200 m", Vector2d(30, 10), test::rotated_covariance(200, 50, 0.4), 1e-200},
      {"rank-1 covariance, miss across it", Vector2d(3, 50), rank1, 10.0},
      {"tiny covariance", Vector2d(1, 1), 1e-20 * Matrix2d::Identity(), 0.5},
      {"not positive definite", Vector2d(20, 20), (Matrix2d() << 400, 0, 0, -3).finished(), 10.0},
  };
  for (const Case& c : cases) {
    const Pc2dKernel kernel(c.cov, c.hbr);
    const Pc2dResult r = kernel(c.miss);
    const double reference = test::polar_log_pc(c.miss, kernel.covariance_m2(), c.hbr);
    INFO(c.what << ": ln Pc " << r.log_pc << ", reference " << reference << ", Pc " << r.pc);
    REQUIRE(r.converged);
    CHECK(std::isfinite(r.log_pc));
    CHECK(log_pc_agrees(r, reference, c.hbr, c.miss, kernel.sigma_m()(1), kernel.sigma_m()(0)));
    if (r.log_pc < -746) CHECK(r.pc == 0.0);
  }
}

TEST_CASE("an asymmetric encounter-plane covariance is rejected beyond rounding", "[conjunction][pc]") {
  Matrix2d c;
  c << 100, 10, 10.001, 50;
  CHECK_THROWS_AS(pc_2d(Vector2d(1, 1), c, 5.0), cavoid::invalid_argument);
  c(1, 0) = 10.0 * (1 + 1e-13);  // rounding: averaged
  CHECK(pc_2d(Vector2d(1, 1), c, 5.0).converged);
}
