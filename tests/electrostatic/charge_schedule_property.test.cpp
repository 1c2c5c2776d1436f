// Property test of the three-phase planner over a seeded random family of geometries and
// scales: every case either plans, reaching gamma r_s, or is proven to
// have no schedule.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "cavoid/electrostatic/charge_schedule.hpp"

using namespace cavoid;

namespace {

/// The planned closest approach r_p,II (recomputed here from the state at B and mu_II by
/// conic_from_state) against gamma r_s, relative: the search's 1e-11, or its rounding
/// limit (charge_schedule.cpp accepts up to 1e-6 only when the t_B bracket has closed to
/// adjacent doubles, which near-head-on, strong-Phase-I cases need).
constexpr double reach_rel = 1e-6;
/// The exit back at r_o along v_A, relative to r_o (and in rad): a few conic propagations.
constexpr double symmetry_rel = 1e-7;

struct Case {
  TwoCraftState state;
  ScheduleRequest request;
  double mu_c_abs;  ///< Eq. (53) at the trigger point, the closed form, for the proofs
  std::string text;
};

/// A random geometry: length scale 1 m to 10 km, |mu_I| 1e-4 to 1e4 m^3/s^2, the speed set
/// so that |mu_I| / |mu_I,c| is log-uniform on [0.3, 1e4] (the planner accepts up to 1e5; see charge_schedule.cpp)
/// (both sides of the minimum), in a random orientation and with a random barycentre motion.
Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  Case c;
  ScheduleRequest& q = c.request;
  q.r_s_m = log_uniform(1.0, 1e4);
  q.gamma = 1.0 + 0.3 * u(rng);
  const double rho = q.gamma * q.r_s_m;
  q.r_o_m = rho * (1.2 + 3.0 * u(rng));
  q.mu_I_m3ps2 = -log_uniform(1e-4, 1e4);
  q.branch = u(rng) < 0.7 ? ScheduleBranch::periapsis : ScheduleBranch::apoapsis;
  const double d = 0.95 * rho * u(rng);
  const double ratio = log_uniform(0.3, 1e4);
  const double r_o = q.r_o_m;
  const double v = std::sqrt(-q.mu_I_m3ps2 * 2.0 * rho * (r_o - rho) / (ratio * r_o * (rho * rho - d * d)));
  const double x0 = -std::sqrt(r_o * r_o - d * d) * (1.05 + u(rng));  // outside r_o, approaching
  // A random rotation (Gram-Schmidt of three Gaussian vectors).
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3d e1(n(rng), n(rng), n(rng));
  e1.normalize();
  Vector3d e2(n(rng), n(rng), n(rng));
  e2 = (e2 - e2.dot(e1) * e1).normalized();
  const Vector3d r_rel = x0 * e1 + d * e2, v_rel = v * e1;
  const Vector3d r1(n(rng), n(rng), n(rng)), v1 = v * Vector3d(n(rng), n(rng), n(rng));
  c.state = {q.r_s_m * r1, v1, q.r_s_m * r1 + r_rel, v1 + v_rel};
  c.mu_c_abs = r_o * v * v * (rho * rho - d * d) / (2.0 * rho * (r_o - rho));
  c.text = std::string(branch_name(q.branch)) + " r_s " + std::to_string(q.r_s_m) + " gamma " +
           std::to_string(q.gamma) + " r_o " + std::to_string(r_o) + " d " + std::to_string(d) + " v " +
           std::to_string(v) + " mu_I " + std::to_string(q.mu_I_m3ps2) + " |mu_I|/|mu_I,c| " + std::to_string(ratio);
  return c;
}

