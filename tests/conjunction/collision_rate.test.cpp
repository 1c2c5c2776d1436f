// Hall's collision rate against independent computations: a brute-force sphere-and-velocity
// quadrature of the flux (no closed form), the 2-D Pc for straight-line motion without
// velocity uncertainty, and a Monte Carlo of straight lines with velocity uncertainty.
#include "cavoid/conjunction/collision_rate.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/numerics/quadrature.hpp"

using namespace cavoid;

namespace {

constexpr double pi = constants::pi;

/// The flux R^2 \oint dOmega \int d^3v p(R r_hat, v) max(0, -v . r_hat) by brute force: a
/// midpoint grid in (cos theta, phi) and, at each point, a midpoint rule over +-12 sigma of
/// the conditional radial velocity (the closed form H(s) is not used). The grid's pole is along
/// v_u, so that the near-kink of the flux where v . r_hat changes sign falls on the cell
/// boundary u = 0 (n_u even) instead of degrading the midpoint rule to first order.
double brute_force_rate(const Vector6d& mean, const Matrix6d& cov, double r, int n_u, int n_phi, int n_v) {
  const Vector3d ru = mean.head<3>(), vu = mean.tail<3>();
  const Matrix3d a = cov.topLeftCorner<3, 3>(), b = cov.bottomLeftCorner<3, 3>(), c = cov.bottomRightCorner<3, 3>();
  const Matrix3d ai = a.inverse(), bs = b * ai, csp = c - bs * b.transpose();
  const double norm = 1.0 / std::sqrt(std::pow(2 * pi, 3) * a.determinant());
  const Vector3d ez = vu.normalized();
  const Vector3d ex = (Vector3d::UnitX() - ez.x() * ez).normalized(), ey = ez.cross(ex);
  double sum = 0.0;
  for (int i = 0; i < n_u; ++i) {
    const double u = -1.0 + 2.0 * (i + 0.5) / n_u, s = std::sqrt(1.0 - u * u);
    for (int j = 0; j < n_phi; ++j) {
      const double phi = 2 * pi * (j + 0.5) / n_phi;
      const Vector3d rh = s * std::cos(phi) * ex + s * std::sin(phi) * ey + u * ez;
      const Vector3d dr = r * rh - ru;
      const double m = rh.dot(vu + bs * dr), sig = std::sqrt(rh.dot(csp * rh));
      double flux = 0.0;
      for (int k = 0; k < n_v; ++k) {
        const double z = -12.0 + 24.0 * (k + 0.5) / n_v, x = m + sig * z;
        if (x < 0.0) flux += -x * std::exp(-0.5 * z * z) / std::sqrt(2 * pi) * 24.0 / n_v;
      }
      sum += flux * norm * std::exp(-0.5 * dr.dot(ai * dr)) * (2.0 / n_u) * (2 * pi / n_phi);
    }
  }
  return r * r * sum;
}

/// A fixed, well-conditioned 6x6 covariance with position-velocity correlation.
Matrix6d example_covariance(double sigma_r, double sigma_v) {
  Matrix6d l = Matrix6d::Identity();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) l(i, j) = u(rng);
  Matrix6d p = l * l.transpose();
  Vector6d s;
  s << sigma_r, 1.3 * sigma_r, 0.7 * sigma_r, sigma_v, 0.8 * sigma_v, 1.2 * sigma_v;
  return s.asDiagonal() * p * s.asDiagonal();
}

/// Nc of straight-line relative motion r(t) = r0 + v t with (r0, v) ~ N(mean, p): the rate
/// with mean (r0 + v t, v) and covariance M p M^T, M = [I tI; 0 I], integrated over t.
double straight_line_nc(const Vector6d& mean, const Matrix6d& p, double r, double t_half) {
  auto rate = [&](double t) {
    Matrix6d m = Matrix6d::Identity();
    m.topRightCorner<3, 3>() = t * Matrix3d::Identity();
    const Vector6d mt = m * mean;
    return collision_rate(mt, m * p * m.transpose(), r).rate_per_s;
  };
  double total = 0.0;
  const int panels = 40;
  QuadratureTolerance tol;
  tol.relative = 1e-8;
  tol.max_subintervals = 200;
  for (int i = 0; i < panels; ++i) {
    const double a = -t_half + 2 * t_half * i / panels, b = a + 2 * t_half / panels;
    total += integrate_adaptive(rate, a, b, tol).value;
  }
  return total;
}

