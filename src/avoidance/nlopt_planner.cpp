// NLopt multistart for the minimum-delta-v impulsive manoeuvre; see nlopt_planner.hpp.
//
// solve_nlopt runs four named steps: the start generation (burn_time_starts, and the
// seeded random impulses in solve_branch), the per-branch reachability test
// (provably_unreachable), one local solve with restarts and its certificate
// (solve_from_start, certify), and the result assembly (assemble_result).
#include "cavoid/avoidance/nlopt_planner.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw_transition_model.hpp"

namespace cavoid {

void ImpulsiveProblem::validate() const {
  window.validate();
  detail::require_positive("dv_max_mps", dv_max_mps);
}

void NloptOptions::validate() const {
  // Upper bounds too (without them a huge starts_per_branch ran unbounded): each start is an SLSQP
  // solve of up to max_evaluations_per_start evaluations, so these caps bound one call's work
  // to about 1e4 starts x 1e6 evaluations per branch.
  if (starts_per_branch < 1 || starts_per_branch > nlopt_max_starts)
    detail::throw_invalid("starts_per_branch", starts_per_branch, "must be in [1, 10000]");
  if (starts_per_burn_time < 1 || starts_per_burn_time > nlopt_max_starts)
    detail::throw_invalid("starts_per_burn_time", starts_per_burn_time, "must be in [1, 10000]");
  if (restarts < 0 || restarts > 100) detail::throw_invalid("restarts", restarts, "must be in [0, 100]");
  if (max_evaluations_per_start < 1 || max_evaluations_per_start > 1000000)
    detail::throw_invalid("max_evaluations_per_start", max_evaluations_per_start, "must be in [1, 1e6]");
  detail::require_positive("constraint_tolerance", constraint_tolerance);
  detail::require_positive("kkt_tolerance", kkt_tolerance);
  detail::require_non_negative("xtol_rel", xtol_rel);
  detail::require_non_negative("ftol_rel", ftol_rel);
  if (burn_time_starts_per_period < 1)
    detail::throw_invalid("burn_time_starts_per_period", burn_time_starts_per_period, "must be >= 1");
  if (max_burn_time_starts < 2 || max_burn_time_starts > nlopt_max_starts)
    detail::throw_invalid("max_burn_time_starts", max_burn_time_starts, "must be in [2, 10000]");
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// Scaled decision vector: x[0..2] = dv / dv_scale; with a free burn time,
/// x[3] = (t - t_min) / time_scale (CW: n (t - t_min), the orbit angle travelled since the
/// window's near end), which keeps the burn-time curvature of order one whatever the
/// window length. dv_scale is set per start to 1 / |d g / d dv| at dv = 0 (the impulse
/// that would move g by one unit): without it the constraint gradient can be 1e4 times
/// the objective's and SLSQP stalls short of the minimum (seen in the LEO sweep with
/// dv_scale = dv_max).
struct Scaling {
  double dv_scale_mps;
  double time_scale_s;
  double t_min_s;
  double t_max_s;
  bool free_time;

  /// Clamped so that rounding at the far end never reports a time outside the window.
  double burn_time_s(const double* x) const {
    return free_time ? std::min(t_min_s + x[3] * time_scale_s, t_max_s) : t_min_s;
  }
  Vector3d dv_mps(const double* x) const { return dv_scale_mps * Vector3d(x[0], x[1], x[2]); }
};

/// Everything the NLopt callbacks of one branch need; lives on solve_nlopt's stack.
struct BranchContext {
  const LinearTransitionModel& model;
  const TcaCriterion& criterion;
  std::size_t branch;
  Scaling scaling;
  long& evaluations;
};

double objective(unsigned dim, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<BranchContext*>(data);
  ++ctx->evaluations;
  if (grad) {
    for (unsigned i = 0; i < dim; ++i) grad[i] = i < 3 ? x[i] : 0.0;
  }
  // |x|^2 / 2: its Hessian is the identity, which is SLSQP's initial BFGS matrix. With
  // |x|^2 (Hessian 2I) NLopt 2.7.1's SLSQP stalled or failed on 36 % of random starts of
  // this convex problem; with |x|^2 / 2 on 0.3 % (measured on 1000 random faces).
  return 0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

/// g_k(r(x)) with r = B(t) dv, and its gradient with respect to the scaled variables.
double branch_constraint_scaled(const BranchContext& ctx, const double* x, double* grad) {
  const Scaling& s = ctx.scaling;
  const double t = s.burn_time_s(x);
  const Matrix3d b = ctx.model.position_from_impulse(t);
  const Vector3d dv = s.dv_mps(x);
  const Vector3d r = b * dv;
  Vector3d dg_dr;
  const double g = ctx.criterion.branch_constraint(ctx.branch, r, &dg_dr);
  if (grad) {
    const Vector3d dg_dx = s.dv_scale_mps * (b.transpose() * dg_dr);
    for (int i = 0; i < 3; ++i) grad[i] = dg_dx(i);
    // dr/dt = (dB/dt) dv, and dt/dx3 = time_scale.
    if (s.free_time) grad[3] = dg_dr.dot(ctx.model.position_from_impulse_rate(t) * dv) * s.time_scale_s;
  }
  return g;
}

double constraint(unsigned /*dim*/, const double* x, double* grad, void* data) {
  return branch_constraint_scaled(*static_cast<BranchContext*>(data), x, grad);
}

struct Certificate {
  bool feasible = false;
  bool kkt = false;
  std::string why;
};

/// Independent re-check of a local solution: feasibility, and the first-order conditions
/// of min |x|^2/2 s.t. g(x) <= 0 with g active: x = -lambda grad_x g, lambda >= 0, and
/// the burn-time component of the Lagrangian gradient zero inside the window (or of the
/// right sign at an end).
Certificate certify(const BranchContext& ctx, const std::vector<double>& x, double upper_time,
                    const NloptOptions& options) {
  Certificate c;
  std::vector<double> grad(x.size());
  const double g = branch_constraint_scaled(ctx, x.data(), grad.data());
  c.feasible = g <= options.constraint_tolerance;
  if (!c.feasible) {
    c.why = "constraint violated (g = " + detail::format_value(g) + ")";
    return c;
  }
  // A minimum of |dv| has its constraint active; a feasible point well inside (a larger
  // impulse along the same normal) is not one.
  if (g < -options.constraint_tolerance) {
    c.why = "constraint not active (g = " + detail::format_value(g) + ")";
    return c;
  }
  const Vector3d xv(x[0], x[1], x[2]);
  const Vector3d normal = -Vector3d(grad[0], grad[1], grad[2]);  // direction that decreases g
  const double xn = xv.norm(), gn = normal.norm();
  if (!(xn > 0.0) || !(gn > 0.0)) {
    c.why = "degenerate point (|dv| or |grad g| is zero)";
    return c;
  }
  const double sine = xv.cross(normal).norm() / (xn * gn);
  if (!(xv.dot(normal) > 0.0) || sine > options.kkt_tolerance) {
    c.why = "impulse not along the constraint normal (sin angle = " + detail::format_value(sine) + ")";
    return c;
  }
  if (ctx.scaling.free_time) {
    // lambda = |x| / |grad_x g|; dL/dx3 = lambda dg/dx3. Relative to |grad f| = |x|:
    const double rel = grad[3] / gn;
    const double bound_slack = 1e-9 * std::max(1.0, upper_time);  // "on the bound" within rounding
    const bool at_lower = x[3] <= bound_slack, at_upper = x[3] >= upper_time - bound_slack;
    const bool ok = (at_lower && rel >= -options.kkt_tolerance) || (at_upper && rel <= options.kkt_tolerance) ||
                    std::abs(rel) <= options.kkt_tolerance;
    if (!ok) {
      c.why = "burn time not stationary (relative dL/dt = " + detail::format_value(rel) + ")";
      return c;
    }
  }
  c.kkt = true;
  return c;
}

// ---- Step 1: start generation -------------------------------------------------------

/// Burn-time starts in the scaled variable x3 on [0, upper_time]: {0} for a fixed burn
/// time; otherwise both ends and burn_time_starts_per_period per 2 pi time scales (one
/// orbit for CW, about the spacing of the local minima in burn time), evenly spaced.
std::vector<double> burn_time_starts(bool free_time, double upper_time, const NloptOptions& options) {
  std::vector<double> starts{0.0};
  if (!free_time) return starts;
  const double periods = upper_time / (2.0 * constants::pi);
  const double wanted = std::ceil(periods * options.burn_time_starts_per_period) + 1.0;  // clamp before the cast
  const int count = static_cast<int>(std::clamp(wanted, 2.0, static_cast<double>(options.max_burn_time_starts)));
  starts.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) starts[static_cast<std::size_t>(i)] = upper_time * i / (count - 1);
  return starts;
}

// ---- Step 2: per-branch reachability ------------------------------------------------

/// True when the branch provably cannot be reached within |dv_i| <= dv_max: decided
/// exactly for an affine branch at a fixed burn time, where g(dv) = g(0) + grad . dv and
/// its minimum over the bounds is g(0) - dv_max |grad|_1. False (try it) otherwise.
bool provably_unreachable(const BranchContext& ctx, double dv_max_mps) {
  if (ctx.scaling.free_time || !ctx.criterion.branch_is_affine(ctx.branch)) return false;
  double grad[3];
  const double zero[3] = {0.0, 0.0, 0.0};
  const double g0 = branch_constraint_scaled(ctx, zero, grad);
  return g0 - dv_max_mps * (std::abs(grad[0]) + std::abs(grad[1]) + std::abs(grad[2])) > 0.0;
}

// ---- Step 3: one local solve with restarts and its certificate ----------------------

/// Bounds of the scaled variables at one burn-time start.
struct StartBounds {
  std::vector<double> lower, upper;
  double impulse_bound;  ///< dv_max in scaled units
};

/// Sets the Jacobian scaling of ctx at this burn-time start (see Scaling) and returns the
/// bounds it implies.
StartBounds scale_at_start(BranchContext& ctx, unsigned dim, double time_start, double upper_time, double dv_max_mps) {
  ctx.scaling.dv_scale_mps = 1.0;
  std::vector<double> probe(dim, 0.0), grad(dim);
  if (ctx.scaling.free_time) probe[3] = time_start;
  branch_constraint_scaled(ctx, probe.data(), grad.data());
  const double grad_norm = Vector3d(grad[0], grad[1], grad[2]).norm();
  ctx.scaling.dv_scale_mps = grad_norm > 0.0 ? std::min(1.0 / grad_norm, dv_max_mps) : dv_max_mps;
  StartBounds b;
  b.impulse_bound = dv_max_mps / ctx.scaling.dv_scale_mps;
  b.lower.assign(dim, -b.impulse_bound);
  b.upper.assign(dim, b.impulse_bound);
  if (ctx.scaling.free_time) {
    b.lower[3] = 0.0;
    b.upper[3] = upper_time;
  }
  return b;
}

struct LocalSolve {
  std::vector<double> x;
  nlopt::result code = nlopt::FAILURE;
  std::string error;
  Certificate certificate;
  bool certified() const { return certificate.feasible && certificate.kkt; }
};

/// SLSQP from x, restarted from its own end point up to options.restarts times while the
/// certificate fails. A start is judged on its certificate alone (recomputed here),
/// whatever NLopt's return code: ROUNDOFF_LIMITED and the bounds glitch below can leave a
/// perfectly good minimum, and a "success" code such as MAXEVAL_REACHED can leave a bad one.
LocalSolve solve_from_start(nlopt::opt& opt, const BranchContext& ctx, std::vector<double> x, const StartBounds& bounds,
                            double upper_time, const NloptOptions& options) {
  LocalSolve s;
  double f = 0.0;
  // SLSQP can stall short of the minimum when a bound and the constraint are both active
  // (seen for burn times at the window's end); a restart resets its quasi-Newton matrix.
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    s.error.clear();
    try {
      s.code = opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      s.code = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::exception& e) {
      // NLopt leaves its last iterate in x. NLopt 2.7.1's SLSQP sometimes throws
      // "bounds ... fail" for an iterate a rounding error outside a bound: clamp it.
      s.error = e.what();
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], bounds.lower[i], bounds.upper[i]);
    }
    s.certificate = certify(ctx, x, upper_time, options);
    if (s.certified()) break;
  }
  s.x = std::move(x);
  return s;
}

