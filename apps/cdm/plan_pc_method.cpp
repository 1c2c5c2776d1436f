#include "cdm/plan_pc_method.hpp"

#include <iostream>
#include <optional>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_operations.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"

namespace cavoid::cli::cdm {

PcMethod plan_pc_method(const std::string& name, const Conjunction& c, double hbr_m, double pc_2d,
                        const AvoidanceRequirement& requirement) {
  if (name == "2d") return PcMethod::pc2d;
  if (name == "nc2d") return PcMethod::nc2d;
  if (name == "nc3d") return PcMethod::nc3d;
  if (requirement.kind != AvoidanceRequirement::Kind::max_pc) return PcMethod::pc2d;
  return assess_pc(c, hbr_m, pc_2d).recommendation.method;
}

void check_method_plan(const PlanInputs& in, const BurnWindow& w, PcMethod method, const std::string& what) {
  if (w.t_min_before_tca_s != w.t_max_before_tca_s)
    throw invalid_argument(what + " plans one burn time (each costs tens of " + pc_method_name(method) +
                           " evaluations): give --from-h equal to --to-h, or --pc-method 2d");
  if (in.nlopt) throw invalid_argument("--nlopt needs --pc-method 2d (" + what + ")");
  if (!in.oem.empty()) throw invalid_argument("--oem needs --pc-method 2d (" + what + ")");
  if (in.restitution.requested())
    throw invalid_argument("a return (--restitution-*) needs --pc-method 2d (" + what + ")");
}

namespace {

/// The plan's one row: the common columns (pc_before, pc_after under the method), with an
/// execution error its columns (pc_after includes it), then pc_method.
void write_method_row(const PlanInputs& in, const AvoidanceProblem& problem, const PcMethodBurn& b,
                      const ExecutionError& error, const std::optional<PropellantModel>& propellant) {
  AvoidanceBurn burn = b.burn;
  burn.pc_after = b.pc_after;  // the chosen method's value (the 2-D one stays in b.burn)
  std::optional<double> prop;
  if (propellant && plan_has_burn(burn.status)) prop = propellant->propellant_kg(burn.dv_norm_mps);
  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.propellant = propellant.has_value();
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  if (!error.none())
    for (const auto& col : execution_error_csv_columns()) csv.field(col);
  csv.field("pc_method");
  csv.end_row();
  write_plan_csv_cells(csv, layout, burn, b.pc_before, problem.miss_before_m().norm(), prop);
  if (!error.none()) {
    ExecutionErrorBurn e;
    static_cast<AvoidanceBurn&>(e) = burn;
    e.pc_after_without_error = b.pc_after_without_error;
    write_execution_error_csv_cells(csv, error, e);
  }
  csv.field(pc_method_name(b.method));
  csv.end_row();
  file.commit();
}

}  // namespace

int run_plan_on_method(const PlanInputs& in, PcMethod method, const Conjunction& c, const AvoidanceProblem& problem,
                       const ExecutionError& error) {
  const std::string what =
      std::string("--pc-method ") + in.pc_method +
      (in.pc_method == "auto" ? std::string(" (") + pc_method_name(method) + " for this CDM)" : "");
  const BurnWindow w = window(in);
  check_method_plan(in, w, method, what);
  PcMethodConstraints constraints;
  constraints.operations = operational_constraints(in.operations, problem.requirement(), 1);
  constraints.axis = thrust_axis(in.operations);
  constraints.error = error;
  // One burn time: a blacked-out one is every burn time blacked out, exit 4 (no file).
  check_blackouts(constraints.operations, w, in.step_s, program);
  std::optional<PropellantModel> propellant;
  if (!in.thruster.empty()) propellant = PropellantModel{find_thruster(in.thruster), in.mass_kg.value_or(1.0)};
  const PcMethodBurn b = plan_pc_method_constrained_burn(problem, c, method, w.t_max_before_tca_s, constraints);
  write_method_row(in, problem, b, error, propellant);
  std::cerr << program << ": note: the burn is sized on " << pc_method_name(method)
            << " under the linear model, not verified by propagation; 2-D Pc after it " << b.burn.pc_after << " ("
            << b.evaluations << " evaluations)\n";
  if (b.burn.status == AvoidanceStatus::failed || b.burn.status == AvoidanceStatus::uncertified) {
    std::cerr << program << ": t = " << b.burn.t_before_tca_s << " s: " << plan_status_name(b.burn.status) << ": "
              << b.burn.message << "\n";
    return exit_uncertified;
  }
  return exit_ok;
}

}  // namespace cavoid::cli::cdm
