#include "cavoid/avoidance/several_execution_error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "avoidance/conjunction_pairs.hpp"
#include "avoidance/sampling.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/constants.hpp"
#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

/// Monte Carlo of a mean: |mean - expected| within 4 standard errors (fixed seed).
constexpr double monte_carlo_sigmas = 4.0;
/// The crossing lands at ln(Pc / T) = -1e-9 (ExecutionErrorOptions::margin) to the crossing's
/// 1e-12 relative in s: the binding Pc is T to 1e-8 relative, with room for two evaluations.
constexpr double on_target_rel = 1e-8;
/// The brute force: 2000 Fibonacci directions (neighbours sqrt(4 pi / 2000) = 0.079 rad apart),
/// then four 15 x 15 zooms from 1/7 of that spacing, divided by 5 each time: the last spacing is
/// 0.079 / 7 / 125 = 9e-5 rad, where the cost exceeds its local minimum by ~ (9e-5)^2 / 2 times
/// the cost valley's stretch (< 100): 1e-6. Its ray scan (steps of 1/32 of the plan's |dv|,
/// then bisection to 1e-12) adds nothing unless a feasible dip narrower than a step precedes
/// the crossing.
constexpr double zoomed_brute_rel = 1e-6;
/// The plan must not be worse than a brute-force direction beyond the crossings' 1e-12 and
/// BOBYQA's stopping (1e-13 cost, 1e-9 rad): 1e-8.
constexpr double not_worse_rel = 1e-8;

/// Independent of the planner: conjunction i's encounter (its own geometry) and the CW burn map
/// of a separately built problem at its own lead time t + offset_i; the burn covariance from
/// the model's formula, C_dv = p^2 dv dv^T + d^2 (|dv|^2 I - dv dv^T).
struct Reference {
  std::vector<EncounterGeometry> g;
  std::vector<Matrix23d> a;
  ExecutionError e;
  Reference(const std::vector<Conjunction>& cs, const std::vector<double>& offsets, double t, const ExecutionError& err)
      : e(err) {
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const AvoidanceProblem p(cs[i], 10.0, AvoidanceRequirement::pc_at_most(0.5), 1);
      g.push_back(encounter_geometry(cs[i]));
      a.push_back(p.miss_from_impulse(t + offsets[i]));
    }
  }
  Matrix3d c_dv(const Vector3d& dv) const {
    const Matrix3d o = dv * dv.transpose();
    return e.magnitude_fraction * e.magnitude_fraction * o +
           e.pointing_rad * e.pointing_rad * (dv.squaredNorm() * Matrix3d::Identity() - o);
  }
  /// Pc_i with the burn covariance in the encounter plane.
  std::vector<double> pc(const Vector3d& dv) const {
    std::vector<double> out;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const Matrix2d c = g[i].covariance_m2 + a[i] * c_dv(dv) * a[i].transpose();
      out.push_back(pc_2d(Vector2d(g[i].miss_m + a[i] * dv), Matrix2d(0.5 * (c + c.transpose())), 10.0).pc);
    }
    return out;
  }
  static double combined(const std::vector<double>& pc, bool aggregate) {
    if (!aggregate) return *std::max_element(pc.begin(), pc.end());
    double q = 1.0;
    for (double p : pc) q *= 1.0 - p;
    return 1.0 - q;
  }
  /// The least s > 0 with combined Pc(s u) <= T: a march of at most max_steps steps of `step`,
  /// then bisection (inf when the march ends infeasible).
  double first_feasible(const Vector3d& u, double T, bool aggregate, double step, int max_steps = 4000) const {
    const auto ok = [&](double s) { return combined(pc(s * u), aggregate) <= T; };
    double lo = 0.0, hi = step;
    for (int k = 0; k < max_steps && !ok(hi); ++k) lo = hi, hi += step;
    if (!ok(hi)) return std::numeric_limits<double>::infinity();
    for (int k = 0; k < 80 && hi - lo > 1e-12 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (ok(mid) ? hi : lo) = mid;
    }
    return hi;
  }
};

constexpr double offset_s = 4503.0;
constexpr double target = 1e-4;

SeveralExecutionErrorPlanner planner_of(bool aggregate, const ExecutionError& e,
                                        std::optional<Vector3d> axis = std::nullopt) {
  AggregatePcOptions o;
  o.aggregate = aggregate;
  o.axis = axis;
  return SeveralExecutionErrorPlanner(test::offset_pair(offset_s), {10.0, 10.0}, target, 1, o, e);
}

}  // namespace

