#include "cavoid/electrostatic/charge_cost.hpp"

#include <catch2/catch.hpp>
#include <string>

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
  const MuIOptimum o = optimise_mu_I(eq67, pair50, wang_schaub::eq64_request(), ChargeCost::j1);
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
  const MuIOptimum o = optimise_mu_I(eq67, pair50, wang_schaub::eq64_request(), ChargeCost::j2);
  CHECK(o.on_lower_edge);
  const ScheduleRequest circular = wang_schaub::eq64_request(-0.01, ScheduleBranch::circular);
  const ChargeSchedule c = plan_three_phase(eq67, pair50, circular);
  CHECK_THAT(o.cost_c2, WithinRel(c.J2_c2(), edge_rel));
}

TEST_CASE("d < d*: the J1 optimum is the circular transition (the paper states the reverse)", "[charge][cost]") {
  const MuIOptimum o = optimise_mu_I(eq65, pair50, wang_schaub::eq64_request(), ChargeCost::j1);
  CHECK(o.on_lower_edge);
  CHECK(o.schedule.Q_I_c2 > std::abs(o.schedule.Q_II_c2));
  CHECK_THROWS_AS(
      optimise_mu_I(eq65, pair50, wang_schaub::eq64_request(-0.01, ScheduleBranch::circular), ChargeCost::j1),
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

TEST_CASE("sweeps give one point per value asked, infeasible ones with their status", "[charge][sweep]") {
  // The apoapsis branch of the Fig. 10 case has no schedule for a
  // strong Phase I (no root of r_p,II = gamma r_s with an elliptic Phase II).
  const ScheduleRequest apoapsis = wang_schaub::eq64_request(-0.01, ScheduleBranch::apoapsis);
  const double mu_c = std::abs(circular_mu_I(find_trigger_point(eq67.relative(), 15.0).at_A, 7.0));
  int ok = 0, none = 0, count = 0;
  double first = 0, last = 0;
  sweep_mu_I(eq67, pair50, apoapsis, 0, 1e4 * mu_c, 40, [&](const MuIPoint& p) {
    if (count == 0) first = p.mu_I_abs_m3ps2;
    last = p.mu_I_abs_m3ps2;
    ++count;
    if (p.status == SweepPointStatus::ok) {
      ++ok;
    } else {
      ++none;
      INFO(p.reason);
      CHECK(p.reason.find("no apoapsis-branch schedule exists") != std::string::npos);
    }
  });
  INFO("ok " << ok << ", no_solution " << none);
  CHECK(count == 40);
  CHECK(ok > 0);
  CHECK(none > 0);
  CHECK(first == mu_c);  // the default lower end is |mu_I,c| itself
  CHECK(last == 1e4 * mu_c);
  // Two points: both ends.
  CHECK(sweep_mu_I(eq67, pair50, wang_schaub::eq64_request(), 0.01, 0.02, 2).size() == 2);
  // The Fig. 8 sweep writes its 1.0 x Q_I,c periapsis row: the circular transition.
  ScheduleRequest q = wang_schaub::eq64_request();
  q.r_s_m = wang_schaub::eq62_r_s_m;
  const auto rows = sweep_impact_parameter(wang_schaub::eq62_state(1.0), pair50, q, 1.0, 2.0, 2, {1.0, 2.0}, false);
  REQUIRE(rows.size() == 2 * 3);
  CHECK(rows[1].status == SweepPointStatus::ok);
  CHECK_FALSE(rows[1].circular);
  CHECK_THAT(rows[1].Q_I_c2, WithinRel(rows[0].Q_I_c2, test::closed_form_rel));
  CHECK_THAT(rows[1].Q_II_c2, WithinRel(rows[0].Q_II_c2, test::closed_form_rel));
}
