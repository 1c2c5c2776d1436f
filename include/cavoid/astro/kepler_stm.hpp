#pragma once
/// @file kepler_stm.hpp
/// Two-body propagation of a bound orbit in universal variables, with the exact 6x6
/// state-transition matrix Phi(t0 + dt, t0) = d(r, v)(t0 + dt) / d(r0, v0). Any e < 1, any
/// dt of either sign, many revolutions. SI units, any inertial frame.
///
/// Formulation (Battin 1999, An Introduction to the Mathematics and Methods of Astrodynamics,
/// §4.5 universal functions U_n(chi; alpha) and §9.7 the transition matrix from f and g; the
/// partials below are re-derived, not copied):
///  * alpha = 2 / r0 - v0^2 / mu (> 0 for an ellipse), sigma0 = r0 . v0 / sqrt(mu);
///  * Kepler's equation sqrt(mu) dt = r0 U1 + sigma0 U2 + U3, solved for chi (dF/dchi = r);
///  * r = r0 U0 + sigma0 U1 + U2; f = 1 - U2 / r0, g = (r0 U1 + sigma0 U2) / sqrt(mu),
///    fdot = -sqrt(mu) U1 / (r r0), gdot = 1 - U2 / r; (r, v) = (f r0 + g v0, fdot r0 + gdot v0);
///  * Phi = [f I, g I; fdot I, gdot I] + [r0; r0] grad(f, fdot) + [v0; v0] grad(g, gdot), the
///    scalar gradients taken through (|r0|, sigma0, alpha, chi), chi by implicit differentiation
///    of Kepler's equation, with dU_n/dchi = U_{n-1} (dU0/dchi = -alpha U1) and
///    dU_n/dalpha = -(chi U_{n+1} - n U_{n+2}) / 2 (from the Stumpff series).

#include "cavoid/astro/conic.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct KeplerStm {
  /// The state dt seconds after the initial one.
  KeplerState state;
  /// Phi(t0 + dt, t0), rows and columns ordered (r [m], v [m/s]).
  Matrix6d phi = Matrix6d::Identity();
  /// The universal anomaly chi [sqrt(m)] of the solution.
  double chi = 0.0;
};

/// State and transition matrix dt_s seconds from `initial` (dt may be negative) for mu > 0.
/// Throws cavoid::invalid_argument for a non-finite input, mu <= 0 or an orbit that is not an
/// ellipse (2 / r - v^2 / mu <= 0: parabolic or hyperbolic), and cavoid::convergence_error if
/// Kepler's equation does not converge (not seen: the bracket is exact).
KeplerStm kepler_stm(const KeplerState& initial, double mu_m3ps2, double dt_s);

/// The same state without the matrix (one Kepler solve).
KeplerState kepler_propagate(const KeplerState& initial, double mu_m3ps2, double dt_s);

}  // namespace cavoid
