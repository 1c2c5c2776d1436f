#pragma once
/// @file relative.hpp
/// Umbrella header of the relative area. Relative motion about a reference orbit: Clohessy-Wiltshire.

#include "cavoid/relative/cw.hpp"
#include "cavoid/relative/cw_rendezvous.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "cavoid/relative/linear_transition_model.hpp"
