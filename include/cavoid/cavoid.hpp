#pragma once
/// @file cavoid.hpp
/// Umbrella header: everything in cavoid, one umbrella per area.

#include "cavoid/core.hpp"
#include "cavoid/numerics.hpp"
#include "cavoid/astro.hpp"
#include "cavoid/relative.hpp"
#include "cavoid/conjunction.hpp"
#include "cavoid/impulsive.hpp"
#include "cavoid/electrostatic.hpp"
#include "cavoid/io.hpp"
#include "cavoid/version.hpp"