// ---- Bookkeeping across branches, and step 4: result assembly -----------------------

/// A candidate manoeuvre in physical units.
struct Candidate {
  double dv_norm_mps = infinity;
  Vector3d dv_mps = Vector3d::Zero();
  double t_before_tca_s = 0.0;
  std::size_t branch = 0;
};

/// What the search has seen so far, beyond the counters kept in NloptResult.
struct SearchState {
  Candidate best_certified;
  Candidate best_uncertified;  ///< best feasible point that failed its KKT check
  std::string last_failure;
  std::vector<std::string> unsolved_branches;
};

void record(const BranchContext& ctx, const LocalSolve& s, SearchState& state, NloptResult& counts) {
  const Candidate c{ctx.scaling.dv_mps(s.x.data()).norm(), ctx.scaling.dv_mps(s.x.data()),
                    ctx.scaling.burn_time_s(s.x.data()), ctx.branch};
  if (s.certified()) {
    if (c.dv_norm_mps < state.best_certified.dv_norm_mps) state.best_certified = c;
    return;
  }
  ++counts.failed_starts;
  std::ostringstream why;
  why << "branch " << ctx.criterion.branch_label(ctx.branch) << ": nlopt code " << static_cast<int>(s.code);
  if (!s.error.empty()) why << " (" << s.error << ")";
  if (!s.certificate.why.empty()) why << ", " << s.certificate.why;
  state.last_failure = why.str();
  if (s.certificate.feasible && c.dv_norm_mps < state.best_uncertified.dv_norm_mps) state.best_uncertified = c;
}

