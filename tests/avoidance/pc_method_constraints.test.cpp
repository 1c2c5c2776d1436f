// The operational constraints (trigger, blackouts, fixed axis, execution error) under Nc2D / Nc3D
// (pc_method_constraints.hpp), on the short real CDM 000020580... (Nc2D 4.73e-5 where the 2-D Pc is 1.86e-5; ~3 ms per
// Nc2D, ~0.1-0.3 s per Nc3D): the trigger and blackouts against plan_pc_method_burn, the fixed-axis burn against a 1-D
// scan + bisection written here, the execution error against a Monte Carlo over executed burns.
#include "cavoid/avoidance/pc_method_constraints.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/constants.hpp"

using namespace cavoid;

namespace {

constexpr double max_pc = 1e-5, t_burn = 3600.0, hbr = 10.0;

Conjunction cdm_20580() {
  return read_conjunction(std::filesystem::path(CAVOID_CDM_DATA_DIR) / "cara-pc" /
                          "000020580_conj_000002017_20230613_001923_20230608_063715.cdm");
}

/// The method's Pc at s u, with its convergence required.
double pc_at(const AvoidanceProblem& p, const Conjunction& c, PcMethod m, const Vector3d& dv) {
  bool ok = false;
  const double pc = pc_after_burn(p, c, m, t_burn, dv, {}, &ok);
  REQUIRE(ok);
  return pc;
}

/// Independent of the planner: the first s on the grid k ds (k = 1..n) of `sign` with
/// Pc(s u) <= max_pc, then 40 bisections between it and the grid point before (Pc > max_pc
/// there). Returns |s|, or NaN when the grid has no feasible point. `monotone` is set to
/// whether Pc decreased along the grid up to the crossing and stayed <= max_pc beyond it.
double scan_crossing(const AvoidanceProblem& p, const Conjunction& c, PcMethod m, const Vector3d& u, double sign,
                     double ds, int n, bool& monotone) {
  monotone = true;
  double prev_pc = pc_at(p, c, m, Vector3d::Zero()), lo = 0.0, hi = NAN;
  for (int k = 1; k <= n; ++k) {
    const double s = k * ds, pc = pc_at(p, c, m, sign * s * u);
    if (pc > prev_pc) monotone = false;
    if (std::isnan(hi) && pc <= max_pc) hi = s;
    if (std::isnan(hi)) lo = s;
    if (!std::isnan(hi) && pc > max_pc) monotone = false;
    prev_pc = pc;
  }
  if (std::isnan(hi)) return NAN;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pc_at(p, c, m, sign * mid * u) <= max_pc ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

TEST_CASE("Nc2D plans: a blackout is no burn, the trigger decides on Nc2D, a triggered plan is the plain one",
          "[avoidance][pc_method_constraints]") {
  const Conjunction c = cdm_20580();
  const AvoidanceProblem problem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
  const PcMethodBurn plain = plan_pc_method_burn(problem, c, PcMethod::nc2d, t_burn);
  REQUIRE(plain.burn.status == PlanStatus::uncertified);
  REQUIRE(plain.pc_before > 4e-5);  // Nc2D 4.73e-5 (CARA 4.7301511e-5); the 2-D Pc is 1.86e-5
  PcMethodConstraints k;
  k.operations.blackouts.push_back(BlackoutWindow::hours(0.5, 2.0));
  const PcMethodBurn blackout = plan_pc_method_constrained_burn(problem, c, PcMethod::nc2d, t_burn, k);
  CHECK(blackout.burn.status == PlanStatus::blackout);
  CHECK(blackout.evaluations == 0);
  CHECK(blackout.burn.dv_norm_mps == 0.0);
  // Trigger above Nc2D before (but below the 2-D Pc would not matter: Nc2D decides).
  k.operations.blackouts = {BlackoutWindow::hours(2.0, 3.0)};
  k.operations.trigger_pc = 5e-5;
  const PcMethodBurn quiet = plan_pc_method_constrained_burn(problem, c, PcMethod::nc2d, t_burn, k);
  CHECK(quiet.burn.status == PlanStatus::not_needed);
  CHECK(quiet.evaluations == 1);
  CHECK(quiet.pc_after == quiet.pc_before);
  CHECK(quiet.burn.dv_norm_mps == 0.0);
  // Trigger below Nc2D before: the burn to the target max_pc, identical to the plain plan.
  k.operations.trigger_pc = 4e-5;
  const PcMethodBurn fired = plan_pc_method_constrained_burn(problem, c, PcMethod::nc2d, t_burn, k);
  CHECK(fired.burn.status == PlanStatus::uncertified);
  CHECK(fired.burn.dv_rtn_mps == plain.burn.dv_rtn_mps);
  CHECK(fired.pc_after == plain.pc_after);
  CHECK(fired.evaluations == plain.evaluations);
  // A target above the trigger is bad input.
  k.operations.trigger_pc = 5e-6;
  CHECK_THROWS_AS(plan_pc_method_constrained_burn(problem, c, PcMethod::nc2d, t_burn, k), invalid_argument);
  CHECK_THROWS_AS(plan_pc_method_constrained_burn(problem, c, PcMethod::pc2d, t_burn, {}), invalid_argument);
}

TEST_CASE("Nc2D and Nc3D fixed-axis burns: the least |s| against a 1-D scan and bisection",
          "[avoidance][pc_method_constraints][axis]") {
  const Conjunction c = cdm_20580();
  const AvoidanceProblem problem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
  struct Case {
    PcMethod method;
    Vector3d axis;
    int points;  // of the scan on each side, to 1.5 |s| of the plan
  };
  // Nc2D costs ~3 ms: a fine scan on both axes; Nc3D ~0.1-0.3 s: one axis, a coarse scan.
  for (const Case& k : {Case{PcMethod::nc2d, Vector3d(0, 1, 0), 60}, Case{PcMethod::nc2d, Vector3d(1, 0, 0), 60},
                        Case{PcMethod::nc3d, Vector3d(0, 1, 0), 8}}) {
    const PcMethodBurn b = plan_pc_method_axis_burn(problem, c, k.method, t_burn, k.axis);
    INFO(pc_method_name(k.method) << " axis " << k.axis.transpose() << ": " << b.burn.message);
    REQUIRE(b.burn.status == PlanStatus::uncertified);
    const double s = b.burn.dv_rtn_mps.dot(k.axis);
    CHECK((b.burn.dv_rtn_mps - s * k.axis).norm() == 0.0);
    CHECK(b.pc_after <= max_pc);
    // Both sides scanned to 1.5 |s|: the nearer crossing is the plan's, to the scale tolerance.
    const double ds = 1.5 * std::abs(s) / k.points;
    bool mono_plus = false, mono_minus = false;
    const double plus = scan_crossing(problem, c, k.method, k.axis, +1.0, ds, k.points, mono_plus);
    const double minus = scan_crossing(problem, c, k.method, k.axis, -1.0, ds, k.points, mono_minus);
    const double nearest = std::fmin(plus, minus);  // fmin ignores a NaN side (no crossing in the scan)
    std::printf("%s axis (%g,%g,%g): s %.9g m/s (%d evaluations); scan: + %.9g, - %.9g; monotone + %d - %d\n",
                pc_method_name(k.method), k.axis.x(), k.axis.y(), k.axis.z(), s, b.evaluations, plus, minus, mono_plus,
                mono_minus);
    REQUIRE(std::isfinite(nearest));
    CHECK(std::abs(std::abs(s) - nearest) <= 2e-4 * nearest);  // PcMethodManoeuvreOptions::scale_tolerance 1e-4
    CHECK((s > 0.0 ? plus : minus) == Approx(nearest).epsilon(2e-4));
    CHECK((s > 0.0 ? mono_plus : mono_minus));  // one crossing on the plan's side within the scan
  }
}

TEST_CASE("an Nc2D burn with its execution error: Nc2D with the mapped covariance against a Monte Carlo",
          "[avoidance][pc_method_constraints][execution_error]") {
  const Conjunction c = cdm_20580();
  const AvoidanceProblem problem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
  PcMethodConstraints k;
  k.error = ExecutionError{0.3, 0.2};  // 30 % magnitude, 11.5 deg pointing: a large effect
  const PcMethodBurn b = plan_pc_method_constrained_burn(problem, c, PcMethod::nc2d, t_burn, k);
  INFO(b.burn.message);
  REQUIRE(b.burn.status == PlanStatus::uncertified);
  CHECK(b.pc_after <= max_pc);
  CHECK(b.pc_after >= 0.999 * max_pc);
  const PcMethodBurn plain = plan_pc_method_burn(problem, c, PcMethod::nc2d, t_burn);
  std::printf("nc2d with execution error: |dv| %.6g m/s (without %.6g), Nc2D %.6g (without the error %.6g), %d evals\n",
              b.burn.dv_norm_mps, plain.burn.dv_norm_mps, b.pc_after, b.pc_after_without_error, b.evaluations);
  CHECK(b.burn.dv_rtn_mps.normalized().dot(plain.burn.dv_rtn_mps.normalized()) == Approx(1.0).epsilon(1e-12));
  // Independent: the mean over executed burns dv + e, e ~ N(0, C_dv) (execution_error.hpp), of
  // Nc2D without the error covariance (fixed seed).
  const Matrix3d cdv = burn_covariance_rtn(b.burn.dv_rtn_mps, k.error);
  const Eigen::LLT<Matrix3d> llt(cdv);
  REQUIRE(llt.info() == Eigen::Success);
  std::mt19937_64 rng(22);
  std::normal_distribution<double> normal;
  const int n = 2000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vector3d z(normal(rng), normal(rng), normal(rng));
    const double pc = pc_at(problem, c, PcMethod::nc2d, b.burn.dv_rtn_mps + llt.matrixL() * z);
    sum += pc, sum2 += pc * pc;
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
  std::printf("Monte Carlo over %d executed burns: mean Nc2D %.6g, standard error %.3g; planned (mapped) %.6g\n", n,
              mean, se, b.pc_after);
  CHECK(std::abs(mean - b.pc_after) <= 4.0 * se);
  CHECK(std::abs(b.pc_after_without_error - b.pc_after) > 4.0 * se);  // the error matters at this size
}

TEST_CASE("an Nc3D burn with its execution error against a small Monte Carlo over executed burns",
          "[avoidance][pc_method_constraints][execution_error][nc3d]") {
  const Conjunction c = cdm_20580();
  const AvoidanceProblem problem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
  PcMethodConstraints k;
  k.error = ExecutionError{0.3, 0.2};
  const PcMethodBurn b = plan_pc_method_constrained_burn(problem, c, PcMethod::nc3d, t_burn, k);
  INFO(b.burn.message);
  REQUIRE(b.burn.status == PlanStatus::uncertified);
  CHECK(b.pc_after <= max_pc);
  // 40 executed burns (Nc3D ~0.1-0.3 s each): a standard error of ~7 % of the mean.
  const Eigen::LLT<Matrix3d> llt(burn_covariance_rtn(b.burn.dv_rtn_mps, k.error));
  std::mt19937_64 rng(22);
  std::normal_distribution<double> normal;
  const int n = 40;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vector3d z(normal(rng), normal(rng), normal(rng));
    const double pc = pc_at(problem, c, PcMethod::nc3d, b.burn.dv_rtn_mps + llt.matrixL() * z);
    sum += pc, sum2 += pc * pc;
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
  std::printf(
      "nc3d with execution error: |dv| %.6g m/s, Nc3D %.6g (without the error %.6g), %d evals; Monte Carlo "
      "over %d executed burns %.6g, standard error %.3g\n",
      b.burn.dv_norm_mps, b.pc_after, b.pc_after_without_error, b.evaluations, n, mean, se);
  CHECK(std::abs(mean - b.pc_after) <= 4.0 * se);
}
