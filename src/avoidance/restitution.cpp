// Restitution after a collision-avoidance burn; see restitution.hpp.
//
// optimise_return runs three steps: the closed-form cost on a grid of (t_1, T) built from
// per-t_1 states and per-T linear maps (grid_cost_rows), the local minima of that grid
// (collect_grid_minima), and the BOBYQA refinement of the best of them with its
// certificate (refine). plan_minimum_total scans avoidance directions on the same time grid
// in one pass (direction_grid), refines the best in (phi, t_1, t_2) and finishes each
// candidate with optimise_return.
#include "cavoid/avoidance/restitution.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <sstream>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "cavoid/impulsive/box_exit.hpp"

namespace cavoid {

void ReturnWindow::validate(const std::string& what) const {
  detail::require_non_negative((what + ": start_after_tca_s (a return cannot start before TCA)").c_str(),
                               start_after_tca_s);
  detail::require_finite((what + ": end_after_tca_s").c_str(), end_after_tca_s);
  if (!(end_after_tca_s > start_after_tca_s))
    throw invalid_argument(what + " is empty: end_after_tca_s = " + detail::format_value(end_after_tca_s) +
                           " s is not after start_after_tca_s = " + detail::format_value(start_after_tca_s) + " s");
}

void ReturnSearchOptions::validate() const {
  if (grid_points_per_period < 8)
    detail::throw_invalid("grid_points_per_period", grid_points_per_period, "must be >= 8");
  if (min_grid_intervals < 4) detail::throw_invalid("min_grid_intervals", min_grid_intervals, "must be >= 4");
  if (max_grid_intervals < min_grid_intervals)
    detail::throw_invalid("max_grid_intervals", max_grid_intervals, "must be >= min_grid_intervals");
  if (refine_candidates < 1) detail::throw_invalid("refine_candidates", refine_candidates, "must be >= 1");
  if (max_evaluations_per_refinement < 10)
    detail::throw_invalid("max_evaluations_per_refinement", max_evaluations_per_refinement, "must be >= 10");
}

void RestitutionOptions::validate() const {
  return_search.validate();
  if (direction_grid_points < 12)
    detail::throw_invalid("direction_grid_points", direction_grid_points, "must be >= 12");
  if (direction_refinements < 1) detail::throw_invalid("direction_refinements", direction_refinements, "must be >= 1");
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// A refined minimum closer than this to its neighbourhood's edge (in grid steps) sits on it.
constexpr double edge_tolerance_steps = 1e-6;

/// The position at TCA is re-checked against the box with this relative margin: the joint
/// plan scales its impulse onto the face, exact up to a few roundings.
constexpr double keep_out_relative_tolerance = 1e-12;

double drift_scale_m(double n, const Vector6d& x) { return x.head<3>().norm() + x.tail<3>().norm() / n; }

void require_finite_state(const Vector6d& x) {
  for (int i = 0; i < 6; ++i) detail::require_finite("state at TCA component", x(i));
}

/// |dv_1| + |dv_2| of the return at (t_1, t_2) after TCA; +inf when t_2 <= t_1 or singular.
struct ReturnCost {
  double n;
  Vector6d x_tca;
  mutable long evaluations = 0;

  double operator()(double t_1, double t_2) const {
    ++evaluations;
    return cw_return_cost_mps(n, x_tca, t_1, t_2);
  }
};

CwReturn make_return(double n, const Vector6d& x_tca, double t_1, double t_2) {
  const Vector6d x = cw_propagate(x_tca, n, t_1);
  const auto imp = cw_rendezvous_unchecked(n, x, t_2 - t_1);
  CwReturn r;
  r.t_1_after_tca_s = t_1;
  r.t_2_after_tca_s = t_2;
  r.dv_1_mps = imp.dv_1_mps;
  r.dv_2_mps = imp.dv_2_mps;
  r.dv_total_mps = imp.dv_1_mps.norm() + imp.dv_2_mps.norm();
  r.drift_scale_m = drift_scale_m(n, cw_propagate(x_tca, n, t_2));
  return r;
}

/// dv_1 = -K r - v and dv_2 = -L r for the state [r, v] at t_1: the return after a transfer
/// T, as matrices of T alone (K = Phi_rv^-1 Phi_rr, L = Phi_vr - Phi_vv K). A plane with a
/// zero state gets zero blocks (its singular times do not matter).
struct TransferMap {
  bool usable = false;
  Matrix3d k = Matrix3d::Zero();
  Matrix3d l = Matrix3d::Zero();
};

TransferMap transfer_map(double n, double transfer, bool in_plane_active, bool out_of_plane_active) {
  TransferMap m;
  const CwTransferConditioning c = cw_transfer_conditioning(n, transfer);
  if ((in_plane_active && c.in_plane_rcond < cw_rendezvous_singular_rcond) ||
      (out_of_plane_active && c.out_of_plane_rcond < cw_rendezvous_singular_rcond))
    return m;
  const Matrix3d p = cw_phi_rv(n, transfer);
  Matrix3d p_inv = Matrix3d::Zero();
  if (in_plane_active) {
    const double det = p(0, 0) * p(1, 1) - p(0, 1) * p(1, 0);
    p_inv(0, 0) = p(1, 1) / det;
    p_inv(0, 1) = -p(0, 1) / det;
    p_inv(1, 0) = -p(1, 0) / det;
    p_inv(1, 1) = p(0, 0) / det;
  }
  if (out_of_plane_active) p_inv(2, 2) = 1.0 / p(2, 2);
  m.k = p_inv * cw_phi_rr(n, transfer);
  m.l = cw_phi_vr(n, transfer) - cw_phi_vv(n, transfer) * m.k;
  m.usable = m.k.allFinite() && m.l.allFinite();
  return m;
}

struct GridMinimum {
  double cost;
  int i;  // t_1 = start + i h
  int j;  // T = j h
};

/// The grid's local minima: cost(i, j) for t_1 = start + i h (0 <= i < N), T = j h
/// (1 <= j <= N - i), three rows at a time (memory O(N), not O(N^2)).
std::vector<GridMinimum> collect_grid_minima(double n, const Vector6d& x_tca, double start, double h, int intervals,
                                             long& evaluations) {
  const bool in_plane = !detail::in_plane_state_is_zero(x_tca);
  const bool out_of_plane = !detail::out_of_plane_state_is_zero(x_tca);
  std::vector<TransferMap> maps(static_cast<std::size_t>(intervals) + 1);
  for (int j = 1; j <= intervals; ++j) maps[j] = transfer_map(n, j * h, in_plane, out_of_plane);
  const Matrix6d step = cw_stm(n, h);
  Vector6d x = cw_propagate(x_tca, n, start);
  // Row i holds cost(i, j) at index j; index 0 and j > N - i are +inf (no transfer).
  auto row_of = [&](const Vector6d& state, int i, std::vector<double>& row) {
    std::fill(row.begin(), row.end(), infinity);
    const Vector3d r = state.head<3>(), v = state.tail<3>();
    for (int j = 1; j <= intervals - i; ++j) {
      if (!maps[j].usable) continue;
      const double cost = (maps[j].k * r + v).norm() + (maps[j].l * r).norm();
      row[j] = std::isfinite(cost) ? cost : infinity;
    }
    evaluations += intervals - i;
  };
  const std::size_t width = static_cast<std::size_t>(intervals) + 2;
  std::vector<double> prev(width, infinity), cur(width), next(width, infinity);
  row_of(x, 0, cur);
  std::vector<GridMinimum> minima;
  for (int i = 0; i < intervals; ++i) {
    // States at successive t_1 by one fixed STM step: exact up to rounding (group property).
    if (i + 1 < intervals) {
      x = step * x;
      row_of(x, i + 1, next);
    } else {
      std::fill(next.begin(), next.end(), infinity);
    }
    for (int j = 1; j <= intervals - i; ++j) {
      const double c = cur[j];
      if (!std::isfinite(c)) continue;
      bool is_min = true;
      for (int dj = -1; dj <= 1 && is_min; ++dj) {
        const std::size_t jj = static_cast<std::size_t>(j + dj);
        if (prev[jj] < c || next[jj] < c || (dj != 0 && cur[jj] < c)) is_min = false;
      }
      if (is_min) minima.push_back({c, i, j});
    }
    std::swap(prev, cur);
    std::swap(cur, next);
  }
  return minima;
}

struct RefineContext {
  const ReturnCost* cost;
  double c_1, c_2, h, penalty;
};

double refine_objective(unsigned, const double* x, double*, void* data) {
  const auto* ctx = static_cast<const RefineContext*>(data);
  const double f = (*ctx->cost)(ctx->c_1 + x[0] * ctx->h, ctx->c_2 + x[1] * ctx->h);
  return std::isfinite(f) ? f : ctx->penalty;
}

struct Refined {
  double cost, t_1, t_2;
  bool on_cell_edge;
};

/// BOBYQA inside [t_i -+ h] clipped to the window, in steps of h, from (t_1, t_2).
Refined refine_in_cell(const ReturnCost& cost, const ReturnWindow& window, double t_1, double t_2, double start_cost,
                       double h, int max_evaluations) {
  RefineContext ctx{&cost, t_1, t_2, h, 1e6 * start_cost + 1.0};
  const double lo_1 = std::max(-1.0, (window.start_after_tca_s - t_1) / h);
  const double hi_1 = std::min(1.0, (window.end_after_tca_s - t_1) / h);
  const double lo_2 = std::max(-1.0, (window.start_after_tca_s - t_2) / h);
  const double hi_2 = std::min(1.0, (window.end_after_tca_s - t_2) / h);
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({lo_1, lo_2});
  opt.set_upper_bounds({hi_1, hi_2});
  opt.set_min_objective(refine_objective, &ctx);
  opt.set_initial_step(0.125);
  opt.set_xtol_abs(1e-10);
  opt.set_ftol_rel(1e-15);
  opt.set_maxeval(max_evaluations);
  std::vector<double> x{0.0, 0.0};
  double f = start_cost;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // roundoff_limited and friends: NLopt keeps the best point it saw in x.
    f = refine_objective(2, x.data(), nullptr, &ctx);
  }
  if (!(f <= start_cost)) {  // never worse than the point it started from
    x = {0.0, 0.0};
    f = start_cost;
  }
  // On the edge of the cell neighbourhood, where that edge is not the window's edge.
  const auto on_edge = [](double value, double lo, double hi) {
    return (lo == -1.0 && value <= lo + edge_tolerance_steps) || (hi == 1.0 && value >= hi - edge_tolerance_steps);
  };
  return {f, t_1 + x[0] * h, t_2 + x[1] * h, on_edge(x[0], lo_1, hi_1) || on_edge(x[1], lo_2, hi_2)};
}

/// A minimum that runs into the edge of its neighbourhood (a valley running across cells)
/// is followed by re-centring the neighbourhood on it, up to max_recentrings times.
constexpr int max_recentrings = 50;

Refined refine(const ReturnCost& cost, const ReturnWindow& window, double t_1, double t_2, double grid_cost, double h,
               int max_evaluations) {
  Refined r = refine_in_cell(cost, window, t_1, t_2, grid_cost, h, max_evaluations);
  for (int k = 0; k < max_recentrings && r.on_cell_edge; ++k)
    r = refine_in_cell(cost, window, r.t_1, r.t_2, r.cost, h, max_evaluations);
  return r;
}

}  // namespace

