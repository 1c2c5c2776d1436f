#pragma once
/// @file electrostatic.hpp
/// Umbrella header of the electrostatic area. Electrostatic avoidance (Wang & Schaub 2009): charge schedules, costs,
/// flight, compensation.

#include "cavoid/electrostatic/charge_cost.hpp"
#include "cavoid/electrostatic/charge_schedule.hpp"
#include "cavoid/electrostatic/charge_sweeps.hpp"
#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/electrostatic/coulomb.hpp"
#include "cavoid/electrostatic/debye_compensation.hpp"
#include "cavoid/electrostatic/debye_sweep.hpp"
#include "cavoid/electrostatic/encounter_flight.hpp"
#include "cavoid/electrostatic/robust_schedule.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"
#include "cavoid/electrostatic/wang_schaub_cases.hpp"
