// The fixed thrust axis with the burn's execution error, alone and with
// the trigger and blackouts.
#include "cavoid/avoidance/fixed_axis_execution_error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "avoidance/sampling.hpp"
#include "cavoid/avoidance/operational_constraints.hpp"
#include "cavoid/core/constants.hpp"
#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

/// The synthetic LEO crossing of the other Pc planner tests (Pc 2e-3 before any burn).
AvoidanceProblem synthetic_problem(double max_pc = 1e-4) {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  return AvoidanceProblem(c, 10.0, AvoidanceRequirement::pc_at_most(max_pc), 1);
}

/// 10 %, 2.9 deg: large enough to move the plan well away from the error-free one.
const ExecutionError large_error{0.10, 0.05};

/// The 1-D scan below steps s by 1e-4 of the planner's |s|.
constexpr double scan_step_fraction = 1e-4;
/// The planner's crossing lands at ln(Pc / max_pc) = -1e-9 (ExecutionErrorOptions::margin): the
/// threshold itself is at most ~1e-9 / |d ln Pc / d ln s| relative below it.
constexpr double crossing_margin_rel = 1e-7;
/// Monte Carlo of a mean: within 4 standard errors (fixed seed).
constexpr double monte_carlo_sigmas = 4.0;

/// Independent check: march s outward from 0 by `step` on each side, the Pc with the error from
/// pc_with_execution_error (the problem's own map, not the planner's ray), and return the least
/// |s| whose Pc meets the threshold (infinity when none up to s_max).
double scan_minimum(const AvoidanceProblem& p, double t, const Vector3d& u, const ExecutionError& e, double step,
                    double s_max) {
  double best = std::numeric_limits<double>::infinity();
  for (int side : {+1, -1}) {
    for (long k = 1; static_cast<double>(k) * step <= s_max; ++k) {
      const double s = side * static_cast<double>(k) * step;
      if (pc_with_execution_error(p, t, s * u, e).pc <= p.requirement().max_pc) {
        best = std::min(best, std::abs(s));
        break;
      }
    }
  }
  return best;
}

}  // namespace

TEST_CASE("fixed axis + execution error: no error is the exact fixed-axis plan", "[avoidance][operations][axis]") {
  const AvoidanceProblem p = synthetic_problem();
  const Vector3d u = parse_thrust_axis("intrack");
  const FixedAxisPlanner axis(p, u);
  const FixedAxisExecutionErrorPlanner planner(p, u, ExecutionError{});
  for (double t : {600.0, 3 * 3600.0}) {
    const FixedAxisBurn e = axis.plan_at(t);
    const ExecutionErrorBurn b = planner.plan_at(t);
    CHECK(b.status == e.status);
    CHECK(b.dv_rtn_mps == e.dv_rtn_mps);  // bit for bit: the same computation
    CHECK(b.pc_after == e.pc_after);
  }
  // Not needed: the error is of no burn.
  const AvoidanceProblem easy = synthetic_problem(0.5);
  CHECK(FixedAxisExecutionErrorPlanner(easy, u, large_error).plan_at(600.0).status == PlanStatus::not_needed);
  CHECK_THROWS_AS(FixedAxisExecutionErrorPlanner(p, Vector3d::Zero(), large_error), invalid_argument);
}

TEST_CASE("fixed axis + execution error: the least |s| against a 1-D scan", "[avoidance][operations][axis]") {
  const AvoidanceProblem p = synthetic_problem();
  for (const char* name : {"radial", "intrack", "1,2,-0.5"}) {
    const Vector3d u = parse_thrust_axis(name);
    const FixedAxisExecutionErrorPlanner planner(p, u, large_error);
    for (double t : {2000.0, 3 * 3600.0}) {
      const ExecutionErrorBurn b = planner.plan_at(t);
      INFO(name << " at t = " << t << ": " << b.message);
      REQUIRE(b.status == PlanStatus::uncertified);
      CHECK(b.pc_after <= p.requirement().max_pc);
      CHECK(b.dv_rtn_mps.normalized().cross(u).norm() <= 1e-15);
      // The error moves the answer (the check discriminates): not the error-free |s|.
      CHECK(std::abs(b.dv_norm_mps / b.dv_without_error_mps - 1.0) > 1e-3);
      const double step = scan_step_fraction * b.dv_norm_mps;
      const double scan = scan_minimum(p, t, u, large_error, step, b.dv_norm_mps + 2.0 * step);
      INFO("scan " << scan << " planner " << b.dv_norm_mps);
      CHECK(scan >= b.dv_norm_mps * (1.0 - crossing_margin_rel));  // nothing feasible nearer on either side
      CHECK(scan <= b.dv_norm_mps + 1.0001 * step);                // and the planner's end within one step
    }
  }
}