int return_grid_intervals(const CircularOrbit& orbit, const ReturnWindow& window, const ReturnSearchOptions& options) {
  orbit.validate();
  window.validate();
  options.validate();
  const double length = window.length_s();
  const double wanted = std::ceil(length / orbit.period_s() * options.grid_points_per_period);
  if (wanted > options.max_grid_intervals)
    throw invalid_argument(
        "return window of " + detail::format_value(length) + " s (" + detail::format_value(length / orbit.period_s()) +
        " orbits) needs " + detail::format_value(wanted) +
        " grid intervals, more than max_grid_intervals = " + std::to_string(options.max_grid_intervals));
  return std::max(options.min_grid_intervals, static_cast<int>(wanted));
}

CwReturn cw_return(const CircularOrbit& orbit, const Vector6d& state_at_tca, double t_1_after_tca_s,
                   double t_2_after_tca_s) {
  orbit.validate();
  const double n = orbit.mean_motion_radps();
  require_finite_state(state_at_tca);
  detail::require_non_negative("t_1_after_tca_s (the return cannot start before TCA)", t_1_after_tca_s);
  detail::require_finite("t_2_after_tca_s", t_2_after_tca_s);
  if (!(t_2_after_tca_s > t_1_after_tca_s))
    throw invalid_argument("t_2_after_tca_s = " + detail::format_value(t_2_after_tca_s) +
                           " s is not after t_1_after_tca_s = " + detail::format_value(t_1_after_tca_s) + " s");
  // cw_rendezvous throws for a singular transfer time, with the numbers.
  cw_rendezvous(n, cw_propagate(state_at_tca, n, t_1_after_tca_s), t_2_after_tca_s - t_1_after_tca_s);
  return make_return(n, state_at_tca, t_1_after_tca_s, t_2_after_tca_s);
}

