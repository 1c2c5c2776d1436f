// The operational constraints for several conjunctions sized on Nc2D (pc_method_several_constraints.hpp),
// on the real CDM 000038771... and its synthetic copy with another secondary and a later TCA
// (data/cdm/fixtures/several): the trigger and blackouts against the plain several-file plan,
// the fixed-axis burn against a 1-D scan + bisection of F written here from burned states built
// by hand, the execution error against each Pc_i with the burn covariance mapped here and a
// Monte Carlo over executed burns (fixed seed), and a combination of them.
#include "cavoid/avoidance/pc_method_several_constraints.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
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
/// The plan's |s| against the scan's crossing: twice PcMethodManoeuvreOptions::scale_tolerance.
constexpr double scale_rel = 2e-4;
/// The same Nc2D of the same states by the library and here: rounding only.
constexpr double same_rel = 1e-10;
/// The same with the burn covariance added in another order (the library symmetrises G C G^T):
/// measured 2.6e-10 relative for the 10 %, 2 deg case below.
constexpr double mapped_rel = 1e-8;

struct Pair {
  std::vector<Conjunction> cs;
  SeveralConjunctions several;
  MultiConjunctionPlanner planner;
  std::vector<PcMethod> methods{PcMethod::nc2d, PcMethod::nc2d};
  double t(std::size_t i) const { return t_burn + several.tca_offsets_s[i]; }
};

Pair make_pair_of_cdms() {
  const auto dir = std::filesystem::path(CAVOID_CDM_DATA_DIR);
  std::vector<Conjunction> cs{
      read_conjunction(dir / "cara-pc" / "000038771_conj_000030802_20201216_182131_20201215_171306.cdm"),
      read_conjunction(dir / "fixtures" / "several" / "second_secondary.cdm")};
  SeveralConjunctions several = several_conjunctions(cs, {hbr, hbr}, AvoidanceRequirement::pc_at_most(max_pc), 1);
  MultiConjunctionPlanner planner = MultiConjunctionPlanner::of(several.problems, several.tca_offsets_s);
  return Pair{cs, std::move(several), std::move(planner)};
}

/// Nc2D of conjunction c after dv at lead t under p's linear map, built here: the primary's
/// RTN at TCA rotated to inertial M, position change M B(t) dv and velocity change M D(t) dv;
/// with `error`, the burn covariance C_dv (execution_error.hpp) mapped by G = [M B(t); M D(t)]
/// and added to the primary's covariance.
double nc2d_by_hand(const AvoidanceProblem& p, const Conjunction& c, double t, const Vector3d& dv,
                    const ExecutionError& error = {}) {
  const Matrix3d m = rtn_to_inertial(c.object1.r_m, c.object1.v_mps);
  Eigen::Matrix<double, 6, 3> g;
  g << m * p.model().position_from_impulse(t), m * p.model().velocity_from_impulse(t);
  Vector6d x1, x2;
  x1 << c.object1.r_m, c.object1.v_mps;
  x1 += g * dv;
  x2 << c.object2.r_m, c.object2.v_mps;
  Matrix6d p1 = covariance_rtn_to_inertial(c.object1);
  if (!error.none()) p1 += g * burn_covariance_rtn(dv, error) * g.transpose();
  const Nc2dResult r = nc2d(x1, p1, x2, covariance_rtn_to_inertial(c.object2), hbr, Nc2dOptions{});
  REQUIRE(r.converged());
  return r.nc;
}

std::vector<double> pcs_by_hand(const Pair& k, const Vector3d& dv, const ExecutionError& error = {}) {
  return {nc2d_by_hand(k.planner.problem(0), k.cs[0], k.t(0), dv, error),
          nc2d_by_hand(k.planner.problem(1), k.cs[1], k.t(1), dv, error)};
}

double combined(const std::vector<double>& pc, bool aggregate) {
  return aggregate ? 1.0 - (1.0 - pc[0]) * (1.0 - pc[1]) : std::max(pc[0], pc[1]);
}

