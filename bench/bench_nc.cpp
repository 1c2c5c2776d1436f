// Timings and the agreement table of the 3-D collision expectation Nc3D: every CDM
// of DIR/cara-pc and DIR/alfano-2009, cavoid's nc3d() against CARA's Pc3D_Hall value (the
// repository's expected.csv and cara_pc3d_monte_carlo.csv), CPU time per conjunction, rate
// evaluations and the integration window. Prints a Markdown table; not a test.
//   cavoid-bench-nc [DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "../tests/conjunction/nc_reference_data.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/nc3d.hpp"

using namespace cavoid;

int main(int argc, char** argv) {
  const std::filesystem::path dir =
      argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path(CAVOID_CDM_DATA_DIR);
  const auto cases = test::nc_reference_cases(dir);
  std::printf(
      "| CDM | HBR [m] | CARA Nc3D | cavoid Nc3D | relative difference | window [s] | peak at [s] | rate evaluations | "
      "CPU time [ms] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> times;
  for (const auto& c : cases) {
    const Conjunction conj = read_conjunction(c.path);
    // Median of 3 for the fast ones, one run for those above a second.
    std::vector<double> samples;
    Nc3dResult r;
    for (int rep = 0; rep < 3; ++rep) {
      const std::clock_t t0 = std::clock();
      r = nc3d(conj, c.hbr_m);
      samples.push_back(1e3 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
      if (samples.back() > 1000.0) break;
    }
    std::sort(samples.begin(), samples.end());
    const double ms = samples[samples.size() / 2];
    times.push_back(ms);
    std::printf("| %s | %g | %.6e | %.6e | %+.2e | [%.4g, %.4g] | %.4g | %d | %.1f |%s\n", c.label.c_str(), c.hbr_m,
                c.nc3d, r.nc, (r.nc - c.nc3d) / c.nc3d, r.t_begin_s, r.t_end_s, r.t_peak_s, r.rate_evaluations, ms,
                r.converged() ? "" : (std::string(" ") + nc3d_status_name(r.status)).c_str());
    std::fflush(stdout);
  }
  std::sort(times.begin(), times.end());
  std::printf("\nNc3D CPU time per conjunction: median %.1f ms, fastest %.1f ms, slowest %.1f ms (%zu CDMs)\n",
              times[times.size() / 2], times.front(), times.back(), times.size());
  return 0;
}
