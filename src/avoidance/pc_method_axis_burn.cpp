// The least |s| burn along a fixed axis sized on Nc2D / Nc3D; see pc_method_constraints.hpp.
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/pc_method_constraints.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "pc_method_steps.hpp"

namespace cavoid {

namespace detail {

/// g(s) = ln(Pc / max_pc), Pc floored at the smallest normal double (a Pc of 0 is feasible,
/// not -inf); NaN when the method did not converge (the root finders stop there).
double log_pc_ratio(double pc, bool ok, double max_pc) {
  if (!ok || !std::isfinite(pc)) return std::numeric_limits<double>::quiet_NaN();
  return std::log(std::max(pc, std::numeric_limits<double>::min()) / max_pc);
}

std::string axis_side_note(const char* name, const AxisSide& side) {
  if (side.found) return std::string(name) + " end " + format_shortest(side.root.x) + " m/s";
  return std::string(name) + " side: " + root_status_name(side.root.status) + " (at s " + format_shortest(side.root.x) +
         " m/s)";
}

}  // namespace detail

namespace {

/// The end of the violating interval on side `sign` (+1, -1), from the 2-D fixed-axis end
/// s2d on that side when finite, else initial_scale_mps; at most as many doublings as reach
/// the escape margin.
detail::AxisSide axis_side(detail::MethodPc& pc_of, const Vector3d& u, int sign, double s2d, double g0, double max_pc,
                           double escape, const PcMethodManoeuvreOptions& options) {
  const double s0 = std::isfinite(s2d) && s2d != 0.0 ? std::abs(s2d) : options.initial_scale_mps;
  const auto g = [&](double s) {
    const double pc = pc_of(s * u);  // before reading pc_of.ok
    return detail::log_pc_ratio(pc, pc_of.ok, max_pc);
  };
  return detail::axis_side_of(g, g0, sign, s0, escape, options);
}

}  // namespace

PcMethodBurn plan_pc_method_axis_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                                      double t_before_tca_s, const Vector3d& axis_rtn,
                                      const PcMethodManoeuvreOptions& options) {
  if (method == PcMethod::pc2d)
    throw invalid_argument("plan_pc_method_axis_burn: the 2-D method's fixed-axis burn is FixedAxisPlanner's");
  detail::check_pc_method_inputs(problem, method, options);
  const Vector3d u = normalised_thrust_axis(axis_rtn);
  problem.check_burn_time(t_before_tca_s);
  PcMethodBurn out;
  out.method = method;
  return detail::planned_on_method(problem, conjunction, method, t_before_tca_s, options, out, [&](PcMethodBurn& o) {
    return detail::axis_pc_method_burn(problem, conjunction, t_before_tca_s, u, options, o);
  });
}

namespace detail {

PcMethodBurn axis_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, double t_before_tca_s,
                                 const Vector3d& u, const PcMethodManoeuvreOptions& options, PcMethodBurn out) {
  const PcMethod method = out.method;
  const double max_pc = problem.requirement().max_pc;
  const FixedAxisBurn b2 = FixedAxisPlanner(problem, u).plan_at(t_before_tca_s);
  const bool has_2d = b2.status != PlanStatus::failed && b2.status != PlanStatus::not_needed;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MethodPc pc_of(problem, conjunction, method, t_before_tca_s, options, &out.evaluations);
  const double g0 = log_pc_ratio(out.pc_before, true, max_pc);
  const double escape = problem.escape_margin_mps();
  const detail::AxisSide plus = axis_side(pc_of, u, +1, has_2d ? b2.s_plus_mps : nan, g0, max_pc, escape, options);
  const detail::AxisSide minus = axis_side(pc_of, u, -1, has_2d ? b2.s_minus_mps : nan, g0, max_pc, escape, options);
  const std::string notes = detail::axis_side_note("+", plus) + ", " + detail::axis_side_note("-", minus);
  if (!plus.found && !minus.found)
    return failed_pc_method_burn(out, t_before_tca_s,
                                 "no burn along the axis below the escape margin " + format_shortest(escape) +
                                     " m/s brings " + pc_method_name(method) + " to max_pc " + format_shortest(max_pc) +
                                     " (" + notes + ")");
  const bool take_plus = plus.found && (!minus.found || plus.root.x <= -minus.root.x);
  const detail::AxisSide& side = take_plus ? plus : minus;
  const double s = side.root.x;
  out.pc_after = pc_of(s * u);
  const bool ok = pc_of.ok;
  double pc_below = nan;
  if (ok && out.pc_after < options.jump_fraction * max_pc)
    pc_below = pc_of((take_plus ? side.root.lo : side.root.hi) * u);
  const std::string refused = refused_pc_after(method, out.pc_after, ok, max_pc, pc_below, std::abs(s), options);
  if (!refused.empty()) return failed_pc_method_burn(out, t_before_tca_s, refused);
  set_found_burn(problem, t_before_tca_s, s * u,
                 std::string(pc_method_name(method)) + " burn along the axis: the nearer end of the violating " +
                     "interval (" + notes + "), least |s| if " + pc_method_name(method) +
                     " crosses max_pc once on each side (not proven)",
                 out.burn);
  return out;
}

}  // namespace detail

}  // namespace cavoid
