#include "cavoid/avoidance/several_verification.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "avoidance/conjunction_pairs.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "conjunction/synthetic_conjunction.hpp"

using namespace cavoid;

namespace {

/// The verification's own tolerance, |Pc / max_pc - 1| <= 1e-3, for a converged result.
constexpr double refined_rel = 1e-3;

}  // namespace

TEST_CASE("several conjunctions, j2: each verified from its own TCA state, the burn refined to the threshold",
          "[verification][multi]") {
  const auto cs = test::three_hour_pair();
  const std::vector<double> hbr{10.0, 10.0};
  const auto req = AvoidanceRequirement::pc_at_most(1e-5);
  for (double lead_h : {2.0, 24.0}) {
    const double t = lead_h * 3600.0;
    const SeveralConjunctions several = several_conjunctions(cs, hbr, req, 1, Dynamics::j2, t + 3600.0);
    REQUIRE(several.tca_offsets_s[1] == 3 * 3600.0);
    const SeveralBurnVerifier verifier(Dynamics::j2, cs, hbr, req, 1, several, t + 3600.0);
    const MultiConjunctionPlanner planner = MultiConjunctionPlanner::of(several.problems, several.tca_offsets_s);
    const MultiAvoidanceBurn plan = planner.plan_at(t);
    REQUIRE(plan.status == AvoidanceStatus::ok);
    const RefinedSeveralBurn r = verifier.refine(t, plan.dv_rtn_mps);
    INFO("lead " << lead_h << " h: plan " << plan.dv_norm_mps << " m/s, refined " << r.dv_rtn_mps.norm() << " m/s, Pc "
                 << r.encounters[0].pc << ", " << r.encounters[1].pc << ", " << r.message);
    REQUIRE(r.converged);
    REQUIRE(r.encounters.size() == 2);
    CHECK(std::abs(r.pc_max() / req.max_pc - 1.0) <= refined_rel);
    for (const auto& e : r.encounters) CHECK(e.pc <= req.max_pc * (1.0 + refined_rel));
    CHECK(r.binding().pc == r.pc_max());
    // Each conjunction at its own lead time: a single-conjunction verifier of CDM i (its own
    // reference trajectory) at t + offset_i sees the same encounter. Same algorithm, separate
    // construction and times: agreement to the deviation's tolerance (1e-4 m) and beyond.
    constexpr double same_encounter_rel = 1e-6;
    for (std::size_t i = 0; i < 2; ++i) {
      const double lead_i = t + several.tca_offsets_s[i];
      const auto single = make_verifier(Dynamics::j2, cs[i], hbr[i], req, 1, lead_i + 60.0);
      const VerifiedEncounter e = single->evaluate(lead_i, r.dv_rtn_mps);
      CHECK(std::abs(e.pc / r.encounters[i].pc - 1.0) <= same_encounter_rel);
    }
  }
}

TEST_CASE("several conjunctions: cw dynamics give the CW problems exactly; bad input throws", "[multi]") {
  const auto cs = test::three_hour_pair();
  const std::vector<double> hbr{10.0, 10.0};
  const auto req = AvoidanceRequirement::pc_at_most(1e-5);
  const SeveralConjunctions cw = several_conjunctions(cs, hbr, req, 1);
  const SeveralConjunctions cw2 = several_conjunctions(cs, hbr, req, 1, Dynamics::cw, 3600.0);
  for (std::size_t i = 0; i < 2; ++i)
    CHECK(cw.problems[i].miss_from_impulse(5000.0) == cw2.problems[i].miss_from_impulse(5000.0));
  const SeveralConjunctions kepler = several_conjunctions(cs, hbr, req, 1, Dynamics::kepler, 3600.0);
  CHECK_THROWS_AS(several_conjunctions(cs, hbr, req, 1, Dynamics::j2, 0.0), invalid_argument);
  CHECK_THROWS_AS(SeveralBurnVerifier(Dynamics::j2, cs, {10.0}, req, 1, kepler, 3600.0), invalid_argument);
}
