#include "cavoid/io/charge_csv.hpp"

#include <cmath>

namespace cavoid {

namespace {
void write_header(CsvWriter& csv, const std::vector<std::string>& columns) {
  for (const auto& c : columns) csv.field(c);
  csv.end_row();
}
template <class T>
void field_or_empty(CsvWriter& csv, const std::optional<T>& value) {
  if (value) {
    csv.field(*value);
  } else {
    csv.empty();
  }
}
}  // namespace

const std::vector<std::string>& charge_plan_columns() {
  static const std::vector<std::string> columns{"t_A_s",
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
                                                "V_III_V"};
  return columns;
}

void write_charge_plan_header(CsvWriter& csv) { write_header(csv, charge_plan_columns()); }

void write_charge_plan_row(CsvWriter& csv, const ChargePlanRow& row) {
  const ChargeSchedule& s = *row.schedule;
  const SimulationResult* check = row.check;
  csv.field(s.t_A_s).field(s.t_B_s).field(s.t_II_s).field(s.t_III_s).field(s.mu_I_m3ps2).field(s.mu_II_m3ps2);
  csv.field(s.Q_I_c2 * uc2_per_c2).field(s.Q_II_c2 * uc2_per_c2).field(s.Q_III_c2 * uc2_per_c2);
  csv.field(s.r_D_m).field(s.r_min_ideal_m);
  if (check) {
    csv.field(check->r_min_m).field(check->exit_angle_deg);
  } else {
    csv.empty().empty();
  }
  csv.field(s.J1_c2() * uc2_per_c2).field(s.J2_c2() * uc2_per_c2);
  csv.field(row.kind).field(std::string(branch_name(s.branch))).field(s.mu_III_m3ps2);
  field_or_empty(csv, row.debye_length_m);
  if (check) {
    csv.field(check->exit_speed_change_mps);
  } else {
    csv.empty();
  }
  field_or_empty(csv, row.optimum_on_edge);
  for (double q : {s.Q_I_c2, s.Q_II_c2, s.Q_III_c2}) {
    if (row.sphere_radius_m) {
      csv.field(sphere_potential_v(equal_split_charge_c(q), *row.sphere_radius_m, row.coulomb_constant));
    } else {
      csv.empty();
    }
  }
  csv.end_row();
}

const std::vector<std::string>& charge_trajectory_columns() {
  static const std::vector<std::string> columns{"t_s",    "phase",  "x_m",    "y_m",    "z_m",
                                                "vx_mps", "vy_mps", "vz_mps", "r_m",    "r1_x_m",
                                                "r1_y_m", "r1_z_m", "r2_x_m", "r2_y_m", "r2_z_m"};
  return columns;
}

void write_charge_trajectory_header(CsvWriter& csv) { write_header(csv, charge_trajectory_columns()); }

void write_charge_trajectory_row(CsvWriter& csv, const EncounterSample& sample) {
  csv.field(sample.t_s).field(static_cast<long long>(sample.phase));
  for (int i = 0; i < 3; ++i) csv.field(sample.relative.r_m(i));
  for (int i = 0; i < 3; ++i) csv.field(sample.relative.v_mps(i));
  csv.field(sample.relative.r_m.norm());
  for (int i = 0; i < 3; ++i) csv.field(sample.r1_m(i));
  for (int i = 0; i < 3; ++i) csv.field(sample.r2_m(i));
  csv.end_row();
}

const std::vector<std::string>& impact_parameter_sweep_columns() {
  static const std::vector<std::string> columns{"d_m", "solution", "Q_I_uC2", "Q_II_uC2", "Q_II_abs_gt_Q_I"};
  return columns;
}

void write_impact_parameter_sweep_header(CsvWriter& csv) { write_header(csv, impact_parameter_sweep_columns()); }

void write_impact_parameter_sweep_row(CsvWriter& csv, const ImpactParameterPoint& p) {
  csv.field(p.d_m)
      .field(std::string(p.circular ? "circular" : "periapsis"))
      .field(p.Q_I_c2 * uc2_per_c2)
      .field(p.Q_II_c2 * uc2_per_c2)
      .field(static_cast<long long>(std::abs(p.Q_II_c2) > p.Q_I_c2));
  csv.end_row();
}

const std::vector<std::string>& mu_I_sweep_columns() {
  static const std::vector<std::string> columns{"mu_I_abs_m3ps2", "Q_I_uC2", "Q_II_uC2", "t_B_s",
                                                "t_II_s",         "J1_uC2",  "J2_uC2"};
  return columns;
}

void write_mu_I_sweep_header(CsvWriter& csv) { write_header(csv, mu_I_sweep_columns()); }

void write_mu_I_sweep_row(CsvWriter& csv, const MuIPoint& p) {
  const ChargeSchedule& s = p.schedule;
  csv.field(p.mu_I_abs_m3ps2).field(s.Q_I_c2 * uc2_per_c2).field(s.Q_II_c2 * uc2_per_c2).field(s.t_B_s);
  csv.field(s.t_II_s).field(s.J1_c2() * uc2_per_c2).field(s.J2_c2() * uc2_per_c2);
  csv.end_row();
}

}  // namespace cavoid
