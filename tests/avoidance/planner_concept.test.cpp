// The algorithms written once over every planner's Burn (burn.hpp): the return after a burn
// (restitution.hpp, return_after_burn) and the NLopt cross-check (nlopt_cross_check.hpp), each
// run on the box exit, one Pc and several Pc, and checked by an independent method.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "avoidance/conjunction_pairs.hpp"
#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/box_exit_criterion.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/avoidance/nlopt_cross_check.hpp"
#include "cavoid/avoidance/pc_criterion.hpp"
#include "cavoid/avoidance/restitution.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "impulsive/cw_burns_cvode.hpp"

using namespace cavoid;

namespace {
/// The state after the return, integrated by CVODE from the burns, is zero to this fraction of
/// the drift scale (as restitution.test.cpp and pc_restitution.test.cpp ask).
constexpr double cvode_arrival_rel = 1e-9;
/// The position at TCA from CVODE against return_after_burn's CW state at TCA.
constexpr double cvode_state_rel = 1e-9;
/// The exact planners' minimum and NLopt's at the same time: NLopt stops at xtol_rel 1e-12 and
/// the Pc boundary is found to ~1e-12, so both are the same minimum to far better than this.
constexpr double nlopt_agrees_rel = 1e-6;

const char* const cara_cdm = "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
const ReturnWindow window = ReturnWindow::after_within(0.5 * 3600, 12 * 3600.0);

AvoidanceProblem cara_problem(double max_pc) {
  const auto path = std::filesystem::path(CAVOID_CDM_DATA_DIR) / cara_cdm;
  REQUIRE(std::filesystem::exists(path));
  const Conjunction c = read_conjunction(path.string());
  const double hbr = resolve_hard_body_radius(c, std::nullopt).hbr_m;
  return AvoidanceProblem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
}

Burn box_exit_burn(const CircularOrbit& orbit, const ProximityBox& box, double t) {
  const BoxExitManoeuvre<double> m = box_exit_min_dv(orbit, t, box);
  Burn b;
  b.status = PlanStatus::ok;
  b.t_before_tca_s = t;
  b.dv_rtn_mps = m.dv_mps;
  b.dv_norm_mps = m.dv_norm_mps;
  return b;
}

/// CVODE through the burn and the two return burns: the state at TCA is return_after_burn's,
/// the state after the second return burn is zero, and the total adds up.
void check_return_by_cvode(const CircularOrbit& orbit, const Burn& burn, const ReturnAfterBurn& after) {
  REQUIRE(after.return_optimum.status == PlanStatus::ok);
  const double n = orbit.mean_motion_radps();
  const CwReturn& r = after.return_optimum.manoeuvre;
  const auto [at_tca, end] = test::integrate_burns(
      n, {{-burn.t_before_tca_s, burn.dv_rtn_mps}, {r.t_1_after_tca_s, r.dv_1_mps}, {r.t_2_after_tca_s, r.dv_2_mps}});
  const double arrival = end.head<3>().norm() + end.tail<3>().norm() / n;
  INFO("t = " << burn.t_before_tca_s << " s, return at " << r.t_1_after_tca_s << ", " << r.t_2_after_tca_s
              << " s, drift scale " << r.drift_scale_m << " m, arrival " << arrival << " m");
  CHECK(arrival <= cvode_arrival_rel * r.drift_scale_m);
  CHECK((at_tca.head<3>() - after.state_at_tca.head<3>()).norm() <= cvode_state_rel * at_tca.head<3>().norm());
  CHECK_THAT(after.dv_total_mps,
             Catch::Matchers::WithinRel(burn.dv_rtn_mps.norm() + r.dv_1_mps.norm() + r.dv_2_mps.norm(), 1e-15));
}

}  // namespace

