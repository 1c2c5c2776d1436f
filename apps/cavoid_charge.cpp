// cavoid-charge: three-phase electrostatic collision avoidance (Wang & Schaub 2009).
// Subcommands plan, simulate and sweep; parses, calls the library, writes CSV.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_exit.hpp"
#include "cli_validators.hpp"
#include "output_file.hpp"

namespace {

using cavoid::cli::finite_number;
using cavoid::cli::finite_positive;

std::vector<double> components(const cavoid::Vector3d& v) { return {v(0), v(1), v(2)}; }

/// Options shared by the subcommands; defaults are the paper's Eqs. (64)-(65)
/// (electrostatic/wang_schaub_cases.hpp).
struct Inputs {
  Inputs() { set_state(cavoid::wang_schaub::eq65_state()); }
  void set_state(const cavoid::TwoCraftState& s) {
    r1 = components(s.r1_m), v1 = components(s.v1_mps), r2 = components(s.r2_m), v2 = components(s.v2_mps);
  }

  double m1_kg = cavoid::wang_schaub::eq64_pair().m1_kg, m2_kg = cavoid::wang_schaub::eq64_pair().m2_kg;
  std::vector<double> r1, v1, r2, v2;
  double r_o_m = cavoid::wang_schaub::eq64_request().r_o_m, r_s_m = cavoid::wang_schaub::eq64_request().r_s_m;
  double gamma = cavoid::wang_schaub::eq64_request().gamma;
  double mu_I = cavoid::wang_schaub::eq64_request().mu_I_m3ps2;
  std::string optimise;  // "", "j1", "j2"
  std::string branch = "periapsis";
  std::optional<double> debye_m;
  bool compensate = false;
  std::string integrator = "quadrature";
  std::optional<std::string> robust_debye;  // "L0,L1" as typed
  std::optional<double> sphere_radius_m;
  double coulomb_constant = cavoid::constants::wang_schaub_coulomb_constant;
  std::string out = "-";

