// Usage checks of the 2-D Pc (conjunction/pc_usage.hpp) against CARA's ViolationsPc2D codes,
// and on synthetic cases where the answer is known.
#include "cavoid/conjunction/pc_usage.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/synthetic_conjunction.hpp"

using namespace cavoid;

TEST_CASE("2-D usage flags are non-empty exactly where CARA's ViolationsPc2D is non-zero", "[conjunction][usage]") {
  const std::string dir = std::string(CAVOID_CDM_DATA_DIR) + "/cara-pc/";
  std::ifstream in(dir + "expected.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  int rows = 0, flagged = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) c.push_back(cell);
    REQUIRE(c.size() >= 12);
    const bool cara_violation = std::stoi(c[11]) != 0;
    const Pc2dUsage u = pc_2d_usage(read_conjunction(dir + c[0]), std::stod(c[1]));
    INFO(c[0] << ": CARA code " << c[11] << ", cavoid [" << u.flag_list() << "], extended " << u.extended << ", offset "
              << u.offset << ", inaccurate " << u.inaccurate << ", ln(Nc2D/Pc2D) ~ " << u.log_correction);
    CHECK(u.any() == cara_violation);
    CHECK(u.curvilinear_converged);
    flagged += u.any() ? 1 : 0;
    ++rows;
  }
  CHECK(rows == 11);
  CHECK(flagged == 6);
}

TEST_CASE("2-D usage: a fast LEO crossing passes; a non-positive-definite covariance is flagged",
          "[conjunction][usage]") {
  Conjunction c = test::synthetic_conjunction(Vector3d(60, 0, 40), Vector3d(20, 80, 15), Vector3d(25, 90, 20));
  const Pc2dUsage ok = pc_2d_usage(c, 10.0);
  INFO("[" << ok.flag_list() << "] extended " << ok.extended << " offset " << ok.offset << " inaccurate "
           << ok.inaccurate);
  CHECK(ok.flag_list().empty());
  // A 60 degree crossing at 7.5 km/s lasts milliseconds: the indicators are tiny.
  CHECK(ok.extended < 1e-4);
  CHECK(ok.offset < 1e-4);
  // Object 2's radial/in-track block made indefinite (correlation > 1).
  c.object2.covariance_rtn(0, 1) = c.object2.covariance_rtn(1, 0) = 2.0 * 25.0 * 90.0;
  const Pc2dUsage bad = pc_2d_usage(c, 10.0);
  CHECK_FALSE(bad.npd_object1);
  CHECK(bad.npd_object2);
  CHECK(bad.flag_list().find("npd_object2") != std::string::npos);
  CHECK_THROWS_AS(pc_2d_usage(c, 0.0), invalid_argument);
}
