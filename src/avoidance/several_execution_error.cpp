// One burn for several conjunctions with its execution error; see several_execution_error.hpp.
// clang-format off
#include "jacobi_svd.hpp"  // first: it silences a GCC warning inside Eigen
// clang-format on
#include "cavoid/avoidance/several_execution_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "cavoid/avoidance/direction_search.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
/// ln Pc below this is clamped (continuous, the sign and the crossing unchanged): a burn far
/// outside every high-Pc set must not end a ray scan as non-finite.
constexpr double log_pc_floor = -700.0;

/// ln of max_i Pc_i or of Pc_agg = 1 - prod(1 - Pc_i) (aggregate_pc.hpp), from each ln Pc_i
/// and Pc_i: when Pc_agg underflows, ln sum Pc_i (Pc_agg ~ sum Pc_i there).
double combined_log_pc(const std::vector<double>& pc, const std::vector<double>& log_pc, bool aggregate) {
  const double top = *std::max_element(log_pc.begin(), log_pc.end());
  if (!aggregate) return std::max(top, log_pc_floor);
  double log_q = 0.0;
  for (double p : pc) log_q += std::log1p(-p);
  const double agg = -std::expm1(log_q);
  if (agg > 0.0) return std::max(std::log(agg), log_pc_floor);
  if (!std::isfinite(top)) return log_pc_floor;
  double sum = 0.0;
  for (double l : log_pc) sum += std::exp(l - top);
  return std::max(top + std::log(sum), log_pc_floor);
}

/// Every conjunction's maps at one burn time (t_i = t + offset_i).
struct SeveralMaps {
  std::vector<const AvoidanceProblem*> problems;
  std::vector<Matrix23d> a;
  std::vector<double> lead_s;
  SeveralMaps(const MultiConjunctionPlanner& m, double t) {
    for (std::size_t i = 0; i < m.size(); ++i) {
      problems.push_back(&m.problem(i));
      lead_s.push_back(t + m.tca_offset_s(i));
      a.push_back(m.problem(i).miss_from_impulse(lead_s.back()));
    }
  }
  /// Smallest escape margin of the problems [m/s]: no ray is scanned beyond it.
  double escape_margin_mps() const {
    double e = std::numeric_limits<double>::infinity();
    for (const auto* p : problems) e = std::min(e, p->escape_margin_mps());
    return e;
  }
  /// The burn that moves the miss of some conjunction by one sigma (scan scale without a plan).
  double one_sigma_burn_mps() const {
    double s = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size(); ++i)
      s = std::min(s, problems[i]->pc_kernel().sigma_m()(0) / std::max(a[i].norm(), 1e-300));
    return s;
  }
};

/// g(s) = ln(Pc(s u) / T) + margin along one ray: Pc_i(s u) = Pc2D(m_i0 + s A_i u, C_i0 + s^2 q_i).
struct SeveralRay {
  const SeveralMaps& maps;
  std::vector<Vector2d> au;
  std::vector<Matrix2d> q;
  bool aggregate;
  double log_max, margin;
  const Pc2dOptions& pc_options;
  SeveralRay(const SeveralMaps& m, const Vector3d& u, const ExecutionError& error, bool agg, double max_pc,
             const ExecutionErrorOptions& o)
      : maps(m), aggregate(agg), log_max(std::log(max_pc)), margin(o.margin), pc_options(o.pc_options) {
    for (std::size_t i = 0; i < m.a.size(); ++i) {
      au.push_back(m.a[i] * u);
      q.push_back(plane_burn_covariance_m2(m.a[i], u, error));
    }
  }
  double operator()(double s) const {
    std::vector<double> pc(au.size()), log_pc(au.size());
    for (std::size_t i = 0; i < au.size(); ++i) {
      const AvoidanceProblem& p = *maps.problems[i];
      const Pc2dResult r =
          pc_2d(Vector2d(p.miss_before_m() + s * au[i]), Matrix2d(p.pc_kernel().covariance_m2() + (s * s) * q[i]),
                p.pc_kernel().hbr_m(), pc_options);
      if (!r.converged) return nan_value;
      pc[i] = r.pc;
      log_pc[i] = r.log_pc;
    }
    return combined_log_pc(pc, log_pc, aggregate) - log_max + margin;
  }
};

}  // namespace

void SeveralExecutionErrorOptions::validate() const {
  search.validate();
  if (!(axis_scan_ratio > 1.0 && axis_scan_ratio <= 4.0))
    detail::throw_invalid("axis_scan_ratio", axis_scan_ratio, "must be in (1, 4]");
}