/// Independent evidence that the apoapsis branch has no schedule: a dense scan of B over
/// the branch's admissible range (after the Phase I periapsis, before the symmetry axis
/// and the asymptote), solving Eq. (43) with the PRINTED quadratic formula (not the
/// planner's factored form), keeping the roots that give an elliptic Phase II with its
/// apoapsis on the axis OD, and looking for a sign change of r_p,II - gamma r_s. Returns
/// the number of sign changes found (0: no schedule at this resolution).
int apoapsis_sign_changes(const Case& c, int points) {
  const double rho = c.request.gamma * c.request.r_s_m;
  const TriggerPoint t = find_trigger_point(c.state.relative(), c.request.r_o_m);
  const Vector3d v_hat = t.at_A.v_mps.normalized();
  const Vector3d axis = (t.at_A.r_m - t.at_A.r_m.dot(v_hat) * v_hat).normalized();
  const double aod = std::acos(t.impact_parameter_m / t.at_A.r_m.norm());
  const Conic one = conic_from_state(t.at_A, c.request.mu_I_m3ps2);
  const double f_A = true_anomaly(one, t.at_A.r_m);
  const double f_end = std::min(f_A + aod, std::acos(1.0 / one.e));
  int changes = 0;
  double previous = 0.0;
  bool have_previous = false;
  for (int k = 1; k < points; ++k) {
    const double f = f_end * k / points;
    const KeplerState b = state_at_true_anomaly(one, f);
    const double bod = aod - (f - f_A), r_b = b.r_m.norm(), h = one.h, v2 = b.v_mps.squaredNorm();
    if (!(bod > 0.0 && bod < 0.5 * constants::pi)) {
      have_previous = false;  // only neighbours in the admissible set bracket a root
      continue;
    }
    const double l1 = std::pow(std::sin(bod), 2), l2 = -2.0 * h * h / r_b * l1;
    const double l3 = std::pow(h, 4) / (r_b * r_b) - std::pow(std::cos(bod), 2) * v2 * h * h;
    const double disc = l2 * l2 - 4.0 * l1 * l3;
    if (disc < 0.0) {
      have_previous = false;
      continue;
    }
    bool admissible = false;
    for (double sign : {-1.0, 1.0}) {
      const double mu = (-l2 + sign * std::sqrt(disc)) / (2.0 * l1);
      if (!(mu > 0.0)) continue;
      const Conic two = conic_from_state(b, mu);
      if (two.type != ConicType::ellipse) continue;
      if ((two.c_vec + two.c_vec.norm() * axis).norm() > 1e-6 * mu) continue;  // apoapsis on OD
      const double g = two.periapsis_radius_m() - rho;
      if (have_previous && (g > 0.0) != (previous > 0.0)) {
        ++changes;
        UNSCOPED_INFO("sign change at f_B = " << f << " of " << f_end << " (f_A " << f_A << "), root " << sign << ": g "
                                              << previous << " -> " << g);
      }
      previous = g, have_previous = true, admissible = true;
    }
    if (!admissible) have_previous = false;
  }
  return changes;
}

}  // namespace

TEST_CASE("random geometries from metres to kilometres: plan to gamma r_s, or a proven no_solution",
          "[charge][schedule][property]") {
  const ChargedPair pair{50, 80};
  std::mt19937_64 rng(20091);
  constexpr int cases = 600;
  int planned = 0, below_minimum = 0, no_root = 0;
  constexpr int scan_points = 4000;
  for (int i = 0; i < cases; ++i) {
    const Case c = random_case(rng);
    INFO("case " << i << ": " << c.text);
    const double rho = c.request.gamma * c.request.r_s_m;
    try {
      const ChargeSchedule s = plan_three_phase(c.state, pair, c.request);
      ++planned;
      const double r_p2 = conic_from_state(s.at_B, s.mu_II_m3ps2).periapsis_radius_m();
      INFO("r_p,II " << r_p2 << " gamma r_s " << rho << " residual " << s.residual_m);
      // The minimum separation is gamma r_s: at D (periapsis branch) or, conservatively,
      // on Phase I (apoapsis branch, Theorem 1).
      CHECK(std::abs(r_p2 - rho) <= reach_rel * rho);
      if (c.request.branch == ScheduleBranch::periapsis) CHECK(std::abs(s.r_min_ideal_m - rho) <= reach_rel * rho);
      if (c.request.branch == ScheduleBranch::apoapsis) CHECK(s.r_min_ideal_m >= rho * (1 - reach_rel));
      CHECK(s.exit_radius_error_m <= symmetry_rel * c.request.r_o_m);
      CHECK(s.exit_direction_error_rad <= symmetry_rel);
      CHECK(std::abs(c.request.mu_I_m3ps2) >= c.mu_c_abs * (1 - 1e-9));  // Eq. (24) holds
    } catch (const no_solution& e) {
      const std::string why = e.what();
      INFO("no_solution: " << why);
      if (why.find("below the minimum |mu_I,c|") != std::string::npos) {
        // Proof: Eq. (53), independent of the planner's vector Eq. (24).
        ++below_minimum;
        CHECK(std::abs(c.request.mu_I_m3ps2) < c.mu_c_abs * (1 + 1e-9));
      } else {
        // Only the apoapsis branch may lack a root once Eq. (24) holds; the evidence is an
        // independent dense scan finding no sign change either.
        ++no_root;
        CHECK(c.request.branch == ScheduleBranch::apoapsis);
        CHECK(why.find("no apoapsis-branch schedule exists") != std::string::npos);
        CHECK(apoapsis_sign_changes(c, scan_points) == 0);
      }
    }
  }
  INFO("planned " << planned << ", below the minimum " << below_minimum << ", no root " << no_root);
  CHECK(planned > cases / 2);
  CHECK(below_minimum > cases / 10);
}