ReturnOptimum optimise_return(const CircularOrbit& orbit, const Vector6d& state_at_tca, const ReturnWindow& window,
                              const ReturnSearchOptions& options) {
  orbit.validate();
  require_finite_state(state_at_tca);
  window.validate();
  options.validate();
  const double n = orbit.mean_motion_radps();
  const double length = window.length_s();
  ReturnOptimum out;
  out.grid_intervals = return_grid_intervals(orbit, window, options);
  if (state_at_tca.isZero(0.0)) {
    out.status = SolveStatus::ok;
    out.message = "zero state at TCA: no return needed";
    out.manoeuvre = make_return(n, state_at_tca, window.start_after_tca_s, window.end_after_tca_s);
    return out;
  }
  const double h = length / out.grid_intervals;
  std::vector<GridMinimum> minima =
      collect_grid_minima(n, state_at_tca, window.start_after_tca_s, h, out.grid_intervals, out.grid_evaluations);
  if (minima.empty()) {
    out.message = "no grid point of the return window is a usable (non-singular) transfer";
    return out;
  }
  const std::size_t keep = std::min(minima.size(), static_cast<std::size_t>(options.refine_candidates));
  std::partial_sort(minima.begin(), minima.begin() + static_cast<std::ptrdiff_t>(keep), minima.end(),
                    [](const GridMinimum& a, const GridMinimum& b) { return a.cost < b.cost; });
  const ReturnCost cost{n, state_at_tca};
  Refined best{infinity, 0.0, 0.0, false};
  for (std::size_t c = 0; c < keep; ++c) {
    const double t_1 = window.start_after_tca_s + minima[c].i * h;
    const double t_2 = std::min(window.end_after_tca_s, t_1 + minima[c].j * h);
    const Refined r = refine(cost, window, t_1, t_2, minima[c].cost, h, options.max_evaluations_per_refinement);
    if (r.cost < best.cost) best = r;
  }
  out.refinement_evaluations = cost.evaluations;
  out.manoeuvre = make_return(n, state_at_tca, best.t_1, best.t_2);
  std::ostringstream why;
  why << minima.size() << " grid minima on " << out.grid_intervals << " intervals of " << h << " s, best " << keep
      << " refined";
  if (best.on_cell_edge) {
    out.status = SolveStatus::uncertified;
    why << "; the best refined minimum is still on the edge of its neighbourhood after re-centring (t_1 = " << best.t_1
        << " s, t_2 = " << best.t_2 << " s): the grid may be too coarse, raise grid_points_per_period";
  } else {
    out.status = SolveStatus::ok;
  }
  out.message = why.str();
  return out;
}

