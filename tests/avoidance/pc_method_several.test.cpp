// Several conjunctions sized on Nc2D (pc_method_several.hpp), on the real CDM 000038771...
// and its synthetic copy with another secondary and a later TCA (data/cdm/fixtures/several):
// the plan's largest (or aggregate) Nc2D after the burn recomputed here from burned states
// built by hand, and a scan along the direction showing no smaller scale meets the target.
#include "cavoid/avoidance/pc_method_several.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <vector>

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/several_conjunctions.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"

using namespace cavoid;

namespace {

constexpr double max_pc = 1e-6, t_burn = 6 * 3600.0, hbr = 20.0;
/// Relative agreement of F at the returned burn with max_pc: the root tolerance (1e-4 in s)
/// times |d ln F / d ln s| (a few tens near the crossing).
constexpr double root_rel = 1e-2;
constexpr int scan_points = 40;
/// 1 - (1 - a)(1 - b) written out here cancels to ~1e-16 / 1e-6 relative against the
/// library's -expm1(sum log1p(-pc)).
constexpr double combine_rel = 1e-9;

std::vector<Conjunction> pair() {
  const auto dir = std::filesystem::path(CAVOID_CDM_DATA_DIR);
  return {read_conjunction(dir / "cara-pc" / "000038771_conj_000030802_20201216_182131_20201215_171306.cdm"),
          read_conjunction(dir / "fixtures" / "several" / "second_secondary.cdm")};
}

/// Nc2D of conjunction c after dv at lead t under p's linear map, built here: the primary's
/// RTN at TCA rotated to inertial, position change B(t) dv and velocity change D(t) dv.
double nc2d_by_hand(const AvoidanceProblem& p, const Conjunction& c, double t, const Vector3d& dv) {
  const Matrix3d m = rtn_to_inertial(c.object1.r_m, c.object1.v_mps);
  Vector6d x1, x2;
  x1 << c.object1.r_m + m * (p.model().position_from_impulse(t) * dv),
      c.object1.v_mps + m * (p.model().velocity_from_impulse(t) * dv);
  x2 << c.object2.r_m, c.object2.v_mps;
  const Nc2dResult r =
      nc2d(x1, covariance_rtn_to_inertial(c.object1), x2, covariance_rtn_to_inertial(c.object2), hbr, Nc2dOptions{});
  REQUIRE(r.converged());
  return r.nc;
}

double combined(const std::vector<double>& pc, bool aggregate) {
  return aggregate ? 1.0 - (1.0 - pc[0]) * (1.0 - pc[1]) : std::max(pc[0], pc[1]);
}

}  // namespace

TEST_CASE("several conjunctions under Nc2D: the target met at the first crossing along the 2-D plan's direction",
          "[pc_method][multi]") {
  const std::vector<Conjunction> cs = pair();
  const auto req = AvoidanceRequirement::pc_at_most(max_pc);
  SeveralConjunctions several = several_conjunctions(cs, {hbr, hbr}, req, 1);
  const MultiConjunctionPlanner planner = MultiConjunctionPlanner::of(several.problems, several.tca_offsets_s);
  const std::vector<PcMethod> methods{PcMethod::nc2d, PcMethod::nc2d};
  for (bool aggregate : {false, true}) {
    INFO("aggregate " << aggregate);
    const PcMethodSeveralBurn b = plan_pc_method_several_burn(planner, cs, methods, t_burn, aggregate);
    INFO(b.burn.message);
    REQUIRE(b.burn.status == PlanStatus::uncertified);
    REQUIRE(b.burn.conjunctions.size() == 2);
    // Recomputed by hand at the returned dv, each conjunction at its own lead.
    std::vector<double> before(2), after(2);
    for (std::size_t i = 0; i < 2; ++i) {
      const double t_i = t_burn + several.tca_offsets_s[i];
      before[i] = nc2d_by_hand(planner.problem(i), cs[i], t_i, Vector3d::Zero());
      after[i] = nc2d_by_hand(planner.problem(i), cs[i], t_i, b.burn.dv_rtn_mps);
      CHECK(b.burn.conjunctions[i].pc_after == Approx(after[i]).epsilon(1e-12));
      CHECK(b.burn.conjunctions[i].pc_before == Approx(before[i]).epsilon(1e-12));
    }
    REQUIRE(combined(before, aggregate) > max_pc);
    const double f = combined(after, aggregate);
    CHECK(f <= max_pc);
    CHECK(f == Approx(max_pc).epsilon(root_rel));
    CHECK(f == Approx(b.pc_after).epsilon(combine_rel));
    if (aggregate) CHECK(f == Approx(aggregate_pc(after)).epsilon(combine_rel));
    // No smaller scale along the direction meets the target (a scan of (0, s)).
    const double s = b.burn.dv_norm_mps;
    const Vector3d u = b.burn.dv_rtn_mps / s;
    double f_min = 1.0;
    for (int k = 1; k < scan_points; ++k) {
      const double sk = s * k / scan_points;
      std::vector<double> pc(2);
      for (std::size_t i = 0; i < 2; ++i)
        pc[i] = nc2d_by_hand(planner.problem(i), cs[i], t_burn + several.tca_offsets_s[i], sk * u);
      f_min = std::min(f_min, combined(pc, aggregate));
    }
    CHECK(f_min > max_pc);
  }
}

TEST_CASE("several conjunctions under Nc2D: not needed within the target; mismatched inputs refused",
          "[pc_method][multi]") {
  const std::vector<Conjunction> cs = pair();
  SeveralConjunctions several = several_conjunctions(cs, {hbr, hbr}, AvoidanceRequirement::pc_at_most(0.5), 1);
  const MultiConjunctionPlanner planner = MultiConjunctionPlanner::of(several.problems, several.tca_offsets_s);
  const PcMethodSeveralBurn b =
      plan_pc_method_several_burn(planner, cs, {PcMethod::nc2d, PcMethod::nc2d}, t_burn, false);
  CHECK(b.burn.status == PlanStatus::not_needed);
  CHECK(b.burn.dv_norm_mps == 0.0);
  CHECK_THROWS_AS(plan_pc_method_several_burn(planner, cs, {PcMethod::nc2d}, t_burn, false), invalid_argument);
}
