#pragma once
// Conjunctions built in code for the tests: a LEO crossing with chosen miss and covariances.

#include <Eigen/Geometry>
#include <cmath>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/constants.hpp"

namespace cavoid::test {

/// Object 1 on a circular orbit of radius a_m (WGS-84 mu) at +x moving along +y; object 2 at
/// object 1's position + offset_rtn_m (object 1's RTN) with the same speed, its velocity
/// turned by crossing_deg about the radial. Diagonal RTN position covariances (sigmas [m]).
inline Conjunction synthetic_conjunction(const Vector3d& offset_rtn_m, const Vector3d& sigma1_m,
                                         const Vector3d& sigma2_m, double crossing_deg = 60.0, double a_m = 7000e3) {
  Conjunction c;
  c.source = "synthetic";
  const double speed = std::sqrt(constants::wgs84_earth_mu_m3ps2 / a_m);
  c.object1.r_m = Vector3d(a_m, 0, 0);
  c.object1.v_mps = Vector3d(0, speed, 0);
  // RTN of object 1 = (x, y, z) here.
  c.object2.r_m = c.object1.r_m + offset_rtn_m;
  const double angle = crossing_deg * constants::pi / 180.0;
  c.object2.v_mps = Vector3d(0, speed * std::cos(angle), speed * std::sin(angle));
  c.object1.covariance_rtn.setZero();
  c.object2.covariance_rtn.setZero();
  for (int i = 0; i < 3; ++i) {
    c.object1.covariance_rtn(i, i) = sigma1_m(i) * sigma1_m(i);
    c.object2.covariance_rtn(i, i) = sigma2_m(i) * sigma2_m(i);
    c.object1.covariance_rtn(i + 3, i + 3) = 1e-4;
    c.object2.covariance_rtn(i + 3, i + 3) = 1e-4;
  }
  return c;
}

}  // namespace cavoid::test
