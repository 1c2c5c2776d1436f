#include "cavoid/avoidance/restitution.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/avoidance/sweep.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "impulsive/cw_burns_cvode.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// The required target: the state after the return, integrated by CVODE from the reported
/// burns, is zero to this fraction of the drift scale (CwReturn::drift_scale_m).
constexpr double cvode_arrival_rel = 1e-9;
/// The search's optimum against a grid eight times denser: the refined continuous minimum
/// must not be above the best dense grid point (up to the rounding of the cost, ~1e-15).
constexpr double dense_grid_slack_rel = 1e-12;
/// The dense grid's spacing, period / 192, misses the minimum by (h/2)^2 |f''| / 2: it must
/// come within this of the optimum (otherwise the optimum is not a minimum of the cost).
constexpr double dense_grid_reaches_rel = 1e-3;
/// An independent direction scan (720 directions over pi, with the library's return
/// search) cannot beat the joint optimum by more than rounding.
constexpr double direction_scan_slack_rel = 1e-9;
/// Box check at TCA from CVODE's position: the joint plan is exactly on its face, so
/// allow CVODE's error there.
constexpr double keep_out_cvode_rel = 1e-9;

using test::integrate_burns;

void check_plan_by_cvode(const CircularOrbit& orbit, const ProximityBox& box, const RestitutionPlan& plan) {
  const double n = orbit.mean_motion_radps();
  const CwReturn& r = plan.return_optimum.manoeuvre;
  const auto [at_tca, after] = integrate_burns(n, {{-plan.t_avoid_before_tca_s, plan.dv_avoid_mps},
                                                   {r.t_1_after_tca_s, r.dv_1_mps},
                                                   {r.t_2_after_tca_s, r.dv_2_mps}});
  const double arrival = after.head<3>().norm() + after.tail<3>().norm() / n;
  INFO("t_avoid = " << plan.t_avoid_before_tca_s << " s, return at " << r.t_1_after_tca_s << ", " << r.t_2_after_tca_s
                    << " s, drift scale " << r.drift_scale_m << " m, arrival |r| + |v|/n = " << arrival << " m, r_tca "
                    << at_tca.head<3>().transpose());
  CHECK(arrival <= cvode_arrival_rel * r.drift_scale_m);
  CHECK(box.is_outside(at_tca.head<3>(), keep_out_cvode_rel));
  CHECK((at_tca.head<3>() - plan.r_tca_m).norm() <= keep_out_cvode_rel * plan.r_tca_m.norm());
}

/// Brute-force minimum over a grid of (t_1, t_2) with the closed form (cw_return), spacing
/// period / points_per_period.
double dense_grid_minimum(const CircularOrbit& orbit, const Vector6d& x_tca, const ReturnWindow& w,
                          int points_per_period) {
  const int intervals = static_cast<int>(std::ceil(w.length_s() / orbit.period_s() * points_per_period));
  const double h = w.length_s() / intervals;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < intervals; ++i)
    for (int k = i + 1; k <= intervals; ++k) {
      try {
        best = std::min(best,
                        cw_return(orbit, x_tca, w.start_after_tca_s + i * h, w.start_after_tca_s + k * h).dv_total_mps);
      } catch (const cavoid::invalid_argument&) {  // a singular transfer time on the grid
      }
    }
  return best;
}

const std::vector<double> lead_times_h{72.0, 24.0, 6.0, 1.0};
const std::vector<ReturnWindow> windows{ReturnWindow::after_within(0.5 * 3600, 12 * 3600.0),
                                        ReturnWindow::after_within(0.0, 3 * 3600.0)};
}  // namespace

TEST_CASE("restitution plans bring the state to zero under CVODE and keep the box exit at TCA",
          "[impulsive][restitution][cvode]") {
  for (const auto& preset : regime_presets()) {
    const CircularOrbit orbit = preset.orbit();
    for (double lead_h : {24.0, 1.0}) {
      const ReturnWindow w = windows.front();
      const RestitutionPlan alone = plan_avoidance_then_return(orbit, preset.box, lead_h * 3600, w);
      const RestitutionPlan joint = plan_minimum_total(orbit, preset.box, lead_h * 3600, w);
      INFO(preset.name << ", " << lead_h << " h: " << alone.message << " / " << joint.message);
      REQUIRE(alone.status == SolveStatus::ok);
      REQUIRE(joint.status == SolveStatus::ok);
      check_plan_by_cvode(orbit, preset.box, alone);
      check_plan_by_cvode(orbit, preset.box, joint);
    }
  }
}

