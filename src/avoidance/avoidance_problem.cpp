// The linearised avoidance problem of one conjunction; see avoidance_problem.hpp.
#include "cavoid/avoidance/avoidance_problem.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "cavoid/relative/cw_validity.hpp"

namespace cavoid {

void AvoidanceRequirement::validate() const {
  if (kind == Kind::max_pc) {
    if (!std::isfinite(max_pc) || !(max_pc > 0.0) || !(max_pc < 1.0))
      detail::throw_invalid("maximum Pc max_pc", max_pc, "must be in (0, 1)");
  } else {
    detail::require_positive("minimum miss distance min_miss_m [m]", min_miss_m);
    if (!(min_miss_m <= max_min_miss_m))
      detail::throw_invalid("minimum miss distance min_miss_m [m]", min_miss_m,
                            "must be at most " + detail::format_value(max_min_miss_m) +
                                " m (an Earth radius: beyond it no linearised relative motion holds)");
  }
}

CircularOrbit vis_viva_orbit(const ConjunctionObject& o, int which) {
  // Messages name the object by its number and its speed against the escape speed (what a
  // user can check in the CDM); the caller adds the file.
  const double mu = constants::wgs84_earth_mu_m3ps2;
  const double energy_term = 2.0 / o.r_m.norm() - o.v_mps.squaredNorm() / mu;  // 1 / a
  if (!(energy_term > 0.0)) {
    const double escape_mps = std::sqrt(2.0 * mu / o.r_m.norm());
    throw invalid_argument(
        "object " + std::to_string(which) + ": speed " + detail::format_value(o.v_mps.norm()) + " m/s at " +
        detail::format_value(o.r_m.norm()) + " m from the Earth's centre is at or above " + "the escape speed " +
        detail::format_value(escape_mps) + " m/s: its orbit is not bound, and a manoeuvring object's orbit must be");
  }
  return CircularOrbit{1.0 / energy_term, mu};
}

AvoidanceProblem::AvoidanceProblem(const Conjunction& conjunction, double hbr_m,
                                   const AvoidanceRequirement& requirement, int manoeuvring_object,
                                   const Pc2dOptions& pc_options, const AvoidanceBoundaryOptions& boundary_options)
    : AvoidanceProblem(DefaultModel{}, conjunction, hbr_m, requirement, manoeuvring_object, nullptr, pc_options,
                       boundary_options) {}

AvoidanceProblem::AvoidanceProblem(const Conjunction& conjunction, double hbr_m,
                                   const AvoidanceRequirement& requirement, int manoeuvring_object,
                                   std::shared_ptr<const LinearTransitionModel> model, const Pc2dOptions& pc_options,
                                   const AvoidanceBoundaryOptions& boundary_options)
    : AvoidanceProblem(DefaultModel{}, conjunction, hbr_m, requirement, manoeuvring_object,
                       model ? std::move(model) : throw invalid_argument("AvoidanceProblem: model is null"), pc_options,
                       boundary_options) {}

AvoidanceProblem::AvoidanceProblem(DefaultModel, const Conjunction& conjunction, double hbr_m,
                                   const AvoidanceRequirement& requirement, int manoeuvring_object,
                                   std::shared_ptr<const LinearTransitionModel> model, const Pc2dOptions& pc_options,
                                   const AvoidanceBoundaryOptions& boundary_options)
    : geometry_(encounter_geometry(conjunction)),
      kernel_(geometry_.covariance_m2, hbr_m, pc_options),
      requirement_(requirement),
      object_(manoeuvring_object),
      reference_orbit_(vis_viva_orbit(manoeuvring_object == 2 ? conjunction.object2 : conjunction.object1,
                                      manoeuvring_object == 2 ? 2 : 1)),
      model_(std::move(model)),
      source_(conjunction.source) {
  if (manoeuvring_object != 1 && manoeuvring_object != 2)
    detail::throw_invalid("manoeuvring object manoeuvring_object", manoeuvring_object, "must be 1 or 2");
  requirement_.validate();
  // Where the CW model is chosen (the default, or given): only within its eccentricity limit
  // (relative/cw_validity.hpp). Exact (Kepler, J2) models need no such limit.
  if (!model_ || dynamic_cast<const CwTransitionModel*>(model_.get())) {
    const ConjunctionObject& m = manoeuvring_object == 2 ? conjunction.object2 : conjunction.object1;
    require_cw_model_valid(m.r_m, m.v_mps, constants::wgs84_earth_mu_m3ps2,
                           "manoeuvring object " + std::to_string(manoeuvring_object == 2 ? 2 : 1) +
                               (source_.empty() ? std::string() : " of " + source_));
  }
  if (!model_) model_ = std::make_shared<const CwTransitionModel>(reference_orbit_);
  const ConjunctionObject& o = object_ == 1 ? conjunction.object1 : conjunction.object2;
  const double sign = object_ == 1 ? 1.0 : -1.0;
  relative_from_tca_rtn_ = sign * rtn_to_inertial(o.r_m, o.v_mps);
  plane_from_tca_rtn_ = geometry_.plane_axes.transpose() * relative_from_tca_rtn_;
  boundary_ = AvoidanceBoundary(*this, boundary_options);
}

double AvoidanceProblem::violation(const Vector2d& miss_m, Vector2d* grad) const {
  if (requirement_.kind == AvoidanceRequirement::Kind::min_miss) {
    const double d2 = miss_m.squaredNorm();
    if (grad) *grad = d2 > 0.0 ? Vector2d(-miss_m / d2) : Vector2d::Zero();
    return d2 > 0.0 ? std::log(requirement_.min_miss_m / std::sqrt(d2)) : std::numeric_limits<double>::infinity();
  }
  const Pc2dResult r = pc(miss_m);
  if (grad) *grad = r.grad_log_pc;
  return r.log_pc - std::log(requirement_.max_pc);
}

void AvoidanceProblem::check_burn_time(double t_before_tca_s) const {
  if (!(std::isfinite(t_before_tca_s) && t_before_tca_s >= 0.0))
    detail::throw_invalid("burn time before TCA t_before_tca_s [s]", t_before_tca_s, "must be finite and >= 0");
  const double phase = reference_orbit_.mean_motion_radps() * t_before_tca_s;
  if (!(phase <= max_burn_phase_rad))
    detail::throw_invalid(
        (source_.empty() ? std::string() : source_ + ": ") + "burn time before TCA t_before_tca_s [s]", t_before_tca_s,
        "gives an orbit phase n t = " + detail::format_value(phase) + " rad beyond " +
            detail::format_value(max_burn_phase_rad) + " rad, where n t has no precision left");
}

Pc2dResult AvoidanceProblem::pc(const Vector2d& miss_m) const {
  Pc2dResult r = kernel_(miss_m);
  if (!r.converged) {
    std::ostringstream what;
    what << (source_.empty() ? std::string("conjunction") : source_)
         << ": the Pc integral did not reach its tolerance at miss (" << miss_m(0) << ", " << miss_m(1)
         << ") m (relative error estimate " << r.relative_error_estimate << "); no decision is taken on it";
    throw convergence_error(what.str());
  }
  return r;
}

}  // namespace cavoid
