// The total risk of several conjunctions, and several conjunctions along a fixed axis; see
// aggregate_pc.hpp.
#include "cavoid/avoidance/aggregate_pc.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlopt.hpp>
#include <sstream>

#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/several_conjunctions.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"

namespace cavoid {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
const double nan = std::numeric_limits<double>::quiet_NaN();

/// An open interval of s [m/s] along the axis (lo < hi), or empty.
struct Interval {
  double lo = 0.0, hi = 0.0;
  bool empty = true;
};

/// The least s >= 0 (side +1) or the s <= 0 of least |s| (side -1) outside the union of the
/// open intervals: walk outward from 0 through the intervals that hold the current point.
double first_outside(std::vector<Interval> in, int side) {
  double s = 0.0;
  bool moved = true;
  while (moved) {
    moved = false;
    for (const Interval& i : in) {
      if (i.empty) continue;
      if (s > i.lo && s < i.hi) {
        s = side > 0 ? i.hi : i.lo;
        moved = true;
      }
    }
  }
  return s;
}
}  // namespace

double aggregate_pc(const std::vector<double>& pc) {
  double log_q = 0.0;
  for (double p : pc) {
    if (!(p >= 0.0 && p <= 1.0)) detail::throw_invalid("Pc of a conjunction", p, "must be in [0, 1]");
    log_q += std::log1p(-p);
  }
  return -std::expm1(log_q);
}

struct AggregatePcPlanner::Impl {
  MultiConjunctionPlanner each;                  // every Pc_i <= T
  std::optional<MultiConjunctionPlanner> equal;  // every Pc_i <= T_eq (free direction only)
  double t_eq;
  Impl(MultiConjunctionPlanner e, std::optional<MultiConjunctionPlanner> q, double teq)
      : each(std::move(e)), equal(std::move(q)), t_eq(teq) {}
};

AggregatePcPlanner::AggregatePcPlanner(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr,
                                       double max_pc, int object, const AggregatePcOptions& options)
    : max_pc_(max_pc), options_(options) {
  const AvoidanceRequirement req = AvoidanceRequirement::pc_at_most(max_pc);
  req.validate();
  if (options_.axis) options_.axis = normalised_thrust_axis(*options_.axis);
  if (options_.direction_starts < 0 || options_.ray_points < 1 || options_.slsqp_starts < 0)
    throw invalid_argument("AggregatePcOptions: direction_starts, slsqp_starts must be >= 0 and ray_points >= 1");
  if (options_.line_scan_points < 2 || options_.line_scan_points > 10'000'000)
    detail::throw_invalid("AggregatePcOptions::line_scan_points", options_.line_scan_points, "must be in 2..1e7");
  // cw: the problems of today exactly; kepler, j2: each CDM's own linear map.
  const auto problems = [&](const AvoidanceRequirement& r) {
    if (options_.dynamics == Dynamics::cw) return several_conjunctions(conjunctions, hbr, r, object);
    detail::require_positive("AggregatePcOptions::t_max_before_first_tca_s", options_.t_max_before_first_tca_s);
    return several_conjunctions(conjunctions, hbr, r, object, options_.dynamics, options_.t_max_before_first_tca_s);
  };
  SeveralConjunctions s = problems(req);
  warnings_ = s.warnings;
  const double n = static_cast<double>(conjunctions.size());
  const double t_eq = -std::expm1(std::log1p(-max_pc) / n);
  std::optional<MultiConjunctionPlanner> equal;
  if (options_.aggregate && !options_.axis) {
    SeveralConjunctions q = problems(AvoidanceRequirement::pc_at_most(t_eq));
    equal.emplace(MultiConjunctionPlanner::of(std::move(q.problems), std::move(q.tca_offsets_s), options_.multi));
  }
  impl_ = std::make_unique<Impl>(
      MultiConjunctionPlanner::of(std::move(s.problems), std::move(s.tca_offsets_s), options_.multi), std::move(equal),
      t_eq);
}

AggregatePcPlanner::AggregatePcPlanner(AggregatePcPlanner&&) noexcept = default;
AggregatePcPlanner::~AggregatePcPlanner() = default;

