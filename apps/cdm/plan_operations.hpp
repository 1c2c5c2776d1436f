#pragma once
// cavoid-cdm plan's operational options (--trigger-pc, --blackout-h, --thrust-axis,
// --aggregate-pc): their parsing and checks, and the several-FILE plan with an axis or the
// aggregate Pc (library: avoidance/operational_constraints.hpp, fixed_axis_burn.hpp,
// aggregate_pc.hpp). Kept apart from the subcommand files so that they only call in.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_exit.hpp"
#include "cli_validators.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"

namespace cavoid::cli {

/// The options as typed.
struct OperationsInputs {
  std::optional<double> trigger_pc;
  std::vector<std::string> blackout_h;
  std::string thrust_axis;
  bool aggregate_pc = false;
  CLI::Option* trigger = nullptr;
  CLI::Option* max_pc = nullptr;

  bool any() const { return trigger_pc || !blackout_h.empty() || !thrust_axis.empty() || aggregate_pc; }
};

inline void add_operations_options(CLI::App& app, OperationsInputs& in, CLI::Option* max_pc) {
  in.max_pc = max_pc;
  in.trigger =
      app.add_option("--trigger-pc", in.trigger_pc,
                     "Plan a burn only when Pc before it exceeds this (default: --max-pc); the burn then\n"
                     "brings Pc to --max-pc, the remediation target (<= the trigger). At or below it:\n"
                     "status not_needed. With several FILEs the largest Pc (the aggregate with --aggregate-pc)")
          ->check(number_validator([](double v) { return v > 0.0 && v < 1.0; }, "in the open interval (0, 1)", "PC"));
  app.add_option("--blackout-h", in.blackout_h,
                 "A,B: no burn between A and B hours before TCA (either order, ends included; repeatable;\n"
                 "several FILEs: before the earliest TCA). Those rows have status blackout and empty burn\n"
                 "cells; --best never picks one; a window entirely blacked out is exit 4")
      ->expected(1)
      ->take_all();
  app.add_option("--thrust-axis", in.thrust_axis,
                 "Burn along a fixed axis of the RTN frame at the burn, of either sign: radial, intrack,\n"
                 "crosstrack or R,T,N (normalised). The least |dv| along it (exact; docs/conjunction.md)");
  app.add_flag("--aggregate-pc", in.aggregate_pc,
               "Several FILEs: require 1 - prod(1 - Pc_i) <= --max-pc instead of each Pc_i <= --max-pc;\n"
               "adds the column pc_aggregate_after");
}

/// "A,B" as a blackout window; bad input naming the text otherwise (one number, nan, negative).
inline BlackoutWindow parse_blackout(const std::string& text) {
  const auto comma = text.find(',');
  const auto bad = [&](const std::string& why) {
    return invalid_argument("--blackout-h '" + text + "': " + why + " (expected A,B: two hours before TCA, >= 0)");
  };
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) throw bad("not two numbers");
  double a = 0.0, b = 0.0;
  if (auto why = parse_decimal(text.substr(0, comma), a)) throw bad(*why);
  if (auto why = parse_decimal(text.substr(comma + 1), b)) throw bad(*why);
  if (!(a >= 0.0 && b >= 0.0)) throw bad("a negative time");
  return BlackoutWindow::hours(a, b);
}

/// The constraints of the options, checked against the target (--max-pc) as typed.
inline OperationalConstraints operational_constraints(const OperationsInputs& in, const AvoidanceRequirement& req,
                                                      std::size_t files) {
  OperationalConstraints oc;
  if (in.trigger_pc) {
    if (req.kind != AvoidanceRequirement::Kind::max_pc)
      throw invalid_argument("--trigger-pc needs a Pc target (--max-pc), not --min-miss-m");
    if (req.max_pc > *in.trigger_pc)
      throw invalid_argument("the target --max-pc " + typed_value(in.max_pc, req.max_pc) + " is above --trigger-pc " +
                             typed_value(in.trigger, *in.trigger_pc) +
                             ": a burn must bring Pc at least down to the trigger");
    oc.trigger_pc = in.trigger_pc;
  }
  for (const std::string& b : in.blackout_h) oc.blackouts.push_back(parse_blackout(b));
  if (in.aggregate_pc) {
    if (files < 2) throw invalid_argument("--aggregate-pc needs several FILEs (plan was given one)");
    if (req.kind != AvoidanceRequirement::Kind::max_pc)
      throw invalid_argument("--aggregate-pc needs a Pc target (--max-pc), not --min-miss-m");
  }
  oc.validate(req.kind == AvoidanceRequirement::Kind::max_pc ? req.max_pc : 0.0);
  return oc;
}

/// The axis of --thrust-axis, bad input naming the text.
inline std::optional<Vector3d> thrust_axis(const OperationsInputs& in) {
  if (in.thrust_axis.empty()) return std::nullopt;
  try {
    return parse_thrust_axis(in.thrust_axis);
  } catch (const invalid_argument& e) {
    throw invalid_argument(std::string("--thrust-axis: ") + e.what());
  }
}

