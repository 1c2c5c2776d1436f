// Nc3D's window covers every passage of the encounter segment (Alfano cases 1 and
// 2): checked against an independent integral of the collision rate over the whole segment.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>

#include "cavoid/astro/kepler_stm.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_rate.hpp"
#include "cavoid/conjunction/nc3d.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

namespace {

/// Trapezoid step of the independent integral [s]: the GEO passages' rate peaks are >= 200 s
/// wide (docs/conjunction.md section 6), and the trapezoid rule on a smooth peak that decays
/// to 0 converges faster than any power of the step.
constexpr double trapezoid_step_s = 20.0;
/// Agreement of the two integrals (the adaptive one is converged to 1e-6).
constexpr double integral_rel = 1e-4;

/// Nc as the trapezoid integral over [t0, t1] of Hall's rate for the Cartesian Gaussian
/// propagated linearly: each object's mean by Kepler and its covariance by the exact two-body
/// transition matrix (no equinoctial elements, no peak-overlap iteration, no window search).
double cartesian_rate_integral(const Conjunction& c, double hbr_m, double t0, double t1) {
  const double mu = constants::wgs84_earth_mu_m3ps2;
  const Matrix6d p1 = covariance_rtn_to_inertial(c.object1), p2 = covariance_rtn_to_inertial(c.object2);
  const int n = static_cast<int>(std::ceil((t1 - t0) / trapezoid_step_s));
  const double dt = (t1 - t0) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + dt * i;
    const KeplerStm k1 = kepler_stm({c.object1.r_m, c.object1.v_mps}, mu, t);
    const KeplerStm k2 = kepler_stm({c.object2.r_m, c.object2.v_mps}, mu, t);
    Vector6d mean;
    mean << k2.state.r_m - k1.state.r_m, k2.state.v_mps - k1.state.v_mps;
    const Matrix6d cov = k1.phi * p1 * k1.phi.transpose() + k2.phi * p2 * k2.phi.transpose();
    sum += (i == 0 || i == n ? 0.5 : 1.0) * collision_rate(mean, cov, hbr_m).rate_per_s * dt;
  }
  return sum;
}

}  // namespace

TEST_CASE("Nc3D integrates both GEO passages of Alfano cases 1 and 2", "[conjunction][nc3d][validation]") {
  const fs::path dir = fs::path(CAVOID_CDM_DATA_DIR) / "alfano-2009";
  struct Case {
    const char* file;
    double hbr_m;
  };
  for (const Case k : {Case{"AlfanoTestCase01.cdm", 15.0}, Case{"AlfanoTestCase02.cdm", 4.0}}) {
    const Conjunction c = read_conjunction((dir / k.file).string());
    const Nc3dResult r = nc3d(c, k.hbr_m);
    const double reference = cartesian_rate_integral(c, k.hbr_m, r.segment_begin_s, r.segment_end_s);
    std::printf("%s nc3d %.7e window [%g, %g] segment [%g, %g]; trapezoid over the segment %.7e (rel %+.2e)\n", k.file,
                r.nc, r.t_begin_s, r.t_end_s, r.segment_begin_s, r.segment_end_s, reference,
                (r.nc - reference) / reference);
    INFO(k.file);
    CHECK(r.converged());
    CHECK(std::abs(r.nc - reference) <= integral_rel * reference);
  }
}
