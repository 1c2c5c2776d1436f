#include "cavoid/electrostatic/charge_cost.hpp"

#include <catch2/catch.hpp>

#include "cavoid/electrostatic/charge_sweeps.hpp"
#include "tolerances.hpp"
#include "wang_schaub_cases.hpp"

using namespace cavoid;

using test::eq65;
using test::eq67;
using test::pair50;

TEST_CASE("Fig. 10 case: the J1 optimum is inside the range at Q_I = |Q_II|", "[charge][cost]") {
  const MuIOptimum o = optimize_mu_I(eq67, pair50, ScheduleRequest{}, ChargeCost::j1);
  CHECK_FALSE(o.on_lower_edge);
  CHECK_FALSE(o.on_upper_edge);
  CHECK(test::close(o.schedule.Q_I_c2, std::abs(o.schedule.Q_II_c2), 1e-6));
  // No point of a dense sweep does better.
  const auto sweep = sweep_mu_I(eq67, pair50, ScheduleRequest{}, 0, 0, 400);
  REQUIRE(sweep.size() >= 390);
  for (const auto& p : sweep) CHECK(p.schedule.J1_c2() >= o.cost_c2 * (1 - 1e-9));
}

TEST_CASE("Fig. 10 case: the J2 optimum is at the edge - the circular transition", "[charge][cost]") {
  const MuIOptimum o = optimize_mu_I(eq67, pair50, ScheduleRequest{}, ChargeCost::j2);
  CHECK(o.on_lower_edge);
  ScheduleRequest circular;
  circular.branch = ScheduleBranch::circular;
  const ChargeSchedule c = plan_three_phase(eq67, pair50, circular);
  CHECK(test::close(o.cost_c2, c.J2_c2(), 1e-6));
}

TEST_CASE("d < d*: the J1 optimum is the circular transition (the paper states the reverse)", "[charge][cost]") {
  const MuIOptimum o = optimize_mu_I(eq65, pair50, ScheduleRequest{}, ChargeCost::j1);
  CHECK(o.on_lower_edge);
  CHECK(o.schedule.Q_I_c2 > std::abs(o.schedule.Q_II_c2));
  CHECK_THROWS_AS(optimize_mu_I(
                      eq65, pair50,
                      [] {
                        ScheduleRequest q;
                        q.branch = ScheduleBranch::circular;
                        return q;
                      }(),
                      ChargeCost::j1),
                  cavoid::invalid_argument);
}

TEST_CASE("Fig. 8 sweep: |Q_II| > Q_I occurs only for d > d*", "[charge][sweep]") {
  // Eq. (62): R2 = (20, d, 0), V2 = (-0.03, 0, 0), r_o = 15, r_s = 5.
  const TwoCraftState base{Vector3d::Zero(), Vector3d::Zero(), Vector3d(20, 1, 0), Vector3d(-0.03, 0, 0)};
  ScheduleRequest q;
  q.r_s_m = 5;
  const double d_star = critical_impact_parameter_m(15, 5);
  const auto rows = sweep_impact_parameter(base, pair50, q, 0.2, 4.9, 60, {1.0, 1.05, 1.2, 1.5, 2, 3});
  int above = 0, general = 0;
  for (const auto& r : rows) {
    if (r.circular) continue;  // Fig. 8(b) is about the general solutions
    ++general;
    if (std::abs(r.Q_II_c2) > r.Q_I_c2) {
      ++above;
      CHECK(r.d_m > d_star);
    }
  }
  CHECK(general > 100);
  CHECK(above > 0);
}
