// Restitution for the Pc criterion; see pc_restitution.hpp.
//
// plan_pc_minimum_total: the boundary of the infeasible cylinder, dv(alpha, zeta), is scored on
// an alpha x zeta grid in one pass of the return-time grid (return_grid_minima); the best grid
// local minima are refined by BOBYQA in (alpha, zeta, t_1, t_2) with the closed-form return at
// fixed times, and each refined burn is finished with optimise_return (global over times).
#include "cavoid/avoidance/pc_restitution.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/burn_time_search.hpp"
#include "cavoid/numerics/roots.hpp"
#include "nlopt_from_origin.hpp"

namespace cavoid {

void PcRestitutionOptions::validate() const {
  return_search.validate();
  if (boundary_angles < 16) detail::throw_invalid("boundary_angles", boundary_angles, "must be >= 16");
  if (null_points < 5 || null_points % 2 == 0)
    detail::throw_invalid("null_points", null_points, "must be odd and >= 5 (zeta = 0 on the grid)");
  if (refinements < 1) detail::throw_invalid("refinements", refinements, "must be >= 1");
  if (max_evaluations_per_refinement < 20)
    detail::throw_invalid("max_evaluations_per_refinement", max_evaluations_per_refinement, "must be >= 20");
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

/// A rank-1 miss map A(t): the second singular value below this fraction of the first (as the
/// exact planner's rank-1 branch).
constexpr double rank_one_ratio = 1e-10;
/// A refined point closer than this (in grid steps) to its neighbourhood's edge sits on it.
constexpr double edge_tolerance_steps = 1e-6;
/// Re-centrings of a refinement that ends on its neighbourhood's edge in alpha or zeta.
constexpr int max_recentrings = 50;
/// The angle grid is doubled at most up to this many angles around the circle (2^16: arcs of
/// 1e-4 rad).
constexpr int max_boundary_angles = 65536;

/// The boundary of S = {v > 0} at the planner's angle alpha: the problem's AvoidanceBoundary
/// (avoidance_boundary.hpp; points at v = -margin, the one boundary root find).
class SetBoundary {
 public:
  explicit SetBoundary(const AvoidanceProblem& problem) : problem_(problem) {}

  /// The boundary point [m]; NaN when the root find fails. `guess` (whitened radius, <= 0 for
  /// none) is updated with the root.
  Vector2d point(double alpha, double& guess) const {
    const AvoidanceBoundary& boundary = problem_.boundary();
    const double rho = boundary.radius(problem_, alpha, guess);
    if (!std::isfinite(rho)) return Vector2d::Constant(nan_value);
    guess = rho;
    return boundary.point(alpha, rho);
  }

 private:
  const AvoidanceProblem& problem_;
};

/// The avoidance impulse that reaches boundary point b, plus zeta along the null direction.
struct BurnGeometry {
  Matrix23d a;
  Eigen::Matrix<double, 3, 2> pseudo_inverse;
  Vector3d null_direction;
  bool rank_one = false;

  explicit BurnGeometry(const Matrix23d& a_in) : a(a_in) {
    const Eigen::JacobiSVD<Matrix23d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vector2d s = svd.singularValues();
    rank_one = !(s(1) > rank_one_ratio * s(0));
    pseudo_inverse = svd.matrixV().leftCols<2>() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
    null_direction = svd.matrixV().col(2);
  }
  Vector3d impulse(const Vector2d& b, const Vector2d& m0, double zeta) const {
    return pseudo_inverse * (b - m0) + zeta * null_direction;
  }
};

/// The burn record for impulse dv at t, re-evaluated at TCA with the Pc kernel.
AvoidanceBurn assess(const AvoidanceProblem& problem, double t, const Vector3d& dv) {
  AvoidanceBurn burn = avoidance_burn_at(problem, t, dv);
  const bool feasible = burn.violation_after <= 0.0;
  burn.status = feasible ? AvoidanceStatus::ok : AvoidanceStatus::failed;
  burn.message = feasible ? "meets the requirement (chosen for the least total, not the least |dv|)"
                          : "violates the requirement (v = " + detail::format_value(burn.violation_after) + ")";
  return burn;
}

/// The plan for a burn: its optimal return from the state at TCA, the total and the status.
PcRestitutionPlan with_return(const AvoidanceProblem& problem, const AvoidanceBurn& burn, const ReturnWindow& window,
                              const ReturnSearchOptions& search) {
  PcRestitutionPlan plan;
  plan.burn = burn;
  ReturnAfterBurn after = return_after_burn(problem.reference_orbit(), burn, window, search);
  plan.return_optimum = std::move(after.return_optimum);
  plan.dv_total_mps = after.dv_total_mps;
  plan.status = plan.return_optimum.status;
  plan.message = "return: " + plan.return_optimum.message;
  if (burn.status == AvoidanceStatus::uncertified) {
    plan.status = worse_status(plan.status, PlanStatus::uncertified);
    plan.message = "avoidance burn uncertified: " + burn.message + "; " + plan.message;
  }
  // The keep-out: the requirement at TCA, which the return burns (after TCA) cannot change.
  if (burn.status != AvoidanceStatus::not_needed && !(burn.violation_after <= 0.0)) {
    plan.status = SolveStatus::failed;
    plan.message =
        "the avoidance burn leaves the requirement violated at TCA (v = " + detail::format_value(burn.violation_after) +
        ")";
  }
  return plan;
}

void check_inputs(double t, const ReturnWindow& window) {
  detail::require_positive("t_before_tca_s", t);
  window.validate();
}

/// BOBYQA around (alpha_0, zeta_0, t_1, t_2), each within one grid step.
struct JointRefinement {
  const SetBoundary* boundary;
  const BurnGeometry* geometry;
  Vector2d m0;
  double n, t, alpha_0, dalpha, zeta_0, dzeta, t_1, t_2, h, penalty;
  mutable double radius_guess;

  Vector3d impulse(double alpha, double zeta) const {
    const Vector2d b = boundary->point(alpha, radius_guess);
    return b.allFinite() ? geometry->impulse(b, m0, zeta) : Vector3d::Constant(nan_value);
  }
  double total(const double* z) const {
    const Vector3d dv = impulse(alpha_0 + z[0] * dalpha, zeta_0 + z[1] * dzeta);
    if (!dv.allFinite()) return penalty;
    const double r = cw_return_cost_mps(n, cw_state_at_tca_after_impulse(n, dv, t), t_1 + z[2] * h, t_2 + z[3] * h);
    return std::isfinite(r) ? dv.norm() + r : penalty;
  }
};

double joint_objective(unsigned, const double* z, double*, void* data) {
  return static_cast<const JointRefinement*>(data)->total(z);
}

struct RefinedBurn {
  Vector3d dv;
  bool on_edge;
};

/// Half-width of a refinement's neighbourhood, in grid steps of each variable.
constexpr double neighbourhood_steps = 2.0;

RefinedBurn refine(JointRefinement ctx, const ReturnWindow& window, int max_evaluations) {
  bool on_edge = true;
  Vector3d dv = ctx.impulse(ctx.alpha_0, ctx.zeta_0);
  const double w = neighbourhood_steps;
  for (int pass = 0; pass <= max_recentrings && on_edge; ++pass) {
    const double lo_1 = std::max(-w, (window.start_after_tca_s - ctx.t_1) / ctx.h);
    const double hi_1 = std::min(w, (window.end_after_tca_s - ctx.t_1) / ctx.h);
    const double lo_2 = std::max(-w, (window.start_after_tca_s - ctx.t_2) / ctx.h);
    const double hi_2 = std::min(w, (window.end_after_tca_s - ctx.t_2) / ctx.h);
    nlopt::opt opt(nlopt::LN_BOBYQA, 4);
    opt.set_lower_bounds({-w, -w, lo_1, lo_2});
    opt.set_upper_bounds({w, w, hi_1, hi_2});
    opt.set_min_objective(joint_objective, &ctx);
    opt.set_initial_step(0.25);
    opt.set_xtol_abs(1e-10);
    opt.set_ftol_rel(1e-15);
    opt.set_maxeval(max_evaluations);
    const std::vector<double> z = detail::minimise_from_origin(opt, [&](const double* x) { return ctx.total(x); });
    // On the neighbourhood's edge where that edge is not the window's: re-centre and go on.
    const auto at_edge = [&](double value, double lo, double hi) {
      return (lo == -w && value <= lo + edge_tolerance_steps) || (hi == w && value >= hi - edge_tolerance_steps);
    };
    on_edge = at_edge(z[0], -w, w) || at_edge(z[1], -w, w) || at_edge(z[2], lo_1, hi_1) || at_edge(z[3], lo_2, hi_2);
    ctx.alpha_0 += z[0] * ctx.dalpha;
    ctx.zeta_0 += z[1] * ctx.dzeta;
    ctx.t_1 += z[2] * ctx.h;
    ctx.t_2 += z[3] * ctx.h;
    dv = ctx.impulse(ctx.alpha_0, ctx.zeta_0);
  }
  return {dv, on_edge};
}

}  // namespace

PcRestitutionPlan plan_pc_avoidance_then_return(const ExactAvoidancePlanner& planner, double t_before_tca_s,
                                                const ReturnWindow& window, const ReturnSearchOptions& options) {
  check_inputs(t_before_tca_s, window);
  options.validate();
  return plan_pc_return_after_burn(planner.problem(), planner.plan_at(t_before_tca_s), window, options);
}

PcRestitutionPlan plan_pc_return_after_burn(const AvoidanceProblem& problem, const AvoidanceBurn& burn,
                                            const ReturnWindow& window, const ReturnSearchOptions& options) {
  check_inputs(burn.t_before_tca_s, window);
  options.validate();
  if (!plan_has_burn(burn.status)) {
    PcRestitutionPlan plan;
    plan.burn = burn;
    plan.message = "no avoidance burn: " + burn.message;
    return plan;
  }
  return with_return(problem, burn, window, options);
}

namespace {

/// The boundary points of the joint search: a uniform circle of angles, doubled until at least
/// `wanted` of them have |dv_p(alpha)| < J_0 (only those can beat J_0; the rest of the circle
/// is skipped), so the arc that matters is resolved however narrow it is.
struct BoundaryCircle {
  std::vector<Vector2d> points;
  std::vector<double> radii;
  int angles = 0;
};

BoundaryCircle boundary_circle(const SetBoundary& boundary, const BurnGeometry& geometry, const Vector2d& m0,
                               double j_0, int wanted) {
  BoundaryCircle c;
  c.angles = wanted;
  for (;;) {
    // After a doubling the even angles are the previous grid's: only the odd ones are new.
    std::vector<Vector2d> previous_points = std::move(c.points);
    std::vector<double> previous_radii = std::move(c.radii);
    c.points.assign(static_cast<std::size_t>(c.angles), Vector2d::Constant(nan_value));
    c.radii.assign(static_cast<std::size_t>(c.angles), -1.0);
    double guess = -1.0;
    int useful = 0;
    for (int k = 0; k < c.angles; ++k) {
      if (!previous_points.empty() && k % 2 == 0) {
        c.points[k] = previous_points[k / 2];
        guess = c.radii[k] = previous_radii[k / 2];
      } else {
        c.points[k] = boundary.point(2.0 * constants::pi * k / c.angles, guess);
        c.radii[k] = guess;
      }
      if (c.points[k].allFinite() && geometry.impulse(c.points[k], m0, 0.0).norm() < j_0) ++useful;
    }
    if (useful >= wanted || c.angles >= max_boundary_angles) return c;
    c.angles *= 2;
  }
}

/// The totals |dv| + return cost on the alpha x zeta grid (+inf where |dv| >= J_0 cannot beat
/// J_0), scored in one pass of the return-time grid, with each point's return times.
struct JointGrid {
  int nulls = 0;
  double dzeta = 0.0;
  std::vector<double> totals;
  std::vector<std::pair<double, double>> times;
  long candidates = 0;
  double zeta_of(int l) const { return (l - (nulls - 1) / 2) * dzeta; }
};

JointGrid joint_grid(const BoundaryCircle& circle, const BurnGeometry& geometry, const Vector2d& m0, double n, double t,
                     double j_0, double dv_min, const CircularOrbit& orbit, const ReturnWindow& window,
                     const PcRestitutionOptions& options) {
  JointGrid g;
  g.nulls = options.null_points;
  // |zeta| <= |dv| <= J and |dv_p(alpha)| >= |dv_min| bound zeta by zeta_max = sqrt(J_0^2 - |dv_min|^2).
  const double zeta_max = std::sqrt(std::max(0.0, j_0 * j_0 - dv_min * dv_min));
  g.dzeta = 2.0 * zeta_max / (g.nulls - 1);
  std::vector<Vector6d> states;
  std::vector<int> index_of_state;
  g.totals.assign(static_cast<std::size_t>(circle.angles) * g.nulls, infinity);
  for (int k = 0; k < circle.angles; ++k) {
    if (!circle.points[k].allFinite()) continue;
    for (int l = 0; l < g.nulls; ++l) {
      const Vector3d dv = geometry.impulse(circle.points[k], m0, g.zeta_of(l));
      if (!(dv.norm() < j_0)) continue;  // J >= |dv|: cannot beat J_0
      states.push_back(cw_state_at_tca_after_impulse(n, dv, t));
      index_of_state.push_back(k * g.nulls + l);
      g.totals[static_cast<std::size_t>(k) * g.nulls + l] = dv.norm();
    }
  }
  const std::vector<ReturnGridMinimum> grid = return_grid_minima(orbit, states, window, options.return_search);
  g.times.assign(g.totals.size(), {nan_value, nan_value});
  for (std::size_t s = 0; s < grid.size(); ++s) {
    const auto idx = static_cast<std::size_t>(index_of_state[s]);
    g.totals[idx] += grid[s].cost_mps;
    g.times[idx] = {grid[s].t_1_after_tca_s, grid[s].t_2_after_tca_s};
  }
  g.candidates = static_cast<long>(states.size());
  return g;
}

/// Local minima of the grid: no lower 8-neighbour (alpha cyclic, zeta bounded), lowest first.
std::vector<std::pair<double, int>> grid_minima(const JointGrid& g, int angles) {
  std::vector<std::pair<double, int>> minima;
  const int nulls = g.nulls;
  for (int k = 0; k < angles; ++k)
    for (int l = 0; l < nulls; ++l) {
      const double c = g.totals[static_cast<std::size_t>(k) * nulls + l];
      if (!std::isfinite(c)) continue;
      bool is_min = true;
      for (int dk = -1; dk <= 1 && is_min; ++dk)
        for (int dl = -1; dl <= 1 && is_min; ++dl) {
          const int kk = (k + dk + angles) % angles, ll = l + dl;
          if ((dk != 0 || dl != 0) && ll >= 0 && ll < nulls && g.totals[static_cast<std::size_t>(kk) * nulls + ll] < c)
            is_min = false;
        }
      if (is_min) minima.push_back({c, k * nulls + l});
    }
  std::sort(minima.begin(), minima.end());
  return minima;
}

struct RefinementOutcome {
  int refined = 0;
  bool best_on_edge = false;  ///< the chosen refinement still on its neighbourhood's edge
};

/// Refines the best grid minima (at most options.refinements); each refined burn is re-checked
/// and finished with its full return, and replaces `best` when its total is lower.
RefinementOutcome refine_grid_minima(const AvoidanceProblem& problem, const SetBoundary& boundary,
                                     const BurnGeometry& geometry, const Vector2d& m0, double t,
                                     const BoundaryCircle& circle, const JointGrid& grid,
                                     const std::vector<std::pair<double, int>>& minima, const ReturnWindow& window,
                                     const PcRestitutionOptions& options, PcRestitutionPlan& best) {
  const CircularOrbit& orbit = problem.reference_orbit();
  const double n = orbit.mean_motion_radps();
  const auto& search = options.return_search;
  const double dalpha = 2.0 * constants::pi / circle.angles;
  const int intervals = return_grid_intervals(orbit, window, search);
  const double h = window.length_s() / intervals;
  const int nulls = grid.nulls;
  RefinementOutcome out;
  for (std::size_t c = 0; c < minima.size() && c < static_cast<std::size_t>(options.refinements); ++c, ++out.refined) {
    const int k = minima[c].second / nulls, l = minima[c].second % nulls;
    const auto [t_1, t_2] = grid.times[static_cast<std::size_t>(minima[c].second)];
    const JointRefinement ctx{&boundary,
                              &geometry,
                              m0,
                              n,
                              t,
                              k * dalpha,
                              dalpha,
                              grid.zeta_of(l),
                              grid.dzeta,
                              t_1,
                              t_2,
                              h,
                              1e6 * minima[c].first + 1.0,
                              circle.radii[k]};
    const RefinedBurn r = refine(ctx, window, options.max_evaluations_per_refinement);
    if (!r.dv.allFinite()) continue;
    const AvoidanceBurn burn = assess(problem, t, r.dv);
    if (burn.status != AvoidanceStatus::ok) continue;  // infeasible after rounding: dropped
    PcRestitutionPlan plan = with_return(problem, burn, window, search);
    if (plan.status != SolveStatus::failed && plan.dv_total_mps < best.dv_total_mps) {
      best = std::move(plan);
      out.best_on_edge = r.on_edge;
    }
  }
  return out;
}

/// The joint search's resolution and counts on `best`, and its message in front of the plan's.
void describe_joint_search(PcRestitutionPlan& best, const JointGrid& grid, double dalpha, std::size_t minima,
                           const RefinementOutcome& r) {
  best.grid_candidates = grid.candidates;
  best.alpha_step_rad = dalpha;
  best.zeta_step_mps = grid.dzeta;
  std::ostringstream why;
  why << "joint search: " << grid.candidates << " boundary candidates (angles of " << dalpha << " rad x " << grid.nulls
      << " null offsets of " << grid.dzeta << " m/s), " << minima << " grid minima, " << r.refined << " refined";
  if (r.best_on_edge) {
    best.status = worse_status(best.status, PlanStatus::uncertified);
    why << "; the chosen refinement is still on its neighbourhood's edge after " << max_recentrings
        << " re-centrings: raise boundary_angles or null_points";
  }
  best.message = why.str() + "; " + best.message;
}

}  // namespace

PcRestitutionPlan plan_pc_minimum_total(const ExactAvoidancePlanner& planner, double t_before_tca_s,
                                        const ReturnWindow& window, const PcRestitutionOptions& options) {
  check_inputs(t_before_tca_s, window);
  options.validate();
  const double t = t_before_tca_s;
  const AvoidanceProblem& problem = planner.problem();
  const CircularOrbit& orbit = problem.reference_orbit();
  const double n = orbit.mean_motion_radps();

  PcRestitutionPlan best = plan_pc_avoidance_then_return(planner, t, window, options.return_search);
  if (best.burn.status == AvoidanceStatus::not_needed || best.status == SolveStatus::failed) return best;
  const BurnGeometry geometry(problem.miss_from_impulse(t));
  if (geometry.rank_one) {
    best.status = worse_status(best.status, PlanStatus::uncertified);
    best.message =
        "rank-1 miss map at this burn time (a whole number of orbits): joint search not done, the "
        "minimum-|dv| burn and its return; " +
        best.message;
    return best;
  }
  // The grid stage: boundary points, the alpha x zeta grid of totals and its local minima.
  const double j_0 = best.dv_total_mps;
  const Vector2d m0 = problem.miss_before_m();
  const SetBoundary boundary(problem);
  const BoundaryCircle circle = boundary_circle(boundary, geometry, m0, j_0, options.boundary_angles);
  const double dalpha = 2.0 * constants::pi / circle.angles;
  const JointGrid grid = joint_grid(circle, geometry, m0, n, t, j_0, best.burn.dv_norm_mps, orbit, window, options);
  const std::vector<std::pair<double, int>> minima = grid_minima(grid, circle.angles);
  // The refinement stage.
  const RefinementOutcome r =
      refine_grid_minima(problem, boundary, geometry, m0, t, circle, grid, minima, window, options, best);
  describe_joint_search(best, grid, dalpha, minima.size(), r);
  return best;
}

PcRestitutionPlan plan_pc_best_time_by_total(const ExactAvoidancePlanner& planner, const BurnWindow& window,
                                             double step_s, const ReturnWindow& return_window,
                                             const ReturnSearchOptions& options) {
  window.validate();
  detail::require_positive("burn-time step [s]", step_s);
  return_window.validate();
  options.validate();
  const auto plan_at = [&](double t) { return plan_pc_avoidance_then_return(planner, t, return_window, options); };
  if (window.is_fixed()) return plan_at(window.t_min_before_tca_s);
  const BurnTimeScan scan = burn_time_scan(window, step_s, planner.problem().reference_orbit().period_s());
  const auto score = [](const PcRestitutionPlan& p) {
    return p.status == SolveStatus::failed ? infinity : p.dv_total_mps;
  };
  return best_over_burn_times(scan, plan_at, score,
                              [](const PcRestitutionPlan& p) { return p.burn.status == AvoidanceStatus::not_needed; });
}

}  // namespace cavoid
