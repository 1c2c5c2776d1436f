// Covariance dilution (conjunction/pc_dilution.hpp) against the isotropic small-HBR closed form
// and a dense scan.
#include "cavoid/conjunction/pc_dilution.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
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

namespace {
/// Brute force of the real-CDM test: 40 points per decade over the whole range, then 4000 per
/// decade over +-0.1 decade around the best: Pc to ~1e-7 (flat to second order), s to ~6e-4.
struct ScanMaximum {
  double pc = 0.0;
  double scale = 0.0;
};
ScanMaximum dense_scan(const Vector2d& miss, const Matrix2d& cov, double hbr) {
  ScanMaximum best;
  auto visit = [&](double log10_s) {
    const double s = std::pow(10.0, log10_s);
    const double pc = pc_2d(miss, s * cov, hbr).pc;
    if (pc > best.pc) best = {pc, s};
  };
  for (int i = 0; i <= 40 * 12; ++i) visit(-6.0 + i / 40.0);
  const double centre = std::log10(best.scale);
  for (int i = -400; i <= 400; ++i) visit(centre + i / 4000.0);
  return best;
}
}  // namespace

TEST_CASE("Dilution: the 11 real CDMs against a dense scan", "[conjunction][dilution]") {
  const std::string dir = std::string(CAVOID_CDM_DATA_DIR) + "/cara-pc/";
  std::ifstream in(dir + "expected.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  int cases = 0;
  while (std::getline(in, line)) {
    const std::string file = line.substr(0, line.find(','));
    const double hbr = std::stod(line.substr(line.find(',') + 1));
    const EncounterGeometry g = encounter_geometry(read_conjunction(dir + file));
    const PcDilution d = pc_dilution(g.miss_m, g.covariance_m2, hbr);
    const ScanMaximum scan = dense_scan(g.miss_m, g.covariance_m2, hbr);
    INFO(file << ": pc_max " << d.pc_max << " at " << d.scale_at_max << "; scan " << scan.pc << " at " << scan.scale);
    CHECK(test::close(d.pc_max, scan.pc, scan_pc_rel));
    CHECK(d.pc_max >= scan.pc * (1.0 - scan_pc_rel));
    CHECK(test::close(d.scale_at_max, scan.scale, scan_scale_rel));
    CHECK(d.diluted == (scan.scale < 1.0));
    ++cases;
  }
  CHECK(cases == 11);
}

TEST_CASE("Dilution: a miss inside the HBR has its maximum at the range's small end", "[conjunction][dilution]") {
  const Matrix2d cov = test::rotated_covariance(80.0, 15.0, -0.7);
  const Vector2d miss(6.0, 3.0);  // |m| = 6.7 m inside a 10 m disk
  const PcDilution d = pc_dilution(miss, cov, 10.0);
  const ScanMaximum scan = dense_scan(miss, cov, 10.0);
  INFO("pc_max " << d.pc_max << " at " << d.scale_at_max << "; scan " << scan.pc << " at " << scan.scale);
  CHECK(d.at_range_end);
  CHECK(d.diluted);
  CHECK(d.scale_at_max == PcDilutionOptions{}.scale_min);
  CHECK(test::close(d.pc_max, scan.pc, scan_pc_rel));
  CHECK(d.pc_max > d.pc_at_one);
}
