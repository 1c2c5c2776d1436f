#pragma once
/// @file avoidance.hpp
/// Umbrella header of the avoidance area: planning a collision-avoidance burn. The avoidance
/// problem of one conjunction, the criteria at TCA (box exit, Pc), the planners (exact box
/// exit and Pc, several conjunctions, the NLopt cross-check), sweeps over burn times, the
/// trade space and the return to the reference (restitution).

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/avoidance_boundary.hpp"
#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/box_exit_criterion.hpp"
#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/avoidance/execution_error_verification.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/fixed_axis_execution_error.hpp"
#include "cavoid/avoidance/manoeuvred_ephemeris.hpp"
#include "cavoid/avoidance/model_return.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/avoidance/multi_pc_manoeuvre.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/avoidance/operational_constraints.hpp"
#include "cavoid/avoidance/pc_criterion.hpp"
#include "cavoid/avoidance/pc_manoeuvre.hpp"
#include "cavoid/avoidance/pc_method_constraints.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"
#include "cavoid/avoidance/pc_method_several.hpp"
#include "cavoid/avoidance/pc_restitution.hpp"
#include "cavoid/avoidance/plan_status.hpp"
#include "cavoid/avoidance/restitution.hpp"
#include "cavoid/avoidance/several_conjunctions.hpp"
#include "cavoid/avoidance/several_verification.hpp"
#include "cavoid/avoidance/sweep.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"
#include "cavoid/avoidance/trade_space.hpp"