std::size_t AggregatePcPlanner::size() const { return impl_->each.size(); }
const MultiConjunctionPlanner& AggregatePcPlanner::each_planner() const { return impl_->each; }
double AggregatePcPlanner::shortest_period_s() const { return impl_->each.shortest_period_s(); }

std::vector<double> AggregatePcPlanner::pc_after(double t, const Vector3d& dv) const {
  std::vector<double> pc;
  const MultiConjunctionPlanner& m = impl_->each;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const AvoidanceProblem& p = m.problem(i);
    pc.push_back(p.pc(p.miss_before_m() + p.miss_from_impulse(t + m.tca_offset_s(i)) * dv).pc);
  }
  return pc;
}

double AggregatePcPlanner::pc_before() const {
  const std::vector<double> pc = pc_after(1.0, Vector3d::Zero());
  return options_.aggregate ? aggregate_pc(pc) : *std::max_element(pc.begin(), pc.end());
}

namespace {

/// What one burn time needs: the miss maps of every conjunction.
struct Maps {
  const MultiConjunctionPlanner& m;
  double t;
  std::vector<Matrix23d> a;
  Maps(const MultiConjunctionPlanner& planner, double t_s) : m(planner), t(t_s) {
    for (std::size_t i = 0; i < m.size(); ++i) a.push_back(m.problem(i).miss_from_impulse(t + m.tca_offset_s(i)));
  }
  Vector2d miss(std::size_t i, const Vector3d& dv) const { return m.problem(i).miss_before_m() + a[i] * dv; }
  /// ln(Pc_agg(dv) / T) and, if grad, its gradient in dv [s/m].
  double aggregate_violation(const Vector3d& dv, double max_pc, Vector3d* grad) const {
    double log_q = 0.0;
    std::vector<double> p(m.size());
    std::vector<Vector2d> g(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
      const AvoidanceProblem& pr = m.problem(i);
      const Vector2d mi = miss(i, dv);
      pr.violation(mi, grad ? &g[i] : nullptr);
      p[i] = pr.pc(mi).pc;
      log_q += std::log1p(-p[i]);
    }
    const double agg = -std::expm1(log_q);
    if (grad) {
      // d Pc_agg = Q sum dPc_i / (1 - Pc_i), dPc_i = Pc_i d ln Pc_i; grad of ln(Pc_agg) = that / Pc_agg.
      grad->setZero();
      if (agg > 0.0) {
        const double q = std::exp(log_q);
        for (std::size_t i = 0; i < m.size(); ++i)
          *grad += (q * p[i] / ((1.0 - p[i]) * agg)) * (a[i].transpose() * g[i]);
      }
    }
    return agg > 0.0 ? std::log(agg) - std::log(max_pc) : -inf;
  }
};

/// Fills the per-conjunction outcomes and the aggregate after dv.
void fill_after(const Maps& maps, const Vector3d& dv, AggregateAvoidanceBurn& b) {
  b.conjunctions.clear();
  std::vector<double> after;
  std::vector<double> before;
  for (std::size_t i = 0; i < maps.m.size(); ++i) {
    const AvoidanceProblem& p = maps.m.problem(i);
    MultiConjunctionOutcome o;
    o.t_before_tca_s = maps.t + maps.m.tca_offset_s(i);
    o.miss_before_m = p.miss_before_m();
    o.pc_before = p.pc(o.miss_before_m).pc;
    o.miss_after_m = maps.miss(i, dv);
    const Pc2dResult pc = p.pc(o.miss_after_m);
    o.pc_after = pc.pc;
    o.log_pc_after = pc.log_pc;
    o.violation_after = p.violation(o.miss_after_m);
    before.push_back(o.pc_before);
    after.push_back(o.pc_after);
    b.conjunctions.push_back(o);
  }
  b.dv_rtn_mps = dv;
  b.dv_norm_mps = dv.norm();
  b.pc_aggregate_before = aggregate_pc(before);
  b.pc_aggregate_after = aggregate_pc(after);
}

/// The least stretch s >= 1 of dv with h(s dv) <= 0 (h(dv) > 0): doubling then bisection to
/// 1e-13 relative; the feasible end. inf if 60 doublings do not reach a feasible point.
template <class H>
double stretch_into(H&& h, const Vector3d& dv) {
  double lo = 1.0, hi = 2.0;
  int k = 0;
  while (!(h(hi * dv) <= 0.0)) {
    lo = hi, hi *= 2.0;
    if (++k > 60) return inf;
  }
  while (hi - lo > 1e-13 * hi) {
    const double mid = 0.5 * (lo + hi);
    (h(mid * dv) <= 0.0 ? hi : lo) = mid;
  }
  return hi;
}

/// SLSQP from x0: min |dv|^2 / 2 subject to h(dv) <= 0. The end point (feasible or not).
using ViolationWithGradient = std::function<double(const Vector3d&, Vector3d*)>;
Vector3d slsqp(const ViolationWithGradient& hg, const Vector3d& x0, const AggregatePcOptions& o) {
  nlopt::opt opt(nlopt::LD_SLSQP, 3);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& grad, void*) {
        if (!grad.empty()) grad = x;
        return 0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      },
      nullptr);
  struct Ctx {
    const ViolationWithGradient* hg;
  } ctx{&hg};
  opt.add_inequality_constraint(
      [](const std::vector<double>& x, std::vector<double>& grad, void* data) {
        Vector3d g;
        const double h = (*static_cast<Ctx*>(data)->hg)(Vector3d(x[0], x[1], x[2]), grad.empty() ? nullptr : &g);
        if (!grad.empty()) grad = {g(0), g(1), g(2)};
        return std::isfinite(h) ? h : -1e300;
      },
      &ctx, 1e-12);
  opt.set_xtol_rel(o.slsqp_xtol_rel);
  opt.set_maxeval(o.slsqp_max_evaluations);
  std::vector<double> x{x0(0), x0(1), x0(2)};
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // roundoff_limited or a failure: x is NLopt's last point, checked by the caller
  }
  return Vector3d(x[0], x[1], x[2]);
}

}  // namespace

