#pragma once
/// @file several_execution_error.hpp
/// One burn for several conjunctions of one manoeuvring object with the burn's execution error
/// in every Pc (the execution error and several conjunctions at once; the model of execution_error.hpp).
///
/// Model: the burn dv t seconds before the earliest TCA has the covariance C_dv(dv) (RTN at the
/// burn). Conjunction i maps it to its own TCA with its own transition map at its own lead time
/// t_i = t + offset_i (multi_conjunction_avoidance.hpp), A_i = A_i(t_i), so that
///   Pc_i(dv) = Pc2D(m_i0 + A_i dv, C_i0 + A_i C_dv(dv) A_i^T),
/// and the requirement is max_i Pc_i <= T, or with the total risk (aggregate_pc.hpp)
/// Pc_agg = 1 - prod_i (1 - Pc_i) <= T. (The Pc_i are each the expectation over the execution
/// error; their errors are correlated, being one burn's, and Pc_agg is the definition applied to
/// the expected Pc_i, as the CLI's pc_aggregate_after of a plan without error.)
///
/// Method, at a fixed burn time (ExecutionErrorPlanner's, execution_error_planner.hpp, with the
/// several-conjunction violation g(s u) = max_i ln(Pc_i / T) or ln(Pc_agg / T), + margin):
///  * free direction: each ray's first crossing (detail::first_crossing from s_ref
///    scan_start_fraction by scan_ratio), s_ref the |dv| of the error-free several-conjunction
///    plan (AggregatePcPlanner); the crossing minimised over the sphere by the shared multistart
///    (direction_search.hpp) from the error-free plan's direction, its opposite and
///    random_starts random directions;
///  * fixed axis (AggregatePcOptions::axis): the first crossing on each sign of s along the
///    axis (a 1-D problem, the scan factor axis_scan_ratio), the smaller |s| kept, as
///    FixedAxisExecutionErrorPlanner does.
/// The burn is recomputed and checked (every Pc_i with the error, and the requirement).
/// Certification: none (uncertified when found, as every execution-error plan): the multistart
/// is no proof over directions and a feasible dip narrower than one scan step can be missed.
/// With no error the error-free plan is returned unchanged.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/execution_error_planner.hpp"

namespace cavoid {

struct SeveralExecutionErrorOptions {
  /// Of the rays and the direction search (ExecutionErrorPlanner's defaults).
  ExecutionErrorOptions search{};
  /// Scan factor of each side's ray with a fixed axis (2^(1/16), as FixedAxisExecutionErrorOptions).
  double axis_scan_ratio = 1.0442737824274138;

  /// Throws cavoid::invalid_argument naming the value.
  void validate() const;
};

/// A several-conjunction burn with the execution error: the aggregate burn's fields, with each
/// conjunction's pc_after (and pc_aggregate_after) including the burn's covariance, and:
struct SeveralExecutionErrorBurn : AggregateAvoidanceBurn {
  /// Pc_i after the burn with the CDM covariance alone, in order (empty without a burn).
  std::vector<double> pc_after_without_error;
  /// |dv| of the error-free plan at the same time [m/s] (NaN if it failed).
  double dv_without_error_mps = std::numeric_limits<double>::quiet_NaN();
  /// Ray crossings computed (the cost of the search).
  int rays = 0;

  /// Largest of pc_after_without_error, or its aggregate (NaN when empty).
  double pc_after_without_error_max() const;
  double pc_aggregate_after_without_error() const;
};

class SeveralExecutionErrorPlanner {
 public:
  /// The conjunctions, HBRs [m], target and object as AggregatePcPlanner (whose options give
  /// the requirement's form, the fixed axis and the dynamics of the maps). Throws
  /// cavoid::invalid_argument as AggregatePcPlanner and for a bad error or options.
  SeveralExecutionErrorPlanner(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m,
                               double max_pc, int manoeuvring_object, const AggregatePcOptions& options,
                               const ExecutionError& error, const SeveralExecutionErrorOptions& search = {});

  const AggregatePcPlanner& error_free() const { return free_; }
  const ExecutionError& error() const { return error_; }
  std::size_t size() const { return free_.size(); }
  double max_pc() const { return free_.max_pc(); }
  double shortest_period_s() const { return free_.shortest_period_s(); }

  /// Pc_i with the execution error of dv, t seconds before the earliest TCA, in order.
  /// Throws cavoid::convergence_error when a Pc integral did not converge.
  std::vector<double> pc_after(double t_before_first_tca_s, const Vector3d& dv_rtn_mps) const;
  /// max_i Pc_i or Pc_agg of pc_after (the requirement's form).
  double requirement_pc(const std::vector<double>& pc) const;

  /// The least burn found (see the file comment): uncertified when found; not_needed when no
  /// burn is needed; failed (message says why) otherwise. Never throws for a numerical failure;
  /// invalid_argument unless t > 0.
  SeveralExecutionErrorBurn plan_at(double t_before_first_tca_s) const;
  /// No burn: not_needed, dv 0, after = before.
  SeveralExecutionErrorBurn unburnt(double t_before_first_tca_s) const;

 private:
  SeveralExecutionErrorBurn with_error(double t, const AggregateAvoidanceBurn& free) const;
  /// The found burn evaluated with the error and checked: uncertified, or failed.
  SeveralExecutionErrorBurn finish(double t, const Vector3d& dv, double dv_free, int rays,
                                   const std::string& method) const;
  SeveralExecutionErrorBurn evaluate(double t, const Vector3d& dv, SeveralExecutionErrorBurn burn) const;
  SeveralExecutionErrorBurn failed(double t, double dv_without_error_mps, std::string why) const;

  AggregatePcPlanner free_;
  ExecutionError error_;
  SeveralExecutionErrorOptions options_;
};

}  // namespace cavoid
