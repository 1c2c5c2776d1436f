#include "cavoid/electrostatic/charge_schedule.hpp"

#include <catch2/catch.hpp>

#include "cavoid/electrostatic/charged_simulation.hpp"
#include "tolerances.hpp"
#include "wang_schaub_cases.hpp"

using namespace cavoid;
using test::eq65;
using test::pair50;
using test::request;

namespace {
/// Symmetry of a returned schedule, checked by conic propagation (exit radius r_o, exit
/// velocity parallel to the entry velocity): rounding of a few conic evaluations.
constexpr double symmetry_tolerance = 1e-9;
}  // namespace

TEST_CASE("trigger point A of the Eq. (65) drift", "[charge][schedule]") {
  const TriggerPoint a = find_trigger_point(eq65.relative(), 15.0);
  CHECK(test::close(a.at_A.r_m.norm(), 15.0, test::closed_form_rel));
  CHECK(test::close(a.t_A_s, (16.0 - std::sqrt(216.0)) / 0.02, test::closed_form_rel));  // (-16 + 0.02 t)^2 + 9 = 225
  CHECK(test::close(a.impact_parameter_m, 3.0, test::closed_form_rel));
}

TEST_CASE("mu_I = -0.01: every branch returns a symmetric schedule with r_min = gamma r_s", "[charge][schedule]") {
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis, ScheduleBranch::circular}) {
    const ChargeSchedule s = plan_three_phase(eq65, pair50, request(-0.01, branch));
    INFO(branch_name(branch) << ": t_B " << s.t_B_s << " t_II " << s.t_II_s << " Q_II " << s.Q_II_c2 * 1e12);
    CHECK(s.exit_radius_error_m <= symmetry_tolerance);
    CHECK(s.exit_direction_error_rad <= symmetry_tolerance);
    CHECK(s.mu_II_m3ps2 > 0.0);
    CHECK(s.Q_I_c2 == s.Q_III_c2);
    CHECK(s.t_B_s == s.t_III_s);
    if (branch == ScheduleBranch::apoapsis) {
      CHECK(s.t_B_s > s.t_periapsis_I_s);  // the search stayed on its side of t_p,I
      CHECK(s.r_min_ideal_m > 7.0);        // Theorem 1: r_p,I, conservative
    } else {
      CHECK(test::close(s.r_min_ideal_m, 7.0, 1e-10));
    }
    if (branch == ScheduleBranch::periapsis) CHECK(s.t_B_s < s.t_periapsis_I_s);
  }
}

TEST_CASE("mu_I = -0.01 agrees with an independent re-derivation", "[charge][schedule]") {
  // Values from a separate scipy implementation written from the equations for this
  // project (not from the paper), printed to 6 significant digits.
  const ChargeSchedule p = plan_three_phase(eq65, pair50, request(-0.01));
  CHECK(test::close(p.t_B_s, 245.998, 5e-6));
  CHECK(test::close(p.t_II_s, 3082.57, 5e-6));
  CHECK(test::close(p.Q_II_c2 * 1e12, -0.610798, 5e-6));
  const ChargeSchedule a = plan_three_phase(eq65, pair50, request(-0.01, ScheduleBranch::apoapsis));
  CHECK(test::close(a.t_B_s, 342.306, 5e-6));
  CHECK(test::close(a.r_D_m, 18.0000, 5e-6));
  CHECK(test::close(a.Q_II_c2 * 1e12, -0.993167, 5e-6));
}

TEST_CASE("Table 1 is reproduced with mu_I = -0.008 - not the -0.01 the text states", "[charge][schedule][paper]") {
  // Table 1: sim 1 (periapsis) t_B 291.42 s, r_D 7.00 m, Q_II -6.480 uC^2; sim 2 (apoapsis)
  // t_B 391.61 s, r_D 15.64 m, Q_II -1.036 uC^2. With mu_I = -0.008 cavoid gives 291.514 /
  // 7.000 / -0.6483 and 391.557 / 15.632 / -1.0353: all within 0.07 % except sim 1's Q_II,
  // which is ten times ours (a misprint: -6.48 uC^2 would need r_p,II <= h^2/mu_II = 1.55 m).
  // Fitting mu_I to each printed number alone gives -0.00797 ... -0.00801, so the residue
  // is the paper's own numerical tolerance (it integrated with variable-step RK4), not a
  // different model; the test allows 0.1 %.
  const double table_rel = 1e-3;
  const ChargeSchedule p = plan_three_phase(eq65, pair50, request(-0.008));
  CHECK(test::close(p.t_B_s, 291.42, table_rel));
  CHECK(std::abs(p.r_D_m - 7.00) <= 0.005);
  CHECK(test::close(p.Q_II_c2 * 1e12, -6.480 / 10.0, table_rel));
  const ChargeSchedule a = plan_three_phase(eq65, pair50, request(-0.008, ScheduleBranch::apoapsis));
  CHECK(test::close(a.t_B_s, 391.61, table_rel));
  CHECK(test::close(a.r_D_m, 15.64, table_rel));
  CHECK(test::close(a.Q_II_c2 * 1e12, -1.036, table_rel));
  // ... while mu_I = -0.01 (the text's value) is far from the table:
  const ChargeSchedule stated = plan_three_phase(eq65, pair50, request(-0.01));
  CHECK(std::abs(stated.t_B_s - 291.42) > 40.0);
}

