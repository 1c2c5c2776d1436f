// The least-|dv| burn with the burn's execution error in the Pc; see execution_error_planner.hpp.
// clang-format off
#include "jacobi_svd.hpp"  // first: it silences a GCC warning inside Eigen
// clang-format on
#include "cavoid/avoidance/execution_error_planner.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/direction_search.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

void ExecutionErrorOptions::validate() const {
  if (random_starts < 0 || random_starts > 1000)
    detail::throw_invalid("random_starts", random_starts, "must be in [0, 1000]");
  detail::require_positive("scan_start_fraction", scan_start_fraction);
  if (!(scan_ratio > 1.0 && scan_ratio <= 4.0)) detail::throw_invalid("scan_ratio", scan_ratio, "must be in (1, 4]");
  detail::require_positive("crossing_relative_tolerance", crossing_relative_tolerance);
  detail::require_positive("direction_tolerance_rad", direction_tolerance_rad);
  detail::require_non_negative("cost_relative_tolerance", cost_relative_tolerance);
  if (max_evaluations_per_start < 10)
    detail::throw_invalid("max_evaluations_per_start", max_evaluations_per_start, "must be >= 10");
  detail::require_non_negative("margin", margin);
}

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

}  // namespace

ExecutionErrorPlanner::ExecutionErrorPlanner(std::shared_ptr<const AvoidanceProblem> problem,
                                             const ExecutionError& error, const ExecutionErrorOptions& options)
    : exact_(std::move(problem), options.exact), error_(error), options_(options) {
  error_.validate();
  options_.validate();
  if (!error_.none() && exact_.problem().requirement().kind != AvoidanceRequirement::Kind::max_pc)
    throw invalid_argument(
        "an execution error needs a Pc requirement (max_pc): a miss-distance requirement has no covariance to add "
        "the burn's error to");
}

ExecutionErrorPlanner::ExecutionErrorPlanner(const AvoidanceProblem& problem, const ExecutionError& error,
                                             const ExecutionErrorOptions& options)
    : ExecutionErrorPlanner(std::make_shared<const AvoidanceProblem>(problem), error, options) {}

RayCrossing ExecutionErrorPlanner::ray(double t, const Vector3d& u_in, double s_ref, double ratio) const {
  const AvoidanceProblem& p = problem();
  const Vector3d u = u_in.normalized();
  const Matrix23d a = p.miss_from_impulse(t);
  const Vector2d m0 = p.miss_before_m();
  const Vector2d au = a * u;
  const Matrix2d c0 = p.pc_kernel().covariance_m2();
  // C_dv(s u) = s^2 C_dv(u): the burn covariance along the ray is s^2 q.
  const Matrix2d q = plane_burn_covariance_m2(a, u, error_);
  const double hbr = p.pc_kernel().hbr_m();
  const double log_max = std::log(p.requirement().max_pc);
  auto g = [&](double s) {
    const Pc2dResult r = pc_2d(Vector2d(m0 + s * au), Matrix2d(c0 + (s * s) * q), hbr, options_.pc_options);
    if (!r.converged) return nan_value;
    return r.log_pc - log_max + options_.margin;
  };
  return detail::first_crossing(g, s_ref * options_.scan_start_fraction, ratio, p.escape_margin_mps(),
                                options_.crossing_relative_tolerance);
}

ExecutionErrorBurn ExecutionErrorPlanner::evaluate(double t, const Vector3d& dv, ExecutionErrorBurn burn) const {
  const AvoidanceProblem& p = problem();
  const Matrix23d a = p.miss_from_impulse(t);
  burn.t_before_tca_s = t;
  burn.dv_rtn_mps = dv;
  burn.dv_norm_mps = dv.norm();
  burn.miss_after_m = p.miss_before_m() + a * dv;
  burn.burn_covariance_m2 = plane_burn_covariance_m2(a, dv, error_);
  const Pc2dResult with = pc_with_execution_error(p, t, dv, error_, options_.pc_options);
  burn.pc_after = with.pc;
  burn.log_pc_after = with.log_pc;
  // A zero error is the problem's own requirement (also a miss distance); otherwise the Pc one.
  burn.violation_after =
      error_.none() ? p.violation(burn.miss_after_m) : with.log_pc - std::log(p.requirement().max_pc);
  burn.pc_after_without_error = p.pc(burn.miss_after_m).pc;
  return burn;
}

ExecutionErrorBurn as_execution_error_burn(const AvoidanceBurn& plan_without_error) {
  ExecutionErrorBurn burn;
  static_cast<AvoidanceBurn&>(burn) = plan_without_error;
  burn.pc_after_without_error = plan_without_error.pc_after;
  burn.dv_without_error_mps =
      plan_without_error.status == PlanStatus::failed ? nan_value : plan_without_error.dv_norm_mps;
  return burn;
}

ExecutionErrorBurn failed_execution_error_burn(double t_before_tca_s, double dv_without_error_mps, std::string why) {
  ExecutionErrorBurn out;
  out.t_before_tca_s = t_before_tca_s;
  out.dv_without_error_mps = dv_without_error_mps;
  out.status = PlanStatus::failed;
  out.message = std::move(why);
  return out;
}

