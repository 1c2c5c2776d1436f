#include "cdm/several_rows.hpp"

#include <algorithm>
#include <iostream>

#include "cdm/common.hpp"
#include "cli_exit.hpp"
#include "output_guard.hpp"

namespace cavoid::cli::cdm {

namespace {

/// pc_aggregate_after_verified: 1 - prod(1 - Pc_i) of the verified encounters, empty without.
void write_verified_aggregate_cell(CsvWriter& csv, const RefinedSeveralBurn* refined) {
  if (!refined || refined->encounters.empty()) {
    csv.empty();
    return;
  }
  std::vector<double> pc;
  for (const auto& e : refined->encounters) {
    if (!e.found) {
      csv.empty();
      return;
    }
    pc.push_back(e.pc);
  }
  csv.field(aggregate_pc(pc));
}

}  // namespace

void check_several(const SeveralPlanInputs& in, const char* needs_pc) {
  refuse_output_over_inputs(in.out, in.files);
  in.requirement.validate();
  if (needs_pc && in.requirement.kind != AvoidanceRequirement::Kind::max_pc) throw invalid_argument(needs_pc);
  in.window.validate("--from-h/--to-h");
  detail::require_positive("--step-s", in.step_s);
}

void read_several(const SeveralPlanInputs& in, std::vector<Conjunction>& conjunctions, std::vector<double>& hbr) {
  for (const auto& path : in.files) {
    conjunctions.push_back(read(path));
    hbr.push_back(resolve_hbr(conjunctions.back(), in.hbr_m));
  }
}

std::unique_ptr<SeveralBurnVerifier> several_verifier(const SeveralPlanInputs& in,
                                                      const std::vector<Conjunction>& conjunctions,
                                                      const std::vector<double>& hbr,
                                                      const SeveralConjunctions& several) {
  if (in.dynamics == Dynamics::cw) return nullptr;
  return std::make_unique<SeveralBurnVerifier>(in.dynamics, conjunctions, hbr, in.requirement, in.object, several,
                                               in.window.t_max_before_tca_s);
}

std::unique_ptr<SeveralBurnVerifier> several_verifier(const SeveralPlanInputs& in,
                                                      const std::vector<Conjunction>& conjunctions,
                                                      const std::vector<double>& hbr) {
  if (in.dynamics == Dynamics::cw) return nullptr;
  return several_verifier(
      in, conjunctions, hbr,
      several_conjunctions(conjunctions, hbr, in.requirement, in.object, in.dynamics, in.window.t_max_before_tca_s));
}

AggregatePcOptions aggregate_pc_options(const SeveralOperationsInputs& in) {
  AggregatePcOptions options;
  options.aggregate = in.aggregate;
  options.axis = in.axis;
  options.dynamics = in.dynamics;
  options.t_max_before_first_tca_s = in.window.t_max_before_tca_s;
  return options;
}

PlanCsvLayout write_several_header(CsvWriter& csv, const SeveralPlanInputs& in, bool aggregate, bool verified) {
  PlanCsvLayout layout;
  layout.conjunctions = in.files.size();
  layout.propellant = in.propellant.has_value();
  layout.aggregate = aggregate;
  layout.verification = verified;
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  if (verified && aggregate) csv.field(std::string("pc_aggregate_after_verified"));
  return layout;
}

namespace {

/// Under the trigger a not_needed row needs no burn while its verified Pc (the largest, or the
/// aggregate of every conjunction's) is at or below the trigger.
bool trigger_holds(const Burn& b, const RefinedSeveralBurn& r, bool aggregate, std::optional<double> trigger_pc) {
  if (b.status != PlanStatus::not_needed || !trigger_pc || r.encounters.empty()) return false;
  std::vector<double> pc;
  for (const VerifiedEncounter& e : r.encounters) {
    if (!e.found) return false;
    pc.push_back(e.pc);
  }
  return (aggregate ? aggregate_pc(pc) : *std::max_element(pc.begin(), pc.end())) <= *trigger_pc;
}

}  // namespace

RefinedSeveralBurn refine_several(const SeveralBurnVerifier& verifier, bool aggregate, double max_pc,
                                  const ExecutionError& error, Burn& b, int& exit_status,
                                  std::optional<double> trigger_pc) {
  RefinedSeveralBurn r =
      aggregate ? verifier.refine_aggregate_with_execution_error(b.t_before_tca_s, b.dv_rtn_mps, max_pc, error)
                : verifier.refine_with_execution_error(b.t_before_tca_s, b.dv_rtn_mps, error);
  if (!r.converged && !trigger_holds(b, r, aggregate, trigger_pc)) {
    exit_status = exit_uncertified;
    std::cerr << program << ": t = " << b.t_before_tca_s << " s: verification: " << r.message << "\n";
  }
  b.dv_rtn_mps = r.dv_rtn_mps;
  b.dv_norm_mps = r.dv_rtn_mps.norm();
  return r;
}

void report_unfinished(const Burn& b, int& exit_status) {
  if (b.status != PlanStatus::failed && b.status != PlanStatus::uncertified) return;
  exit_status = exit_uncertified;
  std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << plan_status_name(b.status) << ": " << b.message
            << "\n";
}

void write_several_cells(CsvWriter& csv, const PlanCsvLayout& layout, const SeveralOperationsInputs& in, bool verified,
                         const AggregateAvoidanceBurn& b, const std::optional<RefinedSeveralBurn>& refined) {
  std::optional<double> prop;
  if (in.propellant && plan_has_burn(b.status)) prop = in.propellant->propellant_kg(b.dv_norm_mps);
  write_plan_csv_cells(csv, layout, b, prop);
  if (in.aggregate) write_plan_csv_aggregate_cell(csv, b);
  if (verified) write_plan_csv_verification_cells(csv, dynamics_name(in.dynamics), refined ? &*refined : nullptr);
  if (verified && in.aggregate) write_verified_aggregate_cell(csv, refined ? &*refined : nullptr);
}

}  // namespace cavoid::cli::cdm