/// Brute force: 200 x 400 sphere midpoints, 400 velocity nodes over +-12 sigma; midpoint error
/// ~ (h f'')/24 per step for a smooth integrand, i.e. ~1e-5 relative here.
constexpr double brute_force_rel = 1e-4;
/// The rate integral is converged to 1e-6 (CollisionRateOptions) and the time integral to
/// 1e-8; the 2-D Pc to 1e-12: their agreement is limited by the rate's tolerance.
constexpr double straight_line_pc2d_rel = 1e-5;

}  // namespace

TEST_CASE("collision rate equals a brute-force flux quadrature", "[conjunction][collision_rate]") {
  const Matrix6d p = example_covariance(20.0, 0.5);
  for (double r : {2.0, 15.0}) {
    for (const Vector6d& mean : {(Vector6d() << 30, -10, 5, 0.3, 2.0, -0.5).finished(),
                                 (Vector6d() << 5, 40, -20, 7000.0, 100.0, 0.0).finished()}) {
      const CollisionRate cr = collision_rate(mean, p, r);
      const double brute = brute_force_rate(mean, p, r, 200, 400, 400);
      INFO("R " << r << " mean " << mean.transpose() << ": rate " << cr.rate_per_s << " brute " << brute);
      CHECK(cr.converged);
      CHECK(std::abs(cr.rate_per_s - brute) <= brute_force_rel * brute);
    }
  }
}

TEST_CASE("straight-line motion without velocity uncertainty: the integrated rate is the 2-D Pc",
          "[conjunction][collision_rate]") {
  // Coppola (2012a) and Hall (2021, Sec. II): for rectilinear motion the sphere is entered at
  // most once, so Nc = P(the line passes within R) = the 2-D Pc of the projected Gaussian.
  const Vector3d v(0.0, 0.0, 3.0);  // m/s
  Matrix3d a;
  a << 400, 120, -60, 120, 900, 80, -60, 80, 250;
  for (const auto& [r0, hbr] : {std::pair<Vector3d, double>{Vector3d(30, -20, 10), 10.0},
                                std::pair<Vector3d, double>{Vector3d(5, 60, -40), 20.0}}) {
    Vector6d mean;
    mean << r0, v;
    Matrix6d p = Matrix6d::Zero();
    p.topLeftCorner<3, 3>() = a;
    // 12 sigma of the along-track spread on either side.
    const double nc = straight_line_nc(mean, p, hbr, 12.0 * std::sqrt(a(2, 2)) / v.norm() + 20.0);
    // The encounter plane is x-y: project.
    const Pc2dResult pc = pc_2d(r0.head<2>(), a.topLeftCorner<2, 2>(), hbr);
    INFO("Nc " << nc << " Pc2D " << pc.pc);
    CHECK(std::abs(nc - pc.pc) <= straight_line_pc2d_rel * pc.pc);
  }
}

TEST_CASE("straight-line motion with velocity uncertainty: the integrated rate matches a Monte Carlo",
          "[conjunction][collision_rate]") {
  // Each straight line enters the sphere at most once, so Nc = P(min_t |r0 + v t| < R).
  Vector6d mean;
  mean << 30.0, -10.0, 0.0, 0.0, 0.5, 5.0;
  const Matrix6d p = example_covariance(25.0, 1.0);
  const double hbr = 10.0;
  const double nc = straight_line_nc(mean, p, hbr, 400.0);
  // Monte Carlo, fixed seed.
  std::mt19937_64 rng(2021);
  std::normal_distribution<double> z;
  const Matrix6d l = p.llt().matrixL();
  const int n = 1000000;
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    Vector6d s;
    for (int k = 0; k < 6; ++k) s(k) = z(rng);
    const Vector6d x = mean + l * s;
    const Vector3d r = x.head<3>(), vh = x.tail<3>().normalized();
    if ((r - r.dot(vh) * vh).norm() < hbr) ++hits;
  }
  const double pmc = static_cast<double>(hits) / n;
  // 5 binomial standard deviations: a false failure once in ~3.5 million seeds.
  const double five_sigma = 5.0 * std::sqrt(pmc * (1 - pmc) / n);
  INFO("Nc " << nc << " Monte Carlo " << pmc << " +- " << five_sigma / 5);
  CHECK(std::abs(nc - pmc) <= five_sigma);
}
