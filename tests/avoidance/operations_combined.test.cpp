// The operational constraints together, and with the nonlinear verification of kepler/j2.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/operational_constraints.hpp"
#include "cavoid/avoidance/several_conjunctions.hpp"
#include "cavoid/avoidance/several_verification.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/core/constants.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// BurnVerifier's refinement stops at |Pc / max_pc - 1| <= 1e-3 (VerificationOptions).
constexpr double refined_rel = 1e-3;
/// A burn stays on its axis when its direction agrees with it to rounding of the scaling.
constexpr double on_axis = 1e-12;
/// The aggregate along an axis ends on T by bisection to 1e-13 in s; the Pc kernel ~1e-12.
constexpr double on_threshold_rel = 1e-9;

Conjunction cdm(const std::string& rel) {
  Conjunction c = read_conjunction(std::string(CAVOID_CDM_DATA_DIR) + "/" + rel);
  c.source = rel;
  return c;
}
const char* const metop = "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
}  // namespace

TEST_CASE("fixed axis with --dynamics kepler and j2: the refined burn stays on the axis",
          "[avoidance][operations][axis][verification]") {
  const Conjunction c = cdm(metop);
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-5);
  const double t_max = 12 * 3600.0;
  for (Dynamics d : {Dynamics::kepler, Dynamics::j2}) {
    const auto model = make_transition_model(d, c, 1, t_max);
    const AvoidanceProblem problem(c, hbr, req, 1, model);
    const auto verifier = make_verifier(d, c, hbr, req, 1, t_max, model);
    for (const char* name : {"intrack", "1,1,0"}) {
      const Vector3d u = parse_thrust_axis(name);
      const FixedAxisBurn b = FixedAxisPlanner(problem, u).plan_at(6 * 3600.0);
      REQUIRE(b.status == PlanStatus::ok);
      const RefinedBurn r = verifier->refine(b.t_before_tca_s, b.dv_rtn_mps,
                                             linear_violation_slope(problem, b.t_before_tca_s, b.dv_rtn_mps));
      INFO(dynamics_name(d) << " " << name << ": " << r.message << ", Pc / max_pc " << r.encounter.pc / req.max_pc);
      REQUIRE(r.converged);
      CHECK(std::abs(r.encounter.pc / req.max_pc - 1.0) <= refined_rel);
      CHECK(r.dv_rtn_mps.normalized().cross(u).norm() <= on_axis);
    }
  }
}

TEST_CASE("trigger + blackout + axis + aggregate at once", "[avoidance][operations][aggregate][blackout]") {
  const std::vector<Conjunction> cs{cdm(metop), cdm("fixtures/several/second_secondary.cdm")};
  const std::vector<double> hbr{resolve_hard_body_radius(cs[0]).hbr_m, resolve_hard_body_radius(cs[1]).hbr_m};
  AggregatePcOptions o;
  o.axis = parse_thrust_axis("intrack");
  const double target = 1e-5;
  const AggregatePcPlanner planner(cs, hbr, target, 1, o);
  OperationalConstraints oc;
  oc.trigger_pc = 1e-4;
  oc.blackouts = {BlackoutWindow::hours(2, 3), BlackoutWindow::hours(5, 4.5)};
  oc.validate(target);
  REQUIRE(oc.triggered(planner.pc_before(), true));
  const auto cp = constrained(planner, oc, true, [&](double t) { return planner.unburnt(t); });
  const BurnWindow window{3600.0, 6 * 3600.0};
  const AggregateAvoidanceBurn best = best_constrained_burn_in(cp, oc, window, 600.0, planner.shortest_period_s());
  INFO(best.message << " at " << best.t_before_tca_s << " s: " << best.dv_norm_mps << " m/s");
  REQUIRE(best.status == PlanStatus::ok);
  CHECK(!oc.blacked_out(best.t_before_tca_s));
  CHECK(best.dv_rtn_mps.normalized().cross(*o.axis).norm() <= on_axis);
  CHECK(aggregate_pc(planner.pc_after(best.t_before_tca_s, best.dv_rtn_mps)) <= target * (1 + on_threshold_rel));
  CHECK(cp.plan_at(2.5 * 3600).status == PlanStatus::blackout);
  // The trigger above the aggregate: nothing to do anywhere.
  OperationalConstraints quiet = oc;
  quiet.trigger_pc = 0.5;
  const auto cq = constrained(planner, quiet, quiet.triggered(planner.pc_before(), true),
                              [&](double t) { return planner.unburnt(t); });
  CHECK(cq.plan_at(3600.0).status == PlanStatus::not_needed);
  CHECK(cq.plan_at(3600.0).pc_aggregate_after == planner.pc_before());
}