std::vector<ReturnGridMinimum> return_grid_minima(const CircularOrbit& orbit,
                                                  const std::vector<Vector6d>& states_at_tca,
                                                  const ReturnWindow& window, const ReturnSearchOptions& options) {
  orbit.validate();
  for (const Vector6d& x : states_at_tca) require_finite_state(x);
  const int intervals = return_grid_intervals(orbit, window, options);
  const double n = orbit.mean_motion_radps();
  const double h = window.length_s() / intervals;
  const Eigen::Index count = static_cast<Eigen::Index>(states_at_tca.size());
  std::vector<ReturnGridMinimum> best(states_at_tca.size());
  if (count == 0) return best;
  bool in_plane = false, out_of_plane = false;
  for (const Vector6d& x : states_at_tca) {
    in_plane = in_plane || !detail::in_plane_state_is_zero(x);
    out_of_plane = out_of_plane || !detail::out_of_plane_state_is_zero(x);
  }
  std::vector<TransferMap> maps(static_cast<std::size_t>(intervals) + 1);
  for (int j = 1; j <= intervals; ++j) maps[j] = transfer_map(n, j * h, in_plane, out_of_plane);
  Eigen::Matrix<double, 6, Eigen::Dynamic> x(6, count), next(6, count);
  for (Eigen::Index k = 0; k < count; ++k) x.col(k) = cw_propagate(states_at_tca[k], n, window.start_after_tca_s);
  const Matrix6d step = cw_stm(n, h);
  Eigen::Matrix<double, 3, Eigen::Dynamic> a(3, count), b(3, count);
  for (int i = 0; i < intervals; ++i) {
    const double t_1 = window.start_after_tca_s + i * h;
    for (int j = 1; j <= intervals - i; ++j) {
      if (!maps[j].usable) continue;
      a.noalias() = maps[j].k * x.topRows<3>();
      a += x.bottomRows<3>();
      b.noalias() = maps[j].l * x.topRows<3>();
      for (Eigen::Index k = 0; k < count; ++k) {
        const double cost = a.col(k).norm() + b.col(k).norm();
        if (cost < best[k].cost_mps) best[k] = {cost, t_1, std::min(window.end_after_tca_s, t_1 + j * h)};
      }
    }
    next.noalias() = step * x;  // states at successive t_1 by one fixed STM step
    x.swap(next);
  }
  return best;
}

