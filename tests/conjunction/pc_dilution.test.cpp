// Covariance dilution (conjunction/pc_dilution.hpp) against the isotropic small-HBR closed form
// and a dense scan.
#include "cavoid/conjunction/pc_dilution.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "cavoid/core/errors.hpp"
#include "conjunction/pc_reference.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// Isotropic closed form Pc ~ R^2 / (2 s sigma^2) exp(-m^2 / (2 s sigma^2)) neglects terms of
/// relative order (R / m)^2 and R^2 / (s sigma^2) = 2 (R / m)^2 at the maximum: with R / m = 0.01,
/// a few 1e-4; 1e-3 leaves margin.
constexpr double small_hbr_rel = 1e-3;
/// Dense scan: 4000 points per decade place the maximum within 0.03 % in s, where ln Pc is flat
/// to second order: Pc agrees to 1e-7, s to 1e-3.
constexpr double scan_pc_rel = 1e-7;
constexpr double scan_scale_rel = 1e-3;
}  // namespace

TEST_CASE("Dilution: isotropic covariance, small HBR, against the closed form", "[conjunction][dilution]") {
  const double sigma = 50.0, miss = 400.0, hbr = 4.0;
  const PcDilution d = pc_dilution(Vector2d(miss, 0.0), sigma * sigma * Matrix2d::Identity(), hbr);
  INFO("pc_max " << d.pc_max << " at s = " << d.scale_at_max);
  CHECK(test::close(d.pc_max, hbr * hbr / (std::exp(1.0) * miss * miss), small_hbr_rel));
  CHECK(test::close(d.scale_at_max, miss * miss / (2.0 * sigma * sigma), small_hbr_rel));
  CHECK_FALSE(d.diluted);  // s_max = 32: the given covariance is too small to be diluted
  CHECK_FALSE(d.at_range_end);
}

TEST_CASE("Dilution: an anisotropic case against a dense scan; the dilution region", "[conjunction][dilution]") {
  const Matrix2d cov = test::rotated_covariance(300.0, 40.0, 0.4);
  const Vector2d miss(30.0, -8.0);
  const PcDilution d = pc_dilution(miss, cov, 10.0);
  double best = 0.0, best_s = 0.0;
  for (int i = 0; i <= 4000 * 6; ++i) {
    const double s = std::pow(10.0, -3.0 + i / 4000.0);
    const double pc = pc_2d(miss, s * cov, 10.0).pc;
    if (pc > best) best = pc, best_s = s;
  }
  INFO("pc_max " << d.pc_max << " at " << d.scale_at_max << "; scan " << best << " at " << best_s);
  CHECK(test::close(d.pc_max, best, scan_pc_rel));
  CHECK(test::close(d.scale_at_max, best_s, scan_scale_rel));
  // Sigmas 300 m and 40 m against a 31 m miss: the maximum is at a smaller covariance.
  CHECK(d.diluted);
  CHECK(d.pc_max > d.pc_at_one);
  CHECK_THROWS_AS(pc_dilution(miss, cov, 10.0, PcDilutionOptions{2.0, 10.0}), invalid_argument);
}