  cavoid::TwoCraftState state() const {
    auto v = [](const std::vector<double>& x) { return cavoid::Vector3d(x[0], x[1], x[2]); };
    return {v(r1), v(v1), v(r2), v(v2)};
  }
  cavoid::ChargedPair pair() const { return {m1_kg, m2_kg, coulomb_constant}; }
  cavoid::FlightIntegrator flight_integrator() const {
    return integrator == "cvode" ? cavoid::FlightIntegrator::cvode : cavoid::FlightIntegrator::quadrature;
  }
  cavoid::ScheduleRequest request() const {
    cavoid::ScheduleRequest q;
    q.r_o_m = r_o_m, q.r_s_m = r_s_m, q.gamma = gamma, q.mu_I_m3ps2 = mu_I;
    q.branch = branch == "apoapsis"   ? cavoid::ScheduleBranch::apoapsis
               : branch == "circular" ? cavoid::ScheduleBranch::circular
                                      : cavoid::ScheduleBranch::periapsis;
    return q;
  }
};

void add_schedule_options(CLI::App& app, Inputs& in);
void add_flight_options(CLI::App& app, Inputs& in);

void add_common(CLI::App& app, Inputs& in, bool planning) {
  // Physically sensible ranges (input errors outside): a 1 g chip-sat to a 1e9 kg structure
  // (2000 ISS masses); k_c within 1 % of 1/(4 pi eps0) (the option chooses the paper's or
  // CODATA's value, not another universe's).
  const auto mass_range = cavoid::cli::number_in_range(1e-3, 1e9);
  app.add_option("--m1-kg", in.m1_kg, "Mass of craft 1 [kg], 1e-3 to 1e9")->check(mass_range)->capture_default_str();
  app.add_option("--m2-kg", in.m2_kg, "Mass of craft 2 [kg], 1e-3 to 1e9")->check(mass_range)->capture_default_str();
  cavoid::cli::add_vector3_option(app, "--r1-m", in.r1, "Initial inertial position of craft 1 x,y,z [m]");
  cavoid::cli::add_vector3_option(app, "--v1-mps", in.v1, "Initial inertial velocity of craft 1 x,y,z [m/s]");
  cavoid::cli::add_vector3_option(app, "--r2-m", in.r2, "Initial inertial position of craft 2 x,y,z [m]");
  cavoid::cli::add_vector3_option(app, "--v2-mps", in.v2, "Initial inertial velocity of craft 2 x,y,z [m/s]");
  app.add_option("--r-o-m", in.r_o_m, "Trigger separation r_o [m]: charging starts when the drift reaches it")
      ->check(finite_positive)
      ->capture_default_str();
  app.add_option("--r-s-m", in.r_s_m, "Safety distance r_s [m]")->check(finite_positive)->capture_default_str();
  app.add_option("--gamma", in.gamma, "Safety factor: closest approach gamma r_s (>= 1)")
      ->check(finite_positive)
      ->capture_default_str();
  app.add_option("--coulomb-constant", in.coulomb_constant,
                 "k_c [N m^2/C^2] (paper 8.99e9; CODATA 8.9875517923e9), 8.9e9 to 9.1e9")
      ->check(cavoid::cli::number_in_range(8.9e9, 9.1e9));
  if (!planning) return;
  add_schedule_options(app, in);
  app.add_option("--debye-m", in.debye_m, "Debye length [m] for the shielded flight (omitted: no shielding)")
      ->check(finite_positive);
  add_flight_options(app, in);
  app.add_option("--sphere-radius-m", in.sphere_radius_m,
                 "Craft radius R [m], 2 R < r_s: also report sphere potentials [V] for an equal split of each\n"
                 "charge product")
      ->check(finite_positive);
}

void add_schedule_options(CLI::App& app, Inputs& in) {
  auto* mu = app.add_option("--mu-I-m3ps2", in.mu_I, "Phase I parameter mu_I < 0 [m^3/s^2] (Eq. 6)")
                 ->check(finite_number)
                 ->capture_default_str();
  app.add_option("--optimise,--optimize", in.optimise,
                 "Choose mu_I minimising J1 (peak charge) or J2 (mean charge), Eq. 66 (--optimize: the same)")
      ->check(CLI::IsMember({"j1", "j2"}))
      ->excludes(mu);
  app.add_option("--branch", in.branch, "D at the periapsis or apoapsis of Phase II, or a circular Phase II")
      ->check(CLI::IsMember({"periapsis", "apoapsis", "circular"}))
      ->capture_default_str();
}

void add_flight_options(CLI::App& app, Inputs& in) {
  app.add_flag("--compensate-debye", in.compensate,
               "Re-target the schedule at the Debye length with the flight in the loop (beyond the paper)");
  app.add_option("--integrator", in.integrator,
                 "How the shielded flight is computed: exact quadrature (energy and angular momentum), or CVODE "
                 "(the independent check)")
      ->check(CLI::IsMember({"quadrature", "cvode"}))
      ->capture_default_str();
}

cavoid::ChargeSchedule plan(const Inputs& in, std::optional<cavoid::MuIOptimum>* optimum = nullptr) {
  if (!in.optimise.empty()) {
    auto o = cavoid::optimise_mu_I(in.state(), in.pair(), in.request(),
                                   in.optimise == "j1" ? cavoid::ChargeCost::j1 : cavoid::ChargeCost::j2);
    if (optimum) *optimum = o;
    return o.schedule;
  }
  return cavoid::plan_three_phase(in.state(), in.pair(), in.request());
}

cavoid::CompensatedSchedule compensate(const Inputs& in, const cavoid::ChargeSchedule& ideal, double debye_m) {
  cavoid::CompensationOptions options;
  options.integrator = in.flight_integrator();
  auto c = cavoid::compensate_debye(ideal, in.pair(), in.r_o_m, in.gamma * in.r_s_m, debye_m, options);
  if (c.force_vanishes) throw cavoid::no_solution("Debye compensation: " + c.message);
  if (!c.converged) throw cavoid::convergence_error("Debye compensation did not converge: " + c.message);
  return c;
}

/// --robust-debye-m "L0,L1": L0 finite and > 0, L1 >= L0 or inf.
cavoid::RobustDebyeRequest robust_request(const Inputs& in) {
  const std::string& text = *in.robust_debye;
  const std::string option = "--robust-debye-m '" + text + "'";
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw cavoid::invalid_argument(option + " must be two lengths L0,L1 [m]");
  auto number = [&](const std::string& field, const char* which) {
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (field.empty() || end != field.c_str() + field.size() || std::isnan(v))
      throw cavoid::invalid_argument(option + ": " + which + " '" + field + "' is not a number");
    return v;
  };
  cavoid::RobustDebyeRequest r;
  r.from_m = number(text.substr(0, comma), "L0");
  r.to_m = number(text.substr(comma + 1), "L1");
  if (!(std::isfinite(r.from_m) && r.from_m > 0.0))
    throw cavoid::invalid_argument(option + ": L0 must be finite and > 0");
  if (!(r.to_m >= r.from_m)) throw cavoid::invalid_argument(option + ": L1 must be >= L0 (inf allowed)");
  r.integrator = in.flight_integrator();
  return r;
}

void write_plan(std::ostream& out, const Inputs& in) {
  std::optional<cavoid::MuIOptimum> optimum;
  const std::optional<cavoid::RobustDebyeRequest> robust_in =
      in.robust_debye ? std::optional<cavoid::RobustDebyeRequest>(robust_request(in)) : std::nullopt;
  const cavoid::ChargeSchedule ideal = plan(in, &optimum);
  std::optional<cavoid::SimulationResult> check;
  if (in.debye_m) check = cavoid::fly_schedule(ideal, *in.debye_m, in.flight_integrator());
  std::optional<cavoid::CompensatedSchedule> compensated;
  if (in.compensate) compensated = compensate(in, ideal, *in.debye_m);
  std::optional<cavoid::RobustSchedule> robust;
  if (robust_in) robust = cavoid::plan_debye_robust(ideal, in.pair(), in.r_o_m, in.gamma * in.r_s_m, *robust_in);

  cavoid::ChargePlanRow row;
  row.robust_columns = robust.has_value();
  row.debye_length_m = in.debye_m;
  if (optimum) row.optimum_on_edge = optimum->on_lower_edge ? "lower" : optimum->on_upper_edge ? "upper" : "no";
  row.sphere_radius_m = in.sphere_radius_m;
  row.coulomb_constant = in.coulomb_constant;
  cavoid::CsvWriter csv(out);
  cavoid::write_charge_plan_header(csv, robust.has_value());
  row.schedule = &ideal, row.kind = "ideal", row.check = check ? &*check : nullptr;
  cavoid::write_charge_plan_row(csv, row);
  if (compensated) {
    row.schedule = &compensated->schedule, row.kind = "debye_compensated", row.check = &compensated->check;
    cavoid::write_charge_plan_row(csv, row);
  }
  if (robust) {
    // Its flight check is at the worst Debye length (debye_m empty when that is no shielding).
    row.schedule = &robust->schedule, row.kind = "debye_robust", row.check = &robust->check_at_worst;
    row.debye_length_m =
        std::isfinite(robust->worst.debye_m) ? std::optional<double>(robust->worst.debye_m) : std::nullopt;
    row.robust = &*robust;
    cavoid::write_charge_plan_row(csv, row);
  }
}

/// The most rows a run may write (simulate's samples, a sweep's points): a documented
/// limit a user would not reach by accident, refused before any work.
constexpr double row_limit = static_cast<double>(cavoid::constants::max_rows);

void check_row_limit(double rows, const std::string& option, const std::string& why) {
  if (!(rows <= row_limit))
    throw cavoid::invalid_argument(option + " implies " + cavoid::format_shortest(std::ceil(rows)) + " rows (" + why +
                                   "), above the limit of " + cavoid::format_shortest(row_limit) + " rows");
}

void write_simulation(std::ostream& out, const Inputs& in, double sample_s) {
  cavoid::ChargeSchedule s = plan(in);
  const double debye = in.debye_m ? *in.debye_m : cavoid::constants::no_shielding;
  if (in.compensate) s = compensate(in, s, debye).schedule;
  check_row_limit(cavoid::encounter_sample_count(s, sample_s), "--sample-s " + cavoid::format_shortest(sample_s),
                  "drift " + cavoid::format_shortest(s.t_A_s) + " s, charged " +
                      cavoid::format_shortest(s.t_B_s + s.t_II_s + s.t_III_s) + " s and coast " +
                      cavoid::format_shortest(s.t_A_s) + " s");
  cavoid::CsvWriter csv(out);
  cavoid::write_charge_trajectory_header(csv);
  cavoid::fly_encounter(
      in.state(), in.pair(), s, debye, sample_s,
      [&](const cavoid::EncounterSample& sample) { cavoid::write_charge_trajectory_row(csv, sample); }, {},
      in.flight_integrator());
}

/// Q_I = 1.0, 1.1, ..., 5.0 x Q_I,c: the periapsis rows of the Fig. 8 sweep.
std::vector<double> fig8_multiples() {
  std::vector<double> multiples;
  for (int k = 0; k <= 40; ++k) multiples.push_back(1.0 + 0.1 * k);
  return multiples;
}

void write_sweep(std::ostream& out, const Inputs& in, const std::string& kind, double lo, double hi, int points,
                 bool log_spacing) {
  cavoid::CsvWriter csv(out);
  if (kind == "debye") {
    const cavoid::DebyeSweepGrid grid{lo, hi, points, log_spacing};
    grid.validate();
    const cavoid::ChargeSchedule s = plan(in);
    cavoid::write_debye_sweep_header(csv, in.compensate);
    cavoid::DebyeSweepOptions options;
    options.integrator = in.flight_integrator();
    options.compensate = in.compensate;
    cavoid::sweep_debye_length(s, in.pair(), in.r_o_m, in.gamma * in.r_s_m, grid, options,
                               [&](const cavoid::DebyeSweepPoint& p) { cavoid::write_debye_sweep_row(csv, p); });
    return;
  }
  if (kind == "d") {
    const auto multiples = fig8_multiples();
    const double rows_per_d = 1.0 + static_cast<double>(multiples.size());
    check_row_limit(points * rows_per_d, "--points " + std::to_string(points),
                    cavoid::format_shortest(rows_per_d) + " rows for each d");
    cavoid::write_impact_parameter_sweep_header(csv);
    long feasible = 0;
    cavoid::sweep_impact_parameter(in.state(), in.pair(), in.request(), lo, hi, points, multiples,
                                   [&](const cavoid::ImpactParameterPoint& p) {
                                     feasible += p.status == cavoid::SweepPointStatus::ok;
                                     cavoid::write_impact_parameter_sweep_row(csv, p);
                                   });
    if (feasible == 0)
      throw cavoid::no_solution("no d in [" + cavoid::format_shortest(lo) + ", " + cavoid::format_shortest(hi) +
                                "] m of the sweep has a schedule");
    return;
  }
  cavoid::write_mu_I_sweep_header(csv);
  long feasible = 0;
  cavoid::sweep_mu_I(in.state(), in.pair(), in.request(), lo, hi, points, [&](const cavoid::MuIPoint& p) {
    feasible += p.status == cavoid::SweepPointStatus::ok;
    cavoid::write_mu_I_sweep_row(csv, p);
  });
  if (feasible == 0)
    throw cavoid::no_solution("no |mu_I| in [" + cavoid::format_shortest(lo) + ", " + cavoid::format_shortest(hi) +
                              "] m^3/s^2 of the sweep has a schedule");
}

/// Options that conflict or do not apply: refused, never silently ignored.
void check_planning_options(const CLI::App& command, const Inputs& in) {
  if (in.compensate && !in.debye_m) throw cavoid::invalid_argument("--compensate-debye needs --debye-m");
  // plan flies a schedule only at --debye-m or over --robust-debye-m: otherwise --integrator
  // would be silently ignored (simulate always flies).
  if (command.get_name() == "plan" && command.count("--integrator") > 0 && !in.debye_m && !in.robust_debye)
    throw cavoid::invalid_argument("--integrator " + in.integrator +
                                   " applies to the shielded flight of plan, which needs --debye-m (or "
                                   "--robust-debye-m): without them nothing is flown");
  if (in.branch == "circular" && command.count("--mu-I-m3ps2") > 0)
    throw cavoid::invalid_argument("--mu-I-m3ps2 = " + cavoid::format_shortest(in.mu_I) +
                                   " does not apply to --branch circular: its mu_I is mu_I,c, fixed by the geometry "
                                   "(Eq. 24)");
  if (in.sphere_radius_m && !(2.0 * *in.sphere_radius_m < in.r_s_m))
    throw cavoid::invalid_argument("--sphere-radius-m = " + cavoid::format_shortest(*in.sphere_radius_m) +
                                   " m: two craft of that radius would touch at the safety distance r_s = " +
                                   cavoid::format_shortest(in.r_s_m) + " m (needs 2 R < r_s)");
}

/// The sweep subcommand's own options.
struct SweepArgs {
  std::string kind = "mu-I";
  double lo = 0, hi = 0;
  int points = 200;
  bool log_spacing = false;
};

/// The subcommands and what they set.
struct Commands {
  Inputs plan_in, sim_in, sweep_in;
  double sample_s = 5.0;
  SweepArgs sweep;
  CLI::App* plan_cmd = nullptr;
  CLI::App* sim_cmd = nullptr;
  CLI::App* sweep_cmd = nullptr;
};

std::string app_description() {
  return "cavoid-charge: electrostatic collision avoidance of two close craft with a repel-attract-repel\n"
         "piece-wise constant charge schedule (Wang & Schaub 2009). SI units; charge products in uC^2\n"
         "(1e-12 C^2); mu = -k_c Q (m1 + m2) / (m1 m2) (Eq. 6). Positions and velocities are inertial; the\n"
         "relative state is craft 2 minus craft 1. Defaults are the paper's Eqs. (64)-(65) case.\n\n"
         "Times: t_A_s is the free drift from the given state to the trigger point A (separation r_o);\n"
         "t_B_s, t_II_s, t_III_s are the DURATIONS of Phases I, II, III, Phase I starting at A. A schedule\n"
         "can be re-integrated from these numbers alone.\n\n"
         "No schedule (exit 4, the message names the paper's condition): a drift that never comes within\n"
         "r_o or passes at d >= gamma r_s (no collision to avoid), |mu_I| below |mu_I,c| (Eq. 24), no\n"
         "root of r_p,II = gamma r_s on the branch, a head-on approach (d = 0: this scheme cannot deflect\n"
         "it). Row limit: a run writes at most 1e7 rows (simulate's samples, a sweep's points); a request\n"
         "beyond it is refused before any work (exit 2).\n\n" +
         std::string(cavoid::cli::exit_status_help());
}

void add_plan_command(CLI::App& app, Commands& c) {
  Inputs& plan_in = c.plan_in;
  CLI::App* plan_cmd = c.plan_cmd =
      app.add_subcommand("plan",
                         "Plan the three-phase schedule; one CSV row (two with --compensate-debye):\n"
                         "t_A_s,t_B_s,t_II_s,t_III_s,mu_I_m3ps2,mu_II_m3ps2,Q_I_uC2,Q_II_uC2,Q_III_uC2,r_D_m,\n"
                         "r_min_ideal_m,r_min_debye_m,exit_angle_debye_deg,J1_uC2,J2_uC2, then schedule,branch,\n"
                         "mu_III_m3ps2,debye_m,exit_speed_change_debye_mps,optimum_on_edge,V_I_V,V_II_V,V_III_V.\n"
                         "r_min_debye_m/exit_angle_debye_deg: the flight at --debye-m (by --integrator, default\n"
                         "quadrature), empty without it.");
  add_common(*plan_cmd, plan_in, true);
  plan_cmd->add_option("--robust-debye-m", plan_in.robust_debye,
                       "L0,L1 [m] (L1 may be inf): add the schedule=debye_robust row, one schedule keeping\n"
                       "r_min >= gamma r_s for every Debye length in [L0, L1], with worst_debye_m, r_min_worst_m,\n"
                       "extra_J1_uC2, extra_J2_uC2 (over the ideal schedule) appended to every row");
  plan_cmd->add_option("--out", plan_in.out, "Output CSV ('-' for standard output)")->capture_default_str();
}

void add_simulate_command(CLI::App& app, Commands& c) {
  Inputs& sim_in = c.sim_in;
  double& sample_s = c.sample_s;
  CLI::App* sim_cmd = c.sim_cmd =
      app.add_subcommand("simulate",
                         "Fly the planned schedule (at --debye-m, else unshielded; --integrator) and write the\n"
                         "trajectory: t_s (from the given state), phase (0 drift, 1-3, 4 coast), relative\n"
                         "x_m..vz_mps, r_m, and inertial r1_*_m, r2_*_m. The rows are streamed to the output;\n"
                         "at most 1e7 (about (2 t_A + t_B + t_II + t_III) / --sample-s).");
  add_common(*sim_cmd, sim_in, true);
  sim_cmd->add_option("--sample-s", sample_s, "Sample interval [s]")->check(finite_positive)->capture_default_str();
  sim_cmd->add_option("--out", sim_in.out, "Output CSV ('-' for standard output)")->capture_default_str();
}

void add_sweep_command(CLI::App& app, Commands& c) {
  Inputs& sweep_in = c.sweep_in;
  SweepArgs& a = c.sweep;
  CLI::App* sweep_cmd = c.sweep_cmd =
      app.add_subcommand("sweep",
                         "Design sweeps. --kind mu-I (paper Fig. 10; defaults Eq. 67: R2=(-16,6,0),\n"
                         "V2=(0.03,0,0), r_s=7): one row per |mu_I| value (--points rows):\n"
                         "mu_I_abs_m3ps2,Q_I_uC2,Q_II_uC2,t_B_s,t_II_s,J1_uC2,J2_uC2,status.\n"
                         "--kind d (paper Fig. 8; defaults Eq. 62: R2=(20,d,0), V2=(-0.03,0,0), r_s=5): for\n"
                         "each of the --points values of d, the circular row and the periapsis rows for\n"
                         "Q_I = 1.0, 1.1 ... 5.0 x Q_I,c (42 rows per d; 1.0 x is the circular transition):\n"
                         "d_m,solution (circular|periapsis),Q_I_uC2,Q_II_uC2,Q_II_abs_gt_Q_I,status.\n"
                         "status is ok, or no_solution for a point without a schedule (its numbers empty);\n"
                         "a sweep in which no point has a schedule exits 4.\n"
                         "--kind debye (defaults as plan: Eqs. 64-65): the planned schedule flown at each Debye\n"
                         "length from --from to --to [m] (default 10 to 1000, --log for geometric spacing):\n"
                         "debye_m,r_min_m,exit_angle_deg,exit_speed_change_mps; --compensate-debye adds the\n"
                         "schedule re-targeted at each: compensated_converged,compensated_r_min_m,\n"
                         "compensated_exit_angle_deg,compensated_Q_II_uC2,compensated_Q_III_uC2,\n"
                         "compensated_J1_uC2,compensated_J2_uC2,extra_J1_uC2,extra_J2_uC2.");
  add_common(*sweep_cmd, sweep_in, false);
  add_schedule_options(*sweep_cmd, sweep_in);
  add_flight_options(*sweep_cmd, sweep_in);
  sweep_cmd->add_flag("--log", a.log_spacing, "--kind debye: geometric spacing of the Debye lengths");
  sweep_cmd->add_option("--kind", a.kind, "mu-I, d or debye")
      ->check(CLI::IsMember({"mu-I", "d", "debye"}))
      ->capture_default_str();
  sweep_cmd
      ->add_option("--from", a.lo,
                   "Sweep start: |mu_I| [m^3/s^2] (default |mu_I,c|, the circular transition), d [m] (default 0.1)\n"
                   "or lambda_d [m] (default 10)")
      ->check(finite_positive);
  sweep_cmd
      ->add_option("--to", a.hi,
                   "Sweep end: |mu_I| (default 20 |mu_I,c|), d [m] (default 0.999 gamma r_s) or lambda_d [m]\n"
                   "(default 1000)")
      ->check(finite_positive);
  sweep_cmd
      ->add_option("--points", a.points,
                   "Number of sweep values, both ends included (mu-I and d: at least 2; debye: 1 to 1000000)")
      ->check(cavoid::cli::whole_number_in_range(1, 1000000))
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep_in.out, "Output CSV ('-' for standard output)")->capture_default_str();
}