TEST_CASE("d* = 3.2733 m for r_o = 15 m and r_s = 5 m (Theorem 3)", "[charge][paper]") {
  CHECK(std::abs(critical_impact_parameter_m(15, 5) - 3.2733) <= 5e-5);
}

TEST_CASE("Theorem 3 corrected: |mu_I,c| > mu_II,c exactly when d < d*", "[charge][schedule]") {
  // Eq. (62): R2 = (20, d, 0), V2 = (-0.03, 0, 0), r_o = 15, r_s = 5.
  const double d_star = critical_impact_parameter_m(15, 5);
  ScheduleRequest q = request(-1, ScheduleBranch::circular);
  q.r_s_m = 5;
  for (double d : {1.0, 2.0, 3.0, 3.27, 3.28, 4.0, 4.9}) {
    const TwoCraftState s{Vector3d::Zero(), Vector3d::Zero(), Vector3d(20, d, 0), Vector3d(-0.03, 0, 0)};
    const ChargeSchedule c = plan_three_phase(s, pair50, q);
    INFO("d = " << d << ": mu_I,c " << c.mu_I_m3ps2 << ", mu_II,c " << c.mu_II_m3ps2);
    CHECK((std::abs(c.mu_I_m3ps2) > c.mu_II_m3ps2) == (d < d_star));
    // Eq. (53) is the vector Eq. (24) in the Eq. (52) frame.
    const double eq53 = 15 * 0.03 * 0.03 * (d * d - 25) / (2 * 5 * (15 - 5));
    CHECK(test::close(c.mu_I_m3ps2, eq53, 1e-12));
    CHECK(test::close(c.Q_I_c2, minimum_phase_I_charge_product_c2(pair50, 15, 5, d, 0.03), 1e-12));
  }
}

TEST_CASE("Eq. (63) corrected inverts Eq. (61)", "[charge]") {
  // The largest speed a charge product Q_max can turn is the speed whose Q_I,c is Q_max.
  const double q_max = 10e-12, d = 3, r_o = 15, r_s = 5;
  const double v_max = maximum_relative_speed_mps(pair50, q_max, r_o, r_s, d);
  CHECK(test::close(minimum_phase_I_charge_product_c2(pair50, r_o, r_s, d, v_max), q_max, 1e-12));
  CHECK(v_max > 0.0);
}

TEST_CASE("the periapsis branch tends to the circular transition as |mu_I| -> |mu_I,c|", "[charge][schedule]") {
  const ChargeSchedule c = plan_three_phase(eq65, pair50, request(0, ScheduleBranch::circular));
  const ChargeSchedule p = plan_three_phase(eq65, pair50, request(c.mu_I_m3ps2 * (1 + 1e-7)));
  CHECK(test::close(p.Q_II_c2, c.Q_II_c2, 1e-3));
  CHECK(test::close(p.t_B_s, c.t_B_s, 1e-3));
  CHECK(test::close(p.t_II_s, c.t_II_s, 1e-3));
}

TEST_CASE("planning rejects bad input - naming the value", "[charge][errors]") {
  using Catch::Matchers::Contains;
  ScheduleRequest q = request(-0.01);
  q.r_s_m = 15;
  CHECK_THROWS_WITH(plan_three_phase(eq65, pair50, q), Contains("gamma r_s = 15"));
  CHECK_THROWS_WITH(plan_three_phase(eq65, pair50, request(-0.001)), Contains("below the minimum |mu_I,c|"));
  CHECK_THROWS_WITH(plan_three_phase(eq65, pair50, request(0.01)), Contains("mu_I_m3ps2 = 0.01"));
  TwoCraftState receding = eq65;
  receding.v2_mps = Vector3d(-0.02, 0, 0);
  CHECK_THROWS_WITH(plan_three_phase(receding, pair50, request(-0.01)), Contains("never reaches r_o"));
  TwoCraftState wide = eq65;
  wide.r2_m = Vector3d(-16, 8, 0);
  CHECK_THROWS_WITH(plan_three_phase(wide, pair50, request(-0.01)), Contains("impact parameter d = 8"));
  CHECK_THROWS_WITH(plan_three_phase(eq65, ChargedPair{0, 50}, request(-0.01)), Contains("m1_kg = 0"));
  CHECK_THROWS_WITH(plan_three_phase(eq65, pair50, request(std::nan(""))), Contains("mu_I_m3ps2 = nan"));
  ScheduleRequest low_gamma = request(-0.01);
  low_gamma.gamma = 0.5;
  CHECK_THROWS_WITH(plan_three_phase(eq65, pair50, low_gamma), Contains("gamma = 0.5"));
}
