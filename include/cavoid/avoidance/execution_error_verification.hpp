#pragma once
/// @file execution_error_verification.hpp
/// The nonlinear verification (burn_verification.hpp) of a burn planned with its execution
/// error (execution_error_planner.hpp): the verified Pc includes the burn's covariance, mapped
/// to TCA by the same linear model as the plan (B(t) C_dv B^T on the manoeuvring object's RTN
/// axes at TCA), carried onto that object's RTN axes at the new TCA (as BurnVerifier carries
/// the CDM covariances) and projected into the new encounter plane.

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/conjunction/pc_2d.hpp"

namespace cavoid {

/// The 2-D Pc of `encounter` (BurnVerifier::evaluate of dv_rtn_mps at t_before_tca_s) with the
/// burn's execution error added to its encounter-plane covariance; HBR and model are
/// `problem`'s. Throws cavoid::convergence_error when the Pc integral did not converge.
Pc2dResult verified_pc_with_execution_error(const VerifiedEncounter& encounter, const AvoidanceProblem& problem,
                                            double t_before_tca_s, const Vector3d& dv_rtn_mps,
                                            const ExecutionError& error);

/// `encounter` (found) with its pc, log_pc and violation (ln(Pc / max_pc), the problem's max_pc)
/// replaced by verified_pc_with_execution_error's: the step shared by the one-FILE refinement
/// below and SeveralBurnVerifier (several_verification.hpp). Throws as that function.
void include_execution_error(VerifiedEncounter& encounter, const AvoidanceProblem& problem, double t_before_tca_s,
                             const Vector3d& dv_rtn_mps, const ExecutionError& error);

/// BurnVerifier::refine with the verified violation ln(Pc / max_pc) taken from
/// verified_pc_with_execution_error: the burn scaled along its direction, dv = s dv_plan, s by
/// secant steps (the first a 10 % step) until |Pc / max_pc - 1| <= the verifier's
/// relative_tolerance. The returned encounter's pc, log_pc and violation include the error.
/// Without error (none()) it is BurnVerifier::refine itself. Never throws for a numerical
/// failure: converged = false and message say why.
RefinedBurn refine_with_execution_error(const BurnVerifier& verifier, const AvoidanceProblem& problem,
                                        double t_before_tca_s, const Vector3d& dv_plan_rtn_mps,
                                        const ExecutionError& error, double linear_slope);

}  // namespace cavoid
