#include "cavoid/electrostatic/shielded_flight.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/electrostatic/wang_schaub_cases.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
/// The required accuracy target for the quadrature's position (relative to the separation).
constexpr double position_rel = 1e-12;
/// The required agreement of the two verification methods (quadrature and CVODE) [m].
constexpr double methods_agree_m = 1e-9;
/// Energy and angular momentum recomputed from the propagated state: the state is built
/// from them, so only rounding of the state (a few ulps of r and v) separates them.
constexpr double invariant_rel = 1e-13;

/// CVODE tight enough to serve as the independent check at 1e-9 m (its default settings are
/// documented for 1e-9 m at lambda = 50 m; the random cases reach lambda = 5 m).
SimulationOptions tight_cvode() {
  SimulationOptions o;
  o.cvode.relative_tolerance = 1e-13;
  o.cvode.absolute_tolerance = 1e-15;
  return o;
}

double energy(const KeplerState& s, double mu, double debye) {
  const double r = s.r_m.norm();
  return 0.5 * s.v_mps.squaredNorm() -
         mu * (std::isinf(debye) ? 1.0 : std::exp(-r / debye)) / r;  // U = -mu e^{-r/lambda} / r
}

/// A random relative state: separation 4-20 m, speed 5-50 mm/s at least 10 degrees off radial.
KeplerState random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(4.0, 20.0), speed(0.005, 0.05);
  Vector3d r_hat, v_hat;
  do {
    r_hat = Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    v_hat = Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
  } while (r_hat.cross(v_hat).norm() < std::sin(10.0 * constants::pi / 180.0));
  return {radius(rng) * r_hat, speed(rng) * v_hat};
}

double random_mu(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> log_mu(-4.0, -2.0), sign(-1.0, 1.0);
  return (sign(rng) < 0.0 ? -1.0 : 1.0) * std::pow(10.0, log_mu(rng));
}
}  // namespace

TEST_CASE("without shielding the quadrature flies the Kepler conic", "[charge][quadrature]") {
  std::mt19937_64 rng(20091);
  std::uniform_real_distribution<double> duration(10.0, 3000.0);
  int flown = 0, bound = 0, through_periapsis = 0;
  for (int i = 0; i < 300; ++i) {
    const KeplerState s = random_state(rng);
    const double mu = random_mu(rng), T = duration(rng);
    const ShieldedPhase q = propagate_shielded_phase(s, mu, constants::no_shielding, T);
    if (q.method != PhaseMethod::quadrature) continue;  // near-circular: CVODE, tested below
    const KeplerState c = propagate_conic(s, mu, T);
    const double scale = std::max(s.r_m.norm(), c.r_m.norm());
    INFO("case " << i << ": mu " << mu << ", T " << T << ", r0 " << s.r_m.transpose() << ", v0 " << s.v_mps.transpose()
                 << ", r_p " << q.periapsis_m << ", r_a " << q.apoapsis_m);
    INFO("|dr| = " << (q.at_end.r_m - c.r_m).norm() << " m, |dv| = " << (q.at_end.v_mps - c.v_mps).norm());
    CHECK((q.at_end.r_m - c.r_m).norm() <= position_rel * scale);
    CHECK((q.at_end.v_mps - c.v_mps).norm() <= position_rel * 10.0 * std::max(s.v_mps.norm(), c.v_mps.norm()));
    const Conic k = conic_from_state(s, mu);
    CHECK_THAT(q.periapsis_m, WithinRel(k.periapsis_radius_m(), 1e-13));
    ++flown;
    bound += std::isfinite(q.apoapsis_m);
    through_periapsis += q.r_min_m == q.periapsis_m;
  }
  // The random cases must cover ellipses and periapsis passages, not only flybys.
  CHECK(flown > 250);
  CHECK(bound > 30);
  CHECK(through_periapsis > 50);
}

TEST_CASE("the closest approach of a phase is its periapsis, at the conic's time", "[charge][quadrature]") {
  // Repulsive flyby and attractive ellipse, each started before the periapsis.
  for (double mu : {-0.01, 0.01}) {
    const KeplerState s{Vector3d(-12, 3, 0), Vector3d(0.03, 0, 0)};
    const Conic k = conic_from_state(s, mu);
    const double t_p = -time_from_periapsis_s(k, true_anomaly(k, s.r_m));
    const ShieldedPhase q = propagate_shielded_phase(s, mu, constants::no_shielding, 2.0 * t_p);
    INFO("mu " << mu << ": r_min " << q.r_min_m << " at " << q.t_r_min_s << " s; conic " << k.periapsis_radius_m()
               << " at " << t_p << " s");
    CHECK_THAT(q.r_min_m, WithinRel(k.periapsis_radius_m(), 1e-13));
    CHECK_THAT(q.t_r_min_s, WithinRel(t_p, 1e-12));
    // Symmetric about the periapsis: back at the starting radius.
    CHECK_THAT(q.at_end.r_m.norm(), WithinRel(s.r_m.norm(), position_rel));
  }
}

