// One burn for several conjunctions with the burn's execution error under kepler / j2: the plan
// on each conjunction's model map (SeveralExecutionErrorPlanner), verified and refined by
// SeveralBurnVerifier with the burn's covariance in each verified Pc_i; the refined Pc_i
// recomputed independently.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "avoidance/conjunction_pairs.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/several_execution_error.hpp"
#include "cavoid/avoidance/several_verification.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "conjunction/synthetic_conjunction.hpp"

using namespace cavoid;

namespace {

/// The verification's tolerances: its default (VerificationOptions::relative_tolerance, 1e-3;
/// the linear plans here are already within it, 0 iterations) and a tight one that makes the
/// refinement step with the error (secants on the Pc_i that include it).
constexpr double default_rel = 1e-3;
constexpr double tight_rel = 1e-7;
/// The independent Pc maps the burn covariance by the Jacobian of the nonlinear propagation
/// (central differences) instead of the model's linear map: they differ by the model's error
/// over the lead (kepler / j2 maps against the propagation, up to burn_verification.test.cpp's
/// 1 %), on the burn's share of the Pc only (here the error moves the binding Pc by ~10 %):
/// 2e-3. Seen: 1.5e-5 (2 h lead) and 1e-6 (24 h). Leaving the error out of the verified Pc_i
/// would differ by the ~10 %.
constexpr double independent_map_rel = 2e-3;
/// Central-difference step [m/s]: O(h^2) truncation negligible, the deviation's 1e-4 m
/// tolerance over a miss change ~ 1e4 m/(m/s) * h ~ 1 m gives ~1e-4 relative.
constexpr double fd_step_mps = 1e-4;

Vector3d relative_position(const VerifiedEncounter& e) { return e.at_new_tca.object1.r_m - e.at_new_tca.object2.r_m; }

/// Pc of conjunction c with the burn dv at lead t, recomputed independently of the library's
/// mapping: a single-CDM verifier of its own propagates the burn; the burn's covariance is
/// mapped into the new encounter plane by J = P^T d(r1 - r2)/d(dv), d/d(dv) by central
/// differences of that nonlinear propagation (the TCA shift moves along v_rel, out of the plane).
double independent_pc(Dynamics d, const Conjunction& c, double hbr, const AvoidanceRequirement& req, double t,
                      const Vector3d& dv, const ExecutionError& error) {
  const auto verifier = make_verifier(d, c, hbr, req, 1, t + 60.0);
  const VerifiedEncounter e = verifier->evaluate(t, dv);
  REQUIRE(e.found);
  const EncounterGeometry geo = encounter_geometry(e.at_new_tca);
  Eigen::Matrix3d dr = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const Vector3d h = fd_step_mps * Vector3d::Unit(k);
    const VerifiedEncounter plus = verifier->evaluate(t, dv + h);
    const VerifiedEncounter minus = verifier->evaluate(t, dv - h);
    REQUIRE(plus.found);
    REQUIRE(minus.found);
    dr.col(k) = (relative_position(plus) - relative_position(minus)) / (2.0 * fd_step_mps);
  }
  const Matrix23d j = geo.plane_axes.transpose() * dr;
  const Matrix2d c0 = 0.5 * (geo.covariance_m2 + geo.covariance_m2.transpose());
  const Matrix2d burn = j * burn_covariance_rtn(dv, error) * j.transpose();
  const Pc2dResult r = pc_2d(geo.miss_m, Matrix2d(c0 + burn), hbr);
  REQUIRE(r.converged);
  return r.pc;
}

}  // namespace

TEST_CASE(
    "several conjunctions with the execution error, kepler and j2: verified Pc_i with the burn covariance "
    "at the target, recomputed independently",
    "[verification][multi][execution_error]") {
  const auto cs = test::three_hour_pair();
  const std::vector<double> hbr{10.0, 10.0};
  const double max_pc = 1e-5;
  const auto req = AvoidanceRequirement::pc_at_most(max_pc);
  const ExecutionError error{0.05, 0.02};
  for (Dynamics d : {Dynamics::kepler, Dynamics::j2}) {
    for (bool aggregate : {false, true}) {
      for (double lead_h : {2.0, 24.0})
        for (double refined_rel : {default_rel, tight_rel}) {
          const double t = lead_h * 3600.0, t_max = t + 3600.0;
          AggregatePcOptions options;
          options.aggregate = aggregate;
          options.dynamics = d;
          options.t_max_before_first_tca_s = t_max;
          const SeveralExecutionErrorPlanner planner(cs, hbr, max_pc, 1, options, error);
          const SeveralExecutionErrorBurn plan = planner.plan_at(t);
          INFO(dynamics_name(d) << (aggregate ? " aggregate" : " each") << ", lead " << lead_h << " h, tolerance "
                                << refined_rel << ": " << plan.message);
          REQUIRE(plan.status == PlanStatus::uncertified);
          const SeveralConjunctions several = several_conjunctions(cs, hbr, req, 1, d, t_max);
          VerificationOptions vo;
          vo.relative_tolerance = refined_rel;
          const SeveralBurnVerifier verifier(d, cs, hbr, req, 1, several, t_max, vo);
          const RefinedSeveralBurn r =
              aggregate ? verifier.refine_aggregate_with_execution_error(t, plan.dv_rtn_mps, max_pc, error)
                        : verifier.refine_with_execution_error(t, plan.dv_rtn_mps, error);
          INFO("plan " << plan.dv_norm_mps << " m/s, refined " << r.dv_rtn_mps.norm() << " m/s in " << r.iterations
                       << " iterations: " << r.message);
          REQUIRE(r.converged);
          REQUIRE(r.encounters.size() == 2);
          if (refined_rel == tight_rel) CHECK(r.iterations > 0);
          std::vector<double> verified, independent;
          for (std::size_t i = 0; i < 2; ++i) {
            verified.push_back(r.encounters[i].pc);
            independent.push_back(
                independent_pc(d, cs[i], hbr[i], req, t + several.tca_offsets_s[i], r.dv_rtn_mps, error));
            INFO("conjunction " << i + 1 << ": verified " << verified[i] << ", independent " << independent[i]);
            CHECK(std::abs(independent[i] / verified[i] - 1.0) <= independent_map_rel);
          }
          const double req_verified = aggregate ? aggregate_pc(verified) : std::max(verified[0], verified[1]);
          const double req_independent =
              aggregate ? aggregate_pc(independent) : std::max(independent[0], independent[1]);
          CHECK(std::abs(req_verified / max_pc - 1.0) <= refined_rel);
          CHECK(std::abs(req_independent / max_pc - 1.0) <= refined_rel + independent_map_rel);
          // The error costs |dv|: refined without it, the same plan needs a smaller burn.
          const RefinedSeveralBurn none =
              aggregate ? verifier.refine_aggregate(t, plan.dv_rtn_mps, max_pc) : verifier.refine(t, plan.dv_rtn_mps);
          REQUIRE(none.converged);
          CHECK(none.dv_rtn_mps.norm() < r.dv_rtn_mps.norm());
        }
    }
  }
}
