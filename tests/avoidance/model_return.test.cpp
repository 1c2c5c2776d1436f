#include "cavoid/avoidance/model_return.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/core/constants.hpp"

using namespace cavoid;

namespace {

/// Independent truth: RK4 (0.5 s steps) of point mass + J2 typed again here (the
/// library's constants; j2 = 0 for two-body), each burn applied in the RTN frame of the RK4 state.
struct Rk4Here {
  double j2 = 1.08262668e-3;
  Vector3d accel(const Vector3d& r) const {
    const double mu = 3.986004418e14, re = 6378137.0;
    const double rn = r.norm(), z2 = r(2) * r(2) / (rn * rn), f = -1.5 * j2 * mu * re * re / std::pow(rn, 5);
    return -mu * r / std::pow(rn, 3) + f * Vector3d(r(0) * (1 - 5 * z2), r(1) * (1 - 5 * z2), r(2) * (3 - 5 * z2));
  }
  KeplerState run(KeplerState s, double dt) const {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / 0.5)));
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {
      const Vector3d k1r = s.v_mps, k1v = accel(s.r_m);
      const Vector3d k2r = s.v_mps + 0.5 * h * k1v, k2v = accel(s.r_m + 0.5 * h * k1r);
      const Vector3d k3r = s.v_mps + 0.5 * h * k2v, k3v = accel(s.r_m + 0.5 * h * k2r);
      const Vector3d k4r = s.v_mps + h * k3v, k4v = accel(s.r_m + h * k3r);
      s.r_m += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
      s.v_mps += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    return s;
  }
  /// dv [m/s] on the RTN axes of s (R = r/|r|, N = r x v / |r x v|, T = N x R).
  static KeplerState burn(KeplerState s, const Vector3d& dv_rtn) {
    const Vector3d R = s.r_m.normalized(), N = s.r_m.cross(s.v_mps).normalized(), T = N.cross(R);
    s.v_mps += dv_rtn(0) * R + dv_rtn(1) * T + dv_rtn(2) * N;
    return s;
  }
};

/// After the return the object is on its nominal trajectory: RK4 of both, one orbit past the
/// second burn. RK4 at 0.5 s is good to ~1e-6 m; cavoid's deviation at TCA to 1e-4 m
/// (deviation_propagation), its arrival to 1e-3 m (ModelReturnOptions), grown over an orbit
/// by at most a few times: 5 mm and 5e-6 m/s (measured 0.06-0.8 mm, 2e-8-1.1e-6 m/s), against
/// the 470-810 m the avoidance burn leaves without the return (checked below, so that the test
/// can fail).
constexpr double returned_position_m = 5e-3, returned_velocity_mps = 5e-6;
constexpr double unreturned_position_min_m = 100.0;

/// A real CARA conjunction (LEO, Pc 1.56e-3 before any burn, the CLI tests' CDM).
const char* const cara_leo = "000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
/// CARA's e = 0.84 orbit (object 1).
const char* const cara_eccentric = "000030580_conj_000019175_20230302_224136_20230224_154111.cdm";

Conjunction cara_case(const char* name = cara_leo) {
  return read_conjunction(std::string(CAVOID_CDM_DATA_DIR) + "/cara-pc/" + name);
}

