#include "cavoid/electrostatic/charge_schedule.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "cavoid/electrostatic/charge_sweeps.hpp"
#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/electrostatic/wang_schaub_cases.hpp"
#include "electrostatic/matchers.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const TwoCraftState eq65 = wang_schaub::eq65_state();
const ChargedPair pair50 = wang_schaub::eq64_pair();
ScheduleRequest request(double mu_I, ScheduleBranch branch = ScheduleBranch::periapsis) {
  return wang_schaub::eq64_request(mu_I, branch);
}
}  // namespace

namespace {
/// Symmetry of a returned schedule, checked by conic propagation (exit radius r_o, exit
/// velocity parallel to the entry velocity): rounding of a few conic evaluations.
constexpr double symmetry_tolerance = 1e-9;
/// r_min = gamma r_s: the t_B search stops at |r_p,II - gamma r_s| <= 1e-11 gamma r_s (the
/// request's relative_tolerance), or at the rounding limit (< 1e-6 gamma r_s, in practice
/// ~1e-11); checked to 1e-10 relative.
constexpr double r_min_rel = 1e-10;
/// Six printed significant digits: half a unit of the sixth digit is at most 5e-6 relative.
constexpr double six_digits_rel = 5e-6;
/// Theorem 3's d* printed to 5 significant digits in the paper: half a unit of the last [m].
constexpr double d_star_printed_abs_m = 5e-5;
/// The relative offset of |mu_I| above |mu_I,c| in the limit test, and the closeness it
/// buys: the periapsis schedule departs from the circular one like sqrt(offset) (3e-4 here),
/// so 1e-3 relative.
constexpr double near_circular_offset = 1e-7;
constexpr double near_circular_rel = 1e-3;
}  // namespace

TEST_CASE("trigger point A of the Eq. (65) drift", "[charge][schedule]") {
  const TriggerPoint a = find_trigger_point(eq65.relative(), 15.0);
  CHECK_THAT(a.at_A.r_m.norm(), WithinRel(15.0, test::closed_form_rel));
  CHECK_THAT(a.t_A_s,
             WithinRel((16.0 - std::sqrt(216.0)) / 0.02, test::closed_form_rel));  // (-16 + 0.02 t)^2 + 9 = 225
  CHECK_THAT(a.impact_parameter_m, WithinRel(3.0, test::closed_form_rel));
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
      CHECK_THAT(s.r_min_ideal_m, WithinRel(7.0, r_min_rel));
    }
    if (branch == ScheduleBranch::periapsis) CHECK(s.t_B_s < s.t_periapsis_I_s);
  }
}

TEST_CASE("mu_I = -0.01: regression values of the periapsis and apoapsis schedules", "[charge][schedule]") {
  // REGRESSION VALUES, not an independent check: cavoid's own output since the first
  // electrostatic commit (7ccf78c), to 6 significant digits. They also agreed with a scipy
  // implementation written from the equations for this project, which is not in the
  // repository, so nothing here can re-run it. What checks these schedules independently
  // is the CVODE flight (charged_simulation.test.cpp: r_min = gamma r_s and the exit back
  // at r_o along v_A, to 1e-9 m) and the printed, unfactored Eq. (43) below.
  const ChargeSchedule p = plan_three_phase(eq65, pair50, request(-0.01));
  CHECK_THAT(p.t_B_s, WithinRel(245.998, six_digits_rel));
  CHECK_THAT(p.t_II_s, WithinRel(3082.57, six_digits_rel));
  CHECK_THAT(p.Q_II_c2 * 1e12, WithinRel(-0.610798, six_digits_rel));
  const ChargeSchedule a = plan_three_phase(eq65, pair50, request(-0.01, ScheduleBranch::apoapsis));
  CHECK_THAT(a.t_B_s, WithinRel(342.306, six_digits_rel));
  CHECK_THAT(a.r_D_m, WithinRel(18.0000, six_digits_rel));
  CHECK_THAT(a.Q_II_c2 * 1e12, WithinRel(-0.993167, six_digits_rel));
}