/// Independent of the planner: the first s on the grid j ds (j = 1..n) of `sign` along u with
/// F(s u) <= max_pc, then 40 bisections between it and the grid point before. NaN when the
/// grid has no feasible point.
double scan_crossing(const Pair& k, bool aggregate, const Vector3d& u, double sign, double ds, int n) {
  double lo = 0.0, hi = NAN;
  for (int j = 1; j <= n && std::isnan(hi); ++j) {
    const double s = j * ds;
    if (combined(pcs_by_hand(k, sign * s * u), aggregate) <= max_pc)
      hi = s;
    else
      lo = s;
  }
  if (std::isnan(hi)) return NAN;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (combined(pcs_by_hand(k, sign * mid * u), aggregate) <= max_pc ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

TEST_CASE("several conjunctions under Nc2D: blackouts, and the trigger apart from the target on the largest Pc",
          "[pc_method][multi][operations]") {
  const Pair k = make_pair_of_cdms();
  const double f0 = combined(pcs_by_hand(k, Vector3d::Zero()), false);
  REQUIRE(f0 > max_pc);
  const PcMethodSeveralBurn plain = plan_pc_method_several_burn(k.planner, k.cs, k.methods, t_burn, false);
  REQUIRE(plain.burn.status == PlanStatus::uncertified);
  PcMethodSeveralConstraints c;
  c.operations.blackouts.push_back(BlackoutWindow::hours(5.5, 7.0));
  const PcMethodSeveralConstrainedBurn blackout =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, false, c);
  CHECK(blackout.burn.status == PlanStatus::blackout);
  CHECK(blackout.evaluations == 0);
  CHECK(blackout.burn.dv_norm_mps == 0.0);
  // A trigger above F(0): no burn, though F(0) is above the target.
  c.operations.blackouts = {BlackoutWindow::hours(1.0, 2.0)};
  c.operations.trigger_pc = std::min(0.5, 2.0 * f0);
  const PcMethodSeveralConstrainedBurn quiet =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, false, c);
  CHECK(quiet.burn.status == PlanStatus::not_needed);
  CHECK(quiet.burn.dv_norm_mps == 0.0);
  CHECK(quiet.pc_before == Approx(f0).epsilon(same_rel));
  CHECK(quiet.evaluations == 2);
  // A trigger below F(0) (and above the target): the burn to the target, the plain plan's.
  c.operations.trigger_pc = 0.5 * f0;
  REQUIRE(*c.operations.trigger_pc > max_pc);
  const PcMethodSeveralConstrainedBurn fires =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, false, c);
  REQUIRE(fires.burn.status == PlanStatus::uncertified);
  CHECK((fires.burn.dv_rtn_mps - plain.burn.dv_rtn_mps).norm() == 0.0);
  CHECK(combined(pcs_by_hand(k, fires.burn.dv_rtn_mps), false) == Approx(max_pc).epsilon(root_rel));
  // Bad combinations: a target above the trigger, a zero axis, the 2-D method with an error.
  c.operations.trigger_pc = 0.5 * max_pc;
  CHECK_THROWS_AS(plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, false, c),
                  invalid_argument);
  c.operations.trigger_pc.reset();
  c.axis = Vector3d::Zero();
  CHECK_THROWS_AS(plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, false, c),
                  invalid_argument);
  c.axis.reset();
  c.error = ExecutionError{0.1, 0.0};
  CHECK_THROWS_AS(
      plan_pc_method_several_constrained_burn(k.planner, k.cs, {PcMethod::pc2d, PcMethod::nc2d}, t_burn, false, c),
      invalid_argument);
}

