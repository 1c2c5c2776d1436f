#pragma once
/// @file deviation_propagation.hpp
/// The nonlinear deviation d = x - x_ref of a trajectory from a stored reference
/// (ReferenceTrajectory, astro/gravity.hpp), carried from d(tau0) to the reference's zero
/// time (TCA), without integrating an ODE: by variation of constants over the reference's own
/// stored transition matrices Phi(tau_k, 0). With A(tau) = [0 I; G(r(tau)) 0],
///   d' = A d + [0; N],   N = g(r + d_r) - g(r) - G(r) d_r   (the part of the gravity
///                                                          difference beyond first order),
///   d(0) = Phi(0, tau0) d0 + int_{tau0}^{0} Phi(0, s) [0; N(s, d(s))] ds,
///   Phi(0, s) [0; N] = [-Phi_rv(s, 0)^T N; Phi_rr(s, 0)^T N]
/// (Phi^-1 = -J Phi^T J, J = [0 I; -I 0]: point mass + J2 motion is Hamiltonian, G symmetric).
/// d(s) inside N by Picard iteration: pass 1 uses the linear d(s) = Phi(s, 0) w,
/// w = Phi(0, tau0) d0; pass p + 1 uses Phi(s, 0) (w + E_p(s)), E_p the running integral of
/// pass p. The integral runs over the stored nodes (every node_step_s, 30 s) with the
/// third-order cumulative rule h (5 f_k + 8 f_{k+1} - f_{k+2}) / 12 (the integrand oscillates at
/// the orbital frequency n and 2 n: local error ~ (2 n h)^4 / 24 of f, 1e-6 in LEO at 30 s);
/// the piece before the first node (< 30 s after an impulse, where d_r and so N are nearly 0)
/// by the trapezoid. The residual N is second order in d, so the iteration converges fast
/// while the deviation stays small against the orbit (|d| / r of 1e-4 after pass 2 leaves a
/// change of ~1e-8 m); when it has not settled after max_passes, converged = false and the
/// caller integrates instead (BurnVerifier falls back to CVODE).
///
/// Cost: ~100 flops per node and pass (72 h: 8640 nodes, 2-3 passes, ~1 ms), against ~110
/// CVODE steps per orbit for the same deviation at rtol 1e-9.

#include "cavoid/astro/gravity.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct DeviationOptions {
  /// Picard passes allowed (at least 2: the second is the first convergence check).
  int max_passes = 6;
  /// Converged when a pass moves the position deviation at zero time by at most this [m]:
  /// 1e-4 m moves a 2-D Pc by ~ (|miss| / sigma^2) 1e-4 m ~ 1e-4 relatively for sigma = 5 m,
  /// the smallest sigma of the bundled CDMs' encounter planes.
  double tolerance_m = 1e-4;
};

struct DeviationResult {
  Vector6d d = Vector6d::Zero();  ///< deviation at tau = 0: position [m], velocity [m/s], inertial
  bool converged = false;
  int passes = 0;
  double last_change_m = 0.0;  ///< |change of d_r(0)| in the last pass [m]
};

/// The deviation at tau = 0 of the trajectory whose deviation at tau0_s (-t_back <= tau0 <= 0,
/// seconds from the reference's zero time) is d0 (position [m], velocity [m/s], inertial).
/// Throws cavoid::invalid_argument for tau0 outside [-t_back, 0], non-finite d0 or bad options.
DeviationResult propagate_deviation(const ReferenceTrajectory& reference, double tau0_s, const Vector6d& d0,
                                    const DeviationOptions& options = {});

/// The deviation at tau1_s of the trajectory whose deviation at tau0_s is d0 (seconds from the
/// reference's zero time, both within its span; position [m], velocity [m/s], inertial), by
/// integrating the full nonlinear difference d'' = g(r + d_r) - g(r) with CVODE on d itself,
/// r the reference's C3 septic position (ReferenceTrajectory::smooth_position, 3e-6 m in LEO),
/// under `gravity`. The integration of d alone keeps the reference's own along-track error out
/// of d: propagating both states absolutely leaves each with the integrator's error (measured
/// 0.4 m over 7 h at rtol 1e-12), which does not cancel. tau1_s == tau0_s returns d0. Used by
/// BurnVerifier (before TCA, where propagate_deviation has not converged) and by
/// ModelReturnPlanner (after TCA). Throws what CvodeIntegrator throws.
Vector6d integrate_deviation(const ReferenceTrajectory& reference, const GravityModel& gravity, const Vector6d& d0,
                             double tau0_s, double tau1_s, double relative_tolerance, double absolute_tolerance_m);

}  // namespace cavoid