TEST_CASE("return_after_burn: box exit, one Pc and several Pc burns return to the reference under CVODE",
          "[avoidance][restitution][concept]") {
  SECTION("box exit (the memo's LEO case)") {
    const RegimePreset& leo = find_regime("leo");
    const Burn b = box_exit_burn(leo.orbit(), leo.box, 2.0 * 3600);
    check_return_by_cvode(leo.orbit(), b, return_after_burn(leo.orbit(), b, window));
  }
  SECTION("one Pc (a real CDM)") {
    const AvoidanceProblem p = cara_problem(1e-4);
    const AvoidanceBurn b = ExactAvoidancePlanner(p).plan_at(6.0 * 3600);
    REQUIRE(b.status == PlanStatus::ok);
    check_return_by_cvode(p.reference_orbit(), b, return_after_burn(p.reference_orbit(), b, window));
  }
  SECTION("several Pc (two conjunctions, the window after the earliest TCA)") {
    const AggregatePcPlanner planner(test::offset_pair(4503.0), {10.0, 10.0}, 1e-4, 1);
    const AggregateAvoidanceBurn b = planner.plan_at(3.0 * 3600);
    REQUIRE(plan_has_burn(b.status));
    REQUIRE(b.dv_norm_mps > 0.0);
    const CircularOrbit& reference = planner.each_planner().problem(0).reference_orbit();
    check_return_by_cvode(reference, b, return_after_burn(reference, b, window));
  }
}

TEST_CASE("return_after_burn: no burn needs no return; a burn without an impulse is refused",
          "[avoidance][restitution][concept]") {
  const CircularOrbit leo = find_regime("leo").orbit();
  const ProximityBox box = find_regime("leo").box;
  Burn none;
  none.status = PlanStatus::not_needed;
  none.t_before_tca_s = 3600.0;
  none.dv_rtn_mps = Vector3d(1.0, 2.0, 3.0);  // ignored: not_needed is no impulse
  const ReturnAfterBurn after = return_after_burn(leo, none, window);
  CHECK(after.state_at_tca.isZero(0.0));
  CHECK(after.dv_total_mps == 0.0);
  for (PlanStatus s : {PlanStatus::failed, PlanStatus::blackout}) {
    Burn b = none;
    b.status = s;
    CHECK_THROWS_WITH(return_after_burn(leo, b, window), Catch::Matchers::Contains("has no impulse"));
  }
  Burn early = box_exit_burn(leo, box, 3600.0);
  early.t_before_tca_s = 0.0;
  CHECK_THROWS_AS(return_after_burn(leo, early, window), invalid_argument);
}

TEST_CASE("nlopt_cross_check: NLopt finds the exact planners' minimum (box exit, one Pc)",
          "[avoidance][nlopt][concept]") {
  SECTION("box exit: closed form against NLopt, LEO and GEO") {
    for (const RegimePreset& c : regime_presets()) {
      for (double t_h : {0.5, 3.0, 20.0}) {
        const Burn b = box_exit_burn(c.orbit(), c.box, t_h * 3600);
        const NloptCrossCheck check =
            nlopt_cross_check(b, CwTransitionModel(c.orbit()), BoxExitCriterion(c.box), 100.0);
        INFO(c.name << " at " << t_h << " h: " << check.nlopt.message);
        REQUIRE(check.nlopt.status == PlanStatus::ok);
        CHECK(std::abs(check.rel_gap) <= nlopt_agrees_rel);
        CHECK(check.rel_gap == check.nlopt.dv_norm_mps / b.dv_norm_mps - 1.0);
      }
    }
  }
  SECTION("one Pc: the certified boundary search against NLopt on the PcCriterion") {
    const AvoidanceProblem p = cara_problem(1e-5);
    const ExactAvoidancePlanner planner(p);
    for (double t_h : {1.0, 6.0}) {
      const AvoidanceBurn b = planner.plan_at(t_h * 3600);
      REQUIRE(b.status == PlanStatus::ok);
      const NloptCrossCheck check = nlopt_cross_check(b, p.model(), PcCriterion(p));
      INFO("t = " << t_h << " h: " << check.nlopt.message);
      REQUIRE(check.nlopt.status != PlanStatus::failed);
      CHECK(std::abs(check.rel_gap) <= nlopt_agrees_rel);
    }
  }
}

