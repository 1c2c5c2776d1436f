#include "cavoid/avoidance/execution_error_planner.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "avoidance/sampling.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/execution_error_verification.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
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

/// Monte Carlo of a mean: |mean - expected| within 4 standard errors (a false alarm once in
/// 16000 seeds; the seed is fixed).
constexpr double monte_carlo_sigmas = 4.0;

}  // namespace

TEST_CASE("execution error planner: first crossing of a non-monotone ray", "[avoidance][execution_error]") {
  // g > 0 on [0, 1), < 0 on (1, 2), > 0 on (2, 3), < 0 beyond 3: the least feasible s is 1,
  // which a root finder on the bracket [0, 10] would miss (its sign change is 0 -> 10: root 3
  // by Illinois on this cubic, measured).
  auto g = [](double s) { return -(s - 1.0) * (s - 2.0) * (s - 3.0); };
  const RayCrossing c = detail::first_crossing(g, 0.05, 1.189207115002721, 100.0, 1e-12);
  REQUIRE(c.found);
  CHECK_THAT(c.s, test::IsClose(1.0, 1e-11));
  CHECK(g(c.s) <= 0.0);
  // A ray that never meets the threshold up to s_max.
  CHECK_FALSE(detail::first_crossing([](double) { return 1.0; }, 0.05, 1.2, 100.0, 1e-12).found);
  // The crossing below the first scan point.
  const RayCrossing low = detail::first_crossing([](double s) { return 0.01 - s; }, 0.05, 1.2, 100.0, 1e-12);
  REQUIRE(low.found);
  CHECK_THAT(low.s, test::IsClose(0.01, 1e-11));
}

TEST_CASE("execution error planner: no error reproduces the exact plan", "[avoidance][execution_error]") {
  const AvoidanceProblem p = synthetic_problem();
  const ExactAvoidancePlanner exact(p);
  const ExecutionErrorPlanner planner(p, ExecutionError{});
  for (double t : {300.0, 2000.0, 3 * 3600.0}) {
    const AvoidanceBurn e = exact.plan_at(t);
    const ExecutionErrorBurn b = planner.plan_at(t);
    CHECK(b.status == e.status);
    CHECK(b.message == e.message);
    CHECK(b.dv_rtn_mps == e.dv_rtn_mps);  // bit for bit: the same computation
    CHECK(b.pc_after == e.pc_after);
    CHECK(b.rays == 0);
  }
  const BurnWindow w{600.0, 4 * 3600.0};
  const AvoidanceBurn e = exact.best_in(w, 600.0);
  const ExecutionErrorBurn b = planner.best_in(w, 600.0);
  CHECK(b.dv_rtn_mps == e.dv_rtn_mps);
  CHECK(b.t_before_tca_s == e.t_before_tca_s);
}

TEST_CASE("execution error planner: not needed, and a miss requirement, pass or refuse",
          "[avoidance][execution_error]") {
  const AvoidanceProblem relaxed = synthetic_problem(0.5);
  const ExecutionErrorBurn b = ExecutionErrorPlanner(relaxed, ExecutionError{0.1, 0.05}).plan_at(2000.0);
  CHECK(b.status == PlanStatus::not_needed);
  CHECK(b.dv_norm_mps == 0.0);
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem miss(c, 10.0, AvoidanceRequirement::miss_at_least(500.0), 1);
  CHECK_THROWS_AS(ExecutionErrorPlanner(miss, ExecutionError{0.1, 0.0}), invalid_argument);
  CHECK_NOTHROW(ExecutionErrorPlanner(miss, ExecutionError{}));
  CHECK_THROWS_AS(ExecutionErrorPlanner(relaxed, ExecutionError{-0.1, 0.0}), invalid_argument);
}

