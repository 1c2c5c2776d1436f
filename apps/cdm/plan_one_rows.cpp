#include "cdm/plan_one_rows.hpp"

#include <iostream>
#include <string>

#include "cdm/common.hpp"

namespace cavoid::cli::cdm {

OnePlanRows::OnePlanRows(const OnePlanContext& context, std::ostream& out) : c_(context), csv_(out) {
  layout_.propellant = c_.propellant.has_value();
  layout_.nlopt = c_.with_nlopt;
  layout_.restitution = c_.returns.any();
  layout_.verification = c_.verifier != nullptr;
  for (const auto& col : plan_csv_columns(layout_)) csv_.field(col);
  if (c_.with_exec)
    for (const auto& col : execution_error_csv_columns()) csv_.field(col);
  csv_.field("pc_method");
  csv_.end_row();
}

// kepler, j2: dv_* become the refined burn; pc_after and miss_after_m stay the linear model's.
std::optional<RefinedBurn> OnePlanRows::refine(AvoidanceBurn& b, std::optional<double>& prop) {
  if (!c_.verifier || !plan_has_burn(b.status)) return std::nullopt;
  const double slope = linear_violation_slope(c_.problem, b.t_before_tca_s, b.dv_rtn_mps);
  RefinedBurn refined = c_.with_exec ? refine_with_execution_error(*c_.verifier, c_.problem, b.t_before_tca_s,
                                                                   b.dv_rtn_mps, c_.exec_error, slope)
                                     : c_.verifier->refine(b.t_before_tca_s, b.dv_rtn_mps, slope);
  // Under the trigger no burn is needed while the verified Pc is at or below it.
  const bool trigger_holds = b.status == PlanStatus::not_needed && c_.trigger_pc && refined.encounter.found &&
                             refined.encounter.pc <= *c_.trigger_pc;
  if (!refined.converged && !trigger_holds) {
    exit_status_ = exit_uncertified;
    std::cerr << program << ": t = " << b.t_before_tca_s << " s: verification: " << refined.message << "\n";
  }
  b.dv_rtn_mps = refined.dv_rtn_mps;
  b.dv_norm_mps = refined.dv_rtn_mps.norm();
  if (c_.propellant) prop = c_.propellant->propellant_kg(b.dv_norm_mps);
  return refined;
}

bool OnePlanRows::without_return(const AvoidanceBurn& b) const {
  return c_.operations && (b.status == PlanStatus::not_needed || b.status == PlanStatus::blackout);
}

// The return cells of a row with a return: the plan's, or none (without_return).
void OnePlanRows::write_return(const AvoidanceBurn& b, const PcRestitutionPlan* plan) {
  if (!plan) {
    write_no_return_cells(csv_, b.status, c_.propellant);
    return;
  }
  if (c_.returns.model)
    c_.returns.model->write_cells(csv_, *plan);
  else
    c_.returns.cw->write_cells(csv_, *plan);
  if (plan->status != SolveStatus::ok) {
    exit_status_ = exit_uncertified;
    std::cerr << program << ": t = " << b.t_before_tca_s << " s: return " << plan_status_name(plan->status) << ": "
              << plan->message << "\n";
  }
}

void OnePlanRows::write(AvoidanceBurn b, std::optional<double> prop, const PcRestitutionPlan* plan,
                        const ExecutionErrorBurn* exec_burn) {
  const std::optional<RefinedBurn> refined = refine(b, prop);
  // kepler, j2 with a return: the return from the refined burn (no burn: empty cells, failed).
  std::optional<PcRestitutionPlan> model_plan;
  if (c_.returns.model && !without_return(b)) {
    model_plan = refined ? c_.returns.model->plan(b, *refined) : PcRestitutionPlan{};
    plan = &*model_plan;
  }
  if (plan_has_burn(b.status)) oem_burn_ = b;
  if (b.status == AvoidanceStatus::failed || b.status == AvoidanceStatus::uncertified) {
    exit_status_ = exit_uncertified;
    std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << plan_status_name(b.status) << ": " << b.message
              << "\n";
  }
  write_plan_csv_cells(csv_, layout_, b, c_.pc_before, c_.problem.miss_before_m().norm(), prop);
  if (c_.with_nlopt && b.status == PlanStatus::blackout)
    csv_.empty().field(std::string("blackout"));
  else if (c_.with_nlopt)
    write_plan_csv_nlopt_cells(csv_, b, nlopt_cross_check(b, c_.problem.model(), PcCriterion(c_.problem)).nlopt);
  if (layout_.restitution) write_return(b, plan);
  if (c_.verifier) write_plan_csv_verification_cells(csv_, dynamics_name(c_.dynamics), refined ? &*refined : nullptr);
  if (exec_burn) write_execution_error_csv_cells(csv_, c_.exec_error, *exec_burn);
  csv_.field(pc_method_name(PcMethod::pc2d));
  csv_.end_row();
}

void OnePlanRows::write_with_return(const PcRestitutionPlan& plan) {
  std::optional<double> prop;
  if (c_.propellant && plan.burn.status != AvoidanceStatus::failed)
    prop = c_.propellant->propellant_kg(plan.burn.dv_norm_mps);
  write(plan.burn, prop, &plan, nullptr);
}

// cw with a return: the return after the constrained burn (the fixed-axis one with
// --thrust-axis); kepler / j2 plan theirs in write from the refined burn.
void OnePlanRows::write_constrained(const AvoidanceBurn& b, std::optional<double> prop,
                                    const ExecutionErrorBurn* exec_burn) {
  if (c_.returns.cw && !without_return(b)) {
    const PcRestitutionPlan plan = c_.returns.cw->after(b);
    write(b, prop, &plan, exec_burn);
  } else {
    write(b, prop, nullptr, exec_burn);
  }
}

}  // namespace cavoid::cli::cdm