namespace {

bool found_burn(const AvoidanceBurn& exact) {
  return exact.status == PlanStatus::ok || exact.status == PlanStatus::uncertified;
}

}  // namespace

ExecutionErrorPlanner::Search ExecutionErrorPlanner::search_directions(double t, const AvoidanceBurn& exact) const {
  const AvoidanceProblem& p = problem();
  const bool exact_found = found_burn(exact);
  const Matrix23d a = p.miss_from_impulse(t);
  // The ray scan's scale: the no-error |dv|, or (when that failed) the burn that moves the
  // miss by one sigma along A's strongest direction.
  const Eigen::JacobiSVD<Matrix23d> svd(a);
  const double s_ref = exact_found && exact.dv_norm_mps > 0.0
                           ? exact.dv_norm_mps
                           : p.pc_kernel().sigma_m()(0) / std::max(svd.singularValues()(0), 1e-300);
  const double penalty = 4.0 * p.escape_margin_mps();
  Search out;
  auto cost = [&](const Vector3d& u) {
    const RayCrossing c = ray(t, u, s_ref, options_.scan_ratio);
    ++out.rays;
    return c.found ? c.s : penalty;
  };
  const std::optional<Vector3d> seed_dv =
      exact_found && exact.dv_norm_mps > 0.0 ? std::optional<Vector3d>(exact.dv_rtn_mps) : std::nullopt;
  // The fallback seed (no no-error plan, no random starts): A's strongest input direction.
  const Vector3d fallback = !seed_dv && options_.random_starts == 0
                                ? Vector3d(Eigen::JacobiSVD<Matrix23d>(a, Eigen::ComputeFullV).matrixV().col(0))
                                : Vector3d::UnitX();
  const std::vector<Vector3d> seeds = direction_seeds(seed_dv, options_.random_starts, options_.seed, fallback);
  out.starts = seeds.size();
  out.found = minimise_over_directions(cost, seeds, exact_found ? 2 : 0, options_);
  return out;
}

ExecutionErrorBurn ExecutionErrorPlanner::burn_of(double t, ExecutionErrorBurn burn, const Search& search) const {
  const AvoidanceProblem& p = problem();
  burn.rays = search.rays;
  if (!(search.found.s < p.escape_margin_mps())) {
    std::ostringstream why;
    why << "with the execution error no burn direction meets the Pc threshold below the escape margin "
        << p.escape_margin_mps() << " m/s ((sqrt 2 - 1) n a) at this time";
    ExecutionErrorBurn failed = failed_execution_error_burn(t, burn.dv_without_error_mps, why.str());
    failed.rays = search.rays;
    return failed;
  }
  burn = evaluate(t, search.found.s * search.found.u, burn);
  if (!(burn.violation_after <= 0.0)) {
    burn.status = PlanStatus::failed;
    std::ostringstream why;
    why << "the direction search's burn leaves Pc " << burn.pc_after << " above the threshold";
    burn.message = why.str();
    return burn;
  }
  burn.status = PlanStatus::uncertified;
  std::ostringstream msg;
  msg << "execution error (" << error_.magnitude_fraction * 100.0 << " % magnitude, " << error_.pointing_rad
      << " rad pointing, 1-sigma) in the Pc: best local minimum over burn directions from " << search.starts
      << " starts (" << search.rays << " ray crossings); feasible, not certified as the global minimum; |dv| is "
      << burn.dv_norm_mps / burn.dv_without_error_mps << " times the no-error minimum";
  burn.message = msg.str();
  return burn;
}

ExecutionErrorBurn ExecutionErrorPlanner::plan_at(double t) const {
  const AvoidanceBurn exact = exact_.plan_at(t);  // validates t
  ExecutionErrorBurn burn = as_execution_error_burn(exact);
  if (error_.none() || exact.status == PlanStatus::not_needed) return burn;  // C_dv(0) = 0
  try {
    return burn_of(t, burn, search_directions(t, exact));
  } catch (const std::exception& e) {
    return failed_execution_error_burn(t, nan_value, std::string("execution-error plan: ") + e.what());
  }
}

ExecutionErrorBurn ExecutionErrorPlanner::best_in(const BurnWindow& window, double step_s) const {
  if (error_.none()) return as_execution_error_burn(exact_.best_in(window, step_s));  // today's plan, exactly
  window.validate();
  detail::require_positive("burn-time step [s]", step_s);
  if (window.is_fixed()) return plan_at(window.t_min_before_tca_s);
  const double period_s = 2.0 * constants::pi * problem().model().time_scale_s();
  const BurnTimeScan scan = burn_time_scan(window, step_s, period_s);
  const auto score = [](const ExecutionErrorBurn& b) {
    return b.status == PlanStatus::failed ? std::numeric_limits<double>::infinity() : b.dv_norm_mps;
  };
  return best_over_burn_times(
      scan, [&](double t) { return plan_at(t); }, score,
      [](const ExecutionErrorBurn& b) { return b.status == PlanStatus::not_needed; });
}

}  // namespace cavoid
