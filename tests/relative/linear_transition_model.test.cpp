#include "cavoid/relative/cw_transition_model.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

#include <catch2/catch.hpp>

#include "cavoid/astro/conic.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"

using namespace cavoid;

namespace {

/// A 1 mm/s impulse on a 7 km/s orbit: the CW (linear) map is exact to first order, so the
/// error of the linear prediction against Kepler motion is about dv / v ~ 1.4e-7 of the
/// predicted change (or of the scale dv t, dv where that is smaller), times the along-track
/// growth over a few orbits (n t up to 20): 1e-5 of it bounds it with margin.
constexpr double small_impulse_mps = 1e-3;
constexpr double linearisation_rel = 1e-5;

}  // namespace

TEST_CASE("CW: the position and inertial velocity change at TCA match two-body motion to first order", "[cw][model]") {
  const double mu = constants::wgs84_earth_mu_m3ps2, a = 7000e3;
  const CwTransitionModel model(CircularOrbit{a, mu});
  const double v_circ = std::sqrt(mu / a);
  for (double t : {600.0, 3000.0, 20000.0}) {
    // The reference at TCA is on the x axis; back at the burn it is t earlier on the circle.
    const KeplerState tca{Vector3d(a, 0, 0), Vector3d(0, v_circ, 0)};
    const KeplerState burn = propagate_conic(tca, mu, -t);
    const Matrix3d m_burn = rtn_to_inertial(burn.r_m, burn.v_mps), m_tca = rtn_to_inertial(tca.r_m, tca.v_mps);
    for (const Vector3d& dir : {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)}) {
      const Vector3d dv_rtn = small_impulse_mps * dir;
      const KeplerState moved = propagate_conic({burn.r_m, burn.v_mps + m_burn * dv_rtn}, mu, t);
      const Vector3d dr = m_tca.transpose() * (moved.r_m - tca.r_m);
      const Vector3d dv = m_tca.transpose() * (moved.v_mps - tca.v_mps);
      const Vector3d dr_model = model.position_from_impulse(t) * dv_rtn;
      const Vector3d dv_model = model.velocity_from_impulse(t) * dv_rtn;
      INFO("t = " << t << " s, dv " << dir.transpose() << ": dr " << dr.transpose() << " vs " << dr_model.transpose()
                  << "; dv " << dv.transpose() << " vs " << dv_model.transpose());
      CHECK((dr - dr_model).norm() <= linearisation_rel * std::max(dr_model.norm(), small_impulse_mps * t));
      CHECK((dv - dv_model).norm() <= linearisation_rel * std::max(dv_model.norm(), small_impulse_mps));
    }
  }
}
