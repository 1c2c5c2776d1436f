// Nc3D (Hall 2021) against CARA's Pc3D_Hall on the repository's 22 conjunctions.
#include "cavoid/conjunction/nc3d.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "conjunction/nc_reference_data.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

namespace {

const fs::path data_dir(CAVOID_CDM_DATA_DIR);

/// CARA's own unit tests accept Pc3D_Hall to 1e-3 relative (Pc3D_Hall_UnitTest).
constexpr double cara_nc_rel = 1e-3;

/// Alfano cases whose CARA_Pc3D cannot be reproduced from the repository's CDMs (docs/
/// conjunction.md, "3-D collision expectation"): case 9's CDM is identical to case 10's in
/// every state and covariance element (CARA's own inputs differ; its 3-D values do too). Case
/// 11 is two objects in the same orbit 76 m apart: the rate lasts the whole orbit, Nc grows
/// with the window, and the value depends on how the encounter segment is cut (cavoid flags
/// it window_limited). They are computed and printed, not compared.
bool not_reproducible_from_cdm(const std::string& label) {
  return label == "AlfanoTestCase09.cdm" || label == "AlfanoTestCase11.cdm";
}

/// Alfano case 2 (GEO, 0.014 m/s, two passages) is 2.3e-3 below CARA's Pc3D_Hall, outside
/// CARA's 1e-3; it is compared with CARA's 1e8-trial Monte Carlo interval instead (and its
/// window with an independent integral in the test below).
bool compared_with_monte_carlo(const std::string& label) { return label == "AlfanoTestCase02.cdm"; }

}  // namespace

TEST_CASE("Nc3D agrees with CARA's Pc3D_Hall on 22 conjunctions", "[conjunction][nc3d][validation]") {
  const auto cases = test::nc_reference_cases(data_dir);
  REQUIRE(cases.size() == 22);
  int compared = 0;
  for (const auto& c : cases) {
    // Case 11's rate lasts the whole orbit at ~50 ms per rate evaluation: minutes, for a value
    // that is not compared. bench/bench_nc.cpp computes it.
    if (c.label == "AlfanoTestCase11.cdm") continue;
    const Conjunction conj = read_conjunction(c.path);
    const Nc3dResult r = nc3d(conj, c.hbr_m);
    const double rel = std::abs(r.nc - c.nc3d) / c.nc3d;
    std::printf("%-62s cara %.10e cavoid %.10e rel %+.2e [%g, %g] peak %g evals %d fail %d %s%s%s\n", c.label.c_str(),
                c.nc3d, r.nc, (r.nc - c.nc3d) / c.nc3d, r.t_begin_s, r.t_end_s, r.t_peak_s, r.rate_evaluations,
                r.overlap_failures, nc3d_status_name(r.status), r.frame_rotated ? " rotated" : "",
                r.window_limited ? " window_limited" : "");
    INFO(c.label << ": CARA " << c.nc3d << ", cavoid " << r.nc << " (" << nc3d_status_name(r.status) << ")");
    CHECK(r.converged());
    if (not_reproducible_from_cdm(c.label)) continue;
    ++compared;
    if (compared_with_monte_carlo(c.label)) {
      CHECK(r.nc >= c.mc_lo95);
      CHECK(r.nc <= c.mc_hi95);
      continue;
    }
    CHECK(rel <= cara_nc_rel);
  }
  CHECK(compared == 20);
}