TEST_CASE("several conjunctions under Nc2D along a fixed axis: the least |s| against a 1-D scan and bisection",
          "[pc_method][multi][axis]") {
  const Pair k = make_pair_of_cdms();
  struct Case {
    Vector3d axis;
    bool aggregate;
  };
  for (const Case& q :
       {Case{Vector3d(0, 1, 0), false}, Case{Vector3d(0, 1, 0), true}, Case{Vector3d(1, 0, 0), false}}) {
    PcMethodSeveralConstraints c;
    c.axis = q.axis;
    const PcMethodSeveralConstrainedBurn b =
        plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, q.aggregate, c);
    INFO("axis " << q.axis.transpose() << " aggregate " << q.aggregate << ": " << b.burn.message);
    REQUIRE(b.burn.status == PlanStatus::uncertified);
    const double s = b.burn.dv_rtn_mps.dot(q.axis);
    CHECK((b.burn.dv_rtn_mps - s * q.axis).norm() == 0.0);
    const std::vector<double> after = pcs_by_hand(k, b.burn.dv_rtn_mps);
    for (std::size_t i = 0; i < 2; ++i) CHECK(b.burn.conjunctions[i].pc_after == Approx(after[i]).epsilon(same_rel));
    CHECK(combined(after, q.aggregate) <= max_pc);
    CHECK(combined(after, q.aggregate) == Approx(max_pc).epsilon(root_rel));
    if (q.aggregate) CHECK(b.pc_after == Approx(aggregate_pc(after)).epsilon(1e-9));
    // Both sides scanned to 1.5 |s|: the nearer crossing is the plan's, to the scale tolerance.
    const int n = 40;
    const double ds = 1.5 * std::abs(s) / n;
    const double plus = scan_crossing(k, q.aggregate, q.axis, +1.0, ds, n);
    const double minus = scan_crossing(k, q.aggregate, q.axis, -1.0, ds, n);
    const double nearest = std::fmin(plus, minus);  // fmin ignores a side with no crossing in the scan
    std::printf("several nc2d axis (%g,%g,%g) aggregate %d: s %.9g m/s (%d evaluations); scan + %.9g, - %.9g\n",
                q.axis.x(), q.axis.y(), q.axis.z(), q.aggregate, s, b.evaluations, plus, minus);
    REQUIRE(std::isfinite(nearest));
    CHECK(std::abs(std::abs(s) - nearest) <= scale_rel * nearest);
    CHECK((s > 0.0 ? plus : minus) == Approx(nearest).epsilon(scale_rel));
  }
}

TEST_CASE("several conjunctions under Nc2D with the execution error: each Pc_i mapped at its own lead, Monte Carlo",
          "[pc_method][multi][execution_error]") {
  const Pair k = make_pair_of_cdms();
  PcMethodSeveralConstraints c;
  c.error = ExecutionError{0.1, 0.035};  // 10 % magnitude, 2 deg pointing
  const PcMethodSeveralConstrainedBurn b =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, false, c);
  INFO(b.burn.message);
  REQUIRE(b.burn.status == PlanStatus::uncertified);
  const PcMethodSeveralBurn plain = plan_pc_method_several_burn(k.planner, k.cs, k.methods, t_burn, false);
  CHECK(b.burn.dv_rtn_mps.normalized().dot(plain.burn.dv_rtn_mps.normalized()) == Approx(1.0).epsilon(1e-12));
  const std::vector<double> with = pcs_by_hand(k, b.burn.dv_rtn_mps, c.error);
  const std::vector<double> without = pcs_by_hand(k, b.burn.dv_rtn_mps);
  REQUIRE(b.pc_after_without_error.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(b.burn.conjunctions[i].pc_after == Approx(with[i]).epsilon(mapped_rel));
    CHECK(b.pc_after_without_error[i] == Approx(without[i]).epsilon(same_rel));
  }
  CHECK(combined(with, false) <= max_pc);
  CHECK(combined(with, false) == Approx(max_pc).epsilon(root_rel));
  // Independent of the mapping: the mean over executed burns dv + e, e ~ N(0, C_dv), of each
  // Nc2D without the error covariance, the same executed burn for both conjunctions (fixed seed).
  const Eigen::LLT<Matrix3d> llt(burn_covariance_rtn(b.burn.dv_rtn_mps, c.error));
  REQUIRE(llt.info() == Eigen::Success);
  std::mt19937_64 rng(22);
  std::normal_distribution<double> normal;
  const int n = 1000;
  std::vector<double> sum(2, 0.0), sum2(2, 0.0);
  for (int j = 0; j < n; ++j) {
    const Vector3d z(normal(rng), normal(rng), normal(rng));
    const std::vector<double> pc = pcs_by_hand(k, b.burn.dv_rtn_mps + llt.matrixL() * z);
    for (std::size_t i = 0; i < 2; ++i) sum[i] += pc[i], sum2[i] += pc[i] * pc[i];
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const double mean = sum[i] / n, se = std::sqrt((sum2[i] / n - mean * mean) / (n - 1));
    std::printf(
        "several nc2d with execution error, conjunction %zu: planned (mapped) %.6g, without the error %.6g; Monte "
        "Carlo over %d executed burns %.6g, standard error %.3g; |dv| %.6g m/s (without the error %.6g), %d evals\n",
        i + 1, with[i], without[i], n, mean, se, b.burn.dv_norm_mps, plain.burn.dv_norm_mps, b.evaluations);
    CHECK(std::abs(mean - with[i]) <= 4.0 * se);
  }
}