TEST_CASE("aggregate Pc and fixed axis with kepler/j2 maps, verified by nonlinear propagation",
          "[avoidance][operations][aggregate][verification]") {
  const std::vector<Conjunction> cs{cdm(metop), cdm("fixtures/several/second_secondary.cdm")};
  const std::vector<double> hbr{resolve_hard_body_radius(cs[0]).hbr_m, resolve_hard_body_radius(cs[1]).hbr_m};
  const double target = 1e-5, t = 6 * 3600.0, t_max = 6 * 3600.0;
  const auto req = AvoidanceRequirement::pc_at_most(target);
  AggregatePcOptions cw_options;
  const AggregateAvoidanceBurn cw = AggregatePcPlanner(cs, hbr, target, 1, cw_options).plan_at(t);
  for (Dynamics d : {Dynamics::kepler, Dynamics::j2}) {
    for (bool axis : {false, true}) {
      AggregatePcOptions o;
      o.dynamics = d;
      o.t_max_before_first_tca_s = t_max;
      if (axis) o.axis = parse_thrust_axis("intrack");
      const AggregatePcPlanner planner(cs, hbr, target, 1, o);
      const AggregateAvoidanceBurn b = planner.plan_at(t);
      INFO(dynamics_name(d) << (axis ? " intrack: " : " free: ") << b.message);
      REQUIRE(plan_has_burn(b.status));
      // The linear aggregate from its definition, each Pc from that model's own problem.
      const SeveralConjunctions s = several_conjunctions(cs, hbr, req, 1, d, t_max);
      double survive = 1.0;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const AvoidanceProblem& p = s.problems[i];
        survive *= 1.0 - p.pc(p.miss_before_m() + p.miss_from_impulse(t + s.tca_offsets_s[i]) * b.dv_rtn_mps).pc;
      }
      CHECK(std::abs((1.0 - survive) / target - 1.0) <= on_threshold_rel);
      // The model matters (the check discriminates): not the CW burn.
      if (!axis) CHECK(std::abs(b.dv_norm_mps / cw.dv_norm_mps - 1.0) > 1e-3);
      // Nonlinear: refined on the verified aggregate, then each conjunction re-propagated by its
      // own BurnVerifier at its own lead (its reference trajectory integrated again, not shared
      // with the problem's model) and the aggregate recomputed from its definition.
      const SeveralBurnVerifier verifier(d, cs, hbr, req, 1, s, t_max);
      const RefinedSeveralBurn r = verifier.refine_aggregate(t, b.dv_rtn_mps, target);
      INFO(r.message);
      REQUIRE(r.converged);
      double survive_verified = 1.0;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const auto one = make_verifier(d, cs[i], hbr[i], req, 1, t_max + s.tca_offsets_s[i]);
        const VerifiedEncounter e = one->evaluate(t + s.tca_offsets_s[i], r.dv_rtn_mps);
        REQUIRE(e.found);
        survive_verified *= 1.0 - e.pc;
      }
      CHECK(std::abs((1.0 - survive_verified) / target - 1.0) <= refined_rel);
      if (axis) CHECK(r.dv_rtn_mps.normalized().cross(*o.axis).norm() <= on_axis);
    }
  }
}
