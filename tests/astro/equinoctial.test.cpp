// Equinoctial elements: round trips, and the complex-step Jacobian of two-body motion against
// finite differences of the independent Kepler propagator of astro/conic.hpp.
#include "cavoid/astro/equinoctial.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/astro/conic.hpp"
#include "cavoid/core/constants.hpp"

using namespace cavoid;

namespace {

constexpr double mu = constants::wgs84_earth_mu_m3ps2;
/// Round trip Cartesian -> elements -> Cartesian: rounding of a few operations on 7e6 m.
constexpr double round_trip_rel = 1e-12;
/// Central differences of conic.hpp's propagation with steps ~1e-4 of each element's scale:
/// truncation ~ (1e-4)^2 relative, rounding ~ 1e-16 / 1e-4; 1e-6 of the column norm covers both.
constexpr double finite_difference_rel = 1e-6;

KeplerState conic_propagate(const Vector3d& r, const Vector3d& v, double t) {
  const Conic k = conic_from_state({r, v}, mu);
  const double f0 = true_anomaly(k, r);
  const double tp = time_from_periapsis_s(k, f0);
  return state_at_true_anomaly(k, true_anomaly_at_time(k, tp + t));
}

}  // namespace

TEST_CASE("equinoctial elements round-trip and propagate like Kepler's conic", "[astro][equinoctial]") {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    // LEO to GEO, e < 0.3, inclinations up to 170 deg (not retrograde-equatorial).
    const double a = 6.8e6 + u(rng) * 3.6e7, e = 0.3 * u(rng), inc = u(rng) * 170.0 * constants::pi / 180.0;
    const double raan = 2 * constants::pi * u(rng), argp = 2 * constants::pi * u(rng), nu = 2 * constants::pi * u(rng);
    const double p = a * (1 - e * e), r = p / (1 + e * std::cos(nu));
    const Vector3d rp(r * std::cos(nu), r * std::sin(nu), 0.0);
    const Vector3d vp(-std::sqrt(mu / p) * std::sin(nu), std::sqrt(mu / p) * (e + std::cos(nu)), 0.0);
    const Matrix3d rot = (Eigen::AngleAxisd(raan, Vector3d::UnitZ()) * Eigen::AngleAxisd(inc, Vector3d::UnitX()) *
                          Eigen::AngleAxisd(argp, Vector3d::UnitZ()))
                             .toRotationMatrix();
    const Vector3d r0 = rot * rp, v0 = rot * vp;
    const auto el = equinoctial_from_cartesian(r0, v0, mu);
    REQUIRE(el);
    const Vector6d back = cartesian_from_equinoctial<double>(*el, mu);
    INFO("trial " << trial << " a " << a << " e " << e << " i " << inc);
    CHECK((back.head<3>() - r0).norm() <= round_trip_rel * r0.norm());
    CHECK((back.tail<3>() - v0).norm() <= round_trip_rel * v0.norm());
    CHECK(std::abs((*el)(0) - std::sqrt(mu / (a * a * a))) <= round_trip_rel * (*el)(0));

    // Propagation and its Jacobian dX(t)/dE0 against conic.hpp.
    const double t = (u(rng) - 0.5) * 2.0 * constants::pi / (*el)(0);
    const EquinoctialPropagation prop = propagate_equinoctial(*el, t, mu);
    const KeplerState ref = conic_propagate(r0, v0, t);
    CHECK((prop.state.head<3>() - ref.r_m).norm() <= 1e-9 * ref.r_m.norm());
    CHECK((prop.state.tail<3>() - ref.v_mps).norm() <= 1e-9 * ref.v_mps.norm());
    // d(state at t)/dE0 by central differences through the conic propagator: perturb E0,
    // map to Cartesian at the epoch, propagate by conic.hpp.
    const Vector6d scale = (Vector6d() << (*el)(0), 1.0, 1.0, 1.0, 1.0, 1.0).finished();
    for (int k = 0; k < 6; ++k) {
      const double h = 1e-5 * scale(k);
      Vector6d ep = *el, em = *el;
      ep(k) += h;
      em(k) -= h;
      const Vector6d xp = cartesian_from_equinoctial<double>(ep, mu), xm = cartesian_from_equinoctial<double>(em, mu);
      const KeplerState sp = conic_propagate(xp.head<3>(), xp.tail<3>(), t);
      const KeplerState sm = conic_propagate(xm.head<3>(), xm.tail<3>(), t);
      Vector6d fd;
      fd << (sp.r_m - sm.r_m) / (2 * h), (sp.v_mps - sm.v_mps) / (2 * h);
      const Vector6d col = prop.jacobian.col(k);
      INFO("column " << k << ": complex step " << col.transpose() << " vs differences " << fd.transpose());
      CHECK((col.head<3>() - fd.head<3>()).norm() <= finite_difference_rel * col.head<3>().norm());
      CHECK((col.tail<3>() - fd.tail<3>()).norm() <= finite_difference_rel * col.tail<3>().norm());
    }
  }
}

TEST_CASE("equinoctial elements refuse unbound and retrograde-equatorial orbits", "[astro][equinoctial]") {
  const Vector3d r(7e6, 0, 0);
  CHECK_FALSE(equinoctial_from_cartesian(r, Vector3d(0, 12e3, 0), mu));    // hyperbolic
  CHECK_FALSE(equinoctial_from_cartesian(r, Vector3d(0, -7.5e3, 0), mu));  // i = 180 deg
  CHECK(equinoctial_from_cartesian(r, Vector3d(0, 7.5e3, 0), mu));
}