/// Warnings of the window check (a blackout covering nothing of it); no_solution when all of it is.
inline void check_blackouts(const OperationalConstraints& oc, const BurnWindow& w, double step_s, const char* program) {
  for (const auto& warning : oc.check_window(w, step_s)) std::cerr << program << ": warning: " << warning << "\n";
}

/// The burn of `problem` that is no burn at t, with the execution-error fields of a burn that
/// is not there (Pc without the error = Pc with it = Pc before; error-free |dv| 0).
inline ExecutionErrorBurn unburnt_execution_error_burn(const AvoidanceProblem& problem, double t) {
  ExecutionErrorBurn b;
  static_cast<AvoidanceBurn&>(b) = unburnt_avoidance_burn(problem, t);
  b.pc_after_without_error = b.pc_after;
  b.dv_without_error_mps = 0.0;
  return b;
}

/// The one-FILE plan under the constraints: the exact planner (or the fixed-axis one; with an
/// execution error ExecutionErrorPlanner or FixedAxisExecutionErrorPlanner), the trigger and
/// blackouts around it, swept over the window or searched for the best time; each row handed
/// to write(AvoidanceBurn, propellant_kg, const ExecutionErrorBurn* or nullptr). The caller
/// writes and verifies.
template <class Write>
void plan_one_with_operations(const AvoidanceProblem& problem, const ExactAvoidancePlanner& exact,
                              const OperationalConstraints& oc, const std::optional<Vector3d>& axis,
                              const ExecutionError& error, const BurnWindow& w, double step_s, bool best,
                              const std::optional<PropellantModel>& propellant, const char* program, Write&& write) {
  check_blackouts(oc, w, step_s, program);
  const bool triggered = oc.triggered(problem.pc(problem.miss_before_m()).pc, problem.burn_needed());
  const double period_s = 2.0 * constants::pi * problem.model().time_scale_s();
  const auto run = [&](const auto& planner, const auto& unburnt) {
    const auto cp = constrained(planner, oc, triggered, unburnt);
    using B = std::decay_t<decltype(cp.plan_at(0.0))>;
    constexpr bool with_error = std::is_base_of_v<ExecutionErrorBurn, B>;
    const auto emit = [&](const B& b, std::optional<double> prop) {
      if constexpr (with_error)
        write(b, prop, &b);
      else
        write(b, prop, nullptr);
    };
    if (best) {
      B b;
      // The execution-error plans are feasible but uncertified: they count in the search.
      if constexpr (with_error)
        b = best_constrained_feasible_burn_in(cp, oc, w, step_s, period_s);
      else
        b = best_constrained_burn_in(cp, oc, w, step_s, period_s);
      std::optional<double> prop;
      if (propellant && plan_has_burn(b.status)) prop = propellant->propellant_kg(b.dv_norm_mps);
      emit(b, prop);
    } else {
      sweep_plans(cp, w, step_s, propellant, "TCA", [&](const auto& r) { emit(r.burn, r.propellant_kg); });
    }
  };
  const auto unburnt = [&](double t) { return unburnt_avoidance_burn(problem, t); };
  const auto unburnt_exec = [&](double t) { return unburnt_execution_error_burn(problem, t); };
  if (!error.none() && axis) {
    run(FixedAxisExecutionErrorPlanner(exact.shared_problem(), *axis, error), unburnt_exec);
  } else if (!error.none()) {
    run(ExecutionErrorPlanner(exact.shared_problem(), error), unburnt_exec);
  } else if (axis) {
    run(FixedAxisPlanner(exact.shared_problem(), *axis), unburnt);
  } else {
    run(exact, unburnt);
  }
}

/// Several FILEs with --aggregate-pc or --thrust-axis (and any --trigger-pc, --blackout-h): the
/// AggregatePcPlanner's rows in the several-file schema, plus pc_aggregate_after with
/// --aggregate-pc. With kepler or j2 each conjunction's linear map is that model's and every
/// burn is verified and refined by SeveralBurnVerifier (on the verified aggregate with
/// --aggregate-pc), the verification columns appended, then pc_aggregate_after_verified.
struct SeveralOperationsInputs {
  std::vector<std::string> files;
  std::optional<double> hbr_m;
  AvoidanceRequirement requirement;
  BurnWindow window;
  double step_s = 60.0;
  int object = 1;
  std::string out = "-";
  bool best = false;
  std::optional<PropellantModel> propellant;
  OperationalConstraints constraints;
  bool aggregate = false;
  std::optional<Vector3d> axis;
  Dynamics dynamics = Dynamics::cw;
};

