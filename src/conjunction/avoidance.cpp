// The linearised avoidance problem of one conjunction; see avoidance.hpp.
#include "cavoid/conjunction/avoidance.hpp"

#include <cmath>
#include <sstream>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw_validity.hpp"

namespace cavoid {

void AvoidanceRequirement::validate() const {
  if (kind == Kind::max_pc) {
    if (!std::isfinite(max_pc) || !(max_pc > 0.0) || !(max_pc < 1.0))
      detail::throw_invalid("maximum Pc (--max-pc)", max_pc, "must be in (0, 1)");
  } else {
    detail::require_positive("minimum miss distance (--min-miss-m) [m]", min_miss_m);
  }
}

namespace {

CircularOrbit vis_viva_orbit(const ConjunctionObject& o, int which, const std::string& source) {
  const double mu = constants::wgs84_earth_mu_m3ps2;
  // The CW model is chosen here for the manoeuvring object: only where it holds.
  require_cw_model_valid(o.r_m, o.v_mps, mu,
                         "manoeuvring object " + std::to_string(which) + (source.empty() ? "" : " of " + source));
  const double energy_term = 2.0 / o.r_m.norm() - o.v_mps.squaredNorm() / mu;  // 1 / a
  if (!(energy_term > 0.0))
    detail::throw_invalid("object " + std::to_string(which) + " 2/r - v^2/mu [1/m]", energy_term,
                          "must be > 0 (the manoeuvring object's orbit is not bound)");
  return CircularOrbit{1.0 / energy_term, mu};
}

}  // namespace

AvoidanceProblem::AvoidanceProblem(const Conjunction& conjunction, double hbr_m,
                                   const AvoidanceRequirement& requirement, int manoeuvring_object,
                                   const Pc2dOptions& pc_options)
    : geometry_(encounter_geometry(conjunction)),
      kernel_(geometry_.covariance_m2, hbr_m, pc_options),
      requirement_(requirement),
      object_(manoeuvring_object),
      model_(vis_viva_orbit(manoeuvring_object == 2 ? conjunction.object2 : conjunction.object1,
                            manoeuvring_object == 2 ? 2 : 1, conjunction.source)) {
  if (manoeuvring_object != 1 && manoeuvring_object != 2)
    detail::throw_invalid("manoeuvring object (--manoeuvring-object)", manoeuvring_object, "must be 1 or 2");
  requirement_.validate();
  const ConjunctionObject& o = object_ == 1 ? conjunction.object1 : conjunction.object2;
  const double sign = object_ == 1 ? 1.0 : -1.0;
  plane_from_cw_ = sign * geometry_.plane_axes.transpose() * rtn_to_inertial(o.r_m, o.v_mps);
  source_ = conjunction.source;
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

}  // namespace cavoid