TEST_CASE("the return search matches a grid eight times denser", "[impulsive][restitution]") {
  for (const auto& preset : regime_presets()) {
    const CircularOrbit orbit = preset.orbit();
    const double n = orbit.mean_motion_radps();
    for (double lead_h : {24.0, 1.0}) {
      for (const auto& w : windows) {
        const auto m = box_exit_min_dv(orbit, lead_h * 3600, preset.box);
        const Vector6d x_tca = cw_state_at_tca_after_impulse(n, m.dv_mps, lead_h * 3600);
        const ReturnOptimum opt = optimise_return(orbit, x_tca, w);
        const double dense = dense_grid_minimum(orbit, x_tca, w, 8 * ReturnSearchOptions{}.grid_points_per_period);
        INFO(preset.name << ", " << lead_h << " h, window [" << w.start_after_tca_s << ", " << w.end_after_tca_s
                         << "] s: search " << opt.manoeuvre.dv_total_mps << " (" << opt.message << "), dense grid "
                         << dense);
        CHECK(opt.status == SolveStatus::ok);
        CHECK(opt.manoeuvre.dv_total_mps <= dense * (1 + dense_grid_slack_rel));
        CHECK(opt.manoeuvre.dv_total_mps >= dense * (1 - dense_grid_reaches_rel));
        CHECK(opt.manoeuvre.t_1_after_tca_s >= w.start_after_tca_s);
        CHECK(opt.manoeuvre.t_2_after_tca_s <= w.end_after_tca_s);
        CHECK(opt.manoeuvre.t_2_after_tca_s > opt.manoeuvre.t_1_after_tca_s);
        // The reported burns are the closed-form return at the reported times.
        const CwReturn again = cw_return(orbit, x_tca, opt.manoeuvre.t_1_after_tca_s, opt.manoeuvre.t_2_after_tca_s);
        CHECK_THAT(again.dv_total_mps, test::IsClose(opt.manoeuvre.dv_total_mps, test::closed_form_rel));
      }
    }
  }
}

TEST_CASE("the joint optimum never costs more than avoidance-only plus its return", "[impulsive][restitution]") {
  for (const auto& preset : regime_presets()) {
    const CircularOrbit orbit = preset.orbit();
    for (double lead_h : lead_times_h) {
      for (const auto& w : windows) {
        const auto alone = plan_avoidance_then_return(orbit, preset.box, lead_h * 3600, w);
        const auto joint = plan_minimum_total(orbit, preset.box, lead_h * 3600, w);
        INFO(preset.name << ", " << lead_h << " h: alone " << alone.dv_avoid_norm_mps << " + "
                         << alone.return_optimum.manoeuvre.dv_total_mps << ", joint " << joint.dv_avoid_norm_mps
                         << " + " << joint.return_optimum.manoeuvre.dv_total_mps);
        CHECK(joint.dv_total_mps <= alone.dv_total_mps);
        CHECK(joint.dv_avoid_norm_mps >= alone.dv_avoid_norm_mps * (1 - test::closed_form_rel));
        CHECK(preset.box.is_outside(joint.r_tca_m, test::closed_form_rel));
        CHECK_THAT(joint.dv_total_mps,
                   test::IsClose(joint.dv_avoid_norm_mps + joint.return_optimum.manoeuvre.dv_total_mps,
                                 test::closed_form_rel));
      }
    }
  }
}

TEST_CASE("the joint optimum matches an independent scan of avoidance directions", "[impulsive][restitution]") {
  // GEO with the 12-h window and LEO with the 3-h window (each return search is fast there);
  // 24 h and 1 h before TCA (the joint optimum differs most at 1 h).
  for (const auto& [regime, w] :
       {std::pair<const char*, ReturnWindow>{"geo", windows.front()}, {"leo", windows.back()}}) {
    const RegimePreset& preset = find_regime(regime);
    const CircularOrbit orbit = preset.orbit();
    const double n = orbit.mean_motion_radps();
    for (double lead_h : {24.0, 1.0}) {
      const double t = lead_h * 3600;
      const auto joint = plan_minimum_total(orbit, preset.box, t, w);
      const Matrix3d a = cw_phi_rv(n, t);
      double scan = std::numeric_limits<double>::infinity();
      std::mt19937_64 rng(7);
      std::normal_distribution<double> normal;
      // 360 in-plane directions over pi, then 360 random directions on the sphere.
      for (int k = 0; k < 720; ++k) {
        Vector3d u = k < 360 ? Vector3d(std::cos(k * constants::pi / 360), std::sin(k * constants::pi / 360), 0)
                             : Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
        double ratio = 0;
        for (int i = 0; i < 3; ++i) ratio = std::max(ratio, std::abs(a.row(i).dot(u)) / preset.box.half_size_m(i));
        const Vector3d dv = u / ratio;
        const auto r = optimise_return(orbit, cw_state_at_tca_after_impulse(n, dv, t), w);
        scan = std::min(scan, dv.norm() + r.manoeuvre.dv_total_mps);
      }
      INFO(regime << ", " << lead_h << " h: joint " << joint.dv_total_mps << ", scan " << scan);
      CHECK(joint.status == SolveStatus::ok);
      CHECK(joint.dv_total_mps <= scan * (1 + direction_scan_slack_rel));
    }
  }
}

