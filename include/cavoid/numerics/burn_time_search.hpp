#pragma once
/// @file burn_time_search.hpp
/// The best plan over a window of burn times: a scan of the grid (core/burn_window.hpp's
/// BurnTimeScan), then golden section between the neighbours of the best grid time.

#include <algorithm>
#include <cmath>
#include <utility>

#include "cavoid/core/burn_window.hpp"
#include "cavoid/numerics/minimise_1d.hpp"

namespace cavoid {

/// plan_at(t) at every time of `scan`, keeping the plan of least score(plan) (+inf: no
/// plan), then golden section on score(plan_at(t)) between the best time's neighbours;
/// returns the better of the best grid plan and the refined one. If finished(first plan) is
/// true the first plan is returned at once (e.g. no burn needed at any time). Global to the
/// grid's resolution; the refinement is local.
template <class PlanAt, class Score, class Finished>
auto best_over_burn_times(const BurnTimeScan& scan, PlanAt&& plan_at, Score&& score, Finished&& finished)
    -> decltype(plan_at(0.0)) {
  auto best = plan_at(scan.time_s(0));
  if (finished(best)) return best;
  long best_i = 0;
  for (long i = 1; i <= scan.count; ++i) {
    auto p = plan_at(scan.time_s(i));
    if (score(p) < score(best)) best = std::move(p), best_i = i;
  }
  if (!std::isfinite(score(best))) return best;
  MinimiseTolerance tol;
  tol.relative_x = 1e-10;
  const MinimiseResult m = golden_section_minimise(
      [&](double t) {
        const double f = score(plan_at(t));
        return std::isfinite(f) ? f : 1e300;
      },
      scan.time_s(std::max(0L, best_i - 1)), scan.time_s(std::min(scan.count, best_i + 1)), tol);
  auto refined = plan_at(m.x);
  return score(refined) < score(best) ? refined : best;
}

}  // namespace cavoid