TEST_CASE("execution error planner: the Pc with the burn covariance is the mean over executed burns",
          "[avoidance][execution_error][monte_carlo]") {
  const AvoidanceProblem p = synthetic_problem();
  const ExecutionError error{0.10, 0.05};  // 10 %, 2.9 deg: large enough to move Pc well beyond the MC's noise
  const ExecutionErrorPlanner planner(p, error);
  for (double t : {2000.0, 3 * 3600.0}) {
    const ExecutionErrorBurn b = planner.plan_at(t);
    INFO("t = " << t << ": " << b.message);
    REQUIRE(b.status == PlanStatus::uncertified);
    REQUIRE(b.pc_after <= p.requirement().max_pc);
    // Executed burns dv + e drawn from the definition (not from burn_covariance_rtn): a
    // magnitude error p |dv| along the burn and a pointing error d |dv| on each axis across.
    const Vector3d u = b.dv_rtn_mps.normalized();
    const Vector3d w1 = u.unitOrthogonal(), w2 = u.cross(w1);
    const Matrix23d a = p.miss_from_impulse(t);
    std::mt19937_64 rng(22);
    const int n = 100000;
    double sum = 0.0, sum2 = 0.0;
    for (int k = 0; k < n; ++k) {
      const Vector3d e = b.dv_norm_mps * (error.magnitude_fraction * test::normal(rng) * u +
                                          error.pointing_rad * (test::normal(rng) * w1 + test::normal(rng) * w2));
      const double pc = p.pc(p.miss_before_m() + a * (b.dv_rtn_mps + e)).pc;  // C0 alone
      sum += pc, sum2 += pc * pc;
    }
    const double mean = sum / n;
    const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    INFO("Monte Carlo mean " << mean << " +- " << se << ", planned Pc with the error " << b.pc_after << ", without it "
                             << b.pc_after_without_error);
    CHECK(std::abs(mean - b.pc_after) <= monte_carlo_sigmas * se);
    // The check discriminates: the Pc without the burn covariance is outside the interval.
    CHECK(std::abs(mean - b.pc_after_without_error) > monte_carlo_sigmas * se);
  }
}

TEST_CASE("execution error planner: against a brute force over burn directions",
          "[avoidance][execution_error][brute_force]") {
  const AvoidanceProblem p = synthetic_problem();
  /// Fibonacci grid of 3000 directions: neighbours ~ sqrt(4 pi / 3000) = 0.065 rad apart.
  const int directions = 3000;
  const double spacing_rad = std::sqrt(4.0 * constants::pi / directions);
  /// Then four zooms: a 21 x 21 grid of directions over +-2 spacings about the best so far
  /// (exponential-map chart), the spacing divided by 5 each time: the last spacing is
  /// 0.065 / 625 = 1e-4 rad, where the cost exceeds the local minimum by ~ (1e-4)^2 / 2 times the
  /// stretch of the cost valley (< 100 here): 1e-6 bounds it.
  constexpr double zoomed_brute_rel = 1e-6;
  /// The planner must never be worse than a brute-force direction (else it missed the global
  /// basin) beyond the crossings' 1e-12 and BOBYQA's stopping (1e-13 cost, 1e-9 rad): 1e-8.
  constexpr double not_worse_rel = 1e-8;
  for (const ExecutionError error : {ExecutionError{0.05, 0.02}, ExecutionError{0.3, 0.2}}) {
    const ExecutionErrorPlanner planner(p, error);
    for (double t : {2000.0, 3 * 3600.0}) {
      const ExecutionErrorBurn b = planner.plan_at(t);
      INFO("error " << error.magnitude_fraction << ", " << error.pointing_rad << " rad, t = " << t << ": "
                    << b.message);
      REQUIRE(b.status == PlanStatus::uncertified);
      // The brute force: a finer ray scan (ratio 1.1) along every grid direction.
      auto cost = [&](const Vector3d& u) {
        const RayCrossing c = planner.ray(t, u, b.dv_without_error_mps, 1.1);
        return c.found ? c.s : std::numeric_limits<double>::infinity();
      };
      double grid = std::numeric_limits<double>::infinity();
      Vector3d best_u = Vector3d::UnitX();
      for (int i = 0; i < directions; ++i) {
        const Vector3d u = test::fibonacci_direction(i, directions);
        const double s = cost(u);
        if (s < grid) grid = s, best_u = u;
      }
      double brute = grid;
      double h = spacing_rad / 10.0;
      for (int level = 0; level < 4; ++level, h /= 5.0) {
        const Vector3d e1 = best_u.unitOrthogonal(), e2 = best_u.cross(e1), centre = best_u;
        for (int i = -10; i <= 10; ++i) {
          for (int j = -10; j <= 10; ++j) {
            const Vector3d x = h * (i * e1 + j * e2);
            const double r = x.norm();
            const Vector3d u = r == 0.0 ? centre : Vector3d(std::cos(r) * centre + std::sin(r) / r * x);
            const double s = cost(u);
            if (s < brute) brute = s, best_u = u;
          }
        }
      }
      INFO("planned |dv| " << b.dv_norm_mps << " m/s, grid " << grid << " m/s, zoomed brute force " << brute
                           << " m/s, no error " << b.dv_without_error_mps);
      CHECK(b.dv_norm_mps <= brute * (1.0 + not_worse_rel));
      CHECK(b.dv_norm_mps >= brute * (1.0 - zoomed_brute_rel));
      CHECK(pc_with_execution_error(p, t, b.dv_rtn_mps, error).pc <= p.requirement().max_pc);
    }
  }
}

