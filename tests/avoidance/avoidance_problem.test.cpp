// AvoidanceProblem holds any LinearTransitionModel: a model that is not CwTransitionModel plugs
// into every planner without touching one.
#include "cavoid/avoidance/avoidance_problem.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/avoidance/pc_manoeuvre.hpp"
#include "cavoid/relative/cw.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

/// A user's model, not a CwTransitionModel: the CW matrices of a circular orbit of its own
/// semi-major axis (here a different orbit from the problem's reference), written out from
/// relative/cw.hpp's kernels rather than inheriting the CW model.
class OtherOrbitModel final : public LinearTransitionModel {
 public:
  explicit OtherOrbitModel(double a_m) : n_(std::sqrt(constants::wgs84_earth_mu_m3ps2 / (a_m * a_m * a_m))) {}
  std::string name() const override { return "other_orbit"; }
  Matrix3d position_from_impulse(double t) const override { return cw_phi_rv(n_, t); }
  Matrix3d position_from_impulse_rate(double t) const override { return cw_phi_vv(n_, t); }
  Matrix3d velocity_from_impulse(double t) const override {
    Matrix3d omega = Matrix3d::Zero();
    omega(0, 1) = -n_;
    omega(1, 0) = n_;
    return cw_phi_vv(n_, t) + omega * cw_phi_rv(n_, t);
  }
  double time_scale_s() const override { return 1.0 / n_; }

 private:
  double n_;
};

/// 16 NLopt starts per branch find the global minimum of these cases (pc_manoeuvre.test.cpp).
NloptOptions many_starts() {
  NloptOptions o;
  o.starts_per_branch = 16;
  o.starts_per_burn_time = 4;
  return o;
}

/// The exact planner lands on v = -1e-12 (its margin): the Pc after the burn is max_pc to
/// that margin plus the Pc kernel's own 1e-12 relative accuracy, a factor 10 above both.
constexpr double on_boundary_rel = 1e-10;

/// A 10 % larger orbit changes n by 13 %, and with it the minimum |dv| by percents: far more
/// than this, so agreement to it would mean the user's model was ignored.
constexpr double different_model_rel = 1e-3;

}  // namespace

TEST_CASE("a model that is not CW plugs into the exact, NLopt and several-conjunction planners", "[avoidance][model]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const AvoidanceProblem cw(c, 10.0, req, 1);
  // 10 % larger orbit: a different n, so every burn differs from the CW problem's.
  const auto other = std::make_shared<const OtherOrbitModel>(1.1 * 7000e3);
  const AvoidanceProblem user(c, 10.0, req, 1, other);
  REQUIRE(user.model().name() == "other_orbit");
  REQUIRE(cw.model().name() == "cw");
  const ExactAvoidancePlanner exact(user);
  for (double t : {2000.0, 3 * 3600.0, 30 * 3600.0}) {
    const AvoidanceBurn b = exact.plan_at(t);
    const NloptResult n = solve_avoidance_nlopt(user, BurnWindow::at(t), 100.0, many_starts());
    const AvoidanceBurn b_cw = ExactAvoidancePlanner(cw).plan_at(t);
    INFO("t = " << t << ": exact " << b.dv_norm_mps << " (" << b.message << "), nlopt " << n.dv_norm_mps << ", cw "
                << b_cw.dv_norm_mps);
    REQUIRE(b.status == AvoidanceStatus::ok);
    REQUIRE(n.status == SolveStatus::ok);
    // The planners used the user's model: the miss after the burn is m0 + P B_user(t) dv ...
    const Vector2d miss =
        user.miss_before_m() + user.plane_from_tca_rtn() * (other->position_from_impulse(t) * b.dv_rtn_mps);
    CHECK((miss - b.miss_after_m).norm() <= test::closed_form_rel * miss.norm());
    CHECK_THAT(user.pc(miss).pc, test::IsClose(1e-4, on_boundary_rel));
    // ... the independent NLopt multistart on the same model finds the same minimum ...
    CHECK_THAT(n.dv_norm_mps, test::IsClose(b.dv_norm_mps, test::nlopt_vs_exact_rel));
    // ... and it is not the CW problem's answer (so the model was not ignored).
    CHECK_THAT(b_cw.dv_norm_mps, !test::IsClose(b.dv_norm_mps, different_model_rel));
  }
  // Several conjunctions: one problem is enough to see the model used (the single-conjunction
  // minimum is the several-conjunction one, certified global).
  const MultiConjunctionPlanner multi = MultiConjunctionPlanner::of({user}, {0.0});
  const MultiAvoidanceBurn m = multi.plan_at(3 * 3600.0);
  REQUIRE(m.status == AvoidanceStatus::ok);
  CHECK(m.certified_global);
  CHECK_THAT(m.dv_norm_mps, test::IsClose(exact.plan_at(3 * 3600.0).dv_norm_mps, test::closed_form_rel));
}

