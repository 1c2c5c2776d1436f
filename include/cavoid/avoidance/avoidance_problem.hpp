#pragma once
/// @file avoidance_problem.hpp
/// The linearised avoidance problem of one conjunction: what a burn of the manoeuvring object
/// does to the encounter-plane miss vector, and when the conjunction counts as avoided.
///
/// Model (docs/conjunction.md): a burn dv [m/s] in the manoeuvring object's RTN frame at the
/// burn, t seconds before TCA, displaces it at TCA by B(t) dv on its RTN axes at TCA, B(t)
/// the problem's LinearTransitionModel (relative/linear_transition_model.hpp; by default the
/// Clohessy-Wiltshire model of a circular orbit with the object's vis-viva semi-major axis,
/// B = Phi_rv). The encounter plane, relative velocity and covariance stay those of the
/// original conjunction (the short-term-encounter linearisation). The miss vector becomes
/// m0 + P B(t) dv with P = s E^T M_k (E the encounter-plane axes, M_k the object's
/// RTN-to-inertial rotation at TCA, s = +1 for object 1, -1 for object 2, the relative
/// position being r1 - r2).
///
/// "Violation" v(m) = ln(Pc(m) / max_pc), or ln(min_miss / |m|): the conjunction is avoided
/// when v <= 0. Both sets {v > 0} are convex: Pc(m) is the convolution of a Gaussian with a
/// disk indicator, both log-concave, hence log-concave (Prekopa); and it is centrally
/// symmetric with its maximum at m = 0.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/avoidance/avoidance_boundary.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

/// When a conjunction counts as avoided: Pc <= max_pc, or encounter-plane miss >= min_miss_m.
struct AvoidanceRequirement {
  enum class Kind { max_pc, min_miss };
  Kind kind = Kind::max_pc;
  double max_pc = 1e-4;
  double min_miss_m = 0.0;

  static AvoidanceRequirement pc_at_most(double max_pc) { return {Kind::max_pc, max_pc, 0.0}; }
  static AvoidanceRequirement miss_at_least(double min_miss_m) { return {Kind::min_miss, 1e-4, min_miss_m}; }

  /// Largest min_miss_m [m]: about an Earth radius. A miss that large is no longer a small
  /// displacement about the conjunction, which every transition model here linearises.
  static constexpr double max_min_miss_m = 6.4e6;

  /// Throws cavoid::invalid_argument: max_pc must be in (0, 1), min_miss_m finite, > 0 and at
  /// most max_min_miss_m.
  void validate() const;
};

/// One conjunction's linearised avoidance problem (see the file comment). A value: it owns
/// (shares) its model, and copies are independent.
/// The circle of the vis-viva semi-major axis of object `which` (1 or 2, named in messages),
/// the CW model's reference orbit. Throws cavoid::invalid_argument for an unbound orbit
/// (speed at or above the escape speed), naming the speed and the escape speed.
CircularOrbit vis_viva_orbit(const ConjunctionObject& object, int which);

class AvoidanceProblem {
 public:
  /// manoeuvring_object is 1 or 2. Throws cavoid::invalid_argument for a bad conjunction,
  /// HBR, requirement or object, or an unbound (non-elliptic) orbit of the manoeuvring object.
  /// The model is the default: CW about the circular orbit of the manoeuvring object's
  /// vis-viva semi-major axis (reference_orbit()).
  AvoidanceProblem(const Conjunction& conjunction, double hbr_m, const AvoidanceRequirement& requirement,
                   int manoeuvring_object, const Pc2dOptions& pc_options = {},
                   const AvoidanceBoundaryOptions& boundary_options = {});
  /// The same with the caller's model of the manoeuvring object's motion (any
  /// LinearTransitionModel; its TCA frame must be the object's RTN axes at TCA). Throws
  /// cavoid::invalid_argument for a null model, and as above.
  AvoidanceProblem(const Conjunction& conjunction, double hbr_m, const AvoidanceRequirement& requirement,
                   int manoeuvring_object, std::shared_ptr<const LinearTransitionModel> model,
                   const Pc2dOptions& pc_options = {}, const AvoidanceBoundaryOptions& boundary_options = {});

