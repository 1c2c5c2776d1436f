#include "cavoid/astro/conic.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/numerics/cvode_integrator.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
struct Case {
  const char* name;
  double mu;
  KeplerState state;
  ConicType type;
};
/// Anomaly round trips [rad]: the Kepler solve stops at four ulps of the anomaly; the
/// anomaly-time maps amplify that by at most ~1e4 near the asymptotes (f = 0.95 f_limit).
constexpr double round_trip_rad = 1e-11;
/// Barker's equation is solved in closed form: rounding of a cube root and an atan.
constexpr double barker_round_trip_rad = 1e-12;
/// Conic against CVODE at rtol 1e-13 over several revolutions, relative to |r|.
constexpr double cvode_multi_rev_rel = 1e-8;
/// Conic against CVODE at rtol 1e-13 over < 1 revolution, relative to max(1 m, |r|).
constexpr double cvode_rel = 1e-9;
/// Forwards-then-backwards (and one full period): two Kepler solves' rounding, relative.
constexpr double propagation_round_trip_rel = 1e-10;
/// Far-field periapsis formula at r_far = 1e9 m: 1/r_far corrections ~5e-8, margin to 1e-6.
constexpr double far_field_rel = 1e-6;

/// One state of each kind, at scales of the charged problem (metres, cm/s).
std::vector<Case> cases() {
  return {
      {"ellipse", 5e-4, {Vector3d(7, 1, 0.5), Vector3d(-0.002, 0.007, 0.001)}, ConicType::ellipse},
      {"attractive hyperbola", 2e-4, {Vector3d(-14, 3, 0), Vector3d(0.02, 0, 0.001)}, ConicType::attractive_hyperbola},
      {"repulsive hyperbola", -0.01, {Vector3d(-14.7, 3, 0), Vector3d(0.02, 0, 0)}, ConicType::repulsive_hyperbola},
      {"near-circular ellipse",
       5e-4,
       {Vector3d(7, 0, 0), Vector3d(0, std::sqrt(5e-4 / 7) * 1.0000001, 0)},
       ConicType::ellipse},
  };
}
/// CVODE integrating r'' = -mu r / r^3 from `state` (the independent check of the conics).
CvodeIntegrator kepler_integrator(const KeplerState& state, double mu) {
  CvodeOptions options;
  options.relative_tolerance = 1e-13;
  options.absolute_tolerance = 1e-14;
  Eigen::VectorXd y0(6);
  y0 << state.r_m, state.v_mps;
  return CvodeIntegrator(
      [mu](double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> d) {
        const Vector3d r = y.head<3>();
        d.head<3>() = y.tail<3>();
        d.tail<3>() = -mu * r / std::pow(r.norm(), 3);
      },
      y0, 0.0, options);
}
}  // namespace

TEST_CASE("conic types are recognised", "[conic]") {
  for (const auto& c : cases()) {
    INFO(c.name);
    CHECK(conic_from_state(c.state, c.mu).type == c.type);
  }
  // Exactly parabolic: v^2 = 2 mu / r.
  const KeplerState parabolic{Vector3d(5, 0, 0), Vector3d(0, std::sqrt(2 * 1e-3 / 5), 0)};
  CHECK(conic_from_state(parabolic, 1e-3).type == ConicType::parabola);
}

TEST_CASE("Kepler's equation round trips: anomaly to time and back", "[conic][property]") {
  for (const auto& c : cases()) {
    const Conic k = conic_from_state(c.state, c.mu);
    // Range of f: the whole ellipse; inside the asymptotes cos f = -1/e (attractive) or 1/e (repulsive).
    const double f_limit = k.type == ConicType::ellipse                ? 3.1
                           : k.type == ConicType::attractive_hyperbola ? 0.95 * std::acos(-1.0 / k.e)
                                                                       : 0.95 * std::acos(1.0 / k.e);
    for (double f = -f_limit; f <= f_limit; f += f_limit / 25) {
      const double t = time_from_periapsis_s(k, f);
      INFO(c.name << " f = " << f);
      CHECK_THAT(true_anomaly_at_time(k, t), WithinAbs(f, round_trip_rad));
    }
  }
}

TEST_CASE("parabolic timing (Barker) round trips far from periapsis on both sides", "[conic]") {
  const KeplerState parabolic{Vector3d(5, 0, 0), Vector3d(0, std::sqrt(2 * 1e-3 / 5), 0)};
  const Conic k = conic_from_state(parabolic, 1e-3);
  REQUIRE(k.type == ConicType::parabola);
  for (double f : {-3.1, -2.5, -1.0, -0.1, 0.0, 0.1, 1.0, 2.5, 3.1}) {
    INFO("f = " << f);
    CHECK_THAT(true_anomaly_at_time(k, time_from_periapsis_s(k, f)), WithinAbs(f, barker_round_trip_rad));
  }
}

