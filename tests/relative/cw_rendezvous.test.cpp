#include "cavoid/relative/cw_rendezvous.hpp"

#include <catch2/catch.hpp>
#include <nlopt.hpp>
#include <random>

#include "cavoid/impulsive/gavigan_cases.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
const double n_leo = memo_orbit_from_altitude(800e3).mean_motion_radps();
const double n_geo = memo_orbit_from_altitude(35786e3).mean_motion_radps();

/// Arrival state of the closed-form rendezvous, propagated by the STM, relative to the
/// start state's size |r| + |v|/n: rounding of the solve and of two STM products, amplified
/// by at most 1 / rcond (>= 1e-3 for the transfers drawn below, so ~1e-12).
constexpr double stm_arrival_rel = 1e-10;
/// First in-plane singular phase besides 2 pi k, 2 u_1 with tan u_1 = 3 u_1 / 4: 8.8387 rad
/// (1.4067 orbits; the fixed point of u = pi + atan(3u/4), iterated by hand to 5 digits of u,
/// 4.4194): half a unit of the last printed digit of 2 u.
constexpr double first_tan_root_phase_rad = 8.8387;
constexpr double hand_iteration_abs = 1e-4;
/// tan u - 3u/4 at the computed roots: rounding of tan near k pi + 1.3 (slope sec^2 ~ 12).
constexpr double tan_root_residual_abs = 1e-12;
/// At a computed singular phase the scaled determinant vanishes to rounding of its terms
/// (each ~ 3 theta <= 100 here).
constexpr double singular_det_abs = 1e-12;
/// NLopt L-BFGS on the squared, scaled arrival residual, from zero impulses: it stops when
/// the residual is ~1e-12 of the drift, so the impulses agree to about this.
constexpr double nlopt_vs_closed_form_rel = 1e-6;

Vector6d random_state(std::mt19937_64& rng, double n) {
  std::uniform_real_distribution<double> pos(-10e3, 10e3), vel(-1.0, 1.0);
  Vector6d x;
  // Speeds of the size n |r|, so that both halves of the state matter.
  x << pos(rng), pos(rng), pos(rng), vel(rng) * n * 1e4, vel(rng) * n * 1e4, vel(rng) * n * 1e4;
  return x;
}

Vector6d after_burns(double n, const Vector6d& x, const CwRendezvousImpulses<double>& imp, double transfer) {
  Vector6d y = x;
  y.tail<3>() += imp.dv_1_mps;
  y = cw_propagate(y, n, transfer);
  y.tail<3>() += imp.dv_2_mps;
  return y;
}

double size_m(double n, const Vector6d& x) { return x.head<3>().norm() + x.tail<3>().norm() / n; }
}  // namespace

TEST_CASE("the closed-form rendezvous arrives at the origin at rest", "[cw][rendezvous]") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> orbits(0.05, 5.0);
  int checked = 0;
  for (double n : {n_leo, n_geo}) {
    for (int i = 0; i < 200; ++i) {
      const Vector6d x = random_state(rng, n);
      const double transfer = orbits(rng) * 2 * constants::pi / n;
      const CwTransferConditioning c = cw_transfer_conditioning(n, transfer);
      if (c.in_plane_rcond < 1e-3 || c.out_of_plane_rcond < 1e-3) continue;
      const auto imp = cw_rendezvous(n, x, transfer);
      const Vector6d y = after_burns(n, x, imp, transfer);
      INFO("n = " << n << ", T = " << transfer << " s, arrival " << y.transpose());
      CHECK(size_m(n, y) <= stm_arrival_rel * size_m(n, x));
      ++checked;
    }
  }
  CHECK(checked > 300);
}

