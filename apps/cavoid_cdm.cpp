// cavoid-cdm: collision probability of CCSDS conjunction data messages and the minimum burn that
// brings it below a threshold. Parses, calls the library, streams CSV.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cdm_help.hpp"
#include "cdm_options.hpp"
#include "cdm_plan_several.hpp"
#include "cli_exit.hpp"
#include "cli_validators.hpp"
#include "output_file.hpp"
#include "plan_restitution.hpp"

namespace {

using namespace cavoid::cli::cdm;

int run_pc(const std::vector<std::string>& files, const std::optional<double>& hbr_m, const std::string& miss,
           const std::string& out) {
  const auto convention = miss == "cara" ? cavoid::MissConvention::cara_pc_circle : cavoid::MissConvention::projected;
  cavoid::AtomicOutputFile file(out);
  cavoid::CsvWriter csv(file.stream());
  for (const char* c :
       {"file", "message_id", "tca_utc", "object1", "object2", "ref_frame", "miss_m", "relative_speed_mps", "hbr_m",
        "pc", "covariance_remediated", "log10_pc", "encounter_miss_m", "hbr_source"})
    csv.field(std::string(c));
  csv.end_row();
  for (const auto& path : files) {
    const cavoid::Conjunction c = read(path);
    const cavoid::HardBodyRadius hbr = cavoid::resolve_hard_body_radius(c, hbr_m);
    warn(hbr.warnings);
    const cavoid::ConjunctionPc r = cavoid::conjunction_pc(c, hbr.hbr_m, convention);
    if (!r.pc.converged)
      throw cavoid::convergence_error(path + ": Pc quadrature did not reach its tolerance (estimate " +
                                      cavoid::format_shortest(r.pc.relative_error_estimate) + ")");
    csv.field(path).field(c.message_id).field(c.tca_utc).field(c.object1.designator).field(c.object2.designator);
    csv.field(c.ref_frame).field(r.geometry.miss_distance_m).field(r.geometry.relative_speed_mps).field(hbr.hbr_m);
    csv.field(r.pc.pc).field(std::string(r.pc.covariance_remediated ? "true" : "false"));
    csv.field(r.pc.log_pc / std::log(10.0)).field(r.miss_used_m.norm()).field(hbr.source);
    csv.end_row();
  }
  file.commit();
  return cavoid::cli::exit_ok;
}

int run_plan(const PlanInputs& in, bool best, const std::string& thruster, std::optional<double> mass_kg,
             bool with_nlopt) {
  if (in.files.size() > 1) {
    if (with_nlopt) throw cavoid::invalid_argument("--nlopt takes one FILE (plan was given several)");
    std::optional<cavoid::PropellantModel> prop;
    if (!thruster.empty()) prop = cavoid::PropellantModel{cavoid::find_thruster(thruster), mass_kg.value_or(1.0)};
    return cavoid::cli::run_plan_several(
        {in.files, in.hbr_m, requirement(in), window(in), in.step_s, in.object, in.out, best, prop}, program);
  }
  const auto req = requirement(in);
  const auto w = window(in);
  cavoid::detail::require_positive("--step-s", in.step_s);
  std::optional<cavoid::PropellantModel> propellant;
  if (!thruster.empty()) propellant = cavoid::PropellantModel{cavoid::find_thruster(thruster), mass_kg.value_or(1.0)};
  const cavoid::Conjunction c = read(in.files[0]);
  const double hbr = resolve_hbr(c, in.hbr_m);
  const cavoid::AvoidanceProblem problem(c, hbr, req, in.object);
  const cavoid::ExactAvoidancePlanner planner(problem);
  const cavoid::Pc2dResult before = problem.pc(problem.miss_before_m());
  std::optional<cavoid::cli::CdmRestitutionRows> returns;
  if (in.restitution.requested())
    returns.emplace(planner, cavoid::cli::cdm_return_window(in.restitution, problem.reference_orbit(), {}),
                    in.restitution.optimise_total, propellant);

  cavoid::AtomicOutputFile file(in.out);
  cavoid::CsvWriter csv(file.stream());
  cavoid::PlanCsvLayout layout;
  layout.propellant = propellant.has_value();
  layout.nlopt = with_nlopt;
  layout.restitution = returns.has_value();
  for (const auto& col : cavoid::plan_csv_columns(layout)) csv.field(col);
  csv.end_row();
  int exit_status = cavoid::cli::exit_ok;
  auto write = [&](const cavoid::AvoidanceBurn& b, std::optional<double> prop, const cavoid::PcRestitutionPlan* plan) {
    if (b.status == cavoid::AvoidanceStatus::failed || b.status == cavoid::AvoidanceStatus::uncertified) {
      exit_status = cavoid::cli::exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << cavoid::plan_status_name(b.status) << ": "
                << b.message << "\n";
    }
    cavoid::write_plan_csv_cells(csv, layout, b, before.pc, problem.miss_before_m().norm(), prop);
    if (with_nlopt)
      cavoid::write_plan_csv_nlopt_cells(
          csv, b, cavoid::solve_avoidance_nlopt(problem, cavoid::BurnWindow::at(b.t_before_tca_s)));
    if (plan) {
      returns->write_cells(csv, *plan);
      if (plan->status != cavoid::SolveStatus::ok) {
        exit_status = cavoid::cli::exit_uncertified;
        std::cerr << program << ": t = " << b.t_before_tca_s << " s: return " << cavoid::plan_status_name(plan->status)
                  << ": " << plan->message << "\n";
      }
    }
    csv.end_row();
  };
  // With a return: the row's plan, whose burn (the joint one with --optimise-total) the
  // avoidance columns describe.
  auto write_with_return = [&](const cavoid::PcRestitutionPlan& plan) {
    std::optional<double> prop;
    if (propellant && plan.burn.status != cavoid::AvoidanceStatus::failed)
      prop = propellant->propellant_kg(plan.burn.dv_norm_mps);
    write(plan.burn, prop, &plan);
  };
  if (best && returns) {
    write_with_return(returns->best_in(w, in.step_s));
  } else if (best) {
    const cavoid::AvoidanceBurn b = planner.best_in(w, in.step_s);
    std::optional<double> prop;
    if (propellant && b.status != cavoid::AvoidanceStatus::failed) prop = propellant->propellant_kg(b.dv_norm_mps);
    write(b, prop, nullptr);
  } else {
    cavoid::sweep_avoidance(planner, w, in.step_s, propellant, [&](const cavoid::AvoidanceSweepRow& r) {
      if (returns)
        write_with_return(returns->plan_at(r.burn.t_before_tca_s));
      else
        write(r.burn, r.propellant_kg, nullptr);
    });
  }
  file.commit();
  return exit_status;
}

int run_tradespace(const PlanInputs& in, std::optional<double> dv_max_mps, int dv_points) {
  if (in.files.size() > 1) throw cavoid::invalid_argument("tradespace takes one FILE");
  const auto req = requirement(in);
  const auto w = window(in);
  cavoid::detail::require_positive("--step-s", in.step_s);
  const cavoid::Conjunction c = read(in.files[0]);
  const cavoid::ExactAvoidancePlanner planner(cavoid::AvoidanceProblem(c, resolve_hbr(c, in.hbr_m), req, in.object));
  // The dv axis: up to --dv-max-mps, or twice the largest minimum dv over the window.
  const double dv_max = dv_max_mps ? *dv_max_mps : cavoid::trade_space_dv_max(planner, w, in.step_s);
  cavoid::AtomicOutputFile file(in.out);
  cavoid::CsvWriter csv(file.stream());
  for (const auto& col : cavoid::trade_space_csv_columns()) csv.field(col);
  csv.end_row();
  int exit_status = cavoid::cli::exit_ok;
  cavoid::trade_space(planner, w, in.step_s, dv_max, dv_points, [&](const cavoid::TradeSpacePoint& p) {
    if (!p.minimum->usable()) exit_status = cavoid::cli::exit_uncertified;
    cavoid::write_trade_space_csv_row(csv, p);
  });
  file.commit();
  return exit_status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{cavoid::cli::cdm_description(), program};
  app.set_version_flag("--version", CAVOID_VERSION_STRING);
  app.require_subcommand(1);

  std::vector<std::string> pc_files;
  std::optional<double> pc_hbr;
  std::string pc_out = "-", miss = "projected";
  auto* pc_cmd = app.add_subcommand("pc", cavoid::cli::pc_help());
  pc_cmd->add_option("FILE", pc_files, "CDM file(s)")->required()->check(CLI::ExistingFile);
  pc_cmd->add_option("--hbr-m", pc_hbr, "Combined hard-body radius [m] (default: from the CDM)")
      ->check(finite_positive);
  pc_cmd
      ->add_option("--miss", miss,
                   "projected: the relative position projected on the encounter plane (= CARA's Pc2D, states\n"
                   "at the true TCA); cara: |r| along its in-plane direction, as CARA's PcCircle (= Pc2D_NoAdj)")
      ->check(CLI::IsMember({"projected", "cara"}))
      ->capture_default_str();
  pc_cmd->add_option("--out", pc_out, "Output CSV ('-' for standard output)")->capture_default_str();

  PlanInputs plan_in;
  bool best = false, with_nlopt = false;
  std::string thruster;
  std::optional<double> mass_kg;
  auto* plan_cmd = app.add_subcommand("plan", cavoid::cli::plan_help());
  add_plan_options(*plan_cmd, plan_in);
  plan_cmd->add_flag("--best", best, "Only the optimal burn time in the window");
  auto* thruster_opt =
      plan_cmd->add_option("--thruster", thruster, "Add propellant_kg for this thruster: " + cavoid::thruster_names());
  plan_cmd
      ->add_option("--mass-kg", mass_kg,
                   "Spacecraft mass before the burn [kg], for propellant_kg (default 1 kg, as cavoid-sweep)")
      ->check(finite_positive)
      ->needs(thruster_opt);
  plan_cmd->add_flag("--nlopt", with_nlopt, "Also solve each row with NLopt");
  cavoid::cli::add_restitution_options(*plan_cmd, plan_in.restitution);
  plan_cmd->footer(cavoid::cli::plan_restitution_help());

  PlanInputs trade_in;
  trade_in.step_s = 600.0;
  std::optional<double> dv_max_mps;
  int dv_points = 41;
  auto* trade_cmd = app.add_subcommand("tradespace", cavoid::cli::tradespace_help());
  add_plan_options(*trade_cmd, trade_in);
  trade_cmd->add_option("--dv-max-mps", dv_max_mps, "Largest dv [m/s] (default: twice the largest minimum dv)")
      ->check(finite_positive);
  trade_cmd->add_option("--dv-points", dv_points, "Number of dv values (>= 2)")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? cavoid::cli::exit_ok : cavoid::cli::exit_bad_input;
  }
  return cavoid::cli::run_reporting_errors(
      program,
      [&]() -> int {
        if (*pc_cmd) return run_pc(pc_files, pc_hbr, miss, pc_out);
        if (*plan_cmd && plan_in.restitution.requested()) cavoid::cli::require_one_file(plan_in.files.size());
        if (*plan_cmd) return run_plan(plan_in, best, thruster, mass_kg, with_nlopt);
        return run_tradespace(trade_in, dv_max_mps, dv_points);
      },
      option_names);
}