TEST_CASE("at 1 h before TCA in GEO the joint optimum is a different, cheaper burn", "[impulsive][restitution]") {
  const RegimePreset& geo = find_regime("geo");
  const ReturnWindow w = windows.front();
  const auto alone = plan_avoidance_then_return(geo.orbit(), geo.box, 3600, w);
  const auto joint = plan_minimum_total(geo.orbit(), geo.box, 3600, w);
  INFO("alone " << alone.dv_total_mps << ", joint " << joint.dv_total_mps);
  CHECK(joint.dv_total_mps < 0.9 * alone.dv_total_mps);
  CHECK(joint.dv_avoid_norm_mps > alone.dv_avoid_norm_mps);
  CHECK((joint.dv_avoid_mps.normalized() - alone.dv_avoid_mps.normalized()).norm() > 0.1);
}

TEST_CASE("restitution input errors", "[impulsive][restitution][errors]") {
  const RegimePreset& leo = find_regime("leo");
  const CircularOrbit orbit = leo.orbit();
  const Vector6d x = cw_state_at_tca_after_impulse(orbit.mean_motion_radps(), Vector3d(0, 0.01, 0), 3600);
  // Windows: before TCA, empty, reversed, not finite.
  CHECK_THROWS_WITH(ReturnWindow::after_within(-60, 3600).validate(), Catch::Matchers::Contains("before TCA"));
  CHECK_THROWS_WITH(ReturnWindow::after_within(60, 0).validate(), Catch::Matchers::Contains("is empty"));
  CHECK_THROWS_WITH(ReturnWindow::after_within(60, -10).validate(), Catch::Matchers::Contains("is empty"));
  CHECK_THROWS_AS((ReturnWindow{0, std::nan("")}.validate()), cavoid::invalid_argument);
  CHECK_THROWS_AS(optimise_return(orbit, x, ReturnWindow::after_within(3600, 0)), cavoid::invalid_argument);
  CHECK_THROWS_AS(plan_minimum_total(orbit, leo.box, 3600, ReturnWindow::after_within(-1, 3600)),
                  cavoid::invalid_argument);
  CHECK_THROWS_AS(plan_avoidance_then_return(orbit, leo.box, -5, ReturnWindow::after_within(0, 3600)),
                  cavoid::invalid_argument);
  // Fixed return times: order, before TCA, singular transfer (whole orbit, in-plane state).
  CHECK_THROWS_AS(cw_return(orbit, x, 100, 100), cavoid::invalid_argument);
  CHECK_THROWS_AS(cw_return(orbit, x, -1, 100), cavoid::invalid_argument);
  CHECK_THROWS_WITH(cw_return(orbit, x, 100, 100 + orbit.period_s()), Catch::Matchers::Contains("singular"));
  CHECK_NOTHROW(cw_return(orbit, x, 100, 100 + 0.9 * orbit.period_s()));
  // A window too long for the grid limit.
  ReturnSearchOptions few;
  few.max_grid_intervals = 100;
  CHECK_THROWS_WITH(optimise_return(orbit, x, ReturnWindow::after_within(0, 30 * 86400.0), few),
                    Catch::Matchers::Contains("max_grid_intervals"));
  ReturnSearchOptions bad;
  bad.grid_points_per_period = 2;
  CHECK_THROWS_AS(optimise_return(orbit, x, ReturnWindow::after_within(0, 3600), bad), cavoid::invalid_argument);
}