namespace {

void check_plan_inputs(const CircularOrbit& orbit, const ProximityBox& box, double t_avoid_before_tca_s,
                       const ReturnWindow& window, const RestitutionOptions& options) {
  orbit.validate();
  box.validate();
  detail::require_positive("t_avoid_before_tca_s", t_avoid_before_tca_s);
  window.validate();
  options.validate();
}

}  // namespace

ReturnAfterBurn return_after_burn(const CircularOrbit& reference, const Burn& burn, const ReturnWindow& window,
                                  const ReturnSearchOptions& options) {
  if (!plan_has_burn(burn.status))
    throw invalid_argument(std::string("return_after_burn: a ") + plan_status_name(burn.status) +
                           " burn has no impulse to return from");
  detail::require_positive("t_before_tca_s", burn.t_before_tca_s);
  const double phase = reference.mean_motion_radps() * burn.t_before_tca_s;
  if (!(phase <= max_burn_phase_rad))
    detail::throw_invalid("t_before_tca_s", burn.t_before_tca_s,
                          "gives an orbit phase n t = " + detail::format_value(phase) + " rad beyond " +
                              detail::format_value(max_burn_phase_rad) + " rad, where n t has no precision left");
  const Vector3d dv = burn.status == PlanStatus::not_needed ? Vector3d::Zero() : burn.dv_rtn_mps;
  for (int i = 0; i < 3; ++i) detail::require_finite("dv_rtn_mps component", dv(i));
  ReturnAfterBurn after;
  after.state_at_tca = cw_state_at_tca_after_impulse(reference.mean_motion_radps(), dv, burn.t_before_tca_s);
  after.return_optimum = optimise_return(reference, after.state_at_tca, window, options);
  after.dv_total_mps = dv.norm() + after.return_optimum.manoeuvre.dv_total_mps;
  return after;
}