/// sweep: the paper's defaults for each figure unless the user gave the option, then the rows.
void run_sweep_command(const CLI::App& command, Inputs& sweep_in, SweepArgs a) {
  const std::string& kind = a.kind;
  double &lo = a.lo, &hi = a.hi;
  auto given = [&](const char* name) { return command.count(name) > 0; };
  const Inputs defaults_of_figure = [&] {
    Inputs figure;
    figure.set_state(kind == "d" ? cavoid::wang_schaub::eq62_state(cavoid::wang_schaub::eq62_default_d_m)
                                 : cavoid::wang_schaub::eq67_state());
    return figure;
  }();
  if (kind != "debye")
    for (const char* debye_only :
         {"--mu-I-m3ps2", "--optimise", "--branch", "--compensate-debye", "--integrator", "--log"})
      if (given(debye_only)) throw cavoid::invalid_argument(std::string(debye_only) + " applies to --kind debye");
  if (kind == "debye") {
    if (!given("--from")) lo = 10.0;
    if (!given("--to")) hi = 1000.0;
  } else {
    if (!given("--r2-m")) sweep_in.r2 = defaults_of_figure.r2;
    if (!given("--v2-mps")) sweep_in.v2 = defaults_of_figure.v2;
  }
  if (kind == "d") {
    if (!given("--r-s-m")) sweep_in.r_s_m = cavoid::wang_schaub::eq62_r_s_m;
    if (!given("--from")) lo = 0.1;
    if (!given("--to")) hi = 0.999 * sweep_in.gamma * sweep_in.r_s_m;
  }
  cavoid::AtomicOutputFile file(sweep_in.out);
  write_sweep(file.stream(), sweep_in, kind, lo, hi, a.points, a.log_spacing);
  file.commit();
}