TEST_CASE("a Debye length far below the separation leaves a straight line", "[charge][quadrature]") {
  const KeplerState s{Vector3d(-16, 3, 0), Vector3d(0.02, 0.001, 0)};
  // r / lambda >= 80 for every lambda here: e^{-80} ~ 2e-35, the force is nil in double.
  for (double debye : {0.05, 1e-3, 1e-300}) {
    for (double mu : {-0.01, 0.01}) {
      const double T = 1600.0;  // through the closest point of the line and out again
      const ShieldedPhase q = propagate_shielded_phase(s, mu, debye, T);
      const Vector3d line = s.r_m + T * s.v_mps;
      INFO("lambda " << debye << " mu " << mu << ": " << q.at_end.r_m.transpose() << " vs " << line.transpose());
      REQUIRE(q.at_end.r_m.allFinite());
      REQUIRE(q.at_end.v_mps.allFinite());
      CHECK((q.at_end.r_m - line).norm() <= position_rel * line.norm());
      CHECK((q.at_end.v_mps - s.v_mps).norm() <= position_rel * s.v_mps.norm());
      // The straight line's closest approach: the impact parameter.
      const double d = s.r_m.cross(s.v_mps).norm() / s.v_mps.norm();
      CHECK_THAT(q.r_min_m, WithinRel(d, 1e-13));
    }
  }
}

TEST_CASE("shielded phases conserve energy and angular momentum and run backwards to the start",
          "[charge][quadrature]") {
  std::mt19937_64 rng(64);
  std::uniform_real_distribution<double> log_debye(0.5, 3.0), duration(10.0, 3000.0);
  int flown = 0;
  for (int i = 0; i < 200; ++i) {
    const KeplerState s = random_state(rng);
    const double mu = random_mu(rng), T = duration(rng), debye = std::pow(10.0, log_debye(rng));
    const ShieldedPhase q = propagate_shielded_phase(s, mu, debye, T);
    if (q.method != PhaseMethod::quadrature) continue;
    INFO("case " << i << ": mu " << mu << ", lambda " << debye << ", T " << T << ", r_p " << q.periapsis_m << ", r_a "
                 << q.apoapsis_m);
    CHECK_THAT(energy(q.at_end, mu, debye), WithinRel(q.energy_m2ps2, invariant_rel));
    CHECK_THAT(q.at_end.r_m.cross(q.at_end.v_mps).norm(), WithinRel(q.h_m2ps, invariant_rel));
    // Time reversal: from the end with the velocity reversed, the same duration returns to
    // the start. An error in time, angle or turning point would not cancel.
    const ShieldedPhase back = propagate_shielded_phase({q.at_end.r_m, -q.at_end.v_mps}, mu, debye, T);
    INFO("|r_back - r0| = " << (back.at_end.r_m - s.r_m).norm() << " m");
    CHECK((back.at_end.r_m - s.r_m).norm() <= position_rel * std::max(s.r_m.norm(), q.at_end.r_m.norm()));
    // Composition: T in two legs.
    const ShieldedPhase first = propagate_shielded_phase(s, mu, debye, 0.3 * T);
    const ShieldedPhase second = propagate_shielded_phase(first.at_end, mu, debye, 0.7 * T);
    CHECK((second.at_end.r_m - q.at_end.r_m).norm() <= position_rel * q.at_end.r_m.norm());
    ++flown;
  }
  CHECK(flown > 150);
}

