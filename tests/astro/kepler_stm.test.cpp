#include "cavoid/astro/kepler_stm.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/astro/conic.hpp"
#include "cavoid/astro/symplectic_inverse.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

const double mu = constants::wgs84_earth_mu_m3ps2;

/// The state at periapsis of an orbit of semi-major axis a, eccentricity e, inclined by inc,
/// then rotated to true anomaly f (so that every test is away from a special direction).
KeplerState orbit_state(double a, double e, double inc, double f) {
  const double p = a * (1.0 - e * e), r = p / (1.0 + e * std::cos(f));
  const double h = std::sqrt(mu * p);
  const Vector3d rp(r * std::cos(f), r * std::sin(f), 0.0);
  const Vector3d vp(-mu / h * std::sin(f), mu / h * (e + std::cos(f)), 0.0);
  const Eigen::AngleAxisd rot(inc, Vector3d(1, 0.3, 0).normalized());
  return {rot * rp, rot * vp};
}

/// The propagation agrees with conic.hpp's (true anomaly and Kepler's equation, an
/// independent route): both solve to ulps of the anomaly, and positions reach 1e7 m after
/// 1e5 s of along-track growth, so 1e-10 relative of |r| covers the two roundings.
constexpr double conic_agreement_rel = 1e-10;

/// Central differences with step h on a map whose third derivative is of order 1/r^2 per
/// unit (m, m/s scaled): truncation ~ h^2 |Phi| 1e-7 and rounding ~ eps |x| / h; h = 1 m
/// (1e-3 m/s) in position (velocity) makes both below 1e-6 of |Phi| over 10 orbits.
constexpr double finite_difference_rel = 2e-6;

/// Products of transition matrices whose entries grow like 3 n t ~ 200 over the spans here:
/// rounding of the Kepler solve (ulps of chi) amplified by that growth.
constexpr double composition_rel = 1e-10;

Matrix6d symplectic_j() {
  Matrix6d j = Matrix6d::Zero();
  j.topRightCorner<3, 3>() = Matrix3d::Identity();
  j.bottomLeftCorner<3, 3>() = -Matrix3d::Identity();
  return j;
}

}  // namespace

TEST_CASE("Kepler STM: the universal-variable state matches the conic propagation", "[kepler][stm]") {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> ecc(0.0, 0.8), anomaly(-3.1, 3.1), span(-1e5, 1e5);
  for (int i = 0; i < 200; ++i) {
    const double e = ecc(rng), a = (6600e3 + 400e3 * e) / (1.0 - e);  // periapsis above the surface
    const KeplerState s = orbit_state(a, e, 0.9, anomaly(rng));
    const double dt = span(rng);
    const KeplerState x = kepler_propagate(s, mu, dt);
    const KeplerState y = propagate_conic(s, mu, dt);
    INFO("e = " << e << ", dt = " << dt << ": " << x.r_m.transpose() << " vs " << y.r_m.transpose());
    CHECK((x.r_m - y.r_m).norm() <= conic_agreement_rel * y.r_m.norm());
    CHECK((x.v_mps - y.v_mps).norm() <= conic_agreement_rel * y.v_mps.norm());
    const KeplerStm k = kepler_stm(s, mu, dt);
    CHECK((k.state.r_m - x.r_m).norm() <= conic_agreement_rel * y.r_m.norm());
  }
}

