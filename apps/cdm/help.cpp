#include "cdm/help.hpp"

#include "cli_exit.hpp"

namespace cavoid::cli::cdm {

std::string program_help() {
  return "cavoid-cdm: 2-D probability of collision (Pc) of CCSDS conjunction data messages (CDM 1.0 and\n"
         "the 2.0 draft, KVN or XML) and the minimum impulsive burn that brings it below a threshold.\n\n"
         "Pc: both objects' RTN position covariances are rotated to the inertial frame with their own\n"
         "state and summed; the encounter plane is perpendicular to the relative velocity; Pc is the\n"
         "Gaussian integral over the hard-body disk, exact to ~1e-12 relative (down to 1e-308, and\n"
         "log10_pc below that). A non-positive-definite 2x2 covariance is eigenvalue-clipped as CARA\n"
         "does ((1e-4 HBR)^2) and covariance_remediated says so. HBR: --hbr-m, else the CDM 2.0 HBR\n"
         "keywords summed, else a `COMMENT HBR = ...` line, else an error.\n\n"
         "Burns (plan, tradespace): dv in the manoeuvring object's RTN frame at the burn (radial,\n"
         "in-track, cross-track), linearised with --dynamics: j2 (default; point mass + J2 about the\n"
         "object's actual trajectory), kepler (exact two-body map, any e < 1) or cw (Clohessy-Wiltshire\n"
         "about the circle of its vis-viva semi-major axis); mu = 3.986004418e14 m^3/s^2, J2 =\n"
         "1.08262668e-3, R = 6378137 m. plan verifies kepler and j2 burns nonlinearly (see plan --help).\n"
         "See docs/conjunction.md and docs/dynamics.md.\n\n" +
         std::string(exit_status_help());
}

const char* pc_help() {
  return "Pc of each FILE, one CSV row per file in the order given:\n"
         "file (as given), message_id, tca_utc, object1, object2 (designators), ref_frame, miss_m (|r1 - r2| at\n"
         "TCA), relative_speed_mps, hbr_m, pc, covariance_remediated (true|false), log10_pc, encounter_miss_m\n"
         "(the miss integrated over: projected on the encounter plane, or |r| with --miss cara), hbr_source\n"
         "(user|cdm|comment); then pc_method (2d|nc2d|nc3d), pc_recommended, nc2d (the curvilinear 2-D\n"
         "collision expectation) and nc3d (the 3-D one), both computed only where the 2-D usage checks\n"
         "flag the conjunction (Nc2D ~1 ms, Nc3D 0.04 s to a minute each; empty otherwise),\n"
         "usage_violations (';'-separated 2-D usage flags, empty when none), pc_max_dilution,\n"
         "dilution_scale_at_max (the covariance scale factor reaching it), diluted (true|false).\n"
         "The pc column stays the 2-D value; when the 2-D assumptions fail a warning on standard error names\n"
         "the file, the flags and both values.\n"
         "Batches: FILE may be a directory (walked recursively in name order: *.cdm, and *.xml, *.txt whose\n"
         "content is a CDM); --files-from LIST adds the paths of LIST; --jobs N screens on N threads (default:\n"
         "all cores) with the rows in input order and memory independent of the number of files;\n"
         "--keep-going turns a failed file into a row (status, error) and exits 3 if any failed. A progress\n"
         "line is shown on standard error when it is a terminal.";
}

std::string plan_help() {
  return "Minimum-|dv| burn that brings Pc to --max-pc (default 1e-4) or the encounter-plane miss to\n"
         "--min-miss-m, one CSV row per burn time from --from-h down to --to-h hours before TCA in steps\n"
         "of --step-s (--from-h 6 --to-h 6: one row), or with --best the one row at the optimal burn time\n"
         "in that window. Columns: t_before_tca_s, dv_min_mps, dv_radial_mps, dv_intrack_mps,\n"
         "dv_crosstrack_mps (RTN at the burn), pc_before, pc_after, miss_before_m, miss_after_m (encounter-\n"
         "plane miss), status (ok | not_needed: already below, dv 0 | uncertified | failed: empty cells),\n"
         "then propellant_kg with --thruster (rocket equation at its maximum I_sp from --mass-kg), then\n"
         "dv_nlopt_mps,nlopt_status with --nlopt (NLopt multistart, 2 starts: an independent check; the\n"
         "feasible set is not convex and it can stop in a worse local minimum).\n"
         "--dynamics kepler|j2 (j2 is the default): each burn is verified by propagating both objects\n"
         "(two-body, or two-body + J2), finding the new TCA and recomputing Pc there, and refined along\n"
         "its direction until the verified Pc (or miss) is within 1e-3 of the requirement; the row then\n"
         "ends with dynamics, pc_after_verified, miss_after_verified_m (encounter-plane miss at the new\n"
         "TCA), tca_shift_s (new TCA - CDM TCA), verify_iterations, and dv_min_mps, dv_* (and\n"
         "propellant_kg) are the refined burn; pc_after and miss_after_m stay the linear model's\n"
         "prediction for its own burn. --dynamics cw: the earlier columns and values. Every row ends\n"
         "with pc_method: the Pc the burn is sized on (--pc-method; auto is the method cavoid-cdm pc\n"
         "recommends, so 2d where the 2-D Pc's assumptions hold and the columns above are unchanged).\n"
         "nc2d, nc3d: one row at --from-h = --to-h (exit 2 otherwise), pc_before and pc_after that\n"
         "method's values, the burn along the 2-D optimum (or the most effective direction) scaled\n"
         "until the method's Pc is --max-pc, status uncertified (minimality not proven; exit 3), no\n"
         "verification columns (the linear model only; a note on standard error gives the 2-D Pc).\n\n" +
         std::string(plan_execution_error_help()) + "\n\n" + std::string(plan_several_help()) + "\n\n" +
         plan_operations_help();
}

const char* plan_operations_help() {
  return "Operational constraints (docs/conjunction.md, \"Operational constraints\"); they combine:\n"
         "--trigger-pc P: a burn only when Pc before it exceeds P (default --max-pc), then down to --max-pc\n"
         "(the target, <= P); at or below P: not_needed. Several FILEs: the largest Pc (the aggregate).\n"
         "--blackout-h A,B (repeatable): rows inside have status blackout and empty burn cells, --best\n"
         "never picks one; every burn time blacked out: exit 4.\n"
         "--thrust-axis: the least burn s*axis (s of either sign), exact; kepler/j2 refine it along the axis.\n"
         "With a return (--restitution-*, one FILE): the return is planned after the constrained burn (the\n"
         "fixed-axis one; kepler/j2: the refined one), its two burns free in direction (the spacecraft\n"
         "slews between burns); --best picks the time by avoidance |dv| as without constraints; rows with no\n"
         "burn (not_needed, blackout): empty return cells, return_status the row's status. Not with\n"
         "--optimise-total (exit 2).\n"
         "--aggregate-pc (several FILEs): 1 - prod(1 - Pc_i) <= --max-pc, then the column\n"
         "pc_aggregate_after; a local minimum of a multistart between a certified lower bound\n"
         "(dv_lower_bound_mps) and a feasible upper bound, certified_global when it attains the lower bound.\n"
         "Several FILEs with these options take --dynamics as the plain several-FILE plan (j2 default): each\n"
         "conjunction's map is that model's, the burn verified and refined (on the verified aggregate with\n"
         "--aggregate-pc, then the column pc_aggregate_after_verified); --dynamics cw: the earlier output.";
}

const char* plan_execution_error_help() {
  return "--execution-error-pct P and/or --pointing-error-deg D (1-sigma; a Pc threshold): the\n"
         "burn's own covariance, (P/100 |dv|)^2 along it and (D |dv|)^2 on each axis across it, is mapped to\n"
         "TCA by the burn's transition map and added to the encounter-plane covariance, and the burn meets\n"
         "--max-pc with it included: pc_after includes it, and the row ends with execution_error_pct,\n"
         "pointing_error_deg, pc_after_without_execution_error. The minimum is a multistart local search\n"
         "over burn directions, not certified: status uncertified, exit 3 (docs/conjunction.md, section 10).\n"
         "With kepler|j2 the verified Pc includes the burn covariance too. P = D = 0: the plan without them.\n"
         "With --thrust-axis: the first crossing of each sign along the axis (1-D; uncertified too).\n"
         "--trigger-pc and --blackout-h apply as without the error.\n"
         "Several FILEs: the burn covariance is mapped to each conjunction's TCA by its own map and added\n"
         "to its Pc_i; each Pc_i <= --max-pc (or the aggregate with --aggregate-pc); with kepler|j2 (j2 the\n"
         "default) each verified Pc_i includes it too; the several-FILE columns (with kepler|j2 the\n"
         "verification ones), then execution_error_pct,\n"
         "pointing_error_deg, pc_after_without_execution_error (largest Pc_i without the error term) and\n"
         "with --aggregate-pc pc_aggregate_after_without_execution_error. Uncertified, exit 3.";
}

const char* plan_several_help() {
  return "Several FILEs (conjunctions of the same manoeuvring object, e.g. with different secondaries):\n"
         "one burn that keeps every conjunction within the requirement, each at its own lead time.\n"
         "--from-h/--to-h and t_before_tca_s are then hours/seconds before the EARLIEST TCA (so every\n"
         "burn is before every TCA); pc_before and pc_after are the largest over the conjunctions,\n"
         "miss_before_m and miss_after_m the smallest, and after status (and propellant_kg) come\n"
         "certified_global, dv_lower_bound_mps and pc_after_1..pc_after_N, one per FILE in the order\n"
         "given. The object designator of --manoeuvring-object must be the same in every FILE.\n"
         "--pc-method nc2d|nc3d (auto stays the 2-D Pc here): one row at --from-h = --to-h, the 2-D\n"
         "plan's direction scaled to the first crossing of the largest (--aggregate-pc: the aggregate)\n"
         "of each FILE's method Pc with --max-pc, each FILE's burned state from its own linear map,\n"
         "not verified; pc_* that method's, dv_lower_bound_mps empty, the row ends with pc_method,\n"
         "status uncertified (exit 3). It takes --trigger-pc (on that largest or aggregate method Pc),\n"
         "--blackout-h, --thrust-axis (the nearer end along +-axis) and the execution error (each Pc_i with\n"
         "the burn covariance of its own map; its columns after pc_aggregate_after), in any combination.\n"
         "dv_lower_bound_mps is the largest single-conjunction minimum: no burn avoiding all is\n"
         "smaller. Without a conflict between the conjunctions the minimum attains it and is\n"
         "certified global (certified_global true); when the single-conjunction optima conflict it\n"
         "is the best over a dense grid of each conjunction's avoidance boundary, feasible and\n"
         "first-order optimal (status ok) but global only to the grid's resolution\n"
         "(certified_global false; docs/conjunction.md, \"Several conjunctions, one burn\").\n"
         "--dynamics kepler|j2 (j2 is the default): each conjunction's map from its own CDM's TCA state,\n"
         "and the burn verified per conjunction at its own lead as for one FILE, then scaled along its\n"
         "direction until the largest verified Pc is within 1e-3 of the threshold; the row then ends with\n"
         "dynamics, pc_after_verified (the largest verified Pc), miss_after_verified_m (the smallest\n"
         "verified miss), tca_shift_s (of the binding conjunction), verify_iterations, and dv_* are the\n"
         "refined burn. --dynamics cw: the earlier columns and values.\n"
         "--nlopt takes one FILE.";
}

const char* plan_restitution_help() {
  return "With --restitution-after-h A --restitution-within-h W, the two-impulse CW return that brings the\n"
         "manoeuvring object back to its reference (relative state zero; first burn no earlier than A h\n"
         "after TCA, second no later than A + W h after TCA, both chosen to minimise |dv_return_1| +\n"
         "|dv_return_2|), appended after the columns described above, as in cavoid-sweep: t_return_1_after_tca_s,\n"
         "dv_return_1_radial_mps,dv_return_1_intrack_mps,dv_return_1_crosstrack_mps,t_return_2_after_tca_s,\n"
         "dv_return_2_radial_mps,dv_return_2_intrack_mps,dv_return_2_crosstrack_mps,dv_return_total_mps,\n"
         "dv_total_mps (avoidance + return),return_status (ok|uncertified|failed: no burn, empty cells;\n"
         "not_needed|blackout under --trigger-pc/--blackout-h/--thrust-axis, empty cells),\n"
         "then with --thruster propellant_total_kg. Return impulses are in the CW (RTN) frame at each burn;\n"
         "the requirement is the Pc (or miss) at TCA, which the return burns after TCA do not change.\n"
         "--optimise-total makes the avoidance burn the one that minimises avoidance + return among those\n"
         "meeting the requirement (0.2-0.3 s per row in LEO; see docs/restitution.md): dv_min_mps, its\n"
         "components, pc_after, miss_after_m, status and propellant_kg then describe that burn, while\n"
         "dv_nlopt_mps still solves the minimum-|dv| problem. With --best the burn time is the one of least\n"
         "avoidance dv, or with --optimise-total the one of least total for the minimum-|dv| burn and its\n"
         "return, at which the joint optimum is then computed. One FILE only. Bad input (exit 2): A < 0,\n"
         "W <= 0, a window needing more than 3000 grid intervals (about 125 orbits), a return needing c or\n"
         "more; exit 3 also when a return search is not certified (return_status).\n"
         "With --dynamics kepler or j2 (the default; not with --optimise-total, which is CW only) the return\n"
         "starts from the refined avoidance burn's nonlinear state at TCA: return times minimise the linear\n"
         "cost with the model's own transition matrix, and the first burn is corrected (Newton) until the\n"
         "nonlinear propagation arrives on the nominal trajectory within 1 mm; the return impulses are then\n"
         "in the object's own RTN frame at each burn (docs/dynamics.md). --dynamics cw: the CW return above.";
}

const char* tradespace_help() {
  return "The operator's trade space: for each burn time (--from-h down to --to-h, --step-s, default 600 s)\n"
         "and each dv magnitude on [0, --dv-max-mps] (--dv-points values), the Pc after the burn. Columns:\n"
         "t_before_tca_s, dv_mps, pc_optimal_direction (along that time's minimum-dv direction),\n"
         "pc_radial, pc_intrack, pc_crosstrack (pure axis burns, the better sign), dv_min_mps (the minimum\n"
         "dv at that time), threshold_pc (0 with --min-miss-m), status (of the minimum-dv solve).\n"
         "With --dynamics kepler or j2 (the default) the grid is the linear map's, and each row ends with\n"
         "that time's minimum burn verified by nonlinear propagation and refined as plan does it:\n"
         "dv_min_verified_mps (plan's dv_min_mps at that time), dynamics, pc_after_verified,\n"
         "miss_after_verified_m, tca_shift_s, verify_iterations; the default --dv-max-mps is then twice the\n"
         "largest verified minimum. A refinement that does not converge: exit 3.\n"
         "docs/make_conjunction_figures.py turns it into a figure.";
}

}  // namespace cavoid::cli::cdm
