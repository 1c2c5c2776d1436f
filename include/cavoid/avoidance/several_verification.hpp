#pragma once
/// @file several_verification.hpp
/// Nonlinear verification and refinement of one burn planned for several conjunctions
/// (multi_conjunction_avoidance.hpp) with kepler or j2 dynamics: each conjunction verified
/// as for one CDM (burn_verification.hpp) by its own verifier, from its own CDM's TCA
/// state, at its own lead time t + offset_i; then, as for one conjunction, the burn is scaled
/// along its direction, dv = s dv_plan, with s from secant steps on the largest verified
/// violation max_i v_i(s) (first slope: the linear model's, of the conjunction binding in the
/// plan), until |max_i Pc_i / max_pc - 1| (or the miss ratio) is within the tolerance: every
/// conjunction then meets its requirement under the nonlinear dynamics and the binding one
/// holds it within the tolerance.
///
/// With the burn's execution error (execution_error.hpp; a max_pc requirement), each verified
/// Pc_i includes the burn's covariance mapped to conjunction i's TCA by its own problem's
/// transition map at its own lead t + offset_i, carried to the new TCA and projected into the
/// new encounter plane (include_execution_error, execution_error_verification.hpp, the step of
/// the one-FILE verification), and the scaling above runs on those Pc_i (or their aggregate).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/several_conjunctions.hpp"

namespace cavoid {

struct RefinedSeveralBurn {
  Vector3d dv_rtn_mps = Vector3d::Zero();  ///< the refined burn (RTN at the burn) [m/s]
  /// Per conjunction, at the refined burn (empty when the first verification failed).
  std::vector<VerifiedEncounter> encounters;
  int iterations = 0;  ///< verified evaluations beyond the first
  bool converged = false;
  std::string message;
  /// Largest verified Pc and smallest verified encounter-plane miss [m] over the conjunctions.
  double pc_max() const;
  double miss_min_m() const;
  /// The verified encounter of the conjunction with the largest violation (tca_shift_s of
  /// that one is what a plan row reports).
  const VerifiedEncounter& binding() const;
};

class SeveralBurnVerifier {
 public:
  /// One BurnVerifier per conjunction (make_verifier with the problem's model, so a J2
  /// reference is shared), for burns up to t_max_before_first_tca_s before the earliest TCA.
  /// Throws cavoid::invalid_argument for mismatched sizes or a bad conjunction.
  SeveralBurnVerifier(Dynamics dynamics, const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m,
                      const AvoidanceRequirement& requirement, int manoeuvring_object,
                      const SeveralConjunctions& several, double t_max_before_first_tca_s,
                      const VerificationOptions& options = {});

  std::size_t size() const { return verifiers_.size(); }

  /// Verifies and refines a burn t seconds before the earliest TCA (see the file comment).
  /// Never throws for a numerical failure: converged = false and message say why.
  RefinedSeveralBurn refine(double t_before_first_tca_s, const Vector3d& dv_plan_rtn_mps) const;
  /// The same with the total risk (aggregate_pc.hpp): the scaling's violation is
  /// ln(Pc_agg / max_pc) of the verified Pc_i, Pc_agg = 1 - prod(1 - Pc_i), until
  /// |Pc_agg / max_pc - 1| is within the tolerance (for a plan with --aggregate-pc).
  RefinedSeveralBurn refine_aggregate(double t_before_first_tca_s, const Vector3d& dv_plan_rtn_mps,
                                      double max_pc) const;
  /// refine and refine_aggregate with the burn's execution error in every verified Pc_i (see
  /// the file comment); error none() gives them exactly. Throws cavoid::invalid_argument for
  /// an error with a requirement other than max_pc.
  RefinedSeveralBurn refine_with_execution_error(double t_before_first_tca_s, const Vector3d& dv_plan_rtn_mps,
                                                 const ExecutionError& error) const;
  RefinedSeveralBurn refine_aggregate_with_execution_error(double t_before_first_tca_s, const Vector3d& dv_plan_rtn_mps,
                                                           double max_pc, const ExecutionError& error) const;

 private:
  /// Refuses an execution error when a requirement is not max_pc.
  void require_pc_for(const ExecutionError& error) const;
  /// Every conjunction verified at dv = s dv_plan (with the error in each Pc_i); false, with
  /// `failure` naming the conjunction, when one fails or finds no encounter.
  bool evaluate_all(double t, double s, const Vector3d& dv_plan, const ExecutionError& error,
                    std::vector<VerifiedEncounter>& encounters, std::string& failure) const;
  /// The linear model's d violation / d s of the conjunction with the largest verified violation.
  double binding_slope(double t, const Vector3d& dv_plan, const std::vector<VerifiedEncounter>& encounters) const;
  RefinedSeveralBurn refine_on(
      double t, const Vector3d& dv_plan, const ExecutionError& error,
      const std::function<double(const std::vector<VerifiedEncounter>&)>& combined_violation) const;

  std::vector<std::unique_ptr<BurnVerifier>> verifiers_;
  std::vector<AvoidanceProblem> problems_;
  std::vector<double> offsets_;
  VerificationOptions options_;
};

}  // namespace cavoid
