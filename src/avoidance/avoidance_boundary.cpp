// The boundary of a conjunction's violating set; see avoidance_boundary.hpp.
#include "cavoid/avoidance/avoidance_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

Vector2d unit(double alpha) { return Vector2d(std::cos(alpha), std::sin(alpha)); }

/// Plain Newton steps from the guess (from a table's neighbour the root is within ~1e-8, so
/// one or two steps settle it); NaN when a step leaves [x / 2, 2 x] or the slope has the wrong sign.
template <class FD>
double newton_from_guess(FD&& fd, double guess) {
  double x = guess;
  for (int k = 0; k < 6; ++k) {
    const auto [f, df] = fd(x);
    if (!std::isfinite(f) || !(df < 0.0)) break;
    const double next = x - f / df;
    if (!(next > 0.5 * x && next < 2.0 * x)) break;
    if (std::abs(next - x) <= 1e-14 * x) return next;
    x = next;
  }
  return nan_value;
}

}  // namespace

void AvoidanceBoundaryOptions::validate() const {
  if (points < 8) detail::throw_invalid("boundary points", points, "must be >= 8");
  detail::require_non_negative("boundary margin", margin);
}

AvoidanceBoundary::AvoidanceBoundary(const AvoidanceProblem& problem, const AvoidanceBoundaryOptions& options)
    : options_(options) {
  options.validate();
  by_pc_ = problem.requirement().kind == AvoidanceRequirement::Kind::max_pc;
  min_miss_m_ = problem.requirement().min_miss_m;
  whitening_ = by_pc_ ? Matrix2d(problem.pc_kernel().axes() * problem.pc_kernel().sigma_m().asDiagonal())
                      : Matrix2d::Identity();
  empty_ = !(problem.violation(Vector2d::Zero()) + options.margin > 0.0);
  if (empty_) return;
  const int n = options.points;
  rho_.assign(n, nan_value);
  drho_.assign(n, 0.0);
  // First guess: for HBR << sigma, Pc(L w) ~ Pc(0) exp(-|w|^2 / 2).
  double guess = by_pc_ ? std::sqrt(2.0 * std::max(problem.violation(Vector2d::Zero()), 1e-3)) : 1.0;
  for (int j = 0; j < n; ++j) {
    const double alpha = constants::pi * j / n;
    const double rho = radius(problem, alpha, guess);
    if (!std::isfinite(rho)) {
      std::ostringstream why;
      why << "boundary root find failed at angle " << alpha << " rad";
      failure_ = why.str();
      return;
    }
    rho_[j] = rho;
    guess = rho;
    drho_[j] = radius_slope(problem, alpha, rho);
  }
  points_m_.resize(2 * static_cast<std::size_t>(n));
  for (int j = 0; j < 2 * n; ++j) points_m_[j] = point(constants::pi * j / n, rho_[j % n]);
}

Vector2d AvoidanceBoundary::point(double alpha, double rho) const { return whitening_ * (rho * unit(alpha)); }

double AvoidanceBoundary::radius_slope(const AvoidanceProblem& problem, double alpha, double rho) const {
  // rho' from v(L rho(alpha) u(alpha)) = 0: grad v . L (rho' u + rho u_perp) = 0.
  Vector2d grad;
  problem.violation(whitening_ * (rho * unit(alpha)), &grad);
  const Vector2d u = unit(alpha), u_perp(-u(1), u(0));
  const double radial = grad.dot(whitening_ * u);
  return radial != 0.0 ? -rho * grad.dot(whitening_ * u_perp) / radial : 0.0;
}

double AvoidanceBoundary::radius_interpolated(double alpha) const {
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

double AvoidanceBoundary::radius_guess(double alpha) const {
  const int n = static_cast<int>(rho_.size());
  const double h = constants::pi / n;
  double x = std::fmod(alpha, constants::pi);
  if (x < 0) x += constants::pi;
  const int i = std::min(n - 1, static_cast<int>(x / h));
  const double t = x / h - i;
  return (1 - t) * rho_[i] + t * rho_[(i + 1) % n];
}

double AvoidanceBoundary::radius(const AvoidanceProblem& problem, double alpha, double guess) const {
  const Vector2d lu = whitening_ * unit(alpha);
  const double margin = options_.margin;
  if (!by_pc_) return min_miss_m_ * std::exp(margin) / lu.norm();
  auto fd = [&](double rho) {
    Vector2d grad;
    const double v = problem.violation(rho * lu, &grad) + margin;
    return std::pair<double, double>(v, grad.dot(lu));
  };
  if (guess > 0.0) {
    const double x = newton_from_guess(fd, guess);
    if (std::isfinite(x)) return x;
  }
  // Bracket [lo, hi] around the guess: v + margin > 0 at lo, < 0 at hi (v decreases along the ray).
  double lo = 0.0, hi = std::max(guess, 1e-3) * 1.01;
  if (guess > 0.0) {
    const double probe = guess * 0.99;
    if (fd(probe).first > 0.0) lo = probe;
  }
  for (int k = 0; k < 200 && fd(hi).first > 0.0; ++k) lo = hi, hi *= 2.0;
  RootTolerance tol;
  tol.relative_x = 1e-14;
  const RootResult r = safeguarded_newton(fd, lo, hi, std::clamp(guess, lo, hi), tol);
  return r.converged() ? r.x : nan_value;
}

}  // namespace cavoid
