// Exact minimum-|dv| avoidance burn by a one-dimensional search over the boundary; see exact_avoidance.hpp.
// clang-format off
#include "jacobi_svd.hpp"  // first: it silences a GCC warning inside Eigen
// clang-format on
#include "cavoid/avoidance/exact_avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

namespace {
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

Vector2d unit(double alpha) { return Vector2d(std::cos(alpha), std::sin(alpha)); }
}  // namespace

AvoidanceBurn avoidance_burn_at(const AvoidanceProblem& problem, double t_before_tca_s, const Vector3d& dv_rtn_mps) {
  AvoidanceBurn burn;
  burn.t_before_tca_s = t_before_tca_s;
  burn.dv_rtn_mps = dv_rtn_mps;
  burn.dv_norm_mps = dv_rtn_mps.norm();
  burn.miss_after_m = problem.miss_before_m() + problem.miss_from_impulse(t_before_tca_s) * dv_rtn_mps;
  const Pc2dResult pc = problem.pc(burn.miss_after_m);
  burn.pc_after = pc.pc;
  burn.log_pc_after = pc.log_pc;
  burn.violation_after = problem.violation(burn.miss_after_m);
  return burn;
}

ExactAvoidancePlanner::ExactAvoidancePlanner(const AvoidanceProblem& problem, const ExactAvoidanceOptions& options)
    : ExactAvoidancePlanner(std::make_shared<const AvoidanceProblem>(problem), options) {}

ExactAvoidancePlanner::ExactAvoidancePlanner(std::shared_ptr<const AvoidanceProblem> shared,
                                             const ExactAvoidanceOptions& options)
    : problem_(std::move(shared)), options_(options) {
  if (!problem_) throw invalid_argument("ExactAvoidancePlanner: problem is null");
  detail::require_non_negative("certificate_gap", options.certificate_gap);
  if (options.max_splits < 1) detail::throw_invalid("max_splits", options.max_splits, "must be >= 1");
  detail::require_positive("kkt_tolerance", options.kkt_tolerance);
  needed_ = problem_->burn_needed();
}

AvoidanceBurn ExactAvoidancePlanner::finish(double t, const Vector2d& target, const Matrix23d& a,
                                            AvoidanceBurn burn) const {
  burn.t_before_tca_s = t;
  burn.dv_norm_mps = burn.dv_rtn_mps.norm();
  burn.miss_after_m = problem_->miss_before_m() + a * burn.dv_rtn_mps;
  const Pc2dResult pc = problem_->pc(burn.miss_after_m);
  burn.pc_after = pc.pc;
  burn.log_pc_after = pc.log_pc;
  Vector2d grad;
  burn.violation_after = problem_->violation(burn.miss_after_m, &grad);
  (void)target;
  // Physical limit: the impulse must stay below the escape margin of the reference orbit:
  // beyond it the object may leave Earth orbit, far outside any linearised model (a burn
  // 1e-9 h before TCA, or an HBR of 1e150 m, asked for such burns).
  const double escape_margin = problem_->escape_margin_mps();
  if (!(burn.dv_norm_mps < escape_margin)) {
    std::ostringstream why;
    why << "the minimum burn needs dv = " << burn.dv_norm_mps << " m/s, at or beyond the escape margin "
        << escape_margin << " m/s of the orbit ((sqrt 2 - 1) n a): no burn within the model meets the requirement"
        << " at this time (burn earlier, or check the HBR and requirement)";
    AvoidanceBurn failed;
    failed.t_before_tca_s = t;
    failed.status = AvoidanceStatus::failed;
    failed.message = why.str();
    return failed;
  }
  if (!(burn.violation_after <= 0.0)) {
    std::ostringstream why;
    why << "the burn leaves the requirement violated (v = " << burn.violation_after << ")";
    burn.status = AvoidanceStatus::uncertified;
    burn.message = why.str();
  }
  return burn;
}

namespace {

/// The map from burn to miss at one burn time, A = U Sigma V^T.
struct MissMap {
  Matrix23d a;
  Vector2d s;
  Matrix2d u;
  Matrix3d v;

