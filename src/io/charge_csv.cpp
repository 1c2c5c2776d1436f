#include "cavoid/io/charge_csv.hpp"

#include <cmath>
#include <string>

#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace {
void write_header(CsvWriter& csv, const std::vector<std::string>& columns) {
  for (const auto& c : columns) csv.field(c);
  csv.end_row();
}
/// A number that must be finite (a computed result): never a silent nan/inf. The charge
/// products in uC^2 can overflow where they are finite in C^2 (an extreme k_c or mass).
CsvWriter& finite(CsvWriter& csv, double value, const char* column) {
  if (!std::isfinite(value))
    throw convergence_error(std::string("the result ") + column + " = " + format_shortest(value) +
                            " is not finite (the input is beyond double precision); nothing is written");
  return csv.field(value);
}
/// A number, or an empty cell when it does not apply (NaN).
CsvWriter& finite_or_empty(CsvWriter& csv, double value, const char* column) {
  return std::isnan(value) ? csv.empty() : finite(csv, value, column);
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

void write_charge_plan_header(CsvWriter& csv, bool robust) {
  for (const auto& c : charge_plan_columns()) csv.field(c);
  if (robust)
    for (const char* c : {"worst_debye_m", "r_min_worst_m", "extra_J1_uC2", "extra_J2_uC2"}) csv.field(std::string(c));
  csv.end_row();
}

void write_charge_plan_row(CsvWriter& csv, const ChargePlanRow& row) {
  const ChargeSchedule& s = *row.schedule;
  const SimulationResult* check = row.check;
  finite(csv, s.t_A_s, "t_A_s");
  finite(csv, s.t_B_s, "t_B_s");
  finite(csv, s.t_II_s, "t_II_s");
  finite(csv, s.t_III_s, "t_III_s");
  finite(csv, s.mu_I_m3ps2, "mu_I_m3ps2");
  finite(csv, s.mu_II_m3ps2, "mu_II_m3ps2");
  finite(csv, s.Q_I_c2 * uc2_per_c2, "Q_I_uC2");
  finite(csv, s.Q_II_c2 * uc2_per_c2, "Q_II_uC2");
  finite(csv, s.Q_III_c2 * uc2_per_c2, "Q_III_uC2");
  finite(csv, s.r_D_m, "r_D_m");
  finite(csv, s.r_min_ideal_m, "r_min_ideal_m");
  if (check) {
    finite(csv, check->r_min_m, "r_min_debye_m");
    finite(csv, check->exit_angle_deg, "exit_angle_debye_deg");
  } else {
    csv.empty().empty();
  }
  finite(csv, s.J1_c2() * uc2_per_c2, "J1_uC2");
  finite(csv, s.J2_c2() * uc2_per_c2, "J2_uC2");
  csv.field(row.kind).field(std::string(branch_name(s.branch)));
  finite(csv, s.mu_III_m3ps2, "mu_III_m3ps2");
  field_or_empty(csv, row.debye_length_m);
  if (check) {
    finite(csv, check->exit_speed_change_mps, "exit_speed_change_debye_mps");
  } else {
    csv.empty();
  }
  field_or_empty(csv, row.optimum_on_edge);
  const char* potential_columns[] = {"V_I_V", "V_II_V", "V_III_V"};
  const double charges[] = {s.Q_I_c2, s.Q_II_c2, s.Q_III_c2};
  for (int i = 0; i < 3; ++i) {
    if (row.sphere_radius_m) {
      finite(csv, sphere_potential_v(equal_split_charge_c(charges[i]), *row.sphere_radius_m, row.coulomb_constant),
             potential_columns[i]);
    } else {
      csv.empty();
    }
  }
  if (row.robust_columns) {
    if (row.robust) {
      const RobustSchedule& r = *row.robust;
      if (std::isfinite(r.worst.debye_m)) {
        csv.field(r.worst.debye_m);
      } else {
        csv.empty();
      }
      csv.field(r.worst.r_min_m).field(r.extra_J1_c2 * uc2_per_c2).field(r.extra_J2_c2 * uc2_per_c2);
    } else {
      csv.empty().empty().empty().empty();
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
  const double values[] = {sample.relative.r_m(0),
                           sample.relative.r_m(1),
                           sample.relative.r_m(2),
                           sample.relative.v_mps(0),
                           sample.relative.v_mps(1),
                           sample.relative.v_mps(2),
                           sample.relative.r_m.norm(),
                           sample.r1_m(0),
                           sample.r1_m(1),
                           sample.r1_m(2),
                           sample.r2_m(0),
                           sample.r2_m(1),
                           sample.r2_m(2)};
  const auto& columns = charge_trajectory_columns();
  finite(csv, sample.t_s, "t_s").field(static_cast<long long>(sample.phase));
  for (std::size_t i = 0; i < 13; ++i) finite(csv, values[i], columns[i + 2].c_str());
  csv.end_row();
}

const std::vector<std::string>& impact_parameter_sweep_columns() {
  static const std::vector<std::string> columns{"d_m", "solution", "Q_I_uC2", "Q_II_uC2", "Q_II_abs_gt_Q_I", "status"};
  return columns;
}

void write_impact_parameter_sweep_header(CsvWriter& csv) { write_header(csv, impact_parameter_sweep_columns()); }

void write_impact_parameter_sweep_row(CsvWriter& csv, const ImpactParameterPoint& p) {
  finite(csv, p.d_m, "d_m").field(std::string(p.circular ? "circular" : "periapsis"));
  if (p.status == SweepPointStatus::ok) {
    finite(csv, p.Q_I_c2 * uc2_per_c2, "Q_I_uC2");
    finite(csv, p.Q_II_c2 * uc2_per_c2, "Q_II_uC2");
    csv.field(static_cast<long long>(std::abs(p.Q_II_c2) > p.Q_I_c2));
  } else {
    finite_or_empty(csv, p.Q_I_c2 * uc2_per_c2, "Q_I_uC2").empty().empty();
  }
  csv.field(std::string(sweep_point_status_name(p.status)));
  csv.end_row();
}

const std::vector<std::string>& mu_I_sweep_columns() {
  static const std::vector<std::string> columns{"mu_I_abs_m3ps2", "Q_I_uC2", "Q_II_uC2", "t_B_s",
                                                "t_II_s",         "J1_uC2",  "J2_uC2",   "status"};
  return columns;
}

void write_mu_I_sweep_header(CsvWriter& csv) { write_header(csv, mu_I_sweep_columns()); }

void write_mu_I_sweep_row(CsvWriter& csv, const MuIPoint& p) {
  const ChargeSchedule& s = p.schedule;
  finite(csv, p.mu_I_abs_m3ps2, "mu_I_abs_m3ps2");
  if (p.status == SweepPointStatus::ok) {
    finite(csv, s.Q_I_c2 * uc2_per_c2, "Q_I_uC2");
    finite(csv, s.Q_II_c2 * uc2_per_c2, "Q_II_uC2");
    finite(csv, s.t_B_s, "t_B_s");
    finite(csv, s.t_II_s, "t_II_s");
    finite(csv, s.J1_c2() * uc2_per_c2, "J1_uC2");
    finite(csv, s.J2_c2() * uc2_per_c2, "J2_uC2");
  } else {
    csv.empty().empty().empty().empty().empty().empty();
  }
  csv.field(std::string(sweep_point_status_name(p.status)));
  csv.end_row();
}

std::vector<std::string> debye_sweep_columns(bool compensated) {
  std::vector<std::string> columns{"debye_m", "r_min_m", "exit_angle_deg", "exit_speed_change_mps"};
  if (compensated)
    for (const char* c :
         {"compensated_converged", "compensated_r_min_m", "compensated_exit_angle_deg", "compensated_Q_II_uC2",
          "compensated_Q_III_uC2", "compensated_J1_uC2", "compensated_J2_uC2", "extra_J1_uC2", "extra_J2_uC2"})
      columns.emplace_back(c);
  return columns;
}

void write_debye_sweep_header(CsvWriter& csv, bool compensated) { write_header(csv, debye_sweep_columns(compensated)); }

void write_debye_sweep_row(CsvWriter& csv, const DebyeSweepPoint& p) {
  csv.field(p.debye_m).field(p.flight.r_min_m).field(p.flight.exit_angle_deg).field(p.flight.exit_speed_change_mps);
  if (p.compensated) {
    const CompensatedSchedule& c = *p.compensated;
    csv.field(static_cast<long long>(c.converged));
    if (c.converged) {
      const ChargeSchedule& s = c.schedule;
      csv.field(c.check.r_min_m).field(c.check.exit_angle_deg);
      csv.field(s.Q_II_c2 * uc2_per_c2).field(s.Q_III_c2 * uc2_per_c2);
      csv.field(s.J1_c2() * uc2_per_c2).field(s.J2_c2() * uc2_per_c2);
      csv.field(c.extra_J1_c2 * uc2_per_c2).field(c.extra_J2_c2 * uc2_per_c2);
    } else {
      for (int i = 0; i < 8; ++i) csv.empty();
    }
  }
  csv.end_row();
}

}  // namespace cavoid
