#include "cavoid/avoidance/nlopt_planner.hpp"

#include <catch2/catch.hpp>

#include "cavoid/avoidance/box_exit_criterion.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/avoidance/sweep.hpp"
#include "cavoid/relative/cw.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinRel;

namespace {
/// The planner's own feasibility tolerance (NloptOptions::constraint_tolerance, g relative
/// to the box size): the returned impulse must leave the box to within it.
constexpr double planner_feasibility_rel = 1e-9;
}  // namespace

TEST_CASE("NLopt matches the closed form at every point of the default sweeps - with zero failures", "[nlopt][sweep]") {
  const SweepSettings defaults;  // 72 h to 3 min before TCA in 60 s steps: cavoid-sweep's defaults
  for (const auto& preset : regime_presets()) {
    const auto orbit = preset.orbit();
    const double n = orbit.mean_motion_radps();
    const BoxExitCriterion criterion(preset.box);
    const CwTransitionModel model(orbit);
    int not_ok = 0, wrong = 0, infeasible = 0;
    long failed_starts = 0;
    double worst_gap = 0.0;
    const auto times = sweep_burn_times_s(defaults);
    for (double t : times) {
      const auto exact = box_exit_min_dv_unchecked(n, t, preset.box);
      const auto solved = solve_nlopt(model, criterion, {BurnWindow::at(t), defaults.dv_max_mps}, defaults.nlopt);
      failed_starts += solved.failed_starts;
      if (solved.status != SolveStatus::ok) {
        ++not_ok;
        UNSCOPED_INFO(preset.name << " t = " << t << ": " << solved.message);
        continue;
      }
      const double gap = std::abs(solved.dv_norm_mps / exact.dv_norm_mps - 1.0);
      worst_gap = std::max(worst_gap, gap);
      if (gap > test::nlopt_vs_exact_rel) ++wrong;
      // Independent check of the returned manoeuvre: propagate it and test the box.
      if (!preset.box.is_outside(cw_phi_rv(n, t) * solved.dv_mps, planner_feasibility_rel)) ++infeasible;
    }
    INFO(preset.name << ": " << times.size() << " points, worst gap " << worst_gap << ", starts not certified "
                     << failed_starts);
    CHECK(times.size() == 4318);
    CHECK(not_ok == 0);
    CHECK(wrong == 0);
    CHECK(infeasible == 0);
  }
}

TEST_CASE("NLopt with a free burn time finds the exact window optimum", "[nlopt][window]") {
  struct Window {
    double lo_h, hi_h;
  };
  for (const auto& preset : regime_presets()) {
    const auto orbit = preset.orbit();
    const BoxExitCriterion criterion(preset.box);
    for (Window w : {Window{1, 72}, Window{0.05, 6}, Window{0.25, 2}, Window{10, 11}}) {
      const BurnWindow window{w.lo_h * 3600, w.hi_h * 3600};
      const auto exact = box_exit_window_optimum(orbit, window, preset.box);
      const auto solved = solve_nlopt(orbit, criterion, {window});
      INFO(preset.name << " window [" << w.lo_h << ", " << w.hi_h << "] h: exact " << exact.manoeuvre.dv_norm_mps
                       << " at " << exact.t_before_tca_s << " s; nlopt " << solved.dv_norm_mps << " at "
                       << solved.t_before_tca_s << " s: " << solved.message);
      REQUIRE(solved.status == SolveStatus::ok);
      CHECK_THAT(solved.dv_norm_mps, WithinRel(exact.manoeuvre.dv_norm_mps, test::nlopt_vs_exact_rel));
      CHECK(solved.t_before_tca_s >= w.lo_h * 3600);
      CHECK(solved.t_before_tca_s <= w.hi_h * 3600);
    }
  }
}

TEST_CASE("an unreachable box is reported as a failure - not as an answer", "[nlopt][errors]") {
  const auto geo = memo_orbit_from_altitude(35786e3);
  const ProximityBox box{Vector3d(10e3, 10e3, 10e3)};
  const BoxExitCriterion criterion(box);
  const double t = 180.0;  // exact answer ~55 m/s
  const auto solved = solve_nlopt(geo, criterion, {BurnWindow::at(t), 1.0});
  CHECK(solved.status == SolveStatus::failed);
  CHECK(solved.proven_unreachable());  // decided exactly: a valid problem without a solution
  CHECK(std::isnan(solved.dv_norm_mps));
  CHECK_THAT(solved.message, Catch::Matchers::Contains("dv_max"));
}

