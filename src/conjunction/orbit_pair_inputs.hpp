#pragma once
// Private to src/conjunction: the checks, the inputs of a conjunction and the frame turn shared
// by the curvilinear expectations of two orbits (nc2d.cpp, nc3d.cpp).

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid::detail {

/// Every component of both inertial states and 6x6 covariances is finite (throws
/// cavoid::invalid_argument naming the first that is not).
inline void require_finite_orbit_pair(const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2) {
  for (int i = 0; i < 6; ++i) {
    require_finite("object 1 state component", x1(i));
    require_finite("object 2 state component", x2(i));
  }
  for (int i = 0; i < 36; ++i) {
    require_finite("object 1 covariance element", p1(i));
    require_finite("object 2 covariance element", p2(i));
  }
}

/// The preconditions nc2d and nc3d share: finite states and covariances, hbr_m > 0, mu > 0.
inline void require_orbit_pair_inputs(const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2,
                                      double hbr_m, double mu_m3ps2) {
  require_finite_orbit_pair(x1, p1, x2, p2);
  require_positive("hbr_m", hbr_m);
  require_positive("mu_m3ps2", mu_m3ps2);
}

/// f(x1, P1, x2, P2) on a conjunction's two objects: their inertial states at TCA and RTN
/// covariances rotated into the inertial frame (covariance_rtn_to_inertial, nc3d.hpp).
template <class F>
auto on_inertial_pair(const Conjunction& conjunction, F f) {
  const ConjunctionObject &o1 = conjunction.object1, &o2 = conjunction.object2;
  return f(inertial_state(o1), covariance_rtn_to_inertial(o1), inertial_state(o2), covariance_rtn_to_inertial(o2));
}

/// 1 + h_z / |h| for the orbit of (r, v): 0 for a retrograde-equatorial orbit.
inline double retrograde_measure(const Vector6d& x) {
  const Vector3d h = x.head<3>().cross(x.tail<3>());
  return 1.0 + h.z() / h.norm();
}

/// The prograde equinoctial set is singular at i = 180 deg: turn the axes (x, y, z) ->
/// (y, z, x) when either orbit is near it (the physics is frame-independent; the Gaussian
/// in elements differs from the unrotated one only at second order in the angle spreads).
/// Returns whether it turned them.
inline bool rotate_off_retrograde(Vector6d& x1, Matrix6d& p1, Vector6d& x2, Matrix6d& p2) {
  if (!(retrograde_measure(x1) < 1e-6 || retrograde_measure(x2) < 1e-6)) return false;
  Matrix3d m;
  m << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  Matrix6d big = Matrix6d::Zero();
  big.topLeftCorner<3, 3>() = m;
  big.bottomRightCorner<3, 3>() = m;
  x1 = big * x1, x2 = big * x2;
  p1 = big * p1 * big.transpose(), p2 = big * p2 * big.transpose();
  return true;
}

}  // namespace cavoid::detail
