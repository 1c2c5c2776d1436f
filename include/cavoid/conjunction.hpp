#pragma once
/// @file conjunction.hpp
/// Umbrella header of the conjunction area. What a manoeuvre must achieve at TCA: the pluggable criterion and the
/// proximity box.

#include "cavoid/conjunction/avoidance.hpp"
#include "cavoid/conjunction/box_exit_criterion.hpp"
#include "cavoid/conjunction/burn_verification.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/dynamics.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/exact_avoidance.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/conjunction/manoeuvred_ephemeris.hpp"
#include "cavoid/conjunction/multi_conjunction_avoidance.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/conjunction/pc_criterion.hpp"
#include "cavoid/conjunction/proximity_box.hpp"
#include "cavoid/conjunction/tca_criterion.hpp"
#include "cavoid/conjunction/utc_time.hpp"
