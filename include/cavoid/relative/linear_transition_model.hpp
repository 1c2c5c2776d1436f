#pragma once
/// @file linear_transition_model.hpp
/// The linear relative-motion model a planner needs: the state change at TCA as a linear
/// function of one impulse given t seconds before TCA, r_tca = B(t) dv and
/// v_tca = D(t) dv, with dB/dt.
///
/// Frames: the impulse is in the manoeuvring object's RTN frame at the burn (radial,
/// in-track, cross-track); the state change at TCA is resolved on the object's RTN axes at
/// TCA (for CW, its reference orbit's radial / in-track / cross-track at TCA). The velocity
/// change is the change of the inertial velocity resolved on those axes, not the rate of
/// change in the rotating frame (the 3-D collision probability needs the inertial one).
///
/// Any linear model (CW here; Yamanaka-Ankersen for elliptic orbits later) has r odd in
/// dv, so a criterion branch that mirrors another through r -> -r is solved once.

#include <string>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/relative/cw.hpp"

namespace cavoid {

class LinearTransitionModel {
 public:
  virtual ~LinearTransitionModel() = default;

  /// Short identifier, e.g. "cw".
  virtual std::string name() const = 0;

  /// B(t) [s]: position at TCA [m] per unit impulse [m/s] applied t_before_tca_s seconds
  /// before TCA, in the model's frame (CW: radial / in-track / cross-track at the burn).
  virtual Matrix3d position_from_impulse(double t_before_tca_s) const = 0;

  /// dB/dt (dimensionless), the derivative with respect to t_before_tca_s.
  virtual Matrix3d position_from_impulse_rate(double t_before_tca_s) const = 0;

  /// D(t) (dimensionless): inertial velocity change at TCA [m/s] per unit impulse [m/s]
  /// applied t_before_tca_s seconds before TCA, resolved on the axes of position_from_impulse.
  virtual Matrix3d velocity_from_impulse(double t_before_tca_s) const = 0;

  /// The time scale on which B(t) changes [s] (CW: 1/n). Planners scale burn times by it
  /// and space burn-time starts by 2 pi times it (about one orbit between local minima).
  virtual double time_scale_s() const = 0;
};

/// Clohessy-Wiltshire about a circular orbit: B(t) = Phi_rv(t), dB/dt = Phi_vv(t) (cw.hpp), and
/// D(t) = Phi_vv(t) + Omega Phi_rv(t): the CW velocity is the rate in the frame rotating at n
/// about the cross-track axis, so the inertial change adds omega x dr, Omega = n [z]_x.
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