TEST_CASE("nlopt_cross_check: no gap without a planner impulse, and NLopt still runs", "[avoidance][nlopt][concept]") {
  const RegimePreset& leo = find_regime("leo");
  const CwTransitionModel model(leo.orbit());
  const BoxExitCriterion criterion(leo.box);
  const Burn exact = box_exit_burn(leo.orbit(), leo.box, 3600.0);
  // The closed form's impulse under every status without one: the status alone decides.
  for (PlanStatus s : {PlanStatus::failed, PlanStatus::not_needed, PlanStatus::blackout}) {
    Burn b = exact;
    b.status = s;
    const NloptCrossCheck check = nlopt_cross_check(b, model, criterion, 100.0);
    INFO(plan_status_name(s));
    CHECK(std::isnan(check.rel_gap));
    CHECK(check.nlopt.starts > 0);
    CHECK(check.nlopt.status == PlanStatus::ok);
  }
  // A usable burn without a finite, nonzero |dv| has no gap either.
  for (double norm : {0.0, std::numeric_limits<double>::infinity()}) {
    Burn b = exact;
    b.dv_norm_mps = norm;
    CHECK(std::isnan(nlopt_cross_check(b, model, criterion, 100.0).rel_gap));
  }
  CHECK(std::isfinite(nlopt_cross_check(exact, model, criterion, 100.0).rel_gap));
  Burn late = exact;
  late.t_before_tca_s = -1.0;
  CHECK_THROWS_AS(nlopt_cross_check(late, model, criterion, 100.0), invalid_argument);
}

TEST_CASE("return_after_burn: a phase beyond the limit or a non-finite impulse is refused",
          "[avoidance][restitution][concept]") {
  const RegimePreset& leo = find_regime("leo");
  Burn b = box_exit_burn(leo.orbit(), leo.box, 3600.0);
  Burn far = b;
  far.t_before_tca_s = 2.0 * max_burn_phase_rad / leo.orbit().mean_motion_radps();
  CHECK_THROWS_WITH(return_after_burn(leo.orbit(), far, window), Catch::Matchers::Contains("orbit phase"));
  Burn bad = b;
  bad.dv_rtn_mps(1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(return_after_burn(leo.orbit(), bad, window), Catch::Matchers::Contains("dv_rtn_mps"));
}

TEST_CASE("avoidance_burn_at re-evaluates the exact planner's burn; evaluate adds the execution error",
          "[avoidance][concept]") {
  const AvoidanceProblem p = cara_problem(1e-4);
  const double t = 6.0 * 3600;
  const AvoidanceBurn planned = ExactAvoidancePlanner(p).plan_at(t);
  REQUIRE(planned.status == PlanStatus::ok);
  const AvoidanceBurn again = avoidance_burn_at(p, t, planned.dv_rtn_mps);
  CHECK(again.status == PlanStatus::failed);  // the caller's to set
  CHECK((again.miss_after_m - planned.miss_after_m).norm() <= 1e-12 * planned.miss_after_m.norm());
  CHECK_THAT(again.pc_after, Catch::Matchers::WithinRel(planned.pc_after, 1e-12));
  CHECK(again.violation_after <= 0.0);
  // A burn at TCA does not move the miss; a bad time or impulse is refused.
  CHECK(avoidance_burn_at(p, 0.0, planned.dv_rtn_mps).miss_after_m == p.miss_before_m());
  CHECK_THROWS_AS(avoidance_burn_at(p, -1.0, planned.dv_rtn_mps), invalid_argument);
  CHECK_THROWS(avoidance_burn_at(p, t, Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0)));

  const ExecutionError error{0.05, 0.01};
  const ExecutionErrorPlanner planner(p, error);
  const ExecutionErrorBurn with = planner.evaluate(t, planned.dv_rtn_mps, ExecutionErrorBurn{});
  const Pc2dResult direct = pc_with_execution_error(p, t, planned.dv_rtn_mps, error);
  CHECK(with.pc_after == direct.pc);
  CHECK_THAT(with.violation_after, Catch::Matchers::WithinAbs(std::log(direct.pc / 1e-4), 1e-12));
  CHECK(with.pc_after > planned.pc_after);  // the burn's scatter adds risk at this burn
  CHECK_THAT(with.pc_after_without_error, Catch::Matchers::WithinRel(planned.pc_after, 1e-12));
  // A zero error on a miss-distance requirement: the violation is the miss one.
  const AvoidanceProblem miss(read_conjunction((std::filesystem::path(CAVOID_CDM_DATA_DIR) / cara_cdm).string()), 10.0,
                              AvoidanceRequirement::miss_at_least(2000.0), 1);
  const ExecutionErrorBurn none =
      ExecutionErrorPlanner(miss, ExecutionError{}).evaluate(t, planned.dv_rtn_mps, ExecutionErrorBurn{});
  CHECK_THAT(none.violation_after, Catch::Matchers::WithinAbs(std::log(2000.0 / none.miss_after_m.norm()), 1e-12));
}
