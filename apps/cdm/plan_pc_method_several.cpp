// cavoid-cdm plan with several FILEs and --pc-method nc2d / nc3d; see plan_pc_method.hpp.
#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cdm/plan_operations.hpp"
#include "cdm/plan_pc_method.hpp"
#include "cdm/problem_inputs.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"

namespace cavoid::cli::cdm {

namespace {

/// The one row: the several-file columns (pc_* the method's), pc_aggregate_after with
/// --aggregate-pc, then pc_method.
void write_several_method_row(const PlanInputs& in, const PcMethodSeveralBurn& b,
                              const std::optional<PropellantModel>& propellant) {
  std::optional<double> prop;
  if (propellant && plan_has_burn(b.burn.status)) prop = propellant->propellant_kg(b.burn.dv_norm_mps);
  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.conjunctions = in.files.size();
  layout.propellant = propellant.has_value();
  layout.aggregate = in.operations.aggregate_pc;
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  csv.field("pc_method");
  csv.end_row();
  write_plan_csv_cells(csv, layout, b.burn, prop);
  if (layout.aggregate) {
    AggregateAvoidanceBurn a;
    a.status = b.burn.status;
    a.pc_aggregate_after = b.pc_after;
    write_plan_csv_aggregate_cell(csv, a);
  }
  csv.field(pc_method_column(b.methods));
  csv.end_row();
  file.commit();
}

/// "--pc-method nc2d with several FILEs"; auto names each FILE's method, as the one-FILE
/// plan's "(nc3d for this CDM)": "(2d for A.cdm, nc3d for B.cdm)".
std::string several_method_what(const PlanInputs& in, const std::vector<PcMethod>& methods) {
  std::string what = "--pc-method " + in.pc_method + " with several FILEs";
  if (in.pc_method != "auto") return what;
  for (std::size_t i = 0; i < methods.size(); ++i)
    what += (i == 0 ? " (" : ", ") + std::string(pc_method_name(methods[i])) + " for " + in.files[i];
  return what + ")";
}

/// The costliest of the methods (nc3d, nc2d, then pc2d), the one the refusals name.
PcMethod costliest(const std::vector<PcMethod>& methods) {
  for (const PcMethod m : {PcMethod::nc3d, PcMethod::nc2d})
    if (std::find(methods.begin(), methods.end(), m) != methods.end()) return m;
  return PcMethod::pc2d;
}

}  // namespace

int run_plan_several_on_method(const PlanInputs& in, const std::vector<PcMethod>& methods) {
  if (methods.size() != in.files.size()) throw std::logic_error("run_plan_several_on_method: one method per FILE");
  const std::string what = several_method_what(in, methods);
  const BurnWindow w = window(in);
  check_method_plan(in, w, costliest(methods), what);
  if (in.operations.trigger_pc || !in.operations.blackout_h.empty() || !in.operations.thrust_axis.empty())
    throw invalid_argument("--trigger-pc, --blackout-h and --thrust-axis take one FILE with " + what +
                           " (--aggregate-pc is taken)");
  if (in.execution_error_pct != 0.0 || in.pointing_error_deg != 0.0)
    throw invalid_argument("--execution-error-pct and --pointing-error-deg take one FILE with " + what +
                           " (or --pc-method 2d with several FILEs)");
  refuse_output_over_inputs(in.out, in.files);
  const AvoidanceRequirement req = requirement(in);
  const Dynamics dynamics = plan_dynamics(in, false, "");
  check_from_h_for(dynamics, in);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  for (const auto& path : in.files) {
    conjunctions.push_back(read(path));
    hbr.push_back(resolve_hbr(conjunctions.back(), in.hbr_m));
  }
  SeveralConjunctions several = several_conjunctions(conjunctions, hbr, req, in.object, dynamics, w.t_max_before_tca_s);
  warn(several.warnings);
  const MultiConjunctionPlanner planner =
      MultiConjunctionPlanner::of(std::move(several.problems), std::move(several.tca_offsets_s));
  std::optional<PropellantModel> propellant;
  if (!in.thruster.empty()) propellant = PropellantModel{find_thruster(in.thruster), in.mass_kg.value_or(1.0)};
  const PcMethodSeveralBurn b =
      plan_pc_method_several_burn(planner, conjunctions, methods, w.t_max_before_tca_s, in.operations.aggregate_pc);
  write_several_method_row(in, b, propellant);
  std::ostringstream note;
  note << "the burn is sized on " << pc_method_column(methods) << " of each FILE ("
       << (in.operations.aggregate_pc ? "the aggregate" : "the largest") << ") under each FILE's linear "
       << dynamics_name(dynamics) << " map, not verified by propagation (" << b.evaluations << " evaluations)";
  return finish_method_plan(note.str(), b.burn);
}

}  // namespace cavoid::cli::cdm
