// The dynamics of a burn: models and verifiers per conjunction; see dynamics.hpp.
#include "cavoid/avoidance/dynamics.hpp"

#include <limits>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "cavoid/relative/j2_transition_model.hpp"
#include "cavoid/relative/kepler_transition_model.hpp"

namespace cavoid {

const char* dynamics_name(Dynamics d) {
  switch (d) {
    case Dynamics::cw:
      return "cw";
    case Dynamics::kepler:
      return "kepler";
    case Dynamics::j2:
      return "j2";
  }
  return "unknown";
}

Dynamics parse_dynamics(const std::string& name) {
  for (Dynamics d : {Dynamics::cw, Dynamics::kepler, Dynamics::j2})
    if (name == dynamics_name(d)) return d;
  throw invalid_argument("dynamics '" + name + "' is not one of cw, kepler, j2");
}

GravityModel dynamics_gravity(Dynamics d) {
  return d == Dynamics::kepler ? GravityModel::two_body(constants::wgs84_earth_mu_m3ps2) : GravityModel{};
}

namespace {
const ConjunctionObject& object_of(const Conjunction& c, int which) {
  if (which != 1 && which != 2) detail::throw_invalid("manoeuvring object", which, "must be 1 or 2");
  return which == 1 ? c.object1 : c.object2;
}
}  // namespace

std::shared_ptr<const LinearTransitionModel> make_transition_model(Dynamics d, const Conjunction& c, int which,
                                                                   double t_max) {
  const ConjunctionObject& o = object_of(c, which);
  const KeplerState s{o.r_m, o.v_mps};
  switch (d) {
    case Dynamics::cw: {
      return std::make_shared<const CwTransitionModel>(vis_viva_orbit(o, which));
    }
    case Dynamics::kepler:
      return std::make_shared<const KeplerTransitionModel>(s, constants::wgs84_earth_mu_m3ps2);
    case Dynamics::j2:
      return std::make_shared<const J2TransitionModel>(GravityModel{}, s, t_max);
  }
  throw invalid_argument("unknown dynamics");
}

std::unique_ptr<BurnVerifier> make_verifier(Dynamics d, const Conjunction& c, double hbr_m,
                                            const AvoidanceRequirement& requirement, int which, double t_max,
                                            const std::shared_ptr<const LinearTransitionModel>& model,
                                            const VerificationOptions& given) {
  VerificationOptions options = given;
  options.gravity = dynamics_gravity(d);
  std::shared_ptr<const ReferenceTrajectory> reference;
  if (const auto* j2 = dynamic_cast<const J2TransitionModel*>(model.get()); j2 && d == Dynamics::j2)
    reference = j2->trajectory();
  return std::make_unique<BurnVerifier>(c, hbr_m, requirement, which, t_max, options, reference);
}

double linear_violation_slope(const AvoidanceProblem& problem, double t, const Vector3d& dv) {
  if (dv.squaredNorm() == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const Vector2d change = problem.miss_from_impulse(t) * dv;
  Vector2d grad;
  problem.violation(problem.miss_before_m() + change, &grad);
  return grad.dot(change);
}

}  // namespace cavoid
