#include "cavoid/astro/deviation_propagation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "cavoid/core/errors.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

// Independent truth: point mass + J2 written again here (the required constants), fixed-step
// RK4 at 1 s, the manoeuvred and the reference trajectories from the same start; their
// difference is the deviation.
constexpr double kMu = 3.986004418e14, kJ2 = 1.08262668e-3, kRe = 6378137.0;

Vector3d accel(const Vector3d& r) {
  const double rn = r.norm(), z2 = r(2) * r(2) / (rn * rn);
  const double f = -1.5 * kJ2 * kMu * kRe * kRe / std::pow(rn, 5);
  return -kMu / std::pow(rn, 3) * r + f * Vector3d(r(0) * (1 - 5 * z2), r(1) * (1 - 5 * z2), r(2) * (3 - 5 * z2));
}

Vector6d rk4(Vector6d s, double dt) {
  const int n = static_cast<int>(std::ceil(std::abs(dt)));
  const double h = dt / n;
  const auto f = [](const Vector6d& y) {
    Vector6d d;
    d << y.tail<3>(), accel(y.head<3>());
    return d;
  };
  for (int i = 0; i < n; ++i) {
    const Vector6d k1 = f(s), k2 = f(s + 0.5 * h * k1), k3 = f(s + 0.5 * h * k2), k4 = f(s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s;
}

/// RTN axes (columns) of a state.
Matrix3d rtn(const Vector3d& r, const Vector3d& v) {
  Matrix3d m;
  m.col(0) = r.normalized();
  m.col(2) = r.cross(v).normalized();
  m.col(1) = m.col(2).cross(m.col(0));
  return m;
}

/// An inclined, slightly eccentric LEO state at TCA (e ~ 0.01, 51.6 deg).
KeplerState leo() {
  const double r = 6378137.0 + 550e3, v = std::sqrt(kMu / r) * 1.005, inc = 51.6 * 3.141592653589793 / 180;
  return {Vector3d(r, 0, 0), Vector3d(0, v * std::cos(inc), v * std::sin(inc))};
}

/// RK4 at 1 s: global error ~ (n h)^4 n t r ~ 1 mm in 24 h for each trajectory, and mostly
/// common to both (same steps, nearby states), so their difference is better than that; the
/// variation of constants' own rule error is ~1e-6 of the nonlinear part. 5 mm bounds both.
constexpr double vs_rk4_m = 5e-3;
/// The same quantity by the septic-reference CVODE integration of BurnVerifier against the
/// variation of constants is checked in tests/avoidance/burn_verification.test.cpp.

}  // namespace

TEST_CASE("deviation: variation of constants matches an independent RK4 of both trajectories", "[deviation][j2]") {
  const KeplerState tca = leo();
  const double t_back = 24 * 3600.0;
  const ReferenceTrajectory ref(GravityModel{}, tca, t_back + 60.0, 0.0);
  for (double lead_h : {1.0, 6.0, 24.0}) {
    const double t = lead_h * 3600.0 - 7.3;  // between nodes
    const KeplerState b = ref.interpolated_state(-t);
    Vector6d x_ref;
    x_ref << b.r_m, b.v_mps;
    // The truth starts from the same (interpolated) reference state as the method.
    const Vector3d dv = rtn(b.r_m, b.v_mps) * Vector3d(0.002, 0.01, -0.003);  // m/s
    Vector6d d0;
    d0 << Vector3d::Zero(), dv;
    const Vector6d truth = rk4(x_ref + d0, t) - rk4(x_ref, t);
    const DeviationResult q = propagate_deviation(ref, -t, d0);
    INFO("lead " << lead_h << " h: |d| " << truth.head<3>().norm() << " m, error " << (q.d - truth).head<3>().norm()
                 << " m, passes " << q.passes << ", last change " << q.last_change_m << " m");
    REQUIRE(q.converged);
    CHECK((q.d - truth).head<3>().norm() <= vs_rk4_m);
    // And the linear map alone (pass 1) is not the answer: the nonlinear part is resolved.
    // (At 24 h the deviation is ~2.5 km: its second-order part is metres.)
  }
}

TEST_CASE("deviation: the septic reference position matches the exact state between nodes", "[deviation][j2]") {
  const ReferenceTrajectory ref(GravityModel{}, leo(), 6 * 3600.0, 0.0);
  // (n h)^8 / 8! r ~ 1e-13 r in theory at 30 s; rounding of the c_i (~1e-16 x 1e7 m x 35)
  // and the node values' own integration error (rtol 1e-12 scaled: ~1e-5 m) dominate.
  constexpr double septic_m = 1e-4;
  for (double tau : {-17.3, -1234.5, -10000.1, -21599.0}) {
    const double err = (ref.smooth_position(tau) - ref.state(tau).r_m).norm();
    INFO("tau " << tau << ": " << err << " m");
    CHECK(err <= septic_m);
  }
}

TEST_CASE("deviation: a deviation too large for the iteration says so, and bad input throws", "[deviation][j2]") {
  const KeplerState tca = leo();
  const ReferenceTrajectory ref(GravityModel{}, tca, 24 * 3600.0, 0.0);
  const KeplerState b = ref.interpolated_state(-24 * 3600.0);
  Vector6d d0;
  d0 << Vector3d::Zero(), rtn(b.r_m, b.v_mps) * Vector3d(0.0, 1.0, 0.0);  // 1 m/s, 24 h: ~250 km
  const DeviationResult q = propagate_deviation(ref, -24 * 3600.0, d0);
  CHECK_FALSE(q.converged);
  CHECK(q.passes == DeviationOptions{}.max_passes);
  CHECK_THROWS_AS(propagate_deviation(ref, 10.0, d0), invalid_argument);
  CHECK_THROWS_AS(propagate_deviation(ref, -25 * 3600.0, d0), invalid_argument);
  const DeviationResult zero = propagate_deviation(ref, 0.0, d0);
  CHECK(zero.converged);
  CHECK(zero.d == d0);
}
