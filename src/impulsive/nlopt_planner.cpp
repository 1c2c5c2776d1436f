// NLopt multistart for the minimum-delta-v impulsive manoeuvre; see nlopt_planner.hpp.
#include "cavoid/impulsive/nlopt_planner.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "cavoid/core/errors.hpp"
#include "cavoid/relative/cw.hpp"

namespace cavoid {

const char* status_name(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok:
      return "ok";
    case SolveStatus::uncertified:
      return "uncertified";
    case SolveStatus::failed:
      return "failed";
  }
  return "unknown";
}

void ImpulsiveProblem::validate() const {
  orbit.validate();
  if (criterion == nullptr) throw invalid_argument("ImpulsiveProblem.criterion is null");
  detail::require_positive("t_min_before_tca_s", t_min_before_tca_s);
  detail::require_positive("t_max_before_tca_s", t_max_before_tca_s);
  if (t_min_before_tca_s > t_max_before_tca_s)
    throw invalid_argument("burn window is empty: t_min_before_tca_s = " + detail::format_value(t_min_before_tca_s) +
                           " > t_max_before_tca_s = " + detail::format_value(t_max_before_tca_s));
  detail::require_positive("dv_max_mps", dv_max_mps);
}

namespace {

/// Scaled decision vector: x[0..2] = dv / dv_scale; with a free burn time,
/// x[3] = n (t - t_min), the orbit angle travelled since the window's near end, which
/// keeps the burn-time curvature of order one whatever the window length. dv_scale is
/// set per start to 1 / |d g / d dv| at dv = 0 (the impulse that would move g by one
/// unit): without it the constraint gradient can be 1e4 times the objective's and SLSQP
/// stalls short of the minimum (seen in the LEO sweep with dv_scale = dv_max).
struct Scaling {
  double dv_scale_mps;
  double n_radps;
  double t_min_s;
  double t_max_s;
  bool free_time;

