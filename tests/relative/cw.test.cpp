#include "cavoid/relative/cw.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
const double n_leo = memo_orbit_from_altitude(800e3).mean_motion_radps();
const double n_geo = memo_orbit_from_altitude(35786e3).mean_motion_radps();

double rel_matrix_error(const Matrix6d& a, const Matrix6d& b) { return (a - b).norm() / std::max(a.norm(), b.norm()); }

/// Memo Eq. (1) as printed, with t the elapsed time and omega the mean motion.
Vector6d memo_eq1(const Vector6d& s0, double w, double t) {
  const double x0 = s0(0), y0 = s0(1), z0 = s0(2), xd = s0(3), yd = s0(4), zd = s0(5);
  const double S = std::sin(w * t), C = std::cos(w * t);
  Vector6d s;
  s(0) = xd / w * S - (3 * x0 + 2 * yd / w) * C + (4 * x0 + 2 * yd / w);
  s(1) = (6 * x0 + 4 * yd / w) * S + 2 * xd / w * C - (6 * w * x0 + 3 * yd) * t + (y0 - 2 * xd / w);
  s(2) = z0 * C + zd / w * S;
  s(3) = xd * C + (3 * w * x0 + 2 * yd) * S;
  s(4) = (6 * w * x0 + 4 * yd) * C - 2 * xd * S - (6 * w * x0 + 3 * yd);
  s(5) = -z0 * w * S + zd * C;
  return s;
}
}  // namespace

TEST_CASE("Phi(0) is the identity", "[cw]") { CHECK(cw_stm(n_leo, 0.0) == Matrix6d::Identity()); }

TEST_CASE("Phi(a + b) = Phi(a) Phi(b) and Phi(-t) = Phi(t)^-1", "[cw][property]") {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> time(-3 * 86400.0, 3 * 86400.0);
  for (double n : {n_leo, n_geo}) {
    for (int i = 0; i < 200; ++i) {
      const double a = time(rng), b = time(rng);
      const Matrix6d phi_a = cw_stm(n, a), phi_b = cw_stm(n, b);
      // Rounding bound of a 6x6 product: a few eps |A| |B| (entries grow like 6 n t).
      const double group = (cw_stm(n, a + b) - phi_a * phi_b).norm();
      const double inverse = (cw_stm(n, -a) * phi_a - Matrix6d::Identity()).norm();
      INFO("n = " << n << ", a = " << a << ", b = " << b << ": group error " << group << ", inverse error " << inverse);
      CHECK(group <= test::product_rounding * phi_a.norm() * phi_b.norm());
      CHECK(inverse <= test::product_rounding * cw_stm(n, -a).norm() * phi_a.norm());
    }
  }
}

TEST_CASE("the velocity blocks are the time derivatives of the position blocks", "[cw]") {
  // Central differences, h = 1e-3 / n: truncation ~ (n h)^2 / 6 ~ 2e-7, rounding ~ 1e-13 / 1e-3.
  const double tolerance = 1e-6;
  for (double n : {n_leo, n_geo}) {
    for (double t : {0.0, 100.0, 5000.0, 86400.0}) {
      const double h = 1e-3 / n;
      const Matrix3d d_rr = (cw_phi_rr(n, t + h) - cw_phi_rr(n, t - h)) / (2 * h);
      const Matrix3d d_rv = (cw_phi_rv(n, t + h) - cw_phi_rv(n, t - h)) / (2 * h);
      CHECK((d_rr - cw_phi_vr(n, t)).norm() <= tolerance * n);
      CHECK((d_rv - cw_phi_vv(n, t)).norm() <= tolerance);
    }
  }
}

TEST_CASE("cw_propagate agrees with the memo's Eq. (1) as printed", "[cw]") {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> pos(-1000.0, 1000.0), vel(-1.0, 1.0), time(0.0, 3 * 86400.0);
  for (int i = 0; i < 100; ++i) {
    Vector6d s0;
    s0 << pos(rng), pos(rng), pos(rng), vel(rng), vel(rng), vel(rng);
    const double t = time(rng);
    const Vector6d ours = cw_propagate(s0, n_leo, t);
    const Vector6d memo = memo_eq1(s0, n_leo, t);
    CHECK((ours - memo).norm() <= test::identity_rel * n_leo * t * memo.norm());
  }
}

TEST_CASE("the kernels are templates: long double agrees with double", "[cw]") {
  const Matrix6<long double> q = cw_stm<long double>(n_leo, 12345.0L);
  const Matrix6d d = cw_stm(n_leo, 12345.0);
  CHECK(rel_matrix_error(q.cast<double>(), d) <= test::identity_rel);
}

TEST_CASE("CVODE integration of the CW equations agrees with the STM to 1e-9", "[cw][cvode]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-10e3, 10e3), vel(-1.0, 1.0);
  for (double n : {n_leo, n_geo}) {
    const double period = 2 * constants::pi / n;
    for (int i = 0; i < 5; ++i) {
      Vector6d s0;
      s0 << pos(rng), pos(rng), pos(rng), vel(rng), vel(rng), vel(rng);
      // Absolute tolerance per component scaled to the state: positions ~1e4 m, speeds ~1 m/s.
      CvodeOptions options;
      options.relative_tolerance = 1e-13;
      options.absolute_tolerance = 1e-13;
      CvodeIntegrator integrator([n](double, const Eigen::Ref<const Eigen::VectorXd>& y,
                                     Eigen::Ref<Eigen::VectorXd> ydot) { ydot = cw_derivative<double>(y, n); },
                                 s0, 0.0, options);
      for (double orbits : {0.25, 1.0, 3.0}) {
        const double t = orbits * period;
        integrator.advance_to(t);
        const Vector6d expected = cw_propagate(s0, n, t);
        const Vector6d got = integrator.state();
        const double err_r = (got.head<3>() - expected.head<3>()).norm() / expected.head<3>().norm();
        const double err_v = (got.tail<3>() - expected.tail<3>()).norm() / expected.tail<3>().norm();
        INFO("n = " << n << ", t = " << t << " s, relative error position " << err_r << ", velocity " << err_v);
        CHECK(err_r <= test::cvode_vs_stm_rel);
        CHECK(err_v <= test::cvode_vs_stm_rel);
      }
    }
  }
}