TEST_CASE("the singular transfer phases: whole orbits, tan(nT/2) = 3nT/8, and k pi out of plane",
          "[cw][rendezvous][errors]") {
  const auto phases = cw_singular_transfer_phases(6 * constants::pi);
  std::vector<double> in_plane, out_of_plane;
  for (const auto& p : phases) (p.plane == CwPlane::in_plane ? in_plane : out_of_plane).push_back(p.phase_rad);
  // In plane: 2 pi, 2 u_1, 4 pi, 2 u_2, 6 pi.
  REQUIRE(in_plane.size() == 5);
  CHECK(in_plane[0] == 2 * constants::pi);
  CHECK_THAT(in_plane[1], Catch::Matchers::WithinAbs(first_tan_root_phase_rad, hand_iteration_abs));
  CHECK(in_plane[2] == 4 * constants::pi);
  CHECK(in_plane[3] > 4 * constants::pi);
  CHECK(in_plane[3] < 5 * constants::pi);
  REQUIRE(out_of_plane.size() == 6);
  for (double theta : {in_plane[1], in_plane[3]})
    CHECK(std::abs(std::tan(theta / 2) - 0.375 * theta) <= tan_root_residual_abs);
  for (double theta : in_plane) {
    INFO("theta = " << theta);
    CHECK(std::abs(cw_in_plane_det_scaled(theta)) <= singular_det_abs);
    CHECK(std::abs(8 - 8 * std::cos(theta) - 3 * theta * std::sin(theta)) <= singular_det_abs);
  }
  // No in-plane singularity below one orbit: the scaled determinant keeps one sign there.
  for (double theta = 0.01; theta < 2 * constants::pi - 0.01; theta += 0.01) CHECK(cw_in_plane_det_scaled(theta) > 0);

  Vector6d x;
  x << 100, -500, 30, 0.01, -0.02, 0.003;
  for (const auto& p : phases) {
    INFO("singular phase " << p.phase_rad);
    CHECK_THROWS_AS(cw_rendezvous(n_leo, x, p.phase_rad / n_leo), cavoid::invalid_argument);
    CHECK_THROWS_WITH(cw_rendezvous(n_leo, x, p.phase_rad / n_leo), Catch::Matchers::Contains("singular"));
  }
  // An out-of-plane singular time is harmless for a state with no out-of-plane motion ...
  Vector6d planar = x;
  planar(2) = planar(5) = 0;
  const auto imp = cw_rendezvous(n_leo, planar, constants::pi / n_leo);
  CHECK(size_m(n_leo, after_burns(n_leo, planar, imp, constants::pi / n_leo)) <= stm_arrival_rel * size_m(n_leo, x));
  CHECK(imp.dv_1_mps(2) == 0.0);
  // ... and an in-plane one for a purely out-of-plane state, but not the converse.
  Vector6d cross = Vector6d::Zero();
  cross(2) = 100;
  CHECK_NOTHROW(cw_rendezvous(n_leo, cross, 2 * constants::pi / n_leo + 1.0));
  CHECK_NOTHROW(cw_rendezvous(n_leo, cross, first_tan_root_phase_rad / n_leo));
  CHECK_THROWS_WITH(cw_rendezvous(n_leo, cross, 3 * constants::pi / n_leo), Catch::Matchers::Contains("out-of-plane"));
  CHECK_THROWS_WITH(cw_rendezvous(n_leo, planar, 4 * constants::pi / n_leo), Catch::Matchers::Contains("in-plane"));
}

TEST_CASE("rendezvous input errors", "[cw][rendezvous][errors]") {
  const Vector6d x = Vector6d::Ones();
  CHECK_THROWS_AS(cw_rendezvous(n_leo, x, 0.0), cavoid::invalid_argument);
  CHECK_THROWS_AS(cw_rendezvous(n_leo, x, -10.0), cavoid::invalid_argument);
  CHECK_THROWS_AS(cw_rendezvous(0.0, x, 10.0), cavoid::invalid_argument);
  Vector6d bad = x;
  bad(4) = std::nan("");
  CHECK_THROWS_AS(cw_rendezvous(n_leo, bad, 100.0), cavoid::invalid_argument);
  CHECK_THROWS_AS(cw_singular_transfer_phases(-1.0), cavoid::invalid_argument);
}