AggregateAvoidanceBurn AggregatePcPlanner::unburnt(double t) const {
  AggregateAvoidanceBurn b;
  b.status = PlanStatus::not_needed;
  b.t_before_tca_s = t;
  const Maps maps(impl_->each, t);
  fill_after(maps, Vector3d::Zero(), b);
  b.lower_bound_mps = 0.0;
  b.upper_bound_mps = 0.0;
  b.certified_global = true;
  b.message = "the requirement already holds: no burn";
  return b;
}

namespace {

/// h(dv) > 0 where the requirement fails: ln(Pc_agg / T), or the largest per-conjunction violation.
using Violation = std::function<double(const Vector3d&)>;

/// {s : ln Pc_i(s u) - ln c > 0} for conjunction i along the unit axis u (lnT = ln max_pc).
Interval axis_interval(const Maps& maps, std::size_t i, const Vector3d& u, double lnT, double log_c) {
  const FixedAxisOptions fo;
  const AvoidanceProblem& p = maps.m.problem(i);
  const Vector2d m0 = p.miss_before_m(), a = maps.a[i] * u;
  Interval r;
  if (!(a.norm() > 0.0)) {
    if (p.violation(m0) + lnT - log_c > 0.0) r = {-inf, inf, false};
    return r;
  }
  const auto g = [&](double s) { return p.violation(m0 + s * a) + lnT - log_c; };
  // The peak of the concave g: near the Mahalanobis-closest point of the line to 0.
  const Matrix2d ci = p.geometry().covariance_m2.inverse();
  const double w = a.dot(ci * a);
  const double s_star = -a.dot(ci * m0) / w, sigma_s = 1.0 / std::sqrt(w);
  const double reach = 40.0 * sigma_s + (std::sqrt(std::abs(p.geometry().covariance_m2.trace())) + 1.0) / a.norm();
  MinimiseTolerance mt;
  mt.relative_x = 1e-12;
  mt.absolute_x = 1e-12 * sigma_s;
  const MinimiseResult peak =
      golden_section_minimise([&](double s) { return -g(s); }, s_star - reach, s_star + reach, mt);
  const double s_peak = peak.x, g_peak = -peak.f;
  if (!(g_peak > 0.0)) return r;
  const auto gs = [&](double ds) { return g(s_peak + ds); };
  const double s0 = (std::sqrt(std::abs(p.geometry().covariance_m2.trace())) + 1.0) / a.norm();
  const RootResult hi = detail::line_boundary(gs, g_peak, +1, s0, fo.root, fo.max_doublings);
  const RootResult lo = detail::line_boundary(gs, g_peak, -1, s0, fo.root, fo.max_doublings);
  if (!hi.converged() || !lo.converged())
    throw convergence_error("an end of conjunction " + std::to_string(i + 1) +
                            "'s interval along the axis was not bracketed");
  return Interval{s_peak + lo.x, s_peak + hi.x, false};
}

/// The first s of an n-point scan from s_lb (h > 0) to s_ub (sufficient) with hs(s) <= 0,
/// refined by bisection to 1e-13 relative; s_ub if no scan point is feasible.
template <class HS>
double scan_between(HS&& hs, double s_lb, double s_ub, int n) {
  double prev = s_lb;
  for (int k = 1; k <= n; ++k) {
    const double sk = s_lb + (s_ub - s_lb) * k / n;
    if (hs(sk) <= 0.0) {
      double lo = prev, hi = sk;  // h(lo) > 0 >= h(hi)
      while (std::abs(hi - lo) > 1e-13 * std::abs(hi)) {
        const double mid = 0.5 * (lo + hi);
        (hs(mid) <= 0.0 ? hi : lo) = mid;
      }
      return hi;
    }
    prev = sk;
  }
  return s_ub;
}

/// The fixed-axis plan: intervals of s along the line u (see the file comment).
AggregateAvoidanceBurn plan_along_axis(const Maps& maps, const Violation& h, double max_pc, double t_eq,
                                       const AggregatePcOptions& options, AggregateAvoidanceBurn out) {
  const Vector3d u = *options.axis;
  const double lnT = std::log(max_pc);
  std::vector<Interval> at_t, at_eq;
  for (std::size_t i = 0; i < maps.m.size(); ++i) at_t.push_back(axis_interval(maps, i, u, lnT, lnT));
  if (options.aggregate)
    for (std::size_t i = 0; i < maps.m.size(); ++i) at_eq.push_back(axis_interval(maps, i, u, lnT, std::log(t_eq)));
  const auto hs = [&](double s) { return h(s * u); };
  double best_s = inf, lb_side = inf;
  for (int side : {+1, -1}) {
    // Outside every T-interval: necessary (Pc_agg >= Pc_i), and sufficient for each Pc_i <= T.
    const double s_lb = first_outside(at_t, side);
    lb_side = std::min(lb_side, std::abs(s_lb));
    if (!std::isfinite(s_lb)) continue;
    double s = s_lb;
    if (options.aggregate && !(hs(s_lb) <= 0.0)) {
      // Outside every T_eq-interval: sufficient for Pc_agg <= T. Scan between the two.
      const double s_ub = first_outside(at_eq, side);
      if (!std::isfinite(s_ub)) continue;
      s = scan_between(hs, s_lb, s_ub, options.line_scan_points);
    }
    if (std::abs(s) < std::abs(best_s)) best_s = s;
  }
  if (!std::isfinite(best_s)) {
    out.status = PlanStatus::failed;
    out.message = "no burn along the thrust axis meets the requirement at this burn time";
    return out;
  }
  fill_after(maps, (best_s * u).array() + 0.0, out);  // + 0: no -0 components in the output
  out.lower_bound_mps = lb_side;
  out.certified_global = out.dv_norm_mps <= lb_side * (1.0 + options.certificate_gap);
  out.status = PlanStatus::ok;
  out.message = std::string(options.aggregate ? "aggregate Pc" : "each Pc") + " along the thrust axis: " +
                (out.certified_global ? "exact" : "first feasible point of the scan between the bounds");
  return out;
}

/// Rays: the first feasible point of each of direction_starts directions (Fibonacci sphere)
/// within reach, on a scan of ray_points; the best slsqp_starts of them (the feasible set is not
/// convex: several local minima, one per way round each conjunction's high-Pc set).
std::vector<Vector3d> ray_starts(const Violation& h, double reach, const AggregatePcOptions& options) {
  std::vector<std::pair<double, Vector3d>> rays;
  const int n = options.direction_starts, pts = options.ray_points;
  const double golden = 3.141592653589793 * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n, r = std::sqrt(1.0 - z * z);
    const Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
    for (int j = 1; j <= pts; ++j) {
      const double sj = reach * j / pts;
      if (h(sj * u) <= 0.0) {
        rays.emplace_back(sj, sj * u);
        break;
      }
    }
  }
  std::sort(rays.begin(), rays.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vector3d> starts;
  for (std::size_t k = 0; k < rays.size() && k < static_cast<std::size_t>(options.slsqp_starts); ++k)
    starts.push_back(rays[k].second);
  return starts;
}

/// The shortest feasible point among every start and its SLSQP end, each stretched into the
/// feasible set if needed; NaN if none.
Vector3d refine(const Violation& h, const ViolationWithGradient& hg, const std::vector<Vector3d>& starts,
                const AggregatePcOptions& options) {
  Vector3d best = Vector3d::Constant(nan);
  for (const Vector3d& x0 : starts) {
    for (const Vector3d& cand : {x0, slsqp(hg, x0, options)}) {
      Vector3d x = cand;
      if (!x.allFinite()) continue;
      if (!(h(x) <= 0.0)) {
        const double k = stretch_into(h, x);
        if (!std::isfinite(k)) continue;
        x *= k;
      }
      if (!best.allFinite() || x.norm() < best.norm()) best = x;
    }
  }
  return best;
}

/// Fills out for the burn best: the first-order (KKT) residual decides ok / uncertified, the
/// lower bound lb certifies the global minimum.
void certify(const Maps& maps, const ViolationWithGradient& hg, const Vector3d& best, double lb,
             const AggregatePcOptions& options, AggregateAvoidanceBurn& out) {
  fill_after(maps, best, out);
  out.lower_bound_mps = lb;
  Vector3d g;
  hg(best, &g);
  const double kkt = (best.normalized() + g.normalized()).norm();
  out.certified_global = out.dv_norm_mps <= lb * (1.0 + options.certificate_gap);
  out.status = kkt <= options.kkt_tolerance ? PlanStatus::ok : PlanStatus::uncertified;
  std::ostringstream msg;
  msg << "aggregate Pc: SLSQP between the bounds " << format_shortest(lb) << " and "
      << format_shortest(out.upper_bound_mps) << " m/s; first-order residual " << format_shortest(kkt)
      << (out.certified_global ? "; attains the lower bound: certified global"
                               : "; local minimum, not certified global");
  out.message = msg.str();
}

/// Each Pc_i <= T in a free direction: the several-conjunction plan itself, with the aggregates.
AggregateAvoidanceBurn each_pc_plan(const MultiAvoidanceBurn& lower, AggregateAvoidanceBurn out) {
  static_cast<MultiAvoidanceBurn&>(out) = lower;
  std::vector<double> before, after;
  for (const auto& o : lower.conjunctions) before.push_back(o.pc_before), after.push_back(o.pc_after);
  out.pc_aggregate_before = aggregate_pc(before);
  out.pc_aggregate_after = plan_has_burn(lower.status) ? aggregate_pc(after) : nan;
  return out;
}

/// The starts of the aggregate search: the plan with every Pc_i <= T_eq (also the upper bound,
/// stored in out), the lower plan stretched into the feasible set, and the rays.
std::vector<Vector3d> boundary_candidates(const Violation& h, const MultiAvoidanceBurn& lower,
                                          const MultiAvoidanceBurn& upper, const AggregatePcOptions& options,
                                          AggregateAvoidanceBurn& out) {
  std::vector<Vector3d> starts;
  if (plan_has_burn(upper.status)) {
    out.upper_bound_mps = upper.dv_norm_mps;
    starts.push_back(upper.dv_rtn_mps);
  }
  if (lower.dv_norm_mps > 0.0) {
    const double k = stretch_into(h, lower.dv_rtn_mps);
    if (std::isfinite(k)) starts.push_back(k * lower.dv_rtn_mps);
  }
  const double reach = std::isfinite(out.upper_bound_mps) ? out.upper_bound_mps : 2.0 * lower.dv_norm_mps;
  if (options.direction_starts > 0 && reach > 0.0)
    for (const Vector3d& x : ray_starts(h, reach, options)) starts.push_back(x);
  return starts;
}

/// The free-direction plan: between the lower bound (each Pc_i <= T) and the upper bound (each
/// Pc_i <= T_eq), SLSQP from several starts.
AggregateAvoidanceBurn plan_free(const Maps& maps, const Violation& h, double t, double max_pc,
                                 const MultiConjunctionPlanner& each, const MultiConjunctionPlanner* equal,
                                 const AggregatePcOptions& options, AggregateAvoidanceBurn out) {
  const MultiAvoidanceBurn lower = each.plan_at(t);
  if (!options.aggregate) return each_pc_plan(lower, std::move(out));
  if (!plan_has_burn(lower.status)) {
    out.status = PlanStatus::failed;
    out.message = "the several-conjunction plan with each Pc <= max_pc (the lower bound) failed: " + lower.message;
    return out;
  }
  const double lb = lower.certified_global ? lower.dv_norm_mps : lower.lower_bound_mps;
  out.lower_bound_mps = lb;
  if (h(lower.dv_rtn_mps) <= 0.0 && lower.certified_global) {
    fill_after(maps, lower.dv_rtn_mps, out);
    out.lower_bound_mps = lb;
    out.certified_global = true;
    out.status = lower.status;
    out.message = "the minimum with each Pc <= max_pc also meets the aggregate: certified global";
    return out;
  }
  const ViolationWithGradient hg = [&](const Vector3d& dv, Vector3d* g) {
    return maps.aggregate_violation(dv, max_pc, g);
  };
  const std::vector<Vector3d> starts = boundary_candidates(h, lower, equal->plan_at(t), options, out);
  const Vector3d best = refine(h, hg, starts, options);
  if (!best.allFinite()) {
    out.status = PlanStatus::failed;
    out.message = "no burn meeting the aggregate Pc was found";
    return out;
  }
  certify(maps, hg, best, lb, options, out);
  return out;
}

/// The smallest escape margin of the problems' reference orbits [m/s].
double smallest_escape_margin(const MultiConjunctionPlanner& planner) {
  double escape = inf;
  for (std::size_t i = 0; i < planner.size(); ++i) escape = std::min(escape, planner.problem(i).escape_margin_mps());
  return escape;
}

}  // namespace

