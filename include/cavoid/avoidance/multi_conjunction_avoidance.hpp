#pragma once
/// @file multi_conjunction_avoidance.hpp
/// One burn of a manoeuvring object that avoids several of its conjunctions at once: the
/// minimum-|dv| impulse at one burn epoch such that every conjunction meets its requirement,
/// each conjunction at its own lead time (its TCA minus the burn epoch).
///
/// Model: each conjunction is an AvoidanceProblem (avoidance_problem.hpp) of the same object, all with
/// the same burn: dv in the object's RTN frame at the burn, miss_i = m_i0 + A_i(t_i) dv,
/// t_i = t + offset_i, t the burn time before the EARLIEST TCA and offset_i = TCA_i - earliest
/// TCA >= 0. (Each problem uses its own model, by default the CW model of its own CDM's
/// state; for one object the vis-viva orbits agree to the accuracy of the CW model itself.)
///
/// Reduction (docs/conjunction.md, "Several conjunctions, one burn"): C_i = {dv : m_i0 + A_i dv
/// in S_i} (S_i = {v_i > 0}, convex) is an open convex cylinder whose axis is the null vector
/// n_i of A_i; the feasible set F is the complement of the union of the C_i: closed, not
/// convex. If 0 is not in F the minimiser is on the boundary of F (else a shorter multiple of
/// it is feasible), hence on the boundary of some C_i and outside every other C_j. The
/// boundary of C_i is {dv_p(alpha) + zeta n_i}: dv_p the minimum-norm preimage of the boundary
/// point b_i(alpha) of S_i (orthogonal to n_i), so |dv|^2 = |dv_p|^2 + zeta^2. On each such
/// line every other C_j is an open interval of zeta (convex set times line), found exactly by
/// 1-D root finding (v_j is concave along the line for the Pc requirement, a quadratic for
/// the miss requirement); the best zeta is the smallest-|zeta| point outside their union:
/// exact per line. The remaining 1-D minimisation over alpha (f_i(alpha) may be
/// discontinuous) is a dense grid per conjunction plus golden-section refinement of the best
/// grid minima, so the result is global to the grid resolution.
///
/// Certificate: F lies outside each C_i, so max_i (single-conjunction minimum of i), computed
/// by the certified ExactAvoidancePlanner, is a lower bound. When the burn attaining it is
/// feasible for every conjunction (no conflict) the result is the certified global minimum
/// (certified_global). Otherwise it is the best point of the grid search, checked for
/// feasibility and for the first-order (KKT) conditions of its active conjunctions; it is
/// not certified global (the lower bound is reported beside it).
///
/// Rank-1 A_i (burn times at whole orbital periods of conjunction i's lead time): C_i is a
/// slab between two planes; each plane is searched by lines through its point nearest 0 in
/// every direction of the plane (the same line machinery). A conjunction already meeting its
/// requirement still constrains: its C_i does not contain 0, but the burn must stay out of it.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/core/burn_window.hpp"

namespace cavoid {

struct MultiAvoidanceOptions {
  // Boundary angles per conjunction over [0, pi) (on a rank-1 conjunction, line directions
  // per boundary plane) and the margin are each problem's AvoidanceBoundaryOptions: the
  // grid's resolution is what the conflicting case's globality rests on.
  /// Grid local minima (over all conjunctions, the lowest first) refined by golden section.
  int refinements = 4;
  /// The lower bound certifies the result when they agree to this fraction.
  double certificate_gap = 1e-7;
  /// A conjunction is active at the burn when v_i >= -active_tolerance.
  double active_tolerance = 1e-6;
  /// KKT check: |dv + sum lambda_j grad v_j| <= kkt_tolerance |dv| with lambda_j >= 0 over
  /// the active conjunctions (loose for the same reason as ExactAvoidanceOptions).
  double kkt_tolerance = 1e-3;
  /// Use the single-conjunction minima as candidates, and return at once when the one
  /// attaining the lower bound is feasible for all. false: the grid search alone (for tests
  /// of the search; the lower bound is still computed and reported).
  bool lower_bound_shortcut = true;
  /// Options of the single-conjunction planners that give the lower bound.
  ExactAvoidanceOptions single{};
};

/// What the burn does to one of the conjunctions.
struct MultiConjunctionOutcome {
  /// This conjunction's lead time [s]: the burn time before its own TCA.
  double t_before_tca_s = 0.0;
  Vector2d miss_before_m = Vector2d::Zero();
  double pc_before = 0.0;
  Vector2d miss_after_m = Vector2d::Zero();
  double pc_after = 0.0;
  double log_pc_after = 0.0;
  double violation_after = 0.0;
};

/// One burn for several conjunctions (burn.hpp's fields; t_before_tca_s is the burn time
/// before the EARLIEST TCA). status ok: feasible for every conjunction and first-order
/// optimal (certified_global says whether also proven global); not_needed: every conjunction
/// already meets its requirement, dv = 0; uncertified: feasible, a check failed; failed: no
/// burn found.
struct MultiAvoidanceBurn : Burn {
  /// max_i of the single-conjunction minima [m/s]: no burn avoiding all can be smaller
  /// (when every single planner certified its minimum).
  double lower_bound_mps = 0.0;
  /// True when dv_norm_mps attains lower_bound_mps (within certificate_gap): proven global.
  bool certified_global = false;
  /// One entry per conjunction, in the planner's order.
  std::vector<MultiConjunctionOutcome> conjunctions;

