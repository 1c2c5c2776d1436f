// Timings of restitution (targets: a two-impulse return <= 1 us; the optimum return over
// the windows <= 1 ms per lead time). Also times the joint avoidance + return optimum,
// which has no target, for the box (memo) and the Pc criterion (a cara-pc CDM). Prints
// medians; checks answers so that a fast wrong result fails.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/cavoid.hpp"

using cavoid::bench::median_seconds;
using cavoid::bench::sink;

namespace {

/// The Pc criterion (1e-4) of a real CDM: avoidance-only + return and the joint optimum per
/// lead time. Returns the number of failed checks; skips without the shared data.
int bench_pc(const std::string& cdm_dir) {
  using namespace cavoid;
  const std::string path = cdm_dir + "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
  if (!std::filesystem::exists(path)) {
    std::printf("pc: %s not found, skipped\n", path.c_str());
    return 0;
  }
  const Conjunction c = read_conjunction(path);
  const AvoidanceProblem problem(c, resolve_hard_body_radius(c, std::nullopt).hbr_m,
                                 AvoidanceRequirement::pc_at_most(1e-4), 1);
  const ExactAvoidancePlanner planner(problem);
  const ReturnWindow w = ReturnWindow::after_within(0.5 * 3600, 12 * 3600.0);
  int failures = 0;
  for (double lead_h : {72.0, 24.0, 6.0, 1.0}) {
    const double t = lead_h * 3600.0;
    PcRestitutionPlan alone, joint;
    const double t_alone = median_seconds(5, [&] { alone = plan_pc_avoidance_then_return(planner, t, w); });
    const double t_joint = median_seconds(3, [&] { joint = plan_pc_minimum_total(planner, t, w); });
    if (alone.status != SolveStatus::ok || joint.status != SolveStatus::ok || joint.dv_total_mps > alone.dv_total_mps ||
        !(joint.burn.pc_after <= 1e-4))
      ++failures;
    std::printf(
        "pc (cara-pc 38771/30802, Pc <= 1e-4): lead %4.0f h, return window [0.5, 12.5] h: burn + optimum return %.2f "
        "ms; joint optimum %.0f ms (%ld boundary candidates), total %.4f -> %.4f mm/s\n",
        lead_h, t_alone * 1e3, t_joint * 1e3, joint.grid_candidates, alone.dv_total_mps * 1e3,
        joint.dv_total_mps * 1e3);
  }
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cavoid;
  const std::vector<double> lead_times_h{72.0, 24.0, 6.0, 1.0};
  const std::vector<ReturnWindow> windows{ReturnWindow::after_within(0.5 * 3600, 12 * 3600.0),
                                          ReturnWindow::after_within(1 * 3600, 24 * 3600.0)};
  int failures = 0;
  for (const auto& preset : regime_presets()) {
    const CircularOrbit orbit = preset.orbit();
    const double n = orbit.mean_motion_radps();
    const auto m = box_exit_min_dv(orbit, 24 * 3600.0, preset.box);
    const Vector6d x_tca = cw_state_at_tca_after_impulse(n, m.dv_mps, 24 * 3600.0);
    // Fixed-time return: 1000 returns over transfers of 0.3 to 0.9 orbits.
    const int returns = 1000;
    std::vector<Vector6d> starts;
    for (int k = 0; k < returns; ++k) starts.push_back(cw_propagate(x_tca, n, 600.0 * k));
    const double t_return = median_seconds(21, [&] {
      double acc = 0.0;
      for (int k = 0; k < returns; ++k) {
        const double transfer = orbit.period_s() * (0.3 + 0.6 * k / returns);
        acc += cw_rendezvous_unchecked(n, starts[k], transfer).dv_1_mps(1);
      }
      sink = acc;
    });
    std::printf("%s: two-impulse return (closed form) %.1f ns\n", preset.name.c_str(), t_return / returns * 1e9);
    for (const auto& w : windows) {
      for (double lead_h : lead_times_h) {
        const double t = lead_h * 3600.0;
        RestitutionPlan plan;
        const double t_alone = median_seconds(5, [&] { plan = plan_avoidance_then_return(orbit, preset.box, t, w); });
        RestitutionPlan joint;
        const double t_joint = median_seconds(3, [&] { joint = plan_minimum_total(orbit, preset.box, t, w); });
        if (plan.status != SolveStatus::ok || joint.status != SolveStatus::ok || joint.dv_total_mps > plan.dv_total_mps)
          ++failures;
        std::printf(
            "%s: lead %4.0f h, return window [%4.1f, %4.1f] h: optimum return %.3f ms (%d grid intervals, %ld + %ld "
            "evaluations); joint optimum %.1f ms\n",
            preset.name.c_str(), lead_h, w.start_after_tca_s / 3600, w.end_after_tca_s / 3600, t_alone * 1e3,
            plan.return_optimum.grid_intervals, plan.return_optimum.grid_evaluations,
            plan.return_optimum.refinement_evaluations, t_joint * 1e3);
      }
    }
  }
  failures += bench_pc(argc > 1 ? argv[1] : CAVOID_CDM_DATA_DIR);
  if (failures) {
    std::fprintf(stderr, "bench: %d plans not ok or joint dearer than avoidance-only\n", failures);
    return 1;
  }
  return 0;
}
