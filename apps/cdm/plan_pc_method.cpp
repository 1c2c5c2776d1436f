#include "cdm/plan_pc_method.hpp"

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_operations.hpp"
#include "cdm/problem_inputs.hpp"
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

std::vector<PcMethod> plan_pc_methods_several(const PlanInputs& in) {
  const std::size_t n = in.files.size();
  if (in.pc_method == "2d") return std::vector<PcMethod>(n, PcMethod::pc2d);
  if (in.pc_method == "nc2d") return std::vector<PcMethod>(n, PcMethod::nc2d);
  if (in.pc_method == "nc3d") return std::vector<PcMethod>(n, PcMethod::nc3d);
  const AvoidanceRequirement req = requirement(in);
  if (req.kind != AvoidanceRequirement::Kind::max_pc) return std::vector<PcMethod>(n, PcMethod::pc2d);
  // Each FILE's 2-D Pc before the burn from the several-file plan's problem of it (the
  // encounter plane does not depend on --dynamics); warnings are left to the plan itself.
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  for (const auto& path : in.files) {
    conjunctions.push_back(read(path));
    hbr.push_back(resolve_hard_body_radius(conjunctions.back(), in.hbr_m).hbr_m);
  }
  const SeveralConjunctions several = several_conjunctions(conjunctions, hbr, req, in.object);
  std::vector<PcMethod> methods;
  for (std::size_t i = 0; i < n; ++i) {
    const AvoidanceProblem& p = several.problems[i];
    methods.push_back(plan_pc_method("auto", conjunctions[i], hbr[i], p.pc(p.miss_before_m()).pc, req));
  }
  return methods;
}

std::string pc_method_column(const std::vector<PcMethod>& methods) {
  const bool one = std::all_of(methods.begin(), methods.end(), [&](PcMethod m) { return m == methods.front(); });
  if (methods.empty() || one) return methods.empty() ? std::string() : pc_method_name(methods.front());
  std::string names;
  for (const PcMethod m : methods) names += (names.empty() ? "" : ";") + std::string(pc_method_name(m));
  return names;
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
  std::ostringstream note;
  note << "the burn is sized on " << pc_method_name(method) << " under the linear model, not verified by propagation";
  if (b.burn.status == PlanStatus::ok || b.burn.status == PlanStatus::uncertified)
    note << "; 2-D Pc after it " << b.burn.pc_after;  // none for no burn
  note << " (" << b.evaluations << " evaluations)";
  return finish_method_plan(note.str(), b.burn);
}

int finish_method_plan(const std::string& note, const Burn& burn) {
  std::cerr << program << ": note: " << note << "\n";
  if (burn.status == AvoidanceStatus::failed || burn.status == AvoidanceStatus::uncertified) {
    std::cerr << program << ": t = " << burn.t_before_tca_s << " s: " << plan_status_name(burn.status) << ": "
              << burn.message << "\n";
    return exit_uncertified;
  }
  return exit_ok;
}

}  // namespace cavoid::cli::cdm
