#pragma once
/// @file cw_rendezvous.hpp
/// The Clohessy-Wiltshire two-impulse rendezvous with the origin: from a relative state at
/// the first burn, the two impulses that bring position AND velocity to zero T seconds
/// later, in closed form, with the transfer times at which it does not exist.
///
/// Derivation (from the STM blocks of cw.hpp). State [r, v] just before the first burn;
/// after it the velocity is w = v + dv_1. Arrival at the origin T later needs
/// Phi_rr(T) r + Phi_rv(T) w = 0, i.e. Phi_rv(T) dv_1 = -(Phi_rr(T) r + Phi_rv(T) v);
/// the arrival velocity Phi_vr(T) r + Phi_vv(T) w is then cancelled by dv_2 = -v_arrival.
///
/// Singular transfer times (Phi_rv(T) not invertible), theta = n T:
///  - in-plane (x, y): n^2 det = 8 - 8 cos theta - 3 theta sin theta
///        = 2 sin(theta/2) [8 sin(theta/2) - 3 theta cos(theta/2)],
///    zero at theta = 2 pi k (whole orbits; the radial position cannot be changed) and at
///    theta = 2 u_k, u_k the root of tan u = 3 u / 4 in (k pi, k pi + pi/2), k >= 1
///    (theta = 8.8387 rad = 1.4067 orbits first, then 2.4453, 3.4612, 4.4699, ... orbits,
///    tending to k + 1/2). tan u - 3u/4 increases on each branch, so there is exactly one u_k per
///    branch, and none below one orbit: every in-plane transfer shorter than one orbit works.
///  - out-of-plane (z): sin theta = 0, theta = k pi (every half orbit).
/// Detected by the reciprocal condition number of each plane's block (n-scaled), below
/// cw_rendezvous_singular_rcond. A plane whose state at the first burn is exactly zero needs
/// no impulse in that plane at any T, so its singular times do not apply (the common case:
/// an in-plane avoidance burn leaves z = zdot = 0 exactly, and the out-of-plane
/// singularities every half orbit are then irrelevant).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/roots.hpp"
#include "cavoid/relative/cw.hpp"

