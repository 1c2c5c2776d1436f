// Nc2D (Hall, Baars & Casali 2023, curvilinear 2-D) against CARA's Pc2D_Hall on the 11 real
// CDMs, and against cavoid's Nc3D (an independent time quadrature of the rate) on short
// synthetic encounters, where the time expansion of Nc2D is exact to second order.
#include "cavoid/conjunction/nc2d.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_rate.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/nc_reference_data.hpp"
#include "conjunction/synthetic_conjunction.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

namespace {

const fs::path data_dir(CAVOID_CDM_DATA_DIR);

/// CARA's own unit tests accept Pc2D_Hall to 1e-3 relative.
constexpr double cara_nc_rel = 1e-3;

/// Q(t) = r_u^T A^-1 r_u + ln det A near its minimum T, with Q'' = 2 / sigma_T^2, rises by k^2
/// at T +- k sigma_T: 4e-4 at k = 0.02, against Q's smoothness of ~3e-8 (rms residual of a
/// degree-6 fit over +-16 s about T for 000048901...). A T off the minimum by d has
/// Q(T -+ k sigma_T) - Q(T) = k^2 - 2 k d / sigma_T on one side: negative for d > 0.01 sigma_T
/// (before the fix cavoid's T was 0.055 sigma_T off).
constexpr double minimum_probe = 0.02;

/// Nc2D against Nc3D for a short, fast encounter: both integrate the same rate, Nc3D by
/// adaptive quadrature in time to 1e-6, Nc2D by a second-order expansion of Q in time about
/// its minimum. The neglected higher orders of a 0.1-1 s LEO encounter (curvature of the
/// relative path over the encounter, ~(sigma_t / period)^2 ~ 1e-7; the time-variation of nu)
/// are far below 1e-4; 1e-4 leaves room for Nc3D's quadrature and the finite differences.
constexpr double short_encounter_rel = 1e-4;

}  // namespace

TEST_CASE("Nc2D agrees with CARA's Pc2D_Hall on the 11 real CDMs", "[conjunction][nc2d][validation]") {
  const auto cases = test::nc_reference_cases(data_dir);
  int compared = 0;
  for (const auto& c : cases) {
    if (!c.has_nc2d) continue;
    const Conjunction conj = read_conjunction(c.path);
    const Nc2dResult r = nc2d(conj, c.hbr_m);
    const double rel = (r.nc - c.nc2d) / c.nc2d;
    std::printf("%-62s cara %.10e cavoid %.10e rel %+.2e T %g sigma %g lin %d sphere %d %s%s\n", c.label.c_str(),
                c.nc2d, r.nc, rel, r.t_min_s, r.sigma_t_s, r.linearisations, r.sphere_evaluations,
                nc2d_status_name(r.status), r.frame_rotated ? " rotated" : "");
    INFO(c.label << ": CARA " << c.nc2d << ", cavoid " << r.nc << " (" << nc2d_status_name(r.status) << ")");
    CHECK(r.converged());
    CHECK(std::abs(rel) <= cara_nc_rel);
    ++compared;
  }
  CHECK(compared == 11);
}

TEST_CASE("Nc2D expands about the minimum of Q(t), also far in the tail", "[conjunction][nc2d]") {
  // 000048901...: Q(T) = 773, sigma_T = 30 s, Q far from quadratic over +-sigma_T. Q is
  // evaluated here directly from the peak-overlap linearisation at T and T +- k sigma_T.
  const Conjunction conj = read_conjunction(
      (data_dir / "cara-pc" / "000048901_conj_000048903_20211220_012535_20211215_145954.cdm").string());
  const double hbr = 2.0;
  const Nc2dResult r = nc2d(conj, hbr);
  REQUIRE(r.converged());
  REQUIRE_FALSE(r.frame_rotated);
  Vector6d x1, x2;
  x1 << conj.object1.r_m, conj.object1.v_mps;
  x2 << conj.object2.r_m, conj.object2.v_mps;
  const Nc2dOptions o;
  const auto g1 = equinoctial_gaussian(x1, covariance_rtn_to_inertial(conj.object1), o.mu_m3ps2);
  const auto g2 = equinoctial_gaussian(x2, covariance_rtn_to_inertial(conj.object2), o.mu_m3ps2);
  REQUIRE(g1);
  REQUIRE(g2);
  auto q_at = [&](double t) {
    const LinearisedEncounter lin = linearise_encounter(t, *g1, *g2, hbr, o.mu_m3ps2, o.overlap);
    REQUIRE(lin.converged);
    Eigen::SelfAdjointEigenSolver<Matrix3d> es(
        0.5 * (lin.relative_covariance + lin.relative_covariance.transpose()).topLeftCorner<3, 3>());
    const Vector3d l = es.eigenvalues().cwiseMax(std::pow(o.overlap.clip_factor * hbr, 2));
    const Matrix3d ainv = es.eigenvectors() * l.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
    const Vector3d ru = lin.relative_mean.head<3>();
    return ru.dot(ainv * ru) + std::log(l.prod());
  };
  const double q0 = q_at(r.t_min_s);
  const double q_lo = q_at(r.t_min_s - minimum_probe * r.sigma_t_s);
  const double q_hi = q_at(r.t_min_s + minimum_probe * r.sigma_t_s);
  INFO("T " << r.t_min_s << " s, sigma_T " << r.sigma_t_s << " s; Q(T) " << q0 << ", Q(T -+ probe) - Q(T) " << q_lo - q0
            << ", " << q_hi - q0);
  CHECK(q_lo > q0);
  CHECK(q_hi > q0);
}

TEST_CASE("Nc2D equals Nc3D on short synthetic encounters", "[conjunction][nc2d]") {
  struct Case {
    Vector3d offset_rtn_m, sigma1_m, sigma2_m;
    double crossing_deg, hbr_m;
  };
  const Case cases[] = {
      {Vector3d(40, 0, 25), Vector3d(30, 200, 20), Vector3d(50, 300, 40), 60.0, 10.0},
      {Vector3d(-15, 0, 80), Vector3d(10, 80, 10), Vector3d(100, 900, 60), 120.0, 20.0},
      {Vector3d(5, 0, -3), Vector3d(8, 30, 6), Vector3d(8, 30, 6), 30.0, 5.0},
  };
  for (const auto& k : cases) {
    const Conjunction conj = test::synthetic_conjunction(k.offset_rtn_m, k.sigma1_m, k.sigma2_m, k.crossing_deg);
    const Nc2dResult n2 = nc2d(conj, k.hbr_m);
    const Nc3dResult n3 = nc3d(conj, k.hbr_m);
    INFO("Nc2D " << n2.nc << " (" << nc2d_status_name(n2.status) << "), Nc3D " << n3.nc);
    REQUIRE(n2.converged());
    REQUIRE(n3.converged());
    CHECK(n3.nc > 1e-8);
    CHECK(std::abs(n2.nc - n3.nc) <= short_encounter_rel * n3.nc);
  }
}

TEST_CASE("Nc2D rejects bad input", "[conjunction][nc2d]") {
  const Conjunction conj =
      test::synthetic_conjunction(Vector3d(40, 0, 25), Vector3d(30, 200, 20), Vector3d(50, 300, 40));
  CHECK_THROWS_AS(nc2d(conj, 0.0), invalid_argument);
  CHECK_THROWS_AS(nc2d(conj, std::nan("")), invalid_argument);
  Nc2dOptions o;
  o.relative_tolerance = -1.0;
  CHECK_THROWS_AS(nc2d(conj, 10.0, o), invalid_argument);
}
