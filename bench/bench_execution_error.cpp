// Cost of the execution-error plan per burn time against the exact plan
// without it, on the CARA CDM of docs/conjunction.md section 4 (38771 vs 30802, HBR 10 m,
// Pc 1e-4), with the plan's numbers for the worked example. Prints; not a test.
//   cavoid-bench-execution-error [CDM_DIR]
// Times are medians of process CPU time (the machine is shared).
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/core/constants.hpp"

using namespace cavoid;
using cavoid::bench::median_cpu_seconds;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : CAVOID_CDM_DATA_DIR;
  const Conjunction c = read_conjunction(dir + "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto problem = std::make_shared<const AvoidanceProblem>(c, hbr, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const double deg = constants::pi / 180.0;
  // pc_no_err: the planned burn's Pc without its error term; pc_naive: the no-error plan's
  // burn, flown with this error (its Pc with the error term).
  std::printf("%-22s %6s %12s %12s %12s %12s %12s %8s %10s\n", "error (1-sigma)", "t_h", "dv_mps", "dv_no_err_mps",
              "pc_after", "pc_no_err", "pc_naive", "rays", "cpu_ms");
  for (const ExecutionError e :
       {ExecutionError{0.0, 0.0}, ExecutionError{0.05, 1.0 * deg}, ExecutionError{0.10, 3.0 * deg}}) {
    const ExecutionErrorPlanner planner(problem, e);
    for (double t_h : {1.0, 6.0, 24.0, 72.0}) {
      ExecutionErrorBurn b;
      const double s = median_cpu_seconds(5, [&] { b = planner.plan_at(t_h * 3600.0); });
      char label[64];
      std::snprintf(label, sizeof label, "%g %% / %g deg", e.magnitude_fraction * 100, e.pointing_rad / deg);
      const AvoidanceBurn naive = planner.exact_planner().plan_at(t_h * 3600.0);
      const double pc_naive = pc_with_execution_error(*problem, t_h * 3600.0, naive.dv_rtn_mps, e).pc;
      std::printf("%-22s %6g %12.7g %12.7g %12.5g %12.5g %12.5g %8d %10.3f  %s\n", label, t_h, b.dv_norm_mps,
                  b.dv_without_error_mps, b.pc_after, b.pc_after_without_error, pc_naive, b.rays, s * 1e3,
                  plan_status_name(b.status));
    }
  }
  return 0;
}
