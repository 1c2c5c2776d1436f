// Timings of the kepler and j2 dynamics, beside CW: one evaluation of the CW, Kepler and J2
// linear maps; building the J2 model (72 h reference + STM); the nonlinear verification and
// refinement of one burn at several leads; a 72 h sweep at 60 s with J2 and verification.
// Medians of process CPU time. Prints; not a test.
//   cavoid-bench-dynamics [DATA_DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/relative/j2_transition_model.hpp"
#include "cavoid/relative/kepler_transition_model.hpp"

using namespace cavoid;
using cavoid::bench::median_cpu_seconds;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : CAVOID_CDM_DATA_DIR;
  const Conjunction c = read_conjunction(dir + "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const double t_max = 72 * 3600.0;
  const KeplerState s{c.object1.r_m, c.object1.v_mps};
  const auto cw = make_transition_model(Dynamics::cw, c, 1, t_max);
  const KeplerTransitionModel kepler(s, constants::wgs84_earth_mu_m3ps2);
  constexpr int n_eval = 20000;
  const double t_cw = median_cpu_seconds(5,
                                         [&] {
                                           for (int i = 0; i < n_eval; ++i)
                                             bench::sink =
                                                 bench::sink + cw->position_from_impulse(60.0 + 12.96 * i)(0, 0);
                                         }) /
                      n_eval;
  const double t_kepler = median_cpu_seconds(5,
                                             [&] {
                                               for (int i = 0; i < n_eval; ++i)
                                                 bench::sink =
                                                     bench::sink + kepler.maps(60.0 + 12.96 * i).position(0, 0);
                                             }) /
                          n_eval;
  std::shared_ptr<const LinearTransitionModel> j2;
  const double t_j2_build = median_cpu_seconds(3, [&] { j2 = make_transition_model(Dynamics::j2, c, 1, t_max); });
  const auto* j2m = static_cast<const J2TransitionModel*>(j2.get());
  const double t_j2 = median_cpu_seconds(5,
                                         [&] {
                                           for (int i = 0; i < n_eval; ++i)
                                             bench::sink = bench::sink + j2m->maps(60.0 + 12.96 * i).position(0, 0);
                                         }) /
                      n_eval;
  std::printf("linear map, one evaluation (B, dB/dt, D):  CW %.3g us   Kepler %.3g us   J2 %.3g us\n", 1e6 * t_cw,
              1e6 * t_kepler, 1e6 * t_j2);
  std::printf("J2 model construction (72 h reference + 6x6 STM, CVODE): %.3g ms\n", 1e3 * t_j2_build);

  const AvoidanceProblem problem(c, hbr, req, 1, j2);
  const ExactAvoidancePlanner planner(problem);
  const auto verifier = make_verifier(Dynamics::j2, c, hbr, req, 1, t_max, j2);
  for (double lead_h : {1.0, 6.0, 24.0, 72.0}) {
    const double t = lead_h * 3600.0;
    int iterations = 0;
    const double t_plan = median_cpu_seconds(5, [&] { bench::sink = bench::sink + planner.plan_at(t).dv_norm_mps; });
    const AvoidanceBurn b = planner.plan_at(t);
    const double t_ver = median_cpu_seconds(3, [&] {
      const RefinedBurn r = verifier->refine(t, b.dv_rtn_mps, linear_violation_slope(problem, t, b.dv_rtn_mps));
      iterations = r.iterations;
    });
    std::printf("lead %4.0f h: exact plan (J2 map) %.3g ms, verification + refinement %.3g ms (%d refinement steps)\n",
                lead_h, 1e3 * t_plan, 1e3 * t_ver, iterations);
  }
  // A 72 h sweep at 60 s with J2 and verification, extrapolated from every 60th burn time.
  int rows = 0;
  const std::clock_t t0 = std::clock();
  for (double t = t_max; t >= 3600.0; t -= 3600.0) {
    const AvoidanceBurn b = planner.plan_at(t);
    verifier->refine(t, b.dv_rtn_mps, linear_violation_slope(problem, t, b.dv_rtn_mps));
    ++rows;
  }
  const double per_row = double(std::clock() - t0) / CLOCKS_PER_SEC / rows;
  std::printf(
      "per burn time (plan + J2 verification, leads 1 h ... 72 h hourly): %.3g ms; a 72 h sweep at 60 s: ~%.3g s\n",
      1e3 * per_row, per_row * 72 * 60);
  return 0;
}
