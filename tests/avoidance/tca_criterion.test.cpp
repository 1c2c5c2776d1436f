#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "cavoid/avoidance/box_exit_criterion.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/relative/cw.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// A criterion cavoid does not ship: leave a sphere of radius R, |r| >= R. One branch,
/// g = 1 - |r| / R, not affine. Its exact minimum impulse is R / sigma_max(Phi_rv).
class SphereExit final : public TcaCriterion {
 public:
  explicit SphereExit(double radius_m) : radius_m_(radius_m) {}
  std::string name() const override { return "sphere_exit"; }
  std::size_t branch_count() const override { return 1; }
  std::string branch_label(std::size_t) const override { return "sphere"; }
  double branch_constraint(std::size_t, const Vector3d& r, Vector3d* grad) const override {
    const double norm = r.norm();
    if (grad) *grad = norm > 0 ? Vector3d(-r / (norm * radius_m_)) : Vector3d(-1.0 / radius_m_, 0, 0);
    return 1.0 - norm / radius_m_;
  }

 private:
  double radius_m_;
};
}  // namespace

TEST_CASE("the box criterion's branches are the six faces of memo Eq. (4)", "[criterion]") {
  const BoxExitCriterion box(ProximityBox{Vector3d(200, 1000, 1000)});
  CHECK(box.branch_count() == 6);
  CHECK(box.branch_label(0) == "+radial");
  CHECK(box.branch_label(3) == "-intrack");
  CHECK(box.is_satisfied(Vector3d(0, -1000, 0), 0.0));
  CHECK(box.is_satisfied(Vector3d(-200, 0, 0), 0.0));
  CHECK_FALSE(box.is_satisfied(Vector3d(199, 999, -999), 0.0));
  Vector3d grad;
  CHECK(box.branch_constraint(5, Vector3d(0, 0, -500), &grad) == 0.5);  // 1 - 500/1000, exact in binary
  CHECK(grad == Vector3d(0, 0, 1.0 / 1000));
  CHECK_THROWS_AS(BoxExitCriterion(ProximityBox{Vector3d(0, 1, 1)}), cavoid::invalid_argument);
}

TEST_CASE("a user-defined criterion plugs into the optimiser", "[criterion][nlopt]") {
  const auto leo = memo_orbit_from_altitude(800e3);
  const double n = leo.mean_motion_radps();
  const SphereExit sphere(500.0);
  for (double t : {600.0, 3600.0, 6 * 3600.0, 48 * 3600.0}) {
    const double exact = 500.0 / Eigen::JacobiSVD<Matrix3d>(cw_phi_rv(n, t)).singularValues()(0);
    const auto solved = solve_nlopt(CwTransitionModel(leo), sphere, {BurnWindow::at(t)});
    INFO("t = " << t << ": exact " << exact << ", nlopt " << solved.dv_norm_mps << " (" << solved.message << ")");
    REQUIRE(solved.status == SolveStatus::ok);
    CHECK_THAT(solved.dv_norm_mps, Catch::Matchers::WithinRel(exact, test::nlopt_vs_exact_rel));
  }
}
