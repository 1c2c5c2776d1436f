#pragma once
/// @file encounter_duration.hpp
/// Time bounds of a conjunction under linear relative motion (Coppola, "Evaluating the short
/// encounter assumption of the probability of collision formula", AAS 12-248, 2012, Eqs. 12-16):
/// the interval [tau0, tau1] about TCA outside of which a collision has probability below
/// gamma, and the orbital periods it is compared with. Used by the 2-D usage checks
/// (pc_usage.hpp) and to choose the Monte Carlo's propagation window (pc_monte_carlo.hpp).
///
/// Derivation (re-derived). Take the encounter frame x along the relative velocity v (speed
/// |v|), y along the in-plane part of the nominal miss m, z = x cross y. Under linear motion the
/// relative position is X0 + v t with X0 ~ N(m, A) (m_x = 0 at TCA). A point p of the
/// hard-body sphere |p| <= R is reached at t = (p_x - x0) / |v|. Given (y0, z0), x0 is normal
/// with mean b^T ((y0, z0) - m_yz) and variance sigma^2 = A_xx - b^T w, where w = A_yz,x and
/// b = A_yz,yz^-1 w (Coppola's Eqs. 5-6). A collision needs (y0, z0) = p_yz, so
///   |v| t = p_x - b^T p_yz + b^T m_yz - sigma xi,   xi ~ N(0, 1),
/// and p_x - b^T p_yz ranges over +-R sqrt(1 + |b|^2) on the sphere. All but a fraction gamma
/// of the Gaussian lies within |xi| <= sqrt(2) erfcinv(gamma), hence
///   tau0,1 = (b^T m_yz -+ R sqrt(1 + |b|^2) -+ sqrt(2) erfcinv(gamma) sigma) / |v|.
/// (Coppola's Eq. 16 bounds the leading end by R |b| rather than R sqrt(1 + |b|^2); the
/// symmetric form here contains his interval.)

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// CARA's (and Coppola's) default gamma for the encounter bounds: the collision probability
/// left outside [tau0, tau1].
inline constexpr double default_encounter_gamma = 1e-16;

struct EncounterTimeBounds {
  /// Start and end of the encounter [s from TCA] (tau0 < tau1); -inf/+inf for zero relative speed.
  double tau0_s = 0.0;
  double tau1_s = 0.0;
  /// sqrt(A_xx - b^T w) [m]: the along-velocity spread of the relative position given its
  /// encounter-plane components.
  double sigma_along_m = 0.0;
};

/// Coppola's bounds for relative position r_m [m] and velocity v_mps [m/s] (inertial, any
/// common sign convention), 3x3 relative position covariance a_m2 [m^2] (inertial), hard-body
/// radius hbr_m [m] and gamma in (0, 1). A non-positive-definite encounter-plane block is
/// clipped to (1e-4 HBR)^2 as the 2-D Pc does. Throws cavoid::invalid_argument for
/// non-finite input, hbr <= 0 or gamma outside (0, 1).
EncounterTimeBounds encounter_time_bounds(const Vector3d& r_m, const Vector3d& v_mps, const Matrix3d& a_m2,
                                          double hbr_m, double gamma = default_encounter_gamma);

/// Period [s] of the two-body orbit through (r, v) about mu (+inf if not bound).
double orbital_period_s(const Vector3d& r_m, const Vector3d& v_mps, double mu_m3ps2);

/// The inverse complementary error function for 0 < y < 2 (Newton on std::erfc, to rounding).
double erfc_inverse(double y);

}  // namespace cavoid
