// The trigger, blackouts, fixed axis and execution error of one several-conjunction Nc2D /
// Nc3D plan, combined; see pc_method_several_constraints.hpp.
#include "cavoid/avoidance/pc_method_several_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "pc_method_several_steps.hpp"
#include "pc_method_steps.hpp"

namespace cavoid {

namespace {

using PlanBurn = PcMethodSeveralConstrainedBurn;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// The inputs of the plan; what plan_pc_method_several_burn does not check is checked here.
struct Inputs {
  const MultiConjunctionPlanner& planner;
  const std::vector<Conjunction>& conjunctions;
  const std::vector<PcMethod>& methods;
  double t;
  bool aggregate;
  const PcMethodSeveralConstraints& c;
  const PcMethodManoeuvreOptions& options;
  double max_pc;
};

void check_inputs(const Inputs& in) {
  detail::check_several_inputs(in.planner, in.conjunctions, in.methods, in.t, in.options);
  in.c.operations.validate(in.max_pc);
  in.c.error.validate();
  if (in.c.axis) normalised_thrust_axis(*in.c.axis);
  if (!in.c.error.none())
    for (PcMethod m : in.methods)
      if (m == PcMethod::pc2d)
        throw invalid_argument(
            "plan_pc_method_several_constrained_burn: an execution error with the 2-D method is "
            "SeveralExecutionErrorPlanner's (several_execution_error.hpp)");
}

/// No burn at t (dv 0) with `status` and `message`; conjunction i's Pc before (and after) the
/// burn pc_before[i] (NaN: not evaluated).
PlanBurn unburnt(const Inputs& in, const std::vector<double>& pc_before, PlanStatus status, const std::string& message,
                 PlanBurn out) {
  detail::set_several_outcomes(in.planner, in.t, Vector3d::Zero(), pc_before, pc_before, out.burn);
  out.burn.status = status;
  out.burn.message = message;
  out.pc_after = out.pc_before;
  out.pc_after_without_error.clear();
  // not_needed: no burn, so no execution error; the Pc_i without it are the Pc_i before (as the
  // 2-D several-conjunction plan writes them).
  if (status == PlanStatus::not_needed && !in.c.error.none()) out.pc_after_without_error = pc_before;
  return out;
}

detail::AxisSide axis_side(const Inputs& in, detail::SeveralMethodPc& f, const Vector3d& u, int sign, double g0,
                           double escape) {
  const auto g = [&](double s) {
    const double pc = f(s * u);  // before reading f.ok
    return detail::log_pc_ratio(pc, f.ok, in.max_pc);
  };
  return detail::axis_side_of(g, g0, sign, in.options.initial_scale_mps, escape, in.options);
}

/// The fixed-axis burn (the file comment) for F(0) > max_pc, f.pc the Pc_i before the burn.
PlanBurn axis_burn(const Inputs& in, detail::SeveralMethodPc& f, const Vector3d& u, PlanBurn out) {
  const std::vector<double> before = f.pc;
  const double escape = detail::largest_escape_margin(in.planner);
  const double g0 = detail::log_pc_ratio(out.pc_before, true, in.max_pc);
  const detail::AxisSide plus = axis_side(in, f, u, +1, g0, escape), minus = axis_side(in, f, u, -1, g0, escape);
  const std::string notes = detail::axis_side_note("+", plus) + ", " + detail::axis_side_note("-", minus);
  if (!plus.found && !minus.found)
    return unburnt(in, before, PlanStatus::failed,
                   "no burn along the axis below the escape margin " + format_shortest(escape) + " m/s meets max_pc " +
                       format_shortest(in.max_pc) + " (" + notes + ")",
                   out);
  const bool take_plus = plus.found && (!minus.found || plus.root.x <= -minus.root.x);
  const detail::AxisSide& side = take_plus ? plus : minus;
  const Vector3d dv = (side.root.x * u).array() + 0.0;  // + 0: no -0 components in the output
  out.pc_after = f(dv);                                 // re-evaluated
  const bool ok = f.ok;
  const std::vector<double> after = f.pc;
  double pc_below = nan;
  if (ok && out.pc_after < in.options.jump_fraction * in.max_pc)
    pc_below = f((take_plus ? side.root.lo : side.root.hi) * u);
  const std::string refused =
      detail::refused_pc_after(in.methods.front(), out.pc_after, ok, in.max_pc, pc_below, dv.norm(), in.options);
  if (!refused.empty()) return unburnt(in, before, PlanStatus::failed, refused + " (several conjunctions)", out);
  detail::set_several_outcomes(in.planner, in.t, dv, before, after, out.burn);
  out.burn.status = PlanStatus::uncertified;
  out.burn.message = "burn along the axis sized on the conjunctions' methods: the nearer end of the violating " +
                     std::string("interval (") + notes + "), least |s| if F crosses max_pc once on each side " +
                     "(not proven)";
  return out;
}

/// The first crossing of ln(F_err(s d) / max_pc) along unit d from s_ref / 64 (the scan of
/// ExecutionErrorOptions' defaults) up to the largest escape margin.
RayCrossing error_ray(const Inputs& in, detail::SeveralMethodPc& f_err, const Vector3d& d, double s_ref) {
  const ExecutionErrorOptions scan;
  const auto g = [&](double s) {
    const double pc = f_err(s * d);  // before reading f_err.ok
    return detail::log_pc_ratio(pc, f_err.ok, in.max_pc);
  };
  return detail::first_crossing(g, s_ref * scan.scan_start_fraction, scan.scan_ratio,
                                detail::largest_escape_margin(in.planner), in.options.scale_tolerance);
}

/// The burn with the execution error along the direction of `without` (its burn found; both
/// signs with an axis); `before` the Pc_i before the burn.
PlanBurn error_burn(const Inputs& in, const std::vector<double>& before, int* evaluations, PlanBurn out) {
  const std::string without = "the plan without the execution error";
  const double s_ref = out.burn.dv_norm_mps;
  const Vector3d d = out.burn.dv_rtn_mps / s_ref;
  detail::SeveralMethodPc f_err(in.planner, in.conjunctions, in.methods, in.t, in.aggregate, in.options, evaluations,
                                in.c.error);
  const bool both_signs = in.c.axis.has_value();
  const RayCrossing forward = error_ray(in, f_err, d, s_ref);
  const RayCrossing backward = both_signs ? error_ray(in, f_err, -d, s_ref) : RayCrossing{};
  if (!forward.found && !backward.found)
    return unburnt(in, before, PlanStatus::failed,
                   "with the execution error no burn below the escape margin along the direction of " + without +
                       (both_signs ? " (either sign)" : "") + " meets max_pc " + format_shortest(in.max_pc),
                   out);
  const bool take_forward = forward.found && (!backward.found || forward.s <= backward.s);
  const Vector3d dv = (take_forward ? forward.s : -backward.s) * d;
  out.pc_after = f_err(dv);  // re-evaluated
  const std::vector<double> after = f_err.pc;
  const std::string refused =
      detail::refused_pc_after(in.methods.front(), out.pc_after, f_err.ok, in.max_pc, nan, dv.norm(), in.options);
  if (!refused.empty())
    return unburnt(in, before, PlanStatus::failed, refused + " (several conjunctions, with the execution error)", out);
  detail::SeveralMethodPc f_plain(in.planner, in.conjunctions, in.methods, in.t, in.aggregate, in.options, evaluations);
  f_plain(dv);
  detail::set_several_outcomes(in.planner, in.t, dv, before, after, out.burn);
  out.pc_after_without_error = f_plain.pc;
  out.burn.status = PlanStatus::uncertified;
  out.burn.message = "burn with the execution error sized on the conjunctions' methods: the first crossing of " +
                     std::string("max_pc along the direction of ") + without + " (" + format_shortest(s_ref) +
                     " m/s; " + (both_signs ? "+- the axis" : "direction not optimised with the error") +
                     "), feasible, re-evaluated; not a certified minimum";
  return out;
}

/// The plan once F(0) = out.pc_before is known (f.pc the Pc_i before): not_needed, or the
/// burn of the free direction or the axis, then with the error.
PlanBurn decided(const Inputs& in, detail::SeveralMethodPc& f, int* evaluations, PlanBurn out) {
  const std::vector<double> before = f.pc;
  const auto& ops = in.c.operations;
  if (!ops.triggered(out.pc_before, out.pc_before > in.max_pc))
    return unburnt(in, before, PlanStatus::not_needed,
                   std::string(in.aggregate ? "aggregate" : "largest") + " Pc " + format_shortest(out.pc_before) +
                       " is at or below the " +
                       (ops.trigger_pc ? "trigger " + format_shortest(*ops.trigger_pc)
                                       : "target max_pc " + format_shortest(in.max_pc)) +
                       ": no burn",
                   out);
  if (in.c.axis) {
    out = axis_burn(in, f, normalised_thrust_axis(*in.c.axis), out);
  } else {
    static_cast<PcMethodSeveralBurn&>(out) = detail::several_direction_burn(
        in.planner, f, in.t, in.max_pc, in.options, static_cast<const PcMethodSeveralBurn&>(out));
  }
  if (out.burn.status == PlanStatus::failed)
    return unburnt(in, before, PlanStatus::failed,
                   (in.c.error.none() ? "" : "the plan without the execution error failed: ") + out.burn.message, out);
  if (in.c.error.none()) return out;
  return error_burn(in, before, evaluations, out);
}

}  // namespace

PcMethodSeveralConstrainedBurn plan_pc_method_several_constrained_burn(const MultiConjunctionPlanner& planner,
                                                                       const std::vector<Conjunction>& conjunctions,
                                                                       const std::vector<PcMethod>& methods,
                                                                       double t_before_first_tca_s, bool aggregate,
                                                                       const PcMethodSeveralConstraints& constraints,
                                                                       const PcMethodManoeuvreOptions& options) {
  if (planner.size() == 0) throw invalid_argument("plan_pc_method_several_constrained_burn: no conjunction");
  const Inputs in{planner,   conjunctions, methods, t_before_first_tca_s,
                  aggregate, constraints,  options, planner.problem(0).requirement().max_pc};
  check_inputs(in);
  PlanBurn out;
  out.methods = methods;
  std::vector<double> before(planner.size(), nan);
  if (constraints.operations.blacked_out(in.t)) {
    out.pc_before = nan;
    return unburnt(in, before, PlanStatus::blackout, "burn time inside a blackout window", out);
  }
  int evaluations = 0;
  detail::SeveralMethodPc f(planner, conjunctions, methods, in.t, aggregate, options, &evaluations);
  PlanBurn r;
  try {
    out.pc_before = f(Vector3d::Zero());
    before = f.pc;
    if (!f.ok) {
      // A Pc that did not converge is not known: NaN (an empty CSV cell), and the FILEs named.
      for (std::size_t i = 0; i < before.size(); ++i)
        if (!f.converged[i]) before[i] = nan;
      r = unburnt(in, before, PlanStatus::failed, detail::not_converged_before(f.converged, methods), out);
    } else
      r = decided(in, f, &evaluations, out);
  } catch (const std::exception& e) {
    r = unburnt(in, before, PlanStatus::failed, std::string("planning failed: ") + e.what(), out);
  }
  r.evaluations = evaluations;
  return r;
}

}  // namespace cavoid
