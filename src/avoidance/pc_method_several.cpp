// One burn for several conjunctions sized on Nc2D / Nc3D; see pc_method_several.hpp.
#include "cavoid/avoidance/pc_method_several.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "pc_method_several_steps.hpp"
#include "pc_method_steps.hpp"

namespace cavoid {

namespace detail {

double SeveralMethodPc::operator()(const Vector3d& dv_rtn_mps) {
  ok = true;
  for (std::size_t i = 0; i < pc.size(); ++i) {
    MethodPc pc_i(planner_.problem(i), conjunctions_[i], methods_[i], t_ + planner_.tca_offset_s(i), options_,
                  evaluations_, error_);
    pc[i] = pc_i(dv_rtn_mps);
    ok = ok && pc_i.ok && std::isfinite(pc[i]) && pc[i] >= 0.0 && pc[i] <= 1.0;
  }
  if (!ok) return std::numeric_limits<double>::quiet_NaN();
  return aggregate_ ? aggregate_pc(pc) : *std::max_element(pc.begin(), pc.end());
}

/// The burn's per-conjunction outcomes at dv: the 2-D miss, log Pc and violation, and the
/// method Pc before / after (pc_before, pc_after).
void set_several_outcomes(const MultiConjunctionPlanner& planner, double t, const Vector3d& dv,
                          const std::vector<double>& pc_before, const std::vector<double>& pc_after,
                          MultiAvoidanceBurn& b) {
  b.conjunctions.assign(planner.size(), MultiConjunctionOutcome{});
  for (std::size_t i = 0; i < planner.size(); ++i) {
    const AvoidanceProblem& p = planner.problem(i);
    MultiConjunctionOutcome& o = b.conjunctions[i];
    o.t_before_tca_s = t + planner.tca_offset_s(i);
    o.miss_before_m = p.miss_before_m();
    o.miss_after_m = p.miss_before_m() + p.miss_from_impulse(o.t_before_tca_s) * dv;
    o.log_pc_after = p.pc(o.miss_after_m).log_pc;
    o.violation_after = p.violation(o.miss_after_m);
    o.pc_before = pc_before[i];
    o.pc_after = pc_after[i];
  }
  b.t_before_tca_s = t;
  b.dv_rtn_mps = dv;
  b.dv_norm_mps = dv.norm();
  b.lower_bound_mps = std::numeric_limits<double>::quiet_NaN();
  b.certified_global = false;
}

/// `out` failed at t with `why` (no burn: dv = 0, no outcomes).
PcMethodSeveralBurn failed_several_burn(PcMethodSeveralBurn out, double t, const std::string& why) {
  out.burn = MultiAvoidanceBurn{};
  out.burn.t_before_tca_s = t;
  out.burn.status = PlanStatus::failed;
  out.burn.message = why;
  out.burn.lower_bound_mps = std::numeric_limits<double>::quiet_NaN();
  return out;
}

void check_several_inputs(const MultiConjunctionPlanner& planner, const std::vector<Conjunction>& conjunctions,
                          const std::vector<PcMethod>& methods, double t, const PcMethodManoeuvreOptions& options) {
  if (conjunctions.size() != planner.size() || methods.size() != planner.size())
    throw invalid_argument("plan_pc_method_several_burn: one conjunction and one method per problem");
  for (std::size_t i = 0; i < planner.size(); ++i) {
    check_pc_method_inputs(planner.problem(i), methods[i], options);
    planner.problem(i).check_burn_time(t + planner.tca_offset_s(i));
  }
}

double largest_escape_margin(const MultiConjunctionPlanner& planner) {
  double escape = 0.0;
  for (std::size_t i = 0; i < planner.size(); ++i) escape = std::max(escape, planner.problem(i).escape_margin_mps());
  return escape;
}

PcMethodSeveralBurn several_direction_burn(const MultiConjunctionPlanner& planner, SeveralMethodPc& f, double t,
                                           double max_pc, const PcMethodManoeuvreOptions& options,
                                           PcMethodSeveralBurn out) {
  const std::vector<double> pc_before = f.pc;
  const MultiAvoidanceBurn b2 = planner.plan_at(t);
  if (b2.status == PlanStatus::failed || !(b2.dv_norm_mps > 0.0))
    return failed_several_burn(out, t, "the 2-D several-conjunction plan gives no burn direction (" + b2.message + ")");
  const Vector3d d = b2.dv_rtn_mps / b2.dv_norm_mps;
  const double escape = largest_escape_margin(planner);
  const auto g = [&](double s) {
    const double pc = f(s * d);  // before reading f.ok
    return log_pc_ratio(pc, f.ok, max_pc);
  };
  const ExecutionErrorOptions scan;
  const RayCrossing r =
      first_crossing(g, b2.dv_norm_mps * scan.scan_start_fraction, scan.scan_ratio, escape, options.scale_tolerance);
  if (!r.found)
    return failed_several_burn(out, t,
                               "no burn below the escape margin " + format_shortest(escape) +
                                   " m/s along the 2-D several-conjunction plan's direction meets max_pc " +
                                   format_shortest(max_pc));
  const Vector3d dv = r.s * d;
  out.pc_after = f(dv);  // re-evaluated
  const std::string refused = refused_pc_after(out.methods.front(), out.pc_after, f.ok, max_pc,
                                               std::numeric_limits<double>::quiet_NaN(), r.s, options);
  if (!refused.empty()) return failed_several_burn(out, t, refused + " (several conjunctions)");
  set_several_outcomes(planner, t, dv, pc_before, f.pc, out.burn);
  out.burn.status = PlanStatus::uncertified;
  out.burn.message = "burn sized on the conjunctions' methods by the first crossing of max_pc along the 2-D " +
                     std::string("several-conjunction plan's direction (") + format_shortest(b2.dv_norm_mps) +
                     " m/s): feasible, re-evaluated; not a certified minimum";
  return out;
}

}  // namespace detail

PcMethodSeveralBurn plan_pc_method_several_burn(const MultiConjunctionPlanner& planner,
                                                const std::vector<Conjunction>& conjunctions,
                                                const std::vector<PcMethod>& methods, double t_before_first_tca_s,
                                                bool aggregate, const PcMethodManoeuvreOptions& options) {
  detail::check_several_inputs(planner, conjunctions, methods, t_before_first_tca_s, options);
  const double t = t_before_first_tca_s;
  PcMethodSeveralBurn out;
  out.methods = methods;
  const double max_pc = planner.problem(0).requirement().max_pc;
  detail::SeveralMethodPc f(planner, conjunctions, methods, t, aggregate, options, &out.evaluations);
  try {
    out.pc_before = f(Vector3d::Zero());
    if (!f.ok) return detail::failed_several_burn(out, t, "a conjunction's Pc method did not converge before the burn");
    if (out.pc_before <= max_pc) {
      detail::set_several_outcomes(planner, t, Vector3d::Zero(), f.pc, f.pc, out.burn);
      out.pc_after = out.pc_before;
      out.burn.status = PlanStatus::not_needed;
      out.burn.message = "Pc " + format_shortest(out.pc_before) + " is within max_pc already";
      return out;
    }
    PcMethodSeveralBurn r = detail::several_direction_burn(planner, f, t, max_pc, options, out);
    r.evaluations = out.evaluations;  // f counts into out's, several_direction_burn's copy does not see them
    return r;
  } catch (const std::exception& e) {
    return detail::failed_several_burn(out, t, std::string("planning failed: ") + e.what());
  }
}

}  // namespace cavoid
