#include "cavoid/relative/kepler_transition_model.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/astro/conic.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

const double mu = constants::wgs84_earth_mu_m3ps2;

KeplerState orbit_state(double a, double e, double inc, double f) {
  const double p = a * (1.0 - e * e), r = p / (1.0 + e * std::cos(f));
  const double h = std::sqrt(mu * p);
  const Vector3d rp(r * std::cos(f), r * std::sin(f), 0.0);
  const Vector3d vp(-mu / h * std::sin(f), mu / h * (e + std::cos(f)), 0.0);
  const Eigen::AngleAxisd rot(inc, Vector3d(0.2, 1, 0.1).normalized());
  return {rot * rp, rot * vp};
}

/// Central difference of +-1 mm/s impulses: the second-order term cancels; the third (largest
/// at the periapsis of the e = 0.7 orbits, where the velocity turns fastest: 1.4e-6 of the
/// velocity change seen at 1 cm/s) drops 100-fold; rounding of two 1e7 m positions differenced
/// to ~1e2 m is 1e-14: 1e-6 bounds both.
constexpr double impulse_mps = 1e-3;
constexpr double linearisation_rel = 1e-6;

/// dB/dt against a central difference of B with step 1 s: truncation n^2 h^2 / 6 ~ 2e-7 of
/// |dB/dt| in LEO, rounding eps |B| / h ~ 1e-11 |B|.
constexpr double rate_fd_rel = 1e-6;

/// e = 0: Kepler and CW are the same linearisation (of two-body motion about the circle), so
/// they agree to the rounding of entries up to 3 n t ~ 200: 1e-10 of the matrix norm.
constexpr double cw_limit_rel = 1e-10;

}  // namespace

TEST_CASE("Kepler model: B and D match the nonlinear propagation of an RTN impulse, any e < 1", "[kepler][model]") {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ecc(0.0, 0.75), anomaly(-3.1, 3.1), lead(60.0, 72 * 3600.0);
  for (int i = 0; i < 60; ++i) {
    const double e = ecc(rng), a = (6700e3 + 500e3 * e) / (1.0 - e);
    const KeplerState tca = orbit_state(a, e, 1.0, anomaly(rng));
    const KeplerTransitionModel model(tca, mu);
    const double t = std::min(lead(rng), 10.0 * 2 * constants::pi * model.time_scale_s());
    const KeplerState burn = propagate_conic(tca, mu, -t);
    const Matrix3d m_b = rtn_axes(burn.r_m, burn.v_mps), m_tca = rtn_axes(tca.r_m, tca.v_mps);
    const ImpulseMaps maps = model.maps(t);
    for (int axis = 0; axis < 3; ++axis) {
      const Vector3d dv = impulse_mps * Vector3d::Unit(axis);
      const KeplerState plus = propagate_conic({burn.r_m, burn.v_mps + m_b * dv}, mu, t);
      const KeplerState minus = propagate_conic({burn.r_m, burn.v_mps - m_b * dv}, mu, t);
      const Vector3d dr = m_tca.transpose() * (plus.r_m - minus.r_m) / 2.0;
      const Vector3d dvt = m_tca.transpose() * (plus.v_mps - minus.v_mps) / 2.0;
      INFO("e = " << e << ", t = " << t << " s, axis " << axis << ": dr " << dr.transpose() << " vs "
                  << (maps.position * dv).transpose());
      CHECK((dr - maps.position * dv).norm() <= linearisation_rel * std::max(dr.norm(), impulse_mps * t));
      CHECK((dvt - maps.velocity * dv).norm() <= linearisation_rel * std::max(dvt.norm(), impulse_mps));
    }
    const double h = 1.0;
    const Matrix3d fd = (model.position_from_impulse(t + h) - model.position_from_impulse(t - h)) / (2 * h);
    INFO("dB/dt\n" << maps.position_rate << "\nvs\n" << fd);
    CHECK((maps.position_rate - fd).norm() <= rate_fd_rel * fd.norm() + 1e-12);
  }
}

TEST_CASE("Kepler model: on a circular orbit it is CW", "[kepler][model]") {
  const double a = 6978137.0;
  const KeplerState tca = orbit_state(a, 0.0, 0.7, 0.3);
  const KeplerTransitionModel kepler(tca, mu);
  const CwTransitionModel cw(CircularOrbit{a, mu});
  for (double t : {0.0, 300.0, 5000.0, 86400.0, 3 * 86400.0}) {
    const ImpulseMaps k = kepler.maps(t);
    INFO("t = " << t << "\n" << k.position << "\nvs\n" << cw.position_from_impulse(t));
    CHECK((k.position - cw.position_from_impulse(t)).norm() <=
          cw_limit_rel * (1.0 + cw.position_from_impulse(t).norm()));
    CHECK((k.position_rate - cw.position_from_impulse_rate(t)).norm() <=
          cw_limit_rel * (1.0 + cw.position_from_impulse_rate(t).norm()));
    CHECK((k.velocity - cw.velocity_from_impulse(t)).norm() <=
          cw_limit_rel * (1.0 + cw.velocity_from_impulse(t).norm()));
  }
  // As e -> 0 the difference shrinks in proportion to e (the flight-path-angle terms).
  double previous = 0.0;
  for (double e : {1e-2, 1e-3, 1e-4}) {
    const KeplerTransitionModel k(orbit_state(a, e, 0.7, 0.3), mu);
    const double diff = (k.position_from_impulse(86400.0) - cw.position_from_impulse(86400.0)).norm();
    if (previous > 0.0) CHECK(diff < 0.2 * previous);
    previous = diff;
  }
}

TEST_CASE("Kepler model: hyperbolic and sub-surface orbits are refused with the value", "[kepler][model]") {
  const KeplerState leo = orbit_state(7000e3, 0.01, 0.5, 0.0);
  KeplerState fast = leo;
  fast.v_mps = fast.v_mps.normalized() * std::sqrt(2.0 * mu / fast.r_m.norm()) * 1.05;
  CHECK_THROWS_WITH(KeplerTransitionModel(fast, mu), Catch::Contains("eccentricity") && Catch::Contains("< 1"));
  const KeplerState low = orbit_state(6500e3, 0.05, 0.5, 3.1);  // periapsis 6175 km
  CHECK_THROWS_WITH(KeplerTransitionModel(low, mu), Catch::Contains("periapsis radius") && Catch::Contains("surface"));
  CHECK_NOTHROW(KeplerTransitionModel(leo, mu));
}
