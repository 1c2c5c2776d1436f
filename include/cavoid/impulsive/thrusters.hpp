#pragma once
/// @file thrusters.hpp
/// The memo's thruster catalogue, Table 2 (typical specific impulse ranges); the Thruster
/// type and the PropellantModel are in propellant.hpp.

#include <string>
#include <vector>

#include "cavoid/impulsive/propellant.hpp"

namespace cavoid {

/// Table 2, in the memo's order: cold-gas, solid, mems, monopropellant, bipropellant, electric.
const std::vector<Thruster>& thruster_catalogue();

/// The thruster called `name`; throws cavoid::invalid_argument listing the known names.
const Thruster& find_thruster(const std::string& name);

/// "cold-gas, solid, ...": for error messages and --help.
std::string thruster_names();

}  // namespace cavoid
