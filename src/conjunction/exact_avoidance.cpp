// Exact minimum-|dv| avoidance burn by a one-dimensional search over the boundary; see exact_avoidance.hpp.
#include "cavoid/conjunction/exact_avoidance.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/burn_time_search.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

const char* avoidance_status_name(AvoidanceStatus status) {
  switch (status) {
    case AvoidanceStatus::ok:
      return "ok";
    case AvoidanceStatus::not_needed:
      return "not_needed";
    case AvoidanceStatus::uncertified:
      return "uncertified";
    case AvoidanceStatus::failed:
      return "failed";
  }
  return "unknown";
}

namespace {
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

Vector2d unit(double alpha) { return Vector2d(std::cos(alpha), std::sin(alpha)); }
}  // namespace

ExactAvoidancePlanner::ExactAvoidancePlanner(const AvoidanceProblem& problem, const ExactAvoidanceOptions& options)
    : problem_(problem), options_(options) {
  if (options.boundary_points < 8) detail::throw_invalid("boundary_points", options.boundary_points, "must be >= 8");
  detail::require_non_negative("certificate_gap", options.certificate_gap);
  if (options.max_splits < 1) detail::throw_invalid("max_splits", options.max_splits, "must be >= 1");
  detail::require_non_negative("margin", options.margin);
  detail::require_positive("kkt_tolerance", options.kkt_tolerance);
  const bool by_pc = problem.requirement().kind == AvoidanceRequirement::Kind::max_pc;
  whitening_ = by_pc ? Eigen::Matrix2d(problem.pc_kernel().axes() * problem.pc_kernel().sigma_m().asDiagonal())
                     : Eigen::Matrix2d::Identity();
  needed_ = problem.burn_needed();
  if (!needed_) return;
  const int n = options.boundary_points;
  rho_.assign(n, nan_value);
  drho_.assign(n, 0.0);
  // First guess: for HBR << sigma, Pc(L w) ~ Pc(0) exp(-|w|^2 / 2).
  double guess = by_pc ? std::sqrt(2.0 * std::max(problem.violation(Vector2d::Zero()), 1e-3)) : 1.0;
  for (int j = 0; j < n; ++j) {
    const double alpha = constants::pi * j / n;
    const double rho = rho_exact(alpha, guess);
    if (!std::isfinite(rho)) {
      std::ostringstream why;
      why << "boundary root find failed at angle " << alpha << " rad";
      boundary_failure_ = why.str();
      return;
    }
    rho_[j] = rho;
    guess = rho;
    // rho' from v(L rho(alpha) u(alpha)) = 0: grad v . L (rho' u + rho u_perp) = 0.
    Vector2d grad;
    problem.violation(whitening_ * (rho * unit(alpha)), &grad);
    const Vector2d u = unit(alpha), u_perp(-u(1), u(0));
    const double radial = grad.dot(whitening_ * u);
    drho_[j] = radial != 0.0 ? -rho * grad.dot(whitening_ * u_perp) / radial : 0.0;
  }
  points_.resize(2 * static_cast<std::size_t>(n));
  for (int j = 0; j < 2 * n; ++j) points_[j] = boundary_point(constants::pi * j / n, rho_[j % n]);
}

Vector2d ExactAvoidancePlanner::boundary_point(double alpha, double rho) const {
  return whitening_ * (rho * unit(alpha));
}

double ExactAvoidancePlanner::rho_interpolated(double alpha) const {
  const int n = static_cast<int>(rho_.size());
  const double h = constants::pi / n;
  double x = std::fmod(alpha, constants::pi);
  if (x < 0) x += constants::pi;
  int i = static_cast<int>(x / h);
  if (i >= n) i = n - 1;
  const double t = x / h - i;
  const int k = (i + 1) % n;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * rho_[i] + (t3 - 2 * t2 + t) * h * drho_[i] + (-2 * t3 + 3 * t2) * rho_[k] +
         (t3 - t2) * h * drho_[k];
}

