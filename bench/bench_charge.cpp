// Timings of the electrostatic planner (issue targets: plan <= 20 us, CVODE verification of
// one manoeuvre at lambda_d = 50 m <= 50 us with final position error <= 1e-9 m against a
// tighter-tolerance reference, 1000-point J1/J2 sweep <= 50 ms). Medians of repetitions;
// answers are checked so that a fast wrong result fails.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/cavoid.hpp"

using cavoid::bench::median_seconds;
using cavoid::bench::sink;

int main() {
  using namespace cavoid;
  const TwoCraftState eq65 = wang_schaub::eq65_state();
  const TwoCraftState eq67 = wang_schaub::eq67_state();
  const ChargedPair pair = wang_schaub::eq64_pair();
  const ScheduleRequest request = wang_schaub::eq64_request();  // mu_I = -0.01, periapsis, relative tolerance 1e-11
  int failures = 0;

  const int plans = 2000;
  const double plan_s = median_seconds(9, [&] {
    double acc = 0;
    for (int i = 0; i < plans; ++i) acc += plan_three_phase(eq65, pair, request).t_B_s;
    sink = acc;
  });
  const ChargeSchedule schedule = plan_three_phase(eq65, pair, request);
  if (schedule.residual_m > 1e-11 * 7.0) ++failures;
  std::printf("plan (periapsis, |g| <= 1e-11 gamma r_s, %d iterations): %.2f us\n", schedule.iterations,
              plan_s / plans * 1e6);

  SimulationOptions reference;
  reference.formulation = Formulation::cowell;
  reference.cvode.relative_tolerance = 1e-14;
  reference.cvode.absolute_tolerance = 1e-15;
  const SimulationResult truth = simulate_schedule(schedule, 50.0, reference);
  for (auto formulation : {Formulation::encke, Formulation::cowell}) {
    SimulationOptions options;
    options.formulation = formulation;
    if (formulation == Formulation::cowell) options.cvode.relative_tolerance = 1e-12;  // the baseline setting
    SimulationResult r;
    const int runs = 50;
    const double sim_s = median_seconds(7, [&] {
      for (int i = 0; i < runs; ++i) r = simulate_schedule(schedule, 50.0, options);
    });
    const double error = (r.at_E.r_m - truth.at_E.r_m).norm();
    if (formulation == Formulation::encke && error > 1e-9) ++failures;
    std::printf(
        "CVODE verification, lambda_d = 50 m, %s (rtol %g, atol %g): %.1f us, %ld steps, final position error %.2e m\n",
        formulation == Formulation::encke ? "Encke" : "Cowell", options.cvode.relative_tolerance,
        options.cvode.absolute_tolerance, sim_s / runs * 1e6, r.steps, error);
  }
  const SimulationResult ideal = simulate_schedule(schedule, constants::no_shielding);
  std::printf("CVODE verification, no shielding, Encke: %ld steps, |r_E - conic| = %.2e m\n", ideal.steps,
              (ideal.at_E.r_m - schedule.at_E.r_m).norm());

  std::size_t points = 0;
  const double sweep_s = median_seconds(7, [&] { points = sweep_mu_I(eq67, pair, request, 0, 0, 1000).size(); });
  if (points < 990) ++failures;
  std::printf("J1/J2 sweep over |mu_I| (Fig. 10 case), 1000 values (%zu feasible): %.2f ms\n", points, sweep_s * 1e3);
  if (failures) {
    std::fprintf(stderr, "bench: %d checks failed\n", failures);
    return 1;
  }
  return 0;
}