  explicit MissMap(const Matrix23d& a_in)
      : MissMap(a_in, Eigen::JacobiSVD<Matrix23d>(a_in, Eigen::ComputeFullU | Eigen::ComputeFullV)) {}
  MissMap(const Matrix23d& a_in, const Eigen::JacobiSVD<Matrix23d>& svd)
      : a(a_in), s(svd.singularValues()), u(svd.matrixU()), v(svd.matrixV()) {}
  bool moves() const { return s(0) > 0.0; }
  bool rank_one() const { return s(1) <= 1e-10 * s(0); }
};

/// Rank 1: the reachable set is the line m0 + x d (d = U col 0); the nearer of its two
/// crossings of the boundary (v = -margin). NaN when neither root find converges.
double nearer_line_crossing(const AvoidanceProblem& problem, const Vector2d& d, double margin) {
  const Vector2d m0 = problem.miss_before_m();
  auto fd = [&](double x) {
    Vector2d grad;
    const double val = problem.violation(m0 + x * d, &grad) + margin;
    return std::pair<double, double>(val, grad.dot(d));
  };
  double best_x = nan_value;
  const double scale = std::max(
      {m0.norm(), problem.pc_kernel().sigma_m()(0), problem.pc_kernel().hbr_m(), problem.requirement().min_miss_m});
  for (double dir : {1.0, -1.0}) {
    double lo = 0.0, hi = dir * scale;
    for (int k = 0; k < 80 && fd(hi).first > 0.0; ++k) lo = hi, hi *= 2.0;
    RootTolerance tol;
    tol.relative_x = 1e-14;
    const RootResult r = safeguarded_newton(fd, lo, hi, 0.5 * (lo + hi), tol);
    // The root is where v = -margin; a converged r.x is on the feasible side to rounding.
    if (r.converged() && (!std::isfinite(best_x) || std::abs(r.x) < std::abs(best_x))) best_x = r.x;
  }
  return best_x;
}

/// The rank-2 search (see the file comment of exact_avoidance.hpp). In z = Sigma^-1 U^T (m - m0)
/// the cost is |z| and S maps to a convex set containing z = 0. Its boundary between two
/// boundary points lies beyond their chord (the chord is inside the convex set), so the
/// distance from 0 to the chord is a lower bound on |z| over that arc: branch and bound over
/// arcs, splitting the one of least lower bound, until no arc can hold a point cheaper than
/// the best found by more than certificate_gap (relative).
class BoundarySearch {
 public:
  BoundarySearch(const AvoidanceProblem& problem, const MissMap& map, const ExactAvoidanceOptions& options)
      : problem_(problem),
        boundary_(problem.boundary()),
        options_(options),
        m0_(problem.miss_before_m()),
        reduce_(map.s.cwiseInverse().asDiagonal() * map.u.transpose()),  // Sigma^-1 U^T
        n_(static_cast<int>(problem.boundary().radii().size())),
        h_(constants::pi / n_) {}

  /// The table's boundary points as first candidates, and the arcs between them that can
  /// hold a cheaper point.
  void boundary_candidates() {
    const std::vector<double>& rho = boundary_.radii();
    const std::vector<Vector2d>& points = boundary_.points_m();
    const int total = 2 * n_;
    std::vector<Vector2d> zs(total);
    best_point_ = points[0];
    for (int j = 0; j < total; ++j) {
      zs[j] = to_z(points[j]);
      const double c = zs[j].norm();
      if (c < best_cost_) best_cost_ = c, best_point_ = points[j], best_alpha_ = h_ * j;
    }
    heap_.reserve(static_cast<std::size_t>(total) + 2 * static_cast<std::size_t>(options_.max_splits) + 4);
    for (int j = 0; j < total; ++j) {
      const int k = (j + 1) % total;
      const Arc arc{h_ * j, h_ * (j + 1), rho[j % n_], rho[k % n_], zs[j], zs[k], chord_distance(zs[j], zs[k])};
      if (arc.lower < best_cost_) heap_.push_back(arc);
    }
    std::make_heap(heap_.begin(), heap_.end());
  }

