#include "cavoid/electrostatic/debye_sweep.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cavoid/electrostatic/wang_schaub_cases.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
/// The required agreement of the two verification methods [m].
constexpr double methods_agree_m = 1e-9;

ChargeSchedule eq65_plan() {
  return plan_three_phase(wang_schaub::eq65_state(), wang_schaub::eq64_pair(), wang_schaub::eq64_request());
}
}  // namespace

TEST_CASE("the Debye sweep grid: even and geometric spacing, one point, bad ranges", "[charge][debye]") {
  const DebyeSweepGrid even{10.0, 30.0, 3, false}, geometric{10.0, 1000.0, 3, true}, one{50.0, 50.0, 1, true};
  CHECK(even.at(1) == 20.0);
  CHECK_THAT(geometric.at(1), WithinRel(100.0, 1e-15));
  CHECK(geometric.at(2) == 1000.0);
  CHECK(one.at(0) == 50.0);
  CHECK_NOTHROW(one.validate());
  CHECK_THROWS_WITH((DebyeSweepGrid{100.0, 10.0, 5, false}.validate()), Catch::Contains("above its end"));
  CHECK_THROWS_AS((DebyeSweepGrid{0.0, 10.0, 5, false}.validate()), invalid_argument);
  CHECK_THROWS_AS((DebyeSweepGrid{std::nan(""), 10.0, 5, false}.validate()), invalid_argument);
  CHECK_THROWS_AS((DebyeSweepGrid{1.0, INFINITY, 5, false}.validate()), invalid_argument);
  CHECK_THROWS_AS((DebyeSweepGrid{1.0, 10.0, 0, false}.validate()), invalid_argument);
  CHECK_THROWS_AS((DebyeSweepGrid{1.0, 10.0, max_debye_sweep_points + 1, false}.validate()), invalid_argument);
}

TEST_CASE("a geometric Debye grid over the whole double range stays finite and inside it", "[charge][debye]") {
  // cavoid-charge sweep --kind debye --log --from 1e-30 --to 1.7e308 once wrote debye_m = inf
  // (to / from overflowed).
  const DebyeSweepGrid wide{1e-30, 1.7e308, 5, true};
  REQUIRE_NOTHROW(wide.validate());
  double previous = 0.0;
  for (int k = 0; k < wide.points; ++k) {
    INFO("k = " << k << ": " << wide.at(k));
    CHECK(std::isfinite(wide.at(k)));
    CHECK(wide.at(k) > previous);
    previous = wide.at(k);
  }
  // The middle point is the geometric mean, 10^((-30 + 308.23) / 2).
  CHECK_THAT(std::log10(wide.at(2)), WithinRel(0.5 * (-30.0 + std::log10(1.7e308)), 1e-13));
}

TEST_CASE("the Debye sweep flies the schedule at each length, as a single flight does", "[charge][debye]") {
  const ChargeSchedule s = eq65_plan();
  std::vector<DebyeSweepPoint> rows;
  const DebyeSweepGrid grid{5.0, 5000.0, 7, true};
  sweep_debye_length(s, wang_schaub::eq64_pair(), 15.0, 7.0, grid, {},
                     [&](const DebyeSweepPoint& p) { rows.push_back(p); });
  REQUIRE(rows.size() == 7);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SimulationResult c = simulate_schedule(s, rows[k].debye_m);
    INFO("lambda " << rows[k].debye_m << ": r_min " << rows[k].flight.r_min_m << " vs CVODE " << c.r_min_m);
    CHECK(rows[k].debye_m == grid.at(static_cast<int>(k)));
    CHECK_THAT(rows[k].flight.r_min_m, WithinAbs(c.r_min_m, methods_agree_m));
    CHECK(!rows[k].compensated);
    // Shielding only weakens the force: the closest approach falls below gamma r_s, and
    // less so as lambda grows (the paper's Fig. 11).
    CHECK(rows[k].flight.r_min_m < 7.0);
    if (k > 0) CHECK(rows[k].flight.r_min_m > rows[k - 1].flight.r_min_m);
  }
}

TEST_CASE("Debye compensation through the quadrature gives CVODE's schedule to 1e-9 m", "[charge][debye][cvode]") {
  const ChargeSchedule ideal = eq65_plan();
  for (double debye : {20.0, 50.0, 500.0}) {
    CompensationOptions by_quadrature, by_cvode;
    by_cvode.integrator = FlightIntegrator::cvode;
    by_cvode.simulation.cvode.relative_tolerance = 1e-13;
    by_cvode.simulation.cvode.absolute_tolerance = 1e-15;
    const auto q = compensate_debye(ideal, wang_schaub::eq64_pair(), 15.0, 7.0, debye, by_quadrature);
    const auto c = compensate_debye(ideal, wang_schaub::eq64_pair(), 15.0, 7.0, debye, by_cvode);
    REQUIRE(q.converged);
    REQUIRE(c.converged);
    // The quadrature's compensated schedule flown by (tight) CVODE meets the targets.
    SimulationOptions tight = by_cvode.simulation;
    const SimulationResult check = simulate_schedule(q.schedule, debye, tight);
    INFO("lambda " << debye << ": CVODE flight of the quadrature's schedule: r_min " << check.r_min_m << ", |r_E| "
                   << check.at_E.r_m.norm() << "; iterations " << q.iterations << " vs " << c.iterations);
    CHECK_THAT(check.r_min_m, WithinAbs(7.0, methods_agree_m));
    CHECK_THAT(check.at_E.r_m.norm(), WithinAbs(15.0, methods_agree_m));
    // And both shootings land on the same schedule (the minimum-norm correction is unique).
    CHECK_THAT(q.schedule.t_B_s, WithinRel(c.schedule.t_B_s, 1e-7));
    CHECK_THAT(q.schedule.t_II_s, WithinRel(c.schedule.t_II_s, 1e-7));
    CHECK_THAT(q.schedule.mu_II_m3ps2, WithinRel(c.schedule.mu_II_m3ps2, 1e-7));
    CHECK_THAT(q.schedule.mu_III_m3ps2, WithinRel(c.schedule.mu_III_m3ps2, 1e-7));
  }
}

TEST_CASE("a compensated Debye sweep reports each row's compensation", "[charge][debye]") {
  const ChargeSchedule s = eq65_plan();
  DebyeSweepOptions options;
  options.compensate = true;
  int rows = 0;
  sweep_debye_length(s, wang_schaub::eq64_pair(), 15.0, 7.0, DebyeSweepGrid{30.0, 300.0, 3, true}, options,
                     [&](const DebyeSweepPoint& p) {
                       REQUIRE(p.compensated);
                       CHECK(p.compensated->converged);
                       CHECK_THAT(p.compensated->check.r_min_m, WithinAbs(7.0, methods_agree_m));
                       CHECK(p.compensated->extra_J2_c2 > 0.0);  // shielding costs charge
                       ++rows;
                     });
  CHECK(rows == 3);
}