  /// Clamped so that rounding at the far end never reports a time outside the window.
  double burn_time_s(const double* x) const {
    return free_time ? std::min(t_min_s + x[3] / n_radps, t_max_s) : t_min_s;
  }
  Vector3d dv_mps(const double* x) const { return dv_scale_mps * Vector3d(x[0], x[1], x[2]); }
};

struct BranchContext {
  const TcaCriterion* criterion;
  std::size_t branch;
  Scaling scaling;
  long* evaluations;
};

double objective(unsigned dim, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<BranchContext*>(data);
  ++*ctx->evaluations;
  if (grad) {
    for (unsigned i = 0; i < dim; ++i) grad[i] = i < 3 ? x[i] : 0.0;
  }
  // |x|^2 / 2: its Hessian is the identity, which is SLSQP's initial BFGS matrix. With
  // |x|^2 (Hessian 2I) NLopt 2.7.1's SLSQP stalled or failed on 36 % of random starts of
  // this convex problem; with |x|^2 / 2 on 0.3 % (measured on 1000 random faces).
  return 0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

/// g_k(r(x)) and its gradient with respect to the scaled variables.
double branch_constraint_scaled(const BranchContext& ctx, const double* x, double* grad) {
  const Scaling& s = ctx.scaling;
  const double t = s.burn_time_s(x);
  const Matrix3d phi_rv = cw_phi_rv(s.n_radps, t);
  const Vector3d dv = s.dv_mps(x);
  const Vector3d r = phi_rv * dv;
  Vector3d dg_dr;
  const double g = ctx.criterion->branch_constraint(ctx.branch, r, &dg_dr);
  if (grad) {
    const Vector3d dg_dx = s.dv_scale_mps * (phi_rv.transpose() * dg_dr);
    for (int i = 0; i < 3; ++i) grad[i] = dg_dx(i);
    if (s.free_time) grad[3] = dg_dr.dot(cw_phi_vv(s.n_radps, t) * dv) / s.n_radps;  // dr/dt = Phi_vv dv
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

}  // namespace

NloptResult solve_nlopt(const ImpulsiveProblem& problem, const NloptOptions& options) {
  problem.validate();
  if (options.starts_per_branch < 1)
    detail::throw_invalid("starts_per_branch", options.starts_per_branch, "must be >= 1");
  if (options.starts_per_burn_time < 1)
    detail::throw_invalid("starts_per_burn_time", options.starts_per_burn_time, "must be >= 1");
  if (options.restarts < 0) detail::throw_invalid("restarts", options.restarts, "must be >= 0");
  if (options.max_evaluations_per_start < 1)
    detail::throw_invalid("max_evaluations_per_start", options.max_evaluations_per_start, "must be >= 1");
  detail::require_positive("constraint_tolerance", options.constraint_tolerance);
  detail::require_positive("kkt_tolerance", options.kkt_tolerance);
  detail::require_non_negative("xtol_rel", options.xtol_rel);
  detail::require_non_negative("ftol_rel", options.ftol_rel);
  if (options.burn_time_starts_per_period < 1)
    detail::throw_invalid("burn_time_starts_per_period", options.burn_time_starts_per_period, "must be >= 1");
  if (options.max_burn_time_starts < 2)
    detail::throw_invalid("max_burn_time_starts", options.max_burn_time_starts, "must be >= 2");

  const double n = problem.orbit.mean_motion_radps();
  const bool free_time = problem.t_max_before_tca_s > problem.t_min_before_tca_s;
  const unsigned dim = free_time ? 4u : 3u;
  const double upper_time = free_time ? n * (problem.t_max_before_tca_s - problem.t_min_before_tca_s) : 0.0;

  std::vector<double> time_starts{0.0};
  if (free_time) {
    const double periods = upper_time / (2.0 * constants::pi);
    const double wanted = std::ceil(periods * options.burn_time_starts_per_period) + 1.0;  // clamp before the cast
    const int count = static_cast<int>(std::clamp(wanted, 2.0, static_cast<double>(options.max_burn_time_starts)));
    time_starts.resize(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) time_starts[static_cast<std::size_t>(i)] = upper_time * i / (count - 1);
  }

  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  NloptResult result;
  const double infinity = std::numeric_limits<double>::infinity();
  double best_dv = infinity, best_uncertified_dv = infinity;
  Vector3d uncertified_dv = Vector3d::Zero();
  double uncertified_t = 0.0;
  std::size_t uncertified_branch = 0;
  std::string last_failure;

  std::vector<std::string> unsolved_branches;
  for (std::size_t branch = 0; branch < problem.criterion->branch_count(); ++branch) {
    if (problem.criterion->mirror_of(branch)) continue;  // solved through its mirror image
    BranchContext ctx{problem.criterion,
                      branch,
                      {1.0, n, problem.t_min_before_tca_s, problem.t_max_before_tca_s, free_time},
                      &result.evaluations};
    if (!free_time && problem.criterion->branch_is_affine(branch)) {
      // g(dv) = g(0) + grad . dv exactly; its minimum over |dv_i| <= dv_max is g(0) - dv_max |grad|_1.
      double grad[3];
      const double zero[3] = {0.0, 0.0, 0.0};
      const double g0 = branch_constraint_scaled(ctx, zero, grad);
      if (g0 - problem.dv_max_mps * (std::abs(grad[0]) + std::abs(grad[1]) + std::abs(grad[2])) > 0.0) {
        ++result.unreachable_branches;
        continue;
      }
    }
    nlopt::opt opt(nlopt::LD_SLSQP, dim);
    opt.set_min_objective(objective, &ctx);
    opt.add_inequality_constraint(constraint, &ctx, 0.0);
    opt.set_xtol_rel(options.xtol_rel);
    opt.set_ftol_rel(options.ftol_rel);
    opt.set_maxeval(options.max_evaluations_per_start);

    bool branch_solved = false;
    for (double time_start : time_starts) {
      // Jacobian scaling at this start (see Scaling).
      ctx.scaling.dv_scale_mps = 1.0;
      std::vector<double> probe(dim, 0.0), grad(dim);
      if (free_time) probe[3] = time_start;
      branch_constraint_scaled(ctx, probe.data(), grad.data());
      const double grad_norm = Vector3d(grad[0], grad[1], grad[2]).norm();
      ctx.scaling.dv_scale_mps = grad_norm > 0.0 ? std::min(1.0 / grad_norm, problem.dv_max_mps) : problem.dv_max_mps;
      const double bound = problem.dv_max_mps / ctx.scaling.dv_scale_mps;
      std::vector<double> lower(dim, -bound), upper(dim, bound);
      if (free_time) {
        lower[3] = 0.0;
        upper[3] = upper_time;
      }
      opt.set_lower_bounds(lower);
      opt.set_upper_bounds(upper);

      const int impulse_starts = free_time ? options.starts_per_burn_time : options.starts_per_branch;
      for (int s = 0; s < impulse_starts; ++s) {
        std::vector<double> x(dim);
        for (int i = 0; i < 3; ++i) x[static_cast<std::size_t>(i)] = std::clamp(unit(rng), -bound, bound);
        if (free_time) x[3] = time_start;
        ++result.starts;
        double f = 0.0;
        nlopt::result code = nlopt::FAILURE;
        std::string error;
        Certificate cert;
        // SLSQP can stall short of the minimum when a bound and the constraint are both
        // active (seen for burn times at the window's end); restarting it from where it
        // stopped resets its quasi-Newton matrix. Up to options.restarts restarts.
        for (int attempt = 0; attempt <= options.restarts; ++attempt) {
          error.clear();
          try {
            code = opt.optimize(x, f);
          } catch (const nlopt::roundoff_limited&) {
            code = nlopt::ROUNDOFF_LIMITED;
          } catch (const std::exception& e) {
            // NLopt leaves its last iterate in x. NLopt 2.7.1's SLSQP sometimes throws
            // "bounds ... fail" for an iterate a rounding error outside a bound: clamp it.
            error = e.what();
            for (unsigned i = 0; i < dim; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
          }
          cert = certify(ctx, x, upper_time, options);
          if (cert.feasible && cert.kkt) break;
        }
        // A start is accepted on its certificate alone (feasible and KKT-stationary,
        // recomputed here), whatever NLopt's return code: ROUNDOFF_LIMITED and the bounds
        // glitch above can leave a perfectly good minimum, and a "success" code such as
        // MAXEVAL_REACHED can leave a bad one.
        const double dv_norm = ctx.scaling.dv_mps(x.data()).norm();
        if (cert.feasible && cert.kkt) {
          branch_solved = true;
          if (dv_norm < best_dv) {
            best_dv = dv_norm;
            result.dv_mps = ctx.scaling.dv_mps(x.data());
            result.t_before_tca_s = ctx.scaling.burn_time_s(x.data());
            result.branch = branch;
          }
          continue;
        }
        ++result.failed_starts;
        std::ostringstream why;
        why << "branch " << problem.criterion->branch_label(branch) << ": nlopt code " << static_cast<int>(code);
        if (!error.empty()) why << " (" << error << ")";
        if (!cert.why.empty()) why << ", " << cert.why;
        last_failure = why.str();
        if (cert.feasible && dv_norm < best_uncertified_dv) {
          best_uncertified_dv = dv_norm;
          uncertified_dv = ctx.scaling.dv_mps(x.data());
          uncertified_t = ctx.scaling.burn_time_s(x.data());
          uncertified_branch = branch;
        }
      }
    }
    if (!branch_solved) unsolved_branches.push_back(problem.criterion->branch_label(branch));
  }

  std::ostringstream summary;
  summary << result.starts << " starts, " << result.failed_starts << " not certified, " << result.unreachable_branches
          << " branches unreachable within dv_max";
  std::string unsolved;
  for (const auto& label : unsolved_branches) unsolved += (unsolved.empty() ? "" : ", ") + label;
  if (best_dv < infinity && unsolved.empty()) {
    result.status = SolveStatus::ok;
    result.message = summary.str();
  } else if (best_dv < infinity) {
    // A certified point exists, but some reachable branch has no certified local minimum:
    // the true minimum may lie there, so the answer is not certified as global.
    result.status = SolveStatus::uncertified;
    result.message = "no certified local minimum on branch(es) " + unsolved + "; last failure: " + last_failure + " (" +
                     summary.str() + ")";
  } else if (best_uncertified_dv < infinity) {
    result.status = SolveStatus::uncertified;
    result.dv_mps = uncertified_dv;
    result.t_before_tca_s = uncertified_t;
    result.branch = uncertified_branch;
    result.message = "no start passed the KKT check; last failure: " + last_failure + " (" + summary.str() + ")";
  } else {
    result.status = SolveStatus::failed;
    result.message = (result.starts == 0 ? std::string("no branch reachable within dv_max = ") +
                                               detail::format_value(problem.dv_max_mps) + " m/s"
                                         : "no feasible point; last failure: " + last_failure) +
                     " (" + summary.str() + ")";
  }
  if (result.status != SolveStatus::failed) result.dv_norm_mps = result.dv_mps.norm();
  return result;
}

}  // namespace cavoid
