// A burn's execution error under Nc2D / Nc3D: its covariance at TCA, the method's Pc with it,
// and the scaling of a burn direction to meet max_pc with it; see pc_method_constraints.hpp.
#include <cmath>
#include <limits>

#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/avoidance/pc_method_constraints.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "pc_method_steps.hpp"

namespace cavoid {

Matrix6d burn_state_covariance_at_tca(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                      double t_before_tca_s, const Vector3d& dv_rtn_mps, const ExecutionError& error) {
  error.validate();
  problem.check_burn_time(t_before_tca_s);
  const ConjunctionObject& k = problem.manoeuvring_object() == 1 ? conjunction.object1 : conjunction.object2;
  const Matrix3d m = rtn_to_inertial(k.r_m, k.v_mps);
  const LinearTransitionModel& model = problem.model();
  // G = [M B(t); M D(t)]: the impulse's position and velocity change at TCA (as states_after_burn).
  Eigen::Matrix<double, 6, 3> g;
  g.topRows<3>() = m * model.position_from_impulse(t_before_tca_s);
  g.bottomRows<3>() = m * model.velocity_from_impulse(t_before_tca_s);
  const Matrix6d c = g * burn_covariance_rtn(dv_rtn_mps, error) * g.transpose();
  return 0.5 * (c + c.transpose());
}

double pc_after_burn_with_error(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                                double t_before_tca_s, const Vector3d& dv_rtn_mps, const ExecutionError& error,
                                const PcMethodManoeuvreOptions& options, bool* converged) {
  if (method == PcMethod::pc2d)
    throw invalid_argument("pc_after_burn_with_error: the 2-D Pc with execution error is pc_with_execution_error");
  Vector6d x1, x2;
  states_after_burn(problem, conjunction, t_before_tca_s, dv_rtn_mps, x1, x2);
  Matrix6d p1 = covariance_rtn_to_inertial(conjunction.object1);
  Matrix6d p2 = covariance_rtn_to_inertial(conjunction.object2);
  (problem.manoeuvring_object() == 1 ? p1 : p2) +=
      burn_state_covariance_at_tca(problem, conjunction, t_before_tca_s, dv_rtn_mps, error);
  return method_pc_of_states(method, x1, p1, x2, p2, problem.pc_kernel().hbr_m(), options, converged);
}

namespace detail {

namespace {

/// The first crossing of ln(Pc_err(s d) / max_pc) along unit d, s from s_ref / 64 (the scan of
/// ExecutionErrorOptions' defaults), up to the escape margin.
RayCrossing error_ray(MethodPc& pc_err, const Vector3d& d, double s_ref, double max_pc, double escape,
                      const PcMethodManoeuvreOptions& options) {
  const ExecutionErrorOptions scan;
  const auto g = [&](double s) {
    const double pc = pc_err(s * d);  // before reading pc_err.ok
    return log_pc_ratio(pc, pc_err.ok, max_pc);
  };
  return first_crossing(g, s_ref * scan.scan_start_fraction, scan.scan_ratio, escape, options.scale_tolerance);
}

}  // namespace

PcMethodBurn error_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                  double t_before_tca_s, const ExecutionError& error, const PcMethodBurn& without,
                                  bool both_signs, const PcMethodManoeuvreOptions& options) {
  PcMethodBurn out = without;  // pc_before, evaluations so far
  const PcMethod method = out.method;
  const std::string name = pc_method_name(method);
  if (without.burn.status == PlanStatus::failed)
    return failed_pc_method_burn(out, t_before_tca_s,
                                 "the plan without execution error failed: " + without.burn.message);
  const double max_pc = problem.requirement().max_pc, escape = problem.escape_margin_mps();
  const double s_ref = without.burn.dv_norm_mps;
  const Vector3d d = without.burn.dv_rtn_mps / s_ref;
  MethodPc pc_err(problem, conjunction, method, t_before_tca_s, options, &out.evaluations, error);
  const RayCrossing forward = error_ray(pc_err, d, s_ref, max_pc, escape, options);
  RayCrossing backward;
  if (both_signs) backward = error_ray(pc_err, -d, s_ref, max_pc, escape, options);
  if (!forward.found && !backward.found)
    return failed_pc_method_burn(out, t_before_tca_s,
                                 "with the execution error no burn below the escape margin " + format_shortest(escape) +
                                     " m/s along the direction of the plan without it" +
                                     (both_signs ? " (either sign)" : "") + " brings " + name + " to max_pc " +
                                     format_shortest(max_pc));
  const bool take_forward = forward.found && (!backward.found || forward.s <= backward.s);
  const Vector3d dv = (take_forward ? forward.s : -backward.s) * d;
  out.pc_after = pc_err(dv);
  const bool ok = pc_err.ok;
  const std::string refused =
      refused_pc_after(method, out.pc_after, ok, max_pc, std::numeric_limits<double>::quiet_NaN(), dv.norm(), options);
  if (!refused.empty()) return failed_pc_method_burn(out, t_before_tca_s, refused + " (with the execution error)");
  MethodPc pc_plain(problem, conjunction, method, t_before_tca_s, options, &out.evaluations);
  out.pc_after_without_error = pc_plain(dv);
  set_found_burn(problem, t_before_tca_s, dv,
                 name +
                     " burn with the execution error: the first crossing of max_pc along the direction of the plan " +
                     "without it (" + format_shortest(s_ref) + " m/s; " +
                     (both_signs ? "+- the axis" : "direction not optimised with the error") +
                     "), feasible, re-evaluated; not a certified minimum",
                 out.burn);
  return out;
}

}  // namespace detail

}  // namespace cavoid
