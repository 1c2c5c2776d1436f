// Timings of the conjunction code: 2-D Pc per conjunction, exact minimum-dv
// burn per burn time, a 72 h sweep at 60 s steps, and the NLopt path. Prints; not a test.
//   cavoid-bench-conjunction [DIR]                 human-readable summary (four CDMs)
//   cavoid-bench-conjunction --json [--quick] [DIR]
//       one JSON object per line for bench/compare.py, bench/orekit_pc.py and
//       bench/scipy_min_dv.py: every CDM of DIR/cara-pc and DIR/alfano-2009 with its
//       encounter-plane inputs (miss vector and sigmas in the covariance eigenframe, the
//       inputs Orekit's 2-D methods take) and cavoid's Pc and time per call; then, for the
//       planning CDM, A(t), m0, covariance, HBR and cavoid's exact and NLopt burns with times.
// Times are medians of process CPU time (the machine is shared: wall time under load says more
// about the neighbours than about the code).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/avoidance/pc_manoeuvre.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/io/csv_writer.hpp"

using namespace cavoid;
using cavoid::bench::median_cpu_seconds;

namespace {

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

/// CPU seconds per call of f: the number of calls per sample is doubled until a sample takes
/// `sample_s` (std::clock ticks are coarse), then the median of `repetitions` samples.
template <class F>
double cpu_seconds_per_call(int repetitions, double sample_s, F&& f) {
  long calls = 1;
  for (;;) {
    const std::clock_t t0 = std::clock();
    for (long i = 0; i < calls; ++i) f(i);
    if (static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC >= sample_s || calls >= (1L << 30)) break;
    calls *= 2;
  }
  return median_cpu_seconds(repetitions,
                            [&] {
                              for (long i = 0; i < calls; ++i) f(i);
                            }) /
         static_cast<double>(calls);
}

std::string num(double v) { return std::isfinite(v) ? format_shortest(v) : "null"; }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string vec(const Vector2d& v) { return "[" + num(v(0)) + ", " + num(v(1)) + "]"; }
std::string vec(const Vector3d& v) { return "[" + num(v(0)) + ", " + num(v(1)) + ", " + num(v(2)) + "]"; }
std::string mat(const Matrix2d& m) {
  return "[" + vec(Vector2d(m.row(0).transpose())) + ", " + vec(Vector2d(m.row(1).transpose())) + "]";
}
std::string mat(const Matrix23d& m) {
  return "[" + vec(Vector3d(m.row(0).transpose())) + ", " + vec(Vector3d(m.row(1).transpose())) + "]";
}

const char* const plan_cdm = "000038771_conj_000030802_20201216_182131_20201215_171306.cdm";

/// HBR [m] of the Alfano (2009) cases (alfano-2009/README.md: not a CDM field).
const double alfano_hbr_m[11] = {15, 4, 15, 15, 10, 10, 10, 4, 6, 6, 4};

struct Case {
  std::string set, file;
  double hbr_m;
};

std::vector<Case> all_cases(const std::string& dir) {
  std::vector<Case> cases;
  for (const char* f : {"000020580_conj_000002017_20230613_001923_20230608_063715.cdm",
                        "000027424_conj_000031201_20230823_165542_20230819_215513.cdm",
                        "000028654_conj_000042397_20230830_144301_20230828_004035.cdm",
                        "000030580_conj_000019175_20230302_224136_20230224_154111.cdm",
                        "000032060_conj_000053480_20220918_094157_20220916_064125.cdm",
                        "000038771_conj_000030802_20201216_182131_20201215_171306.cdm",
                        "000040376_conj_000054517_20230606_101715_20230531_221558.cdm",
                        "000043613_conj_000049557_20221119_064308_20221115_150510.cdm",
                        "000043613_conj_000051228_20220215_122556_20220209_225622.cdm",
                        "000044628_conj_000027127_20220313_181420_20220311_225243.cdm",
                        "000048901_conj_000048903_20211220_012535_20211215_145954.cdm"}) {
    const Conjunction c = read_conjunction(dir + "/cara-pc/" + f);
    cases.push_back({"cara-pc", f, resolve_hard_body_radius(c).hbr_m});
  }
  for (int i = 0; i < 11; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "AlfanoTestCase%02d.cdm", i + 1);
    cases.push_back({"alfano-2009", name, alfano_hbr_m[i]});
  }
  return cases;
}

