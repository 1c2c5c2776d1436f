#pragma once
/// @file j2_transition_model.hpp
/// The linearised map of an impulse under point-mass + J2 gravity (astro/gravity.hpp), about
/// the manoeuvring object's actual trajectory through its TCA state, as a LinearTransitionModel.
///
/// The reference trajectory and Phi(tau, TCA) are integrated once with CVODE backward from
/// TCA over the planning window (ReferenceTrajectory, nodes every 30 s, cubic Hermite between
/// them: ~2.4e-9 relative in LEO). As for Kepler (kepler_transition_model.hpp), Phi(TCA, b) is
/// the symplectic inverse of Phi(b, TCA) (J2 motion is Hamiltonian in (r, v)), and
///   B = M_tca^T Phi_rv M_b,  D = M_tca^T Phi_vv M_b,  dB/dt = M_tca^T (Phi_rr M_b - Phi_rv [w_b]x M_b),
/// where the RTN frame's rate is now w_b = (h / r^2) N + (r a_N / h) R: J2's out-of-plane
/// acceleration a_N turns the orbit plane.

#include <memory>
#include <string>

#include "cavoid/astro/gravity.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/relative/kepler_transition_model.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

class J2TransitionModel final : public LinearTransitionModel {
 public:
  /// The trajectory covers t_before_tca in [0, t_max_before_tca_s] (plus two nodes of margin);
  /// a burn time outside throws cavoid::invalid_argument. The orbit is refused as for
  /// KeplerTransitionModel (osculating e >= 1, or periapsis below the Earth's radius).
  J2TransitionModel(const GravityModel& gravity, const KeplerState& state_at_tca, double t_max_before_tca_s,
                    double node_step_s = 30.0);

  std::string name() const override { return gravity_.j2 == 0.0 ? "two-body (numerical)" : "j2"; }
  Matrix3d position_from_impulse(double t_before_tca_s) const override { return maps(t_before_tca_s).position; }
  Matrix3d position_from_impulse_rate(double t_before_tca_s) const override {
    return maps(t_before_tca_s).position_rate;
  }
  Matrix3d velocity_from_impulse(double t_before_tca_s) const override { return maps(t_before_tca_s).velocity; }
  /// 1 / n of the osculating orbit at TCA [s].
  double time_scale_s() const override { return time_scale_s_; }

  ImpulseMaps maps(double t_before_tca_s) const;
  /// The reference trajectory (shared: verification propagates from it).
  const std::shared_ptr<const ReferenceTrajectory>& trajectory() const { return trajectory_; }

 private:
  GravityModel gravity_;
  std::shared_ptr<const ReferenceTrajectory> trajectory_;
  Matrix3d rtn_tca_;
  double time_scale_s_;
};

}  // namespace cavoid
