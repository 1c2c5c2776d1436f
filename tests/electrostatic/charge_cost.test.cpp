#include "cavoid/electrostatic/charge_cost.hpp"

#include <catch2/catch.hpp>

#include "cavoid/electrostatic/charge_sweeps.hpp"
#include "cavoid/electrostatic/wang_schaub_cases.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const TwoCraftState eq65 = wang_schaub::eq65_state();
const TwoCraftState eq67 = wang_schaub::eq67_state();
const ChargedPair pair50 = wang_schaub::eq64_pair();
/// The golden section locates log|mu_I| to 1e-10 (charge_cost.cpp); at the J1 kink
/// Q_I - |Q_II| moves by O(1) times that, so 1e-6 relative is a wide margin.
constexpr double optimum_rel = 1e-6;
/// The optimiser's range starts 1e-9 relative above |mu_I,c| (charge_cost.cpp); J2 is
/// continuous there, and 1e-6 relative is the margin for that offset.
constexpr double edge_rel = 1e-6;
/// A dense sweep can tie the optimum to rounding: costs are compared to 1e-9 relative.
constexpr double sweep_tie_rel = 1e-9;
}  // namespace

TEST_CASE("Fig. 10 case: the J1 optimum is inside the range at Q_I = |Q_II|", "[charge][cost]") {
  const MuIOptimum o = optimize_mu_I(eq67, pair50, wang_schaub::eq64_request(), ChargeCost::j1);
  CHECK_FALSE(o.on_lower_edge);
  CHECK_FALSE(o.on_upper_edge);
  CHECK_THAT(o.schedule.Q_I_c2, WithinRel(std::abs(o.schedule.Q_II_c2), optimum_rel));
  // No point of a dense sweep does better.
  const auto sweep = sweep_mu_I(eq67, pair50, wang_schaub::eq64_request(), 0, 0, 400);
  REQUIRE(sweep.size() >= 390);
  for (const auto& p : sweep) {
    INFO("|mu_I| = " << p.mu_I_abs_m3ps2 << ": J1 " << p.schedule.J1_c2() << " against the optimum " << o.cost_c2);
    CHECK(p.schedule.J1_c2() >= o.cost_c2 * (1 - sweep_tie_rel));
  }
}

TEST_CASE("Fig. 10 case: the J2 optimum is at the edge - the circular transition", "[charge][cost]") {
  const MuIOptimum o = optimize_mu_I(eq67, pair50, wang_schaub::eq64_request(), ChargeCost::j2);
  CHECK(o.on_lower_edge);
  const ScheduleRequest circular = wang_schaub::eq64_request(-0.01, ScheduleBranch::circular);
  const ChargeSchedule c = plan_three_phase(eq67, pair50, circular);
  CHECK_THAT(o.cost_c2, WithinRel(c.J2_c2(), edge_rel));
}

TEST_CASE("d < d*: the J1 optimum is the circular transition (the paper states the reverse)", "[charge][cost]") {
  const MuIOptimum o = optimize_mu_I(eq65, pair50, wang_schaub::eq64_request(), ChargeCost::j1);
  CHECK(o.on_lower_edge);
  CHECK(o.schedule.Q_I_c2 > std::abs(o.schedule.Q_II_c2));
  CHECK_THROWS_AS(
      optimize_mu_I(eq65, pair50, wang_schaub::eq64_request(-0.01, ScheduleBranch::circular), ChargeCost::j1),
      cavoid::invalid_argument);
}

TEST_CASE("Fig. 8 sweep: |Q_II| > Q_I occurs only for d > d*", "[charge][sweep]") {
  // Eq. (62): R2 = (20, d, 0), V2 = (-0.03, 0, 0), r_o = 15, r_s = 5.
  const TwoCraftState base = wang_schaub::eq62_state(1.0);
  ScheduleRequest q = wang_schaub::eq64_request();
  q.r_s_m = wang_schaub::eq62_r_s_m;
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