TEST_CASE("execution error planner: nonlinear verification with the burn covariance",
          "[avoidance][execution_error][verification]") {
  const Conjunction c = read_conjunction(std::string(CAVOID_CDM_DATA_DIR) +
                                         "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const double t_max = 6 * 3600.0;
  const auto model = make_transition_model(Dynamics::kepler, c, 1, t_max);
  const auto problem = std::make_shared<const AvoidanceProblem>(c, hbr, req, 1, model);
  const auto verifier = make_verifier(Dynamics::kepler, c, hbr, req, 1, t_max, model);
  const ExecutionError error{0.05, 0.02};
  const ExecutionErrorPlanner planner(problem, error);
  for (double t : {1800.0, 6 * 3600.0}) {
    const ExecutionErrorBurn b = planner.plan_at(t);
    REQUIRE(b.status == PlanStatus::uncertified);
    const VerifiedEncounter e = verifier->evaluate(t, b.dv_rtn_mps);
    REQUIRE(e.found);
    // No error: the verified Pc is BurnVerifier's own.
    CHECK_THAT(verified_pc_with_execution_error(e, *problem, t, b.dv_rtn_mps, ExecutionError{}).pc,
               test::IsClose(e.pc, 1e-12));
    const double with = verified_pc_with_execution_error(e, *problem, t, b.dv_rtn_mps, error).pc;
    INFO("t = " << t << ": linear Pc with error " << b.pc_after << ", verified " << with << ", verified without "
                << e.pc);
    // Kepler's exact linear map at these leads (burn_verification.test.cpp's 1 %).
    CHECK(std::abs(with / b.pc_after - 1.0) <= 1e-2);
    const RefinedBurn r = refine_with_execution_error(*verifier, *problem, t, b.dv_rtn_mps, error, std::nan(""));
    INFO("refined: " << r.message << ", iterations " << r.iterations);
    REQUIRE(r.converged);
    CHECK(std::abs(r.encounter.pc / req.max_pc - 1.0) <= verifier->options().relative_tolerance);
  }
}

TEST_CASE("execution error planner: exploratory timing", "[.][explore]") {
  const AvoidanceProblem p = synthetic_problem();
  for (double t : {2000.0, 3 * 3600.0}) {
    for (const ExecutionError e : {ExecutionError{0.0, 0.0}, ExecutionError{0.05, 0.02}, ExecutionError{0.3, 0.2}}) {
      const ExecutionErrorPlanner planner(p, e);
      const ExecutionErrorBurn b = planner.plan_at(t);
      WARN("t " << t << " p " << e.magnitude_fraction << " d " << e.pointing_rad << ": " << plan_status_name(b.status)
                << " dv " << b.dv_norm_mps << " (no error " << b.dv_without_error_mps << ") pc " << b.pc_after
                << " pc0 " << b.pc_after_without_error << " rays " << b.rays << ": " << b.message);
    }
  }
}