/// All starts of one branch; returns whether some start was certified.
bool solve_branch(BranchContext& ctx, const ImpulsiveProblem& problem, const NloptOptions& options,
                  const std::vector<double>& time_starts, double upper_time, std::mt19937_64& rng, SearchState& state,
                  NloptResult& counts) {
  const unsigned dim = ctx.scaling.free_time ? 4u : 3u;
  nlopt::opt opt(nlopt::LD_SLSQP, dim);
  opt.set_min_objective(objective, &ctx);
  opt.add_inequality_constraint(constraint, &ctx, 0.0);
  opt.set_xtol_rel(options.xtol_rel);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_maxeval(options.max_evaluations_per_start);

  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int impulse_starts = ctx.scaling.free_time ? options.starts_per_burn_time : options.starts_per_branch;
  bool solved = false;
  for (double time_start : time_starts) {
    const StartBounds bounds = scale_at_start(ctx, dim, time_start, upper_time, problem.dv_max_mps);
    opt.set_lower_bounds(bounds.lower);
    opt.set_upper_bounds(bounds.upper);
    for (int s = 0; s < impulse_starts; ++s) {
      std::vector<double> x(dim);
      for (int i = 0; i < 3; ++i)
        x[static_cast<std::size_t>(i)] = std::clamp(unit(rng), -bounds.impulse_bound, bounds.impulse_bound);
      if (ctx.scaling.free_time) x[3] = time_start;
      ++counts.starts;
      const LocalSolve local = solve_from_start(opt, ctx, std::move(x), bounds, upper_time, options);
      solved = solved || local.certified();
      record(ctx, local, state, counts);
    }
  }
  return solved;
}

