// The trigger, blackouts, fixed axis and execution error of one Nc2D / Nc3D plan, combined;
// see pc_method_constraints.hpp.
#include "cavoid/avoidance/pc_method_constraints.hpp"

#include <exception>
#include <limits>

#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "pc_method_steps.hpp"

namespace cavoid {

namespace {

/// Throws cavoid::invalid_argument for what the constrained plan does not take.
void check_constrained_inputs(const AvoidanceProblem& problem, PcMethod method, const PcMethodConstraints& c,
                              const PcMethodManoeuvreOptions& options) {
  if (method == PcMethod::pc2d)
    throw invalid_argument(
        "plan_pc_method_constrained_burn: the 2-D method's constraints are the 2-D planners' "
        "(operational_constraints.hpp, with a certificate)");
  detail::check_pc_method_inputs(problem, method, options);
  c.operations.validate(problem.requirement().max_pc);
  c.error.validate();
  if (c.axis) normalised_thrust_axis(*c.axis);
}

/// The blackout plan at t: no burn, no evaluation (pc_before, pc_after NaN).
PcMethodBurn blackout_pc_method_burn(const AvoidanceProblem& problem, PcMethod method, double t) {
  PcMethodBurn out;
  out.method = method;
  out.burn = unburnt_avoidance_burn(problem, t);
  out.burn.status = PlanStatus::blackout;
  out.burn.message = "burn time inside a blackout window";
  out.pc_before = out.pc_after = std::numeric_limits<double>::quiet_NaN();
  return out;
}

/// The burn for a triggered conjunction (out.pc_before set): the free direction or the axis,
/// then, with an execution error, its first crossing along that burn's direction.
PcMethodBurn triggered_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, double t,
                            const PcMethodConstraints& c, const PcMethodManoeuvreOptions& options, PcMethodBurn out) {
  const PcMethodBurn without =
      c.axis ? detail::axis_pc_method_burn(problem, conjunction, t, normalised_thrust_axis(*c.axis), options, out)
             : detail::free_direction_pc_method_burn(problem, conjunction, t, options, out);
  if (c.error.none()) return without;
  return detail::error_pc_method_burn(problem, conjunction, t, c.error, without, c.axis.has_value(), options);
}

}  // namespace

PcMethodBurn plan_pc_method_constrained_burn(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                             PcMethod method, double t_before_tca_s,
                                             const PcMethodConstraints& constraints,
                                             const PcMethodManoeuvreOptions& options) {
  check_constrained_inputs(problem, method, constraints, options);
  problem.check_burn_time(t_before_tca_s);
  if (constraints.operations.blacked_out(t_before_tca_s))
    return blackout_pc_method_burn(problem, method, t_before_tca_s);
  PcMethodBurn out;
  out.method = method;
  const std::string name = pc_method_name(method);
  try {
    if (!detail::method_pc_before(problem, conjunction, method, t_before_tca_s, options, out))
      return detail::failed_pc_method_burn(out, t_before_tca_s, name + " did not converge before the burn");
    const double max_pc = problem.requirement().max_pc;
    if (!constraints.operations.triggered(out.pc_before, out.pc_before > max_pc)) {
      PcMethodBurn none = detail::unburnt_pc_method_burn(
          problem, out, t_before_tca_s,
          name + " Pc " + format_shortest(out.pc_before) + " is at or below the " +
              (constraints.operations.trigger_pc ? "trigger " + format_shortest(*constraints.operations.trigger_pc)
                                                 : "target max_pc " + format_shortest(max_pc)) +
              ": no burn");
      // No burn, so no execution error: the Pc without it is the Pc before.
      if (!constraints.error.none()) none.pc_after_without_error = none.pc_before;
      return none;
    }
    return triggered_burn(problem, conjunction, t_before_tca_s, constraints, options, out);
  } catch (const std::exception& e) {
    return detail::failed_pc_method_burn(out, t_before_tca_s, name + " planning failed: " + e.what());
  }
}

}  // namespace cavoid