TEST_CASE("several conjunctions with execution error: a Monte Carlo over executed burns",
          "[avoidance][execution_error][several]") {
  const ExecutionError error{0.1, 0.05};
  const double t = 3.0 * 3600;
  for (bool aggregate : {false, true}) {
    const SeveralExecutionErrorPlanner planner = planner_of(aggregate, error);
    const SeveralExecutionErrorBurn b = planner.plan_at(t);
    INFO((aggregate ? "aggregate: " : "each: ") << b.message);
    REQUIRE(b.status == PlanStatus::uncertified);
    REQUIRE(b.conjunctions.size() == 2);
    const Reference ref(test::offset_pair(offset_s), {0.0, offset_s}, t, error);
    // The plan's Pc_i against the reference's (an independent evaluation of the same model).
    const std::vector<double> pc = ref.pc(b.dv_rtn_mps);
    for (std::size_t i = 0; i < 2; ++i) CHECK_THAT(b.conjunctions[i].pc_after, test::IsClose(pc[i], 1e-9));
    // The requirement is active: the binding value is the target.
    CHECK(Reference::combined(pc, aggregate) <= target * (1.0 + on_target_rel));
    CHECK_THAT(Reference::combined(pc, aggregate), test::IsClose(target, on_target_rel));
    // Monte Carlo: executed burns dv + e, e ~ N(0, C_dv), each Pc_i with the CDM covariance alone.
    const Eigen::LLT<Matrix3d> chol(ref.c_dv(b.dv_rtn_mps));
    REQUIRE(chol.info() == Eigen::Success);
    const Matrix3d l = chol.matrixL();
    std::mt19937_64 rng(20261224);
    const int n = 100000;
    double sum[2] = {0, 0}, sum2[2] = {0, 0};
    for (int k = 0; k < n; ++k) {
      const Vector3d dv = b.dv_rtn_mps + l * Vector3d(test::normal(rng), test::normal(rng), test::normal(rng));
      for (std::size_t i = 0; i < 2; ++i) {
        const double p = pc_2d(Vector2d(ref.g[i].miss_m + ref.a[i] * dv), ref.g[i].covariance_m2, 10.0).pc;
        sum[i] += p, sum2[i] += p * p;
      }
    }
    double mean[2], se[2];
    for (int i = 0; i < 2; ++i) {
      mean[i] = sum[i] / n;
      se[i] = std::sqrt(std::max(0.0, sum2[i] / n - mean[i] * mean[i]) / n);
      INFO("conjunction " << i + 1 << ": Monte Carlo mean " << mean[i] << " +- " << se[i] << ", planned "
                          << b.conjunctions[i].pc_after << ", without the error " << b.pc_after_without_error[i]);
      CHECK(std::abs(mean[i] - b.conjunctions[i].pc_after) <= monte_carlo_sigmas * se[i]);
    }
    // The Monte Carlo's requirement value: the target within its error (for the aggregate the
    // error of 1 - (1 - m1)(1 - m2) is at most |d/dm1| se1 + |d/dm2| se2).
    const double mc = Reference::combined({mean[0], mean[1]}, aggregate);
    const double mc_se = aggregate ? (1.0 - mean[1]) * se[0] + (1.0 - mean[0]) * se[1] : se[mean[0] >= mean[1] ? 0 : 1];
    INFO("Monte Carlo requirement value " << mc << " +- " << mc_se);
    CHECK(std::abs(mc - target) <= monte_carlo_sigmas * mc_se);
    // The check discriminates: without the burn covariance the binding value is off the target.
    const double without = aggregate ? b.pc_aggregate_after_without_error() : b.pc_after_without_error_max();
    CHECK(std::abs(without - target) > monte_carlo_sigmas * mc_se);
  }
}

