// Monte Carlo Pc (conjunction/pc_monte_carlo.hpp): the validation table on CARA's 11 real CDMs
// and Alfano's 11 cases against CARA's own Monte Carlo intervals, and the trials/s/core line.
// Prints; not a test (the low-Pc cases need 1e9+ trials).
//   cavoid-bench-pc-monte-carlo [--accuracy A] [--threads T] [--max-trials N] [--only SUBSTRING]
//                               [--no-rejection] [--segment-window] [DIR]
// The window is the library's default, Nc3D's integration window (PcMonteCarloOptions::nc3d_window);
// --segment-window: the nominal encounter segment instead (nc3d_window = false). --nc3d-window
// (the default now) is accepted and does nothing. The time column includes the nc3d() call.
//   cavoid-bench-pc-monte-carlo --usage [DIR]     cost of the usage checks and the dilution analysis
// DIR defaults to the repository's data/cdm. Columns: case, HBR, cavoid's estimate and 95 %
// interval, CARA's value and interval, whether the intervals overlap, trials, hits, the share of
// trials sent to the exact two-body step, wall time and trials per second per thread.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/pc_dilution.hpp"
#include "cavoid/conjunction/pc_monte_carlo.hpp"
#include "cavoid/conjunction/pc_usage.hpp"

using namespace cavoid;

namespace {

struct Case {
  std::string name, path;
  double hbr_m, cara_pc, cara_lo, cara_hi;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

std::vector<Case> load_cases(const std::string& dir) {
  std::vector<Case> cases;
  std::ifstream cara(dir + "/cara-pc/expected.csv");
  std::string line;
  std::getline(cara, line);
  while (std::getline(cara, line)) {
    const auto c = split(line);
    if (c.size() < 11) continue;
    cases.push_back({c[0].substr(0, 25), dir + "/cara-pc/" + c[0], std::stod(c[1]), std::stod(c[8]), std::stod(c[9]),
                     std::stod(c[10])});
  }
  std::ifstream alfano(dir + "/alfano-2009/cara_pc3d_monte_carlo.csv");
  std::getline(alfano, line);
  while (std::getline(alfano, line)) {
    const auto c = split(line);
    if (c.size() < 10) continue;
    const int k = std::stoi(c[0]);
    if (k > 11) continue;  // case 12 has no CDM
    char file[64];
    std::snprintf(file, sizeof file, "AlfanoTestCase%02d.cdm", k);
    cases.push_back({std::string("Alfano ") + c[0], dir + "/alfano-2009/" + file, std::stod(c[1]), std::stod(c[7]),
                     std::stod(c[8]), std::stod(c[9])});
  }
  return cases;
}

}  // namespace

int main(int argc, char** argv) {
  PcMonteCarloOptions options;
  std::string dir = CAVOID_CDM_DATA_DIR, only;
  bool usage_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--accuracy" && i + 1 < argc) {
      options.relative_accuracy = std::atof(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      options.threads = static_cast<unsigned>(std::atoi(argv[++i]));
    } else if (a == "--max-trials" && i + 1 < argc) {
      options.max_trials = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--usage") {
      usage_only = true;
    } else if (a == "--no-rejection") {
      options.rejection_test = false;
    } else if (a == "--segment-window") {
      options.nc3d_window = false;
    } else if (a == "--nc3d-window") {
      options.nc3d_window = true;
    } else if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else {
      dir = a;
    }
  }
  if (usage_only) {
    // Cost of the usage checks and of the dilution analysis per conjunction (median of 21 runs).
    std::printf("| case | pc_2d_usage [ms] | pc_dilution [ms] |\n|---|---|---|\n");
    for (const Case& k : load_cases(dir)) {
      const Conjunction c = read_conjunction(k.path);
      auto median_ms = [](auto&& f) {
        std::vector<double> t;
        for (int r = 0; r < 21; ++r) {
          const auto t0 = std::chrono::steady_clock::now();
          f();
          t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(t.begin(), t.end());
        return t[10];
      };
      const double u = median_ms([&] { (void)pc_2d_usage(c, k.hbr_m); });
      const double d = median_ms([&] { (void)pc_dilution(c, k.hbr_m); });
      std::printf("| %s | %.3f | %.3f |\n", k.name.c_str(), u, d);
    }
    return 0;
  }
  std::printf(
      "| case | HBR [m] | cavoid Pc_MC | cavoid 95 %% interval | CARA Pc_MC | CARA 95 %% interval | overlap | "
      "trials | hits | exact share | time [s] | trials/s/thread | window [s] "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& k : load_cases(dir)) {
    if (!only.empty() && k.name.find(only) == std::string::npos) continue;
    const Conjunction c = read_conjunction(k.path);
    PcMonteCarloOptions o = options;
    const auto t0 = std::chrono::steady_clock::now();
    const PcMonteCarloResult r = pc_monte_carlo(c, k.hbr_m, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool overlap = r.lower95 <= k.cara_hi && k.cara_lo <= r.upper95;
    std::printf(
        "| %s | %g | %.4e | [%.4e, %.4e] | %.4e | [%.4e, %.4e] | %s | %llu | %llu | %.2e | %.2f | %.3g | [%.1f, %.1f] "
        "|\n",
        k.name.c_str(), k.hbr_m, r.pc, r.lower95, r.upper95, k.cara_pc, k.cara_lo, k.cara_hi, overlap ? "yes" : "NO",
        static_cast<unsigned long long>(r.trials), static_cast<unsigned long long>(r.hits),
        static_cast<double>(r.exact_trials) / static_cast<double>(r.trials), seconds,
        static_cast<double>(r.trials) / seconds / r.threads, r.window_start_s, r.window_end_s);
    std::fflush(stdout);
  }
  return 0;
}