TEST_CASE("a zero state needs no return", "[impulsive][restitution]") {
  const CircularOrbit orbit = find_regime("leo").orbit();
  const auto r = optimise_return(orbit, Vector6d::Zero(), ReturnWindow::after_within(0, 3600));
  CHECK(r.status == SolveStatus::ok);
  CHECK(r.manoeuvre.dv_total_mps == 0.0);
}

TEST_CASE("a sweep with a return window carries the plans, and optimise_total the joint burn",
          "[impulsive][restitution][sweep]") {
  const RegimePreset& geo = find_regime("geo");
  const SweepCase c{geo.name, geo.orbit(), geo.box};
  SweepSettings settings;
  settings.window = {3600.0, 2 * 3600.0};
  settings.step_s = 1800.0;
  settings.restitution = windows.front();
  std::vector<SweepRow> alone, joint;
  run_sweep(c, settings, [&](const SweepRow& row) { alone.push_back(row); });
  settings.optimise_total = true;
  run_sweep(c, settings, [&](const SweepRow& row) { joint.push_back(row); });
  REQUIRE(alone.size() == 3);
  REQUIRE(joint.size() == 3);
  for (std::size_t k = 0; k < alone.size(); ++k) {
    const RestitutionPlan direct = plan_avoidance_then_return(c.orbit, c.box, alone[k].t_before_tca_s, windows.front());
    REQUIRE(alone[k].restitution);
    CHECK(alone[k].restitution->dv_total_mps == direct.dv_total_mps);
    CHECK(alone[k].avoidance_dv_norm_mps() == alone[k].exact.dv_norm_mps);
    REQUIRE(joint[k].restitution);
    CHECK(joint[k].restitution->dv_total_mps <= alone[k].restitution->dv_total_mps);
    CHECK(joint[k].avoidance_dv_norm_mps() == joint[k].restitution->dv_avoid_norm_mps);
  }
  // 1 h before TCA the joint burn differs (see the GEO test above): the row says so.
  CHECK(joint.back().avoidance_dv_norm_mps() > joint.back().exact.dv_norm_mps);
  settings.restitution.reset();
  CHECK_THROWS_WITH(settings.validate(), Catch::Matchers::Contains("optimise_total needs a return window"));
}

TEST_CASE("return_grid_minima scores many states at once, as the closed form does one at a time",
          "[impulsive][restitution]") {
  for (const auto& preset : regime_presets()) {
    const CircularOrbit orbit = preset.orbit();
    const double n = orbit.mean_motion_radps();
    const ReturnWindow& w = windows.front();
    // Avoidance burns in several directions (with cross-track parts), one zero state.
    std::vector<Vector6d> states;
    for (const Vector3d& dv : {Vector3d(0.0, 1e-3, 0.0), Vector3d(1e-3, 0.0, 2e-3), Vector3d(-2e-3, 1e-3, -1e-3),
                               Vector3d(0.0, 0.0, 1e-3), Vector3d::Zero().eval()})
      states.push_back(cw_state_at_tca_after_impulse(n, dv, 24 * 3600.0));
    const std::vector<ReturnGridMinimum> grid = return_grid_minima(orbit, states, w);
    REQUIRE(grid.size() == states.size());
    for (std::size_t k = 0; k < states.size(); ++k) {
      INFO(preset.name << ", state " << k << ": grid " << grid[k].cost_mps << " at " << grid[k].t_1_after_tca_s << ", "
                       << grid[k].t_2_after_tca_s << " s");
      REQUIRE(std::isfinite(grid[k].cost_mps));
      // The reported times give the reported cost in closed form ...
      CHECK_THAT(cw_return(orbit, states[k], grid[k].t_1_after_tca_s, grid[k].t_2_after_tca_s).dv_total_mps,
                 Catch::Matchers::WithinRel(grid[k].cost_mps, test::closed_form_rel) ||
                     Catch::Matchers::WithinAbs(grid[k].cost_mps, 0.0));
      // ... and the refined search over the same grid cannot do worse.
      CHECK(optimise_return(orbit, states[k], w).manoeuvre.dv_total_mps <=
            grid[k].cost_mps * (1.0 + dense_grid_slack_rel));
    }
    // Alone or in company, a state gets the same grid minimum (the shared transfer maps are
    // those of the union of active planes, and every state here has an in-plane part except
    // the cross-track and zero ones).
    const std::vector<ReturnGridMinimum> first = return_grid_minima(orbit, {states[1]}, w);
    CHECK(first[0].cost_mps == grid[1].cost_mps);
  }
}
