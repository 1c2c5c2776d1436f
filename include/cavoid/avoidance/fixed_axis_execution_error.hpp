#pragma once
/// @file fixed_axis_execution_error.hpp
/// The least burn along a fixed thrust axis with the burn's execution error in the Pc: dv = s u, u the axis (RTN at the
/// burn), s of either sign.
///
/// Along the axis the problem is 1-D and exact in its model: C_dv(s u) = s^2 C_dv(u)
/// (execution_error.hpp), so with a = A(t) u and q = A C_dv(u) A^T the Pc after the burn is
///   Pc(s) = Pc2D(m0 + s a, C0 + s^2 q)
/// and the violation g(s) = ln(Pc(s) / max_pc). Unlike the error-free case (fixed_axis_burn.hpp)
/// g is not proven concave in s (the covariance grows with s), so {g > 0} need not be one
/// interval. Method, on each sign of s: the ray's first crossing of ExecutionErrorPlanner::ray
/// (a geometric scan from s_ref scan_start_fraction by the factor scan_ratio, then the Illinois
/// method on the first sign change), s_ref the error-free fixed-axis end on that side
/// (FixedAxisPlanner's s_plus / s_minus); the burn is the smaller |s| of the two sides.
/// Certification: the burn is feasible (its Pc with the error is recomputed and checked); it is
/// the least |s| unless a feasible interval narrower than one scan step lies before the
/// crossing found. That is not excluded by a proof, so a found burn has status uncertified, as
/// every execution-error plan; the tests compare it with a dense 1-D scan. With no execution
/// error the planner returns FixedAxisPlanner's exact plan unchanged.

#include <memory>

#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"

namespace cavoid {

struct FixedAxisExecutionErrorOptions {
  /// The scan factor of each side's ray (2^(1/16): a 1-D search can afford a fine scan).
  double scan_ratio = 1.0442737824274138;
  /// Of the rays (scan_start_fraction, crossing tolerance, margin, Pc options).
  ExecutionErrorOptions ray{};
  /// Of the error-free plan (the scan's scale, and the whole answer without error).
  FixedAxisOptions axis{};
};

class FixedAxisExecutionErrorPlanner {
 public:
  /// Shares `problem` (a Pc requirement when the error is nonzero); axis_rtn is normalised.
  /// Throws cavoid::invalid_argument for a null problem, a zero axis, a bad error or options.
  FixedAxisExecutionErrorPlanner(std::shared_ptr<const AvoidanceProblem> problem, const Vector3d& axis_rtn,
                                 const ExecutionError& error, const FixedAxisExecutionErrorOptions& options = {});
  FixedAxisExecutionErrorPlanner(const AvoidanceProblem& problem, const Vector3d& axis_rtn, const ExecutionError& error,
                                 const FixedAxisExecutionErrorOptions& options = {});

  const AvoidanceProblem& problem() const { return exec_.problem(); }
  const Vector3d& axis() const { return axis_.axis(); }
  const ExecutionError& error() const { return exec_.error(); }

  /// The least |s| burn found t seconds before TCA (see the file comment): uncertified when
  /// found with an error; not_needed, ok or failed as FixedAxisPlanner without one; failed when
  /// neither side meets the threshold below the escape margin or the axis does not move the
  /// miss. Never throws for a numerical failure; invalid_argument for a t outside the domain.
  ExecutionErrorBurn plan_at(double t_before_tca_s) const;

 private:
  ExecutionErrorPlanner exec_;
  FixedAxisPlanner axis_;
  FixedAxisExecutionErrorOptions options_;
};

}  // namespace cavoid
