#pragma once
/// @file burn_verification.hpp
/// Nonlinear verification and refinement of a planned burn: both objects propagated with
/// point-mass (+ J2) gravity (astro/gravity.hpp), the burn applied, the new TCA found as the
/// root of the range rate (r1 - r2) . (v1 - v2), and the miss and 2-D Pc recomputed in the
/// encounter plane at the new TCA, each object's CDM covariance (RTN at TCA) carried as the
/// same RTN matrix in that object's own RTN frame at the new TCA (encounter_geometry does the
/// rotation and the sum).
///
/// Refinement: where the verified Pc (or miss) misses the requirement by more than
/// relative_tolerance, the burn is scaled along its own direction, dv = s dv_plan, and s found
/// by Newton on the verified violation v(s) (ln(Pc / max_pc), or ln(min_miss / miss)): the first
/// step uses the linear model's slope dv/ds (the planner's Jacobian), later ones the secant of
/// the verified values. For a Pc threshold this is the natural 1-D correction: the linear
/// optimum's direction is first-order optimal, only its length carries the model error.

#include <memory>
#include <string>

#include "cavoid/astro/deviation_propagation.hpp"
#include "cavoid/astro/gravity.hpp"
#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct VerificationOptions {
  GravityModel gravity{};
  /// Of the reference trajectory (when the verifier integrates its own) and of the TCA search.
  PropagationOptions propagation{};
  /// Of the burn's nonlinear difference from the reference (CVODE, on the 6-vector of position
  /// [m] and velocity [m/s] differences): 1e-10 relative, 1e-9 absolute (m, m/s), far below the
  /// metre scale that moves Pc (covariances of 5-60 m).
  double deviation_relative_tolerance = 1e-9;
  double deviation_absolute_tolerance_m = 1e-9;
  /// The burn's deviation first by variation of constants over the stored reference
  /// (astro/deviation_propagation.hpp: no ODE, 0.01 ms at 1 h, 0.5 ms at 24 h); where its
  /// Picard iteration has not settled (large deviations at long leads) by the CVODE
  /// integration above. false: CVODE always.
  bool deviation_by_quadrature = true;
  DeviationOptions deviation{};
  /// |Pc / max_pc - 1| (or |miss / min_miss - 1|) accepted without refinement.
  double relative_tolerance = 1e-3;
  /// Verified propagations allowed beyond the first; each step changes s by at most a factor
  /// max_step_factor (a slow encounter whose plane turns can need a burn several times the
  /// linear one: CARA's 40376 at 48 h needs 8x).
  int max_iterations = 25;
  double max_step_factor = 10.0;
  /// The new TCA is searched within this many seconds of the CDM's TCA.
  double max_tca_shift_s = 1800.0;
};

/// The encounter after a burn under the nonlinear dynamics.
struct VerifiedEncounter {
  bool found = false;  ///< false: no range-rate root within max_tca_shift_s
  std::string message;
  double tca_shift_s = 0.0;            ///< new TCA - CDM TCA [s]
  Vector2d miss_m = Vector2d::Zero();  ///< encounter-plane miss at the new TCA [m]
  double miss_distance_m = 0.0;        ///< |r1 - r2| at the new TCA [m]
  double pc = 0.0, log_pc = 0.0;
  double violation = 0.0;  ///< ln(Pc / max_pc) or ln(min_miss / |miss|)
  Conjunction at_new_tca;  ///< both states at the new TCA, CDM covariances
  /// The manoeuvring object's state at the CDM's TCA after the burn (before the TCA search):
  /// the start of its return (avoidance/model_return.hpp).
  KeplerState manoeuvred_at_cdm_tca{Vector3d::Zero(), Vector3d::Zero()};
  /// Picard passes of the burn's deviation by variation of constants; 0: integrated by CVODE
  /// (no burn, quadrature off, or not converged).
  int deviation_passes = 0;
};

struct RefinedBurn {
  Vector3d dv_rtn_mps = Vector3d::Zero();  ///< the refined burn (RTN at the burn) [m/s]
  VerifiedEncounter encounter;             ///< at the refined burn
  int iterations = 0;                      ///< verified propagations beyond the first
  bool converged = false;
  std::string message;
};

class BurnVerifier {
 public:
  /// manoeuvring_object 1 or 2. The manoeuvring object's reference trajectory is integrated
  /// once over [-t_max_before_tca_s, 0] (or taken from `reference` when given, e.g. the J2
  /// model's, which must be for the same object and gravity). Throws cavoid::invalid_argument
  /// for a bad conjunction, HBR or requirement.
  BurnVerifier(const Conjunction& conjunction, double hbr_m, const AvoidanceRequirement& requirement,
               int manoeuvring_object, double t_max_before_tca_s, const VerificationOptions& options = {},
               std::shared_ptr<const ReferenceTrajectory> reference = nullptr);

  /// The encounter after dv_rtn_mps (RTN at the burn) t_before_tca_s seconds before TCA.
  VerifiedEncounter evaluate(double t_before_tca_s, const Vector3d& dv_rtn_mps) const;

  /// Verifies the planned burn and refines it (see the file comment). linear_slope is
  /// d violation / d s at s = 1 predicted by the linear model (<= 0 for a useful burn; NaN
  /// or 0: a secant from a second verified point is used instead). A zero burn is verified
  /// only. Never throws for a numerical failure: converged = false and message say why.
  RefinedBurn refine(double t_before_tca_s, const Vector3d& dv_plan_rtn_mps, double linear_slope) const;

  const VerificationOptions& options() const { return options_; }
  const ReferenceTrajectory& reference() const { return *reference_; }

 private:
  Conjunction conjunction_;
  double hbr_m_;
  AvoidanceRequirement requirement_;
  int object_;
  VerificationOptions options_;
  std::shared_ptr<const ReferenceTrajectory> reference_;
};

}  // namespace cavoid