namespace {
struct LeastSquares {
  double n, transfer, scale_m;
  Vector6d x;
};
/// |arrival|^2 in units of the start state's size, as a function of (dv_1, dv_2) in units
/// of scale_m * n, with its gradient (the arrival is affine in the impulses).
double arrival_residual(unsigned, const double* z, double* grad, void* data) {
  const auto* p = static_cast<const LeastSquares*>(data);
  const double v_unit = p->scale_m * p->n;
  Eigen::Matrix<double, 6, 6> jac;  // d arrival / d z, arrival scaled to [m / scale, (m/s) / (scale n)]
  const Matrix6d phi = cw_stm(p->n, p->transfer);
  jac.leftCols<3>() = phi.rightCols<3>() * v_unit;
  jac.rightCols<3>().setZero();
  jac.bottomRightCorner<3, 3>() = Matrix3d::Identity() * v_unit;
  Vector6d arrival = phi * p->x;
  Eigen::Map<const Vector6d> zz(z);
  arrival += jac * zz;
  Eigen::Matrix<double, 6, 1> scaled = arrival;
  scaled.head<3>() /= p->scale_m;
  scaled.tail<3>() /= v_unit;
  if (grad) {
    Eigen::Matrix<double, 6, 6> jac_scaled = jac;
    jac_scaled.topRows<3>() /= p->scale_m;
    jac_scaled.bottomRows<3>() /= v_unit;
    Eigen::Map<Vector6d> gradient(grad);
    gradient = 2.0 * jac_scaled.transpose() * scaled;
  }
  return scaled.squaredNorm();
}
}  // namespace

TEST_CASE("the closed-form rendezvous matches NLopt's least-squares solution of the same problem",
          "[cw][rendezvous][nlopt]") {
  std::mt19937_64 rng(2013);
  std::uniform_real_distribution<double> orbits(0.1, 3.0);
  for (double n : {n_leo, n_geo}) {
    for (int i = 0; i < 10; ++i) {
      const Vector6d x = random_state(rng, n);
      const double transfer = orbits(rng) * 2 * constants::pi / n;
      const CwTransferConditioning c = cw_transfer_conditioning(n, transfer);
      if (c.in_plane_rcond < 1e-2 || c.out_of_plane_rcond < 1e-2) continue;
      LeastSquares problem{n, transfer, size_m(n, x), x};
      nlopt::opt opt(nlopt::LD_LBFGS, 6);
      opt.set_min_objective(arrival_residual, &problem);
      opt.set_ftol_abs(1e-30);
      opt.set_xtol_rel(1e-14);
      opt.set_maxeval(5000);
      std::vector<double> z(6, 0.0);
      double f = 0;
      try {
        opt.optimize(z, f);
      } catch (const nlopt::roundoff_limited&) {
      }
      const auto imp = cw_rendezvous(n, x, transfer);
      const double v_unit = problem.scale_m * n;
      const Vector3d dv_1(z[0] * v_unit, z[1] * v_unit, z[2] * v_unit);
      const Vector3d dv_2(z[3] * v_unit, z[4] * v_unit, z[5] * v_unit);
      INFO("n = " << n << ", T = " << transfer << " s, residual " << f << "\nclosed " << imp.dv_1_mps.transpose()
                  << " | " << imp.dv_2_mps.transpose() << "\nnlopt  " << dv_1.transpose() << " | " << dv_2.transpose());
      CHECK((dv_1 - imp.dv_1_mps).norm() <= nlopt_vs_closed_form_rel * imp.dv_1_mps.norm());
      CHECK((dv_2 - imp.dv_2_mps).norm() <= nlopt_vs_closed_form_rel * imp.dv_2_mps.norm());
    }
  }
}
