// cavoid's side of bench/compare.py: runs one benchmark case on inputs shared with the
// Python peers and prints one JSON object per tool on standard output.
//   cavoid-bench-compare fixed leo|geo REPS   200 burn times in [0.25 h, 72 h]
//   cavoid-bench-compare window leo|geo REPS  burn time free in [1 h, 72 h]
//   cavoid-bench-compare charged REPS         Eq. (64)-(65), mu_I = -0.01, lambda_d = 50 m
//                                             (CVODE, then the quadrature of shielded_flight.hpp)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/cavoid.hpp"

namespace {
void print_array(const char* name, const std::vector<double>& v) {
  std::printf("\"%s\": [", name);
  for (std::size_t i = 0; i < v.size(); ++i) std::printf("%s%s", i ? ", " : "", cavoid::format_shortest(v[i]).c_str());
  std::printf("]");
}
}  // namespace
using cavoid::bench::median_seconds;
using cavoid::bench::sink;

int main(int argc, char** argv) {
  using namespace cavoid;
  if (argc < 3) {
    std::fprintf(stderr, "usage: cavoid-bench-compare fixed|window REGIME REPS | charged REPS\n");
    return 2;
  }
  const std::string mode = argv[1];
  if (mode == "charged") {
    const int reps = std::atoi(argv[2]);
    const TwoCraftState eq65 = wang_schaub::eq65_state();
    const ChargeSchedule s = plan_three_phase(eq65, wang_schaub::eq64_pair(), wang_schaub::eq64_request());
    SimulationResult r = simulate_schedule(s, 50.0);
    const int inner = 20;
    const double t = median_seconds(reps, [&] {
      for (int i = 0; i < inner; ++i) r = simulate_schedule(s, 50.0);
    });
    std::printf("{\"tool\": \"cavoid-cvode\", \"s_per_item\": %s, ", format_shortest(t / inner).c_str());
    print_array("r_A", {s.at_A.r_m(0), s.at_A.r_m(1), s.at_A.r_m(2)});
    std::printf(", ");
    print_array("v_A", {s.at_A.v_mps(0), s.at_A.v_mps(1), s.at_A.v_mps(2)});
    std::printf(", ");
    print_array("mu", {s.mu_I_m3ps2, s.mu_II_m3ps2, s.mu_III_m3ps2});
    std::printf(", ");
    print_array("durations", {s.t_B_s, s.t_II_s, s.t_III_s});
    std::printf(", ");
    print_array("r_E", {r.at_E.r_m(0), r.at_E.r_m(1), r.at_E.r_m(2)});
    std::printf(", \"steps\": %ld}\n", r.steps);
    // The same schedule by quadrature: no ODE.
    ShieldedFlight q = fly_schedule_shielded(s, 50.0);
    const int q_inner = 2000;
    const double tq = median_seconds(reps, [&] {
      for (int i = 0; i < q_inner; ++i) q = fly_schedule_shielded(s, 50.0);
    });
    std::printf("{\"tool\": \"cavoid-quadrature\", \"s_per_item\": %s, ", format_shortest(tq / q_inner).c_str());
    print_array("r_E", {q.at_E.r_m(0), q.at_E.r_m(1), q.at_E.r_m(2)});
    std::printf("}\n");
    return 0;
  }
  if (argc < 4) return 2;
  const RegimePreset& preset = find_regime(argv[2]);
  const int reps = std::atoi(argv[3]);
  const auto orbit = preset.orbit();
  const double n = orbit.mean_motion_radps();
  const BoxExitCriterion criterion(preset.box);
  const CwTransitionModel model(orbit);
  if (mode == "fixed") {
    std::vector<double> times;
    for (int i = 0; i < 200; ++i) times.push_back((0.25 + (72.0 - 0.25) * i / 199.0) * 3600.0);
    std::vector<double> exact(times.size()), solved(times.size()), ok(times.size());
    const int inner = 1000;
    const double t_closed = median_seconds(reps, [&] {
      double acc = 0;
      for (int k = 0; k < inner; ++k)
        for (double t : times) acc += box_exit_min_dv_unchecked(n, t, preset.box).dv_norm_mps;
      sink = acc;
    });
    for (std::size_t i = 0; i < times.size(); ++i)
      exact[i] = box_exit_min_dv_unchecked(n, times[i], preset.box).dv_norm_mps;
    const double t_nlopt = median_seconds(reps, [&] {
      for (std::size_t i = 0; i < times.size(); ++i) {
        const auto r = solve_nlopt(model, criterion, {BurnWindow::at(times[i])});
        solved[i] = r.dv_norm_mps;
        ok[i] = r.status == SolveStatus::ok ? 1.0 : 0.0;
      }
    });
    const double points = static_cast<double>(times.size());
    std::printf("{\"tool\": \"cavoid-closed\", \"s_per_item\": %s, ",
                format_shortest(t_closed / (inner * points)).c_str());
    print_array("dv", exact);
    std::printf("}\n{\"tool\": \"cavoid-nlopt\", \"s_per_item\": %s, ", format_shortest(t_nlopt / points).c_str());
    print_array("dv", solved);
    std::printf(", ");
    print_array("ok", ok);
    std::printf("}\n");
    return 0;
  }
  if (mode == "window") {
    BoxExitWindowOptimum exact{};
    NloptResult solved;
    const double t_closed = median_seconds(reps, [&] {
      exact = box_exit_window_optimum(orbit, {3600.0, 72 * 3600.0}, preset.box);
    });
    const double t_nlopt = median_seconds(reps, [&] {
      solved = solve_nlopt(model, criterion, {{3600.0, 72 * 3600.0}});
    });
    std::printf("{\"tool\": \"cavoid-closed\", \"s_per_item\": %s, \"dv\": [%s], \"t\": [%s]}\n",
                format_shortest(t_closed).c_str(), format_shortest(exact.manoeuvre.dv_norm_mps).c_str(),
                format_shortest(exact.t_before_tca_s).c_str());
    std::printf("{\"tool\": \"cavoid-nlopt\", \"s_per_item\": %s, \"dv\": [%s], \"t\": [%s], \"ok\": [%d]}\n",
                format_shortest(t_nlopt).c_str(), format_shortest(solved.dv_norm_mps).c_str(),
                format_shortest(solved.t_before_tca_s).c_str(), solved.status == SolveStatus::ok ? 1 : 0);
    return 0;
  }
  std::fprintf(stderr, "unknown mode '%s'\n", mode.c_str());
  return 2;
}
