#pragma once
/// @file cavoid.hpp
/// Umbrella header: everything in cavoid.

#include "cavoid/box_exit.hpp"
#include "cavoid/circular_orbit.hpp"
#include "cavoid/constants.hpp"
#include "cavoid/csv_writer.hpp"
#include "cavoid/cvode_integrator.hpp"
#include "cavoid/cw.hpp"
#include "cavoid/eigen_types.hpp"
#include "cavoid/errors.hpp"
#include "cavoid/impulsive_sweep.hpp"
#include "cavoid/nlopt_planner.hpp"
#include "cavoid/propellant.hpp"
#include "cavoid/proximity_box.hpp"
#include "cavoid/regimes.hpp"
#include "cavoid/tca_criterion.hpp"
#include "cavoid/thrusters.hpp"
#include "cavoid/version.hpp"
