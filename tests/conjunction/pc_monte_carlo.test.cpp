// Monte Carlo Pc (conjunction/pc_monte_carlo.hpp): an analytic case (rectilinear motion, where
// the 2-D Pc is exact), CARA's Monte Carlo intervals on the high-Pc cases, reproducibility
// across thread counts, and the rejection test's conservatism (same hits without it).
#include "cavoid/conjunction/pc_monte_carlo.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/synthetic_conjunction.hpp"

using namespace cavoid;

namespace {
const std::string data_dir = CAVOID_CDM_DATA_DIR;

bool intervals_overlap(const PcMonteCarloResult& r, double lo, double hi) { return r.lower95 <= hi && lo <= r.upper95; }

/// A rectilinear crossing: mu = 1 m^3/s^2 makes gravity negligible (1e-14 m/s^2 at 7000 km:
/// 1e-9 m over the +-600 s window), no velocity uncertainty, Cartesian sampling: the exact
/// collision probability is then the 2-D Pc of the encounter plane.
Conjunction rectilinear_case() {
  Conjunction c = test::synthetic_conjunction(Vector3d(30, 0, 20), Vector3d(20, 60, 15), Vector3d(25, 80, 20));
  for (auto* o : {&c.object1, &c.object2}) o->covariance_rtn.bottomRightCorner<3, 3>().setZero();
  return c;
}
}  // namespace

TEST_CASE("Monte Carlo: rectilinear motion agrees with the 2-D Pc within its interval", "[conjunction][monte_carlo]") {
  const Conjunction c = rectilinear_case();
  const double hbr = 10.0;
  const double pc2d = conjunction_pc(c, hbr).pc.pc;
  PcMonteCarloOptions o;
  o.mu_m3ps2 = 1.0;
  o.sample_equinoctial = false;
  o.relative_accuracy = 0.03;
  o.seed = 7;
  // The encounter lasts well under a second; +-600 s keeps the exact step's grid short.
  o.window_start_s = -600.0;
  o.window_end_s = 600.0;
  const PcMonteCarloResult r = pc_monte_carlo(c, hbr, o);
  INFO("2-D Pc " << pc2d << ", MC " << r.pc << " [" << r.lower95 << ", " << r.upper95 << "] in " << r.trials);
  REQUIRE(pc2d > 1e-3);
  CHECK(r.accuracy_reached);
  CHECK(r.lower95 <= pc2d);
  CHECK(pc2d <= r.upper95);
  CHECK(r.unconverged_trials == 0);
}

TEST_CASE("Monte Carlo: CARA's high-Pc cases at the default accuracy", "[conjunction][monte_carlo][validation]") {
  struct Row {
    std::string path;
    double hbr, lo, hi;
  };
  // CARA's 95 % intervals: cara-pc/expected.csv (PcSDMCLo, PcSDMCHi) and
  // alfano-2009/cara_pc3d_monte_carlo.csv (CARA_PcMCLo95, CARA_PcMCHi95).
  const Row rows[] = {
      {"/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm", 10, 1.5368434855011789e-3,
       1.5982963552663189e-3},
      {"/alfano-2009/AlfanoTestCase01.cdm", 15, 0.216784601089679, 0.216946155301232},
      {"/alfano-2009/AlfanoTestCase05.cdm", 10, 0.044425717781909, 0.0445065285915099},
  };
  for (const Row& row : rows) {
    const PcMonteCarloResult r = pc_monte_carlo(read_conjunction(data_dir + row.path), row.hbr);
    INFO(row.path << ": " << r.pc << " [" << r.lower95 << ", " << r.upper95 << "] from " << r.hits << "/" << r.trials
                  << " against CARA [" << row.lo << ", " << row.hi << "]");
    CHECK(r.accuracy_reached);
    CHECK(intervals_overlap(r, row.lo, row.hi));
  }
}

TEST_CASE("Monte Carlo: the result does not depend on the number of threads", "[conjunction][monte_carlo]") {
  const Conjunction c =
      read_conjunction(data_dir + "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  PcMonteCarloOptions o;
  o.seed = 12345;
  o.threads = 1;
  const PcMonteCarloResult one = pc_monte_carlo(c, 10.0, o);
  o.threads = 3;
  const PcMonteCarloResult three = pc_monte_carlo(c, 10.0, o);
  CHECK(one.hits == three.hits);
  CHECK(one.trials == three.trials);
  o.seed = 12346;
  const PcMonteCarloResult other = pc_monte_carlo(c, 10.0, o);
  CHECK(other.hits != one.hits);  // a different seed draws other samples
}

TEST_CASE("Monte Carlo: the default window is Nc3D's integration window", "[conjunction][monte_carlo]") {
  const Conjunction c =
      read_conjunction(data_dir + "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  PcMonteCarloOptions o;
  o.max_trials = 8192;
  o.threads = 1;
  const PcMonteCarloResult r = pc_monte_carlo(c, 10.0, o);
  const Nc3dResult n = nc3d(c, 10.0);
  REQUIRE(n.converged());
  CHECK(r.window_from_nc3d);
  CHECK(r.window_start_s == n.t_begin_s);
  CHECK(r.window_end_s == n.t_end_s);
  o.nc3d_window = false;  // the nominal encounter segment: +-~1520 s here, against Nc3D's [-0.1, 0.5] s
  const PcMonteCarloResult seg = pc_monte_carlo(c, 10.0, o);
  CHECK_FALSE(seg.window_from_nc3d);
  CHECK(seg.window_start_s < -1000.0);
  CHECK(seg.window_end_s > 1000.0);
}

TEST_CASE("Monte Carlo: the rejection test never rejects a hit", "[conjunction][monte_carlo]") {
  // The same samples with and without the rejection test must give the same hits. Large HBRs
  // put many trials near the rejection boundary.
  const Conjunction c =
      read_conjunction(data_dir + "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  for (double hbr : {10.0, 60.0}) {
    PcMonteCarloOptions o;
    o.max_trials = 40000;
    o.relative_accuracy = 1e-6;  // run all max_trials
    o.threads = 2;
    const PcMonteCarloResult with = pc_monte_carlo(c, hbr, o);
    o.rejection_test = false;
    const PcMonteCarloResult without = pc_monte_carlo(c, hbr, o);
    INFO("HBR " << hbr << ": " << with.hits << " vs " << without.hits << ", exact trials " << with.exact_trials);
    CHECK(with.hits == without.hits);
    CHECK(with.hits > 0);
    // And it rejects all but about the hits (the exact step sees few trials that miss).
    CHECK(with.exact_trials <= 2 * with.hits + with.trials / 100);
  }
}

TEST_CASE("Monte Carlo: invalid input", "[conjunction][monte_carlo]") {
  const Conjunction c = rectilinear_case();
  PcMonteCarloOptions o;
  CHECK_THROWS_AS(pc_monte_carlo(c, 0.0, o), invalid_argument);
  o.relative_accuracy = 0.0;
  CHECK_THROWS_AS(pc_monte_carlo(c, 10.0, o), invalid_argument);
  o = {};
  o.max_trials = 0;
  CHECK_THROWS_AS(pc_monte_carlo(c, 10.0, o), invalid_argument);
  o = {};
  o.window_start_s = 10.0;
  CHECK_THROWS_AS(pc_monte_carlo(c, 10.0, o), invalid_argument);
  o.window_end_s = 5.0;
  CHECK_THROWS_AS(pc_monte_carlo(c, 10.0, o), invalid_argument);
}
