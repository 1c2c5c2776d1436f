// plan_pc_return_after_burn: the return after a burn the caller planned, here the fixed-axis
// burn of fixed_axis_burn.hpp (cavoid-cdm plan --thrust-axis with --restitution-*). Checked
// independently of optimise_return: the burns propagated by the CW closed form (cw_propagate)
// and by CVODE arrive on the reference; Pc at TCA from the propagated position meets the
// target; a dense scan of cw_return over the window finds no cheaper return; the joint
// optimum over all burns (plan_pc_minimum_total) is no dearer in total.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <filesystem>
#include <limits>

#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/pc_restitution.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/relative/cw.hpp"
#include "impulsive/cw_burns_cvode.hpp"

using namespace cavoid;

namespace {
/// The state after the return, propagated in closed form, is zero to this fraction of the
/// drift scale (rounding of the 6x6 transition matrices only).
constexpr double closed_form_arrival_rel = 1e-9;
/// The same by CVODE (its tolerance, cw_burns_cvode.hpp), as pc_restitution.test.cpp.
constexpr double cvode_arrival_rel = 1e-9;
/// Pc at TCA from the closed-form position may exceed the target by this fraction: the burn
/// lands on the boundary up to the root finder's tolerance.
constexpr double pc_target_rel = 1e-6;
/// optimise_return refines its grid minima: no point of a dense scan may beat it by more.
constexpr double scan_slack_rel = 1e-9;
/// Points of the dense scan in t_1 and in t_2 (a 12.5 h window: about 3.1 min apart, eight
/// times denser than optimise_return's period / 24 grid).
constexpr int scan_points = 240;
/// The joint optimum is a lower bound on any feasible burn's total, up to its own rounding.
constexpr double joint_slack_rel = 1e-9;

const char* const cdm_name = "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
constexpr double max_pc = 1e-4;
const ReturnWindow window = ReturnWindow::after_within(0.5 * 3600, 12 * 3600.0);

AvoidanceProblem real_problem() {
  const std::filesystem::path path = std::filesystem::path(CAVOID_CDM_DATA_DIR) / cdm_name;
  REQUIRE(std::filesystem::exists(path));
  const Conjunction c = read_conjunction(path.string());
  const double hbr = resolve_hard_body_radius(c, std::nullopt).hbr_m;
  return AvoidanceProblem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
}

/// The velocity jump dv applied to state x.
Vector6d kicked(Vector6d x, const Vector3d& dv) {
  x.tail<3>() += dv;
  return x;
}

/// The least cw_return total on a scan_points^2 grid of (t_1, t_2) in the window.
double scanned_return_minimum(const CircularOrbit& orbit, const Vector6d& x_tca) {
  double best = std::numeric_limits<double>::infinity();
  const double h = window.length_s() / scan_points;
  for (int i = 0; i < scan_points; ++i)
    for (int j = i + 1; j <= scan_points; ++j) {
      try {
        const CwReturn r = cw_return(orbit, x_tca, window.start_after_tca_s + i * h, window.start_after_tca_s + j * h);
        if (std::isfinite(r.dv_total_mps)) best = std::min(best, r.dv_total_mps);
      } catch (const invalid_argument&) {
        // a singular transfer time (cw_rendezvous.hpp): no return there
      }
    }
  return best;
}
}  // namespace