  /// Branch and bound until certified or the split budget is spent; false when a boundary
  /// root find fails. The first split of an arc is at the minimum of the cubic-Hermite
  /// boundary's cost (near the true minimum when the arc holds it); later splits at
  /// midpoints (each cuts the bound gap by ~4).
  bool refine() {
    auto interp_cost = [&](double alpha) {
      return to_z(boundary_.point(alpha, boundary_.radius_interpolated(alpha))).norm();
    };
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end());
      const Arc arc = heap_.back();
      heap_.pop_back();
      if (arc.lower >= best_cost_ * (1.0 - options_.certificate_gap)) {
        certified_ = true;
        break;
      }
      if (splits_ >= options_.max_splits) {
        heap_.push_back(arc);
        break;
      }
      ++splits_;
      double split = 0.5 * (arc.a0 + arc.a1);
      if (arc.a1 - arc.a0 > 0.99 * h_) {
        MinimiseTolerance tol;
        tol.relative_x = 0.0;
        tol.absolute_x = 1e-9 * h_;
        const MinimiseResult m = golden_section_minimise(interp_cost, arc.a0, arc.a1, tol);
        split = std::clamp(m.x, arc.a0 + 1e-3 * h_, arc.a1 - 1e-3 * h_);
      }
      const double rho = boundary_.radius(problem_, split, boundary_.radius_interpolated(split));
      if (!std::isfinite(rho)) return false;
      const Vector2d b = boundary_.point(split, rho);
      const Vector2d z = to_z(b);
      if (z.norm() < best_cost_) best_cost_ = z.norm(), best_point_ = b, best_alpha_ = split;
      for (const Arc& child : {Arc{arc.a0, split, arc.rho0, rho, arc.z0, z, chord_distance(arc.z0, z)},
                               Arc{split, arc.a1, rho, arc.rho1, z, arc.z1, chord_distance(z, arc.z1)}}) {
        if (child.lower < best_cost_) {
          heap_.push_back(child);
          std::push_heap(heap_.begin(), heap_.end());
        }
      }
    }
    if (heap_.empty()) certified_ = true;
    return true;
  }

  /// Secant steps on dc/dalpha with the exact boundary (rho' by implicit differentiation),
  /// kept only while they lower the cost. The bound certifies the basin; this settles the
  /// point to rounding within it.
  void polish() {
    Vector2d p0, p1;
    double a0 = best_alpha_, a1 = best_alpha_ + 1e-4 * h_;
    // |dc/dalpha| below 1e-9 c: the cost is then within ~1e-18 relative of the local minimum.
    const double flat = 1e-9 * best_cost_ * best_cost_;
    double s0 = exact_slope(a0, p0);
    double s1 = std::isfinite(s0) && std::abs(s0) > flat ? exact_slope(a1, p1) : s0;
    for (int k = 0; k < 6 && std::isfinite(s0) && std::isfinite(s1) && s1 != s0 && std::abs(s1) > flat; ++k) {
      const double a2 = a1 - s1 * (a1 - a0) / (s1 - s0);
      if (!(std::abs(a2 - best_alpha_) < h_)) break;
      Vector2d p2;
      const double s2 = exact_slope(a2, p2);
      if (!std::isfinite(s2)) break;
      const double c2 = to_z(p2).norm();
      if (c2 <= best_cost_) best_cost_ = c2, best_point_ = p2, best_alpha_ = a2;
      if (std::abs(a2 - a1) <= 1e-13 * std::max(1.0, std::abs(a2))) break;
      a0 = a1, s0 = s1, a1 = a2, s1 = s2;
    }
  }

  /// The least lower bound of the arcs left (the certificate), at most the best cost.
  double lower_bound() const {
    double lower = best_cost_;
    for (const Arc& arc : heap_) lower = std::min(lower, arc.lower);
    return lower;
  }
  bool certified() const { return certified_; }
  int splits() const { return splits_; }
  double best_cost() const { return best_cost_; }
  const Vector2d& best_point() const { return best_point_; }
  const Matrix2d& reduce() const { return reduce_; }

 private:
  struct Arc {
    double a0, a1, rho0, rho1;
    Vector2d z0, z1;
    double lower;
    bool operator<(const Arc& o) const { return lower > o.lower; }  // min-heap on lower
  };

  Vector2d to_z(const Vector2d& b) const { return Vector2d(reduce_ * (b - m0_)); }
  static double chord_distance(const Vector2d& p, const Vector2d& q) {
    const Vector2d d = q - p;
    const double len2 = d.squaredNorm();
    const double tau = len2 > 0.0 ? std::clamp(-p.dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p + tau * d).norm();
  }
  /// dc/dalpha at the exact boundary point of alpha (returned in `point`); NaN on failure.
  double exact_slope(double alpha, Vector2d& point) const {
    const double rho = boundary_.radius(problem_, alpha, boundary_.radius_interpolated(alpha));
    if (!std::isfinite(rho)) return nan_value;
    const Vector2d uu = unit(alpha), up(-uu(1), uu(0));
    point = boundary_.point(alpha, rho);
    const double drho = boundary_.radius_slope(problem_, alpha, rho);
    const Vector2d db = boundary_.whitening() * (drho * uu + rho * up);
    return 2.0 * to_z(point).dot(reduce_ * db);
  }

  const AvoidanceProblem& problem_;
  const AvoidanceBoundary& boundary_;
  const ExactAvoidanceOptions& options_;
  Vector2d m0_;
  Matrix2d reduce_;
  int n_;
  double h_;
  std::vector<Arc> heap_;
  double best_cost_ = std::numeric_limits<double>::infinity();
  Vector2d best_point_ = Vector2d::Zero();
  double best_alpha_ = 0.0;
  int splits_ = 0;
  bool certified_ = false;
};

}  // namespace

