#pragma once
// cavoid-cdm plan's return to the reference (--restitution-after-h, --restitution-within-h,
// --optimise-total; cli_restitution.hpp): the window's checks, and the plan and cells of each
// row. Kept out of run_plan.cpp so that run_plan only calls it; the --help footer is in help.cpp.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_restitution.hpp"

namespace cavoid::cli::cdm {

/// Several CDMs with a return: refused (one burn's return after several conjunctions is not
/// modelled).
inline void require_one_file(std::size_t files) {
  if (files > 1)
    throw invalid_argument(
        "--restitution-after-h with several CDMs (one return after several conjunctions) is not supported: give one "
        "FILE");
}

/// The return window of cavoid-cdm plan, checked as cavoid-sweep checks it (bad input, exit 2).
inline ReturnWindow cdm_return_window(const RestitutionOptionInputs& in, const CircularOrbit& orbit,
                                      const ReturnSearchOptions& search) {
  const ReturnWindow w = checked_return_window(in);
  check_return_grid(in, orbit, w, search);
  return w;
}

/// The return cells of a plan row (restitution_csv.hpp), CW or kepler / j2 alike; a plan without
/// a burn gets empty cells and return_status failed.
inline void write_return_cells(CsvWriter& csv, const PcRestitutionPlan& p,
                               const std::optional<PropellantModel>& propellant) {
  if (p.status == SolveStatus::failed) {
    for (std::size_t k = 0; k + 1 < restitution_csv_columns(false).size(); ++k) csv.empty();
    csv.field(std::string(status_name(SolveStatus::failed)));
    if (propellant) csv.empty();
    return;
  }
  std::optional<double> propellant_total;
  if (propellant) propellant_total = propellant->propellant_kg(p.dv_total_mps);
  write_restitution_csv_cells(csv, p.return_optimum.manoeuvre, p.dv_total_mps, p.status, propellant_total,
                              "t_before_tca_s = " + format_shortest(p.burn.t_before_tca_s));
}

/// The return cells of a row with no burn under the operational constraints (status
/// not_needed from --trigger-pc, or blackout): nothing to return from, so every cell is empty
/// but return_status, which repeats the row's status.
inline void write_no_return_cells(CsvWriter& csv, PlanStatus status, const std::optional<PropellantModel>& propellant) {
  for (std::size_t k = 0; k + 1 < restitution_csv_columns(false).size(); ++k) csv.empty();
  csv.field(std::string(plan_status_name(status)));
  if (propellant) csv.empty();
}

/// The return columns of one plan row (restitution_csv.hpp), and the row's plan.
class CdmRestitutionRows {
 public:
  CdmRestitutionRows(const ExactAvoidancePlanner& planner, const ReturnWindow& window, bool optimise_total,
                     const std::optional<PropellantModel>& propellant)
      : planner_(planner), window_(window), optimise_total_(optimise_total), propellant_(propellant) {}

  static std::vector<std::string> columns(bool with_propellant) { return restitution_csv_columns(with_propellant); }

  /// The plan at t: the minimum-|dv| burn and its return, or with optimise_total the joint
  /// optimum. Throws cavoid::no_solution when a burn exists but no return does, and
  /// cavoid::invalid_argument when the window is so short that the return needs c or more.
  PcRestitutionPlan plan_at(double t_before_tca_s) const {
    PcRestitutionPlan p = optimise_total_ ? plan_pc_minimum_total(planner_, t_before_tca_s, window_)
                                          : plan_pc_avoidance_then_return(planner_, t_before_tca_s, window_);
    return checked(std::move(p));
  }
  /// --best: by avoidance dv (the planner's best time), or with optimise_total the time of
  /// least minimum-|dv| burn + return, then the joint optimum there.
  PcRestitutionPlan best_in(const BurnWindow& window, double step_s) const {
    if (!optimise_total_)
      return checked(plan_pc_avoidance_then_return(planner_, planner_.best_in(window, step_s).t_before_tca_s, window_));
    const PcRestitutionPlan by_total = plan_pc_best_time_by_total(planner_, window, step_s, window_);
    return plan_at(by_total.burn.t_before_tca_s);
  }

