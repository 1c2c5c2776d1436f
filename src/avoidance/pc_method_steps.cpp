// The steps shared by the burns sized on Nc2D / Nc3D; see pc_method_steps.hpp.
#include "pc_method_steps.hpp"

#include <limits>

#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/pc_method_constraints.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"

namespace cavoid::detail {

double MethodPc::operator()(const Vector3d& dv_rtn_mps) {
  ++*evaluations_;
  if (error_.none()) return pc_after_burn(problem_, conjunction_, method_, t_, dv_rtn_mps, options_, &ok);
  return pc_after_burn_with_error(problem_, conjunction_, method_, t_, dv_rtn_mps, error_, options_, &ok);
}

void check_pc_method_inputs(const AvoidanceProblem& problem, PcMethod method, const PcMethodManoeuvreOptions& options) {
  if (method != PcMethod::pc2d && problem.requirement().kind != AvoidanceRequirement::Kind::max_pc)
    throw invalid_argument(std::string("pc method ") + pc_method_name(method) +
                           " needs a Pc requirement (max_pc), not a miss distance");
  require_positive("scale_tolerance", options.scale_tolerance);
  if (!(options.growth > 1.0)) throw_invalid("growth", options.growth, "must be > 1");
  require_positive("initial_scale_mps", options.initial_scale_mps);
}

bool method_pc_before(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                      double t_before_tca_s, const PcMethodManoeuvreOptions& options, PcMethodBurn& out) {
  MethodPc pc_of(problem, conjunction, method, t_before_tca_s, options, &out.evaluations);
  out.pc_before = pc_of(Vector3d::Zero());
  // Not converged: not known (an empty pc_before cell), not the method's unconverged value.
  if (!pc_of.ok) out.pc_before = std::numeric_limits<double>::quiet_NaN();
  return pc_of.ok;
}

PcMethodBurn failed_pc_method_burn(PcMethodBurn out, double t_before_tca_s, const std::string& why) {
  out.burn = AvoidanceBurn{};
  out.burn.t_before_tca_s = t_before_tca_s;
  out.burn.status = PlanStatus::failed;
  out.burn.message = why;
  return out;
}

PcMethodBurn unburnt_pc_method_burn(const AvoidanceProblem& problem, PcMethodBurn out, double t_before_tca_s,
                                    const std::string& message) {
  out.burn = unburnt_avoidance_burn(problem, t_before_tca_s);
  out.burn.message = message;
  out.pc_after = out.pc_before;
  return out;
}

std::string refused_pc_after(PcMethod method, double pc_after, bool ok, double max_pc, double pc_below,
                             double dv_norm_mps, const PcMethodManoeuvreOptions& options) {
  const std::string name = pc_method_name(method);
  if (!ok || !(pc_after <= max_pc))
    return name + " after the burn is " + format_shortest(pc_after) + (ok ? " (above max_pc)" : " (not converged)") +
           " on re-evaluation";
  // A continuous Pc is near max_pc at the end of the search; one that jumps across it (from
  // above max_pc to orders of magnitude below within the scale tolerance) is not a Pc a burn
  // can be sized on (seen for Nc3D of 000048901..., docs/conjunction.md section 9).
  if (pc_after < options.jump_fraction * max_pc)
    return name + " jumps across max_pc " + format_shortest(max_pc) + " within the scale tolerance (from " +
           format_shortest(pc_below) + " to " + format_shortest(pc_after) + " at |dv| " + format_shortest(dv_norm_mps) +
           " m/s): the method is discontinuous here, no burn is sized on it";
  return {};
}

void set_found_burn(const AvoidanceProblem& problem, double t_before_tca_s, const Vector3d& dv_rtn_mps,
                    const std::string& message, AvoidanceBurn& b) {
  // + 0: no -0 components in the output (an axis burn of negative s along a unit axis).
  b = avoidance_burn_at(problem, t_before_tca_s, Vector3d(dv_rtn_mps.array() + 0.0));
  b.status = PlanStatus::uncertified;
  b.message = message;
}

}  // namespace cavoid::detail