int run_json(const std::string& dir, bool quick) {
  const int reps = quick ? 3 : 7;
  const double sample_s = quick ? 0.01 : 0.03;
  Pc2dOptions at_1e10;
  at_1e10.relative_tolerance = 1e-10;
  for (const Case& k : all_cases(dir)) {
    const Conjunction c = read_conjunction(dir + "/" + k.set + "/" + k.file);
    const EncounterGeometry g = encounter_geometry(c);
    const Pc2dResult r = pc_2d(g.miss_m, g.covariance_m2, k.hbr_m);
    const Pc2dResult r10 = pc_2d(g.miss_m, g.covariance_m2, k.hbr_m, at_1e10);
    const Pc2dKernel kernel(g.covariance_m2, k.hbr_m);
    const Vector2d miss_eigen = kernel.axes().transpose() * g.miss_m;
    const double t = cpu_seconds_per_call(
        reps, sample_s, [&](long) { bench::sink = bench::sink + pc_2d(g.miss_m, g.covariance_m2, k.hbr_m).pc; });
    const double t10 = cpu_seconds_per_call(reps, sample_s, [&](long) {
      bench::sink = bench::sink + pc_2d(g.miss_m, g.covariance_m2, k.hbr_m, at_1e10).pc;
    });
    const double t_full = cpu_seconds_per_call(
        reps, sample_s, [&](long) { bench::sink = bench::sink + conjunction_pc(c, k.hbr_m).pc.pc; });
    std::printf(
        "{\"kind\": \"pc\", \"set\": %s, \"file\": %s, \"hbr_m\": %s, \"miss_m\": %s, \"covariance_m2\": %s, "
        "\"sigma_m\": %s, \"miss_eigen_m\": %s, \"relative_speed_mps\": %s, \"pc\": %s, \"log_pc\": %s, "
        "\"converged\": %s, \"relative_error_estimate\": %s, \"evaluations\": %d, \"remediated\": %s, "
        "\"pc_1e10\": %s, \"evaluations_1e10\": %d, \"s_per_call\": %s, \"s_per_call_1e10\": %s, "
        "\"s_per_call_with_geometry\": %s}\n",
        quoted(k.set).c_str(), quoted(k.file).c_str(), num(k.hbr_m).c_str(), vec(g.miss_m).c_str(),
        mat(g.covariance_m2).c_str(), vec(kernel.sigma_m()).c_str(), vec(miss_eigen).c_str(),
        num(g.relative_speed_mps).c_str(), num(r.pc).c_str(), num(r.log_pc).c_str(), r.converged ? "true" : "false",
        num(r.relative_error_estimate).c_str(), r.evaluations, r.covariance_remediated ? "true" : "false",
        num(r10.pc).c_str(), r10.evaluations, num(t).c_str(), num(t10).c_str(), num(t_full).c_str());
    std::fflush(stdout);
  }

  const std::string plan_path = dir + "/cara-pc/" + plan_cdm;
  const Conjunction c = read_conjunction(plan_path);
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const double max_pc = 1e-4;
  const AvoidanceProblem problem(c, hbr, AvoidanceRequirement::pc_at_most(max_pc), 1);
  const double t_setup = median_cpu_seconds(reps, [&] { ExactAvoidancePlanner p(problem); });
  const ExactAvoidancePlanner planner(problem);
  std::printf(
      "{\"kind\": \"plan_problem\", \"file\": %s, \"hbr_m\": %s, \"max_pc\": %s, \"manoeuvring_object\": 1, "
      "\"m0_m\": %s, \"covariance_m2\": %s, \"pc_before\": %s, \"mean_motion_radps\": %s, "
      "\"s_boundary\": %s}\n",
      quoted(plan_cdm).c_str(), num(hbr).c_str(), num(max_pc).c_str(), vec(problem.miss_before_m()).c_str(),
      mat(problem.pc_kernel().covariance_m2()).c_str(), num(problem.pc(problem.miss_before_m()).pc).c_str(),
      num(problem.reference_orbit().mean_motion_radps()).c_str(), num(t_setup).c_str());
  for (double hours : {1.0, 6.0, 24.0, 72.0}) {
    const double t_s = hours * 3600;
    const AvoidanceBurn b = planner.plan_at(t_s);
    // Burn times a second apart, so no call is a repeat of the previous one.
    const double t_plan = cpu_seconds_per_call(reps, sample_s, [&](long i) {
      bench::sink = bench::sink + planner.plan_at(t_s + static_cast<double>(i % 200)).dv_norm_mps;
    });
    const NloptResult n = solve_avoidance_nlopt(problem, BurnWindow::at(t_s));
    const double t_nlopt = cpu_seconds_per_call(quick ? 1 : 3, sample_s, [&](long i) {
      bench::sink =
          bench::sink + solve_avoidance_nlopt(problem, BurnWindow::at(t_s + static_cast<double>(i % 20))).dv_norm_mps;
    });
    std::printf(
        "{\"kind\": \"plan\", \"t_before_tca_s\": %s, \"A_m_per_mps\": %s, \"status\": %s, \"dv_mps\": %s, "
        "\"dv_rtn_mps\": %s, \"pc_after\": %s, \"s_per_burn_time\": %s, \"nlopt_status\": %s, "
        "\"nlopt_dv_mps\": %s, \"nlopt_dv_rtn_mps\": %s, \"nlopt_starts\": %d, \"nlopt_s_per_burn_time\": %s}\n",
        num(t_s).c_str(), mat(problem.miss_from_impulse(t_s)).c_str(), quoted(avoidance_status_name(b.status)).c_str(),
        num(b.dv_norm_mps).c_str(), vec(b.dv_rtn_mps).c_str(), num(b.pc_after).c_str(), num(t_plan).c_str(),
        quoted(status_name(n.status)).c_str(), num(n.dv_norm_mps).c_str(), vec(n.dv_mps).c_str(), n.starts,
        num(t_nlopt).c_str());
    std::fflush(stdout);
  }
  long rows = 0;
  const double t_sweep = median_cpu_seconds(quick ? 1 : 3, [&] {
    rows = 0;
    const ExactAvoidancePlanner p(problem);
    sweep_avoidance(p, BurnWindow{60, 72 * 3600}, 60, std::nullopt, [&](const AvoidanceSweepRow& r) {
      bench::sink = bench::sink + r.burn.dv_norm_mps;
      ++rows;
    });
  });
  std::printf("{\"kind\": \"sweep\", \"file\": %s, \"rows\": %ld, \"s_library\": %s}\n", quoted(plan_cdm).c_str(), rows,
              num(t_sweep).c_str());
  return 0;
}

int run_text(const std::string& dir) {
  const std::vector<std::string> names = {plan_cdm, "000044628_conj_000027127_20220313_181420_20220311_225243.cdm",
                                          "000048901_conj_000048903_20211220_012535_20211215_145954.cdm",
                                          "000027424_conj_000031201_20230823_165542_20230819_215513.cdm"};
  std::printf(
      "(process CPU time, medians)\n2-D Pc (relative tolerance 1e-12 on the quadrature's error estimate), per "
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

}  // namespace

int main(int argc, char** argv) {
  std::string dir = CAVOID_CDM_DATA_DIR;
  bool json = false, quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json")
      json = true;
    else if (a == "--quick")
      quick = true;
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "usage: cavoid-bench-conjunction [--json [--quick]] [CDM_DIR]\n");
      return 2;
    } else
      dir = a;
  }
  return json ? run_json(dir, quick) : run_text(dir);
}
