#pragma once
/// @file impulsive.hpp
/// Umbrella header of the impulsive area. Impulsive avoidance (Gavigan 2013): exact box exit, NLopt planner,
/// propellant, restitution, sweeps.

#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/impulsive/multi_pc_manoeuvre.hpp"
#include "cavoid/impulsive/nlopt_planner.hpp"
#include "cavoid/impulsive/pc_manoeuvre.hpp"
#include "cavoid/impulsive/pc_restitution.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/impulsive/restitution.hpp"
#include "cavoid/impulsive/sweep.hpp"
#include "cavoid/impulsive/thrusters.hpp"
