#pragma once
/// @file cw_transition_model.hpp
/// The Clohessy-Wiltshire LinearTransitionModel (linear_transition_model.hpp) about a
/// circular reference orbit: cavoid's default model of a manoeuvring object.

#include <string>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

/// Clohessy-Wiltshire about a circular orbit: B(t) = Phi_rv(t), dB/dt = Phi_vv(t) (cw.hpp), and
/// D(t) = Phi_vv(t) + Omega Phi_rv(t): the CW velocity is the rate in the frame rotating at n
/// about the cross-track axis, so the inertial change adds omega x dr, Omega = n [z]_x.
/// The TCA frame is the reference orbit's radial / in-track / cross-track at TCA.
class CwTransitionModel final : public LinearTransitionModel {
 public:
  /// Throws cavoid::invalid_argument for an orbit with non-positive a or mu.
  explicit CwTransitionModel(const CircularOrbit& orbit) : orbit_(orbit), n_radps_(0.0) {
    orbit_.validate();
    n_radps_ = orbit_.mean_motion_radps();
    detail::require_positive("mean motion n [rad/s]", n_radps_);
  }

  const CircularOrbit& orbit() const { return orbit_; }
  double mean_motion_radps() const { return n_radps_; }

  std::string name() const override { return "cw"; }
  Matrix3d position_from_impulse(double t_before_tca_s) const override { return cw_phi_rv(n_radps_, t_before_tca_s); }
  Matrix3d position_from_impulse_rate(double t_before_tca_s) const override {
    return cw_phi_vv(n_radps_, t_before_tca_s);
  }
  Matrix3d velocity_from_impulse(double t_before_tca_s) const override {
    Matrix3d omega_cross = Matrix3d::Zero();  // n z x (x, y, z) = n (-y, x, 0)
    omega_cross(0, 1) = -n_radps_;
    omega_cross(1, 0) = n_radps_;
    return cw_phi_vv(n_radps_, t_before_tca_s) + omega_cross * cw_phi_rv(n_radps_, t_before_tca_s);
  }
  double time_scale_s() const override { return 1.0 / n_radps_; }

 private:
  CircularOrbit orbit_;
  double n_radps_;
};

}  // namespace cavoid