  /// Largest pc_before / pc_after and smallest |miss_before| / |miss_after| over the
  /// conjunctions (pc_before_max NaN when one pc_before is NaN, not known; the miss ones
  /// +inf with no conjunctions).
  double pc_before_max() const;
  double pc_after_max() const;
  double miss_before_min_m() const;
  double miss_after_min_m() const;
};

class MultiConjunctionPlanner {
 public:
  /// problems[i] are conjunctions of the same manoeuvring object; the planner holds copies
  /// of *problems[i] (nothing must outlive it); tca_offsets_s[i] = TCA_i - earliest TCA [s]
  /// (finite, >= 0, one of them 0). Throws cavoid::invalid_argument for an empty list, a null
  /// problem, mismatched sizes, bad offsets, problems of different manoeuvring objects, or
  /// bad options.
  MultiConjunctionPlanner(std::vector<const AvoidanceProblem*> problems, std::vector<double> tca_offsets_s,
                          const MultiAvoidanceOptions& options = {});
  /// The same, sharing the problems.
  static MultiConjunctionPlanner shared(std::vector<std::shared_ptr<const AvoidanceProblem>> problems,
                                        std::vector<double> tca_offsets_s, const MultiAvoidanceOptions& options = {});
  /// The same, holding the problems given by value.
  static MultiConjunctionPlanner of(std::vector<AvoidanceProblem> problems, std::vector<double> tca_offsets_s,
                                    const MultiAvoidanceOptions& options = {});
  MultiConjunctionPlanner(MultiConjunctionPlanner&&) noexcept;
  MultiConjunctionPlanner& operator=(MultiConjunctionPlanner&&) noexcept;
  ~MultiConjunctionPlanner();
  MultiConjunctionPlanner(const MultiConjunctionPlanner&) = delete;
  MultiConjunctionPlanner& operator=(const MultiConjunctionPlanner&) = delete;

  std::size_t size() const { return problems_.size(); }
  const AvoidanceProblem& problem(std::size_t i) const { return *problems_[i]; }
  double tca_offset_s(std::size_t i) const { return offsets_[i]; }
  /// The shortest orbital period of the problems' CW models [s].
  double shortest_period_s() const;

  /// Minimum-|dv| burn t seconds before the earliest TCA. Throws cavoid::invalid_argument
  /// unless t > 0 (a burn at or after the earliest TCA); never throws for a numerical failure.
  MultiAvoidanceBurn plan_at(double t_before_first_tca_s) const;

  /// The burn of least |dv| over the window (seconds before the earliest TCA): plan_at on a
  /// grid of `step_s` (<= 1/32 of the shortest orbit if larger), then golden section around
  /// the best grid time (as ExactAvoidancePlanner::best_in).
  MultiAvoidanceBurn best_in(const BurnWindow& window, double step_s) const;

 private:
  struct Impl;
  struct Shared {};
  MultiConjunctionPlanner(Shared, std::vector<std::shared_ptr<const AvoidanceProblem>> problems,
                          std::vector<double> tca_offsets_s, const MultiAvoidanceOptions& options);
  std::vector<std::shared_ptr<const AvoidanceProblem>> problems_;
  std::vector<double> offsets_;
  MultiAvoidanceOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cavoid