TEST_CASE("the multistart is deterministic for a given seed", "[nlopt]") {
  const auto leo = memo_orbit_from_altitude(800e3);
  const BoxExitCriterion criterion(ProximityBox{Vector3d(200, 1000, 1000)});
  const ImpulsiveProblem problem{{3600.0, 7200.0}};
  const auto a = solve_nlopt(leo, criterion, problem), b = solve_nlopt(leo, criterion, problem);
  CHECK(a.dv_mps == b.dv_mps);
  CHECK(a.t_before_tca_s == b.t_before_tca_s);
  CHECK(a.evaluations == b.evaluations);
}

TEST_CASE("solve_nlopt rejects bad problems - naming the value", "[nlopt][errors]") {
  using Catch::Matchers::Contains;
  const auto leo = memo_orbit_from_altitude(800e3);
  const BoxExitCriterion criterion(ProximityBox{Vector3d(200, 1000, 1000)});
  CHECK_THROWS_WITH(solve_nlopt(leo, criterion, {{7200, 3600}}), Contains("t_min_before_tca_s = 7200"));
  CHECK_THROWS_WITH(solve_nlopt(leo, criterion, {BurnWindow::at(60), -1.0}), Contains("dv_max_mps = -1"));
  CHECK_THROWS_WITH(solve_nlopt(leo, criterion, {{std::nan(""), 60}}), Contains("t_min_before_tca_s = nan"));
  NloptOptions zero_starts;
  zero_starts.starts_per_branch = 0;
  CHECK_THROWS_WITH(solve_nlopt(leo, criterion, {BurnWindow::at(60)}, zero_starts), Contains("starts_per_branch = 0"));
  CHECK_THROWS_WITH(solve_nlopt(CircularOrbit{-7e6}, criterion, {BurnWindow::at(60)}),
                    Contains("semi_major_axis_m = -7e+06"));
}

TEST_CASE("a local solve stopped early is rejected by the certificate", "[nlopt][certificate]") {
  // One evaluation per start: SLSQP returns MAXEVAL_REACHED (a "success" code) at its start.
  const auto leo = memo_orbit_from_altitude(800e3);
  const BoxExitCriterion criterion(ProximityBox{Vector3d(200, 1000, 1000)});
  NloptOptions one_evaluation;
  one_evaluation.max_evaluations_per_start = 1;
  const auto solved = solve_nlopt(leo, criterion, {BurnWindow::at(7200)}, one_evaluation);
  CHECK(solved.status != SolveStatus::ok);
  CHECK_FALSE(solved.proven_unreachable());  // an optimiser failure, not a proof
  CHECK(solved.failed_starts == solved.starts);
}

namespace {
/// The box, except that the +radial face reports a wrong (zero) gradient, so no local
/// solve on it can be certified although the other faces solve normally.
class BrokenRadialFace final : public TcaCriterion {
 public:
  explicit BrokenRadialFace(const ProximityBox& box) : box_(box) {}
  std::string name() const override { return "broken"; }
  std::size_t branch_count() const override { return box_.branch_count(); }
  std::string branch_label(std::size_t k) const override { return box_.branch_label(k); }
  double branch_constraint(std::size_t k, const Vector3d& r, Vector3d* grad) const override {
    const double g = box_.branch_constraint(k, r, grad);
    if (k == 0 && grad) grad->setZero();
    return g;
  }

 private:
  BoxExitCriterion box_;
};
}  // namespace

TEST_CASE("an uncertifiable branch makes the whole answer uncertified", "[nlopt][certificate]") {
  const auto leo = memo_orbit_from_altitude(800e3);
  const BrokenRadialFace criterion(ProximityBox{Vector3d(200, 1000, 1000)});
  const auto solved = solve_nlopt(leo, criterion, {BurnWindow::at(7200)});
  CHECK(solved.status == SolveStatus::uncertified);
  CHECK_THAT(solved.message, Catch::Matchers::Contains("+radial"));
}