TEST_CASE("several conjunctions with execution error: against a brute force over burn directions",
          "[avoidance][execution_error][several][brute_force]") {
  const int directions = 2000;
  const double spacing_rad = std::sqrt(4.0 * constants::pi / directions);
  for (bool aggregate : {false, true}) {
    for (const ExecutionError error : {ExecutionError{0.05, 0.02}, ExecutionError{0.3, 0.2}}) {
      const double t = 2000.0;
      const SeveralExecutionErrorPlanner planner = planner_of(aggregate, error);
      const SeveralExecutionErrorBurn b = planner.plan_at(t);
      INFO((aggregate ? "aggregate" : "each")
           << ", error " << error.magnitude_fraction << ", " << error.pointing_rad << " rad: " << b.message);
      REQUIRE(b.status == PlanStatus::uncertified);
      const Reference ref(test::offset_pair(offset_s), {0.0, offset_s}, t, error);
      const double step = b.dv_norm_mps / 32.0;
      const auto cost = [&](const Vector3d& u) { return ref.first_feasible(u, target, aggregate, step); };
      double brute = std::numeric_limits<double>::infinity();
      Vector3d best_u = Vector3d::UnitX();
      for (int i = 0; i < directions; ++i) {
        const Vector3d u = test::fibonacci_direction(i, directions);
        const double s = cost(u);
        if (s < brute) brute = s, best_u = u;
      }
      const double grid = brute;
      double h = spacing_rad / 7.0;
      for (int level = 0; level < 4; ++level, h /= 5.0) {
        const Vector3d e1 = best_u.unitOrthogonal(), e2 = best_u.cross(e1), centre = best_u;
        for (int i = -7; i <= 7; ++i)
          for (int j = -7; j <= 7; ++j) {
            const Vector3d x = h * (i * e1 + j * e2);
            const double r = x.norm();
            const Vector3d u = r == 0.0 ? centre : Vector3d(std::cos(r) * centre + std::sin(r) / r * x);
            const double s = cost(u);
            if (s < brute) brute = s, best_u = u;
          }
      }
      INFO("planned |dv| " << b.dv_norm_mps << " m/s, grid " << grid << ", zoomed brute force " << brute
                           << ", error-free " << b.dv_without_error_mps);
      CHECK(b.dv_norm_mps <= brute * (1.0 + not_worse_rel));
      CHECK(b.dv_norm_mps >= brute * (1.0 - zoomed_brute_rel));
      CHECK(b.dv_norm_mps > b.dv_without_error_mps);  // the error costs
    }
  }
}

TEST_CASE("several conjunctions with execution error along a fixed axis, against a 1-D scan",
          "[avoidance][execution_error][several][axis]") {
  const ExecutionError error{0.1, 0.05};
  const double t = 3.0 * 3600;
  for (bool aggregate : {false, true}) {
    for (const char* name : {"intrack", "radial", "1,1,0"}) {
      const Vector3d axis = parse_thrust_axis(name);
      const SeveralExecutionErrorPlanner planner = planner_of(aggregate, error, axis);
      const SeveralExecutionErrorBurn b = planner.plan_at(t);
      INFO(name << (aggregate ? " aggregate: " : " each: ") << b.message);
      REQUIRE(b.status == PlanStatus::uncertified);
      CHECK(b.dv_rtn_mps.cross(axis).norm() <= 1e-12 * b.dv_norm_mps);
      // The scan: the first feasible s on each side in steps of 1e-3 of the plan's |s| (up to
      // 20 times it), bisected to 1e-12.
      const Reference ref(test::offset_pair(offset_s), {0.0, offset_s}, t, error);
      const double step = 1e-3 * b.dv_norm_mps;
      double scan = std::numeric_limits<double>::infinity();
      for (int side : {+1, -1}) scan = std::min(scan, ref.first_feasible(side * axis, target, aggregate, step, 20000));
      INFO("planned |s| " << b.dv_norm_mps << ", 1-D scan " << scan);
      CHECK_THAT(b.dv_norm_mps, test::IsClose(scan, 1e-9));
    }
  }
}

TEST_CASE("several conjunctions with execution error: no error, no burn needed, bad input",
          "[avoidance][execution_error][several]") {
  const double t = 3.0 * 3600;
  // No error: the error-free plan unchanged.
  const SeveralExecutionErrorPlanner none = planner_of(true, ExecutionError{});
  const AggregatePcPlanner free(test::offset_pair(offset_s), {10.0, 10.0}, target, 1);
  const SeveralExecutionErrorBurn b = none.plan_at(t);
  const AggregateAvoidanceBurn f = free.plan_at(t);
  CHECK(b.status == f.status);
  CHECK(b.dv_rtn_mps == f.dv_rtn_mps);
  // A target above every Pc: not needed, no burn.
  AggregatePcOptions o;
  const SeveralExecutionErrorPlanner loose(test::offset_pair(offset_s), {10.0, 10.0}, 0.5, 1, o,
                                           ExecutionError{0.1, 0.05});
  CHECK(loose.plan_at(t).status == PlanStatus::not_needed);
  CHECK(loose.plan_at(t).dv_norm_mps == 0.0);
  CHECK_THROWS_AS(
      SeveralExecutionErrorPlanner(test::offset_pair(offset_s), {10.0, 10.0}, target, 1, o, ExecutionError{-0.1, 0.0}),
      invalid_argument);
  CHECK_THROWS_AS(none.plan_at(0.0), invalid_argument);
}