NloptResult assemble_result(NloptResult result, const SearchState& state, const ImpulsiveProblem& problem) {
  std::ostringstream summary;
  summary << result.starts << " starts, " << result.failed_starts << " not certified, " << result.unreachable_branches
          << " branches unreachable within dv_max";
  std::string unsolved;
  for (const auto& label : state.unsolved_branches) unsolved += (unsolved.empty() ? "" : ", ") + label;
  const auto take = [&result](const Candidate& c) {
    result.dv_mps = c.dv_mps;
    result.t_before_tca_s = c.t_before_tca_s;
    result.branch = c.branch;
  };
  const bool certified = state.best_certified.dv_norm_mps < infinity;
  if (certified && unsolved.empty()) {
    result.status = SolveStatus::ok;
    take(state.best_certified);
    result.message = summary.str();
  } else if (certified) {
    // A certified point exists, but some reachable branch has no certified local minimum:
    // the true minimum may lie there, so the answer is not certified as global.
    result.status = SolveStatus::uncertified;
    take(state.best_certified);
    result.message = "no certified local minimum on branch(es) " + unsolved + "; last failure: " + state.last_failure +
                     " (" + summary.str() + ")";
  } else if (state.best_uncertified.dv_norm_mps < infinity) {
    result.status = SolveStatus::uncertified;
    take(state.best_uncertified);
    result.message = "no start passed the KKT check; last failure: " + state.last_failure + " (" + summary.str() + ")";
  } else {
    result.status = SolveStatus::failed;
    result.message = (result.starts == 0 ? std::string("no branch reachable within dv_max = ") +
                                               detail::format_value(problem.dv_max_mps) + " m/s"
                                         : "no feasible point; last failure: " + state.last_failure) +
                     " (" + summary.str() + ")";
  }
  if (result.status != SolveStatus::failed) result.dv_norm_mps = result.dv_mps.norm();
  return result;
}

}  // namespace