TEST_CASE("fixed axis + execution error: the Pc is the mean over executed burns",
          "[avoidance][operations][axis][monte_carlo]") {
  const AvoidanceProblem p = synthetic_problem();
  const Vector3d u = parse_thrust_axis("intrack");
  const double t = 3 * 3600.0;
  const ExecutionErrorBurn b = FixedAxisExecutionErrorPlanner(p, u, large_error).plan_at(t);
  REQUIRE(b.status == PlanStatus::uncertified);
  // Executed burns from the definition: p |dv| along the burn, d |dv| on each axis across it.
  const Vector3d w1 = u.unitOrthogonal(), w2 = u.cross(w1);
  const Matrix23d a = p.miss_from_impulse(t);
  std::mt19937_64 rng(2222);
  const int n = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const Vector3d e = b.dv_norm_mps * (large_error.magnitude_fraction * test::normal(rng) * b.dv_rtn_mps.normalized() +
                                        large_error.pointing_rad * (test::normal(rng) * w1 + test::normal(rng) * w2));
    const double pc = p.pc(p.miss_before_m() + a * (b.dv_rtn_mps + e)).pc;  // C0 alone
    sum += pc, sum2 += pc * pc;
  }
  const double mean = sum / n;
  const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
  INFO("Monte Carlo " << mean << " +- " << se << ", planned " << b.pc_after << ", without error "
                      << b.pc_after_without_error);
  CHECK(std::abs(mean - b.pc_after) <= monte_carlo_sigmas * se);
  CHECK(std::abs(mean - b.pc_after_without_error) > monte_carlo_sigmas * se);
}

TEST_CASE("execution error with the trigger, blackouts and a fixed axis at once", "[avoidance][operations][blackout]") {
  const AvoidanceProblem p = synthetic_problem(1e-5);
  const Vector3d u = parse_thrust_axis("intrack");
  const FixedAxisExecutionErrorPlanner planner(p, u, large_error);
  OperationalConstraints oc;
  oc.trigger_pc = 1e-4;
  oc.blackouts = {BlackoutWindow::hours(2, 3)};
  oc.validate(1e-5);
  const double pc_before = p.pc(p.miss_before_m()).pc;
  REQUIRE(oc.triggered(pc_before, true));
  const auto unburnt = [&](double t) { return unburnt_avoidance_burn(p, t); };
  const auto cp = constrained(planner, oc, true, unburnt);
  const BurnWindow window{1800.0, 4 * 3600.0};
  const double period_s = 2.0 * constants::pi * p.model().time_scale_s();
  const ExecutionErrorBurn best = best_constrained_feasible_burn_in(cp, oc, window, 900.0, period_s);
  INFO(best.message << " at " << best.t_before_tca_s << " s");
  REQUIRE(best.status == PlanStatus::uncertified);
  CHECK(!oc.blacked_out(best.t_before_tca_s));
  CHECK(best.pc_after <= 1e-5);
  // No grid time outside the blackout has a smaller burn (brute force over the grid).
  for (double t = 1800.0; t <= 4 * 3600.0; t += 900.0) {
    const ExecutionErrorBurn b = cp.plan_at(t);
    if (oc.blacked_out(t)) {
      CHECK(b.status == PlanStatus::blackout);
      continue;
    }
    REQUIRE(b.status == PlanStatus::uncertified);
    CHECK(b.dv_rtn_mps == planner.plan_at(t).dv_rtn_mps);  // outside the blackout: the planner's plan
    CHECK(best.dv_norm_mps <= b.dv_norm_mps);
  }
  // A trigger above Pc before: no burn, whatever the error.
  OperationalConstraints quiet = oc;
  quiet.trigger_pc = 0.5;
  const auto cq = constrained(planner, quiet, quiet.triggered(pc_before, true), unburnt);
  CHECK(cq.plan_at(3600.0).status == PlanStatus::not_needed);
  CHECK(cq.plan_at(3600.0).dv_norm_mps == 0.0);
}