  const EncounterGeometry& geometry() const { return geometry_; }
  const Pc2dKernel& pc_kernel() const { return kernel_; }
  const AvoidanceRequirement& requirement() const { return requirement_; }
  int manoeuvring_object() const { return object_; }
  /// The model of the manoeuvring object's motion: impulse at the burn -> state change at TCA.
  const LinearTransitionModel& model() const { return *model_; }
  const std::shared_ptr<const LinearTransitionModel>& shared_model() const { return model_; }
  /// The circular orbit of the manoeuvring object's vis-viva semi-major axis (mu = WGS-84):
  /// the default model's orbit, and the reference of the CW return (restitution).
  const CircularOrbit& reference_orbit() const { return reference_orbit_; }
  /// (sqrt 2 - 1) n a of the reference orbit [m/s]: the least impulse that can unbind it (applied
  /// along the velocity). A burn this large is outside every linearised model here.
  double escape_margin_mps() const {
    return (std::sqrt(2.0) - 1.0) * reference_orbit().mean_motion_radps() * reference_orbit().semi_major_axis_m;
  }
  /// Miss vector before any burn [m].
  const Vector2d& miss_before_m() const { return geometry_.miss_m; }
  /// P: encounter-plane miss change [m] per displacement [m] of the manoeuvring object at TCA
  /// on its RTN axes at TCA (the model's TCA frame).
  const Matrix23d& plane_from_tca_rtn() const { return plane_from_tca_rtn_; }
  /// s M_k: change of the relative position or velocity (object 1 - object 2, inertial) per
  /// change of the manoeuvring object's on its RTN axes at TCA.
  const Matrix3d& relative_from_tca_rtn() const { return relative_from_tca_rtn_; }
  /// A(t) = P B(t): miss change [m] per burn [m/s] t seconds before TCA. Throws
  /// cavoid::invalid_argument for a t outside check_burn_time's domain.
  Matrix23d miss_from_impulse(double t_before_tca_s) const {
    check_burn_time(t_before_tca_s);
    return plane_from_tca_rtn_ * model_->position_from_impulse(t_before_tca_s);
  }
  /// Throws cavoid::invalid_argument unless t_before_tca_s is finite, >= 0 and its orbit phase
  /// n t (n of reference_orbit()) is at most max_burn_phase_rad (1e9 rad, box_exit.hpp):
  /// beyond it n t has no precision (without it --from-h 1e300 planned dv inf or 0, status ok).
  void check_burn_time(double t_before_tca_s) const;
  /// s M_k D(t) (dimensionless): change of the relative velocity at TCA (object 1 - object 2,
  /// inertial frame) [m/s] per burn [m/s] t seconds before TCA; for a Pc that follows the
  /// encounter's velocity (3-D Pc).
  Matrix3d relative_velocity_from_impulse(double t_before_tca_s) const {
    return relative_from_tca_rtn_ * model_->velocity_from_impulse(t_before_tca_s);
  }

  /// v(m) (see the file comment) and, if grad is non-null, dv/dm [1/m]. Throws
  /// cavoid::convergence_error naming the conjunction's source when the Pc integral did not
  /// converge: no decision is ever taken on an unconverged Pc (none defaults to 0).
  double violation(const Vector2d& miss_m, Vector2d* grad = nullptr) const;
  /// Pc at a miss vector; converged, or cavoid::convergence_error naming the source.
  Pc2dResult pc(const Vector2d& miss_m) const;
  /// Where the conjunction came from (Conjunction::source), for messages.
  const std::string& source() const { return source_; }
  /// True when the conjunction as given violates the requirement (a burn is needed).
  bool burn_needed() const { return violation(miss_before_m()) > 0.0; }
  /// The boundary of the violating set {v > 0}, built once by the constructor
  /// (avoidance_boundary.hpp): what every planner searches.
  const AvoidanceBoundary& boundary() const { return boundary_; }

 private:
  struct DefaultModel {};
  /// The constructor both public ones use: a null model means the default CW model.
  AvoidanceProblem(DefaultModel, const Conjunction& conjunction, double hbr_m, const AvoidanceRequirement& requirement,
                   int manoeuvring_object, std::shared_ptr<const LinearTransitionModel> model,
                   const Pc2dOptions& pc_options, const AvoidanceBoundaryOptions& boundary_options);

  EncounterGeometry geometry_;
  Pc2dKernel kernel_;
  AvoidanceRequirement requirement_;
  int object_;
  CircularOrbit reference_orbit_;
  std::shared_ptr<const LinearTransitionModel> model_;
  Matrix3d relative_from_tca_rtn_;
  Matrix23d plane_from_tca_rtn_;
  std::string source_;  // before boundary_, whose construction evaluates Pc
  AvoidanceBoundary boundary_;
};

}  // namespace cavoid
