// Timings of the exact (quadrature) flight of a three-phase charge schedule under Debye
// shielding (target: the whole manoeuvre <= 5 us at lambda_d = 50 m, the paper's
// Eq. (64)-(65) case with the default cavoid-charge plan inputs), beside the CVODE flight of
// the same schedule. Medians of repetitions, wall-clock and process CPU time (the CPU time
// is the figure to read on a loaded machine); answers are checked against a tight CVODE
// reference so that a fast wrong result fails.
#include <cstdio>
#include <sstream>

#include "bench_timing.hpp"
#include "cavoid/cavoid.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"
#include "cavoid/io/charge_csv.hpp"

using cavoid::bench::median_cpu_seconds;
using cavoid::bench::median_seconds;
using cavoid::bench::sink;

int main() {
  using namespace cavoid;
  const TwoCraftState eq65{Vector3d::Zero(), Vector3d::Zero(), Vector3d(-16, 3, 0), Vector3d(0.02, 0, 0)};
  const ChargedPair pair{50, 50};
  int failures = 0;
  for (auto branch : {ScheduleBranch::periapsis, ScheduleBranch::apoapsis, ScheduleBranch::circular}) {
    ScheduleRequest request;  // mu_I = -0.01, r_o = 15 m, r_s = 7 m, gamma = 1: cavoid-charge plan's defaults
    request.branch = branch;
    const ChargeSchedule schedule = plan_three_phase(eq65, pair, request);
    for (double debye : {50.0, constants::no_shielding}) {
      SimulationOptions reference;
      reference.formulation = Formulation::cowell;
      reference.cvode.relative_tolerance = 1e-14;
      reference.cvode.absolute_tolerance = 1e-16;
      const SimulationResult truth = simulate_schedule(schedule, debye, reference);
      ShieldedFlight q = fly_schedule_shielded(schedule, debye);
      const int runs = 2000;
      auto fly = [&] {
        double acc = 0;
        for (int i = 0; i < runs; ++i) {
          q = fly_schedule_shielded(schedule, debye);
          acc += q.r_min_m;
        }
        sink = acc;
      };
      const double wall = median_seconds(9, fly) / runs, cpu = median_cpu_seconds(9, fly) / runs;
      SimulationResult cvode;
      const int cvode_runs = 20;
      const double cvode_cpu = median_cpu_seconds(5,
                                                  [&] {
                                                    for (int i = 0; i < cvode_runs; ++i)
                                                      cvode = simulate_schedule(schedule, debye);
                                                  }) /
                               cvode_runs;
      const double error = (q.at_E.r_m - truth.at_E.r_m).norm();
      const double conic_error = (q.at_E.r_m - schedule.at_E.r_m).norm();
      char conic[64] = "";
      if (std::isinf(debye)) std::snprintf(conic, sizeof conic, ", |r_E - conic| = %.2e m", conic_error);
      const int evaluations = q.phases[0].evaluations + q.phases[1].evaluations + q.phases[2].evaluations;
      if (debye == 50.0 && branch == ScheduleBranch::periapsis && error > 1e-9) ++failures;
      std::printf(
          "quadrature flight, %s branch, lambda_d = %g m: %.2f us CPU (%.2f us wall), %d integrand evaluations, "
          "phase methods %s/%s/%s; |r_E - CVODE rtol 1e-14| = %.2e m%s; CVODE (Encke, default) %.1f us CPU\n",
          branch_name(branch), debye, cpu * 1e6, wall * 1e6, evaluations, phase_method_name(q.phases[0].method),
          phase_method_name(q.phases[1].method), phase_method_name(q.phases[2].method), error, conic, cvode_cpu * 1e6);
    }
  }
  // Debye compensation (issue target <= 0.2 ms) through the quadrature and through CVODE.
  const ChargeSchedule ideal = plan_three_phase(eq65, pair, ScheduleRequest{});
  for (auto integrator : {FlightIntegrator::quadrature, FlightIntegrator::cvode}) {
    CompensationOptions options;
    options.integrator = integrator;
    CompensatedSchedule c;
    const int runs = integrator == FlightIntegrator::quadrature ? 200 : 3;
    const double cpu = median_cpu_seconds(5,
                                          [&] {
                                            for (int i = 0; i < runs; ++i)
                                              c = compensate_debye(ideal, pair, 15.0, 7.0, 50.0, options);
                                          }) /
                       runs;
    if (!c.converged) ++failures;
    std::printf("Debye compensation at 50 m through %s: %.1f us CPU, %d Gauss-Newton iterations, r_min %.12f m\n",
                flight_integrator_name(integrator), cpu * 1e6, c.iterations, c.check.r_min_m);
  }
  // A 10 000-point Debye sweep (issue target <= 0.1 s as a whole process; here the library
  // part, rows formatted to a discarded stream).
  {
    std::ostringstream discard;
    const DebyeSweepGrid grid{5.0, 5000.0, 10000, true};
    const double cpu = median_cpu_seconds(3, [&] {
      discard.str("");
      CsvWriter csv(discard);
      write_debye_sweep_header(csv, false);
      sweep_debye_length(ideal, pair, 15.0, 7.0, grid, {},
                         [&](const DebyeSweepPoint& p) { write_debye_sweep_row(csv, p); });
    });
    std::printf("Debye sweep, 10000 log-spaced lengths in [5 m, 5 km], CSV rows: %.1f ms CPU\n", cpu * 1e3);
  }
  // The robust plan over [30 m, inf] (issue target <= 20 ms).
  {
    RobustDebyeRequest request;
    request.from_m = 30.0;
    RobustSchedule r;
    const double cpu = median_cpu_seconds(5, [&] { r = plan_debye_robust(ideal, pair, 15.0, 7.0, request); });
    if (!(r.worst.r_min_m >= 7.0 * (1 - 1e-9))) ++failures;
    std::printf(
        "robust plan over [30 m, inf]: %.2f ms CPU, design lambda_c %.6g m, worst at %.6g m (r_min %.12f m, "
        "%d flights), extra J2 %.4g uC^2\n",
        cpu * 1e3, r.design_debye_m, r.worst.debye_m, r.worst.r_min_m, r.worst.flights, r.extra_J2_c2 * 1e12);
  }
  if (failures) {
    std::fprintf(stderr, "bench: %d checks failed\n", failures);
    return 1;
  }
  return 0;
}
