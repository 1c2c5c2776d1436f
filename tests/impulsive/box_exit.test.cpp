#include "cavoid/impulsive/box_exit.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "cavoid/impulsive/gavigan_cases.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;

namespace {
/// 2000 random directions per point sample the unit sphere to ~2 degrees; the cheapest
/// sampled direction then costs at most 1/cos(2 deg) - 1 ~ 6e-4 more than the optimum
/// (far below this bound, which only asserts that the sampling does get close).
constexpr double sampling_gets_close_rel = 0.05;
/// Central difference with h = 1e-2 s: truncation h^2 |d3v/dt3| / 6 is negligible; the
/// rounding of dv (1e-16 relative) divided by h gives ~1e-14 dv per s, under this floor.
constexpr double finite_difference_step_s = 1e-2;
constexpr double finite_difference_rel = 1e-6;
constexpr double finite_difference_abs_per_dv = 1e-12;
/// The memo prints n t = 1.2757 (4 digits after the point): half a unit of the last digit.
constexpr double memo_printed_1_2757_abs = 5e-5;
/// At the root of the in-track lever Eq. (6) diverges: a 1 km box needs more than this
/// [m/s] within a few ulps of the root (1 km / (few ulps x 4/n) ~ 1e10 m/s).
constexpr double diverged_dv_mps = 1e6;
/// Section 4.1 check: in-track-only thrust costs more than the optimum, by less than this
/// (the radial part 2 (cos nt - 1) / n adds ~1e-6 relative at 72 h in LEO).
constexpr double intrack_excess_bound_rel = 1e-5;
/// A dense scan of 200001 points resolves the window optimum's value to this: the scan
/// misses the minimum by at most (dt / 2)^2 |f''| / 2 relative, dt = window / 2e5.
constexpr int dense_scan_points = 200000;
constexpr double dense_scan_rel = 1e-6;

struct Case {
  const char* name;
  CircularOrbit orbit;
  ProximityBox box;
};
std::vector<Case> memo_cases() {
  std::vector<Case> cases;
  for (const auto& p : regime_presets()) cases.push_back({p.name.c_str(), p.orbit(), p.box});
  return cases;
}
Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vector3d u(g(rng), g(rng), g(rng));
  return u / u.norm();
}
}  // namespace

TEST_CASE("the closed-form impulse reaches its face exactly", "[box_exit]") {
  for (const auto& c : memo_cases()) {
    const double n = c.orbit.mean_motion_radps();
    for (double t : {180.0, 1000.0, 3600.0, 20 * 3600.0, 72 * 3600.0}) {
      const auto m = box_exit_min_dv(c.orbit, t, c.box);
      const Vector3d r = cw_phi_rv(n, t) * m.dv_mps;
      const int axis = static_cast<int>(m.exit_axis);
      INFO(c.name << " t = " << t);
      CHECK(test::close(r(axis), c.box.half_size_m(axis), test::closed_form_rel));
      CHECK(c.box.is_outside(r, test::closed_form_rel));
      CHECK(test::close(m.dv_mps.norm(), m.dv_norm_mps, test::closed_form_rel));
    }
  }
}

TEST_CASE("no impulse direction leaves the box more cheaply than the closed form", "[box_exit][property]") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> hours(0.05, 72.0);
  for (const auto& c : memo_cases()) {
    const double n = c.orbit.mean_motion_radps();
    for (int i = 0; i < 50; ++i) {
      const double t = hours(rng) * 3600.0;
      const double dv_min = box_exit_min_dv(c.orbit, t, c.box).dv_norm_mps;
      const Matrix3d phi = cw_phi_rv(n, t);
      double best_sampled = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 2000; ++k) {
        const Vector3d u = random_unit(rng);
        const Vector3d r_per_mps = phi * u;  // position at TCA per m/s along u
        for (int axis = 0; axis < 3; ++axis)
          best_sampled = std::min(best_sampled, c.box.half_size_m(axis) / std::abs(r_per_mps(axis)));
      }
      INFO(c.name << " t = " << t << " s: dv_min " << dv_min << ", best sampled " << best_sampled);
      CHECK(best_sampled >= dv_min * (1.0 - test::closed_form_rel));
      // ... and the sampling does get close (the minimum is not a fluke of the formula).
      CHECK(best_sampled <= dv_min * (1.0 + sampling_gets_close_rel));
    }
  }
}

TEST_CASE("ddv_dt is the derivative of dv_min with respect to the burn time", "[box_exit]") {
  for (const auto& c : memo_cases()) {
    for (double t : {1000.0, 7200.0, 30 * 3600.0, 70 * 3600.0}) {
      const double h = finite_difference_step_s;
      const auto m = box_exit_min_dv(c.orbit, t, c.box);
      const double fd =
          (box_exit_min_dv(c.orbit, t + h, c.box).dv_norm_mps - box_exit_min_dv(c.orbit, t - h, c.box).dv_norm_mps) /
          (2 * h);
      INFO(c.name << " t = " << t << ": analytic " << m.ddv_dt_mps_per_s << ", finite difference " << fd);
      CHECK(test::close(m.ddv_dt_mps_per_s, fd, finite_difference_rel, finite_difference_abs_per_dv * m.dv_norm_mps));
    }
  }
}

TEST_CASE("Eq. (6) is the in-track-only impulse - never cheaper than the optimum", "[box_exit]") {
  for (const auto& c : memo_cases()) {
    const double n = c.orbit.mean_motion_radps();
    const double y_p = c.box.half_size(Axis::intrack);
    for (double hours = 0.05; hours <= 72.0; hours += 0.37) {
      const double t = hours * 3600.0;
      const double theory = intrack_theory_dv_mps(n, t, y_p);
      CHECK(test::close(theory, y_p / std::abs(cw_phi_rv(n, t)(1, 1)), test::closed_form_rel));
      CHECK(theory >= box_exit_min_dv(c.orbit, t, c.box).dv_norm_mps * (1.0 - test::closed_form_rel));
    }
  }
}