int run_command(Commands& c) {
  if (*c.plan_cmd) {
    check_planning_options(*c.plan_cmd, c.plan_in);
    cavoid::AtomicOutputFile file(c.plan_in.out);
    write_plan(file.stream(), c.plan_in);
    file.commit();
  } else if (*c.sim_cmd) {
    check_planning_options(*c.sim_cmd, c.sim_in);
    cavoid::AtomicOutputFile file(c.sim_in.out);
    write_simulation(file.stream(), c.sim_in, c.sample_s);
    file.commit();
  } else {
    run_sweep_command(*c.sweep_cmd, c.sweep_in, c.sweep);
  }
  return int(cavoid::cli::exit_ok);
}

}  // namespace

/// The sweep's library parameter names in messages, and the options that set them.
const cavoid::cli::OptionNames sweep_option_names{{"mu_min_abs", "--from"},
                                                  {"mu_max_abs", "--to"},
                                                  {"d_min_m", "--from"},
                                                  {"d_max_m", "--to"},
                                                  {"points", "--points"}};

int main(int argc, char** argv) {
  CLI::App app{app_description(), "cavoid-charge"};
  app.set_version_flag("--version", CAVOID_VERSION_STRING);
  app.require_subcommand(1);
  Commands commands;
  add_plan_command(app, commands);
  add_simulate_command(app, commands);
  add_sweep_command(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return cavoid::cli::run_reporting_errors(
      "cavoid-charge", [&] { return run_command(commands); }, sweep_option_names);
}