TEST_CASE("ellipses propagate over several revolutions like CVODE", "[conic][cvode]") {
  const auto all = cases();
  const auto& c = all[0];  // the ellipse, period ~3 900 s
  const Conic k = conic_from_state(c.state, c.mu);
  const double period = 2 * constants::pi / k.mean_motion_radps();
  CvodeIntegrator integrator = kepler_integrator(c.state, c.mu);
  integrator.advance_to(3.3 * period);
  const KeplerState conic = propagate_conic(c.state, c.mu, 3.3 * period);
  CHECK((integrator.state().head<3>() - conic.r_m).norm() <= cvode_multi_rev_rel * conic.r_m.norm());
  // And exactly one period returns to the start.
  CHECK((propagate_conic(c.state, c.mu, period).r_m - c.state.r_m).norm() <=
        propagation_round_trip_rel * c.state.r_m.norm());
}

TEST_CASE("propagating forwards then backwards returns the state", "[conic][property]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> dt(-400.0, 400.0);
  for (const auto& c : cases()) {
    for (int i = 0; i < 20; ++i) {
      const double t = dt(rng);
      const KeplerState there = propagate_conic(c.state, c.mu, t);
      const KeplerState back = propagate_conic(there, c.mu, -t);
      INFO(c.name << " dt = " << t);
      CHECK((back.r_m - c.state.r_m).norm() <= propagation_round_trip_rel * c.state.r_m.norm());
      CHECK((back.v_mps - c.state.v_mps).norm() <= propagation_round_trip_rel * c.state.v_mps.norm());
    }
  }
}

TEST_CASE("conic propagation agrees with a CVODE integration of r'' = -mu r / r^3", "[conic][cvode]") {
  for (const auto& c : cases()) {
    CvodeIntegrator integrator = kepler_integrator(c.state, c.mu);
    for (double t : {50.0, 300.0, 900.0}) {
      integrator.advance_to(t);
      const KeplerState conic = propagate_conic(c.state, c.mu, t);
      const Vector3d r = integrator.state().head<3>();
      INFO(c.name << " t = " << t << ": |dr| = " << (r - conic.r_m).norm() << " m");
      CHECK((r - conic.r_m).norm() <= cvode_rel * std::max(1.0, conic.r_m.norm()));
    }
  }
}

TEST_CASE("periapsis radius: h^2 / (mu + |c|) for both signs of mu", "[conic]") {
  // Repulsive: straight-line miss distance d grows to r_p = (|mu| + sqrt(mu^2 + v^2 h^2)) / v^2 (far away).
  const double mu = -0.01, v = 0.02, d = 3.0;
  const KeplerState far{Vector3d(-1e9, d, 0), Vector3d(v, 0, 0)};
  const double expected = (std::abs(mu) + std::sqrt(mu * mu + v * v * v * v * d * d)) / (v * v);
  CHECK_THAT(conic_from_state(far, mu).periapsis_radius_m(), WithinRel(expected, far_field_rel));
  const Conic e = conic_from_state(cases()[0].state, cases()[0].mu);
  CHECK_THAT(e.periapsis_radius_m() + e.apoapsis_radius_m(), WithinRel(2 * e.a_m, test::closed_form_rel));
}

TEST_CASE("conics reject degenerate input", "[conic][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(conic_from_state({Vector3d(1, 0, 0), Vector3d(2, 0, 0)}, 1.0), Contains("rectilinear"));
  CHECK_THROWS_WITH(conic_from_state({Vector3d(1, 0, 0), Vector3d(0, 1, 0)}, 0.0), Contains("mu_m3ps2 = 0"));
  CHECK_THROWS_WITH(conic_from_state({Vector3d(0, 0, 0), Vector3d(0, 1, 0)}, 1.0), Contains("origin"));
  CHECK_THROWS_WITH(propagate_conic({Vector3d(1, 0, 0), Vector3d(0, 1, 0)}, 1.0, std::nan("")), Contains("dt_s = nan"));
  const Conic repulsive = conic_from_state(cases()[2].state, cases()[2].mu);
  CHECK_THROWS_WITH(time_from_periapsis_s(repulsive, 3.0), Contains("beyond the asymptotes"));
}
