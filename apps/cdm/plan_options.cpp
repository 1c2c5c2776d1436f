#include "cdm/plan_options.hpp"

#include "cavoid/impulsive/thrusters.hpp"
#include "cdm/help.hpp"
#include "cli_validators.hpp"

namespace cavoid::cli::cdm {

CLI::App* add_plan_command(CLI::App& app, PlanInputs& in) {
  auto* plan_cmd = app.add_subcommand("plan", plan_help());
  add_problem_options(*plan_cmd, in, true);
  plan_cmd->add_flag("--best", in.best, "Only the optimal burn time in the window");
  auto* thruster_opt =
      plan_cmd->add_option("--thruster", in.thruster, "Add propellant_kg for this thruster: " + thruster_names());
  plan_cmd
      ->add_option("--mass-kg", in.mass_kg,
                   "Spacecraft mass before the burn [kg], for propellant_kg (default 1 kg, as cavoid-sweep)")
      ->check(finite_positive)
      ->needs(thruster_opt);
  plan_cmd->add_flag("--nlopt", in.nlopt, "Also solve each row with NLopt");
  plan_cmd->add_option("--oem", in.oem,
                       "Also write the manoeuvred trajectory of the one planned burn (--best, or --from-h = --to-h)\n"
                       "as a CCSDS OEM 2.0 (KVN, the CDM's frame, UTC): from the burn to TCA + one orbit every 60 s,\n"
                       "the burn in a COMMENT. Needs --dynamics kepler or j2");
  plan_cmd
      ->add_option("--execution-error-pct", in.execution_error_pct,
                   "1-sigma magnitude error of the burn [% of |dv|], included in the Pc after the burn (at most 100)")
      ->check(finite_non_negative)
      ->capture_default_str();
  plan_cmd
      ->add_option("--pointing-error-deg", in.pointing_error_deg,
                   "1-sigma pointing error of the burn [deg], on each axis across it (at most 28.6 deg = 0.5 rad)")
      ->check(finite_non_negative)
      ->capture_default_str();
  plan_cmd
      ->add_option("--pc-method", in.pc_method,
                   "The Pc the burn is sized on: auto (the recommended one, as cavoid-cdm pc's pc_method), 2d,\n"
                   "nc2d or nc3d. nc2d and nc3d plan one burn time (--from-h = --to-h), under the linear model,\n"
                   "not verified by propagation; pc_before and pc_after are then that method's values. They take\n"
                   "--trigger-pc (on that method's Pc), --blackout-h, --thrust-axis and the execution error, in\n"
                   "any combination (status uncertified, exit 3; docs/conjunction.md section 9). Several FILEs:\n"
                   "one burn time, the 2-D several-file plan's direction scaled until every FILE's (or with\n"
                   "--aggregate-pc the aggregate) method Pc meets --max-pc, with the same constraints in any\n"
                   "combination; auto there stays the 2-D Pc")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "2d", "nc2d", "nc3d"}));
  add_restitution_options(*plan_cmd, in.restitution);
  add_operations_options(*plan_cmd, in.operations, plan_cmd->get_option("--max-pc"));
  plan_cmd->footer(plan_restitution_help());
  return plan_cmd;
}

}  // namespace cavoid::cli::cdm