TEST_CASE("Kepler STM: Phi matches central differences of the nonlinear propagation", "[kepler][stm]") {
  std::mt19937 rng(21);
  // e >= 0.01: the reference differences go through conic.hpp's true anomaly, which loses
  // digits as e -> 0 (the periapsis direction becomes undefined); e = 0 is covered by the CW
  // limit of the model test.
  std::uniform_real_distribution<double> ecc(0.01, 0.75), anomaly(-3.1, 3.1), span(-6e4, 6e4);
  for (int i = 0; i < 40; ++i) {
    const double e = ecc(rng), a = (6700e3 + 500e3 * e) / (1.0 - e);
    const KeplerState s = orbit_state(a, e, 1.2, anomaly(rng));
    const double dt = span(rng);
    const Matrix6d phi = kepler_stm(s, mu, dt).phi;
    Matrix6d fd;
    for (int j = 0; j < 6; ++j) {
      const double h = j < 3 ? 1.0 : 1e-3;
      KeplerState p = s, m = s;
      if (j < 3) {
        p.r_m(j) += h, m.r_m(j) -= h;
      } else {
        p.v_mps(j - 3) += h, m.v_mps(j - 3) -= h;
      }
      const KeplerState xp = propagate_conic(p, mu, dt), xm = propagate_conic(m, mu, dt);
      fd.col(j).head<3>() = (xp.r_m - xm.r_m) / (2 * h);
      fd.col(j).tail<3>() = (xp.v_mps - xm.v_mps) / (2 * h);
    }
    // Compare block by block, each on its own scale (position per m/s is ~t, velocity per m ~1/t).
    for (int bi = 0; bi < 2; ++bi)
      for (int bj = 0; bj < 2; ++bj) {
        const Matrix3d x = phi.block<3, 3>(3 * bi, 3 * bj), y = fd.block<3, 3>(3 * bi, 3 * bj);
        INFO("e = " << e << ", dt = " << dt << ", block " << bi << bj << "\n" << x << "\nvs\n" << y);
        CHECK((x - y).norm() <= finite_difference_rel * y.norm() + 1e-12);
      }
  }
}

TEST_CASE("Kepler STM: composition Phi(t2,t0) = Phi(t2,t1) Phi(t1,t0) and symplecticity", "[kepler][stm]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> ecc(0.0, 0.9), anomaly(-3.1, 3.1), span(-5e4, 5e4);
  const Matrix6d j = symplectic_j();
  for (int i = 0; i < 100; ++i) {
    const double e = ecc(rng), a = (6700e3 + 500e3 * e) / (1.0 - e);
    const KeplerState s = orbit_state(a, e, 0.4, anomaly(rng));
    const double dt1 = span(rng), dt2 = span(rng);
    const KeplerStm k1 = kepler_stm(s, mu, dt1);
    const KeplerStm k2 = kepler_stm(k1.state, mu, dt2);
    const KeplerStm k12 = kepler_stm(s, mu, dt1 + dt2);
    const Matrix6d product = k2.phi * k1.phi;
    INFO("e = " << e << ", dt1 = " << dt1 << ", dt2 = " << dt2);
    CHECK((product - k12.phi).norm() <= composition_rel * k2.phi.norm() * k1.phi.norm());
    const Matrix6d sym = k12.phi.transpose() * j * k12.phi - j;
    CHECK(sym.norm() <= composition_rel * k12.phi.squaredNorm());
  }
}

TEST_CASE("symplectic_inverse of a Kepler STM equals its LU inverse", "[kepler][stm]") {
  // Independent route: Eigen's partial-pivot LU inverse. Both are accurate to rounding times
  // the growth of Phi's entries, as in the composition test.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ecc(0.0, 0.9), anomaly(-3.1, 3.1), span(-5e4, 5e4);
  for (int i = 0; i < 50; ++i) {
    const double e = ecc(rng), a = (6700e3 + 500e3 * e) / (1.0 - e);
    const Matrix6d phi = kepler_stm(orbit_state(a, e, 0.4, anomaly(rng)), mu, span(rng)).phi;
    const Matrix6d inv = symplectic_inverse(phi);
    INFO("e = " << e);
    CHECK((inv - phi.inverse()).norm() <= composition_rel * phi.squaredNorm() * phi.norm());
    CHECK((inv * phi - Matrix6d::Identity()).norm() <= composition_rel * phi.squaredNorm());
  }
}

TEST_CASE("Kepler STM: zero time is the identity; unbound orbits are refused", "[kepler][stm]") {
  const KeplerState s = orbit_state(7000e3, 0.1, 0.5, 1.0);
  CHECK(kepler_stm(s, mu, 0.0).phi == Matrix6d::Identity());
  KeplerState escape = s;
  escape.v_mps *= std::sqrt(2.0) * 1.2;  // beyond escape speed somewhere on this orbit
  escape.v_mps = escape.v_mps.normalized() * std::sqrt(2.0 * mu / escape.r_m.norm()) * 1.01;
  CHECK_THROWS_AS(kepler_stm(escape, mu, 100.0), invalid_argument);
  CHECK_THROWS_AS(kepler_stm(s, -mu, 100.0), invalid_argument);
}