TEST_CASE("the return after a fixed-axis burn arrives on the reference and is the least in the window",
          "[avoidance][restitution][operations]") {
  const AvoidanceProblem problem = real_problem();
  const ExactAvoidancePlanner exact(problem);
  const CircularOrbit& orbit = problem.reference_orbit();
  const double n = orbit.mean_motion_radps();
  for (const Vector3d& axis : {Vector3d(0, 1, 0), Vector3d(1, 0, 0)}) {
    for (double lead_h : {6.0, 1.0}) {
      const double t = lead_h * 3600.0;
      const FixedAxisBurn b = FixedAxisPlanner(problem, axis).plan_at(t);
      INFO("axis " << axis.transpose() << ", " << lead_h << " h: " << b.message);
      REQUIRE(b.status == AvoidanceStatus::ok);
      const PcRestitutionPlan plan = plan_pc_return_after_burn(problem, b, window);
      INFO(plan.message);
      REQUIRE(plan.status == SolveStatus::ok);
      // The plan's burn is the given one, along the axis.
      CHECK(plan.burn.dv_rtn_mps == b.dv_rtn_mps);
      CHECK(b.dv_rtn_mps.cross(axis).norm() <= 1e-12 * b.dv_rtn_mps.norm());
      const CwReturn& r = plan.return_optimum.manoeuvre;
      // Closed form: from rest at the reference, the burn t before TCA, then the return burns.
      const Vector6d x_tca = cw_propagate(kicked(Vector6d::Zero(), b.dv_rtn_mps), n, t);
      const Vector6d x_1 = kicked(cw_propagate(x_tca, n, r.t_1_after_tca_s), r.dv_1_mps);
      const Vector6d x_2 = kicked(cw_propagate(x_1, n, r.t_2_after_tca_s - r.t_1_after_tca_s), r.dv_2_mps);
      const double arrival = x_2.head<3>().norm() + x_2.tail<3>().norm() / n;
      INFO("return at " << r.t_1_after_tca_s << ", " << r.t_2_after_tca_s << " s, total " << r.dv_total_mps
                        << " m/s; closed-form arrival " << arrival << " m of drift scale " << r.drift_scale_m << " m");
      CHECK(arrival <= closed_form_arrival_rel * r.drift_scale_m);
      CHECK(r.t_1_after_tca_s >= window.start_after_tca_s);
      CHECK(r.t_2_after_tca_s <= window.end_after_tca_s);
      // CVODE through the same three burns.
      const auto [at_tca, after] = test::integrate_burns(
          n, {{-t, b.dv_rtn_mps}, {r.t_1_after_tca_s, r.dv_1_mps}, {r.t_2_after_tca_s, r.dv_2_mps}});
      CHECK(after.head<3>().norm() + after.tail<3>().norm() / n <= cvode_arrival_rel * r.drift_scale_m);
      CHECK((at_tca.head<3>() - x_tca.head<3>()).norm() <= cvode_arrival_rel * r.drift_scale_m);
      // The keep-out at TCA, from the propagated position.
      const double pc = problem.pc(problem.miss_before_m() + problem.plane_from_tca_rtn() * x_tca.head<3>()).pc;
      CHECK(pc <= max_pc * (1.0 + pc_target_rel));
      // The total, and the return against a dense scan and the joint optimum.
      CHECK(plan.dv_total_mps == Approx(b.dv_norm_mps + r.dv_total_mps).epsilon(1e-14));
      const double scanned = scanned_return_minimum(orbit, x_tca);
      INFO("dense scan's least return " << scanned << " m/s");
      CHECK(r.dv_total_mps <= scanned * (1.0 + scan_slack_rel));
      const PcRestitutionPlan joint = plan_pc_minimum_total(exact, t, window);
      INFO("joint optimum total " << joint.dv_total_mps << " m/s, the axis plan's " << plan.dv_total_mps);
      CHECK(joint.dv_total_mps <= plan.dv_total_mps * (1.0 + joint_slack_rel));
    }
  }
}

TEST_CASE("the return after no burn, a blackout or a failed burn", "[avoidance][restitution][operations][errors]") {
  const AvoidanceProblem problem = real_problem();
  const AvoidanceBurn none = unburnt_avoidance_burn(problem, 3600.0);
  const PcRestitutionPlan zero = plan_pc_return_after_burn(problem, none, window);
  CHECK(zero.status == SolveStatus::ok);
  CHECK(zero.dv_total_mps == 0.0);
  AvoidanceBurn blackout = none;
  blackout.status = PlanStatus::blackout;
  CHECK(plan_pc_return_after_burn(problem, blackout, window).status == SolveStatus::failed);
  AvoidanceBurn failed = none;
  failed.status = PlanStatus::failed;
  CHECK(plan_pc_return_after_burn(problem, failed, window).status == SolveStatus::failed);
  AvoidanceBurn at_tca = none;
  at_tca.t_before_tca_s = 0.0;
  CHECK_THROWS_AS(plan_pc_return_after_burn(problem, at_tca, window), invalid_argument);
}