/// pc_aggregate_after_verified: 1 - prod(1 - Pc_i) of the verified encounters, empty without.
inline void write_verified_aggregate_cell(CsvWriter& csv, const RefinedSeveralBurn* refined) {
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

inline int run_plan_several_operations(const SeveralOperationsInputs& in, const char* program) {
  const auto warn = [&](const std::vector<std::string>& warnings) {
    for (const auto& w : warnings) std::cerr << program << ": warning: " << w << "\n";
  };
  refuse_output_over_inputs(in.out, in.files);
  in.requirement.validate();
  if (in.requirement.kind != AvoidanceRequirement::Kind::max_pc)
    throw invalid_argument(
        "--trigger-pc, --blackout-h, --thrust-axis and --aggregate-pc with several FILEs need a Pc target (--max-pc), "
        "not --min-miss-m");
  in.window.validate("--from-h/--to-h");
  detail::require_positive("--step-s", in.step_s);
  check_blackouts(in.constraints, in.window, in.step_s, program);
  std::vector<Conjunction> conjunctions;
  std::vector<double> hbr;
  for (const auto& path : in.files) {
    Conjunction c = read_conjunction(path);
    c.source = path;
    warn(c.warnings);
    const HardBodyRadius h = resolve_hard_body_radius(c, in.hbr_m);
    warn(h.warnings);
    hbr.push_back(h.hbr_m);
    conjunctions.push_back(std::move(c));
  }
  AggregatePcOptions options;
  options.aggregate = in.aggregate;
  options.axis = in.axis;
  options.dynamics = in.dynamics;
  options.t_max_before_first_tca_s = in.window.t_max_before_tca_s;
  const AggregatePcPlanner planner(conjunctions, hbr, in.requirement.max_pc, in.object, options);
  // kepler, j2: the burn verified per conjunction at its own lead and refined (docs/dynamics.md).
  std::unique_ptr<SeveralBurnVerifier> verifier;
  if (in.dynamics != Dynamics::cw) {
    const SeveralConjunctions several =
        several_conjunctions(conjunctions, hbr, in.requirement, in.object, in.dynamics, in.window.t_max_before_tca_s);
    verifier = std::make_unique<SeveralBurnVerifier>(in.dynamics, conjunctions, hbr, in.requirement, in.object, several,
                                                     in.window.t_max_before_tca_s);
  }
  warn(planner.warnings());
  const bool triggered = in.constraints.triggered(planner.pc_before(), planner.pc_before() > in.requirement.max_pc);
  const auto cp = constrained(planner, in.constraints, triggered, [&](double t) { return planner.unburnt(t); });

  AtomicOutputFile file(in.out);
  CsvWriter csv(file.stream());
  PlanCsvLayout layout;
  layout.conjunctions = in.files.size();
  layout.propellant = in.propellant.has_value();
  layout.aggregate = in.aggregate;
  layout.verification = verifier != nullptr;
  for (const auto& col : plan_csv_columns(layout)) csv.field(col);
  if (verifier && in.aggregate) csv.field(std::string("pc_aggregate_after_verified"));
  csv.end_row();
  int exit_status = exit_ok;
  auto write = [&](AggregateAvoidanceBurn b) {
    // kepler, j2: dv_* become the refined burn; pc_after* stay the linear model's.
    std::optional<RefinedSeveralBurn> refined;
    if (verifier && plan_has_burn(b.status)) {
      refined = in.aggregate ? verifier->refine_aggregate(b.t_before_tca_s, b.dv_rtn_mps, in.requirement.max_pc)
                             : verifier->refine(b.t_before_tca_s, b.dv_rtn_mps);
      if (!refined->converged) {
        exit_status = exit_uncertified;
        std::cerr << program << ": t = " << b.t_before_tca_s << " s: verification: " << refined->message << "\n";
      }
      b.dv_rtn_mps = refined->dv_rtn_mps;
      b.dv_norm_mps = refined->dv_rtn_mps.norm();
    }
    if (b.status == PlanStatus::failed || b.status == PlanStatus::uncertified) {
      exit_status = exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << plan_status_name(b.status) << ": " << b.message
                << "\n";
    }
    std::optional<double> prop;
    if (in.propellant && plan_has_burn(b.status)) prop = in.propellant->propellant_kg(b.dv_norm_mps);
    write_plan_csv_cells(csv, layout, b, prop);
    if (in.aggregate) write_plan_csv_aggregate_cell(csv, b);
    if (verifier) write_plan_csv_verification_cells(csv, dynamics_name(in.dynamics), refined ? &*refined : nullptr);
    if (verifier && in.aggregate) write_verified_aggregate_cell(csv, refined ? &*refined : nullptr);
    csv.end_row();
  };
  if (in.best) {
    write(best_constrained_burn_in(cp, in.constraints, in.window, in.step_s, planner.shortest_period_s()));
  } else {
    sweep_plans(cp, in.window, in.step_s, std::nullopt, "the earliest TCA",
                [&](const PlanSweepRow<AggregateAvoidanceBurn>& r) { write(r.burn); });
  }
  file.commit();
  return exit_status;
}

}  // namespace cavoid::cli
