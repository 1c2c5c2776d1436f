#pragma once
/// @file charge_csv.hpp
/// The CSV schemas of cavoid-charge (plan, simulate, sweep): columns and rows, in one place.
/// Charge products are written in uC^2 (1e-12 C^2), everything else in SI units.

#include <optional>
#include <string>
#include <vector>

#include "cavoid/electrostatic/charge_cost.hpp"
#include "cavoid/electrostatic/charge_sweeps.hpp"
#include "cavoid/electrostatic/debye_sweep.hpp"
#include "cavoid/electrostatic/encounter_flight.hpp"
#include "cavoid/electrostatic/robust_schedule.hpp"
#include "cavoid/io/csv_writer.hpp"

namespace cavoid {

/// C^2 to the CSV's uC^2.
inline constexpr double uc2_per_c2 = 1e12;

/// What one row of `cavoid-charge plan` shows.
struct ChargePlanRow {
  const ChargeSchedule* schedule = nullptr;
  /// "ideal" or "debye_compensated" (the `schedule` column).
  std::string kind;
  /// The CVODE flight at the Debye length, if one was asked for.
  const SimulationResult* check = nullptr;
  std::optional<double> debye_length_m;
  /// "lower", "upper" or "no" with --optimise, empty otherwise.
  std::optional<std::string> optimum_on_edge;
  /// Craft radius [m] for the sphere potentials of an equal charge split, and k_c.
  std::optional<double> sphere_radius_m;
  double coulomb_constant = constants::wang_schaub_coulomb_constant;
  /// With --robust-debye-m every row has the robust columns; this row's values, if it is
  /// the robust schedule (else they are empty).
  bool robust_columns = false;
  const RobustSchedule* robust = nullptr;
};

/// t_A_s,t_B_s,t_II_s,t_III_s,mu_I_m3ps2,mu_II_m3ps2,Q_I_uC2,Q_II_uC2,Q_III_uC2,r_D_m,
/// r_min_ideal_m,r_min_debye_m,exit_angle_debye_deg,J1_uC2,J2_uC2,schedule,branch,
/// mu_III_m3ps2,debye_m,exit_speed_change_debye_mps,optimum_on_edge,V_I_V,V_II_V,V_III_V.
const std::vector<std::string>& charge_plan_columns();
/// With robust = true the plan columns are followed by worst_debye_m (empty: the unshielded
/// case is the worst), r_min_worst_m, extra_J1_uC2, extra_J2_uC2 (over the ideal schedule).
void write_charge_plan_header(CsvWriter& csv, bool robust = false);
void write_charge_plan_row(CsvWriter& csv, const ChargePlanRow& row);

/// t_s,phase,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,r_m,r1_x_m,r1_y_m,r1_z_m,r2_x_m,r2_y_m,r2_z_m.
const std::vector<std::string>& charge_trajectory_columns();
void write_charge_trajectory_header(CsvWriter& csv);
void write_charge_trajectory_row(CsvWriter& csv, const EncounterSample& sample);

/// --kind d: d_m,solution,Q_I_uC2,Q_II_uC2,Q_II_abs_gt_Q_I,status (ok | no_solution; a
/// no_solution row leaves the charges empty, except Q_I of a periapsis row, k Q_I,c).
const std::vector<std::string>& impact_parameter_sweep_columns();
void write_impact_parameter_sweep_header(CsvWriter& csv);
void write_impact_parameter_sweep_row(CsvWriter& csv, const ImpactParameterPoint& point);

/// --kind mu-I: mu_I_abs_m3ps2,Q_I_uC2,Q_II_uC2,t_B_s,t_II_s,J1_uC2,J2_uC2,status
/// (ok | no_solution; a no_solution row leaves the numbers empty).
/// Row writers throw cavoid::convergence_error rather than write a non-finite result.
const std::vector<std::string>& mu_I_sweep_columns();
void write_mu_I_sweep_header(CsvWriter& csv);
void write_mu_I_sweep_row(CsvWriter& csv, const MuIPoint& point);

/// --kind debye: debye_m,r_min_m,exit_angle_deg,exit_speed_change_mps (the given schedule
/// flown at debye_m); with compensation also compensated_converged (1/0),
/// compensated_r_min_m,compensated_exit_angle_deg,compensated_Q_II_uC2,compensated_Q_III_uC2,
/// compensated_J1_uC2,compensated_J2_uC2,extra_J1_uC2,extra_J2_uC2 (empty when not converged).
std::vector<std::string> debye_sweep_columns(bool compensated);
void write_debye_sweep_header(CsvWriter& csv, bool compensated);
void write_debye_sweep_row(CsvWriter& csv, const DebyeSweepPoint& point);

}  // namespace cavoid
