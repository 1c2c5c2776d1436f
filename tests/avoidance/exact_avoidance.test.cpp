#include "cavoid/avoidance/exact_avoidance.hpp"

#include <Eigen/SVD>
#include <catch2/catch.hpp>
#include <cmath>

#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/roots.hpp"
#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinRel;

namespace {

/// Independent minimum over the boundary: c on 720 angles, each with its own root find along
/// the whitened ray (Illinois, no interpolation, no precomputed boundary), then golden section
/// with fresh root finds around every grid local minimum. Converged to ~1e-12; the tolerance
/// leaves room for the golden section's sqrt(eps) bracket on a quadratic minimum.
constexpr double brute_boundary_rel = 1e-9;

double brute_min_dv(const AvoidanceProblem& p, double t) {
  const Matrix23d a = p.miss_from_impulse(t);
  const Eigen::JacobiSVD<Matrix23d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d reduce = svd.singularValues().cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  const bool by_pc = p.requirement().kind == AvoidanceRequirement::Kind::max_pc;
  const Eigen::Matrix2d l = by_pc ? Eigen::Matrix2d(p.pc_kernel().axes() * p.pc_kernel().sigma_m().asDiagonal())
                                  : Eigen::Matrix2d::Identity();
  auto cost = [&](double alpha) {
    const Vector2d lu = l * Vector2d(std::cos(alpha), std::sin(alpha));
    double hi = 1;
    while (p.violation(hi * lu) > 0) hi *= 2;
    const double lo = 1e-6 * hi;  // v(0) is infinite for the miss criterion
    RootTolerance tol;
    tol.relative_x = 1e-15;
    const RootResult r = illinois([&](double rho) { return p.violation(rho * lu); }, lo, hi, tol);
    return (reduce * (r.x * lu - p.miss_before_m())).norm();
  };
  const int n = 720;
  const double h = 2 * constants::pi / n;
  std::vector<double> c(n);
  for (int j = 0; j < n; ++j) c[j] = cost(h * j);
  double best = 1e300;
  for (int j = 0; j < n; ++j) {
    if (c[j] > c[(j + n - 1) % n] || c[j] > c[(j + 1) % n]) continue;
    MinimiseTolerance tol;
    tol.relative_x = 0;
    tol.absolute_x = 1e-10;
    best = std::min({best, c[j], golden_section_minimise(cost, h * (j - 1), h * (j + 1), tol).f});
  }
  return best;
}

}  // namespace

TEST_CASE("exact minimum-dv burn: on the Pc boundary, and no boundary point is cheaper", "[conjunction][avoidance]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  for (int object : {1, 2}) {
    const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), object);
    REQUIRE(p.burn_needed());
    const ExactAvoidancePlanner planner(p);
    for (double t : {300.0, 3000.0, 6.0 * 3600}) {
      const AvoidanceBurn b = planner.plan_at(t);
      const double brute = brute_min_dv(p, t);
      INFO("object " << object << ", t = " << t << ": " << b.message << ", dv " << b.dv_norm_mps << ", brute " << brute
                     << ", Pc after " << b.pc_after);
      REQUIRE(b.status == AvoidanceStatus::ok);
      CHECK(b.pc_after <= 1e-4);
      CHECK_THAT(b.pc_after, WithinRel(1e-4, 1e-9));
      CHECK(b.dv_norm_mps <= brute * (1 + 1e-12));
      CHECK_THAT(b.dv_norm_mps, WithinRel(brute, brute_boundary_rel));
    }
  }
}

TEST_CASE("exact minimum-dv burn for a minimum miss distance", "[conjunction][avoidance]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::miss_at_least(500.0), 1);
  const ExactAvoidancePlanner planner(p);
  for (double t : {600.0, 7200.0}) {
    const AvoidanceBurn b = planner.plan_at(t);
    INFO(b.message);
    REQUIRE(b.status == AvoidanceStatus::ok);
    CHECK_THAT(b.miss_after_m.norm(), WithinRel(500.0, 1e-11));
    CHECK_THAT(b.dv_norm_mps, WithinRel(brute_min_dv(p, t), brute_boundary_rel));
  }
}

