#pragma once
/// @file box_exit.hpp
/// Exact (closed-form) minimum impulsive delta-v that puts the spacecraft outside its
/// proximity box at TCA, for a burn t_before_tca_s seconds before TCA.
///
/// Derivation (re-derived from memo Eq. 1, not taken from the memo): with zero initial
/// relative position the position at TCA is linear in the impulse, r = Phi_rv(t) dv.
/// Leaving the box means |a_i . dv| >= p_i for some axis i, where a_i is row i of Phi_rv.
/// The smallest dv reaching face i is the minimum-norm solution of a_i . dv = p_i,
/// dv = p_i a_i / |a_i|^2 with |dv| = p_i / |a_i|; the global minimum is the face that is
/// cheapest to reach: dv_min = min_i p_i / |a_i|. The optimal impulse is along a_i, which
/// for the in-track face has a radial part 2(cos nt - 1)/n: in-track thrust alone
/// (memo Eq. 5-6) is close to optimal but never exactly optimal (see docs).

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/roots.hpp"
#include "cavoid/relative/cw.hpp"

namespace cavoid {

/// Closed-form box-exit manoeuvre at one burn time.
template <class Scalar>
struct BoxExitManoeuvre {
  /// Optimal impulse [m/s] in the CW frame at the burn (radial, in-track, cross-track).
  /// It exits through the + face of exit_axis; -dv_mps (the - face) costs the same.
  Vector3<Scalar> dv_mps;
  /// |dv_mps| [m/s].
  Scalar dv_norm_mps;
  /// The face reached: the axis with the smallest p_i / |a_i|.
  Axis exit_axis;
  /// d|dv| / d(t_before_tca) [m/s per s]: negative where waiting costs delta-v.
  Scalar ddv_dt_mps_per_s;
};

/// Largest orbit phase n t [rad] the checked functions accept. n t carries a rounding error
/// of about eps n t rad (eps = 2.2e-16), so at this limit the phase, hence sin(nt) and
/// cos(nt), is still known to 2.2e-7 rad; near 4.5e15 rad it has no correct digit at all
/// (cavoid-sweep --from-h 1e151 once printed dv_min = 0). 1e9 rad is 1.6e8 orbits:
/// 3e4 years in LEO, far beyond any CW propagation anyone means.
inline constexpr double max_burn_phase_rad = 1e9;

/// The speed of light (core/constants.hpp): a box exit needing an impulse at or above it is refused.
inline constexpr double speed_of_light_mps = constants::speed_of_light_mps;

/// Largest number of grid intervals box_exit_window_optimum scans per axis (each costs
/// two CW matrix evaluations, about 0.1 us): 1e7 keeps one call below a few seconds.
inline constexpr double max_window_grid_intervals = static_cast<double>(constants::max_rows);

namespace detail {
/// p_i / |a_i(t)| for each axis; +inf where the face cannot be reached (a_i = 0).
template <class Scalar>
Vector3<Scalar> face_costs_mps(const Matrix3<Scalar>& phi_rv, const ProximityBox& box) {
  Vector3<Scalar> cost;
  for (int i = 0; i < 3; ++i) {
    const Scalar row_norm = phi_rv.row(i).norm();
    cost(i) = row_norm > Scalar(0) ? Scalar(box.half_size_m(i)) / row_norm : std::numeric_limits<Scalar>::infinity();
  }
  return cost;
}

inline void check_box_exit_inputs(double n_radps, double t_before_tca_s, const ProximityBox& box) {
  require_positive("mean motion n [rad/s]", n_radps);
  require_positive("t_before_tca_s", t_before_tca_s);
  if (!(n_radps * t_before_tca_s <= max_burn_phase_rad))
    throw invalid_argument("t_before_tca_s = " + format_shortest(t_before_tca_s) + " s is invalid: the orbit phase n t = " +
                           format_shortest(n_radps * t_before_tca_s) + " rad exceeds " + format_shortest(max_burn_phase_rad) +
                           " rad, beyond which n t loses its precision (see max_burn_phase_rad)");
  box.validate();
}

/// The box must be smaller than the orbit: CW linearises about the reference orbit, and a
/// relative position of the orbit's size is far outside its domain.
inline void check_box_within_orbit(const CircularOrbit& orbit, const ProximityBox& box) {
  const double largest = box.half_size_m.maxCoeff();
  if (!(largest < orbit.semi_major_axis_m))
    throw invalid_argument("box half size " + format_shortest(largest) +
                           " m is not smaller than the orbit radius a = " + format_shortest(orbit.semi_major_axis_m) +
                           " m: linearised (CW) relative motion does not hold at that scale");
}

/// Results are checked, not only inputs: an impulse at or above the speed of light is an
/// input outside the physical domain (a burn too close to TCA for this box), and any other
/// non-finite number is an input beyond what double precision can represent here.
inline void check_box_exit_result(const BoxExitManoeuvre<double>& m, double t_before_tca_s) {
  if (!(m.dv_norm_mps < speed_of_light_mps))
    throw invalid_argument("t_before_tca_s = " + format_shortest(t_before_tca_s) +
                           " s is invalid: leaving the box needs dv = " + format_shortest(m.dv_norm_mps) +
                           " m/s, at or above the speed of light (" + format_shortest(speed_of_light_mps) +
                           " m/s); burn earlier");
  if (!m.dv_mps.allFinite() || !std::isfinite(m.ddv_dt_mps_per_s))
    throw invalid_argument("t_before_tca_s = " + format_shortest(t_before_tca_s) +
                           " s: the box-exit impulse or its time derivative overflows double precision for this "
                           "box and orbit (dv = " +
                           format_shortest(m.dv_norm_mps) + " m/s, d dv/dt = " + format_shortest(m.ddv_dt_mps_per_s) + " m/s per s)");
}
}  // namespace detail

/// Exact minimum-delta-v box exit for a burn t_before_tca_s (> 0) seconds before TCA on a
/// circular orbit of mean motion n_radps. Lean kernel: no argument checks.
template <class Scalar>
BoxExitManoeuvre<Scalar> box_exit_min_dv_unchecked(const Scalar& n_radps, const Scalar& t_before_tca_s,
                                                   const ProximityBox& box) {
  const Matrix3<Scalar> phi_rv = cw_phi_rv(n_radps, t_before_tca_s);
  const Vector3<Scalar> cost = detail::face_costs_mps(phi_rv, box);
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (cost(i) < cost(axis)) axis = i;
  const Vector3<Scalar> a = phi_rv.row(axis).transpose();
  const Scalar a2 = a.squaredNorm();
  const Scalar p = Scalar(box.half_size_m(axis));
  // d a / dt is row `axis` of Phi_vv (Phi_vv = d Phi_rv / dt); d(p/|a|)/dt = -p (a . a') / |a|^3.
  const Vector3<Scalar> a_dot = cw_phi_vv(n_radps, t_before_tca_s).row(axis).transpose();
  BoxExitManoeuvre<Scalar> m;
  m.dv_mps = (p / a2) * a;
  m.dv_norm_mps = cost(axis);
  m.exit_axis = static_cast<Axis>(axis);
  m.ddv_dt_mps_per_s = -p * a.dot(a_dot) / (a2 * std::sqrt(a2));
  return m;
}

/// Checked version of box_exit_min_dv_unchecked for double. Throws cavoid::invalid_argument
/// for a non-positive or non-finite mean motion, burn time or box size, a box not smaller
/// than the orbit radius, a phase n t beyond max_burn_phase_rad, and for a result that is
/// not physical or not finite (dv at or above the speed of light, an overflow): every
/// number it returns is finite.
inline BoxExitManoeuvre<double> box_exit_min_dv(const CircularOrbit& orbit, double t_before_tca_s,
                                                const ProximityBox& box) {
  orbit.validate();
  const double n = orbit.mean_motion_radps();
  detail::check_box_exit_inputs(n, t_before_tca_s, box);
  detail::check_box_within_orbit(orbit, box);
  const auto m = box_exit_min_dv_unchecked(n, t_before_tca_s, box);
  detail::check_box_exit_result(m, t_before_tca_s);
  return m;
}

/// The memo's "theoretical in-track manoeuvre", Eq. (6): the in-track-only impulse that
/// reaches the in-track face, |dv| = y_p / |4 sin(nt)/n - 3t| [m/s]. Eq. (6) as printed
/// gives the signed ydot_0, negative (retrograde) for n t > 1.2757; this returns the
/// magnitude, +inf where 4 sin(nt) = 3 nt (in-track thrust cannot move y at TCA there).
template <class Scalar>
Scalar intrack_theory_dv_mps(const Scalar& n_radps, const Scalar& t_before_tca_s, const Scalar& intrack_half_m) {
  using std::abs;
  using std::sin;
  const Scalar denominator = abs(Scalar(4) * sin(n_radps * t_before_tca_s) / n_radps - Scalar(3) * t_before_tca_s);
  return denominator > Scalar(0) ? intrack_half_m / denominator : std::numeric_limits<Scalar>::infinity();
}

/// Best burn time in a window and its manoeuvre.
struct BoxExitWindowOptimum {
  double t_before_tca_s;
  BoxExitManoeuvre<double> manoeuvre;
};

/// Exact optimum over the burn times of `window` (seconds before TCA).
///
/// Minimising p_i/|a_i(t)| is maximising f_i(t) = |a_i(t)|^2 / p_i^2, a trigonometric
/// polynomial in n t plus secular terms. Its critical points are bracketed on a grid of
/// grid_points_per_period points per orbit (at least 16; critical points of f_i are at
/// least about a quarter period apart) and refined by bisection (numerics/roots.hpp) on
/// df_i/dt to four ulps of t; the window's ends are candidates too.
/// Throws cavoid::invalid_argument for what box_exit_min_dv refuses, for a bad window, and
/// for a window needing more than max_window_grid_intervals grid intervals (the message
/// gives the count); cavoid::convergence_error if a bracketed critical point cannot be
/// refined (a slope that is not finite).
inline BoxExitWindowOptimum box_exit_window_optimum(const CircularOrbit& orbit, const BurnWindow& window,
                                                    const ProximityBox& box, int grid_points_per_period = 64) {
  orbit.validate();
  const double n = orbit.mean_motion_radps();
  window.validate();
  detail::check_box_exit_inputs(n, window.t_min_before_tca_s, box);
  detail::check_box_exit_inputs(n, window.t_max_before_tca_s, box);
  detail::check_box_within_orbit(orbit, box);
  if (grid_points_per_period < 16)
    detail::throw_invalid("grid_points_per_period", grid_points_per_period, "must be >= 16");
  const double t_min = window.t_min_before_tca_s, t_max = window.t_max_before_tca_s;

  // df_i/dt = 2 a_i . a_i' / p_i^2; its sign is all the bisection needs.
  auto slope = [n](int axis, double t) { return cw_phi_rv(n, t).row(axis).dot(cw_phi_vv(n, t).row(axis)); };
  std::vector<double> candidates{t_min, t_max};
  const double period = orbit.period_s();
  const double wanted = std::ceil(window.length_s() / period * grid_points_per_period);
  if (!(wanted <= max_window_grid_intervals))
    throw invalid_argument(
        "burn window of " + format_shortest(window.length_s()) + " s needs " + format_shortest(wanted) +
        " grid intervals at " + std::to_string(grid_points_per_period) + " per orbit, more than the limit of " +
        std::to_string(static_cast<long long>(max_window_grid_intervals)) + " (max_window_grid_intervals)");
  const int intervals = std::max(1, static_cast<int>(wanted));
  const double h = window.length_s() / intervals;
  for (int axis = 0; axis < 3; ++axis) {
    const auto axis_slope = [&slope, axis](double t) { return slope(axis, t); };
    double t_left = t_min;
    double s_left = axis_slope(t_left);
    for (int k = 1; k <= intervals; ++k) {
      const double t_right = k == intervals ? t_max : t_min + k * h;
      const double s_right = axis_slope(t_right);
      if (s_left > 0.0 && s_right <= 0.0) {  // a local maximum of f_axis is bracketed
        const RootResult root = bisect(axis_slope, t_left, s_left, t_right, s_right);
        if (!root.converged())
          throw convergence_error("box_exit_window_optimum: bisection on the " + std::string(axis_name(Axis(axis))) +
                                  " slope in [" + format_shortest(t_left) + ", " + format_shortest(t_right) +
                                  "] s ended with status " + root_status_name(root.status));
        candidates.push_back(root.x);
      }
      t_left = t_right;
      s_left = s_right;
    }
  }
  BoxExitWindowOptimum best{candidates.front(), box_exit_min_dv_unchecked(n, candidates.front(), box)};
  for (double t : candidates) {
    const auto m = box_exit_min_dv_unchecked(n, t, box);
    if (m.dv_norm_mps < best.manoeuvre.dv_norm_mps) best = {t, m};
  }
  detail::check_box_exit_result(best.manoeuvre, best.t_before_tca_s);
  return best;
}

}  // namespace cavoid