NloptResult solve_nlopt(const LinearTransitionModel& model, const TcaCriterion& criterion,
                        const ImpulsiveProblem& problem, const NloptOptions& options) {
  problem.validate();
  options.validate();
  const double time_scale_s = model.time_scale_s();
  detail::require_positive("model time_scale_s", time_scale_s);

  const BurnWindow& window = problem.window;
  const bool free_time = !window.is_fixed();
  const double upper_time = free_time ? window.length_s() / time_scale_s : 0.0;
  const std::vector<double> time_starts = burn_time_starts(free_time, upper_time, options);
  std::mt19937_64 rng(options.seed);

  NloptResult counts;
  SearchState state;
  if (criterion.branch_count() > nlopt_max_branches)
    detail::throw_invalid("criterion branch_count()", static_cast<double>(criterion.branch_count()),
                          "must be <= 1000 (each branch is a multistart solve)");
  for (std::size_t branch = 0; branch < criterion.branch_count(); ++branch) {
    if (criterion.mirror_of(branch)) continue;  // solved through its mirror image (r is odd in dv)
    BranchContext ctx{model,
                      criterion,
                      branch,
                      {1.0, time_scale_s, window.t_min_before_tca_s, window.t_max_before_tca_s, free_time},
                      counts.evaluations};
    if (provably_unreachable(ctx, problem.dv_max_mps)) {
      ++counts.unreachable_branches;
      continue;
    }
    if (!solve_branch(ctx, problem, options, time_starts, upper_time, rng, state, counts))
      state.unsolved_branches.push_back(criterion.branch_label(branch));
  }
  return assemble_result(counts, state, problem);
}

NloptResult solve_nlopt(const CircularOrbit& orbit, const TcaCriterion& criterion, const ImpulsiveProblem& problem,
                        const NloptOptions& options) {
  return solve_nlopt(CwTransitionModel(orbit), criterion, problem, options);
}

}  // namespace cavoid