TEST_CASE("no burn when the requirement already holds; rank-1 burn times work", "[conjunction][avoidance]") {
  const Conjunction far =
      test::synthetic_conjunction(Vector3d(3000, 0, 2000), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem quiet(far, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const AvoidanceBurn none = ExactAvoidancePlanner(quiet).plan_at(3600);
  CHECK(none.status == AvoidanceStatus::not_needed);
  CHECK(none.dv_norm_mps == 0.0);
  CHECK(none.pc_after < 1e-4);

  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const ExactAvoidancePlanner planner(p);
  const double period = 2 * constants::pi * p.model().time_scale_s();
  const AvoidanceBurn at_period = planner.plan_at(period);
  INFO(at_period.message);
  REQUIRE(at_period.status == AvoidanceStatus::ok);
  CHECK_THAT(at_period.pc_after, WithinRel(1e-4, 1e-9));
  // Just off the period the rank-2 answer must approach it (continuity of the minimum).
  const AvoidanceBurn near = planner.plan_at(period * (1 + 1e-7));
  CHECK_THAT(near.dv_norm_mps, WithinRel(at_period.dv_norm_mps, 1e-5));
}

TEST_CASE("the boundary grid resolves a very anisotropic covariance", "[conjunction][avoidance]") {
  // sigma ratio ~ 1000 in the encounter plane.
  const Conjunction c = test::synthetic_conjunction(Vector3d(5, 0, 5), Vector3d(1, 8000, 1), Vector3d(1, 9000, 1));
  const AvoidanceProblem p(c, 5.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  REQUIRE(p.burn_needed());
  AvoidanceBoundaryOptions fine;
  fine.points = 384;
  const AvoidanceProblem p_fine(c, 5.0, AvoidanceRequirement::pc_at_most(1e-4), 1, Pc2dOptions{}, fine);
  const ExactAvoidancePlanner coarse_planner(p), fine_planner(p_fine);
  for (double t : {900.0, 20000.0}) {
    const AvoidanceBurn a = coarse_planner.plan_at(t), b = fine_planner.plan_at(t);
    INFO(a.message << " / " << b.message);
    REQUIRE(a.status == AvoidanceStatus::ok);
    CHECK_THAT(a.dv_norm_mps, WithinRel(b.dv_norm_mps, 1e-9));
  }
}

TEST_CASE("best burn time in a window is no worse than any sampled time", "[conjunction][avoidance]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const ExactAvoidancePlanner planner(p);
  const BurnWindow w{3600, 4 * 3600};
  const AvoidanceBurn best = planner.best_in(w, 60);
  REQUIRE(best.status == AvoidanceStatus::ok);
  CHECK(w.contains(best.t_before_tca_s));
  for (double t = w.t_min_before_tca_s; t <= w.t_max_before_tca_s; t += 37) {
    INFO("t = " << t);
    CHECK(best.dv_norm_mps <= planner.plan_at(t).dv_norm_mps * (1 + 1e-9));
  }
  CHECK_THROWS_AS(AvoidanceProblem(c, 10.0, AvoidanceRequirement::pc_at_most(1.5), 1), cavoid::invalid_argument);
  CHECK_THROWS_AS(AvoidanceProblem(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 3), cavoid::invalid_argument);
}

TEST_CASE("the burn's effect matches moving the manoeuvring object in the conjunction itself",
          "[conjunction][avoidance]") {
  // Independent of A(t): displace the object's TCA position by M_k Phi_rv(t) dv (its RTN
  // frame), keep the velocities (the model's fixed encounter plane), recompute Pc from scratch.
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  for (int object : {1, 2}) {
    const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), object);
    const ExactAvoidancePlanner planner(p);
    for (double t : {1500.0, 5.0 * 3600}) {
      const AvoidanceBurn b = planner.plan_at(t);
      REQUIRE(b.status == AvoidanceStatus::ok);
      Conjunction moved = c;
      ConjunctionObject& o = object == 1 ? moved.object1 : moved.object2;
      o.r_m += rtn_to_inertial(o.r_m, o.v_mps) * (p.model().position_from_impulse(t) * b.dv_rtn_mps);
      const Vector2d miss = p.geometry().plane_axes.transpose() * (moved.object1.r_m - moved.object2.r_m);
      INFO("object " << object << ", t = " << t << ": planner miss " << b.miss_after_m.transpose() << ", moved "
                     << miss.transpose());
      // Rounding of positions ~7e6 m: 1e-9 m relative to misses of hundreds of metres.
      CHECK((miss - b.miss_after_m).norm() <= 1e-6 * b.miss_after_m.norm());
      CHECK_THAT(p.pc(miss).pc, WithinRel(b.pc_after, 1e-6));
      // Recomputing everything from the moved conjunction also re-derives the object's RTN
      // frame (rotated by |dr| / |r| ~ 4e-4 rad at 5 h), which turns its covariance: Pc then
      // moves by ~1e-3, the size of what the fixed-covariance model neglects.
      CHECK_THAT(conjunction_pc(moved, 10.0).pc.pc, WithinRel(b.pc_after, 5e-3));
    }
  }
}
