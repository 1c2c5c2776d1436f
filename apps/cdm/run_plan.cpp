#include "cdm/run_plan.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_oem.hpp"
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
  // nc2d, nc3d: one burn time along the 2-D plan's direction (plan_pc_method.hpp); auto (the
  // default) stays the 2-D several-file plan.
  if (in.pc_method == "nc2d" || in.pc_method == "nc3d")
    return run_plan_several_on_method(in, in.pc_method == "nc2d" ? PcMethod::nc2d : PcMethod::nc3d);
  if (in.nlopt) throw invalid_argument("--nlopt takes one FILE (plan was given several)");
  std::optional<PropellantModel> prop;
  if (!in.thruster.empty()) prop = PropellantModel{find_thruster(in.thruster), in.mass_kg.value_or(1.0)};
  // j2 by default, with or without the operational constraints (run_plan_several_operations).
  const Dynamics dynamics = plan_dynamics(in, false, "");
  check_from_h_for(dynamics, in);
  if (!in.oem.empty()) throw invalid_argument("--oem takes one FILE (plan was given several)");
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

/// plan with one FILE.
int run_plan_of_one(const PlanInputs& in) {
  const ExecutionError exec_error = execution_error(in);
  const bool best = in.best;
  const bool with_nlopt = in.nlopt;
  const auto req = requirement(in);
  const auto w = window(in);
  detail::require_positive("--step-s", in.step_s);
  const OperationalConstraints constraints = operational_constraints(in.operations, req, in.files.size());
  const std::optional<Vector3d> axis = thrust_axis(in.operations);
  if (in.operations.any() && in.restitution.requested())
    throw invalid_argument(
        "--trigger-pc, --blackout-h and --thrust-axis with a return (--restitution-*) are not "
        "implemented");
  if (axis && with_nlopt) throw invalid_argument("--nlopt checks a free direction: not with --thrust-axis");
  std::optional<PropellantModel> propellant;
  if (!in.thruster.empty()) propellant = PropellantModel{find_thruster(in.thruster), in.mass_kg.value_or(1.0)};
  const Conjunction c = read(in.files[0]);
  const double hbr = resolve_hbr(c, in.hbr_m);
  // A return takes kepler/j2 (CdmModelReturnRows); the joint optimum (--optimise-total) is CW only.
  const Dynamics dynamics = plan_dynamics(in, in.restitution.requested() && in.restitution.optimise_total,
                                          "--optimise-total (the joint avoidance + return optimum)");
  check_from_h_for(dynamics, in);
  const AvoidanceProblem problem = make_problem(c, hbr, req, in.object, dynamics, w);
  check_from_h(problem, in);
  const ExactAvoidancePlanner planner(problem);
  // With an execution error: the planner that includes it; none: today's plan.
  std::optional<ExecutionErrorPlanner> exec;
  if (!exec_error.none()) exec.emplace(planner.shared_problem(), exec_error);
  const Pc2dResult before = problem.pc(problem.miss_before_m());
  const PcMethod method = plan_pc_method(in.pc_method, c, hbr, before.pc, req);
  if (method != PcMethod::pc2d) return run_plan_on_method(in, method, c, problem, exec_error);
  // kepler, j2: every burn verified by nonlinear propagation and refined (docs/dynamics.md).
  std::unique_ptr<BurnVerifier> verifier;
  if (dynamics != Dynamics::cw)
    verifier = make_verifier(dynamics, c, hbr, req, in.object, w.t_max_before_tca_s, problem.shared_model());
  if (!in.oem.empty()) {
    if (!verifier) throw invalid_argument("--oem needs --dynamics kepler or j2 (the ephemeris is propagated)");
    if (!best && w.t_min_before_tca_s != w.t_max_before_tca_s)
      throw invalid_argument("--oem writes one burn: give --best or --from-h equal to --to-h");
  }
  std::optional<AvoidanceBurn> oem_burn;  // the row's refined burn, for --oem
  // The dynamics are verified to 72 h (docs/dynamics.md); beyond, the CDM's covariance, carried
  // and not propagated, is the larger error of any plan.
  constexpr double covariance_dominates_h = 72.0;
  if (verifier && in.from_h > covariance_dominates_h)
    std::cerr << program << ": warning: --from-h " << in.from_h << ": burns more than " << covariance_dominates_h
              << " h before TCA are verified against the dynamics only; the CDM covariance (not propagated) dominates "
                 "the error there (docs/dynamics.md, Limits)\n";
  std::optional<CdmRestitutionRows> returns;        // cw
  std::optional<CdmModelReturnRows> model_returns;  // kepler, j2: from the refined burn
  if (in.restitution.requested()) {
    const ReturnWindow return_window = cdm_return_window(in.restitution, problem.reference_orbit(), {});
    if (verifier)
      model_returns.emplace(dynamics, c, in.object, return_window, propellant);
    else
      returns.emplace(planner, return_window, in.restitution.optimise_total, propellant);
  }

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.propellant = propellant.has_value();
  layout.nlopt = with_nlopt;
  layout.restitution = returns.has_value() || model_returns.has_value();
  layout.verification = verifier != nullptr;
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  if (exec)
    for (const auto& col : execution_error_csv_columns()) csv.field(col);
  csv.field("pc_method");
  csv.end_row();
  int exit_status = exit_ok;
  // exec_burn: the row's plan with its execution error (pc_after includes it), for its columns.
  auto write = [&](AvoidanceBurn b, std::optional<double> prop, const PcRestitutionPlan* plan,
                   const ExecutionErrorBurn* exec_burn) {
    // kepler, j2: dv_* become the refined burn; pc_after and miss_after_m stay the linear model's.
    std::optional<RefinedBurn> refined;
    if (verifier && plan_has_burn(b.status)) {
      const double slope = linear_violation_slope(problem, b.t_before_tca_s, b.dv_rtn_mps);
      refined = exec
                    ? refine_with_execution_error(*verifier, problem, b.t_before_tca_s, b.dv_rtn_mps, exec_error, slope)
                    : verifier->refine(b.t_before_tca_s, b.dv_rtn_mps, slope);
      if (!refined->converged) {
        exit_status = exit_uncertified;
        std::cerr << program << ": t = " << b.t_before_tca_s << " s: verification: " << refined->message << "\n";
      }
      b.dv_rtn_mps = refined->dv_rtn_mps;
      b.dv_norm_mps = refined->dv_rtn_mps.norm();
      if (propellant) prop = propellant->propellant_kg(b.dv_norm_mps);
    }
    // kepler, j2 with a return: the return from the refined burn (no burn: empty cells, failed).
    std::optional<PcRestitutionPlan> model_plan;
    if (model_returns) {
      model_plan = refined ? model_returns->plan(b, *refined) : PcRestitutionPlan{};
      plan = &*model_plan;
    }
    if (plan_has_burn(b.status)) oem_burn = b;
    if (b.status == AvoidanceStatus::failed || b.status == AvoidanceStatus::uncertified) {
      exit_status = exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << plan_status_name(b.status) << ": " << b.message
                << "\n";
    }
    write_plan_csv_cells(csv, layout, b, before.pc, problem.miss_before_m().norm(), prop);
    if (with_nlopt && b.status == PlanStatus::blackout)
      csv.empty().field(std::string("blackout"));
    else if (with_nlopt)
      write_plan_csv_nlopt_cells(csv, b, solve_avoidance_nlopt(problem, BurnWindow::at(b.t_before_tca_s)));
    if (plan) {
      if (model_returns)
        model_returns->write_cells(csv, *plan);
      else
        returns->write_cells(csv, *plan);
      if (plan->status != SolveStatus::ok) {
        exit_status = exit_uncertified;
        std::cerr << program << ": t = " << b.t_before_tca_s << " s: return " << plan_status_name(plan->status) << ": "
                  << plan->message << "\n";
      }
    }
    if (verifier) write_plan_csv_verification_cells(csv, dynamics_name(dynamics), refined ? &*refined : nullptr);
    if (exec_burn) write_execution_error_csv_cells(csv, exec_error, *exec_burn);
    csv.field(pc_method_name(PcMethod::pc2d));
    csv.end_row();
  };
  // With a return: the row's plan, whose burn (the joint one with --optimise-total) the
  // avoidance columns describe.
  auto write_with_return = [&](const PcRestitutionPlan& plan) {
    std::optional<double> prop;
    if (propellant && plan.burn.status != AvoidanceStatus::failed)
      prop = propellant->propellant_kg(plan.burn.dv_norm_mps);
    write(plan.burn, prop, &plan, nullptr);
  };
  if (in.operations.any()) {
    plan_one_with_operations(problem, planner, constraints, axis, exec_error, w, in.step_s, best, propellant, program,
                             [&](const AvoidanceBurn& b, std::optional<double> prop, const ExecutionErrorBurn* e) {
                               write(b, prop, nullptr, e);
                             });
  } else if (best && returns) {
    write_with_return(returns->best_in(w, in.step_s));
  } else if (best && exec) {
    const ExecutionErrorBurn b = exec->best_in(w, in.step_s);
    std::optional<double> prop;
    if (propellant && b.status != AvoidanceStatus::failed) prop = propellant->propellant_kg(b.dv_norm_mps);
    write(b, prop, nullptr, &b);
  } else if (best) {
    const AvoidanceBurn b = planner.best_in(w, in.step_s);
    std::optional<double> prop;
    if (propellant && b.status != AvoidanceStatus::failed) prop = propellant->propellant_kg(b.dv_norm_mps);
    write(b, prop, nullptr, nullptr);
  } else if (exec) {
    sweep_plans(*exec, w, in.step_s, propellant, "TCA",
                [&](const PlanSweepRow<ExecutionErrorBurn>& r) { write(r.burn, r.propellant_kg, nullptr, &r.burn); });
  } else {
    sweep_avoidance(planner, w, in.step_s, propellant, [&](const AvoidanceSweepRow& r) {
      if (returns)
        write_with_return(returns->plan_at(r.burn.t_before_tca_s));
      else
        write(r.burn, r.propellant_kg, nullptr, nullptr);
    });
  }
  file.commit();
  if (!in.oem.empty()) {
    if (!oem_burn) throw no_solution("--oem: no burn was found, so there is no manoeuvred trajectory to write");
    write_oem(in.oem, c, in.object, dynamics, problem, *verifier, *oem_burn);
  }
  return exit_status;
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