namespace {

/// The plan for avoidance impulse dv at t: its optimal return and the keep-out check.
RestitutionPlan finish_plan(const CircularOrbit& orbit, const ProximityBox& box, double t, const Vector3d& dv,
                            const ReturnWindow& window, const ReturnSearchOptions& search) {
  Burn burn;
  burn.status = PlanStatus::ok;
  burn.t_before_tca_s = t;
  burn.dv_rtn_mps = dv;
  burn.dv_norm_mps = dv.norm();
  ReturnAfterBurn after = return_after_burn(orbit, burn, window, search);
  RestitutionPlan plan;
  plan.t_avoid_before_tca_s = t;
  plan.dv_avoid_mps = dv;
  plan.dv_avoid_norm_mps = burn.dv_norm_mps;
  plan.r_tca_m = after.state_at_tca.head<3>();
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(plan.r_tca_m(i)) / box.half_size_m(i) > std::abs(plan.r_tca_m(axis)) / box.half_size_m(axis)) axis = i;
  plan.exit_axis = static_cast<Axis>(axis);
  plan.return_optimum = std::move(after.return_optimum);
  plan.dv_total_mps = after.dv_total_mps;
  plan.status = plan.return_optimum.status;
  plan.message = plan.return_optimum.message;
  // The keep-out: the box at TCA. Return burns start at t_1 >= 0 (window.validate), so
  // the position at TCA is the avoidance burn's alone.
  if (!box.is_outside(plan.r_tca_m, keep_out_relative_tolerance) || plan.return_optimum.manoeuvre.t_1_after_tca_s < 0) {
    plan.status = SolveStatus::failed;
    std::ostringstream why;
    why << "keep-out violated: position at TCA (" << plan.r_tca_m.transpose() << ") m is inside the box";
    plan.message = why.str();
  }
  return plan;
}

}  // namespace

RestitutionPlan plan_avoidance_then_return(const CircularOrbit& orbit, const ProximityBox& box,
                                           double t_avoid_before_tca_s, const ReturnWindow& window,
                                           const RestitutionOptions& options) {
  check_plan_inputs(orbit, box, t_avoid_before_tca_s, window, options);
  const auto m = box_exit_min_dv(orbit, t_avoid_before_tca_s, box);
  RestitutionPlan plan = finish_plan(orbit, box, t_avoid_before_tca_s, m.dv_mps, window, options.return_search);
  // The closed form's own norm p / |a_i| (equal to |dv| up to rounding), so that the plan
  // reports the very number box_exit_min_dv does.
  plan.dv_avoid_norm_mps = m.dv_norm_mps;
  plan.dv_total_mps = m.dv_norm_mps + plan.return_optimum.manoeuvre.dv_total_mps;
  return plan;
}

namespace {

/// The in-plane avoidance direction u(phi) = (cos phi, sin phi, 0) and the impulse along it
/// that just reaches the nearest box face at TCA (|a_i . dv| = p_i for the best face i).
struct DirectionGeometry {
  Matrix3d a;  // Phi_rv(t): r_tca = a dv
  ProximityBox box;