TEST_CASE("Eq. (6) diverges where cavoid's in-track lever vanishes - at the memo's n t = 1.2757", "[box_exit]") {
  // The in-track lever Phi_rv(1,1)(t) = 4 sin(nt)/n - 3t of cavoid's CW matrix changes
  // sign once for n t in (1, 1.5); cavoid's bisection finds where. There in-track thrust
  // cannot move y at TCA: intrack_theory_dv_mps must blow up, while the exact optimum
  // (free direction) stays finite.
  const auto leo = memo_orbit_from_altitude(800e3);
  const double n = leo.mean_motion_radps();
  const auto lever = [n](double t) { return cw_phi_rv(n, t)(1, 1); };
  const RootResult root = bisect(lever, 1.0 / n, 1.5 / n);
  REQUIRE(root.converged());
  INFO("root n t = " << n * root.x << "; lever " << lever(root.lo) << " .. " << lever(root.hi) << " m per m/s");
  CHECK_THAT(n * root.x, WithinAbs(1.2757, memo_printed_1_2757_abs));
  CHECK(intrack_theory_dv_mps(n, root.x, 1000.0) > diverged_dv_mps);
  const ProximityBox box{Vector3d(200, 1000, 1000)};
  CHECK(std::isfinite(box_exit_min_dv(leo, root.x, box).dv_norm_mps));
}

TEST_CASE("in-track thrust is nearly but not exactly optimal", "[box_exit]") {
  // Memo Section 4.1 claims in-track thrust is optimal. The optimum has a radial part
  // 2 (cos nt - 1) / n per unit in-track lever; at 72 h in LEO it adds ~1e-6 relative.
  const auto leo = memo_orbit_from_altitude(800e3);
  const ProximityBox box{Vector3d(200, 1000, 1000)};
  const auto m = box_exit_min_dv(leo, 72 * 3600.0, box);
  CHECK(m.exit_axis == Axis::intrack);
  CHECK(m.dv_mps(0) != 0.0);
  const double theory = intrack_theory_dv_mps(leo.mean_motion_radps(), 72 * 3600.0, 1000.0);
  CHECK(theory / m.dv_norm_mps - 1.0 > 0.0);
  CHECK(theory / m.dv_norm_mps - 1.0 < intrack_excess_bound_rel);
}

TEST_CASE("window optimum agrees with a dense scan and is never beaten by it", "[box_exit][window]") {
  struct Window {
    double lo_h, hi_h;
  };
  for (const auto& c : memo_cases()) {
    for (Window w : {Window{1, 72}, Window{0.05, 6}, Window{0.25, 2}, Window{10, 11}, Window{3, 3}}) {
      const auto best = box_exit_window_optimum(c.orbit, {w.lo_h * 3600, w.hi_h * 3600}, c.box);
      double scanned = std::numeric_limits<double>::infinity();
      const int points = dense_scan_points;
      for (int k = 0; k <= points; ++k) {
        const double t = (w.lo_h + (w.hi_h - w.lo_h) * k / points) * 3600;
        scanned = std::min(scanned, box_exit_min_dv(c.orbit, t, c.box).dv_norm_mps);
      }
      INFO(c.name << " window [" << w.lo_h << ", " << w.hi_h << "] h: optimum " << best.manoeuvre.dv_norm_mps << " at "
                  << best.t_before_tca_s << " s; scan " << scanned);
      CHECK(best.manoeuvre.dv_norm_mps <= scanned * (1 + test::closed_form_rel));
      CHECK(best.manoeuvre.dv_norm_mps >= scanned * (1 - dense_scan_rel));
      CHECK(best.t_before_tca_s >= w.lo_h * 3600);
      CHECK(best.t_before_tca_s <= w.hi_h * 3600);
    }
  }
}

TEST_CASE("box_exit rejects bad input - naming the value", "[box_exit][errors]") {
  const auto leo = memo_orbit_from_altitude(800e3);
  const ProximityBox box{Vector3d(200, 1000, 1000)};
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(box_exit_min_dv(leo, -5.0, box), Contains("t_before_tca_s = -5"));
  CHECK_THROWS_WITH(box_exit_min_dv(leo, 0.0, box), Contains("t_before_tca_s = 0"));
  CHECK_THROWS_WITH(box_exit_min_dv(leo, std::nan(""), box), Contains("t_before_tca_s = nan"));
  CHECK_THROWS_WITH(box_exit_min_dv(leo, 60.0, ProximityBox{Vector3d(200, -1, 1000)}),
                    Contains("in-track") && Contains("-1"));
  CHECK_THROWS_WITH(box_exit_min_dv(CircularOrbit{-7e6}, 60.0, box), Contains("semi_major_axis_m = -7e+06"));
  CHECK_THROWS_WITH(box_exit_window_optimum(leo, {7200, 3600}, box),
                    Contains("t_min_before_tca_s = 7200") && Contains("t_max_before_tca_s = 3600"));
  // The window's grid is bounded: 1e7 h of LEO at 64 points per orbit is 3.8e8 intervals.
  CHECK_THROWS_WITH(box_exit_window_optimum(leo, {3600, 1e7 * 3600}, box),
                    Contains("grid intervals") && Contains("more than the limit of 10000000"));
  CHECK_THROWS_AS(CircularOrbit::from_altitude(0.0), cavoid::invalid_argument);
  CHECK_THROWS_AS(CircularOrbit::from_altitude(std::numeric_limits<double>::infinity()), std::invalid_argument);
}