TEST_CASE("the default model is CW of the vis-viva orbit, and a CW model passed in gives the same burns",
          "[avoidance][model]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const AvoidanceProblem by_default(c, 10.0, req, 1);
  const AvoidanceProblem given(c, 10.0, req, 1,
                               std::make_shared<const CwTransitionModel>(by_default.reference_orbit()));
  for (double t : {600.0, 5 * 3600.0}) {
    CHECK(given.miss_from_impulse(t) == by_default.miss_from_impulse(t));
    CHECK(ExactAvoidancePlanner(given).plan_at(t).dv_rtn_mps ==
          ExactAvoidancePlanner(by_default).plan_at(t).dv_rtn_mps);
  }
  // The planner keeps its own copy: the problem it was built from may go away.
  std::unique_ptr<ExactAvoidancePlanner> planner;
  {
    const AvoidanceProblem temporary(c, 10.0, req, 1);
    planner = std::make_unique<ExactAvoidancePlanner>(temporary);
  }
  CHECK(planner->plan_at(600.0).dv_rtn_mps == ExactAvoidancePlanner(by_default).plan_at(600.0).dv_rtn_mps);
  CHECK_THROWS_AS(AvoidanceProblem(c, 10.0, req, 1, std::shared_ptr<const LinearTransitionModel>()), invalid_argument);
}

TEST_CASE("relative velocity change per impulse: s M D(t), the inertial velocity change of the burning object",
          "[avoidance][model]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  for (int object : {1, 2}) {
    const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), object);
    const double t = 1234.0;
    const double sign = object == 1 ? 1.0 : -1.0;
    const ConjunctionObject& o = object == 1 ? c.object1 : c.object2;
    const Matrix3d expected = sign * rtn_to_inertial(o.r_m, o.v_mps) * p.model().velocity_from_impulse(t);
    CHECK((p.relative_velocity_from_impulse(t) - expected).norm() <= test::closed_form_rel * expected.norm());
    // The plane map is the encounter-plane projection of the same rotation.
    const Matrix23d plane = p.geometry().plane_axes.transpose() * (sign * rtn_to_inertial(o.r_m, o.v_mps));
    CHECK((p.plane_from_tca_rtn() - plane).norm() <= test::closed_form_rel);
  }
}

TEST_CASE("an unbound manoeuvring object is refused naming its speed and the escape speed", "[avoidance][model]") {
  ConjunctionObject o;
  o.r_m = Vector3d(7000e3, 0, 0);
  o.v_mps = Vector3d(0, 11000.0, 0);  // above sqrt(2 mu / r) = 10.67 km/s
  CHECK_THROWS_WITH(vis_viva_orbit(o, 1), Catch::Contains("object 1: speed 11000 m/s") &&
                                              Catch::Contains("escape speed 10671.") && !Catch::Contains("2/r"));
  o.v_mps = Vector3d(0, 8000.0, 0);  // above the circular speed: a > r
  CHECK(vis_viva_orbit(o, 2).semi_major_axis_m > 7000e3);
}
