// The operator's trade space of one conjunction; see trade_space.hpp.
#include "cavoid/avoidance/trade_space.hpp"

#include <algorithm>
#include <optional>

#include "cavoid/avoidance/pc_manoeuvre.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

double trade_space_dv_max(const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s) {
  double dv_max = 0.0;
  sweep_avoidance(planner, window, step_s, std::nullopt, [&](const AvoidanceSweepRow& r) {
    if (r.burn.status == PlanStatus::ok) dv_max = std::max(dv_max, 2.0 * r.burn.dv_norm_mps);
  });
  return dv_max > 0.0 ? dv_max : 1.0;
}

void trade_space(const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s, double dv_max_mps,
                 int dv_points, const std::function<void(const TradeSpacePoint&)>& point) {
  detail::require_positive("dv_max_mps", dv_max_mps);
  if (dv_points < 2) detail::throw_invalid("dv_points", dv_points, "must be >= 2");
  const AvoidanceProblem& problem = planner.problem();
  const Vector2d m0 = problem.miss_before_m();
  const AvoidanceRequirement& req = problem.requirement();
  const double threshold = req.kind == AvoidanceRequirement::Kind::max_pc ? req.max_pc : 0.0;
  auto pc_along = [&](const Matrix23d& a, const Vector3d& dv) { return problem.pc(m0 + a * dv).pc; };
  sweep_avoidance(planner, window, step_s, std::nullopt, [&](const AvoidanceSweepRow& r) {
    const AvoidanceBurn& b = r.burn;
    const Matrix23d a = problem.miss_from_impulse(b.t_before_tca_s);
    // Direction of the minimum burn at this time (radial if none is needed).
    const Vector3d dir = b.dv_norm_mps > 0.0 ? Vector3d(b.dv_rtn_mps / b.dv_norm_mps) : Vector3d(1.0, 0.0, 0.0);
    TradeSpacePoint p;
    p.t_before_tca_s = b.t_before_tca_s;
    p.minimum = &b;
    p.threshold_pc = threshold;
    for (int k = 0; k < dv_points; ++k) {
      p.dv_mps = dv_max_mps * k / (dv_points - 1);
      p.pc_optimal_direction = pc_along(a, p.dv_mps * dir);
      double* axes[3] = {&p.pc_radial, &p.pc_intrack, &p.pc_crosstrack};
      for (int axis = 0; axis < 3; ++axis) {
        Vector3d e = Vector3d::Zero();
        e(axis) = p.dv_mps;
        *axes[axis] = std::min(pc_along(a, e), pc_along(a, -e));  // the better sign
      }
      point(p);
    }
  });
}

}  // namespace cavoid
