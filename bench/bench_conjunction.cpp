// Timings of the conjunction code: 2-D Pc per conjunction, exact minimum-dv burn per burn time,
// a 72 h sweep at 60 s steps, and the NLopt path. Prints; not a test.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/exact_avoidance.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/conjunction/multi_conjunction_avoidance.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/impulsive/pc_manoeuvre.hpp"

using namespace cavoid;

namespace {
/// Median process CPU time [s] of `repetitions` calls: the machine these run on is shared, and
/// wall time under load says more about the neighbours than about the code.
template <class F>
double median_cpu_seconds(int repetitions, F&& f) {
  std::vector<double> samples;
  for (int r = 0; r < repetitions; ++r) {
    const std::clock_t t0 = std::clock();
    f();
    samples.push_back(static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

/// A LEO crossing of object 1 (circular, 7000 km, at +x along +y) with object 2 offset by
/// offset_rtn_m and its velocity turned by crossing_deg; diagonal RTN position sigmas. The
/// geometry of tests/conjunction/synthetic_conjunction.hpp.
Conjunction crossing(const Vector3d& offset_rtn_m, const Vector3d& s1, const Vector3d& s2, double crossing_deg) {
  Conjunction c;
  const double a = 7000e3, speed = std::sqrt(constants::wgs84_earth_mu_m3ps2 / a);
  c.object1.r_m = Vector3d(a, 0, 0);
  c.object1.v_mps = Vector3d(0, speed, 0);
  c.object2.r_m = c.object1.r_m + offset_rtn_m;
  const double angle = crossing_deg * constants::pi / 180.0;
  c.object2.v_mps = Vector3d(0, speed * std::cos(angle), speed * std::sin(angle));
  for (int i = 0; i < 3; ++i) {
    c.object1.covariance_rtn(i, i) = s1(i) * s1(i);
    c.object2.covariance_rtn(i, i) = s2(i) * s2(i);
    c.object1.covariance_rtn(i + 3, i + 3) = c.object2.covariance_rtn(i + 3, i + 3) = 1e-4;
  }
  return c;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : CAVOID_SHARED_CDM_DIR;
  const std::vector<std::string> names = {"000038771_conj_000030802_20201216_182131_20201215_171306.cdm",
                                          "000044628_conj_000027127_20220313_181420_20220311_225243.cdm",
                                          "000048901_conj_000048903_20211220_012535_20211215_145954.cdm",
                                          "000027424_conj_000031201_20230823_165542_20230819_215513.cdm"};
  std::printf(
      "(process CPU time, medians)\n2-D Pc (relative tolerance 1e-12 on the Gauss-Kronrod estimate), per "
      "conjunction:\n");
  for (const auto& name : names) {
    const Conjunction c = read_conjunction(dir + "/cara-pc/" + name);
    const double hbr = resolve_hard_body_radius(c).hbr_m;
    const EncounterGeometry g = encounter_geometry(c);
    const int reps = 20000;
    const double t = median_cpu_seconds(5, [&] {
      for (int i = 0; i < reps; ++i) bench::sink = bench::sink + pc_2d(g.miss_m, g.covariance_m2, hbr).pc;
    });
    const Pc2dResult r = pc_2d(g.miss_m, g.covariance_m2, hbr);
    const double t_full = median_cpu_seconds(5, [&] {
      for (int i = 0; i < 2000; ++i) bench::sink = bench::sink + conjunction_pc(c, hbr).pc.pc;
    });
    std::printf("  %.22s...  Pc %.6e  %5.2f us (%d integrand evaluations); with geometry %5.2f us\n", name.c_str(),
                r.pc, 1e6 * t / reps, r.evaluations, 1e6 * t_full / 2000);
  }

  const Conjunction c = read_conjunction(dir + "/cara-pc/" + names[0]);
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const AvoidanceProblem problem(c, hbr, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const double t_setup = median_cpu_seconds(5, [&] { ExactAvoidancePlanner p(problem); });
  const ExactAvoidancePlanner planner(problem);
  std::printf("\nexact minimum-dv burn, %s (Pc 1.56e-3 -> 1e-4):\n  boundary (once per conjunction) %.1f us\n",
              names[0].substr(0, 22).c_str(), 1e6 * t_setup);
  for (double hours : {1.0, 6.0, 24.0, 72.0}) {
    const int reps = 200;
    const double t = median_cpu_seconds(5, [&] {
      for (int i = 0; i < reps; ++i) bench::sink = bench::sink + planner.plan_at(hours * 3600 + i).dv_norm_mps;
    });
    std::printf("  t = %4.0f h: %6.1f us per burn time\n", hours, 1e6 * t / reps);
  }
  const double t_sweep = median_cpu_seconds(3, [&] {
    const ExactAvoidancePlanner p(problem);
    sweep_avoidance(p, BurnWindow{60, 72 * 3600}, 60, std::nullopt,
                    [&](const AvoidanceSweepRow& r) { bench::sink = bench::sink + r.burn.dv_norm_mps; });
  });
  std::printf("  72 h sweep at 60 s (4320 burn times, boundary included): %.3f s\n", t_sweep);
  for (double hours : {1.0, 6.0, 24.0}) {
    const int reps = 20;
    const double t = median_cpu_seconds(3, [&] {
      for (int i = 0; i < reps; ++i)
        bench::sink = bench::sink + solve_avoidance_nlopt(problem, BurnWindow::at(hours * 3600 + i)).dv_norm_mps;
    });
    std::printf("  NLopt (default 2 starts) t = %4.0f h: %7.1f us per burn time\n", hours, 1e6 * t / reps);
  }

  // Two conjunctions, one burn: the CDM above with a copy 2.5 h later whose secondary is moved
  // (no conflict: the lower bound is attained at once), and a synthetic pair whose single
  // optima conflict at 1 h (the grid search; tests/conjunction/multi_conjunction_avoidance.test.cpp).
  std::printf("\none burn for two conjunctions (MultiConjunctionPlanner), per burn time:\n");
  Conjunction later = c;
  later.object2.r_m += Vector3d(30, -20, 0);
  const AvoidanceProblem problem_later(later, hbr, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const Conjunction ca = crossing({-24.3, 0, -7.9}, {50, 286, 26}, {55, 712, 45}, 140);
  const Conjunction cb = crossing({17.6, 0, -26.0}, {28, 472, 37}, {52, 953, 48}, 139);
  const AvoidanceProblem pa(ca, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const AvoidanceProblem pb(cb, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  struct Pair {
    const char* name;
    const AvoidanceProblem *first, *second;
    double offset_s;
  };
  for (const Pair& pair : {Pair{"38771 + moved copy 2.5 h later", &problem, &problem_later, 9000.0},
                           Pair{"conflicting synthetic pair", &pa, &pb, 3456.0}}) {
    const MultiConjunctionPlanner multi({pair.first, pair.second}, {0.0, pair.offset_s});
    for (double hours : {1.0, 6.0}) {
      const MultiAvoidanceBurn probe = multi.plan_at(hours * 3600);
      const int reps = probe.certified_global ? 100 : 5;
      const double t = median_cpu_seconds(3, [&] {
        for (int i = 0; i < reps; ++i) bench::sink = bench::sink + multi.plan_at(hours * 3600 + i).dv_norm_mps;
      });
      std::printf("  %-32s t = %3.0f h: %9.1f us per burn time (%s)\n", pair.name, hours, 1e6 * t / reps,
                  probe.certified_global ? "certified: the lower bound is attained" : "conflict: grid search");
    }
  }
  return 0;
}
