// Nonlinear verification and refinement of a burn; see burn_verification.hpp.
#include "cavoid/avoidance/burn_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"
#include "scale_secant.hpp"

namespace cavoid {
namespace {

void both_rhs(const GravityModel& g, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
  for (int k = 0; k < 2; ++k) {
    dy.segment<3>(6 * k) = y.segment<3>(6 * k + 3);
    dy.segment<3>(6 * k + 3) = gravity_acceleration(g, y.segment<3>(6 * k));
  }
}

double range_rate(const Eigen::Ref<const Eigen::VectorXd>& y) {
  return (y.segment<3>(0) - y.segment<3>(6)).dot(y.segment<3>(3) - y.segment<3>(9));
}

/// The manoeuvring object's deviation d = x - x_ref at the CDM's TCA after the burn dv_rtn t
/// seconds before it: d(-t) = (0, M_b dv), carried with d'' = g(x_ref + d_r) - g(x_ref)
/// (nonlinear in d, exact), first by variation of constants over the stored nodes
/// (deviation_propagation.hpp; agrees with the integration to < 0.1 mm where it converges,
/// tests/astro/deviation_propagation), else by CVODE on d alone (integrate_deviation: the
/// reference's position from its C3 septic Hermite, 3e-6 m in LEO; the cubic interpolant's
/// 2 cm error biased d by 5 cm at 72 h; integrating the reference alongside at the deviation's
/// tolerance would let its along-track error grow to metres in 3 days and bias d through the
/// gravity gradient, seen: 2 m at 72 h at rtol 1e-9). `passes` is the quadrature's, 0 when
/// CVODE ran.
Vector6d deviation_at_tca(const ReferenceTrajectory& reference, const VerificationOptions& options, double t,
                          const Vector3d& dv_rtn, int& passes) {
  const KeplerState burn = reference.interpolated_state(-t);
  const Matrix3d m_b = rtn_to_inertial(burn.r_m, burn.v_mps);
  Vector6d d0;
  d0 << Vector3d::Zero(), m_b * dv_rtn;
  if (options.deviation_by_quadrature && t <= reference.t_back_s()) {
    const DeviationResult q = propagate_deviation(reference, -t, d0, options.deviation);
    if (q.converged) {
      passes = q.passes;
      return q.d;
    }
  }
  return integrate_deviation(reference, options.gravity, d0, -t, 0.0, options.deviation_relative_tolerance,
                             options.deviation_absolute_tolerance_m);
}

/// Both objects (y: object 1 then 2, position and velocity) from the CDM's TCA to the root of
/// the range rate within max_tca_shift_s; y and shift_s become the state and time there. false
/// (with `message`) when there is no root in that span.
bool advance_to_closest_approach(const VerificationOptions& options, Eigen::VectorXd& y, double& shift_s,
                                 std::string& message) {
  const double g0 = range_rate(y);
  if (g0 == 0.0) return true;
  const GravityModel g = options.gravity;
  CvodeOptions co;
  co.relative_tolerance = options.propagation.relative_tolerance;
  co.absolute_tolerance = options.propagation.absolute_tolerance;
  CvodeIntegrator ode(
      [g](double, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> ds) { both_rhs(g, s, ds); },
      y, 0.0, co);
  ode.set_root_functions(1, [](double, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> r) {
    r(0) = range_rate(s);
  });
  // g > 0: separating, the closest approach is in the past.
  const double limit = g0 > 0.0 ? -options.max_tca_shift_s : options.max_tca_shift_s;
  if (!ode.advance_to_root_or(limit)) {
    message = "no closest approach within " + detail::format_value(options.max_tca_shift_s) + " s of the CDM's TCA";
    return false;
  }
  shift_s = ode.time();
  y = ode.state();
  return true;
}

/// The encounter at the new TCA: miss, 2-D Pc and the requirement's violation (ln of the
/// ratio: min_miss / miss, or Pc / max_pc).
void score_encounter(VerifiedEncounter& out, double hbr_m, const AvoidanceRequirement& requirement) {
  const EncounterGeometry geo = encounter_geometry(out.at_new_tca);
  out.miss_m = geo.miss_m;
  out.miss_distance_m = geo.miss_distance_m;
  const Pc2dResult pc = pc_2d(geo.miss_m, geo.covariance_m2, hbr_m);
  out.pc = pc.pc;
  out.log_pc = pc.log_pc;
  if (requirement.kind == AvoidanceRequirement::Kind::min_miss) {
    const double d = geo.miss_m.norm();
    out.violation = d > 0.0 ? std::log(requirement.min_miss_m / d) : std::numeric_limits<double>::infinity();
  } else {
    out.violation = pc.log_pc - std::log(requirement.max_pc);
  }
}

}  // namespace

BurnVerifier::BurnVerifier(const Conjunction& conjunction, double hbr_m, const AvoidanceRequirement& requirement,
                           int manoeuvring_object, double t_max_before_tca_s, const VerificationOptions& options,
                           std::shared_ptr<const ReferenceTrajectory> reference)
    : conjunction_(conjunction),
      hbr_m_(hbr_m),
      requirement_(requirement),
      object_(manoeuvring_object),
      options_(options),
      reference_(std::move(reference)) {
  if (manoeuvring_object != 1 && manoeuvring_object != 2)
    detail::throw_invalid("manoeuvring object", manoeuvring_object, "must be 1 or 2");
  requirement_.validate();
  detail::require_positive("hard-body radius [m]", hbr_m);
  options_.gravity.validate();
  encounter_geometry(conjunction_);  // validates both objects
  const ConjunctionObject& o = object_ == 1 ? conjunction_.object1 : conjunction_.object2;
  if (!reference_)
    reference_ = std::make_shared<const ReferenceTrajectory>(
        options_.gravity, KeplerState{o.r_m, o.v_mps}, t_max_before_tca_s + 120.0, 0.0, 30.0, options_.propagation);
}

VerifiedEncounter BurnVerifier::evaluate(double t, const Vector3d& dv_rtn) const {
  detail::require_finite("t_before_tca_s", t);
  VerifiedEncounter out;
  const ConjunctionObject& mine = object_ == 1 ? conjunction_.object1 : conjunction_.object2;
  const ConjunctionObject& other = object_ == 1 ? conjunction_.object2 : conjunction_.object1;
  // The manoeuvring object at the CDM's TCA, x = x_cdm + d(0): the reference (the CDM state
  // propagated back) enters only through the gravity difference.
  KeplerState at_tca{mine.r_m, mine.v_mps};
  if (t > 0.0 && dv_rtn.squaredNorm() > 0.0) {
    const Vector6d d = deviation_at_tca(*reference_, options_, t, dv_rtn, out.deviation_passes);
    at_tca.r_m += d.head<3>();
    at_tca.v_mps += d.tail<3>();
  }
  out.manoeuvred_at_cdm_tca = at_tca;
  Eigen::VectorXd y(12);
  if (object_ == 1) {
    y << at_tca.r_m, at_tca.v_mps, other.r_m, other.v_mps;
  } else {
    y << other.r_m, other.v_mps, at_tca.r_m, at_tca.v_mps;
  }
  double shift = 0.0;
  if (!advance_to_closest_approach(options_, y, shift, out.message)) return out;
  out.found = true;
  out.tca_shift_s = shift;
  out.at_new_tca = conjunction_;
  out.at_new_tca.object1.r_m = y.segment<3>(0);
  out.at_new_tca.object1.v_mps = y.segment<3>(3);
  out.at_new_tca.object2.r_m = y.segment<3>(6);
  out.at_new_tca.object2.v_mps = y.segment<3>(9);
  score_encounter(out, hbr_m_, requirement_);
  return out;
}

RefinedBurn BurnVerifier::refine(double t, const Vector3d& dv_plan, double linear_slope) const {
  RefinedBurn out;
  out.dv_rtn_mps = dv_plan;
  try {
    out.encounter = evaluate(t, dv_plan);
  } catch (const std::exception& e) {
    out.message = std::string("verification failed: ") + e.what();
    return out;
  }
  if (!out.encounter.found) {
    out.message = out.encounter.message;
    return out;
  }
  double v = out.encounter.violation;
  if (dv_plan.squaredNorm() == 0.0) {
    out.converged = v <= std::log1p(options_.relative_tolerance);
    if (!out.converged) out.message = "no burn was planned but the verified encounter violates the requirement";
    return out;
  }
  try {
    if (!detail::secant_on_encounter(out, v, linear_slope, dv_plan, options_,
                                     [&](double s) { return evaluate(t, s * dv_plan); }))
      return out;
  } catch (const std::exception& ex) {
    out.message = std::string("verification failed: ") + ex.what();
    return out;
  }
  out.converged = detail::violation_within(v, options_.relative_tolerance);
  if (!out.converged)
    out.message = "refinement did not reach |ratio - 1| <= " + detail::format_value(options_.relative_tolerance) +
                  " in " + std::to_string(out.iterations) + " iterations (violation " + detail::format_value(v) + ")";
  return out;
}

}  // namespace cavoid
