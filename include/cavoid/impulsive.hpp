#pragma once
/// @file impulsive.hpp
/// Umbrella header of the impulsive area: the Gavigan (2013) memo's kernels for an impulsive
/// burn. The proximity box, the closed-form box exit, the memo's cases, the rocket equation and
/// the thruster catalogue. The planners, sweeps and restitution built on them are in avoidance/.

#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/impulsive/thrusters.hpp"
