#include "cdm/run_plan.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_oem.hpp"
#include "cdm/plan_one_rows.hpp"
#include "cdm/plan_operations.hpp"
#include "cdm/plan_pc_method.hpp"
#include "cdm/plan_restitution.hpp"
#include "cdm/plan_several.hpp"
#include "cdm/plan_several_execution_error.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"

namespace cavoid::cli::cdm {

namespace {

/// --execution-error-pct, --pointing-error-deg as the library's ExecutionError, checked with
/// the options' names, and refused with what they do not combine with.
ExecutionError execution_error(const PlanInputs& in) {
  if (!(std::isfinite(in.execution_error_pct) && in.execution_error_pct >= 0.0 &&
        in.execution_error_pct <= 100.0 * ExecutionError::max_magnitude_fraction))
    detail::throw_invalid("--execution-error-pct", in.execution_error_pct, "must be in [0, 100] (per cent of |dv|)");
  const double max_deg = ExecutionError::max_pointing_rad * 180.0 / constants::pi;
  if (!(std::isfinite(in.pointing_error_deg) && in.pointing_error_deg >= 0.0 && in.pointing_error_deg <= max_deg))
    detail::throw_invalid("--pointing-error-deg", in.pointing_error_deg,
                          "must be in [0, " + detail::format_value(max_deg) + "] deg (the small-angle model's limit)");
  const ExecutionError e{in.execution_error_pct / 100.0, in.pointing_error_deg * constants::pi / 180.0};
  if (!e.none()) {
    if (in.min_miss_m)
      throw invalid_argument(
          "--execution-error-pct/--pointing-error-deg need a Pc threshold (--max-pc), not --min-miss-m: a miss "
          "distance has no covariance to add the burn's error to");
    if (in.nlopt) throw invalid_argument("--nlopt does not take --execution-error-pct/--pointing-error-deg");
    if (in.restitution.requested())
      throw invalid_argument("a return (--restitution-*) does not take --execution-error-pct/--pointing-error-deg");
  }
  return e;
}

/// plan with several FILEs: the options checked, then run_plan_several.
int run_plan_of_several(const PlanInputs& in) {
  const ExecutionError exec_error = execution_error(in);
  // nc2d, nc3d, or auto where a FILE's recommended method is one of them: one burn time along
  // the 2-D plan's direction (plan_pc_method.hpp); every FILE 2d: the 2-D several-file plan.
  // One-FILE options first, whatever the method (a method plan would advise --pc-method 2d,
  // which refuses them too).
  if (in.nlopt) throw invalid_argument("--nlopt takes one FILE (plan was given several)");
  if (!in.oem.empty()) throw invalid_argument("--oem takes one FILE (plan was given several)");
  const std::vector<PcMethod> methods = plan_pc_methods_several(in);
  if (std::any_of(methods.begin(), methods.end(), [](PcMethod m) { return m != PcMethod::pc2d; }))
    return run_plan_several_on_method(in, methods);
  std::optional<PropellantModel> prop;
  if (!in.thruster.empty()) prop = PropellantModel{find_thruster(in.thruster), in.mass_kg.value_or(1.0)};
  // j2 by default, with or without the operational constraints (run_plan_several_operations).
  const Dynamics dynamics = plan_dynamics(in, false, "");
  check_from_h_for(dynamics, in);
  if (!exec_error.none()) {
    // kepler, j2: verified with the burn covariance (SeveralBurnVerifier, docs/conjunction.md).
    const AvoidanceRequirement req = requirement(in);
    return run_plan_several_execution_error(
        {{in.files, in.hbr_m, req, window(in), in.step_s, in.object, in.out, in.best, prop, dynamics},
         operational_constraints(in.operations, req, in.files.size()),
         in.operations.aggregate_pc,
         thrust_axis(in.operations)},
        exec_error);
  }
  if (in.operations.any()) {
    const AvoidanceRequirement req = requirement(in);
    return run_plan_several_operations(
        {{in.files, in.hbr_m, req, window(in), in.step_s, in.object, in.out, in.best, prop, dynamics},
         operational_constraints(in.operations, req, in.files.size()),
         in.operations.aggregate_pc,
         thrust_axis(in.operations)});
  }
  return run_plan_several(
      {in.files, in.hbr_m, requirement(in), window(in), in.step_s, in.object, in.out, in.best, prop, dynamics});
}

/// The one-FILE plan's options that need no CDM, checked in the order they are refused.
struct OnePlanOptions {
  ExecutionError exec_error;
  AvoidanceRequirement req;
  BurnWindow w;
  OperationalConstraints constraints;
  std::optional<Vector3d> axis;
  std::optional<PropellantModel> propellant;
};

OnePlanOptions one_plan_options(const PlanInputs& in) {
  OnePlanOptions o;
  o.exec_error = execution_error(in);
  o.req = requirement(in);
  o.w = window(in);
  detail::require_positive("--step-s", in.step_s);
  o.constraints = operational_constraints(in.operations, o.req, in.files.size());
  o.axis = thrust_axis(in.operations);
  if (in.operations.any() && in.restitution.requested() && in.restitution.optimise_total)
    throw invalid_argument(
        "--optimise-total (the joint avoidance + return optimum) with --trigger-pc, --blackout-h or --thrust-axis "
        "is not implemented: without --optimise-total the return is planned after the constrained burn");
  if (o.axis && in.nlopt) throw invalid_argument("--nlopt checks a free direction: not with --thrust-axis");
  if (!in.thruster.empty()) o.propellant = PropellantModel{find_thruster(in.thruster), in.mass_kg.value_or(1.0)};
  return o;
}

/// kepler, j2: every burn verified by nonlinear propagation and refined (docs/dynamics.md);
/// nullptr under cw. With the checks of --oem and the warning on burns beyond 72 h.
std::unique_ptr<BurnVerifier> one_plan_verifier(const PlanInputs& in, Dynamics dynamics, const Conjunction& c,
                                                double hbr, const OnePlanOptions& o, const AvoidanceProblem& problem) {
  std::unique_ptr<BurnVerifier> verifier;
  if (dynamics != Dynamics::cw)
    verifier = make_verifier(dynamics, c, hbr, o.req, in.object, o.w.t_max_before_tca_s, problem.shared_model());
  if (!in.oem.empty()) {
    if (!verifier) throw invalid_argument("--oem needs --dynamics kepler or j2 (the ephemeris is propagated)");
    if (!in.best && o.w.t_min_before_tca_s != o.w.t_max_before_tca_s)
      throw invalid_argument("--oem writes one burn: give --best or --from-h equal to --to-h");
  }
  // The dynamics are verified to 72 h (docs/dynamics.md); beyond, the CDM's covariance, carried
  // and not propagated, is the larger error of any plan.
  constexpr double covariance_dominates_h = 72.0;
  if (verifier && in.from_h > covariance_dominates_h)
    std::cerr << program << ": warning: --from-h " << in.from_h << ": burns more than " << covariance_dominates_h
              << " h before TCA are verified against the dynamics only; the CDM covariance (not propagated) dominates "
                 "the error there (docs/dynamics.md, Limits)\n";
  return verifier;
}

/// The return after each row's burn (--restitution-*): CW from the planner, or kepler / j2
/// from the refined burn (CdmModelReturnRows).
void make_returns(OnePlanReturns& returns, const PlanInputs& in, Dynamics dynamics, const Conjunction& c,
                  const AvoidanceProblem& problem, const ExactAvoidancePlanner& planner,
                  const std::optional<PropellantModel>& propellant, bool with_verifier) {
  if (!in.restitution.requested()) return;
  const ReturnWindow return_window = cdm_return_window(in.restitution, problem.reference_orbit(), {});
  if (with_verifier)
    returns.model.emplace(dynamics, c, in.object, return_window, propellant);
  else
    returns.cw.emplace(planner, return_window, in.restitution.optimise_total, propellant);
}

/// The propellant of a planned burn, none when it failed.
template <class Burn>
std::optional<double> propellant_of(const std::optional<PropellantModel>& propellant, const Burn& b) {
  if (propellant && b.status != AvoidanceStatus::failed) return propellant->propellant_kg(b.dv_norm_mps);
  return std::nullopt;
}

/// The rows of the one-FILE plan: under the operational constraints, the best time, or the
/// sweep over the window; each with its return and execution error as asked.
void write_one_plan_rows(OnePlanRows& rows, const PlanInputs& in, const OnePlanOptions& o,
                         const AvoidanceProblem& problem, const ExactAvoidancePlanner& planner,
                         const std::optional<ExecutionErrorPlanner>& exec, const OnePlanReturns& returns) {
  if (in.operations.any()) {
    plan_one_with_operations(problem, planner, o.constraints, o.axis, o.exec_error, o.w, in.step_s, in.best,
                             o.propellant, program,
                             [&](const AvoidanceBurn& b, std::optional<double> prop, const ExecutionErrorBurn* e) {
                               rows.write_constrained(b, prop, e);
                             });
  } else if (in.best && returns.cw) {
    rows.write_with_return(returns.cw->best_in(o.w, in.step_s));
  } else if (in.best && exec) {
    const ExecutionErrorBurn b = exec->best_in(o.w, in.step_s);
    rows.write(b, propellant_of(o.propellant, b), nullptr, &b);
  } else if (in.best) {
    const AvoidanceBurn b = planner.best_in(o.w, in.step_s);
    rows.write(b, propellant_of(o.propellant, b), nullptr, nullptr);
  } else if (exec) {
    sweep_plans(*exec, o.w, in.step_s, o.propellant, "TCA", [&](const PlanSweepRow<ExecutionErrorBurn>& r) {
      rows.write(r.burn, r.propellant_kg, nullptr, &r.burn);
    });
  } else {
    sweep_avoidance(planner, o.w, in.step_s, o.propellant, [&](const AvoidanceSweepRow& r) {
      if (returns.cw)
        rows.write_with_return(returns.cw->plan_at(r.burn.t_before_tca_s));
      else
        rows.write(r.burn, r.propellant_kg, nullptr, nullptr);
    });
  }
}

/// plan with one FILE: the options, the problem and its planners, then the rows, then --oem.
int run_plan_of_one(const PlanInputs& in) {
  const OnePlanOptions o = one_plan_options(in);
  const Conjunction c = read(in.files[0]);
  const double hbr = resolve_hbr(c, in.hbr_m);
  // A return takes kepler/j2 (CdmModelReturnRows); the joint optimum (--optimise-total) is CW only.
  const Dynamics dynamics = plan_dynamics(in, in.restitution.requested() && in.restitution.optimise_total,
                                          "--optimise-total (the joint avoidance + return optimum)");
  check_from_h_for(dynamics, in);
  const AvoidanceProblem problem = make_problem(c, hbr, o.req, in.object, dynamics, o.w);
  check_from_h(problem, in);
  const ExactAvoidancePlanner planner(problem);
  // With an execution error: the planner that includes it; none: today's plan.
  std::optional<ExecutionErrorPlanner> exec;
  if (!o.exec_error.none()) exec.emplace(planner.shared_problem(), o.exec_error);
  const Pc2dResult before = problem.pc(problem.miss_before_m());
  const PcMethod method = plan_pc_method(in.pc_method, c, hbr, before.pc, o.req);
  if (method != PcMethod::pc2d) return run_plan_on_method(in, method, c, problem, o.exec_error);
  const std::unique_ptr<BurnVerifier> verifier = one_plan_verifier(in, dynamics, c, hbr, o, problem);
  OnePlanReturns returns;
  make_returns(returns, in, dynamics, c, problem, planner, o.propellant, verifier != nullptr);

  AtomicOutputFile file(in.out);
  const OnePlanContext context{problem,
                               dynamics,
                               verifier.get(),
                               o.exec_error,
                               exec.has_value(),
                               in.nlopt,
                               in.operations.any(),
                               o.constraints.trigger_pc,
                               o.propellant,
                               returns,
                               before.pc};
  OnePlanRows rows(context, file.stream());
  write_one_plan_rows(rows, in, o, problem, planner, exec, returns);
  file.commit();
  if (!in.oem.empty()) {
    if (!rows.oem_burn()) throw no_solution("--oem: no burn was found, so there is no manoeuvred trajectory to write");
    write_oem(in.oem, c, in.object, dynamics, problem, *verifier, *rows.oem_burn());
  }
  return rows.exit_status();
}

}  // namespace

int run_plan(const PlanInputs& given) {
  PlanInputs in = given;
  static_cast<ProblemInputs&>(in) = expand_cdm_paths(given);
  if (in.restitution.requested()) require_one_file(in.files.size());
  refuse_output_over_inputs(in.out, in.files);
  if (in.files.size() > 1) return run_plan_of_several(in);
  return run_plan_of_one(in);
}

}  // namespace cavoid::cli::cdm
