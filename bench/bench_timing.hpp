#pragma once
// Timing helpers shared by the benchmark programs.
#include <algorithm>
#include <chrono>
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

/// Written to so that timed loops are not optimised away.
inline volatile double sink = 0.0;

}  // namespace cavoid::bench
