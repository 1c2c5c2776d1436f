#include "cavoid/avoidance/aggregate_pc.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "avoidance/conjunction_pairs.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// The aggregate plan ends on its constraint by a bisection to 1e-13 in the stretch (or
/// SLSQP's 1e-12 constraint tolerance): the recomputed Pc_agg is T to 1e-9 relative, with
/// margin for the Pc kernel's 1e-12.
constexpr double on_threshold_rel = 1e-9;
/// The direction brute force below is a 4000-point sphere plus 5 nested 9 x 9 patches: it
/// overestimates by ~(patch spacing)^2; 1e-4 relative is what the patch refinement reaches.
constexpr double brute_force_rel = 1e-4;
/// The planner's Pc_agg and the definition's come from two evaluations of each Pc integral
/// (AvoidanceProblem::pc and pc_2d, each ~1e-12 relative): 1e-10 leaves margin.
constexpr double two_evaluations_rel = 1e-10;

/// Independent: each Pc_i after dv from the conjunction itself (encounter geometry and the 2-D
/// Pc, with the CW burn map of a separately built problem), and the definition 1 - prod(1 - Pc_i).
double aggregate_by_definition(const std::vector<Conjunction>& cs, const std::vector<double>& offsets, double t,
                               const Vector3d& dv) {
  double q = 1.0;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const AvoidanceProblem p(cs[i], 10.0, AvoidanceRequirement::pc_at_most(0.5), 1);
    const EncounterGeometry g = encounter_geometry(cs[i]);
    const Vector2d miss = g.miss_m + p.miss_from_impulse(t + offsets[i]) * dv;
    q *= 1.0 - pc_2d(miss, g.covariance_m2, 10.0).pc;
  }
  return 1.0 - q;
}

/// Independent: the least |dv| over rays from 0 (Fibonacci sphere, then nested patches
/// around the best), each marched for the first point with Pc_agg <= T and bisected.
double brute_force(const AggregatePcPlanner& pl, double t, double step) {
  const double T = pl.max_pc();
  const auto feasible = [&](const Vector3d& dv) { return aggregate_pc(pl.pc_after(t, dv)) <= T; };
  const auto first = [&](const Vector3d& u) {
    double lo = 0.0, hi = step;
    for (int k = 0; k < 4000 && !feasible(hi * u); ++k) lo = hi, hi += step;
    for (int k = 0; k < 60 && hi - lo > 1e-10 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (feasible(mid * u) ? hi : lo) = mid;
    }
    return hi;
  };
  const int n = 4000;
  double best = 1e300;
  Vector3d best_u = Vector3d::UnitX();
  const double golden = constants::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n, r = std::sqrt(1.0 - z * z);
    const Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
    const double s = first(u);
    if (s < best) best = s, best_u = u;
  }
  double spacing = std::sqrt(4.0 * constants::pi / n);
  for (int level = 0; level < 5; ++level) {
    const Vector3d e1 = best_u.unitOrthogonal(), e2 = best_u.cross(e1), centre = best_u;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j) {
        const Vector3d u = (centre + spacing * (0.4 * i * e1 + 0.4 * j * e2)).normalized();
        const double s = first(u);
        if (s < best) best = s, best_u = u;
      }
    spacing *= 0.3;
  }
  return best;
}
}  // namespace

TEST_CASE("aggregate Pc: the definition", "[avoidance][operations][aggregate]") {
  CHECK(aggregate_pc({}) == 0.0);
  CHECK_THAT(aggregate_pc({0.1, 0.2}), test::IsClose(1.0 - 0.9 * 0.8, 1e-15));
  CHECK_THAT(aggregate_pc({1e-300, 1e-300}), test::IsClose(2e-300, 1e-15));
  CHECK_THROWS_AS(aggregate_pc({-0.1}), invalid_argument);
}

TEST_CASE("aggregate Pc: the plan meets the total risk, recomputed from its definition",
          "[avoidance][operations][aggregate]") {
  const double offset = 4503.0, T = 1e-4;
  const std::vector<Conjunction> cs = test::offset_pair(offset);
  const AggregatePcPlanner planner(cs, {10.0, 10.0}, T, 1);
  REQUIRE(planner.pc_before() > T);
  for (double t : {1800.0, 5.0 * 3600}) {
    const AggregateAvoidanceBurn b = planner.plan_at(t);
    INFO("t = " << t << ": " << b.message << "; dv " << b.dv_norm_mps << ", bounds " << b.lower_bound_mps << " .. "
                << b.upper_bound_mps);
    REQUIRE(plan_has_burn(b.status));
    CHECK(b.status == PlanStatus::ok);
    const double agg = aggregate_by_definition(cs, {0.0, offset}, t, b.dv_rtn_mps);
    CHECK(agg <= T * (1.0 + on_threshold_rel));
    CHECK_THAT(agg, test::IsClose(T, on_threshold_rel));  // active: no slack left
    CHECK_THAT(b.pc_aggregate_after, test::IsClose(agg, two_evaluations_rel));
    CHECK(b.dv_norm_mps >= b.lower_bound_mps * (1.0 - 1e-12));
    if (std::isfinite(b.upper_bound_mps)) CHECK(b.dv_norm_mps <= b.upper_bound_mps * (1.0 + 1e-12));
    // Stricter than each Pc_i <= T.
    const MultiAvoidanceBurn each = planner.each_planner().plan_at(t);
    CHECK(b.dv_norm_mps >= each.dv_norm_mps * (1.0 - 1e-9));
    const double brute = brute_force(planner, t, 0.02 * b.dv_norm_mps);
    INFO("brute force over directions " << brute);
    CHECK(b.dv_norm_mps <= brute * (1.0 + brute_force_rel));
  }
}

TEST_CASE("aggregate Pc along a fixed axis, against a 1-D scan", "[avoidance][operations][aggregate][axis]") {
  const double offset = 4503.0, T = 1e-4;
  const std::vector<Conjunction> cs = test::offset_pair(offset);
  for (bool aggregate : {true, false}) {
    for (const char* name : {"intrack", "radial", "1,1,0"}) {
      AggregatePcOptions o;
      o.aggregate = aggregate;
      o.axis = parse_thrust_axis(name);
      const AggregatePcPlanner planner(cs, {10.0, 10.0}, T, 1, o);
      const double t = 3.0 * 3600;
      const AggregateAvoidanceBurn b = planner.plan_at(t);
      INFO(name << (aggregate ? " aggregate: " : " each: ") << b.message << " dv " << b.dv_norm_mps);
      REQUIRE(b.status == PlanStatus::ok);
      CHECK((b.dv_rtn_mps.normalized().cross(*o.axis)).norm() <= 1e-12);
      // The scan: the first feasible s on each side in steps of 1e-4 of the plan's |s|.
      const auto feasible = [&](double s) {
        const std::vector<double> pc = planner.pc_after(t, s * *o.axis);
        return aggregate ? aggregate_pc(pc) <= T : *std::max_element(pc.begin(), pc.end()) <= T;
      };
      const double step = 1e-4 * b.dv_norm_mps;
      double scan = 1e300;
      for (int side : {+1, -1})
        for (long k = 1; k < 10'000'000; ++k)
          if (feasible(side * static_cast<double>(k) * step)) {
            scan = std::min(scan, static_cast<double>(k) * step);
            break;
          }
      CHECK(scan >= b.dv_norm_mps * (1.0 - 1e-12));
      CHECK(scan <= b.dv_norm_mps + 1.0001 * step);
      if (!aggregate) CHECK(b.certified_global);
    }
  }
}