  static Vector3d in_plane(double phi) { return Vector3d(std::cos(phi), std::sin(phi), 0.0); }
  Vector3d impulse_along(const Vector3d& u) const {
    double ratio = 0.0;
    for (int i = 0; i < 3; ++i) ratio = std::max(ratio, std::abs(a.row(i).dot(u)) / box.half_size_m(i));
    return ratio > 0.0 ? Vector3d(u / ratio) : Vector3d::Constant(infinity);
  }
};

/// A grid point of the joint search: direction index and return-time grid point.
struct DirectionGridPoint {
  double total = infinity;
  int i = 0, j = 0;
};

/// For every in-plane direction phi_k = k pi / directions, the smallest total on the
/// return-time grid of optimise_return. Linearity makes this one pass over the time grid:
/// the state at t_1 is X_i u (X_i = Phi(t_1) [Phi_rv(t); Phi_vv(t)], in-plane columns), so
/// the return impulses are A_ij u and B_ij u with 2x2 matrices fixed per grid point.
std::vector<DirectionGridPoint> direction_grid(double n, double t, const DirectionGeometry& geometry,
                                               const ReturnWindow& window, int intervals, int directions) {
  const double h = window.length_s() / intervals;
  std::vector<TransferMap> maps(static_cast<std::size_t>(intervals) + 1);
  for (int j = 1; j <= intervals; ++j) maps[j] = transfer_map(n, j * h, true, false);
  Eigen::Matrix<double, 6, 2> x;  // in-plane columns of the state map, rows [x y z xd yd zd]
  x.topRows<3>() = cw_phi_rv(n, t).leftCols<2>();
  x.bottomRows<3>() = cw_phi_vv(n, t).leftCols<2>();
  x = cw_stm(n, window.start_after_tca_s) * x;
  const Matrix6d step = cw_stm(n, h);
  Eigen::Matrix<double, 2, Eigen::Dynamic> u(2, directions);
  Eigen::ArrayXd scale(directions);  // |dv| of the unit-direction impulse reaching the face
  for (int k = 0; k < directions; ++k) {
    const Vector3d dir = DirectionGeometry::in_plane(k * constants::pi / directions);
    u.col(k) = dir.head<2>();
    scale(k) = geometry.impulse_along(dir).norm();
  }
  std::vector<DirectionGridPoint> best(static_cast<std::size_t>(directions));
  for (int i = 0; i < intervals; ++i, x = step * x) {
    const Eigen::Matrix2d r = x.block<2, 2>(0, 0), v = x.block<2, 2>(3, 0);
    for (int j = 1; j <= intervals - i; ++j) {
      if (!maps[j].usable) continue;
      const Eigen::Matrix2d a = maps[j].k.topLeftCorner<2, 2>() * r + v;
      const Eigen::Matrix2d b = maps[j].l.topLeftCorner<2, 2>() * r;
      for (int k = 0; k < directions; ++k) {  // plain loop: no temporaries per grid point
        const double u0 = u(0, k), u1 = u(1, k);
        const double a0 = a(0, 0) * u0 + a(0, 1) * u1, a1 = a(1, 0) * u0 + a(1, 1) * u1;
        const double b0 = b(0, 0) * u0 + b(0, 1) * u1, b1 = b(1, 0) * u0 + b(1, 1) * u1;
        const double total = scale(k) * (1.0 + std::sqrt(a0 * a0 + a1 * a1) + std::sqrt(b0 * b0 + b1 * b1));
        if (total < best[k].total) best[k] = {total, i, j};
      }
    }
  }
  return best;
}

/// (phi, t_1, t_2) around a direction-grid point, in units of the grid steps.
struct JointContext {
  const DirectionGeometry* geometry;
  double n, t, phi_0, dphi, t_1, t_2, h, penalty;
  mutable long evaluations = 0;
};

double joint_objective(unsigned, const double* z, double*, void* data) {
  const auto* c = static_cast<const JointContext*>(data);
  ++c->evaluations;
  const Vector3d dv = c->geometry->impulse_along(DirectionGeometry::in_plane(c->phi_0 + z[0] * c->dphi));
  if (!dv.allFinite()) return c->penalty;
  const ReturnCost cost{c->n, cw_state_at_tca_after_impulse(c->n, dv, c->t)};
  const double r = cost(c->t_1 + z[1] * c->h, c->t_2 + z[2] * c->h);
  return std::isfinite(r) ? dv.norm() + r : c->penalty;
}

}  // namespace

