// Timings of the impulsive planner (issue: closed form <= 100 ns/point, certified NLopt
// <= 100 us/point, default both-regime sweep with NLopt at every point <= 2 s).
// Prints medians of several repetitions; checks answers so that a fast wrong result fails.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/cavoid.hpp"

using cavoid::bench::median_seconds;
using cavoid::bench::sink;

int main() {
  using namespace cavoid;
  const SweepSettings defaults;
  const auto times = sweep_burn_times_s(defaults);
  const auto points = static_cast<double>(times.size());
  int failures = 0;

  for (const auto& preset : regime_presets()) {
    const auto orbit = preset.orbit();
    const double n = orbit.mean_motion_radps();
    const double closed = median_seconds(7, [&] {
      double acc = 0.0;
      for (double t : times) acc += box_exit_min_dv_unchecked(n, t, preset.box).dv_norm_mps;
      sink = acc;
    });
    const BoxExitCriterion criterion(preset.box);
    const CwTransitionModel model(orbit);
    const double nlopt = median_seconds(3, [&] {
      for (double t : times) {
        const auto r = solve_nlopt(model, criterion, {BurnWindow::at(t), defaults.dv_max_mps});
        const double exact = box_exit_min_dv_unchecked(n, t, preset.box).dv_norm_mps;
        if (r.status != SolveStatus::ok || std::abs(r.dv_norm_mps / exact - 1) > 1e-6) ++failures;
      }
    });
    std::printf("%s: closed form %.1f ns/point, certified NLopt %.1f us/point (%zu points)\n", preset.name.c_str(),
                closed / points * 1e9, nlopt / points * 1e6, times.size());
  }

  SweepSettings both = defaults;
  both.method = SweepMethod::both;
  const double sweep = median_seconds(3, [&] {
    std::ostringstream csv;
    write_sweep_csv_header(csv, both);
    for (const auto& preset : regime_presets()) {
      const SweepCase c{preset.name, preset.orbit(), preset.box};
      run_sweep(c, both, [&](const SweepRow& row) { write_sweep_csv_row(csv, both, row); });
    }
    sink = static_cast<double>(csv.str().size());
  });
  std::printf("default sweep, both regimes, --method both (60 s steps, CSV to memory): %.3f s wall, 1 thread\n", sweep);
  if (failures) {
    std::fprintf(stderr, "bench: %d NLopt points failed or disagreed with the closed form\n", failures);
    return 1;
  }
  return 0;
}
