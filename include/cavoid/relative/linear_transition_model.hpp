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
/// Any linear model (CW, cw_transition_model.hpp; Kepler or J2 state-transition matrices of
/// the manoeuvring object's own orbit) has r odd in dv, so a criterion branch that mirrors
/// another through r -> -r is solved once. A planner sees only this interface: a new model
/// is a new subclass, passed to AvoidanceProblem (avoidance/avoidance_problem.hpp) or to
/// solve_nlopt, without touching a planner. Models are immutable and shared by
/// std::shared_ptr<const LinearTransitionModel>.

#include <string>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

class LinearTransitionModel {
 public:
  virtual ~LinearTransitionModel() = default;

  /// Short identifier, e.g. "cw".
  virtual std::string name() const = 0;

  /// B(t) [s]: position at TCA [m] per unit impulse [m/s] applied t_before_tca_s seconds
  /// before TCA: the impulse on the manoeuvring object's RTN axes at the burn, the position on
  /// its RTN axes at TCA (the model's TCA frame).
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

}  // namespace cavoid
