// Nonlinear verification of a burn with its execution error; see execution_error_verification.hpp.
#include "cavoid/avoidance/execution_error_verification.hpp"

#include <cmath>
#include <string>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "scale_secant.hpp"

namespace cavoid {

Pc2dResult verified_pc_with_execution_error(const VerifiedEncounter& encounter, const AvoidanceProblem& problem,
                                            double t, const Vector3d& dv, const ExecutionError& error) {
  const EncounterGeometry geo = encounter_geometry(encounter.at_new_tca);
  const ConjunctionObject& o =
      problem.manoeuvring_object() == 1 ? encounter.at_new_tca.object1 : encounter.at_new_tca.object2;
  // s M' (the sign squares away in the covariance): RTN at the new TCA -> inertial.
  const Matrix3d m = rtn_to_inertial(o.r_m, o.v_mps);
  const Matrix3d b = problem.model().position_from_impulse(t);
  const Eigen::Matrix<double, 2, 3> plane = geo.plane_axes.transpose() * m;
  const Matrix2d burn = plane_burn_covariance_m2(plane * b, dv, error);
  const Matrix2d c0 = 0.5 * (geo.covariance_m2 + geo.covariance_m2.transpose());
  Pc2dResult r = pc_2d(geo.miss_m, Matrix2d(c0 + burn), problem.pc_kernel().hbr_m());
  if (!r.converged)
    throw convergence_error("the verified Pc with the burn's execution error did not reach its tolerance");
  return r;
}

void include_execution_error(VerifiedEncounter& e, const AvoidanceProblem& problem, double t, const Vector3d& dv,
                             const ExecutionError& error) {
  const Pc2dResult pc = verified_pc_with_execution_error(e, problem, t, dv, error);
  e.pc = pc.pc;
  e.log_pc = pc.log_pc;
  e.violation = pc.log_pc - std::log(problem.requirement().max_pc);
}

RefinedBurn refine_with_execution_error(const BurnVerifier& verifier, const AvoidanceProblem& problem, double t,
                                        const Vector3d& dv_plan, const ExecutionError& error, double linear_slope) {
  if (error.none()) return verifier.refine(t, dv_plan, linear_slope);
  const VerificationOptions& options = verifier.options();
  RefinedBurn out;
  out.dv_rtn_mps = dv_plan;
  // The encounter at s dv_plan with its Pc and violation replaced by the ones with the error.
  const auto at = [&](double s) {
    VerifiedEncounter e = verifier.evaluate(t, s * dv_plan);
    if (e.found) include_execution_error(e, problem, t, s * dv_plan, error);
    return e;
  };
  try {
    out.encounter = at(1.0);
    if (!out.encounter.found) {
      out.message = out.encounter.message;
      return out;
    }
    double v = out.encounter.violation;
    if (dv_plan.squaredNorm() == 0.0) {
      out.converged = v <= std::log1p(options.relative_tolerance);
      if (!out.converged) out.message = "no burn was planned but the verified encounter violates the requirement";
      return out;
    }
    // The linear slope of the no-error Pc only approximates this one: secant_on_scale takes a
    // 10 % step first when it is not usable, then secants.
    if (!detail::secant_on_encounter(out, v, linear_slope, dv_plan, options, at)) return out;
    out.converged = detail::violation_within(v, options.relative_tolerance);
    if (!out.converged)
      out.message = "refinement with the execution error did not reach |ratio - 1| <= " +
                    detail::format_value(options.relative_tolerance) + " in " + std::to_string(out.iterations) +
                    " iterations (violation " + detail::format_value(v) + ")";
  } catch (const std::exception& ex) {
    out.converged = false;
    out.message = std::string("verification failed: ") + ex.what();
  }
  return out;
}

}  // namespace cavoid