double SeveralExecutionErrorBurn::pc_after_without_error_max() const {
  if (pc_after_without_error.empty()) return nan_value;
  return *std::max_element(pc_after_without_error.begin(), pc_after_without_error.end());
}

double SeveralExecutionErrorBurn::pc_aggregate_after_without_error() const {
  return pc_after_without_error.empty() ? nan_value : aggregate_pc(pc_after_without_error);
}

SeveralExecutionErrorPlanner::SeveralExecutionErrorPlanner(const std::vector<Conjunction>& conjunctions,
                                                           const std::vector<double>& hbr, double max_pc, int object,
                                                           const AggregatePcOptions& options,
                                                           const ExecutionError& error,
                                                           const SeveralExecutionErrorOptions& search)
    : free_(conjunctions, hbr, max_pc, object, options), error_(error), options_(search) {
  error_.validate();
  options_.validate();
}

std::vector<double> SeveralExecutionErrorPlanner::pc_after(double t, const Vector3d& dv) const {
  const MultiConjunctionPlanner& m = free_.each_planner();
  std::vector<double> pc;
  for (std::size_t i = 0; i < m.size(); ++i)
    pc.push_back(
        pc_with_execution_error(m.problem(i), t + m.tca_offset_s(i), dv, error_, options_.search.pc_options).pc);
  return pc;
}

double SeveralExecutionErrorPlanner::requirement_pc(const std::vector<double>& pc) const {
  return free_.options().aggregate ? aggregate_pc(pc) : *std::max_element(pc.begin(), pc.end());
}

SeveralExecutionErrorBurn SeveralExecutionErrorPlanner::unburnt(double t) const {
  SeveralExecutionErrorBurn b;
  static_cast<AggregateAvoidanceBurn&>(b) = free_.unburnt(t);
  for (const auto& o : b.conjunctions) b.pc_after_without_error.push_back(o.pc_after);
  b.dv_without_error_mps = 0.0;
  return b;
}

SeveralExecutionErrorBurn SeveralExecutionErrorPlanner::failed(double t, double dv_without_error_mps,
                                                               std::string why) const {
  SeveralExecutionErrorBurn b;
  b.t_before_tca_s = t;
  b.status = PlanStatus::failed;
  b.dv_without_error_mps = dv_without_error_mps;
  b.lower_bound_mps = nan_value;
  b.upper_bound_mps = nan_value;
  b.message = std::move(why);
  return b;
}

SeveralExecutionErrorBurn SeveralExecutionErrorPlanner::evaluate(double t, const Vector3d& dv,
                                                                 SeveralExecutionErrorBurn b) const {
  const SeveralMaps maps(free_.each_planner(), t);
  const double log_max = std::log(max_pc());
  b.t_before_tca_s = t;
  b.dv_rtn_mps = dv;
  b.dv_norm_mps = dv.norm();
  b.conjunctions.clear();
  b.pc_after_without_error.clear();
  std::vector<double> before, after;
  for (std::size_t i = 0; i < maps.a.size(); ++i) {
    const AvoidanceProblem& p = *maps.problems[i];
    MultiConjunctionOutcome o;
    o.t_before_tca_s = maps.lead_s[i];
    o.miss_before_m = p.miss_before_m();
    o.pc_before = p.pc(o.miss_before_m).pc;
    o.miss_after_m = p.miss_before_m() + maps.a[i] * dv;
    const Pc2dResult with = pc_with_execution_error(p, maps.lead_s[i], dv, error_, options_.search.pc_options);
    o.pc_after = with.pc;
    o.log_pc_after = with.log_pc;
    o.violation_after = with.log_pc - log_max;
    b.pc_after_without_error.push_back(p.pc(o.miss_after_m).pc);
    before.push_back(o.pc_before);
    after.push_back(o.pc_after);
    b.conjunctions.push_back(o);
  }
  b.pc_aggregate_before = aggregate_pc(before);
  b.pc_aggregate_after = aggregate_pc(after);
  return b;
}

SeveralExecutionErrorBurn SeveralExecutionErrorPlanner::plan_at(double t) const {
  const AggregateAvoidanceBurn free = free_.plan_at(t);          // validates t
  if (error_.none() || free.status == PlanStatus::not_needed) {  // C_dv(0) = 0: the error-free plan
    SeveralExecutionErrorBurn b;
    static_cast<AggregateAvoidanceBurn&>(b) = free;
    if (plan_has_burn(free.status))
      for (const auto& o : free.conjunctions) b.pc_after_without_error.push_back(o.pc_after);
    b.dv_without_error_mps = plan_has_burn(free.status) ? free.dv_norm_mps : nan_value;
    return b;
  }
  try {
    return with_error(t, free);
  } catch (const std::exception& e) {
    return failed(t, plan_has_burn(free.status) ? free.dv_norm_mps : nan_value,
                  std::string("several-conjunction execution-error plan: ") + e.what());
  }
}

