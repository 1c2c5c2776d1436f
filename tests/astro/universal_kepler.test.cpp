// Universal-variable Kepler propagation and equinoctial elements against the conic solution
// (astro/conic.hpp: anomalies and Kepler's equation, an independent formulation).
#include "cavoid/astro/universal_kepler.hpp"

#include <catch2/catch.hpp>

#include "cavoid/astro/conic.hpp"
#include "cavoid/astro/equinoctial_state.hpp"
#include "cavoid/core/constants.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
constexpr double mu = constants::wgs84_earth_mu_m3ps2;
/// Two different Kepler solvers (anomaly Newton vs universal-variable Newton), each to ~1e-13
/// in its anomaly, over up to a period: positions agree to 1e-9 relative of |r|.
constexpr double propagation_rel = 1e-9;
/// Velocities: the same solves; v depends on the anomaly through fdot, gdot, one order more
/// sensitive near periapsis: 1e-8 relative.
constexpr double velocity_rel = 1e-8;
/// Elements -> state -> elements: a Kepler solve and the frame products, to rounding.
constexpr double round_trip_rel = 1e-10;

/// The conic's state dt after the state s.
KeplerState conic_after(const KeplerState& s, double dt) {
  const Conic k = conic_from_state(s, mu);
  const double f0 = true_anomaly(k, s.r_m);
  const double f = true_anomaly_at_time(k, time_from_periapsis_s(k, f0) + dt);
  return state_at_true_anomaly(k, f);
}
}  // namespace

TEST_CASE("UniversalKepler matches the conic's Kepler solution", "[astro][kepler]") {
  const std::vector<KeplerState> states = {
      {Vector3d(7000e3, 0, 0), Vector3d(0, 7546.05, 0)},               // near-circular LEO
      {Vector3d(6778e3, 1000e3, 200e3), Vector3d(-1200, 8500, 1500)},  // eccentric
      {Vector3d(7000e3, 0, 0), Vector3d(0, 11500, 2000)},              // hyperbolic
      {Vector3d(153.4e3, 41874e3, 0), Vector3d(3066.9, -11.4, 0)},     // GEO-like (Alfano case 1)
  };
  for (const auto& s : states) {
    UniversalKepler k(s.r_m, s.v_mps, mu);
    for (double dt : {1.0, 60.0, -90.0, 1500.0, -2500.0, 4000.0}) {
      Vector3d r = Vector3d::Zero(), v = Vector3d::Zero();
      REQUIRE(k.state_at(dt, r, v));
      const KeplerState expect = conic_after(s, dt);
      INFO("r0 = " << s.r_m.transpose() << ", dt = " << dt << ": " << r.transpose() << " vs "
                   << expect.r_m.transpose());
      CHECK((r - expect.r_m).norm() <= propagation_rel * expect.r_m.norm());
      CHECK((v - expect.v_mps).norm() <= velocity_rel * expect.v_mps.norm());
    }
  }
}

TEST_CASE("Equinoctial elements round-trip for prograde and retrograde orbits", "[astro][equinoctial]") {
  const std::vector<KeplerState> states = {
      {Vector3d(6778e3, 1000e3, 200e3), Vector3d(-1200, 7500, 1500)},
      {Vector3d(7000e3, 0, 0), Vector3d(0, -7000, 1000)},           // retrograde (h_z < 0)
      {Vector3d(153.4e3, 41874e3, 0), Vector3d(3066.9, -11.4, 0)},  // equatorial retrograde
  };
  for (const auto& s : states) {
    const double fr = s.r_m.cross(s.v_mps).z() >= 0.0 ? 1.0 : -1.0;
    const Vector6d el = equinoctial_from_cartesian(s.r_m, s.v_mps, mu, fr);
    Vector3d r = Vector3d::Zero(), v = Vector3d::Zero();
    REQUIRE(cartesian_from_equinoctial(el, mu, fr, r, v));
    INFO("elements " << el.transpose());
    CHECK((r - s.r_m).norm() <= round_trip_rel * s.r_m.norm());
    CHECK((v - s.v_mps).norm() <= round_trip_rel * s.v_mps.norm());
    // a is the conic's semi-major axis.
    CHECK(test::close(el(0), conic_from_state(s, mu).a_m, round_trip_rel));
  }
}