TEST_CASE("the planned mu_II is a root of Eq. (43) as printed", "[charge][schedule]") {
  // cavoid solves Eq. (43) through its exactly factored discriminant (Eq. 44 rewritten);
  // here the printed quadratic sin^2(BOD) mu^2 - (2 h^2 / r_B) sin^2(BOD) mu
  // + (h^4 / r_B^2 - cos^2(BOD) v_B^2 h^2) is evaluated directly at the planned mu_II.
  // Its terms are of size h^4 / r_B^2; rounding leaves a few ulps of that.
  constexpr double quadratic_rel = 1e-12;
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis}) {
    const ChargeSchedule s = plan_three_phase(eq65, pair50, request(-0.01, branch));
    const double r_B = s.at_B.r_m.norm(), v_B = s.at_B.v_mps.norm();
    const double h = s.at_B.r_m.cross(s.at_B.v_mps).norm();
    const double sin2 = std::pow(std::sin(s.angle_BOD_rad), 2), cos2 = std::pow(std::cos(s.angle_BOD_rad), 2);
    const double mu = s.mu_II_m3ps2;
    const double value =
        sin2 * mu * mu - 2 * h * h / r_B * sin2 * mu + (std::pow(h, 4) / (r_B * r_B) - cos2 * v_B * v_B * h * h);
    const double scale = std::pow(h, 4) / (r_B * r_B);
    INFO(branch_name(branch) << ": Eq. (43) = " << value << " against terms of " << scale);
    CHECK(std::abs(value) <= quadratic_rel * scale);
  }
}

TEST_CASE("Table 1 is reproduced with mu_I = -0.008 - not the -0.01 the text states", "[charge][schedule][paper]") {
  // Table 1: sim 1 (periapsis) t_B 291.42 s, r_D 7.00 m, Q_II -6.480 uC^2; sim 2 (apoapsis)
  // t_B 391.61 s, r_D 15.64 m, Q_II -1.036 uC^2. With mu_I = -0.008 cavoid gives 291.514 /
  // 7.000 / -0.6483 and 391.557 / 15.632 / -1.0353: all within 0.07 % except sim 1's Q_II,
  // which is ten times ours (a misprint: -6.48 uC^2 would need r_p,II <= h^2/mu_II = 1.55 m).
  // Fitting mu_I to each printed number alone gives -0.00797 ... -0.00801, so the residue
  // is the paper's own numerical tolerance (it integrated with variable-step RK4), not a
  // different model; the test allows 0.1 %.
  constexpr double table_rel = 1e-3;
  constexpr double table_r_D_abs_m = 0.005;  // r_D printed as 7.00 m: half a unit of the last digit
  const ChargeSchedule p = plan_three_phase(eq65, pair50, request(-0.008));
  CHECK_THAT(p.t_B_s, WithinRel(291.42, table_rel));
  CHECK_THAT(p.r_D_m, WithinAbs(7.00, table_r_D_abs_m));
  CHECK_THAT(p.Q_II_c2 * 1e12, WithinRel(-6.480 / 10.0, table_rel));
  const ChargeSchedule a = plan_three_phase(eq65, pair50, request(-0.008, ScheduleBranch::apoapsis));
  CHECK_THAT(a.t_B_s, WithinRel(391.61, table_rel));
  CHECK_THAT(a.r_D_m, WithinRel(15.64, table_rel));
  CHECK_THAT(a.Q_II_c2 * 1e12, WithinRel(-1.036, table_rel));
  // ... while mu_I = -0.01 (the text's value) is far from the table:
  // (40 s: far beyond any tolerance; the two t_B differ by 45 s.)
  const ChargeSchedule stated = plan_three_phase(eq65, pair50, request(-0.01));
  INFO("t_B at mu_I = -0.01: " << stated.t_B_s << " s");
  CHECK(std::abs(stated.t_B_s - 291.42) > 40.0);
}

TEST_CASE("d* = 3.2733 m for r_o = 15 m and r_s = 5 m (Theorem 3)", "[charge][paper]") {
  CHECK_THAT(critical_impact_parameter_m(15, 5), WithinAbs(3.2733, d_star_printed_abs_m));
}