TEST_CASE("quadrature and CVODE fly random schedules to the same point within 1e-9 m", "[charge][quadrature][cvode]") {
  std::mt19937_64 rng(2009);
  std::uniform_real_distribution<double> impact(0.5, 6.5), speed(0.01, 0.04), mu_factor(1.05, 3.0), log_debye(0.7, 3.0),
      pick(0.0, 1.0);
  int compared = 0, circular_cases = 0;
  for (int i = 0; i < 200 && compared < 100; ++i) {
    const double d = impact(rng), v0 = speed(rng);
    const TwoCraftState initial{Vector3d::Zero(), Vector3d::Zero(), Vector3d(-20, d, 0), Vector3d(v0, 0, 0)};
    const double u = pick(rng);
    const ScheduleBranch branch =
        u < 0.5 ? ScheduleBranch::periapsis : (u < 0.8 ? ScheduleBranch::apoapsis : ScheduleBranch::circular);
    ScheduleRequest request = wang_schaub::eq64_request(-0.01, branch);
    const TriggerPoint trigger = find_trigger_point(initial.relative(), request.r_o_m);
    request.mu_I_m3ps2 = mu_factor(rng) * circular_mu_I(trigger.at_A, request.gamma * request.r_s_m);
    ChargeSchedule s;
    try {
      s = plan_three_phase(initial, wang_schaub::eq64_pair(), request);
    } catch (const no_solution&) {
      continue;
    } catch (const invalid_argument&) {
      continue;  // e.g. no branch solution for this mu_I
    }
    const double debye = pick(rng) < 0.1 ? constants::no_shielding : std::pow(10.0, log_debye(rng));
    INFO("case " << i << ": d " << d << ", v0 " << v0 << ", " << branch_name(branch) << ", mu_I " << s.mu_I_m3ps2
                 << ", lambda " << debye);
    const ShieldedFlight q = fly_schedule_shielded(s, debye);
    if (branch == ScheduleBranch::circular) ++circular_cases;
    // CVODE's root finder on r . v used to stall on a nearly circular Phase II (6 of these
    // 100 cases, circular branch, lambda > 100 m); simulate_schedule now restarts at each root.
    const SimulationResult c = simulate_schedule(s, debye, tight_cvode());
    INFO("r_min " << q.r_min_m << " vs " << c.r_min_m << "; |r_E diff| " << (q.at_E.r_m - c.at_E.r_m).norm());
    CHECK_THAT(q.r_min_m, WithinAbs(c.r_min_m, methods_agree_m));
    CHECK((q.at_E.r_m - c.at_E.r_m).norm() <= methods_agree_m);
    CHECK((q.at_E.v_mps - c.at_E.v_mps).norm() * (s.t_B_s + s.t_II_s + s.t_III_s) <= 10.0 * methods_agree_m);
    ++compared;
  }
  CHECK(compared == 100);
  CHECK(circular_cases >= 6);  // the nearly circular Phase II that used to stall CVODE is in the sample
}

TEST_CASE("the paper's Eq. 65 manoeuvre under 50 m shielding: quadrature against CVODE",
          "[charge][quadrature][cvode]") {
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis, ScheduleBranch::circular}) {
    const ChargeSchedule s =
        plan_three_phase(wang_schaub::eq65_state(), wang_schaub::eq64_pair(), wang_schaub::eq64_request(-0.01, branch));
    const ShieldedFlight q = fly_schedule_shielded(s, 50.0);
    const SimulationResult c = simulate_schedule(s, 50.0, tight_cvode());
    INFO(branch_name(branch) << ": r_min " << q.r_min_m << " vs " << c.r_min_m << ", exit angle " << q.exit_angle_deg
                             << " vs " << c.exit_angle_deg);
    CHECK_THAT(q.r_min_m, WithinAbs(c.r_min_m, methods_agree_m));
    CHECK((q.at_E.r_m - c.at_E.r_m).norm() <= methods_agree_m);
    CHECK_THAT(q.exit_angle_deg, WithinAbs(c.exit_angle_deg, 1e-7));
    CHECK_THAT(q.exit_speed_change_mps, WithinAbs(c.exit_speed_change_mps, 1e-11));
    CHECK_THAT(q.t_r_min_from_A_s, WithinAbs(c.t_r_min_from_A_s, 1e-3));
  }
}

TEST_CASE("near-circular phases go to the conic, or with shielding to CVODE, and still agree",
          "[charge][quadrature][cvode]") {
  // The circular branch's Phase II is an exact circle without shielding, and within
  // (r/lambda)^2 / 2 ~ 2e-9 of one at lambda = 100 km.
  const ChargeSchedule s = plan_three_phase(wang_schaub::eq65_state(), wang_schaub::eq64_pair(),
                                            wang_schaub::eq64_request(-0.01, ScheduleBranch::circular));
  const ShieldedFlight unshielded = fly_schedule_shielded(s, constants::no_shielding);
  CHECK(unshielded.phases[1].method == PhaseMethod::conic_near_circular);
  CHECK(unshielded.phases[0].method == PhaseMethod::quadrature);
  CHECK((unshielded.at_E.r_m - s.at_E.r_m).norm() <= position_rel * s.at_E.r_m.norm());
  CHECK_THAT(unshielded.r_min_m, WithinAbs(s.r_min_ideal_m, methods_agree_m));
  const double debye = 1e5;
  const ShieldedFlight q = fly_schedule_shielded(s, debye);
  CHECK(q.phases[1].method == PhaseMethod::cvode_near_circular);
  const SimulationResult c = simulate_schedule(s, debye, tight_cvode());
  INFO("|r_E diff| " << (q.at_E.r_m - c.at_E.r_m).norm() << " m, r_min " << q.r_min_m << " vs " << c.r_min_m);
  CHECK((q.at_E.r_m - c.at_E.r_m).norm() <= methods_agree_m);
  CHECK_THAT(q.r_min_m, WithinAbs(c.r_min_m, methods_agree_m));
}