double ExactAvoidancePlanner::rho_exact(double alpha, double guess) const {
  const Vector2d lu = whitening_ * unit(alpha);
  const double margin = options_.margin;
  if (problem_.requirement().kind == AvoidanceRequirement::Kind::min_miss)
    return problem_.requirement().min_miss_m * std::exp(margin) / lu.norm();
  auto fd = [&](double rho) {
    Vector2d grad;
    const double v = problem_.violation(rho * lu, &grad) + margin;
    return std::pair<double, double>(v, grad.dot(lu));
  };
  // Plain Newton from the guess first (the interpolated boundary is within ~1e-8 of the root,
  // so it converges in one or two steps); the bracketed search below if it does not.
  if (guess > 0.0) {
    double x = guess;
    for (int k = 0; k < 6; ++k) {
      const auto [f, df] = fd(x);
      if (!std::isfinite(f) || !(df < 0.0)) break;
      const double next = x - f / df;
      if (!(next > 0.5 * x && next < 2.0 * x)) break;
      if (std::abs(next - x) <= 1e-14 * x) return next;
      x = next;
    }
  }
  // Bracket [lo, hi] around the guess: v + margin > 0 at lo, < 0 at hi (v decreases along the ray).
  double lo = 0.0, hi = std::max(guess, 1e-3) * 1.01;
  if (guess > 0.0) {
    const double probe = guess * 0.99;
    if (fd(probe).first > 0.0) lo = probe;
  }
  for (int k = 0; k < 80 && fd(hi).first > 0.0; ++k) lo = hi, hi *= 2.0;
  RootTolerance tol;
  tol.relative_x = 1e-14;
  const RootResult r = safeguarded_newton(fd, lo, hi, std::clamp(guess, lo, hi), tol);
  return r.converged() ? r.x : nan_value;
}

AvoidanceBurn ExactAvoidancePlanner::finish(double t, const Vector2d& target, const Matrix23d& a,
                                            AvoidanceBurn burn) const {
  burn.t_before_tca_s = t;
  burn.dv_norm_mps = burn.dv_rtn_mps.norm();
  burn.miss_after_m = problem_.miss_before_m() + a * burn.dv_rtn_mps;
  const Pc2dResult pc = problem_.pc(burn.miss_after_m);
  burn.pc_after = pc.pc;
  burn.log_pc_after = pc.log_pc;
  Vector2d grad;
  burn.violation_after = problem_.violation(burn.miss_after_m, &grad);
  (void)target;
  if (!(burn.violation_after <= 0.0)) {
    std::ostringstream why;
    why << "the burn leaves the requirement violated (v = " << burn.violation_after << ")";
    burn.status = AvoidanceStatus::uncertified;
    burn.message = why.str();
  }
  return burn;
}

