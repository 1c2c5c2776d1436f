// The J2 linear map of an impulse; see j2_transition_model.hpp.
#include "cavoid/relative/j2_transition_model.hpp"

#include "cavoid/core/errors.hpp"
#include "stm_impulse_maps.hpp"

namespace cavoid {

J2TransitionModel::J2TransitionModel(const GravityModel& gravity, const KeplerState& state_at_tca,
                                     double t_max_before_tca_s, double node_step_s)
    : gravity_(gravity), rtn_tca_(), time_scale_s_(0.0) {
  gravity.validate();
  detail::require_non_negative("t_max_before_tca_s", t_max_before_tca_s);
  // The same refusals as the two-body map (osculating orbit at TCA).
  const KeplerTransitionModel osculating(state_at_tca, gravity.mu_m3ps2, gravity.radius_m);
  time_scale_s_ = osculating.time_scale_s();
  trajectory_ = std::make_shared<const ReferenceTrajectory>(gravity, state_at_tca,
                                                            t_max_before_tca_s + 2.0 * node_step_s, 0.0, node_step_s);
  rtn_tca_ = rtn_axes(state_at_tca.r_m, state_at_tca.v_mps);
}

ImpulseMaps J2TransitionModel::maps(double t_before_tca_s) const {
  Matrix6d phi_b0;  // Phi(b, TCA)
  const KeplerState b = trajectory_->interpolated_state(-t_before_tca_s, &phi_b0);
  const Vector3d h = b.r_m.cross(b.v_mps);
  const double r = b.r_m.norm(), hn = h.norm();
  const double a_n = gravity_acceleration(gravity_, b.r_m).dot(h / hn);
  const Vector3d w = h / (r * r) + (r * a_n / hn) * b.r_m / r;
  return detail::impulse_maps_of_stm(phi_b0, rtn_tca_, rtn_axes(b.r_m, b.v_mps), w);
}

}  // namespace cavoid
