#include "cavoid/electrostatic/charged_simulation.hpp"

#include <catch2/catch.hpp>

#include "cavoid/electrostatic/debye_compensation.hpp"
#include "cavoid/electrostatic/wang_schaub_cases.hpp"
#include "electrostatic/matchers.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;

namespace {
const TwoCraftState eq65 = wang_schaub::eq65_state();
const ChargedPair pair50 = wang_schaub::eq64_pair();
ScheduleRequest request(double mu_I, ScheduleBranch branch = ScheduleBranch::periapsis) {
  return wang_schaub::eq64_request(mu_I, branch);
}
}  // namespace

namespace {
ChargeSchedule plan(double mu_I, ScheduleBranch branch = ScheduleBranch::periapsis) {
  return plan_three_phase(eq65, pair50, request(mu_I, branch));
}
/// The required requirement for CVODE against conics with no shielding [m]; also the
/// default Encke tolerances' target against a tighter Cowell reference (SimulationOptions).
constexpr double cvode_vs_conic_m = 1e-9;
/// Exit direction without shielding [deg]: CVODE's 1e-9 m over the 15 m exit radius is
/// ~4e-9 deg; 1e-7 deg is the margin.
constexpr double exit_angle_unshielded_deg = 1e-7;
/// The Debye-compensated flight: the shooting stops at scaled residuals <= 1e-9
/// (CompensationOptions), i.e. 7e-9 m on r_min, 1.5e-8 m on |r_E| at most (met with room:
/// checked to 1e-8 m) and 6e-8 deg on the exit angle (checked to 1e-6 deg).
constexpr double compensated_distance_m = 1e-8;
constexpr double compensated_angle_deg = 1e-6;
/// Fig. 11's printed numbers: shortfall 0.254 m (half a unit of the last digit 0.0005 m),
/// 3.6 % (0.05 %), and the exit angle 3.98 deg, which differs from cavoid and from an
/// independent scipy DOP853 run by 0.03 deg (see the test): 0.035 deg.
constexpr double fig11_shortfall_abs_m = 0.0005;
constexpr double fig11_percent_abs = 0.05;
constexpr double fig11_angle_abs_deg = 0.035;
/// High-accuracy Cowell settings of the independent integrations.
SimulationOptions cowell_reference() {
  SimulationOptions cowell;
  cowell.formulation = Formulation::cowell;
  cowell.cvode.relative_tolerance = 1e-14;
  cowell.cvode.absolute_tolerance = 1e-15;
  return cowell;
}
}  // namespace

TEST_CASE("without shielding CVODE flies every branch onto the conic solution to 1e-9 m", "[charge][cvode]") {
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis, ScheduleBranch::circular}) {
    const ChargeSchedule s = plan(-0.01, branch);
    const SimulationResult r = simulate_schedule(s, constants::no_shielding);
    INFO(branch_name(branch) << ": |r_E - conic| = " << (r.at_E.r_m - s.at_E.r_m).norm() << " m, r_min " << r.r_min_m);
    CHECK((r.at_E.r_m - s.at_E.r_m).norm() <= cvode_vs_conic_m);
    CHECK_THAT(r.r_min_m, WithinAbs(s.r_min_ideal_m, cvode_vs_conic_m));
    CHECK(r.exit_angle_deg <= exit_angle_unshielded_deg);
  }
}

TEST_CASE("the direct (Cowell) CVODE integration agrees with the conics without shielding", "[charge][cvode]") {
  // Encke integrates the deviation from the conic, which is identically zero here, so the
  // check above cannot see a dynamics error; this one integrates r'' = a(r) itself.
  const SimulationOptions cowell = cowell_reference();
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis}) {
    const ChargeSchedule s = plan(-0.01, branch);
    const SimulationResult r = simulate_schedule(s, constants::no_shielding, cowell);
    INFO(branch_name(branch) << ": |r_E - conic| = " << (r.at_E.r_m - s.at_E.r_m).norm() << " m");
    CHECK((r.at_E.r_m - s.at_E.r_m).norm() <= cvode_vs_conic_m);
    CHECK_THAT(r.r_min_m, WithinAbs(s.r_min_ideal_m, cvode_vs_conic_m));
  }
}

TEST_CASE("Encke and Cowell agree under Debye shielding", "[charge][cvode]") {
  const SimulationOptions cowell = cowell_reference();
  const ChargeSchedule s = plan(-0.01);
  const SimulationResult e = simulate_schedule(s, 50.0), c = simulate_schedule(s, 50.0, cowell);
  INFO("|r_E(Encke) - r_E(Cowell)| = " << (e.at_E.r_m - c.at_E.r_m).norm() << " m");
  CHECK((e.at_E.r_m - c.at_E.r_m).norm() <= cvode_vs_conic_m);
  CHECK_THAT(e.r_min_m, WithinAbs(c.r_min_m, cvode_vs_conic_m));
}

