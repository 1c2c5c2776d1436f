#pragma once
// cavoid-cdm's --help texts, kept apart from cavoid_cdm.cpp (which parses, calls and writes).
#include <string>

#include "cdm_plan_several.hpp"
#include "cli_exit.hpp"

namespace cavoid::cli {

inline std::string cdm_description() {
  return "cavoid-cdm: 2-D probability of collision (Pc) of CCSDS conjunction data messages (CDM 1.0 and\n"
         "the 2.0 draft, KVN or XML) and the minimum impulsive burn that brings it below a threshold.\n\n"
         "Pc: both objects' RTN position covariances are rotated to the inertial frame with their own\n"
         "state and summed; the encounter plane is perpendicular to the relative velocity; Pc is the\n"
         "Gaussian integral over the hard-body disk, exact to ~1e-12 relative (down to 1e-308, and\n"
         "log10_pc below that). A non-positive-definite 2x2 covariance is eigenvalue-clipped as CARA\n"
         "does ((1e-4 HBR)^2) and covariance_remediated says so. HBR: --hbr-m, else the CDM 2.0 HBR\n"
         "keywords summed, else a `COMMENT HBR = ...` line, else an error.\n\n"
         "Burns (plan, tradespace): dv in the manoeuvring object's RTN frame at the burn (radial,\n"
         "in-track, cross-track), Clohessy-Wiltshire about a circular orbit of its vis-viva semi-major\n"
         "axis (mu = 3.986004418e14 m^3/s^2); encounter plane and covariance held fixed. Valid for\n"
         "high relative speed (short encounters), lead times of hours to a few days, near-circular orbits.\n"
         "See docs/conjunction.md.\n\n" +
         std::string(exit_status_help());
}

inline std::string pc_help() {
  return "Pc of each FILE, one CSV row per file in the order given:\n"
         "file (as given), message_id, tca_utc, object1, object2 (designators), ref_frame, miss_m (|r1 - r2| at\n"
         "TCA), relative_speed_mps, hbr_m, pc, covariance_remediated (true|false), log10_pc, encounter_miss_m\n"
         "(the miss integrated over: projected on the encounter plane, or |r| with --miss cara), hbr_source\n"
         "(user|cdm|comment).";
}

inline std::string plan_help() {
  return "Minimum-|dv| burn that brings Pc to --max-pc (default 1e-4) or the encounter-plane miss to\n"
         "--min-miss-m, one CSV row per burn time from --from-h down to --to-h hours before TCA in steps\n"
         "of --step-s (--from-h 6 --to-h 6: one row), or with --best the one row at the optimal burn time\n"
         "in that window. Columns: t_before_tca_s, dv_min_mps, dv_radial_mps, dv_intrack_mps,\n"
         "dv_crosstrack_mps (RTN at the burn), pc_before, pc_after, miss_before_m, miss_after_m (encounter-\n"
         "plane miss), status (ok | not_needed: already below, dv 0 | uncertified | failed: empty cells),\n"
         "then propellant_kg with --thruster (rocket equation at its maximum I_sp from --mass-kg), then\n"
         "dv_nlopt_mps,nlopt_status with --nlopt (NLopt multistart, 2 starts: an independent check; the\n"
         "feasible set is not convex and it can stop in a worse local minimum).\n\n" +
         std::string(plan_several_help());
}

inline std::string tradespace_help() {
  return "The operator's trade space: for each burn time (--from-h down to --to-h, --step-s, default 600 s)\n"
         "and each dv magnitude on [0, --dv-max-mps] (--dv-points values), the Pc after the burn. Columns:\n"
         "t_before_tca_s, dv_mps, pc_optimal_direction (along that time's minimum-dv direction),\n"
         "pc_radial, pc_intrack, pc_crosstrack (pure axis burns, the better sign), dv_min_mps (the minimum\n"
         "dv at that time), threshold_pc (0 with --min-miss-m), status (of the minimum-dv solve).\n"
         "docs/make_conjunction_figures.py turns it into a figure.";
}

}  // namespace cavoid::cli
