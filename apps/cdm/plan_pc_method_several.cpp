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

/// The execution-error cells of the row, as the 2-D several-file plan writes them
/// (plan_several_execution_error.cpp): the errors as typed, the largest Pc_i without the error,
/// with the aggregate its 1 - prod(1 - Pc_i); empty without a burn.
void write_several_method_error_cells(CsvWriter& csv, const ExecutionError& error,
                                      const PcMethodSeveralConstrainedBurn& b, bool aggregate) {
  csv.field(error.magnitude_fraction * 100.0).field(error.pointing_rad * 180.0 / constants::pi);
  const std::vector<double>& pc = b.pc_after_without_error;
  const bool has = plan_has_burn(b.burn.status) && !pc.empty();
  if (has)
    csv.field(*std::max_element(pc.begin(), pc.end()));
  else
    csv.empty();
  if (aggregate) {
    if (has)
      csv.field(aggregate_pc(pc));
    else
      csv.empty();
  }
}

/// The one row: the several-file columns (pc_* the method's), pc_aggregate_after with
/// --aggregate-pc, with an execution error its columns (pc_after includes it), then pc_method.
void write_several_method_row(const PlanInputs& in, const PcMethodSeveralConstrainedBurn& b,
                              const ExecutionError& error, const std::optional<PropellantModel>& propellant) {
  std::optional<double> prop;
  if (propellant && plan_has_burn(b.burn.status)) prop = propellant->propellant_kg(b.burn.dv_norm_mps);
  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.conjunctions = in.files.size();
  layout.propellant = propellant.has_value();
  layout.aggregate = in.operations.aggregate_pc;
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  if (!error.none()) {
    for (const auto& col : execution_error_csv_columns()) csv.field(col);
    if (layout.aggregate) csv.field(std::string("pc_aggregate_after_without_execution_error"));
  }
  csv.field("pc_method");
  csv.end_row();
  write_plan_csv_cells(csv, layout, b.burn, prop);
  if (layout.aggregate) {
    AggregateAvoidanceBurn a;
    a.status = b.burn.status;
    a.pc_aggregate_after = b.pc_after;
    write_plan_csv_aggregate_cell(csv, a);
  }
  if (!error.none()) write_several_method_error_cells(csv, error, b, layout.aggregate);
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
  refuse_output_over_inputs(in.out, in.files);
  const AvoidanceRequirement req = requirement(in);
  // --trigger-pc, --blackout-h, --thrust-axis and the execution error (checked by the caller):
  // pc_method_several_constraints.hpp. One burn time: a blacked-out one is exit 4 (no file).
  PcMethodSeveralConstraints constraints;
  constraints.operations = operational_constraints(in.operations, req, in.files.size());
  constraints.axis = thrust_axis(in.operations);
  constraints.error = ExecutionError{in.execution_error_pct / 100.0, in.pointing_error_deg * constants::pi / 180.0};
  // The method plan adds the burn's error to Nc2D / Nc3D only; auto with a FILE on the 2-D Pc
  // and others not cannot take it (the 2-D plan with the error is --pc-method 2d's).
  if (!constraints.error.none() && std::find(methods.begin(), methods.end(), PcMethod::pc2d) != methods.end())
    throw invalid_argument("--execution-error-pct/--pointing-error-deg with " + what +
                           ": the FILEs' methods differ; give --pc-method nc2d, nc3d or 2d for every FILE");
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
  check_blackouts(constraints.operations, w, in.step_s, program);
  const PcMethodSeveralConstrainedBurn b = plan_pc_method_several_constrained_burn(
      planner, conjunctions, methods, w.t_max_before_tca_s, in.operations.aggregate_pc, constraints);
  write_several_method_row(in, b, constraints.error, propellant);
  std::ostringstream note;
  note << "the burn is sized on " << pc_method_column(methods) << " of each FILE ("
       << (in.operations.aggregate_pc ? "the aggregate" : "the largest") << ") under each FILE's linear "
       << dynamics_name(dynamics) << " map, not verified by propagation (" << b.evaluations << " evaluations)";
  return finish_method_plan(note.str(), b.burn);
}

}  // namespace cavoid::cli::cdm