RestitutionPlan plan_minimum_total(const CircularOrbit& orbit, const ProximityBox& box, double t_avoid_before_tca_s,
                                   const ReturnWindow& window, const RestitutionOptions& options) {
  check_plan_inputs(orbit, box, t_avoid_before_tca_s, window, options);
  const double n = orbit.mean_motion_radps();
  const double t = t_avoid_before_tca_s;
  const DirectionGeometry geometry{cw_phi_rv(n, t), box};
  const auto& search = options.return_search;

  // Candidates, each finished with the full return search: the minimum-delta-v exit, the
  // cross-track face, and the refined in-plane directions.
  RestitutionPlan best = plan_avoidance_then_return(orbit, box, t, window, options);
  const auto consider = [&](const Vector3d& dv) {
    if (!dv.allFinite()) return;
    RestitutionPlan plan = finish_plan(orbit, box, t, dv, window, search);
    if (plan.status != SolveStatus::failed &&
        (best.status == SolveStatus::failed || plan.dv_total_mps < best.dv_total_mps))
      best = std::move(plan);
  };
  consider(geometry.impulse_along(Vector3d::UnitZ()));

  const int intervals = return_grid_intervals(orbit, window, search);
  const double h = window.length_s() / intervals;
  const int directions = options.direction_grid_points;
  const double dphi = constants::pi / directions;
  const std::vector<DirectionGridPoint> grid = direction_grid(n, t, geometry, window, intervals, directions);
  std::vector<std::pair<double, int>> local;  // the total is pi-periodic in phi: the grid is cyclic
  for (int k = 0; k < directions; ++k) {
    const double left = grid[(k + directions - 1) % directions].total, right = grid[(k + 1) % directions].total;
    if (std::isfinite(grid[k].total) && grid[k].total <= left && grid[k].total <= right)
      local.push_back({grid[k].total, k});
  }
  std::sort(local.begin(), local.end());
  for (std::size_t c = 0; c < local.size() && c < static_cast<std::size_t>(options.direction_refinements); ++c) {
    const DirectionGridPoint& g = grid[local[c].second];
    const double t_1 = window.start_after_tca_s + g.i * h;
    const double t_2 = std::min(window.end_after_tca_s, t_1 + g.j * h);
    JointContext ctx{&geometry, n, t, local[c].second * dphi, dphi, t_1, t_2, h, 1e6 * g.total + 1.0};
    nlopt::opt opt(nlopt::LN_BOBYQA, 3);
    opt.set_lower_bounds({-1.0, std::max(-1.0, (window.start_after_tca_s - t_1) / h),
                          std::max(-1.0, (window.start_after_tca_s - t_2) / h)});
    opt.set_upper_bounds(
        {1.0, std::min(1.0, (window.end_after_tca_s - t_1) / h), std::min(1.0, (window.end_after_tca_s - t_2) / h)});
    opt.set_min_objective(joint_objective, &ctx);
    opt.set_initial_step(0.125);
    opt.set_xtol_abs(1e-10);
    opt.set_ftol_rel(1e-15);
    opt.set_maxeval(3 * search.max_evaluations_per_refinement);
    std::vector<double> z{0.0, 0.0, 0.0};
    double f = g.total;
    try {
      opt.optimize(z, f);
    } catch (const std::exception&) {  // NLopt keeps its best point in z
    }
    // The refined direction, finished with the full (global over return times) search.
    consider(geometry.impulse_along(DirectionGeometry::in_plane(ctx.phi_0 + z[0] * dphi)));
  }
  return best;
}

}  // namespace cavoid
