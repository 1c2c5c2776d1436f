#pragma once
/// @file conjunction.hpp
/// Umbrella header of the conjunction area. What a manoeuvre must achieve at TCA: the pluggable criterion and the
/// proximity box.

#include "cavoid/conjunction/box_exit_criterion.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/proximity_box.hpp"
#include "cavoid/conjunction/tca_criterion.hpp"
