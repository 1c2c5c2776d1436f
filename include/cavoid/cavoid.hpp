#pragma once
/// @file cavoid.hpp
/// Umbrella header: everything in cavoid, one umbrella per area.

#include "cavoid/astro.hpp"
#include "cavoid/avoidance.hpp"
#include "cavoid/conjunction.hpp"
#include "cavoid/core.hpp"
#include "cavoid/electrostatic.hpp"
#include "cavoid/impulsive.hpp"
#include "cavoid/io.hpp"
#include "cavoid/numerics.hpp"
#include "cavoid/relative.hpp"
#include "cavoid/version.hpp"
