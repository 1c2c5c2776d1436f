// Nonlinear verification and refinement of a burn; see burn_verification.hpp.
#include "cavoid/avoidance/burn_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"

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
  // The manoeuvring object: the difference d = x - x_ref from its reference trajectory,
  // d(-t) = (0, M_b dv), integrated with d'' = g(x_ref + d_r) - g(x_ref) (nonlinear in d, exact)
  // to the CDM's TCA, where x_ref is the CDM state: x = x_cdm + d(0). The reference enters
  // only through the gravity difference (and the error control acts on d itself).
  KeplerState at_tca{mine.r_m, mine.v_mps};
  if (t > 0.0 && dv_rtn.squaredNorm() > 0.0) {
    const KeplerState burn = reference_->interpolated_state(-t);
    const Matrix3d m_b = rtn_to_inertial(burn.r_m, burn.v_mps);
    Vector6d d0;
    d0 << Vector3d::Zero(), m_b * dv_rtn;
    Vector6d d = Vector6d::Zero();
    if (options_.deviation_by_quadrature && t <= reference_->t_back_s()) {
      // Variation of constants over the stored nodes (deviation_propagation.hpp); agrees with
      // the integration below to < 0.1 mm where it converges (tests/astro/deviation_propagation).
      const DeviationResult q = propagate_deviation(*reference_, -t, d0, options_.deviation);
      if (q.converged) {
        out.deviation_passes = q.passes;
        d = q.d;
      }
    }
    if (out.deviation_passes == 0) {
      // d alone, the reference's position from the stored trajectory (the C3 septic Hermite of
      // ReferenceTrajectory::smooth_position, 3e-6 m in LEO; the cubic interpolant's 2 cm error
      // biased d by 5 cm at 72 h): integrating the reference alongside at the deviation's
      // tolerance would let its along-track error grow to metres in 3 days and bias d through
      // the gravity gradient (seen: 2 m at 72 h at rtol 1e-9).
      const ReferenceTrajectory* ref = reference_.get();
      const GravityModel g = options_.gravity;
      CvodeOptions co;
      co.relative_tolerance = options_.deviation_relative_tolerance;
      co.absolute_tolerance = options_.deviation_absolute_tolerance_m;
      const Eigen::VectorXd y0 = d0;
      CvodeIntegrator ode(
          [ref, g](double tau, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
            const Vector3d r = ref->smooth_position(tau);
            dy.head<3>() = y.tail<3>();
            dy.tail<3>() = gravity_acceleration(g, r + y.head<3>()) - gravity_acceleration(g, r);
          },
          y0, -t, co);
      ode.advance_to(0.0);
      d = ode.state();
    }
    at_tca.r_m += d.head<3>();
    at_tca.v_mps += d.tail<3>();
  }
  out.manoeuvred_at_cdm_tca = at_tca;
  // Both objects from the CDM's TCA to the root of the range rate.
  Eigen::VectorXd y0(12);
  if (object_ == 1) {
    y0 << at_tca.r_m, at_tca.v_mps, other.r_m, other.v_mps;
  } else {
    y0 << other.r_m, other.v_mps, at_tca.r_m, at_tca.v_mps;
  }
  const double g0 = range_rate(y0);
  double shift = 0.0;
  Eigen::VectorXd y = y0;
  if (g0 != 0.0) {
    const GravityModel g = options_.gravity;
    CvodeOptions co;
    co.relative_tolerance = options_.propagation.relative_tolerance;
    co.absolute_tolerance = options_.propagation.absolute_tolerance;
    CvodeIntegrator ode(
        [g](double, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> ds) { both_rhs(g, s, ds); },
        y0, 0.0, co);
    ode.set_root_functions(1, [](double, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> r) {
      r(0) = range_rate(s);
    });
    // g > 0: separating, the closest approach is in the past.
    const double limit = g0 > 0.0 ? -options_.max_tca_shift_s : options_.max_tca_shift_s;
    if (!ode.advance_to_root_or(limit)) {
      out.message =
          "no closest approach within " + detail::format_value(options_.max_tca_shift_s) + " s of the CDM's TCA";
      return out;
    }
    shift = ode.time();
    y = ode.state();
  }
  out.found = true;
  out.tca_shift_s = shift;
  out.at_new_tca = conjunction_;
  out.at_new_tca.object1.r_m = y.segment<3>(0);
  out.at_new_tca.object1.v_mps = y.segment<3>(3);
  out.at_new_tca.object2.r_m = y.segment<3>(6);
  out.at_new_tca.object2.v_mps = y.segment<3>(9);
  const EncounterGeometry geo = encounter_geometry(out.at_new_tca);
  out.miss_m = geo.miss_m;
  out.miss_distance_m = geo.miss_distance_m;
  const Pc2dResult pc = pc_2d(geo.miss_m, geo.covariance_m2, hbr_m_);
  out.pc = pc.pc;
  out.log_pc = pc.log_pc;
  if (requirement_.kind == AvoidanceRequirement::Kind::min_miss) {
    const double d = geo.miss_m.norm();
    out.violation = d > 0.0 ? std::log(requirement_.min_miss_m / d) : std::numeric_limits<double>::infinity();
  } else {
    out.violation = pc.log_pc - std::log(requirement_.max_pc);
  }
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
  // |violation| <= ln(1 + tol) is |ratio - 1| <= tol on the ratio Pc / max_pc (or min_miss / miss).
  const double tol = std::log1p(options_.relative_tolerance);
  const auto done = [&](double v) { return v <= tol && v >= -tol; };
  if (dv_plan.squaredNorm() == 0.0) {
    out.converged = out.encounter.violation <= tol;
    if (!out.converged) out.message = "no burn was planned but the verified encounter violates the requirement";
    return out;
  }
  double s = 1.0, v = out.encounter.violation;
  double s_prev = std::numeric_limits<double>::quiet_NaN(), v_prev = s_prev;
  double slope = linear_slope;
  while (!done(v) && out.iterations < options_.max_iterations) {
    if (std::isfinite(s_prev) && s != s_prev) slope = (v - v_prev) / (s - s_prev);
    double next;
    if (std::isfinite(slope) && slope < 0.0) {
      next = s - v / slope;
    } else {
      next = v > 0.0 ? 1.1 * s : 0.9 * s;  // no usable slope: step and take the secant next time
    }
    next = std::clamp(next, s / options_.max_step_factor, s * options_.max_step_factor);
    s_prev = s, v_prev = v;
    s = next;
    ++out.iterations;
    VerifiedEncounter e;
    try {
      e = evaluate(t, s * dv_plan);
    } catch (const std::exception& ex) {
      out.message = std::string("verification failed: ") + ex.what();
      return out;
    }
    if (!e.found) {
      out.message = e.message;
      return out;
    }
    out.encounter = e;
    out.dv_rtn_mps = s * dv_plan;
    v = e.violation;
  }
  out.converged = done(v);
  if (!out.converged)
    out.message = "refinement did not reach |ratio - 1| <= " + detail::format_value(options_.relative_tolerance) +
                  " in " + std::to_string(out.iterations) + " iterations (violation " + detail::format_value(v) + ")";
  return out;
}

}  // namespace cavoid
