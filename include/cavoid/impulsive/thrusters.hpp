#pragma once
/// @file thrusters.hpp
/// The memo's thruster catalogue, Table 2 (typical specific impulse ranges).

#include <string>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "cavoid/impulsive/propellant.hpp"

namespace cavoid {

struct Thruster {
  /// CLI name, e.g. "cold-gas".
  std::string name;
  /// The memo's row label, e.g. "Cold Gas".
  std::string label;
  /// Typical specific impulse range [s] (Table 2).
  double isp_min_s;
  double isp_max_s;

  /// Exhaust velocity range [m/s] with the memo's g_0 = 9.81 m/s^2 (Eq. 2).
  double exhaust_velocity_min_mps() const { return exhaust_velocity_mps(isp_min_s, constants::memo_g0_mps2); }
  double exhaust_velocity_max_mps() const { return exhaust_velocity_mps(isp_max_s, constants::memo_g0_mps2); }
};

/// Table 2, in the memo's order: cold-gas, solid, mems, monopropellant, bipropellant, electric.
const std::vector<Thruster>& thruster_catalogue();

/// The thruster called `name`; throws cavoid::invalid_argument listing the known names.
const Thruster& find_thruster(const std::string& name);

/// "cold-gas, solid, ...": for error messages and --help.
std::string thruster_names();

}  // namespace cavoid
