// Nc3D of a slightly perturbed conjunction is continuous: a burn that moves
// an object by metres against 000048901...'s 9.4 km miss changes Nc3D a little. The window
// widening once stopped in a valley of the rate (the rate near TCA a ~1e-160 tail of the peak
// 1500 s before TCA), so Nc3D fell from 1.2e-5 to 3.6e-155 for the secondary moved by 10 m.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_rate.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "conjunction/nc_reference_data.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

namespace {

const fs::path data_dir(CAVOID_CDM_DATA_DIR);

/// Between neighbouring 5 m steps the correct Nc3D changes by a factor of at most ~2.9 (seen
/// along y from 5 to 10 m: |ln| = 1.05; along x and z <= 0.6; steps of 1 m change it by <= 15 %);
/// |ln| <= 1.5 (a factor 4.5) allows for that, against the 160 decades (|ln| ~ 370) of the
/// defect.
constexpr double max_log_step = 1.5;

/// The brute-force integral (trapezoid, 2 s spacing, against a rate peak ~300 s wide) is
/// accurate to ~1e-6; CARA's acceptance of Nc3D is 1e-3 relative.
constexpr double brute_force_rel = 1e-3;

/// \int dNc/dt dt by the trapezoid rule over [t0, t1] with spacing dt (failed linearisations
/// counted as 0, as nc3d does), independent of nc3d's window logic.
double brute_force_nc(const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2, double hbr,
                      double t0, double t1, double dt) {
  const Nc3dOptions o;
  const auto g1 = equinoctial_gaussian(x1, p1, o.mu_m3ps2);
  const auto g2 = equinoctial_gaussian(x2, p2, o.mu_m3ps2);
  REQUIRE(g1);
  REQUIRE(g2);
  const int n = static_cast<int>(std::lround((t1 - t0) / dt));
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const LinearisedEncounter lin = linearise_encounter(t0 + i * dt, *g1, *g2, hbr, o.mu_m3ps2);
    const double r = lin.converged ? collision_rate(lin.relative_mean, lin.relative_covariance, hbr).rate_per_s : 0.0;
    sum += (i == 0 || i == n ? 0.5 : 1.0) * r * dt;
  }
  return sum;
}

}  // namespace

TEST_CASE("Nc3D of 000048901 changes smoothly as the secondary moves by 0-10 m", "[conjunction][nc3d][continuity]") {
  bool found = false;
  for (const auto& c : test::nc_reference_cases(data_dir)) {
    if (c.label.rfind("000048901", 0) != 0) continue;
    found = true;
    const Conjunction conj = read_conjunction(c.path);
    Vector6d x1, x2;
    x1 << conj.object1.r_m, conj.object1.v_mps;
    x2 << conj.object2.r_m, conj.object2.v_mps;
    const Matrix6d p1 = covariance_rtn_to_inertial(conj.object1), p2 = covariance_rtn_to_inertial(conj.object2);
    // x and z: the directions where the defect showed (at 10 m); y: along which Nc3D falls.
    for (const Vector3d& d : {Vector3d(Vector3d::UnitX()), Vector3d(Vector3d::UnitY()), Vector3d(Vector3d::UnitZ())}) {
      double previous = 0.0;
      for (double s = 0.0; s <= 10.0; s += 5.0) {
        Vector6d y2 = x2;
        y2.head<3>() += s * d;
        const Nc3dResult r = nc3d(x1, p1, y2, p2, c.hbr_m);
        std::printf("secondary + %4.1f m x (%g %g %g): Nc3D %.6e window [%g, %g] s, %d evaluations\n", s, d.x(), d.y(),
                    d.z(), r.nc, r.t_begin_s, r.t_end_s, r.rate_evaluations);
        INFO("offset " << s << " m along " << d.transpose() << ": Nc3D " << r.nc << " after " << previous);
        CHECK(r.converged());
        REQUIRE(r.nc > 0.0);
        if (s > 0.0) CHECK(std::abs(std::log(r.nc / previous)) <= max_log_step);
        previous = r.nc;
        if (s == 10.0 && d.y() == 0.0) {
          const double brute = brute_force_nc(x1, p1, y2, p2, c.hbr_m, -2500.0, 1000.0, 2.0);
          std::printf("  brute-force trapezoid over [-2500, 1000] s: %.6e (rel %+.2e)\n", brute,
                      (r.nc - brute) / brute);
          CHECK(std::abs(r.nc - brute) <= brute_force_rel * brute);
        }
      }
    }
  }
  CHECK(found);
}