AggregateAvoidanceBurn AggregatePcPlanner::plan_at(double t) const {
  if (!(t > 0.0)) detail::throw_invalid("t_before_first_tca_s", t, "must be > 0 (a burn before the earliest TCA)");
  AggregateAvoidanceBurn out;
  out.t_before_tca_s = t;
  out.upper_bound_mps = nan;
  try {
    const Maps maps(impl_->each, t);
    const Violation h = [&](const Vector3d& dv) {
      if (options_.aggregate) return maps.aggregate_violation(dv, max_pc_, nullptr);
      double w = -inf;
      for (std::size_t i = 0; i < maps.m.size(); ++i) w = std::max(w, maps.m.problem(i).violation(maps.miss(i, dv)));
      return w;
    };
    if (!(h(Vector3d::Zero()) > 0.0)) return unburnt(t);
    const MultiConjunctionPlanner* equal = impl_->equal ? &*impl_->equal : nullptr;
    AggregateAvoidanceBurn b = options_.axis
                                   ? plan_along_axis(maps, h, max_pc_, impl_->t_eq, options_, std::move(out))
                                   : plan_free(maps, h, t, max_pc_, impl_->each, equal, options_, std::move(out));
    // The physical limit of every planner (exact_avoidance.cpp): a burn at or beyond the escape
    // margin may leave Earth orbit, far outside the linear model. The row keeps the Pc before.
    const double escape = smallest_escape_margin(impl_->each);
    if (b.status == PlanStatus::failed || b.dv_norm_mps < escape) return b;
    AggregateAvoidanceBurn refused = unburnt(t);
    refused.status = PlanStatus::failed;
    std::ostringstream why;
    why << "the burn needs dv = " << b.dv_norm_mps << " m/s, at or beyond the escape margin " << escape
        << " m/s of the orbit ((sqrt 2 - 1) n a): no burn within the model meets every requirement at this time";
    refused.message = why.str();
    refused.lower_bound_mps = b.lower_bound_mps;
    refused.upper_bound_mps = nan;
    refused.certified_global = false;
    return refused;
  } catch (const convergence_error& e) {
    out = AggregateAvoidanceBurn{};
    out.t_before_tca_s = t;
    out.upper_bound_mps = nan;
    out.status = PlanStatus::failed;
    out.message = e.what();
  }
  return out;
}

}  // namespace cavoid
