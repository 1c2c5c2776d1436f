// The NLopt cross-check of any planner's burn; see nlopt_cross_check.hpp.
#include "cavoid/avoidance/nlopt_cross_check.hpp"

#include <cmath>

namespace cavoid {

NloptCrossCheck nlopt_cross_check(const Burn& burn, const LinearTransitionModel& model, const TcaCriterion& criterion,
                                  double dv_max_mps, const NloptOptions& options) {
  NloptCrossCheck check;
  check.nlopt =
      solve_nlopt(model, criterion, ImpulsiveProblem{BurnWindow::at(burn.t_before_tca_s), dv_max_mps}, options);
  NloptResult& r = check.nlopt;
  if (r.status != PlanStatus::failed && !std::isfinite(r.dv_norm_mps)) {
    r.status = PlanStatus::failed;
    r.message = "non-finite NLopt result discarded (" + r.message + ")";
  }
  const bool burn_has_impulse = plan_has_burn(burn.status) && burn.status != PlanStatus::not_needed;
  if (r.status != PlanStatus::failed && burn_has_impulse && burn.dv_norm_mps > 0.0 && std::isfinite(burn.dv_norm_mps))
    check.rel_gap = r.dv_norm_mps / burn.dv_norm_mps - 1.0;
  return check;
}

}  // namespace cavoid