TEST_CASE("multi-revolution shielded ellipses agree with CVODE", "[charge][quadrature][cvode]") {
  // Attractive, bound, several radial periods; lambda comparable to the orbit.
  const KeplerState s{Vector3d(10, 0, 0), Vector3d(0.002, 0.025, 0.004)};
  const double mu = 0.01, debye = 20.0;
  const double T = 5000.0;  // ~3 radial periods; CVODE's own error grows beyond 1e-9 m after more
  const ShieldedPhase q = propagate_shielded_phase(s, mu, debye, T);
  REQUIRE(std::isfinite(q.apoapsis_m));
  REQUIRE(q.method == PhaseMethod::quadrature);
  ChargeSchedule one{};
  one.at_A = s;
  one.mu_I_m3ps2 = one.mu_II_m3ps2 = one.mu_III_m3ps2 = mu;
  one.t_B_s = T, one.t_II_s = 0.0, one.t_III_s = 0.0;
  SimulationOptions cowell;
  cowell.formulation = Formulation::cowell;
  cowell.cvode.relative_tolerance = 1e-14;  // converges onto the quadrature: 4e-8, 1e-8, 5e-10, 1e-10 m
  cowell.cvode.absolute_tolerance = 1e-16;  // at rtol 1e-11 ... 1e-14

  const SimulationResult c = simulate_schedule(one, debye, cowell);
  INFO("r_p " << q.periapsis_m << " r_a " << q.apoapsis_m << "; |dr| " << (q.at_end.r_m - c.at_E.r_m).norm());
  CHECK((q.at_end.r_m - c.at_E.r_m).norm() <= methods_agree_m);
  CHECK_THAT(q.r_min_m, WithinAbs(c.r_min_m, methods_agree_m));
}

TEST_CASE("the quadrature's samples lie on CVODE's trajectory", "[charge][quadrature][cvode]") {
  const ChargeSchedule s = plan_three_phase(wang_schaub::eq65_state(), wang_schaub::eq64_pair(),
                                            wang_schaub::eq64_request(-0.01, ScheduleBranch::periapsis));
  const double debye = 50.0, dt = 60.0;
  std::vector<TrajectorySample> q, c;
  sample_schedule_shielded(s, debye, dt, [&](const TrajectorySample& x) { q.push_back(x); });
  SimulationOptions o = tight_cvode();
  o.sample_interval_s = dt;
  o.on_sample = [&](const TrajectorySample& x) { c.push_back(x); };
  simulate_schedule(s, debye, o);
  int matched = 0;
  for (std::size_t i = 1; i < q.size(); ++i) CHECK(q[i].t_from_A_s >= q[i - 1].t_from_A_s);  // time order
  for (const auto& a : q)
    for (const auto& b : c)
      if (a.phase == b.phase && std::abs(a.t_from_A_s - b.t_from_A_s) < 1e-9) {
        INFO("t " << a.t_from_A_s << " phase " << a.phase << ": |dr| " << (a.relative.r_m - b.relative.r_m).norm());
        CHECK((a.relative.r_m - b.relative.r_m).norm() <= methods_agree_m);
        ++matched;
      }
  CHECK(matched >= static_cast<int>((s.t_B_s + s.t_II_s + s.t_III_s) / dt));
  CHECK_THROWS_AS(sample_schedule_shielded(s, debye, 0.0, [](const TrajectorySample&) {}), invalid_argument);
}

TEST_CASE("shielded phase input is checked at the edge", "[charge][quadrature]") {
  const KeplerState s{Vector3d(-16, 3, 0), Vector3d(0.02, 0, 0)};
  CHECK_THROWS_AS(propagate_shielded_phase(s, -0.01, 0.0, 10.0), invalid_argument);
  CHECK_THROWS_AS(propagate_shielded_phase(s, -0.01, -5.0, 10.0), invalid_argument);
  CHECK_THROWS_AS(propagate_shielded_phase(s, -0.01, std::nan(""), 10.0), invalid_argument);
  CHECK_THROWS_AS(propagate_shielded_phase(s, 0.0, 50.0, 10.0), invalid_argument);
  CHECK_THROWS_AS(propagate_shielded_phase(s, -0.01, 50.0, -1.0), invalid_argument);
  CHECK_THROWS_AS(propagate_shielded_phase({Vector3d(-16, 0, 0), Vector3d(0.02, 0, 0)}, -0.01, 50.0, 10.0),
                  invalid_argument);
  CHECK_THROWS_WITH(propagate_shielded_phase(s, -0.01, -5.0, 10.0), Catch::Contains("debye_length_m = -5"));
  // A zero duration returns the start.
  const ShieldedPhase zero = propagate_shielded_phase(s, -0.01, 50.0, 0.0);
  CHECK(zero.at_end.r_m == s.r_m);
}