AvoidanceBurn ExactAvoidancePlanner::plan_at(double t_before_tca_s) const {
  detail::require_positive("burn time before TCA [s]", t_before_tca_s);
  problem_->check_burn_time(t_before_tca_s);  // also when no burn is needed (plan_at(1e300) was ok)
  if (!needed_) return not_needed(t_before_tca_s);
  AvoidanceBurn burn;
  burn.t_before_tca_s = t_before_tca_s;
  const AvoidanceBoundary& boundary = problem_->boundary();
  if (!boundary.failure().empty()) {
    burn.status = AvoidanceStatus::failed;
    burn.message = boundary.failure();
    return burn;
  }
  const MissMap map(problem_->miss_from_impulse(t_before_tca_s));
  if (!map.moves()) {
    burn.status = AvoidanceStatus::failed;
    burn.message = "a burn at this time does not move the encounter-plane miss vector";
    return burn;
  }
  if (map.rank_one()) {
    const double x = nearer_line_crossing(*problem_, map.u.col(0), boundary.margin());
    if (!std::isfinite(x)) {
      burn.status = AvoidanceStatus::failed;
      burn.message = "root find along the reachable line failed";
      return burn;
    }
    burn.dv_rtn_mps = map.v.col(0) * (x / map.s(0));
    burn.status = AvoidanceStatus::ok;
    burn.message = "rank-1 burn (reachable miss vectors form a line)";
    return finish(t_before_tca_s, problem_->miss_before_m() + x * Vector2d(map.u.col(0)), map.a, burn);
  }
  BoundarySearch search(*problem_, map, options_);
  search.boundary_candidates();
  if (!search.refine()) {
    burn.status = AvoidanceStatus::failed;
    burn.message = "boundary root find failed during refinement";
    return burn;
  }
  search.polish();
  burn.dv_rtn_mps = map.v.leftCols<2>() * (search.reduce() * (search.best_point() - problem_->miss_before_m()));
  burn.status = AvoidanceStatus::ok;
  burn = finish(t_before_tca_s, search.best_point(), map.a, burn);
  if (burn.status != AvoidanceStatus::ok) return burn;
  certify(burn, search.reduce(), search.certified(), search.splits(), search.best_cost(), search.lower_bound());
  return burn;
}

AvoidanceBurn ExactAvoidancePlanner::not_needed(double t_before_tca_s) const {
  AvoidanceBurn burn;
  burn.t_before_tca_s = t_before_tca_s;
  const Vector2d m0 = problem_->miss_before_m();
  burn.status = AvoidanceStatus::not_needed;
  burn.message = "requirement already met";
  burn.miss_after_m = m0;
  const Pc2dResult pc = problem_->pc(m0);
  burn.pc_after = pc.pc;
  burn.log_pc_after = pc.log_pc;
  burn.violation_after = problem_->violation(m0);
  return burn;
}

void ExactAvoidancePlanner::certify(AvoidanceBurn& burn, const Matrix2d& reduce, bool certified, int splits,
                                    double best_cost, double lower_bound) const {
  // First-order certificate: W (m - m0) antiparallel to grad v (grad v points into S).
  Vector2d grad;
  problem_->violation(burn.miss_after_m, &grad);
  const Vector2d wd = reduce.transpose() * (reduce * (burn.miss_after_m - problem_->miss_before_m()));
  const double cross = wd(0) * grad(1) - wd(1) * grad(0);
  const double norms = wd.norm() * grad.norm();
  const double sine = norms > 0.0 ? std::abs(cross) / norms : 1.0;
  std::ostringstream msg;
  msg << splits << " boundary splits; global minimum within " << (1.0 - lower_bound / best_cost)
      << " (relative) of the certified lower bound; KKT sine " << sine;
  burn.message = msg.str();
  if (!certified) {
    burn.status = AvoidanceStatus::uncertified;
    burn.message = "branch and bound budget spent: " + burn.message;
  } else if (!(wd.dot(grad) < 0.0) || sine > options_.kkt_tolerance) {
    burn.status = AvoidanceStatus::uncertified;
    burn.message = "first-order check failed: " + burn.message;
  }
}

AvoidanceBurn ExactAvoidancePlanner::best_in(const BurnWindow& window, double step_s) const {
  // The scan's cost is one exact plan per grid point: burn_time_scan refuses, before any
  // work, a step that implies more points than a sweep may have rows (constants::max_rows).
  return best_burn_in(*this, window, step_s, 2.0 * constants::pi * problem_->model().time_scale_s());
}

std::vector<Vector2d> ExactAvoidancePlanner::boundary_m() const { return problem_->boundary().points_m(); }

}  // namespace cavoid
