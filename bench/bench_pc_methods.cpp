// Timings of the collision-probability methods per conjunction: the 2-D Pc, Nc2D and
// Nc3D on the 11 real CDMs of DIR/cara-pc (CPU time, median of 3 below a second), the Monte
// Carlo's trials per second on 000038771... (one thread, a fixed number of trials), and a burn
// sized on Nc3D for 000048901... (whose 2-D Pc needs no burn). Prints Markdown; not a test.
//   cavoid-bench-pc-methods [DIR]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "../tests/conjunction/nc_reference_data.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/nc2d.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/conjunction/pc_monte_carlo.hpp"

using namespace cavoid;

namespace {

template <class F>
double cpu_ms(F&& f) {
  std::vector<double> samples;
  for (int rep = 0; rep < 3; ++rep) {
    const std::clock_t t0 = std::clock();
    f();
    samples.push_back(1e3 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
    if (samples.back() > 1000.0) break;
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir =
      argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path(CAVOID_CDM_DATA_DIR);
  const auto cases = test::nc_reference_cases(dir);
  std::printf("| CDM | Pc2D [ms] | Nc2D [ms] | Nc3D [ms] | CARA Nc2D | cavoid Nc2D | Nc2D rel. diff. |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::vector<double> t2, tn2, tn3;
  for (const auto& c : cases) {
    if (!c.has_nc2d) continue;
    const Conjunction conj = read_conjunction(c.path);
    Nc2dResult n2;
    const double a = cpu_ms([&] { (void)conjunction_pc(conj, c.hbr_m); });
    const double b = cpu_ms([&] { n2 = nc2d(conj, c.hbr_m); });
    const double d = cpu_ms([&] { (void)nc3d(conj, c.hbr_m); });
    t2.push_back(a), tn2.push_back(b), tn3.push_back(d);
    std::printf("| %s | %.3f | %.2f | %.1f | %.6e | %.6e | %+.2e |\n", c.label.c_str(), a, b, d, c.nc2d, n2.nc,
                (n2.nc - c.nc2d) / c.nc2d);
    std::fflush(stdout);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("\nmedian CPU time per conjunction: Pc2D %.3f ms, Nc2D %.2f ms, Nc3D %.1f ms\n", median(t2), median(tn2),
              median(tn3));

  {
    const Conjunction conj = read_conjunction((dir / "cara-pc" / cases.front().label).string());
    PcMonteCarloOptions o;
    o.threads = 1;
    o.relative_accuracy = 1e-9;  // run to max_trials
    o.max_trials = 1'000'000;
    const auto t0 = std::chrono::steady_clock::now();
    const PcMonteCarloResult mc = pc_monte_carlo(conj, cases.front().hbr_m, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("Monte Carlo %s: %llu trials in %.2f s wall, one thread: %.3g trials/s\n", cases.front().label.c_str(),
                static_cast<unsigned long long>(mc.trials), s, static_cast<double>(mc.trials) / s);
  }

  for (const auto& c : cases) {
    if (c.label.rfind("000048901", 0) != 0) continue;
    const Conjunction conj = read_conjunction(c.path);
    const double max_pc = 1e-6, t = 3600.0;
    const AvoidanceProblem problem(conj, c.hbr_m, AvoidanceRequirement::pc_at_most(max_pc), 1);
    for (PcMethod m : {PcMethod::pc2d, PcMethod::nc3d}) {
      PcMethodBurn b;
      const std::clock_t t0 = std::clock();
      b = plan_pc_method_burn(problem, conj, m, t, {});
      const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
      std::printf(
          "plan %s, max_pc %g, burn 1 h before TCA, object 1, --pc-method %s: %s, dv %.6g m/s (RTN %.4g %.4g %.4g), "
          "pc before %.6g after %.6g (2-D after %.3g), %d evaluations, %.1f s CPU\n",
          c.label.c_str(), max_pc, pc_method_name(m), plan_status_name(b.burn.status), b.burn.dv_norm_mps,
          b.burn.dv_rtn_mps(0), b.burn.dv_rtn_mps(1), b.burn.dv_rtn_mps(2), b.pc_before, b.pc_after, b.burn.pc_after,
          b.evaluations, s);
      std::fflush(stdout);
    }
  }
  return 0;
}
