// cavoid-charge: three-phase electrostatic collision avoidance (Wang & Schaub 2009).
// Subcommands plan, simulate and sweep; parses, calls the library, writes CSV.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_validators.hpp"

namespace {

using cavoid::cli::finite_number;
using cavoid::cli::finite_positive;

/// Options shared by the subcommands; defaults are the paper's Eqs. (64)-(65).
struct Inputs {
  double m1_kg = 50, m2_kg = 50;
  std::vector<double> r1{0, 0, 0}, v1{0, 0, 0}, r2{-16, 3, 0}, v2{0.02, 0, 0};
  double r_o_m = 15, r_s_m = 7, gamma = 1;
  double mu_I = -0.01;
  std::string optimize;  // "", "j1", "j2"
  std::string branch = "periapsis";
  std::optional<double> debye_m;
  bool compensate = false;
  std::optional<double> sphere_radius_m;
  double coulomb_constant = cavoid::constants::wang_schaub_coulomb_constant;
  std::string out = "-";

  cavoid::TwoCraftState state() const {
    auto v = [](const std::vector<double>& x) { return cavoid::Vector3d(x[0], x[1], x[2]); };
    return {v(r1), v(v1), v(r2), v(v2)};
  }
  cavoid::ChargedPair pair() const { return {m1_kg, m2_kg, coulomb_constant}; }
  cavoid::ScheduleRequest request() const {
    cavoid::ScheduleRequest q;
    q.r_o_m = r_o_m, q.r_s_m = r_s_m, q.gamma = gamma, q.mu_I_m3ps2 = mu_I;
    q.branch = branch == "apoapsis"   ? cavoid::ScheduleBranch::apoapsis
               : branch == "circular" ? cavoid::ScheduleBranch::circular
                                      : cavoid::ScheduleBranch::periapsis;
    return q;
  }
};

void add_common(CLI::App& app, Inputs& in, bool planning) {
  app.add_option("--m1-kg", in.m1_kg, "Mass of craft 1 [kg]")->check(finite_positive)->capture_default_str();
  app.add_option("--m2-kg", in.m2_kg, "Mass of craft 2 [kg]")->check(finite_positive)->capture_default_str();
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
  app.add_option("--coulomb-constant", in.coulomb_constant, "k_c [N m^2/C^2] (paper 8.99e9; CODATA 8.9875517923e9)")
      ->check(finite_positive);
  if (!planning) return;
  auto* mu = app.add_option("--mu-I-m3ps2", in.mu_I, "Phase I parameter mu_I < 0 [m^3/s^2] (Eq. 6)")
                 ->check(finite_number)
                 ->capture_default_str();
  app.add_option("--optimize", in.optimize, "Choose mu_I minimising J1 (peak charge) or J2 (mean charge), Eq. 66")
      ->check(CLI::IsMember({"j1", "j2"}))
      ->excludes(mu);
  app.add_option("--branch", in.branch, "D at the periapsis or apoapsis of Phase II, or a circular Phase II")
      ->check(CLI::IsMember({"periapsis", "apoapsis", "circular"}))
      ->capture_default_str();
  app.add_option("--debye-m", in.debye_m, "Debye length [m] for the CVODE check (omitted: no shielding)")
      ->check(finite_positive);
  app.add_flag("--compensate-debye", in.compensate,
               "Re-target the schedule with CVODE in the loop for --debye-m (beyond the paper)");
  app.add_option("--sphere-radius-m", in.sphere_radius_m,
                 "Craft radius [m]: also report sphere potentials [V] for an equal split of each charge product")
      ->check(finite_positive);
}

cavoid::ChargeSchedule plan(const Inputs& in, std::optional<cavoid::MuIOptimum>* optimum = nullptr) {
  if (!in.optimize.empty()) {
    auto o = cavoid::optimize_mu_I(in.state(), in.pair(), in.request(),
                                   in.optimize == "j1" ? cavoid::ChargeCost::j1 : cavoid::ChargeCost::j2);
    if (optimum) *optimum = o;
    return o.schedule;
  }
  return cavoid::plan_three_phase(in.state(), in.pair(), in.request());
}

void write_plan(std::ostream& out, const Inputs& in) {
  std::optional<cavoid::MuIOptimum> optimum;
  const cavoid::ChargeSchedule ideal = plan(in, &optimum);
  cavoid::CsvWriter csv(out);
  for (const char* c : {"t_A_s",
                        "t_B_s",
                        "t_II_s",
                        "t_III_s",
                        "mu_I_m3ps2",
                        "mu_II_m3ps2",
                        "Q_I_uC2",
                        "Q_II_uC2",
                        "Q_III_uC2",
                        "r_D_m",
                        "r_min_ideal_m",
                        "r_min_debye_m",
                        "exit_angle_debye_deg",
                        "J1_uC2",
                        "J2_uC2",
                        "schedule",
                        "branch",
                        "mu_III_m3ps2",
                        "debye_m",
                        "exit_speed_change_debye_mps",
                        "optimum_on_edge",
                        "V_I_V",
                        "V_II_V",
                        "V_III_V"})
    csv.field(std::string(c));
  csv.end_row();
  auto row = [&](const cavoid::ChargeSchedule& s, const char* kind, const cavoid::SimulationResult* check, double j1,
                 double j2) {
    const double uc2 = 1e12;
    csv.field(s.t_A_s).field(s.t_B_s).field(s.t_II_s).field(s.t_III_s).field(s.mu_I_m3ps2).field(s.mu_II_m3ps2);
    csv.field(s.Q_I_c2 * uc2).field(s.Q_II_c2 * uc2).field(s.Q_III_c2 * uc2).field(s.r_D_m).field(s.r_min_ideal_m);
    if (check) {
      csv.field(check->r_min_m).field(check->exit_angle_deg);
    } else {
      csv.empty().empty();
    }
    csv.field(j1 * uc2).field(j2 * uc2).field(std::string(kind)).field(std::string(cavoid::branch_name(s.branch)));
    csv.field(s.mu_III_m3ps2);
    if (in.debye_m) {
      csv.field(*in.debye_m);
    } else {
      csv.empty();
    }
    if (check) {
      csv.field(check->exit_speed_change_mps);
    } else {
      csv.empty();
    }
    if (optimum) {
      csv.field(std::string(optimum->on_lower_edge ? "lower" : optimum->on_upper_edge ? "upper" : "no"));
    } else {
      csv.empty();
    }
    for (double q : {s.Q_I_c2, s.Q_II_c2, s.Q_III_c2}) {
      if (in.sphere_radius_m) {
        csv.field(
            cavoid::sphere_potential_v(cavoid::equal_split_charge_c(q), *in.sphere_radius_m, in.coulomb_constant));
      } else {
        csv.empty();
      }
    }
    csv.end_row();
  };
  std::optional<cavoid::SimulationResult> check;
  if (in.debye_m) check = cavoid::simulate_schedule(ideal, *in.debye_m);
  row(ideal, "ideal", check ? &*check : nullptr, ideal.J1_c2(), ideal.J2_c2());
  if (in.compensate) {
    const auto c = cavoid::compensate_debye(ideal, in.pair(), in.r_o_m, in.gamma * in.r_s_m, *in.debye_m);
    if (!c.converged)
      throw std::runtime_error("Debye compensation did not converge: residual " + cavoid::format_shortest(c.residual) +
                               " after " + std::to_string(c.iterations) + " iterations");
    row(c.schedule, "debye_compensated", &c.check, cavoid::peak_charge_product_c2(c.schedule),
        cavoid::mean_charge_product_c2(c.schedule));
  }
}

void write_simulation(std::ostream& out, const Inputs& in, double sample_s) {
  cavoid::ChargeSchedule s = plan(in);
  const double debye = in.debye_m ? *in.debye_m : cavoid::constants::no_shielding;
  if (in.compensate) {
    const auto c = cavoid::compensate_debye(s, in.pair(), in.r_o_m, in.gamma * in.r_s_m, debye);
    if (!c.converged)
      throw std::runtime_error("Debye compensation did not converge: residual " + cavoid::format_shortest(c.residual) +
                               " after " + std::to_string(c.iterations) + " iterations");
    s = c.schedule;
  }
  cavoid::SimulationOptions options;
  options.sample_interval_s = sample_s;
  const auto result = cavoid::simulate_schedule(s, debye, options);
  const auto st = in.state();
  const double m1 = in.m1_kg, m2 = in.m2_kg, m = m1 + m2;
  const cavoid::Vector3d cm0 = (m1 * st.r1_m + m2 * st.r2_m) / m, vcm = (m1 * st.v1_mps + m2 * st.v2_mps) / m;
  cavoid::CsvWriter csv(out);
  for (const char* c : {"t_s", "phase", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "r_m", "r1_x_m", "r1_y_m",
                        "r1_z_m", "r2_x_m", "r2_y_m", "r2_z_m"})
    csv.field(std::string(c));
  csv.end_row();
  auto emit = [&](double t, int phase, const cavoid::KeplerState& rel) {
    const cavoid::Vector3d cm = cm0 + vcm * t;
    const cavoid::Vector3d r1 = cm - (m2 / m) * rel.r_m, r2 = cm + (m1 / m) * rel.r_m;
    csv.field(t).field(static_cast<long long>(phase));
    for (int i = 0; i < 3; ++i) csv.field(rel.r_m(i));
    for (int i = 0; i < 3; ++i) csv.field(rel.v_mps(i));
    csv.field(rel.r_m.norm());
    for (int i = 0; i < 3; ++i) csv.field(r1(i));
    for (int i = 0; i < 3; ++i) csv.field(r2(i));
    csv.end_row();
  };
  const auto rel0 = st.relative();
  for (double t = 0.0; t < s.t_A_s; t += sample_s) emit(t, 0, {rel0.r_m + t * rel0.v_mps, rel0.v_mps});
  for (const auto& sample : result.samples) emit(s.t_A_s + sample.t_from_A_s, sample.phase, sample.relative);
  const double t_E = s.t_A_s + s.t_B_s + s.t_II_s + s.t_III_s;
  for (double dt = sample_s; dt <= s.t_A_s; dt += sample_s)
    emit(t_E + dt, 4, {result.at_E.r_m + dt * result.at_E.v_mps, result.at_E.v_mps});
}

void write_sweep(std::ostream& out, const Inputs& in, const std::string& kind, double lo, double hi, int points) {
  cavoid::CsvWriter csv(out);
  if (kind == "d") {
    std::vector<double> multiples;
    for (int k = 0; k <= 40; ++k) multiples.push_back(1.0 + 0.1 * k);
    const auto rows = cavoid::sweep_impact_parameter(in.state(), in.pair(), in.request(), lo, hi, points, multiples);
    for (const char* c : {"d_m", "solution", "Q_I_uC2", "Q_II_uC2", "Q_II_abs_gt_Q_I"}) csv.field(std::string(c));
    csv.end_row();
    for (const auto& r : rows) {
      csv.field(r.d_m)
          .field(std::string(r.circular ? "circular" : "periapsis"))
          .field(r.Q_I_c2 * 1e12)
          .field(r.Q_II_c2 * 1e12);
      csv.field(static_cast<long long>(std::abs(r.Q_II_c2) > r.Q_I_c2));
      csv.end_row();
    }
    return;
  }
  const auto rows = cavoid::sweep_mu_I(in.state(), in.pair(), in.request(), lo, hi, points);
  for (const char* c : {"mu_I_abs_m3ps2", "Q_I_uC2", "Q_II_uC2", "t_B_s", "t_II_s", "J1_uC2", "J2_uC2"})
    csv.field(std::string(c));
  csv.end_row();
  for (const auto& r : rows) {
    const auto& s = r.schedule;
    csv.field(r.mu_I_abs_m3ps2).field(s.Q_I_c2 * 1e12).field(s.Q_II_c2 * 1e12).field(s.t_B_s).field(s.t_II_s);
    csv.field(s.J1_c2() * 1e12).field(s.J2_c2() * 1e12);
    csv.end_row();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cavoid-charge: electrostatic collision avoidance of two close craft with a repel-attract-repel\n"
      "piece-wise constant charge schedule (Wang & Schaub 2009). SI units; charge products in uC^2\n"
      "(1e-12 C^2); mu = -k_c Q (m1 + m2) / (m1 m2) (Eq. 6). Positions and velocities are inertial; the\n"
      "relative state is craft 2 minus craft 1. Defaults are the paper's Eqs. (64)-(65) case.\n\n"
      "Times: t_A_s is the free drift from the given state to the trigger point A (separation r_o);\n"
      "t_B_s, t_II_s, t_III_s are the DURATIONS of Phases I, II, III, Phase I starting at A. A schedule\n"
      "can be re-integrated from these numbers alone.\n\n"
      "Exit status: 0 success; 2 bad input (nothing written); 1 other errors (nothing written).",
      "cavoid-charge"};
  app.set_version_flag("--version", CAVOID_VERSION_STRING);
  app.require_subcommand(1);

  Inputs plan_in, sim_in, sweep_in;
  auto* plan_cmd =
      app.add_subcommand("plan",
                         "Plan the three-phase schedule; one CSV row (two with --compensate-debye):\n"
                         "t_A_s,t_B_s,t_II_s,t_III_s,mu_I_m3ps2,mu_II_m3ps2,Q_I_uC2,Q_II_uC2,Q_III_uC2,r_D_m,\n"
                         "r_min_ideal_m,r_min_debye_m,exit_angle_debye_deg,J1_uC2,J2_uC2, then schedule,branch,\n"
                         "mu_III_m3ps2,debye_m,exit_speed_change_debye_mps,optimum_on_edge,V_I_V,V_II_V,V_III_V.\n"
                         "r_min_debye_m/exit_angle_debye_deg: CVODE flight at --debye-m, empty without it.");
  add_common(*plan_cmd, plan_in, true);
  plan_cmd->add_option("--out", plan_in.out, "Output CSV ('-' for standard output)")->capture_default_str();

  double sample_s = 5.0;
  auto* sim_cmd =
      app.add_subcommand("simulate",
                         "Fly the planned schedule with CVODE (at --debye-m, else unshielded) and write the\n"
                         "trajectory: t_s (from the given state), phase (0 drift, 1-3, 4 coast), relative\n"
                         "x_m..vz_mps, r_m, and inertial r1_*_m, r2_*_m.");
  add_common(*sim_cmd, sim_in, true);
  sim_cmd->add_option("--sample-s", sample_s, "Sample interval [s]")->check(finite_positive)->capture_default_str();
  sim_cmd->add_option("--out", sim_in.out, "Output CSV ('-' for standard output)")->capture_default_str();

  std::string kind = "mu-I";
  double lo = 0, hi = 0;
  int points = 200;
  auto* sweep_cmd =
      app.add_subcommand("sweep",
                         "Design sweeps. --kind mu-I (paper Fig. 10; defaults Eq. 67: R2=(-16,6,0),\n"
                         "V2=(0.03,0,0), r_s=7): mu_I_abs_m3ps2,Q_I_uC2,Q_II_uC2,t_B_s,t_II_s,J1_uC2,J2_uC2.\n"
                         "--kind d (paper Fig. 8; defaults Eq. 62: R2=(20,d,0), V2=(-0.03,0,0), r_s=5):\n"
                         "d_m,solution (circular|periapsis),Q_I_uC2,Q_II_uC2,Q_II_abs_gt_Q_I, the periapsis\n"
                         "rows for Q_I = 1.0 ... 5.0 x Q_I,c.");
  add_common(*sweep_cmd, sweep_in, false);
  sweep_cmd->add_option("--kind", kind, "mu-I or d")->check(CLI::IsMember({"mu-I", "d"}))->capture_default_str();
  sweep_cmd
      ->add_option("--from", lo, "Sweep start: |mu_I| [m^3/s^2] (default just above |mu_I,c|) or d [m] (default 0.1)")
      ->check(finite_positive);
  sweep_cmd->add_option("--to", hi, "Sweep end: |mu_I| (default 20 |mu_I,c|) or d [m] (default 0.999 gamma r_s)")
      ->check(finite_positive);
  sweep_cmd->add_option("--points", points, "Number of sweep values")
      ->check(cavoid::cli::whole_number_in_range(2, 1000000))
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep_in.out, "Output CSV ('-' for standard output)")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*plan_cmd) {
      if (plan_in.compensate && !plan_in.debye_m) throw cavoid::invalid_argument("--compensate-debye needs --debye-m");
      cavoid::AtomicOutputFile file(plan_in.out);
      write_plan(file.stream(), plan_in);
      file.commit();
    } else if (*sim_cmd) {
      if (sim_in.compensate && !sim_in.debye_m) throw cavoid::invalid_argument("--compensate-debye needs --debye-m");
      cavoid::AtomicOutputFile file(sim_in.out);
      write_simulation(file.stream(), sim_in, sample_s);
      file.commit();
    } else {
      // Paper defaults for each figure unless the user gave the option.
      auto given = [&](const char* name) { return sweep_cmd->count(name) > 0; };
      if (kind == "d") {
        if (!given("--r2-m")) sweep_in.r2 = {20, 1, 0};
        if (!given("--v2-mps")) sweep_in.v2 = {-0.03, 0, 0};
        if (!given("--r-s-m")) sweep_in.r_s_m = 5;
        if (!given("--from")) lo = 0.1;
        if (!given("--to")) hi = 0.999 * sweep_in.gamma * sweep_in.r_s_m;
      } else {
        if (!given("--r2-m")) sweep_in.r2 = {-16, 6, 0};
        if (!given("--v2-mps")) sweep_in.v2 = {0.03, 0, 0};
      }
      cavoid::AtomicOutputFile file(sweep_in.out);
      write_sweep(file.stream(), sweep_in, kind, lo, hi, points);
      file.commit();
    }
  } catch (const cavoid::invalid_argument& e) {
    std::cerr << "cavoid-charge: error: " << e.what() << "\nRun with --help for usage.\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cavoid-charge: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
