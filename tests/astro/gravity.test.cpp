#include "cavoid/astro/gravity.hpp"

#include <catch2/catch.hpp>

#include "cavoid/astro/kepler_stm.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {

const GravityModel earth{};

KeplerState leo_state(double a, double e, double inc) {
  const double mu = earth.mu_m3ps2, p = a * (1.0 - e * e), r = p / (1.0 + e);
  const double h = std::sqrt(mu * p);
  const Eigen::AngleAxisd rot(inc, Vector3d(1, 0, 0));
  return {rot * Vector3d(r, 0, 0), rot * Vector3d(0, h / r, 0)};
}

/// Independent integrator: classical fixed-step RK4 written here, on the J2 acceleration
/// typed again from Vallado Eq. 8-30 (not cavoid's function).
Vector3d j2_acceleration_here(const Vector3d& r) {
  const double mu = 3.986004418e14, j2 = 1.08262668e-3, re = 6378137.0;
  const double rn = r.norm(), z2 = r(2) * r(2) / (rn * rn), f = -1.5 * j2 * mu * re * re / std::pow(rn, 5);
  return -mu * r / std::pow(rn, 3) + f * Vector3d(r(0) * (1 - 5 * z2), r(1) * (1 - 5 * z2), r(2) * (3 - 5 * z2));
}

KeplerState rk4(KeplerState s, double dt, int steps) {
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const Vector3d k1r = s.v_mps, k1v = j2_acceleration_here(s.r_m);
    const Vector3d k2r = s.v_mps + 0.5 * h * k1v, k2v = j2_acceleration_here(s.r_m + 0.5 * h * k1r);
    const Vector3d k3r = s.v_mps + 0.5 * h * k2v, k3v = j2_acceleration_here(s.r_m + 0.5 * h * k2r);
    const Vector3d k4r = s.v_mps + h * k3v, k4v = j2_acceleration_here(s.r_m + h * k3r);
    s.r_m += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    s.v_mps += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return s;
}

/// RK4 with 1 s steps over 3 orbits: its global error is ~1e-5 m (halving the step moves it
/// by 8e-6 m). CVODE at rtol 1e-12 (local, scaled units) accumulates 1.8e-2 m over those 3
/// orbits of the e = 0.3 case (2e-9 of |r|; 5e-4 m at rtol 1e-13): 3 cm.
constexpr double rk4_agreement_m = 3e-2;

/// The gradient against central differences of the acceleration with a 1 m step: truncation
/// |a'''| h^2 / 6 ~ 3 mu / r^5 ~ 1e-19, rounding eps |a| / h ~ 2e-15 of an entry ~ 1e-6 1/s^2.
constexpr double gradient_fd_rel = 1e-7;

/// The interpolated trajectory with J2 = 0 against the closed form: cubic Hermite between
/// 30 s nodes, (n h)^4 / 384 = 2.4e-9 of |r| at 7200 km, plus CVODE's ~2e-9 per 3 orbits
/// (above): 1e-8 of |r| over a day. Phi: the same relative error on the Hermite interpolant
/// of entries growing to ~3 n t ~ 300: 1e-6 of (1 + |Phi|).
constexpr double kepler_limit_rel = 1e-8;
constexpr double kepler_limit_phi_rel = 1e-6;

}  // namespace

TEST_CASE("gravity: the J2 gradient matches central differences of the acceleration", "[gravity][j2]") {
  for (const Vector3d& r : {Vector3d(7000e3, 100e3, 0), Vector3d(3000e3, -4000e3, 5000e3), Vector3d(0, 0, 7100e3)}) {
    Matrix3d fd;
    for (int j = 0; j < 3; ++j) {
      Vector3d p = r, m = r;
      p(j) += 1.0, m(j) -= 1.0;
      fd.col(j) = (gravity_acceleration(earth, p) - gravity_acceleration(earth, m)) / 2.0;
    }
    const Matrix3d g = gravity_gradient(earth, r);
    INFO(g << "\nvs\n" << fd);
    CHECK((g - fd).norm() <= gradient_fd_rel * fd.norm());
    CHECK((g - g.transpose()).norm() <= 1e-12 * g.norm());
    CHECK((gravity_acceleration(earth, r) - j2_acceleration_here(r)).norm() <= 1e-14 * j2_acceleration_here(r).norm());
  }
}

TEST_CASE("gravity: CVODE propagation with J2 matches an independent RK4", "[gravity][j2]") {
  for (double e : {0.001, 0.3}) {
    const KeplerState s = leo_state(7000e3 / (1 - e) * (1 - 0.001), e, 1.7);
    const double t = 3 * 2 * constants::pi * std::sqrt(std::pow(7000e3 / (1 - e), 3) / earth.mu_m3ps2);
    const KeplerState x = propagate_gravity(earth, s, -t), y = rk4(s, -t, static_cast<int>(t));
    INFO("e = " << e << ": " << x.r_m.transpose() << " vs " << y.r_m.transpose());
    CHECK((x.r_m - y.r_m).norm() <= rk4_agreement_m);
    // And J2 matters at that scale (the test could not pass with J2 left out).
    CHECK((propagate_gravity(GravityModel::two_body(), s, -t).r_m - y.r_m).norm() > 1e3);
  }
}

TEST_CASE("gravity: with J2 = 0 the integrated trajectory and STM are Kepler's", "[gravity][j2]") {
  const GravityModel kepler = GravityModel::two_body();
  const KeplerState s = leo_state(7200e3, 0.05, 0.9);
  const ReferenceTrajectory ref(kepler, s, 86400.0, 3600.0);
  for (double tau : {-86400.0, -43230.0, -600.0, -17.0, 0.0, 1234.5, 3600.0}) {
    Matrix6d phi;
    const KeplerState x = ref.interpolated_state(tau, &phi);
    const KeplerStm k = kepler_stm(s, kepler.mu_m3ps2, tau);
    INFO("tau = " << tau);
    CHECK((x.r_m - k.state.r_m).norm() <= kepler_limit_rel * s.r_m.norm());
    CHECK((phi - k.phi).norm() <= kepler_limit_phi_rel * (1.0 + k.phi.norm()));
    CHECK((ref.state(tau).r_m - k.state.r_m).norm() <= kepler_limit_rel * s.r_m.norm());
  }
}
