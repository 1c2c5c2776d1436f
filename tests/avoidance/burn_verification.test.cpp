#include "cavoid/avoidance/burn_verification.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

/// A real CARA conjunction (LEO, Pc 1.56e-3 before any burn, the CLI tests' CDM).
Conjunction cara_case() {
  return read_conjunction(std::string(CAVOID_CDM_DATA_DIR) +
                          "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
}

/// The verification's own tolerance, |Pc / max_pc - 1| <= 1e-3 (as required), for a result
/// that says converged.
constexpr double refined_rel = 1e-3;

/// The exact linearised map against the nonlinear motion of the same dynamics at a short
/// lead: the second-order terms are ~ dv / v ~ 1e-5 of the displacement, which moves ln Pc
/// by (m / sigma^2) dm ~ 1e-3 at most here: 1 % bounds it.
constexpr double linear_at_short_lead_rel = 1e-2;

}  // namespace

TEST_CASE("verification: no burn reproduces the CDM's encounter", "[verification]") {
  const Conjunction c = cara_case();
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const AvoidanceProblem problem(c, hbr, req, 1);
  const BurnVerifier verifier(c, hbr, req, 1, 3600.0);
  const VerifiedEncounter e = verifier.evaluate(1800.0, Vector3d::Zero());
  REQUIRE(e.found);
  // The CDM's states are at TCA to their printed precision (mm, mm/s): the shift is below 1 ms,
  // and the Pc that of the CDM to 1e-5 relative (both RTN frames turn by n shift ~ 1e-7 rad,
  // which moves Pc by 1.6e-6 here).
  INFO("shift " << e.tca_shift_s << " s, Pc " << e.pc << " vs " << problem.pc(problem.miss_before_m()).pc);
  CHECK(std::abs(e.tca_shift_s) < 1e-3);
  CHECK(test::close(e.pc, problem.pc(problem.miss_before_m()).pc, 1e-5));
}

TEST_CASE("verification: the Kepler plan holds under two-body motion; J2 plans are refined to the threshold",
          "[verification]") {
  const Conjunction c = cara_case();
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const double t_max = 72 * 3600.0;
  for (Dynamics d : {Dynamics::kepler, Dynamics::j2}) {
    const auto model = make_transition_model(d, c, 1, t_max);
    const AvoidanceProblem problem(c, hbr, req, 1, model);
    const ExactAvoidancePlanner planner(problem);
    const auto verifier = make_verifier(d, c, hbr, req, 1, t_max, model);
    for (double t : {1800.0, 6 * 3600.0, 48 * 3600.0}) {
      const AvoidanceBurn b = planner.plan_at(t);
      REQUIRE(b.status == AvoidanceStatus::ok);
      const VerifiedEncounter e = verifier->evaluate(t, b.dv_rtn_mps);
      REQUIRE(e.found);
      INFO(dynamics_name(d) << ", t = " << t << ": verified Pc / max_pc at the linear burn " << e.pc / req.max_pc);
      if (t < 3600.0) CHECK(std::abs(e.pc / req.max_pc - 1) <= linear_at_short_lead_rel);
      const RefinedBurn r = verifier->refine(t, b.dv_rtn_mps, linear_violation_slope(problem, t, b.dv_rtn_mps));
      INFO("refined: " << r.message << ", iterations " << r.iterations << ", Pc / max_pc " << r.encounter.pc / 1e-4);
      REQUIRE(r.converged);
      CHECK(std::abs(r.encounter.pc / req.max_pc - 1) <= refined_rel);
      CHECK(r.iterations <= 4);
      // Scaled along the planned direction only.
      CHECK(r.dv_rtn_mps.normalized().dot(b.dv_rtn_mps.normalized()) > 1 - 1e-12);
    }
  }
}

TEST_CASE("verification: a CW plan at 48 h misses the J2 threshold, and refinement corrects it", "[verification]") {
  const Conjunction c = cara_case();
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const AvoidanceProblem problem(c, hbr, req, 1);  // CW
  const ExactAvoidancePlanner planner(problem);
  const double t = 48 * 3600.0;
  const auto verifier = make_verifier(Dynamics::j2, c, hbr, req, 1, t);
  const AvoidanceBurn b = planner.plan_at(t);
  const VerifiedEncounter e = verifier->evaluate(t, b.dv_rtn_mps);
  INFO("CW burn under J2: Pc / max_pc = " << e.pc / req.max_pc);
  CHECK(std::abs(e.pc / req.max_pc - 1) > 0.01);
  const RefinedBurn r = verifier->refine(t, b.dv_rtn_mps, linear_violation_slope(problem, t, b.dv_rtn_mps));
  CHECK(r.converged);
  CHECK(std::abs(r.encounter.pc / req.max_pc - 1) <= refined_rel);
}

TEST_CASE("verification: the burn's deviation by variation of constants matches the CVODE integration",
          "[verification][deviation]") {
  // Two independent ways to the same deviation (quadrature over the stored transition
  // matrices; CVODE on the septic reference): they agreed to < 1e-4 m up to 72 h in
  // development. 1 mm bounds that with a margin and moves Pc by < 1e-3 relative here.
  constexpr double methods_agree_m = 1e-3;
  const Conjunction c = cara_case();
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const double t_max = 48 * 3600.0;
  const auto model = make_transition_model(Dynamics::j2, c, 1, t_max);
  const AvoidanceProblem problem(c, hbr, req, 1, model);
  const ExactAvoidancePlanner planner(problem);
  VerificationOptions by_cvode;
  by_cvode.deviation_by_quadrature = false;
  const auto fast = make_verifier(Dynamics::j2, c, hbr, req, 1, t_max, model);
  const auto slow = make_verifier(Dynamics::j2, c, hbr, req, 1, t_max, model, by_cvode);
  for (double lead_h : {1.0, 12.0, 48.0}) {
    const double t = lead_h * 3600.0;
    const AvoidanceBurn b = planner.plan_at(t);
    const VerifiedEncounter q = fast->evaluate(t, b.dv_rtn_mps), i = slow->evaluate(t, b.dv_rtn_mps);
    REQUIRE(q.found);
    REQUIRE(i.found);
    INFO("lead " << lead_h << " h: miss " << q.miss_m.transpose() << " vs " << i.miss_m.transpose());
    CHECK(q.deviation_passes >= 2);
    CHECK(i.deviation_passes == 0);
    CHECK((q.miss_m - i.miss_m).norm() <= methods_agree_m);
    CHECK(std::abs(q.pc / i.pc - 1.0) <= refined_rel);
  }
}