TEST_CASE("Debye shielding lambda_d = 50 m: the paper's Fig. 11 undershoot", "[charge][cvode][paper]") {
  // Paper: minimum distance 0.254 m (about 3.6 %) below gamma r_s, exit direction 3.98 deg off.
  // cavoid: 0.254115 m (3.630 %) and 3.9504 deg. The distance matches to the printed digits;
  // the angle differs by 0.03 deg, which an independent scipy DOP853 integration confirms
  // (3.9504 deg) and no variant tried reproduces (see docs/wang-schaub-reproduction.md):
  // the tolerance below is that observed difference, not a printed precision.
  const SimulationResult r = simulate_schedule(plan(-0.01), 50.0);
  const double shortfall = 7.0 - r.r_min_m;
  INFO("shortfall " << shortfall << " m, exit angle " << r.exit_angle_deg << " deg");
  CHECK_THAT(shortfall, WithinAbs(0.254, fig11_shortfall_abs_m));
  CHECK_THAT(shortfall / 7.0 * 100, WithinAbs(3.6, fig11_percent_abs));
  CHECK_THAT(r.exit_angle_deg, WithinAbs(3.98, fig11_angle_abs_deg));
  CHECK(r.exit_speed_change_mps < 0.0);  // shielding leaves the craft slower
}

TEST_CASE("the inertial two-craft equations give the same relative motion", "[charge][cvode]") {
  const ChargeSchedule s = plan(-0.01);
  const double q = s.Q_I_c2;
  Eigen::VectorXd y0(12);
  const Vector3d r_cm(1, 2, 3), v_cm(0.001, 0, 0);  // any uniform centre-of-mass motion
  y0 << r_cm - 0.5 * s.at_A.r_m, r_cm + 0.5 * s.at_A.r_m, v_cm - 0.5 * s.at_A.v_mps, v_cm + 0.5 * s.at_A.v_mps;
  CvodeIntegrator inertial(
      [q](double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> d) {
        d = charged_two_body_derivative<double>(y, q, pair50, 50.0);
      },
      y0, 0.0, SimulationOptions{}.cvode);
  inertial.advance_to(s.t_B_s);
  const Vector3d relative = inertial.state().segment<3>(3) - inertial.state().segment<3>(0);
  Eigen::VectorXd r0(6);
  r0 << s.at_A.r_m, s.at_A.v_mps;
  CvodeIntegrator rel([&](double, const Eigen::Ref<const Eigen::VectorXd>& y,
                          Eigen::Ref<Eigen::VectorXd> d) { charged_relative_derivative(s.mu_I_m3ps2, 50.0, y, d); },
                      r0, 0.0, SimulationOptions{}.cvode);
  rel.advance_to(s.t_B_s);
  INFO("|inertial - relative| = " << (relative - rel.state().head<3>()).norm() << " m");
  CHECK((relative - rel.state().head<3>()).norm() <= cvode_vs_conic_m);
}

TEST_CASE("Debye compensation restores r_min and the exit direction at a charge cost",
          "[charge][cvode][compensation]") {
  const ChargeSchedule ideal = plan(-0.01);
  const CompensatedSchedule c = compensate_debye(ideal, pair50, 15.0, 7.0, 50.0);
  INFO("iterations " << c.iterations << ", residual " << c.residual << ", extra J2 " << c.extra_J2_c2 * 1e12
                     << " uC^2");
  REQUIRE(c.converged);
  CHECK_THAT(c.check.r_min_m, WithinAbs(7.0, compensated_distance_m));
  CHECK(c.check.exit_angle_deg <= compensated_angle_deg);
  CHECK_THAT(c.check.at_E.r_m.norm(), WithinAbs(15.0, compensated_distance_m));
  CHECK(c.extra_J2_c2 > 0.0);
  CHECK(c.schedule.mu_I_m3ps2 == ideal.mu_I_m3ps2);
  // Without shielding there is nothing to compensate.
  const CompensatedSchedule none = compensate_debye(ideal, pair50, 15.0, 7.0, constants::no_shielding);
  CHECK(none.iterations == 0);
  CHECK_THROWS_MATCHES(compensate_debye(ideal, pair50, 15.0, 7.0, -3.0), cavoid::invalid_argument,
                       test::MessageContains("debye_length_m = -3"));
}

TEST_CASE("a fully screened flight is a straight line, and cannot be compensated", "[charge][cvode][debye]") {
  // At lambda_d = 1e-17 m the check once reported r_min = 7 m and the
  // compensation returned the ideal schedule as compensated.
  const ChargeSchedule s = plan(-0.01);
  const SimulationResult r = simulate_schedule(s, 1e-17);
  // Eq. (65): straight-line miss distance d = 3 m; the exit velocity unchanged.
  INFO("r_min " << r.r_min_m << " m, exit angle " << r.exit_angle_deg << " deg");
  CHECK_THAT(r.r_min_m, WithinAbs(3.0, cvode_vs_conic_m));
  CHECK(r.exit_angle_deg <= exit_angle_unshielded_deg);
  const CompensatedSchedule c = compensate_debye(s, pair50, 15.0, 7.0, 1e-17);
  CHECK_FALSE(c.converged);
  CHECK(c.force_vanishes);
  CHECK(c.message.find("screens the Coulomb force") != std::string::npos);
}
