#pragma once
// cavoid-cdm plan's operational options (--trigger-pc, --blackout-h, --thrust-axis,
// --aggregate-pc): their parsing and checks, and the one-FILE plan under them (library:
// avoidance/operational_constraints.hpp, fixed_axis_burn.hpp, aggregate_pc.hpp); the
// several-FILE plan with them is plan_several_operations.cpp. Kept apart from the subcommand
// files so that they only call in.
#include <CLI/CLI.hpp>
#include <iostream>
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

}  // namespace cavoid::cli
