#pragma once
/// @file numerics.hpp
/// Umbrella header of the numerics area. Numerical building blocks: 1-D root finders and minimisers, Gauss-Kronrod
/// quadrature, the CVODE integrator.

#include "cavoid/numerics/binomial_interval.hpp"
#include "cavoid/numerics/burn_time_search.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/quadrature.hpp"
#include "cavoid/numerics/roots.hpp"
