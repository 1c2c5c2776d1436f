#pragma once
/// @file avoidance.hpp
/// The linearised avoidance problem of one conjunction: what a burn of the manoeuvring object
/// does to the encounter-plane miss vector, and when the conjunction counts as avoided.
///
/// Model (docs/conjunction.md): a burn dv [m/s] in the manoeuvring object's RTN frame at the
/// burn (= the CW frame of a circular orbit with that object's vis-viva semi-major axis),
/// t seconds before TCA, displaces it at TCA by Phi_rv(t) dv in its RTN frame at TCA; the
/// encounter plane, relative velocity and covariance stay those of the original conjunction
/// (the short-term-encounter linearisation). The miss vector becomes m0 + P Phi_rv(t) dv with
/// P = s E^T M_k (E the encounter-plane axes, M_k the object's RTN-to-inertial rotation,
/// s = +1 for object 1, -1 for object 2, the relative position being r1 - r2).
///
/// "Violation" v(m) = ln(Pc(m) / max_pc), or ln(min_miss / |m|): the conjunction is avoided
/// when v <= 0. Both sets {v > 0} are convex: Pc(m) is the convolution of a Gaussian with a
/// disk indicator, both log-concave, hence log-concave (Prekopa); and it is centrally
/// symmetric with its maximum at m = 0.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

using Matrix23d = Eigen::Matrix<double, 2, 3>;

/// When a conjunction counts as avoided: Pc <= max_pc, or encounter-plane miss >= min_miss_m.
struct AvoidanceRequirement {
  enum class Kind { max_pc, min_miss };
  Kind kind = Kind::max_pc;
  double max_pc = 1e-4;
  double min_miss_m = 0.0;

  static AvoidanceRequirement pc_at_most(double max_pc) { return {Kind::max_pc, max_pc, 0.0}; }
  static AvoidanceRequirement miss_at_least(double min_miss_m) { return {Kind::min_miss, 1e-4, min_miss_m}; }

  /// Throws cavoid::invalid_argument: max_pc must be in (0, 1), min_miss_m finite and > 0.
  void validate() const;
};

/// One conjunction's linearised avoidance problem (see the file comment).
class AvoidanceProblem {
 public:
  /// manoeuvring_object is 1 or 2. Throws cavoid::invalid_argument for a bad conjunction,
  /// HBR, requirement or object, or an unbound (non-elliptic) orbit of the manoeuvring object.
  AvoidanceProblem(const Conjunction& conjunction, double hbr_m, const AvoidanceRequirement& requirement,
                   int manoeuvring_object, const Pc2dOptions& pc_options = {});

  const EncounterGeometry& geometry() const { return geometry_; }
  const Pc2dKernel& pc_kernel() const { return kernel_; }
  const AvoidanceRequirement& requirement() const { return requirement_; }
  int manoeuvring_object() const { return object_; }
  /// The manoeuvring object's CW model (circular orbit of its vis-viva semi-major axis).
  const CwTransitionModel& model() const { return model_; }
  /// Miss vector before any burn [m].
  const Vector2d& miss_before_m() const { return geometry_.miss_m; }
  /// P: encounter-plane miss change [m] per CW displacement at TCA [m] of the manoeuvring object.
  const Matrix23d& plane_from_cw() const { return plane_from_cw_; }
  /// A(t) = P Phi_rv(t): miss change [m] per burn [m/s] t seconds before TCA.
  Matrix23d miss_from_impulse(double t_before_tca_s) const {
    return plane_from_cw_ * model_.position_from_impulse(t_before_tca_s);
  }

  /// v(m) (see the file comment) and, if grad is non-null, dv/dm [1/m]. Throws
  /// cavoid::convergence_error naming the conjunction's source when the Pc integral did not
  /// converge: no decision is ever taken on an unconverged Pc.
  double violation(const Vector2d& miss_m, Vector2d* grad = nullptr) const;
  /// Pc at a miss vector; converged, or cavoid::convergence_error naming the source.
  Pc2dResult pc(const Vector2d& miss_m) const;
  /// Where the conjunction came from (Conjunction::source), for messages.
  const std::string& source() const { return source_; }
  /// True when the conjunction as given violates the requirement (a burn is needed).
  bool burn_needed() const { return violation(miss_before_m()) > 0.0; }

 private:
  EncounterGeometry geometry_;
  Pc2dKernel kernel_;
  AvoidanceRequirement requirement_;
  int object_;
  CwTransitionModel model_;
  Matrix23d plane_from_cw_;
  std::string source_;
};

}  // namespace cavoid