TEST_CASE("Theorem 3 corrected: |mu_I,c| > mu_II,c exactly when d < d*", "[charge][schedule]") {
  // Eq. (62): R2 = (20, d, 0), V2 = (-0.03, 0, 0), r_o = 15, r_s = 5.
  const double d_star = critical_impact_parameter_m(15, 5);
  ScheduleRequest q = request(-1, ScheduleBranch::circular);
  q.r_s_m = 5;
  for (double d : {1.0, 2.0, 3.0, 3.27, 3.28, 4.0, 4.9}) {
    const TwoCraftState s = wang_schaub::eq62_state(d);
    const ChargeSchedule c = plan_three_phase(s, pair50, q);
    INFO("d = " << d << ": mu_I,c " << c.mu_I_m3ps2 << ", mu_II,c " << c.mu_II_m3ps2);
    CHECK((std::abs(c.mu_I_m3ps2) > c.mu_II_m3ps2) == (d < d_star));
    // Eq. (53) is the vector Eq. (24) in the Eq. (52) frame.
    const double eq53 = 15 * 0.03 * 0.03 * (d * d - 25) / (2 * 5 * (15 - 5));
    CHECK_THAT(c.mu_I_m3ps2, WithinRel(eq53, test::closed_form_rel));
    CHECK_THAT(c.Q_I_c2, WithinRel(minimum_phase_I_charge_product_c2(pair50, 15, 5, d, 0.03), test::closed_form_rel));
  }
}

TEST_CASE("Eq. (63) corrected inverts Eq. (61)", "[charge]") {
  // The largest speed a charge product Q_max can turn is the speed whose Q_I,c is Q_max.
  const double q_max = 10e-12, d = 3, r_o = 15, r_s = 5;
  const double v_max = maximum_relative_speed_mps(pair50, q_max, r_o, r_s, d);
  CHECK_THAT(minimum_phase_I_charge_product_c2(pair50, r_o, r_s, d, v_max), WithinRel(q_max, test::closed_form_rel));
  CHECK(v_max > 0.0);
}

TEST_CASE("the periapsis branch tends to the circular transition as |mu_I| -> |mu_I,c|", "[charge][schedule]") {
  const ChargeSchedule c = plan_three_phase(eq65, pair50, request(0, ScheduleBranch::circular));
  const ChargeSchedule p = plan_three_phase(eq65, pair50, request(c.mu_I_m3ps2 * (1 + near_circular_offset)));
  CHECK_THAT(p.Q_II_c2, WithinRel(c.Q_II_c2, near_circular_rel));
  CHECK_THAT(p.t_B_s, WithinRel(c.t_B_s, near_circular_rel));
  CHECK_THAT(p.t_II_s, WithinRel(c.t_II_s, near_circular_rel));
}

TEST_CASE("planning rejects bad input - naming the value", "[charge][errors]") {
  ScheduleRequest q = request(-0.01);
  q.r_s_m = 15;
  CHECK_THROWS_MATCHES(plan_three_phase(eq65, pair50, q), cavoid::invalid_argument,
                       test::MessageContains("gamma r_s = 15"));
  CHECK_THROWS_MATCHES(plan_three_phase(eq65, pair50, request(0.01)), cavoid::invalid_argument,
                       test::MessageContains("mu_I_m3ps2 = 0.01"));
  CHECK_THROWS_MATCHES(plan_three_phase(eq65, ChargedPair{0, 50}, request(-0.01)), cavoid::invalid_argument,
                       test::MessageContains("m1_kg = 0"));
  CHECK_THROWS_MATCHES(plan_three_phase(eq65, pair50, request(std::nan(""))), cavoid::invalid_argument,
                       test::MessageContains("mu_I_m3ps2 = nan"));
  ScheduleRequest low_gamma = request(-0.01);
  low_gamma.gamma = 0.5;
  CHECK_THROWS_MATCHES(plan_three_phase(eq65, pair50, low_gamma), cavoid::invalid_argument,
                       test::MessageContains("gamma = 0.5"));
}

TEST_CASE("valid input without a schedule is no_solution - saying which condition fails", "[charge][errors]") {
  // Eq. (53): |mu_I,c| = r_o v0^2 (rho^2 - d^2) / (2 rho (r_o - rho)) = 0.24 / 112 m^3/s^2 for Eq. (65).
  CHECK_THROWS_MATCHES(plan_three_phase(eq65, pair50, request(-0.001)), cavoid::no_solution,
                       test::MessageContains("below the minimum |mu_I,c| = 0.00214285"));
  TwoCraftState receding = eq65;
  receding.v2_mps = Vector3d(-0.02, 0, 0);
  CHECK_THROWS_MATCHES(plan_three_phase(receding, pair50, request(-0.01)), cavoid::no_solution,
                       test::MessageContains("never reaches r_o"));
  TwoCraftState wide = eq65;
  wide.r2_m = Vector3d(-16, 8, 0);
  CHECK_THROWS_MATCHES(plan_three_phase(wide, pair50, request(-0.01)), cavoid::no_solution,
                       test::MessageContains("impact parameter d = 8"));
  // no_solution is not bad input: the CLIs must not report it as exit 2.
  CHECK_THROWS_AS(
      [&] {
        try {
          plan_three_phase(wide, pair50, request(-0.01));
        } catch (const cavoid::invalid_argument&) {
          FAIL("no_solution caught as invalid_argument");
        }
      }(),
      cavoid::no_solution);
}

