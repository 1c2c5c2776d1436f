#pragma once
/// @file collision_rate.hpp
/// The pieces of Hall's collision-rate formulation (Hall, "Expected Collision Rates for
/// Tracked Satellites", JSR 58(3) 715-728, 2021; hereafter H21) shared by the 3-D Nc
/// (nc3d.hpp) and the curvilinear 2-D Nc (nc2d.hpp):
///
///  * each object's state at TCA is Gaussian in equinoctial elements (H21 Sec. III; the
///    covariance K P K^T with K = (dX/dE)^-1), so two-body motion keeps it Gaussian in E
///    while the Cartesian PDF curves;
///  * at a time t, each object's Cartesian PDF is linearised about an expansion point near
///    where the two position PDFs overlap most (the "peak overlap position", H21 Sec. IV),
///    found by fixed-point iteration; the relative state is then Gaussian with mean
///    (r_u, v_u) and covariance [A B^T; B C];
///  * the collision rate is the expected inward flux of relative states through the
///    sphere |r| = R (H21 Eqs. 14-20, with Coppola 2012a's velocity integral):
///      dNc/dt = R^2 \oint nu(r_hat) N3(R r_hat - r_u; A) dOmega,
///      nu = E[max(0, -v . r_hat) | r = R r_hat] = sigma / sqrt(2 pi) H(nu0 / (sigma sqrt 2)),
///      nu0 = r_hat . (v_u + B A^-1 (R r_hat - r_u)),  sigma^2 = r_hat^T (C - B A^-1 B^T) r_hat,
///      H(s) = exp(-s^2) - sqrt(pi) s erfc(s).
///    (re-derived: the conditional normal of v given r, and E[max(0, -x)] for x ~ N(m, s^2)
///    = s phi(m/s) - m Phi(-m/s)).
/// All quantities SI: m, m/s, s; frames inertial.

#include <optional>

#include "cavoid/astro/equinoctial.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// One object's state PDF at TCA: Gaussian in equinoctial elements.
struct EquinoctialGaussian {
  EquinoctialElements mean;
  Matrix6d covariance;  ///< in (n, af, ag, chi, psi, lambda_M) units
  Vector6d state;       ///< the Cartesian mean at TCA [m, m/s]
};

/// Maps a Cartesian mean state [m, m/s] and 6x6 inertial covariance [m^2, m^2/s, m^2/s^2]
/// to elements: Q = K P K^T, K = (dX/dE)^-1 at the mean. Empty for an unbound or
/// (prograde-frame) retrograde-equatorial orbit.
std::optional<EquinoctialGaussian> equinoctial_gaussian(const Vector6d& state, const Matrix6d& covariance_inertial,
                                                        double mu_m3ps2);

struct PeakOverlapOptions {
  /// Iterations before giving up (H21's default 100).
  int max_iterations = 100;
  /// Converged when the step of the overlap point, in the Mahalanobis metric of the overlap
  /// covariance widened by R^2 I, squared, is below this (H21 uses 1e-6).
  double md2_tolerance = 1e-6;
  /// Iterations after which the overlap point is averaged with the previous one to damp a
  /// slow or oscillating fixed point.
  int damping_after = 35;
  /// Position-covariance eigenvalues below (clip_factor R)^2 are raised to it (CARA's Fclip).
  double clip_factor = 1e-4;
};

/// The linearised relative state at a time t from TCA, about the peak overlap point.
struct LinearisedEncounter {
  bool converged = false;
  int iterations = 0;
  /// Why it failed: "" when converged; "unbound orbit" when an expansion state has
  /// energy >= 0 or e >= 1; "no convergence" when the iteration budget ran out.
  const char* failure = "";
  Vector3d overlap_point_m = Vector3d::Zero();  ///< the peak overlap position, inertial [m]
  Vector6d relative_mean = Vector6d::Zero();    ///< object 2 - object 1: r_u [m], v_u [m/s]
  Matrix6d relative_covariance = Matrix6d::Zero();
};

LinearisedEncounter linearise_encounter(double t_s, const EquinoctialGaussian& object1,
                                        const EquinoctialGaussian& object2, double hbr_m, double mu_m3ps2,
                                        const PeakOverlapOptions& options = {});

struct CollisionRateOptions {
  /// Relative accuracy of the unit-sphere integral.
  double relative_tolerance = 1e-6;
  /// Position-covariance eigenvalue clipping, as in PeakOverlapOptions.
  double clip_factor = 1e-4;
};

struct CollisionRate {
  double rate_per_s = 0.0;  ///< dNc/dt [1/s]
  /// The small-HBR limit pi R^2 N3(r_u; A) |v_u| (H21 Eq. 21) [1/s], for comparison.
  double small_hbr_rate_per_s = 0.0;
  /// Squared Mahalanobis distance of r_u (the HBR centre).
  double md2 = 0.0;
  int evaluations = 0;
  bool converged = true;
};

/// dNc/dt for a relative state ~ N(mean, covariance) (position, velocity; object 2 - object 1)
/// and a sphere of radius hbr_m at the origin: the flux integral above, over the unit sphere
/// by Gauss-Kronrod in u = cos(theta) about the pole along v_u - B A^-1 r_u (where the flux
/// factor nu has its kink when sigma -> 0; the integral is split there) and the periodic
/// trapezoid rule in the azimuth.
CollisionRate collision_rate(const Vector6d& mean, const Matrix6d& covariance, double hbr_m,
                             const CollisionRateOptions& options = {});

}  // namespace cavoid