SeveralExecutionErrorBurn SeveralExecutionErrorPlanner::with_error(double t, const AggregateAvoidanceBurn& free) const {
  const bool free_found = plan_has_burn(free.status) && free.dv_norm_mps > 0.0;
  const double dv_free = plan_has_burn(free.status) ? free.dv_norm_mps : nan_value;
  const SeveralMaps maps(free_.each_planner(), t);
  const ExecutionErrorOptions& o = options_.search;
  const bool aggregate = free_.options().aggregate;
  const double s_ref = free_found ? free.dv_norm_mps : maps.one_sigma_burn_mps();
  const double s_max = maps.escape_margin_mps();
  int rays = 0;
  const auto crossing = [&](const Vector3d& u, double ratio) {
    ++rays;
    return detail::first_crossing(SeveralRay(maps, u, error_, aggregate, max_pc(), o), s_ref * o.scan_start_fraction,
                                  ratio, s_max, o.crossing_relative_tolerance);
  };
  Vector3d dv = Vector3d::Zero();
  std::string method;
  if (const auto& axis = free_.options().axis) {
    // A 1-D problem: the first crossing on each sign of s (fixed_axis_execution_error.hpp).
    double best_s = std::numeric_limits<double>::infinity();
    int best_sign = 0;
    for (int sign : {+1, -1}) {
      const RayCrossing c = crossing(sign * *axis, options_.axis_scan_ratio);
      if (c.found && c.s < best_s) best_s = c.s, best_sign = sign;
    }
    if (best_sign == 0)
      return failed(t, dv_free,
                    "with the execution error neither sign along the thrust axis meets the requirement "
                    "below the escape margin at this time");
    dv = ((best_sign * best_s) * *axis).array() + 0.0;  // + 0: no -0 components in the output
    method = "the first crossing on each sign along the thrust axis";
  } else {
    const double penalty = 4.0 * s_max;
    const auto cost = [&](const Vector3d& u) {
      const RayCrossing c = crossing(u, o.scan_ratio);
      return c.found ? c.s : penalty;
    };
    const Eigen::JacobiSVD<Matrix23d> svd(maps.a.front(), Eigen::ComputeFullV);
    const std::vector<Vector3d> seeds =
        direction_seeds(free_found ? std::optional<Vector3d>(free.dv_rtn_mps) : std::nullopt, o.random_starts, o.seed,
                        Vector3d(svd.matrixV().col(0)));
    const DirectionSearchResult found = minimise_over_directions(cost, seeds, free_found ? 2 : 0, o);
    if (!(found.s < s_max))
      return failed(t, dv_free,
                    "with the execution error no burn direction meets the requirement below the escape "
                    "margin at this time");
    dv = found.s * found.u;
    std::ostringstream m;
    m << "the best local minimum over burn directions from " << seeds.size() << " starts";
    method = m.str();
  }
  return finish(t, dv, dv_free, rays, method);
}

SeveralExecutionErrorBurn SeveralExecutionErrorPlanner::finish(double t, const Vector3d& dv, double dv_free, int rays,
                                                               const std::string& method) const {
  const bool aggregate = free_.options().aggregate;
  SeveralExecutionErrorBurn b;
  b.upper_bound_mps = nan_value;
  b.lower_bound_mps = nan_value;  // the error-free bounds do not bound the plan with the error
  b = evaluate(t, dv, std::move(b));
  b.dv_without_error_mps = dv_free;
  b.rays = rays;
  std::vector<double> after;
  for (const auto& c : b.conjunctions) after.push_back(c.pc_after);
  const double pc_req = requirement_pc(after);
  if (!(pc_req <= max_pc())) {
    std::ostringstream why;
    why << "the search's burn leaves " << (aggregate ? "the aggregate Pc " : "the largest Pc ") << pc_req
        << " above the target " << max_pc();
    return failed(t, dv_free, why.str());
  }
  b.status = PlanStatus::uncertified;
  std::ostringstream msg;
  msg << "execution error (" << error_.magnitude_fraction * 100.0 << " % magnitude, " << error_.pointing_rad
      << " rad pointing, 1-sigma) in every Pc of " << size() << " conjunctions" << (aggregate ? " (aggregate)" : "")
      << ": " << method << " (" << rays << " ray crossings); feasible, not certified as the global minimum; |dv| is "
      << b.dv_norm_mps / dv_free << " times the error-free plan's";
  b.message = msg.str();
  return b;
}

}  // namespace cavoid
