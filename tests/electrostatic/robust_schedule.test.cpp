#include "cavoid/electrostatic/robust_schedule.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "cavoid/electrostatic/wang_schaub_cases.hpp"

using namespace cavoid;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double rho_m = 7.0, r_o_m = 15.0;
/// Golden section locates a smooth minimum to sqrt(eps) in log lambda, so its r_min to
/// ~eps relative; the dense grid's own spacing adds nothing below the found minimum.
constexpr double worst_agreement_m = 1e-9;
/// The compensation meets gamma r_s to its scaled tolerance 1e-9.
constexpr double feasibility_m = 1e-9 * rho_m;

ChargeSchedule eq65_plan() {
  return plan_three_phase(wang_schaub::eq65_state(), wang_schaub::eq64_pair(), wang_schaub::eq64_request());
}
/// The smallest r_min on a dense log grid of `points` over [from, to] (and inf if asked).
double dense_min(const ChargeSchedule& s, double from, double to, int points, bool with_inf) {
  double m = with_inf ? fly_schedule_shielded(s, constants::no_shielding).r_min_m : INFINITY;
  for (int k = 0; k < points; ++k)
    m = std::min(m, fly_schedule_shielded(s, from * std::pow(to / from, double(k) / (points - 1))).r_min_m);
  return m;
}
}  // namespace

TEST_CASE("the worst Debye length of a schedule is the minimum of a dense sweep", "[charge][robust]") {
  const ChargeSchedule ideal = eq65_plan();
  // The ideal schedule is worst at the shortest length (the paper's Fig. 11 trend).
  RobustDebyeRequest q;
  q.from_m = 10.0, q.to_m = 1000.0;
  const WorstDebye w = worst_debye_length(ideal, q);
  CHECK(w.debye_m == 10.0);
  CHECK_THAT(w.r_min_m, WithinAbs(dense_min(ideal, 10.0, 1000.0, 2000, false), worst_agreement_m));
  // A schedule compensated at 50 m, searched over [10 m, inf]: the grid, the refinement and
  // the unshielded end must agree with 2000 points.
  const auto c = compensate_debye(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, 50.0);
  REQUIRE(c.converged);
  q.to_m = constants::no_shielding;
  const WorstDebye wc = worst_debye_length(c.schedule, q);
  INFO("worst at " << wc.debye_m << " m: r_min " << wc.r_min_m << " in " << wc.flights << " flights");
  CHECK_THAT(wc.r_min_m, WithinAbs(dense_min(c.schedule, 10.0, 1e7, 2000, true), worst_agreement_m));
  CHECK(wc.flights < 100);
}

TEST_CASE("the robust schedule keeps gamma r_s over the whole Debye range", "[charge][robust]") {
  const ChargeSchedule ideal = eq65_plan();
  for (double from : {30.0, 5.0}) {
    RobustDebyeRequest q;
    q.from_m = from;
    const RobustSchedule r = plan_debye_robust(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, q);
    const double dense = dense_min(r.schedule, from, from * 1e6, 1000, true);
    INFO("L0 " << from << ": design " << r.design_debye_m << " m, worst " << r.worst.debye_m << " m r_min "
               << r.worst.r_min_m << ", dense sweep min " << dense << ", extra J2 " << r.extra_J2_c2 * 1e12 << " uC^2");
    CHECK(r.worst.r_min_m >= rho_m - feasibility_m);
    CHECK(dense >= rho_m - feasibility_m);
    CHECK_THAT(r.check_at_worst.r_min_m, WithinAbs(r.worst.r_min_m, 1e-12));
    CHECK(r.extra_J2_c2 > 0.0);  // robustness costs charge
    CHECK(r.extra_J1_c2 >= 0.0);
  }
  // A shorter L0 costs more.
  RobustDebyeRequest at30, at5;
  at30.from_m = 30.0, at5.from_m = 5.0;
  CHECK(plan_debye_robust(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, at5).extra_J2_c2 >
        plan_debye_robust(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, at30).extra_J2_c2);
}

TEST_CASE("no robust schedule is a no_solution naming the Debye length, bad ranges are bad input", "[charge][robust]") {
  const ChargeSchedule ideal = eq65_plan();
  RobustDebyeRequest q;
  q.from_m = 0.3;  // shielding within 0.3 m leaves no force to steer with
  CHECK_THROWS_AS(plan_debye_robust(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, q), no_solution);
  CHECK_THROWS_WITH(plan_debye_robust(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, q),
                    Contains("no robust schedule") && Contains("lambda_d = 0."));
  q.from_m = 30.0, q.to_m = 10.0;
  CHECK_THROWS_AS(plan_debye_robust(ideal, wang_schaub::eq64_pair(), r_o_m, rho_m, q), invalid_argument);
  q.to_m = std::nan("");
  CHECK_THROWS_AS(worst_debye_length(ideal, q), invalid_argument);
  q.from_m = -1.0, q.to_m = 10.0;
  CHECK_THROWS_AS(worst_debye_length(ideal, q), invalid_argument);
}