TEST_CASE("several conjunctions under Nc2D: axis, execution error, aggregate, trigger and a blackout combined",
          "[pc_method][multi][operations][axis][execution_error]") {
  const Pair k = make_pair_of_cdms();
  PcMethodSeveralConstraints c;
  c.axis = Vector3d(0, 1, 0);
  c.error = ExecutionError{0.1, 0.035};  // 10 %, 2 deg
  const PcMethodSeveralConstrainedBurn b =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, true, c);
  INFO(b.burn.message);
  REQUIRE(b.burn.status == PlanStatus::uncertified);
  const double s = b.burn.dv_rtn_mps.dot(*c.axis);
  CHECK((b.burn.dv_rtn_mps - s * *c.axis).norm() == 0.0);
  const std::vector<double> with = pcs_by_hand(k, b.burn.dv_rtn_mps, c.error);
  for (std::size_t i = 0; i < 2; ++i) CHECK(b.burn.conjunctions[i].pc_after == Approx(with[i]).epsilon(mapped_rel));
  CHECK(b.pc_after == Approx(1.0 - (1.0 - with[0]) * (1.0 - with[1])).epsilon(mapped_rel));
  CHECK(combined(with, true) <= max_pc);
  CHECK(combined(with, true) == Approx(max_pc).epsilon(root_rel));
  // The error raises the aggregate at the error-free axis burn, so the burn with it is larger.
  PcMethodSeveralConstraints axis_only;
  axis_only.axis = c.axis;
  const PcMethodSeveralConstrainedBurn a =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, true, axis_only);
  REQUIRE(a.burn.status == PlanStatus::uncertified);
  std::printf("several nc2d axis + error + aggregate: s %.9g m/s (axis alone %.9g), aggregate %.6g, %d evals\n", s,
              a.burn.dv_rtn_mps.dot(*c.axis), b.pc_after, b.evaluations);
  CHECK(combined(pcs_by_hand(k, a.burn.dv_rtn_mps, c.error), true) > max_pc);
  CHECK(std::abs(s) > std::abs(a.burn.dv_rtn_mps.dot(*c.axis)));
  // A trigger that fires and a blackout elsewhere change nothing.
  PcMethodSeveralConstraints all = c;
  all.operations.trigger_pc = 2.0 * max_pc;
  all.operations.blackouts = {BlackoutWindow::hours(1.0, 2.0)};
  const PcMethodSeveralConstrainedBurn same =
      plan_pc_method_several_constrained_burn(k.planner, k.cs, k.methods, t_burn, true, all);
  CHECK((same.burn.dv_rtn_mps - b.burn.dv_rtn_mps).norm() == 0.0);
}
