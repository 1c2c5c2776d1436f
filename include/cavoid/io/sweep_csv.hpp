#pragma once
/// @file sweep_csv.hpp
/// The CSV schema of cavoid-sweep: its columns and rows, in one place for every writer.

#include <ostream>
#include <string>
#include <vector>

#include "cavoid/avoidance/sweep.hpp"

namespace cavoid {

/// Column names, in order: regime,t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,
/// dv_crosstrack_mps,exit_axis,dv_intrack_theory_mps,ddv_dt_mps_per_h, then with NLopt
/// dv_nlopt_mps,nlopt_rel_gap,nlopt_status, then with a thruster propellant_kg, then with a
/// return window (SweepSettings::restitution) t_return_1_after_tca_s,dv_return_1_radial_mps,
/// dv_return_1_intrack_mps,dv_return_1_crosstrack_mps,t_return_2_after_tca_s,
/// dv_return_2_radial_mps,dv_return_2_intrack_mps,dv_return_2_crosstrack_mps,
/// dv_return_total_mps,dv_total_mps,return_status (ok|uncertified), and with a thruster too
/// propellant_total_kg. With optimise_total the avoidance columns (dv_min_mps, its three
/// components, exit_axis, propellant_kg) describe the joint optimum's burn, ddv_dt_mps_per_h
/// is empty, and nlopt_rel_gap still compares NLopt with the minimum-delta-v exit.
std::vector<std::string> sweep_csv_columns(const SweepSettings& settings);

void write_sweep_csv_header(std::ostream& out, const SweepSettings& settings);

/// Writes one row. Every number written is finite: a quantity that does not exist is an
/// empty cell (dv_nlopt_mps and nlopt_rel_gap when NLopt failed; dv_intrack_theory_mps
/// where in-track thrust cannot reach the face). Throws cavoid::io_error, naming the
/// column and the row, rather than write a non-finite number.
void write_sweep_csv_row(std::ostream& out, const SweepSettings& settings, const SweepRow& row);

/// write_sweep_csv_row for each row.
void write_sweep_csv_rows(std::ostream& out, const SweepSettings& settings, const std::vector<SweepRow>& rows);

}  // namespace cavoid
