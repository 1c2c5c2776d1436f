// Several conjunctions sized on Nc2D (pc_method_several.hpp), on the real CDM 000038771...
// and its synthetic copy with another secondary and a later TCA (data/cdm/fixtures/several):
// the plan's largest (or aggregate) Nc2D after the burn (with methods {2d, nc2d}: the 2-D Pc
// of one, Nc2D of the other) recomputed here from burned states built by hand, and a scan
// along the direction showing no smaller scale meets the target; a failed burn's outcomes.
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

/// Conjunction i's Pc under `method` after dv at lead t, built here: Nc2D on burned states
/// (nc2d_by_hand), the 2-D Pc of p on its linear miss after dv.
double method_pc_by_hand(const AvoidanceProblem& p, const Conjunction& c, PcMethod method, double t,
                         const Vector3d& dv) {
  if (method == PcMethod::nc2d) return nc2d_by_hand(p, c, t, dv);
  REQUIRE(method == PcMethod::pc2d);
  const Pc2dResult r = p.pc(p.miss_before_m() + p.miss_from_impulse(t) * dv);
  REQUIRE(r.converged);
  return r.pc;
}

}  // namespace

TEST_CASE(
    "several conjunctions under Nc2D, or mixed methods: the target met at the first crossing along the 2-D "
    "plan's direction",
    "[pc_method][multi]") {
  // Both Nc2D; and methods {2d, nc2d} (the CLI's --pc-method auto where the FILEs recommend
  // different methods): conjunction 1's 2-D Pc on its linear miss, conjunction 2's Nc2D.
  const std::vector<Conjunction> cs = pair();
  const auto req = AvoidanceRequirement::pc_at_most(max_pc);
  SeveralConjunctions several = several_conjunctions(cs, {hbr, hbr}, req, 1);
  const MultiConjunctionPlanner planner = MultiConjunctionPlanner::of(several.problems, several.tca_offsets_s);
  const auto pc_by_hand = [&](const std::vector<PcMethod>& methods, const Vector3d& dv) {
    std::vector<double> pc(2);
    for (std::size_t i = 0; i < 2; ++i)
      pc[i] = method_pc_by_hand(planner.problem(i), cs[i], methods[i], t_burn + several.tca_offsets_s[i], dv);
    return pc;
  };
  for (const std::vector<PcMethod>& methods :
       {std::vector<PcMethod>{PcMethod::nc2d, PcMethod::nc2d}, std::vector<PcMethod>{PcMethod::pc2d, PcMethod::nc2d}})
    for (bool aggregate : {false, true}) {
      INFO("methods " << pc_method_name(methods[0]) << ", " << pc_method_name(methods[1]) << "; aggregate "
                      << aggregate);
      const PcMethodSeveralBurn b = plan_pc_method_several_burn(planner, cs, methods, t_burn, aggregate);
      INFO(b.burn.message);
      REQUIRE(b.burn.status == PlanStatus::uncertified);
      REQUIRE((b.methods == methods));
      REQUIRE(b.burn.conjunctions.size() == 2);
      // Recomputed by hand at the returned dv, each conjunction at its own lead.
      const std::vector<double> before = pc_by_hand(methods, Vector3d::Zero());
      const std::vector<double> after = pc_by_hand(methods, b.burn.dv_rtn_mps);
      for (std::size_t i = 0; i < 2; ++i) {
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
      for (int k = 1; k < scan_points; ++k)
        f_min = std::min(f_min, combined(pc_by_hand(methods, s * k / scan_points * u), aggregate));
      CHECK(f_min > max_pc);
      // The checks above tell the methods apart: conjunction 1's 2-D Pc and its Nc2D before
      // the burn differ far beyond their 1e-12 (3e-5 relative for this CDM, CARA's values).
      if (methods[0] == PcMethod::pc2d) {
        const double nc = nc2d_by_hand(planner.problem(0), cs[0], t_burn + several.tca_offsets_s[0], Vector3d::Zero());
        CHECK(std::abs(before[0] - nc) > 1e-6 * nc);
      }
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

TEST_CASE("several conjunctions under Nc2D: a failed burn keeps the before-burn outcomes, NaN where not converged",
          "[pc_method][multi]") {
  // An HBR of 1e150 m: Nc2D does not converge before the burn for either conjunction (the
  // overlap integral), so the plan fails at once; the 2-D misses before are still known.
  const std::vector<Conjunction> cs = pair();
  const double huge = 1e150;
  SeveralConjunctions several = several_conjunctions(cs, {huge, huge}, AvoidanceRequirement::pc_at_most(max_pc), 1);
  const MultiConjunctionPlanner planner = MultiConjunctionPlanner::of(several.problems, several.tca_offsets_s);
  const PcMethodSeveralBurn b =
      plan_pc_method_several_burn(planner, cs, {PcMethod::nc2d, PcMethod::nc2d}, t_burn, true);
  INFO(b.burn.message);
  REQUIRE(b.burn.status == PlanStatus::failed);
  CHECK(b.burn.message.find("conjunction 1's nc2d, conjunction 2's nc2d did not converge") != std::string::npos);
  REQUIRE(b.burn.conjunctions.size() == 2);
  CHECK(b.burn.dv_norm_mps == 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(b.burn.conjunctions[i].miss_before_m == planner.problem(i).miss_before_m());
    CHECK(std::isnan(b.burn.conjunctions[i].pc_before));
  }
  CHECK(std::isfinite(b.burn.miss_before_min_m()));
  CHECK(std::isnan(b.burn.pc_before_max()));
}
