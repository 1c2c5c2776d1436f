// The CW model's eccentricity limit: the drift error it is derived from,
// checked against two-body motion, and its use where the CW model is chosen for a conjunction.
#include "cavoid/relative/cw_validity.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "cavoid/astro/conic.hpp"
#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw_transition_model.hpp"

using namespace cavoid;

TEST_CASE("CW drift error: 2e/(1-e), and the limit where it reaches 10%", "[cw][validity]") {
  for (double e : {0.0, 1e-3, 0.01, 0.0476, 0.1, 0.5, 0.9}) {
    INFO("e = " << e);
    // The maximum is at nu = 0 (on the grid): exact to rounding.
    CHECK(std::abs(cw_drift_error(e) - 2 * e / (1 - e)) <= 1e-12);
  }
  CHECK(std::abs(cw_drift_error(cw_max_eccentricity) - cw_drift_error_fraction) <= 1e-12);
  CHECK_THROWS_AS(cw_drift_error(1.0), cavoid::invalid_argument);
  CHECK_THROWS_AS(cw_drift_error(NAN), cavoid::invalid_argument);
}

TEST_CASE("CW drift error matches two-body motion of a burn on an eccentric orbit", "[cw][validity]") {
  // A 1 mm/s transverse burn at periapsis, TCA at periapsis 40 orbits later (the worst case of
  // the derivation): the secular drift, 3 dv t, dominates; the periodic terms are ~2 dv / n,
  // a fraction 2 / (3 n t) = 0.3% of it at n t = 80 pi; with eccentricity they grow by
  // ~(1 + e) / (1 - e)^2, hence the tolerance below.
  const double mu = constants::wgs84_earth_mu_m3ps2, rp = 7000e3, dv = 1e-3;
  for (double e : {0.01, 0.0476, 0.2, 0.5}) {
    const double a = rp / (1 - e), n = std::sqrt(mu / (a * a * a)), t = 40 * 2 * constants::pi / n;
    const KeplerState burn{Vector3d(rp, 0, 0), Vector3d(0, std::sqrt(mu * (1 + e) / rp), 0)};
    const KeplerState tca = propagate_conic(burn, mu, t);
    const KeplerState moved = propagate_conic({burn.r_m, burn.v_mps + Vector3d(0, dv, 0)}, mu, t);
    const Matrix3d m_tca = rtn_to_inertial(tca.r_m, tca.v_mps);
    const Vector3d dr = m_tca.transpose() * (moved.r_m - tca.r_m);
    const CwTransitionModel cw(CircularOrbit{a, mu});
    const Vector3d dr_cw = cw.position_from_impulse(t) * Vector3d(0, dv, 0);
    const double measured = (dr - dr_cw).norm() / dr_cw.norm();
    const double periodic_share = 2.0 / (3.0 * n * t) * (1 + e) / ((1 - e) * (1 - e));
    INFO("e = " << e << ": measured " << measured << ", derived " << cw_drift_error(e) << ", dr " << dr.transpose()
                << ", CW " << dr_cw.transpose());
    CHECK(std::abs(measured - cw_drift_error(e)) <= 4 * periodic_share * (1 + cw_drift_error(e)));
  }
}

TEST_CASE("the CW model is refused for an eccentric manoeuvring object", "[cw][validity]") {
  namespace fs = std::filesystem;
  const fs::path dir(CAVOID_CDM_DATA_DIR);
  // CARA 000030580 vs 19175: object 1 at e = 0.837, object 2 at e = 0.028.
  const Conjunction c =
      read_conjunction((dir / "cara-pc/000030580_conj_000019175_20230302_224136_20230224_154111.cdm").string());
  try {
    AvoidanceProblem(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
    FAIL("planned object 1 at e = 0.84 with the CW model");
  } catch (const cavoid::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("manoeuvring object 1 of ") != std::string::npos);
    CHECK(msg.find("000030580_conj") != std::string::npos);
    CHECK(msg.find("eccentricity = 0.83") != std::string::npos);
  }
  CHECK_NOTHROW(AvoidanceProblem(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 2));
  // Alfano's case 9 (e = 0.74) too.
  const Conjunction alfano = read_conjunction((dir / "alfano-2009/AlfanoTestCase09.cdm").string());
  CHECK_THROWS_AS(AvoidanceProblem(alfano, 6.0, AvoidanceRequirement::pc_at_most(1e-4), 1), cavoid::invalid_argument);
}