AvoidanceBurn ExactAvoidancePlanner::plan_at(double t_before_tca_s) const {
  detail::require_positive("burn time before TCA [s]", t_before_tca_s);
  AvoidanceBurn burn;
  burn.t_before_tca_s = t_before_tca_s;
  const Vector2d m0 = problem_.miss_before_m();
  if (!needed_) {
    burn.status = AvoidanceStatus::not_needed;
    burn.message = "requirement already met";
    burn.miss_after_m = m0;
    const Pc2dResult pc = problem_.pc(m0);
    burn.pc_after = pc.pc;
    burn.log_pc_after = pc.log_pc;
    burn.violation_after = problem_.violation(m0);
    return burn;
  }
  if (!boundary_failure_.empty()) {
    burn.status = AvoidanceStatus::failed;
    burn.message = boundary_failure_;
    return burn;
  }
  const Matrix23d a = problem_.miss_from_impulse(t_before_tca_s);
  const Eigen::JacobiSVD<Matrix23d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector2d s = svd.singularValues();
  const Eigen::Matrix2d u = svd.matrixU();
  const Eigen::Matrix<double, 3, 2> v = svd.matrixV().leftCols<2>();
  if (!(s(0) > 0.0)) {
    burn.status = AvoidanceStatus::failed;
    burn.message = "a burn at this time does not move the encounter-plane miss vector";
    return burn;
  }

  if (s(1) <= 1e-10 * s(0)) {
    // Rank 1: the reachable set is the line m0 + sigma d; take the nearer boundary crossing.
    const Vector2d d = u.col(0);
    const double margin = options_.margin;
    auto fd = [&](double x) {
      Vector2d grad;
      const double val = problem_.violation(m0 + x * d, &grad) + margin;
      return std::pair<double, double>(val, grad.dot(d));
    };
    double best_x = nan_value;
    const double scale = std::max({m0.norm(), problem_.pc_kernel().sigma_m()(0), problem_.pc_kernel().hbr_m(),
                                   problem_.requirement().min_miss_m});
    for (double dir : {1.0, -1.0}) {
      double lo = 0.0, hi = dir * scale;
      for (int k = 0; k < 80 && fd(hi).first > 0.0; ++k) lo = hi, hi *= 2.0;
      RootTolerance tol;
      tol.relative_x = 1e-14;
      const RootResult r = safeguarded_newton(fd, lo, hi, 0.5 * (lo + hi), tol);
      // The root is where v = -margin; a converged r.x is on the feasible side to rounding.
      if (r.converged() && (!std::isfinite(best_x) || std::abs(r.x) < std::abs(best_x))) best_x = r.x;
    }
    if (!std::isfinite(best_x)) {
      burn.status = AvoidanceStatus::failed;
      burn.message = "root find along the reachable line failed";
      return burn;
    }
    burn.dv_rtn_mps = svd.matrixV().col(0) * (best_x / s(0));
    burn.status = AvoidanceStatus::ok;
    burn.message = "rank-1 burn (reachable miss vectors form a line)";
    return finish(t_before_tca_s, m0 + best_x * d, a, burn);
  }

  const Eigen::Matrix2d reduce = s.cwiseInverse().asDiagonal() * u.transpose();  // Sigma^-1 U^T
  // In z = Sigma^-1 U^T (m - m0) the cost is |z| and S maps to a convex set containing z = 0.
  // Its boundary between two boundary points lies beyond their chord (the chord is inside the
  // convex set), so the distance from 0 to the chord is a lower bound on |z| over that arc:
  // branch and bound over arcs, splitting the one of least lower bound, until no arc can hold
  // a point cheaper than the best found by more than certificate_gap (relative).
  struct Arc {
    double a0, a1, rho0, rho1;
    Vector2d z0, z1;
    double lower;
    bool operator<(const Arc& o) const { return lower > o.lower; }  // min-heap on lower
  };
  auto to_z = [&](const Vector2d& b) { return Vector2d(reduce * (b - m0)); };
  auto chord_distance = [](const Vector2d& p, const Vector2d& q) {
    const Vector2d d = q - p;
    const double len2 = d.squaredNorm();
    const double tau = len2 > 0.0 ? std::clamp(-p.dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p + tau * d).norm();
  };
  const int n = static_cast<int>(rho_.size());
  const int total = 2 * n;
  const double h = constants::pi / n;
  std::vector<Vector2d> zs(total);
  double best_cost = std::numeric_limits<double>::infinity();
  Vector2d best_point = points_[0];
  double best_alpha = 0.0;
  for (int j = 0; j < total; ++j) {
    zs[j] = to_z(points_[j]);
    const double c = zs[j].norm();
    if (c < best_cost) best_cost = c, best_point = points_[j], best_alpha = h * j;
  }
  std::vector<Arc> heap;
  heap.reserve(static_cast<std::size_t>(total) + 2 * static_cast<std::size_t>(options_.max_splits) + 4);
  for (int j = 0; j < total; ++j) {
    const int k = (j + 1) % total;
    const Arc arc{h * j, h * (j + 1), rho_[j % n], rho_[k % n], zs[j], zs[k], chord_distance(zs[j], zs[k])};
    if (arc.lower < best_cost) heap.push_back(arc);
  }
  std::make_heap(heap.begin(), heap.end());
  int splits = 0;
  bool certified = false;
  // First split of an arc: at the minimum of the cubic-Hermite boundary's cost (near the true
  // minimum when the arc holds it); later splits: midpoints (each cuts the bound gap by ~4).
  auto interp_cost = [&](double alpha) { return to_z(boundary_point(alpha, rho_interpolated(alpha))).norm(); };
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end());
    const Arc arc = heap.back();
    heap.pop_back();
    if (arc.lower >= best_cost * (1.0 - options_.certificate_gap)) {
      certified = true;
      break;
    }
    if (splits >= options_.max_splits) {
      heap.push_back(arc);
      break;
    }
    ++splits;
    double split = 0.5 * (arc.a0 + arc.a1);
    if (arc.a1 - arc.a0 > 0.99 * h) {
      MinimiseTolerance tol;
      tol.relative_x = 0.0;
      tol.absolute_x = 1e-9 * h;
      const MinimiseResult m = golden_section_minimise(interp_cost, arc.a0, arc.a1, tol);
      split = std::clamp(m.x, arc.a0 + 1e-3 * h, arc.a1 - 1e-3 * h);
    }
    const double rho = rho_exact(split, rho_interpolated(split));
    if (!std::isfinite(rho)) {
      burn.status = AvoidanceStatus::failed;
      burn.message = "boundary root find failed during refinement";
      return burn;
    }
    const Vector2d b = boundary_point(split, rho);
    const Vector2d z = to_z(b);
    if (z.norm() < best_cost) best_cost = z.norm(), best_point = b, best_alpha = split;
    for (const Arc& child : {Arc{arc.a0, split, arc.rho0, rho, arc.z0, z, chord_distance(arc.z0, z)},
                             Arc{split, arc.a1, rho, arc.rho1, z, arc.z1, chord_distance(z, arc.z1)}}) {
      if (child.lower < best_cost) {
        heap.push_back(child);
        std::push_heap(heap.begin(), heap.end());
      }
    }
  }
  if (heap.empty()) certified = true;
  // Polish: secant steps on dc/dalpha with the exact boundary (rho' by implicit
  // differentiation), kept only while they lower the cost. The bound above certifies the
  // basin; this settles the point to rounding within it.
  auto exact_slope = [&](double alpha, Vector2d& point) {
    const double rho = rho_exact(alpha, rho_interpolated(alpha));
    if (!std::isfinite(rho)) return nan_value;
    const Vector2d uu = unit(alpha), up(-uu(1), uu(0));
    point = boundary_point(alpha, rho);
    Vector2d grad;
    problem_.violation(point, &grad);
    const double radial = grad.dot(whitening_ * uu);
    const double drho = radial != 0.0 ? -rho * grad.dot(whitening_ * up) / radial : 0.0;
    const Vector2d db = whitening_ * (drho * uu + rho * up);
    return 2.0 * to_z(point).dot(reduce * db);
  };
  {
    Vector2d p0, p1;
    double a0 = best_alpha, a1 = best_alpha + 1e-4 * h;
    // |dc/dalpha| below 1e-9 c: the cost is then within ~1e-18 relative of the local minimum.
    const double flat = 1e-9 * best_cost * best_cost;
    double s0 = exact_slope(a0, p0);
    double s1 = std::isfinite(s0) && std::abs(s0) > flat ? exact_slope(a1, p1) : s0;
    for (int k = 0; k < 6 && std::isfinite(s0) && std::isfinite(s1) && s1 != s0 && std::abs(s1) > flat; ++k) {
      const double a2 = a1 - s1 * (a1 - a0) / (s1 - s0);
      if (!(std::abs(a2 - best_alpha) < h)) break;
      Vector2d p2;
      const double s2 = exact_slope(a2, p2);
      if (!std::isfinite(s2)) break;
      const double c2 = to_z(p2).norm();
      if (c2 <= best_cost) best_cost = c2, best_point = p2, best_alpha = a2;
      if (std::abs(a2 - a1) <= 1e-13 * std::max(1.0, std::abs(a2))) break;
      a0 = a1, s0 = s1, a1 = a2, s1 = s2;
    }
  }
  double lower_bound = best_cost;
  for (const Arc& arc : heap) lower_bound = std::min(lower_bound, arc.lower);
  burn.dv_rtn_mps = v * (reduce * (best_point - m0));
  burn.status = AvoidanceStatus::ok;
  burn = finish(t_before_tca_s, best_point, a, burn);
  if (burn.status != AvoidanceStatus::ok) return burn;
  // First-order certificate: W (m - m0) antiparallel to grad v (grad v points into S).
  Vector2d grad;
  problem_.violation(burn.miss_after_m, &grad);
  const Vector2d wd = reduce.transpose() * (reduce * (burn.miss_after_m - m0));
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
  return burn;
}

AvoidanceBurn ExactAvoidancePlanner::best_in(const BurnWindow& window, double step_s) const {
  window.validate();
  detail::require_positive("burn-time step [s]", step_s);
  if (window.is_fixed()) return plan_at(window.t_min_before_tca_s);
  // The scan's cost is one exact plan per grid point: burn_time_scan refuses, before any
  // work, a step that implies more points than a sweep may have rows (the same limit, 1e7).
  const BurnTimeScan scan =
      burn_time_scan(window, step_s, 2.0 * constants::pi * problem_.linear_model().time_scale_s());
  auto score = [](const AvoidanceBurn& b) {
    return b.status == AvoidanceStatus::ok || b.status == AvoidanceStatus::not_needed
               ? b.dv_norm_mps
               : std::numeric_limits<double>::infinity();
  };
  return best_over_burn_times(
      scan, [&](double t) { return plan_at(t); }, score,
      [](const AvoidanceBurn& b) { return b.status == AvoidanceStatus::not_needed; });
}

std::vector<Vector2d> ExactAvoidancePlanner::boundary_m() const { return points_; }

}  // namespace cavoid
