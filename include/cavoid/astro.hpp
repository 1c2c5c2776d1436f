#pragma once
/// @file astro.hpp
/// Umbrella header of the astro area. Two-body astrodynamics: conics for both signs of mu, the circular reference
/// orbit.

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/astro/conic.hpp"
#include "cavoid/astro/deviation_propagation.hpp"
#include "cavoid/astro/equinoctial.hpp"
#include "cavoid/astro/equinoctial_state.hpp"
#include "cavoid/astro/gravity.hpp"
#include "cavoid/astro/kepler_stm.hpp"
#include "cavoid/astro/symplectic_inverse.hpp"
#include "cavoid/astro/universal_kepler.hpp"
