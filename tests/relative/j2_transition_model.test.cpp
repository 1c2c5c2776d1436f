#include "cavoid/relative/j2_transition_model.hpp"

#include <catch2/catch.hpp>

#include "cavoid/relative/kepler_transition_model.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

const GravityModel earth{};

KeplerState orbit_state(double a, double e, double inc, double f) {
  const double mu = earth.mu_m3ps2, p = a * (1.0 - e * e), r = p / (1.0 + e * std::cos(f));
  const double h = std::sqrt(mu * p);
  const Vector3d rp(r * std::cos(f), r * std::sin(f), 0.0);
  const Vector3d vp(-mu / h * std::sin(f), mu / h * (e + std::cos(f)), 0.0);
  const Eigen::AngleAxisd rot(inc, Vector3d(0.2, 1, 0.1).normalized());
  return {rot * rp, rot * vp};
}

/// Central difference of +-1 cm/s impulses (second order cancels, as in the Kepler test),
/// each propagated by CVODE at rtol 1e-12: the integration noise of two 3-day propagations,
/// ~1e-9 |r| ~ 1 cm, against displacements of ~1e3 m: 1e-5.
constexpr double impulse_mps = 1e-2;
constexpr double linearisation_rel = 1e-5;

/// J2 = 0 against the closed form: Hermite interpolation of Phi between 30 s nodes, ~(n h)^4
/// / 384 ~ 2.4e-9 relative of entries up to 3 n t, plus CVODE's drift: 1e-6 of 1 + |B|.
constexpr double kepler_limit_rel = 1e-6;

/// dB/dt against a central difference of B (1 s step): truncation ~ (n h)^2 / 6 ~ 2e-7, plus
/// the Hermite interpolant's derivative error ~ (n h)^3 / 24 ~ 1.3e-6 between 30 s nodes.
constexpr double rate_fd_rel = 1e-5;

/// CVODE noise of the two 3-day propagations that are differenced: ~2e-9 of |r| and |v| per
/// 3 orbits (tests/astro/gravity.test.cpp), times ~15 for 45 orbits: 0.2 m and 2e-4 m/s.
constexpr double propagation_noise_m = 0.2, propagation_noise_mps = 2e-4;

}  // namespace

TEST_CASE("J2 model: with J2 = 0 it is the Kepler model", "[j2][model]") {
  const KeplerState tca = orbit_state(7100e3, 0.1, 1.0, 0.4);
  const J2TransitionModel j2(GravityModel::two_body(), tca, 3 * 86400.0);
  const KeplerTransitionModel kepler(tca, earth.mu_m3ps2);
  for (double t : {0.0, 60.0, 1830.0, 86400.0, 2.5 * 86400.0 + 17.0}) {
    const ImpulseMaps a = j2.maps(t), b = kepler.maps(t);
    INFO("t = " << t << "\n" << a.position << "\nvs\n" << b.position);
    CHECK((a.position - b.position).norm() <= kepler_limit_rel * (1.0 + b.position.norm()));
    CHECK((a.velocity - b.velocity).norm() <= kepler_limit_rel * (1.0 + b.velocity.norm()));
    CHECK((a.position_rate - b.position_rate).norm() <= rate_fd_rel * (1.0 + b.position_rate.norm()));
  }
  CHECK_THROWS_AS(j2.maps(4 * 86400.0), invalid_argument);
}

TEST_CASE("J2 model: B and D match the nonlinear J2 propagation of an RTN impulse", "[j2][model]") {
  for (double e : {0.001, 0.05, 0.5}) {
    const KeplerState tca = orbit_state(6900e3 / (1 - e), e, 1.7, 2.0);
    const J2TransitionModel model(earth, tca, 3 * 86400.0);
    for (double t : {1800.0, 6 * 3600.0 + 20.0, 3 * 86400.0}) {
      const KeplerState burn = propagate_gravity(earth, tca, -t);
      const Matrix3d m_b = rtn_axes(burn.r_m, burn.v_mps), m_tca = rtn_axes(tca.r_m, tca.v_mps);
      const ImpulseMaps maps = model.maps(t);
      for (int axis = 0; axis < 3; ++axis) {
        const Vector3d dv = impulse_mps * Vector3d::Unit(axis);
        // Difference of two propagations of the same length (errors common to both cancel).
        const KeplerState plus = propagate_gravity(earth, {burn.r_m, burn.v_mps + m_b * dv}, t);
        const KeplerState minus = propagate_gravity(earth, {burn.r_m, burn.v_mps - m_b * dv}, t);
        const Vector3d dr = m_tca.transpose() * (plus.r_m - minus.r_m) / 2;
        const Vector3d dvt = m_tca.transpose() * (plus.v_mps - minus.v_mps) / 2;
        INFO("e = " << e << ", t = " << t << ", axis " << axis << ": " << dr.transpose() << " vs "
                    << (maps.position * dv).transpose());
        CHECK((dr - maps.position * dv).norm() <= linearisation_rel * dr.norm() + propagation_noise_m);
        CHECK((dvt - maps.velocity * dv).norm() <= linearisation_rel * dvt.norm() + propagation_noise_mps);
      }
      const Matrix3d fd = (model.position_from_impulse(t + 1) - model.position_from_impulse(t - 1)) / 2.0;
      CHECK((maps.position_rate - fd).norm() <= rate_fd_rel * fd.norm());
      // J2 moves the answer: the Kepler map differs by far more than the tolerance above.
      const KeplerTransitionModel kepler(tca, earth.mu_m3ps2);
      if (t > 86400.0) CHECK((kepler.position_from_impulse(t) - maps.position).norm() > 1e-3 * maps.position.norm());
    }
  }
}
