// The least burn along a fixed axis with its execution error; see fixed_axis_execution_error.hpp.
#include "cavoid/avoidance/fixed_axis_execution_error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

/// The scale of one side's scan: the error-free end there, or the burn that moves the miss by
/// one sigma along a (when the error-free end was not found).
double side_scale(double error_free_end, const AvoidanceProblem& p, double a_norm) {
  if (std::isfinite(error_free_end) && error_free_end != 0.0) return std::abs(error_free_end);
  return p.pc_kernel().sigma_m()(0) / std::max(a_norm, 1e-300);
}

}  // namespace

FixedAxisExecutionErrorPlanner::FixedAxisExecutionErrorPlanner(std::shared_ptr<const AvoidanceProblem> problem,
                                                               const Vector3d& axis_rtn, const ExecutionError& error,
                                                               const FixedAxisExecutionErrorOptions& options)
    : exec_(problem, error, options.ray), axis_(problem, axis_rtn, options.axis), options_(options) {
  if (!(options_.scan_ratio > 1.0 && options_.scan_ratio <= 4.0))
    detail::throw_invalid("scan_ratio", options_.scan_ratio, "must be in (1, 4]");
}

FixedAxisExecutionErrorPlanner::FixedAxisExecutionErrorPlanner(const AvoidanceProblem& problem,
                                                               const Vector3d& axis_rtn, const ExecutionError& error,
                                                               const FixedAxisExecutionErrorOptions& options)
    : FixedAxisExecutionErrorPlanner(std::make_shared<const AvoidanceProblem>(problem), axis_rtn, error, options) {}

ExecutionErrorBurn FixedAxisExecutionErrorPlanner::plan_at(double t) const {
  const FixedAxisBurn free = axis_.plan_at(t);  // validates t
  ExecutionErrorBurn burn = as_execution_error_burn(free);
  if (exec_.error().none() || free.status == PlanStatus::not_needed) return burn;  // C_dv(0) = 0
  try {
    const AvoidanceProblem& p = problem();
    const Vector3d& u = axis();
    const double a_norm = (p.miss_from_impulse(t) * u).norm();
    const double null_below = options_.axis.null_axis_fraction * p.miss_from_impulse(t).norm();
    if (!(a_norm > null_below))
      return failed_execution_error_burn(t, burn.dv_without_error_mps,
                                         "the thrust axis does not move the miss at this burn time");
    // Each side's first crossing (ExecutionErrorPlanner::ray scans from s_ref scan_start_fraction).
    double best_s = std::numeric_limits<double>::infinity();
    int best_sign = 0, rays = 0, evaluations = 0;
    for (int sign : {+1, -1}) {
      const double end =
          free.status == PlanStatus::failed ? nan_value : (sign > 0 ? free.s_plus_mps : free.s_minus_mps);
      const RayCrossing c = exec_.ray(t, sign * u, side_scale(end, p, a_norm), options_.scan_ratio);
      ++rays;
      evaluations += c.evaluations;
      if (c.found && c.s < best_s) best_s = c.s, best_sign = sign;
    }
    if (best_sign == 0) {
      std::ostringstream why;
      why << "with the execution error neither sign along the thrust axis meets the Pc threshold below the escape "
             "margin "
          << p.escape_margin_mps() << " m/s at this time";
      return failed_execution_error_burn(t, burn.dv_without_error_mps, why.str());
    }
    const Vector3d dv = ((best_sign * best_s) * u).array() + 0.0;  // + 0: no -0 components in the output
    burn = exec_.evaluate(t, dv, burn);
    burn.dv_norm_mps = best_s;  // |s|, not |s u|: the axis is a unit vector up to rounding
    burn.rays = rays;
    if (!(burn.violation_after <= 0.0))
      return failed_execution_error_burn(t, burn.dv_without_error_mps,
                                         "the axis crossing leaves Pc above the threshold");
    burn.status = PlanStatus::uncertified;
    std::ostringstream msg;
    msg << "execution error (" << exec_.error().magnitude_fraction * 100.0 << " % magnitude, "
        << exec_.error().pointing_rad << " rad pointing, 1-sigma) in the Pc along the thrust axis: the first "
        << "crossing on each sign (" << evaluations << " Pc evaluations, scan factor " << options_.scan_ratio
        << "); feasible, not certified as the least |s| (a feasible interval narrower than a scan step is not "
        << "excluded); |dv| is " << burn.dv_norm_mps / burn.dv_without_error_mps
        << " times the error-free axis minimum";
    burn.message = msg.str();
    return burn;
  } catch (const std::exception& e) {
    return failed_execution_error_burn(t, burn.dv_without_error_mps,
                                       std::string("fixed-axis execution-error plan: ") + e.what());
  }
}

}  // namespace cavoid
