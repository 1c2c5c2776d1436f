#pragma once
/// @file aggregate_pc.hpp
/// One burn for several conjunctions of one manoeuvring object with the total risk bounded:
/// Pc_agg = 1 - prod_i (1 - Pc_i) <= target (instead of each Pc_i <= target), and the same
/// planner restricted to a fixed thrust axis (fixed_axis_burn.hpp) for either requirement.
///
/// Free direction (docs/conjunction.md, "Total risk of several conjunctions"). The feasible set
/// F = {dv : Pc_agg(dv) <= T} is not convex (nor is the several-conjunction one). Two sets
/// bracket it: Pc_agg >= max_i Pc_i, so F lies inside F_T = {every Pc_i <= T}; and
/// 1 - (1 - T_eq)^N = T for T_eq = 1 - (1 - T)^(1/N), so F contains F_eq = {every Pc_i <= T_eq}.
/// Both are several-conjunction problems (multi_conjunction_avoidance.hpp), solved by its
/// planner: min over F_T is a lower bound (its certified single-conjunction bound when that
/// plan is not certified global), min over F_eq a feasible upper bound. If the F_T minimum is
/// itself in F it is the minimum (certified_global when the several-conjunction plan was).
/// Otherwise the minimum is searched locally by SLSQP (NLopt; min |dv|^2 / 2 subject to
/// ln(Pc_agg / T) <= 0, analytic gradient) from the F_eq minimum, from the F_T minimum
/// stretched along its direction into F, and from the best first feasible points of
/// direction_starts rays (a coarse multistart: F has one local minimum per way round each
/// conjunction's high-Pc set); the best end point is stretched into F if needed,
/// checked for the first-order condition (dv antiparallel to grad Pc_agg: status ok, else
/// uncertified), and certified_global only when it attains the lower bound within
/// certificate_gap. Between the bounds it is a local minimum, not a proven global one.
///
/// Fixed axis (dv = s u). Along the line each {Pc_i > c} is one interval of s (ln Pc_i is
/// concave along a line), found exactly: the maximum of the concave function by golden
/// section, then its two roots by fixed_axis_burn's bracketing and Illinois. With each
/// Pc_i <= T the feasible s are the complement of the union of the T-intervals, and the
/// least |s| on each side is exact (certified_global). With Pc_agg <= T the feasible set
/// along the line lies outside the union of the T-intervals (lower bound s_lb) and contains
/// the outside of the union of the T_eq-intervals (upper bound s_ub); [s_lb, s_ub] is scanned
/// at line_scan_points points for the first feasible one, bisected against the point before:
/// global to the scan's resolution, certified_global when s_lb itself is feasible.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// 1 - prod (1 - pc_i), computed as -expm1(sum log1p(-pc_i)) (no cancellation for small Pc).
/// Throws cavoid::invalid_argument for a pc outside [0, 1].
double aggregate_pc(const std::vector<double>& pc);

struct AggregatePcOptions {
  /// Of the several-conjunction planners giving the bounds (free direction).
  MultiAvoidanceOptions multi{};
  /// Pc_agg <= T rather than each Pc_i <= T (false without an axis: MultiConjunctionPlanner's
  /// plan itself, with the aggregate Pc reported).
  bool aggregate = true;
  /// A fixed thrust axis (RTN at the burn; normalised), or none for a free direction.
  std::optional<Vector3d> axis;
  /// Axis and aggregate: points of the scan of [s_lb, s_ub] on each side.
  int line_scan_points = 4096;
  /// The result attains the lower bound, hence is global, when within this fraction of it.
  double certificate_gap = 1e-7;
  /// First-order check: |dv / |dv| + grad / |grad|| at most this (loose, as
  /// MultiAvoidanceOptions::kkt_tolerance).
  double kkt_tolerance = 1e-3;
  /// Free direction: rays from 0 whose first feasible point (on ray_points points up to the
  /// upper bound) is found, and how many of the best of them start SLSQP besides the bounds'
  /// plans. 0 rays: the two bound starts only.
  int direction_starts = 64;
  int ray_points = 16;
  int slsqp_starts = 4;
  /// SLSQP: relative tolerance on dv and evaluation budget per start.
  double slsqp_xtol_rel = 1e-10;
  int slsqp_max_evaluations = 2000;
  /// The linear map of each conjunction (several_conjunctions.hpp): cw (the default, each
  /// problem's CW map), kepler or j2 from that CDM's TCA state, then for burns up to
  /// t_max_before_first_tca_s (> 0, needed for kepler and j2) before the earliest TCA.
  Dynamics dynamics = Dynamics::cw;
  double t_max_before_first_tca_s = 0.0;
};

/// A several-conjunction burn (MultiAvoidanceBurn's fields and per-conjunction outcomes) with
/// the aggregate Pc before and after.
struct AggregateAvoidanceBurn : MultiAvoidanceBurn {
  double pc_aggregate_before = 0.0;
  double pc_aggregate_after = 0.0;
  /// Free direction: |dv| of the F_eq plan (feasible upper bound) [m/s]; NaN when not computed.
  double upper_bound_mps = 0.0;
};

class AggregatePcPlanner {
 public:
  /// The conjunctions (of one manoeuvring object, several_conjunctions.hpp's checks), HBRs [m],
  /// the target max_pc of Pc_agg (or of each Pc_i with aggregate = false), the object (1, 2).
  /// Throws cavoid::invalid_argument as several_conjunctions and for bad options or target.
  AggregatePcPlanner(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m, double max_pc,
                     int manoeuvring_object, const AggregatePcOptions& options = {});
  AggregatePcPlanner(AggregatePcPlanner&&) noexcept;
  ~AggregatePcPlanner();

  std::size_t size() const;
  double max_pc() const { return max_pc_; }
  /// The several-conjunction planner with each Pc_i <= max_pc (its problems and offsets).
  const MultiConjunctionPlanner& each_planner() const;
  const AggregatePcOptions& options() const { return options_; }
  /// Warnings of several_conjunctions (e.g. an object without a designator).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The shortest orbital period of the problems [s] (for best_burn_in).
  double shortest_period_s() const;

  /// Pc_i after dv t seconds before the earliest TCA, in order.
  std::vector<double> pc_after(double t_before_first_tca_s, const Vector3d& dv_rtn_mps) const;
  /// Aggregate (or, with aggregate = false, the largest) Pc before any burn.
  double pc_before() const;

  /// The least burn t seconds before the earliest TCA (t > 0; see the file comment). Never
  /// throws for a numerical failure (status failed and the message say why).
  AggregateAvoidanceBurn plan_at(double t_before_first_tca_s) const;
  /// The same burn with nothing burnt: not_needed, dv 0, after = before.
  AggregateAvoidanceBurn unburnt(double t_before_first_tca_s) const;

 private:
  struct Impl;
  double max_pc_;
  AggregatePcOptions options_;
  std::vector<std::string> warnings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cavoid
