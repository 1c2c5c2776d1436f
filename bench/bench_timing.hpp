#pragma once
// Timing helpers shared by the benchmark programs.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

namespace cavoid::bench {

/// Median wall time [s] of `repetitions` calls of f.
template <class F>
double median_seconds(int repetitions, F&& f) {
  std::vector<double> samples;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    samples.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

/// The process's CPU time [s], to the nanosecond (std::clock is to the microsecond, too
/// coarse for the microsecond-scale calls bench_quadrature times).
inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Median process CPU time [s] of `repetitions` calls of f (the machine is shared: wall time
/// under load says more about the neighbours than about the code).
template <class F>
double median_cpu_seconds(int repetitions, F&& f) {
  std::vector<double> samples;
  for (int r = 0; r < repetitions; ++r) {
    const double t0 = process_cpu_seconds();
    f();
    samples.push_back(process_cpu_seconds() - t0);
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

/// Written to so that timed loops are not optimised away.
inline volatile double sink = 0.0;

}  // namespace cavoid::bench
