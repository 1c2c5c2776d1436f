// The linearised avoidance problem of one conjunction; see avoidance_problem.hpp.
#include "cavoid/avoidance/avoidance_problem.hpp"

#include <cmath>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw_transition_model.hpp"

namespace cavoid {

void AvoidanceRequirement::validate() const {
  if (kind == Kind::max_pc) {
    if (!std::isfinite(max_pc) || !(max_pc > 0.0) || !(max_pc < 1.0))
      detail::throw_invalid("maximum Pc max_pc", max_pc, "must be in (0, 1)");
  } else {
    detail::require_positive("minimum miss distance min_miss_m [m]", min_miss_m);
  }
}

namespace {

CircularOrbit vis_viva_orbit(const ConjunctionObject& o, int which) {
  const double mu = constants::wgs84_earth_mu_m3ps2;
  const double energy_term = 2.0 / o.r_m.norm() - o.v_mps.squaredNorm() / mu;  // 1 / a
  if (!(energy_term > 0.0))
    detail::throw_invalid("object " + std::to_string(which) + " 2/r - v^2/mu [1/m]", energy_term,
                          "must be > 0 (the manoeuvring object's orbit is not bound)");
  return CircularOrbit{1.0 / energy_term, mu};
}

}  // namespace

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
      model_(std::move(model)) {
  if (manoeuvring_object != 1 && manoeuvring_object != 2)
    detail::throw_invalid("manoeuvring object manoeuvring_object", manoeuvring_object, "must be 1 or 2");
  requirement_.validate();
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
  const Pc2dResult r = kernel_(miss_m);
  if (grad) *grad = r.grad_log_pc;
  return r.log_pc - std::log(requirement_.max_pc);
}

}  // namespace cavoid
