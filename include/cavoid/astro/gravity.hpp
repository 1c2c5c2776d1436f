#pragma once
/// @file gravity.hpp
/// Earth gravity as point mass + J2 (zonal, pole = the inertial z axis, EME2000 here),
/// its gradient, and its numerical propagation with CVODE. SI units, inertial frame.
///
///   a = -mu r / r^3 - (3/2) J2 mu R^2 / r^5 [x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2), z (3 - 5 z^2/r^2)]
/// (Vallado 2013, Eq. 8-30, the gradient of the J2 term of the geopotential); the gradient
/// d a / d r is differentiated from it by hand and checked by finite differences in the tests.

#include <cstddef>
#include <vector>

#include "cavoid/astro/conic.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"

namespace cavoid {

struct GravityModel {
  /// EGM-96 / WGS-84 values, the required constants: mu [m^3/s^2], J2 (dimensionless,
  /// EGM-96 C20 = -4.84165371736e-4 unnormalised), equatorial radius R [m].
  double mu_m3ps2 = 3.986004418e14;
  double j2 = 1.08262668e-3;
  double radius_m = 6378137.0;

  static GravityModel two_body(double mu_m3ps2 = 3.986004418e14) { return {mu_m3ps2, 0.0, 6378137.0}; }
  /// Throws cavoid::invalid_argument for mu <= 0, a negative or non-finite J2, R <= 0.
  void validate() const;
};

/// Acceleration [m/s^2] at r [m].
Vector3d gravity_acceleration(const GravityModel& g, const Vector3d& r_m);
/// d a / d r [1/s^2] at r [m] (symmetric).
Matrix3d gravity_gradient(const GravityModel& g, const Vector3d& r_m);

/// Accuracy of the propagations: CVODE Adams, relative and absolute tolerances on the state
/// in scaled units (length |r0|, time sqrt(|r0|^3 / mu), so every component is O(1)).
struct PropagationOptions {
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-13;
};

/// The state dt_s seconds from `initial` (either sign). Throws cavoid::integration_error if
/// CVODE fails (e.g. the orbit enters the Earth's centre).
KeplerState propagate_gravity(const GravityModel& g, const KeplerState& initial, double dt_s,
                              const PropagationOptions& options = {});

/// The reference trajectory through a state at t = 0 (TCA) and its transition matrix
/// Phi(tau, 0), integrated once (state + 6x6 variational equations, 42 ODEs) with CVODE over
/// [-t_back_s, t_forward_s] and stored at nodes every node_step_s; between nodes both are
/// cubic Hermite interpolants of the stored values and their exact derivatives (y' = f(y)),
/// so the error is h^4 |y''''| / 384 ~ (n h)^4 / 384 relative: 2.4e-9 for h = 30 s in LEO
/// (2 cm in position; 5e-8 and 0.35 m at 60 s), measured in tests/astro/gravity.test.cpp.
class ReferenceTrajectory {
 public:
  /// Longest span t_back_s + t_forward_s stored [s]: 30 days (86 400 nodes at 30 s, ~30 MB).
  /// Plans are verified to 72 h (docs/dynamics.md); beyond days the carried covariance, not
  /// the dynamics, is the larger error, so a longer span is refused rather than stored.
  static constexpr double max_span_s = 30 * 86400.0;

  /// Throws cavoid::invalid_argument for a span that is negative, not finite or above max_span_s.
  ReferenceTrajectory(const GravityModel& g, const KeplerState& at_zero, double t_back_s, double t_forward_s,
                      double node_step_s = 30.0, const PropagationOptions& options = {});

  /// State at tau (seconds from TCA, -t_back <= tau <= t_forward): exact to the integrator's
  /// tolerance (a short CVODE run from the nearest node; a node's value directly).
  KeplerState state(double tau_s) const;
  /// Hermite-interpolated state and Phi(tau, 0) (see the class comment).
  KeplerState interpolated_state(double tau_s, Matrix6d* phi_from_zero = nullptr) const;
  /// Position [m] at tau by the septic Hermite interpolant of the node positions and their
  /// first three derivatives (v, g(r), G(r) v): C3 across nodes, error ~ (n h)^8 / 8! r,
  /// measured 3e-6 m in LEO at 30 s (the cubic one: 2 cm). For integrations whose right-hand
  /// side samples the reference (BurnVerifier's deviation).
  Vector3d smooth_position(double tau_s) const;
  const GravityModel& gravity() const { return gravity_; }
  double t_back_s() const { return t_back_; }
  double t_forward_s() const { return t_forward_; }
  const KeplerState& at_zero() const { return at_zero_; }

  /// The stored nodes: node k is at tau_k = node_time_s(k) = (k - zero_node()) node_step_s(),
  /// k = 0 .. node_count() - 1, and holds (r [m], v [m/s], Phi(tau_k, 0) column-major, SI):
  /// the integrator's values themselves, not interpolants.
  int node_count() const { return static_cast<int>(y_.size()); }
  int zero_node() const { return n_back_; }
  double node_step_s() const { return step_; }
  double node_time_s(int k) const { return (k - n_back_) * step_; }
  const Eigen::Matrix<double, 42, 1>& node(int k) const { return y_[static_cast<std::size_t>(k)]; }

 private:
  int node_index(double tau_s) const;  ///< nearest node, range-checked
  GravityModel gravity_;
  KeplerState at_zero_;
  double t_back_, t_forward_, step_;
  PropagationOptions options_;
  int n_back_ = 0;  ///< nodes tau_k = (k - n_back) step, k = 0 .. size - 1
  std::vector<Eigen::Matrix<double, 42, 1>> y_, dy_;
};

/// y' of the 42-vector (r, v, Phi column-major) under g.
void gravity_variational_rhs(const GravityModel& g, const double* y, double* dy);

}  // namespace cavoid