  /// The return after `burn`, a burn the caller planned (along --thrust-axis, under the
  /// operational constraints): plan_pc_return_after_burn, checked as plan_at's.
  PcRestitutionPlan after(const AvoidanceBurn& burn) const {
    return checked(plan_pc_return_after_burn(planner_.problem(), burn, window_));
  }

  /// Appends the return cells; a plan without a burn gets empty cells and return_status failed.
  void write_cells(CsvWriter& csv, const PcRestitutionPlan& p) const { write_return_cells(csv, p, propellant_); }

 private:
  PcRestitutionPlan checked(PcRestitutionPlan p) const {
    if (p.status == SolveStatus::failed && p.burn.status != AvoidanceStatus::failed)
      throw no_solution("no return to the reference in the window at t = " + format_shortest(p.burn.t_before_tca_s) +
                        " s before TCA: " + p.message);
    if (p.status != SolveStatus::failed && !(p.dv_total_mps < speed_of_light_mps))
      throw invalid_argument("the return window (--restitution-after-h/--restitution-within-h) is too short: at " +
                             format_shortest(p.burn.t_before_tca_s) + " s before TCA the return needs a total of " +
                             format_shortest(p.dv_total_mps) + " m/s, at or above the speed of light");
    return p;
  }

  const ExactAvoidancePlanner& planner_;
  ReturnWindow window_;
  bool optimise_total_;
  std::optional<PropellantModel> propellant_;
};

/// The return under --dynamics kepler|j2 (avoidance/model_return.hpp): from the row's refined
/// avoidance burn (its manoeuvred state at the CDM's TCA, propagated nonlinearly by the
/// BurnVerifier), the linear return with the model's transition matrix, its first burn
/// corrected by Newton until the nonlinear propagation arrives on the nominal trajectory. The
/// cells are the CW rows' (restitution_csv.hpp); dv_return_* are in the object's own RTN frame
/// at each return burn.
class CdmModelReturnRows {
 public:
  CdmModelReturnRows(Dynamics dynamics, const Conjunction& c, int object, const ReturnWindow& window,
                     const std::optional<PropellantModel>& propellant)
      : planner_(dynamics_gravity(dynamics), nominal(c, object), window), propellant_(propellant) {}

  /// The plan of a row whose avoidance burn `burn` (already refined) was verified as `refined`.
  PcRestitutionPlan plan(const AvoidanceBurn& burn, const RefinedBurn& refined) const {
    PcRestitutionPlan p;
    p.burn = burn;
    const ModelReturn r = planner_.plan(refined.encounter.manoeuvred_at_cdm_tca);
    p.return_optimum.status = r.status;
    p.return_optimum.message = r.message;
    p.return_optimum.manoeuvre = r.manoeuvre;
    p.return_optimum.grid_intervals = planner_.grid_intervals();
    p.status = r.status;
    p.message = "return: " + r.message;
    if (r.status == SolveStatus::failed) return p;
    p.dv_total_mps = (burn.status == AvoidanceStatus::not_needed ? 0.0 : burn.dv_norm_mps) + r.manoeuvre.dv_total_mps;
    if (!(p.dv_total_mps < speed_of_light_mps))
      throw invalid_argument("the return window (--restitution-after-h/--restitution-within-h) is too short: at " +
                             format_shortest(burn.t_before_tca_s) + " s before TCA the return needs a total of " +
                             format_shortest(p.dv_total_mps) + " m/s, at or above the speed of light");
    return p;
  }

  /// The return cells of a row (as CdmRestitutionRows::write_cells).
  void write_cells(CsvWriter& csv, const PcRestitutionPlan& p) const { write_return_cells(csv, p, propellant_); }

 private:
  static KeplerState nominal(const Conjunction& c, int object) {
    const ConjunctionObject& o = object == 1 ? c.object1 : c.object2;
    return {o.r_m, o.v_mps};
  }
  ModelReturnPlanner planner_;
  std::optional<PropellantModel> propellant_;
};

}  // namespace cavoid::cli::cdm