/// The plan's avoidance burn at t (verified and refined as cavoid-cdm plan does), its return in
/// `window`, and both against RK4: the two-burn trajectory vs the nominal one.
void check_return(Dynamics dynamics, double t, const ReturnWindow& window, const char* cdm = cara_leo) {
  const Conjunction c = cara_case(cdm);
  const double hbr = resolve_hard_body_radius(c, std::nullopt).hbr_m;
  const auto model = make_transition_model(dynamics, c, 1, t);
  // Threshold 1e-4, or Pc_before / 10 where the CDM is already below 1e-4 (as the validation).
  const AvoidanceProblem unburnt(c, hbr, AvoidanceRequirement::pc_at_most(1e-4), 1, model);
  const double pc_before = unburnt.pc(unburnt.miss_before_m()).pc;
  const AvoidanceRequirement req = AvoidanceRequirement::pc_at_most(std::min(1e-4, pc_before / 10.0));
  const BurnWindow w = BurnWindow::at(t);
  const AvoidanceProblem problem(c, hbr, req, 1, model);
  const AvoidanceBurn b = ExactAvoidancePlanner(problem).plan_at(t);
  REQUIRE(b.status == PlanStatus::ok);
  const auto verifier = make_verifier(dynamics, c, hbr, req, 1, w.t_max_before_tca_s, problem.shared_model());
  const RefinedBurn refined = verifier->refine(t, b.dv_rtn_mps, linear_violation_slope(problem, t, b.dv_rtn_mps));
  REQUIRE(refined.converged);
  const KeplerState nominal{c.object1.r_m, c.object1.v_mps};
  const ModelReturnPlanner planner(dynamics_gravity(dynamics), nominal, window);
  const ModelReturn r = planner.plan(refined.encounter.manoeuvred_at_cdm_tca);
  INFO(dynamics_name(dynamics) << " t = " << t << ": " << r.message << "; total " << r.manoeuvre.dv_total_mps
                               << " m/s (linear " << r.linear_total_mps << "), avoidance " << refined.dv_rtn_mps.norm()
                               << " m/s");
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.manoeuvre.t_1_after_tca_s >= window.start_after_tca_s);
  CHECK(r.manoeuvre.t_2_after_tca_s <= window.end_after_tca_s);
  CHECK(r.manoeuvre.t_2_after_tca_s > r.manoeuvre.t_1_after_tca_s);
  // The truth: RK4 from the CDM's TCA state back to the burn, the avoidance burn, forward
  // through TCA to t_1, t_2 (each burn in the RK4 state's own RTN frame) and one orbit more.
  Rk4Here rk4;
  rk4.j2 = dynamics == Dynamics::kepler ? 0.0 : 1.08262668e-3;
  const double t_1 = r.manoeuvre.t_1_after_tca_s, t_2 = r.manoeuvre.t_2_after_tca_s;
  const double orbit = 2.0 * constants::pi * std::sqrt(std::pow(nominal.r_m.norm(), 3) / 3.986004418e14);
  KeplerState x = Rk4Here::burn(rk4.run(nominal, -t), refined.dv_rtn_mps);
  x = rk4.run(x, t + t_1);
  const KeplerState unreturned = rk4.run(x, t_2 - t_1 + orbit);
  x = Rk4Here::burn(x, r.manoeuvre.dv_1_mps);
  x = Rk4Here::burn(rk4.run(x, t_2 - t_1), r.manoeuvre.dv_2_mps);
  x = rk4.run(x, orbit);
  const KeplerState truth = rk4.run(nominal, t_2 + orbit);
  INFO("after the return: " << (x.r_m - truth.r_m).norm() << " m, " << (x.v_mps - truth.v_mps).norm()
                            << " m/s; without it " << (unreturned.r_m - truth.r_m).norm() << " m");
  CHECK((unreturned.r_m - truth.r_m).norm() > unreturned_position_min_m);
  CHECK((x.r_m - truth.r_m).norm() < returned_position_m);
  CHECK((x.v_mps - truth.v_mps).norm() < returned_velocity_mps);
}

}  // namespace

TEST_CASE("Model return: the j2 plan's burn and its return put the object back on its nominal trajectory (RK4)",
          "[model_return]") {
  check_return(Dynamics::j2, 6 * 3600.0, ReturnWindow::after_within(3600.0, 6 * 3600.0));
  check_return(Dynamics::j2, 24 * 3600.0, ReturnWindow::after_within(1800.0, 12 * 3600.0));
}

TEST_CASE("Model return: the kepler plan's burn and its return, against two-body RK4", "[model_return]") {
  check_return(Dynamics::kepler, 3 * 3600.0, ReturnWindow::after_within(3600.0, 6 * 3600.0));
}

TEST_CASE("Model return: on CARA's e = 0.84 orbit (j2), against RK4", "[model_return]") {
  check_return(Dynamics::j2, 12 * 3600.0, ReturnWindow::after_within(3600.0, 12 * 3600.0), cara_eccentric);
}

TEST_CASE("Model return: no deviation, no burns; bad input refused", "[model_return]") {
  const Conjunction c = cara_case();
  const KeplerState nominal{c.object1.r_m, c.object1.v_mps};
  const ModelReturnPlanner planner(GravityModel{}, nominal, ReturnWindow::after_within(0.0, 3600.0));
  const ModelReturn r = planner.plan(nominal);
  CHECK(r.status == PlanStatus::ok);
  CHECK(r.manoeuvre.dv_total_mps == 0.0);
  CHECK_THROWS_AS(ModelReturnPlanner(GravityModel{}, nominal, ReturnWindow{-1.0, 3600.0}), invalid_argument);
  CHECK_THROWS_AS(ModelReturnPlanner(GravityModel{}, {nominal.r_m, 2.0 * nominal.v_mps}, {0.0, 3600.0}),
                  invalid_argument);
}