namespace cavoid {

/// A plane's transfer is singular when the reciprocal condition number of its block of
/// n Phi_rv(T) is below this. Near a singular T the impulse grows like 1 / rcond, and the
/// rounding of the solve leaves the arrival state off by about eps / rcond of the drift
/// (2e-10 here), so 1e-6 keeps the arrival within the 1e-9 that the tests require.
inline constexpr double cw_rendezvous_singular_rcond = 1e-6;

/// Reciprocal condition numbers (sigma_min / sigma_max, in [0, 1]) of the in-plane 2x2 and
/// the out-of-plane 1x1 block of n Phi_rv(T) (the latter |sin nT|: its largest size is 1).
struct CwTransferConditioning {
  double in_plane_rcond;
  double out_of_plane_rcond;
  /// n^2 det of the in-plane block, 8 - 8 cos nT - 3 nT sin nT (factored form, no cancellation).
  double in_plane_det_scaled;
};

template <class Scalar>
Scalar cw_in_plane_det_scaled(const Scalar& theta) {
  using std::cos;
  using std::sin;
  const Scalar half = theta / Scalar(2);
  const Scalar sh = sin(half);
  return Scalar(2) * sh * (Scalar(8) * sh - Scalar(3) * theta * cos(half));
}

inline CwTransferConditioning cw_transfer_conditioning(double n_radps, double transfer_s) {
  const double theta = n_radps * transfer_s;
  const double s = std::sin(theta);
  const double omc = detail::one_minus_cos(theta);
  const double det = cw_in_plane_det_scaled(theta);
  const double b = 4.0 * s - 3.0 * theta;
  const double frob2 = s * s + 8.0 * omc * omc + b * b;  // sigma_max^2 + sigma_min^2
  const double disc = std::sqrt(std::fmax(0.0, frob2 * frob2 - 4.0 * det * det));
  const double sigma_max2 = 0.5 * (frob2 + disc);
  return {sigma_max2 > 0.0 ? std::abs(det) / sigma_max2 : 0.0, std::abs(s), det};
}

/// The two impulses [m/s] of a rendezvous, each in the CW frame at its burn.
template <class Scalar>
struct CwRendezvousImpulses {
  Vector3<Scalar> dv_1_mps;
  Vector3<Scalar> dv_2_mps;
};

/// Lean kernel: the two impulses that take `state` [m, m/s] (just before the first burn) to
/// the origin at rest after transfer_s seconds. No checks: at a singular transfer time of a
/// plane with a non-zero state the result is not finite. A plane with an exactly zero state
/// gets zero impulses.
template <class Scalar>
CwRendezvousImpulses<Scalar> cw_rendezvous_unchecked(const Scalar& n_radps, const Vector6<Scalar>& state,
                                                     const Scalar& transfer_s) {
  const Matrix3<Scalar> p = cw_phi_rv(n_radps, transfer_s);
  const Matrix3<Scalar> q = cw_phi_rr(n_radps, transfer_s);
  const Vector3<Scalar> r = state.template head<3>();
  const Vector3<Scalar> v = state.template tail<3>();
  // Phi_rv(T) w = -Phi_rr(T) r, plane by plane (Phi_rv is block diagonal).
  const Vector3<Scalar> rhs = -(q * r);
  Vector3<Scalar> w = Vector3<Scalar>::Zero();
  if (r(0) != Scalar(0) || r(1) != Scalar(0) || v(0) != Scalar(0) || v(1) != Scalar(0)) {
    const Scalar det = p(0, 0) * p(1, 1) - p(0, 1) * p(1, 0);
    w(0) = (p(1, 1) * rhs(0) - p(0, 1) * rhs(1)) / det;
    w(1) = (p(0, 0) * rhs(1) - p(1, 0) * rhs(0)) / det;
  }
  if (r(2) != Scalar(0) || v(2) != Scalar(0)) w(2) = rhs(2) / p(2, 2);
  CwRendezvousImpulses<Scalar> out;
  out.dv_1_mps = w - v;
  // 0 - x rather than -x: no negative zeros in a plane without motion.
  out.dv_2_mps = Vector3<Scalar>::Zero() - (cw_phi_vr(n_radps, transfer_s) * r + cw_phi_vv(n_radps, transfer_s) * w);
  return out;
}

namespace detail {
inline bool in_plane_state_is_zero(const Vector6d& x) {
  return x(0) == 0.0 && x(1) == 0.0 && x(3) == 0.0 && x(4) == 0.0;
}
inline bool out_of_plane_state_is_zero(const Vector6d& x) { return x(2) == 0.0 && x(5) == 0.0; }

/// True when the transfer is singular for a plane whose state is not zero.
inline bool rendezvous_is_singular(const CwTransferConditioning& c, const Vector6d& state) {
  return (c.in_plane_rcond < cw_rendezvous_singular_rcond && !in_plane_state_is_zero(state)) ||
         (c.out_of_plane_rcond < cw_rendezvous_singular_rcond && !out_of_plane_state_is_zero(state));
}
}  // namespace detail

/// Checked rendezvous: throws cavoid::invalid_argument for a non-positive or non-finite
/// n or transfer time, a non-finite state, or a singular transfer time (see the file
/// comment; the message gives n T, the plane, its rcond and the threshold).
inline CwRendezvousImpulses<double> cw_rendezvous(double n_radps, const Vector6d& state, double transfer_s) {
  detail::require_positive("mean motion n [rad/s]", n_radps);
  detail::require_positive("transfer time [s]", transfer_s);
  for (int i = 0; i < 6; ++i) detail::require_finite("rendezvous start state component", state(i));
  const CwTransferConditioning c = cw_transfer_conditioning(n_radps, transfer_s);
  if (detail::rendezvous_is_singular(c, state)) {
    const bool in_plane = c.in_plane_rcond < cw_rendezvous_singular_rcond && !detail::in_plane_state_is_zero(state);
    throw invalid_argument("transfer time " + detail::format_value(transfer_s) +
                           " s (n T = " + detail::format_value(n_radps * transfer_s) +
                           " rad) is a singular CW rendezvous time: the " + (in_plane ? "in-plane" : "out-of-plane") +
                           " block of Phi_rv(T) has reciprocal condition number " +
                           detail::format_value(in_plane ? c.in_plane_rcond : c.out_of_plane_rcond) + " < " +
                           detail::format_value(cw_rendezvous_singular_rcond) +
                           (in_plane ? " (8 - 8 cos nT - 3 nT sin nT = " + detail::format_value(c.in_plane_det_scaled) +
                                           "; singular at whole orbits and where tan(nT/2) = 3 nT/8)"
                                     : " (sin nT = 0: every half orbit)"));
  }
  return cw_rendezvous_unchecked(n_radps, state, transfer_s);
}

/// Which block of Phi_rv a singular transfer time belongs to.
enum class CwPlane { in_plane, out_of_plane };

struct CwSingularTransfer {
  /// n T [rad].
  double phase_rad;
  CwPlane plane;
};

/// Every singular transfer phase n T in (0, max_phase_rad], ascending: in-plane 2 pi k and
/// 2 u_k (tan u_k = 3 u_k / 4, found by bisection to four ulps), out-of-plane k pi.
/// Throws cavoid::invalid_argument for a non-finite or negative bound or more than 1e6 phases,
/// cavoid::convergence_error if a bisection fails (not seen).
inline std::vector<CwSingularTransfer> cw_singular_transfer_phases(double max_phase_rad) {
  detail::require_non_negative("max_phase_rad", max_phase_rad);
  const double pi = constants::pi;
  if (max_phase_rad / pi > 1e6) detail::throw_invalid("max_phase_rad", max_phase_rad, "gives more than 1e6 phases");
  std::vector<CwSingularTransfer> out;
  for (int k = 1; k * pi <= max_phase_rad; ++k) {
    out.push_back({k * pi, CwPlane::out_of_plane});
    if (k % 2 == 0) out.push_back({k * pi, CwPlane::in_plane});
  }
  // 8 sin u - 6 u cos u has opposite signs at k pi and k pi + pi/2: one root between.
  const auto f = [](double u) { return 8.0 * std::sin(u) - 6.0 * u * std::cos(u); };
  for (int k = 1; 2.0 * k * pi < max_phase_rad; ++k) {
    const RootResult root = bisect(f, k * pi, (k + 0.5) * pi);
    if (!root.converged())
      throw convergence_error("cw_singular_transfer_phases: bisection for tan u = 3u/4 on branch " + std::to_string(k) +
                              " ended with status " + root_status_name(root.status));
    if (2.0 * root.x <= max_phase_rad) out.push_back({2.0 * root.x, CwPlane::in_plane});
  }
  std::sort(out.begin(), out.end(), [](const CwSingularTransfer& a, const CwSingularTransfer& b) {
    return a.phase_rad < b.phase_rad || (a.phase_rad == b.phase_rad && a.plane < b.plane);
  });
  return out;
}

/// The cost |dv_1| + |dv_2| [m/s] of the two-impulse CW return to the reference (relative
/// state zero) from the state x_tca at TCA, with burns t_1 and t_2 seconds after TCA
/// (coast to t_1, then the rendezvous of transfer t_2 - t_1). +inf, never a throw, where the
/// return does not exist: t_1 < 0, t_2 <= t_1, a singular transfer time for a plane that is
/// in motion, or a non-finite result. The one return cost of every restitution search.
inline double cw_return_cost_mps(double n_radps, const Vector6d& x_tca, double t_1_after_tca_s,
                                 double t_2_after_tca_s) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const double transfer = t_2_after_tca_s - t_1_after_tca_s;
  if (!(transfer > 0.0) || !(t_1_after_tca_s >= 0.0)) return infinity;
  const Vector6d x = cw_propagate(x_tca, n_radps, t_1_after_tca_s);
  if (detail::rendezvous_is_singular(cw_transfer_conditioning(n_radps, transfer), x)) return infinity;
  const auto imp = cw_rendezvous_unchecked(n_radps, x, transfer);
  const double cost = imp.dv_1_mps.norm() + imp.dv_2_mps.norm();
  return std::isfinite(cost) ? cost : infinity;
}

}  // namespace cavoid