TEST_CASE("J1 and J2 are Eq. (66) for a planned schedule, and the three-phase forms for any", "[charge][cost]") {
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis, ScheduleBranch::circular}) {
    const ChargeSchedule s = plan_three_phase(eq65, pair50, request(-0.01, branch));
    INFO(branch_name(branch));
    // Eq. (66) as printed (Q_III = Q_I, t_III = t_B): equal to the last bit (charge_schedule.hpp).
    CHECK(s.J1_c2() == std::max(s.Q_I_c2, std::abs(s.Q_II_c2)));
    CHECK(s.J2_c2() == (2 * s.t_B_s * s.Q_I_c2 + s.t_II_s * std::abs(s.Q_II_c2)) / (2 * s.t_B_s + s.t_II_s));
    // A re-targeted schedule (Phase III differs) is averaged over its own three phases.
    ChargeSchedule r = s;
    r.Q_III_c2 = 3 * s.Q_I_c2, r.t_III_s = 0.5 * s.t_B_s;
    CHECK(r.J1_c2() == std::max(3 * s.Q_I_c2, std::abs(s.Q_II_c2)));
    const double mean = (s.t_B_s * s.Q_I_c2 + 0.5 * s.t_B_s * 3 * s.Q_I_c2 + s.t_II_s * std::abs(s.Q_II_c2)) /
                        (1.5 * s.t_B_s + s.t_II_s);
    CHECK_THAT(r.J2_c2(), WithinRel(mean, test::closed_form_rel));
  }
}

TEST_CASE("the t_B search converges where a fixed 1e-10 m tolerance failed", "[charge][schedule]") {
  // mu_I = -100 (Eq. 65 otherwise): the bracket on t_B closes to adjacent doubles with
  // |r_p,II - gamma r_s| = 1.15e-10 m, above the former absolute 1e-10 m.
  const ChargeSchedule s = plan_three_phase(eq65, pair50, request(-100));
  INFO("residual " << s.residual_m << " m after " << s.iterations << " iterations");
  CHECK_THAT(s.r_min_ideal_m, WithinRel(7.0, r_min_rel));
  CHECK(s.exit_radius_error_m <= symmetry_tolerance);
  // cavoid-charge sweep --kind d --r-s-m 15 --r-o-m 20 --r2-m 50,1,0 --points 10: every
  // point of the Fig. 8 sweep plans (it aborted at one point before).
  ScheduleRequest q = request(-0.01);
  q.r_s_m = 15, q.r_o_m = 20;
  const TwoCraftState base{Vector3d::Zero(), Vector3d::Zero(), Vector3d(50, 1, 0), Vector3d(-0.03, 0, 0)};
  std::vector<ImpactParameterPoint> rows;
  REQUIRE_NOTHROW(rows = sweep_impact_parameter(base, pair50, q, 0.1, 0.999 * 15, 10, {1.0, 1.5, 2.0, 3.0, 5.0}));
  CHECK(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.circular; }) == 10);
}

TEST_CASE("a start far outside r_o gives the same schedule (no cancellation in the trigger point)",
          "[charge][schedule]") {
  // From x = -1e12 m the discriminant rv^2 - v^2 (r0^2 - r_o^2) cancelled to nothing and
  // the trigger point was reported as bad input. The input itself carries |r0| eps = 1e-4 m
  // of position, 1e-5 of r_o: 1e-4 relative is the margin.
  constexpr double far_start_rel = 1e-4;
  TwoCraftState far = eq65;
  far.r2_m = Vector3d(-1e12, 3, 0);
  const ChargeSchedule f = plan_three_phase(far, pair50, request(-0.01));
  const ChargeSchedule n = plan_three_phase(eq65, pair50, request(-0.01));
  CHECK_THAT(f.t_B_s, WithinRel(n.t_B_s, far_start_rel));
  CHECK_THAT(f.t_II_s, WithinRel(n.t_II_s, far_start_rel));
  CHECK_THAT(f.Q_II_c2, WithinRel(n.Q_II_c2, far_start_rel));
  CHECK_THAT(f.t_A_s, WithinRel((1e12 - std::sqrt(216.0)) / 0.02, test::closed_form_rel));
}
