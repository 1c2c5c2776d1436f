#pragma once
/// @file roots.hpp
/// Bracketed one-dimensional root finders: bisection, Illinois (regula falsi with the
/// Illinois modification) and a safeguarded Newton iteration. Each keeps a sign-change
/// bracket, so none can diverge; each returns a status instead of a plausible number.
///
/// Tolerances are relative to the problem by construction: the iteration stops when the
/// bracket is below x_tolerance(x) = max(absolute_x, relative_x |x|), or when |f| is at or
/// below absolute_f (0 by default: only an exact zero counts).

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>  // std::pair, for safeguarded_newton

namespace cavoid {

enum class RootStatus {
  converged,       ///< bracket below the x tolerance, or |f| <= absolute_f
  max_iterations,  ///< iteration budget spent: x is the best point, not a certified root
  not_bracketed,   ///< f(lo) and f(hi) do not differ in sign (or are not finite)
  non_finite,      ///< f returned NaN or infinity inside the bracket
};

/// "converged", "max_iterations", "not_bracketed" or "non_finite".
inline const char* root_status_name(RootStatus status) {
  switch (status) {
    case RootStatus::converged:
      return "converged";
    case RootStatus::max_iterations:
      return "max_iterations";
    case RootStatus::not_bracketed:
      return "not_bracketed";
    case RootStatus::non_finite:
      return "non_finite";
  }
  return "unknown";
}

struct RootTolerance {
  /// Four ulps of |x|: the smallest bracket double precision can resolve reliably.
  static constexpr double four_ulps = 4.0 * std::numeric_limits<double>::epsilon();
  double relative_x = four_ulps;
  /// Absolute floor on the x tolerance, in the units of x (0: purely relative; a root at
  /// x = 0 then converges through the bracket collapsing to adjacent doubles).
  double absolute_x = 0.0;
  /// Accept x as soon as |f(x)| <= absolute_f, in the units of f.
  double absolute_f = 0.0;
  int max_iterations = 200;

  double x_tolerance(double x) const { return std::max(absolute_x, relative_x * std::abs(x)); }
};

struct RootResult {
  /// The root estimate (for not_bracketed: the end with the smaller |f|).
  double x = std::numeric_limits<double>::quiet_NaN();
  /// f(x).
  double f = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  RootStatus status = RootStatus::not_bracketed;
  /// The final bracket [lo, hi] containing the sign change.
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();

  bool converged() const { return status == RootStatus::converged; }
};

namespace detail {

inline bool opposite_signs(double a, double b) { return (a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0); }

/// True when [lo, hi] is below the tolerance or holds no double strictly inside.
inline bool bracket_closed(double lo, double hi, const RootTolerance& tol) {
  const double mid = 0.5 * (lo + hi);
  return std::abs(hi - lo) <= tol.x_tolerance(mid) || !(mid > std::min(lo, hi) && mid < std::max(lo, hi));
}

/// Common start: checks the bracket, returns a finished result if an end is a root.
inline bool start_bracket(double lo, double f_lo, double hi, double f_hi, const RootTolerance& tol, RootResult& r) {
  r.lo = lo, r.hi = hi;
  const bool lo_better = std::abs(f_lo) <= std::abs(f_hi);
  r.x = lo_better ? lo : hi;
  r.f = lo_better ? f_lo : f_hi;
  if (!std::isfinite(f_lo) || !std::isfinite(f_hi) || !opposite_signs(f_lo, f_hi)) {
    r.status = std::isnan(f_lo) || std::isnan(f_hi) ? RootStatus::non_finite : RootStatus::not_bracketed;
    return true;
  }
  if (std::abs(r.f) <= tol.absolute_f || r.f == 0.0) {
    r.status = RootStatus::converged;
    return true;
  }
  return false;
}

}  // namespace detail

/// Bisection on [lo, hi] with f(lo), f(hi) of opposite signs (given, to save two calls).
template <class F>
RootResult bisect(F&& f, double lo, double f_lo, double hi, double f_hi, const RootTolerance& tol = {}) {
  RootResult r;
  if (detail::start_bracket(lo, f_lo, hi, f_hi, tol, r)) return r;
  for (r.iterations = 0; r.iterations < tol.max_iterations; ++r.iterations) {
    if (detail::bracket_closed(lo, hi, tol)) {
      r.status = RootStatus::converged;
      break;
    }
    const double mid = 0.5 * (lo + hi);
    const double f_mid = f(mid);
    if (!std::isfinite(f_mid)) {
      r.x = mid, r.f = f_mid, r.status = RootStatus::non_finite;
      return r;
    }
    if (std::abs(f_mid) < std::abs(r.f) || r.iterations == 0) r.x = mid, r.f = f_mid;
    if (std::abs(f_mid) <= tol.absolute_f || f_mid == 0.0) {
      r.x = mid, r.f = f_mid, r.status = RootStatus::converged;
      r.lo = r.hi = mid;
      return r;
    }
    if (detail::opposite_signs(f_lo, f_mid)) {
      hi = mid, f_hi = f_mid;
    } else {
      lo = mid, f_lo = f_mid;
    }
  }
  if (r.iterations >= tol.max_iterations) r.status = RootStatus::max_iterations;
  if (r.status == RootStatus::converged) {
    // The end of the final bracket with the smaller |f| (both are within the tolerance).
    const bool lo_better = std::abs(f_lo) <= std::abs(f_hi);
    r.x = lo_better ? lo : hi;
    r.f = lo_better ? f_lo : f_hi;
  }
  r.lo = lo, r.hi = hi;
  return r;
}

/// Bisection that evaluates the ends itself.
template <class F>
RootResult bisect(F&& f, double lo, double hi, const RootTolerance& tol = {}) {
  const double f_lo = f(lo), f_hi = f(hi);
  return bisect(f, lo, f_lo, hi, f_hi, tol);
}

/// Illinois method: regula falsi on the bracket ends, with the weight of an end that is
/// kept twice in a row halved (superlinear, order about 1.44, and never leaves the bracket).
template <class F>
RootResult illinois(F&& f, double a, double f_a, double b, double f_b, const RootTolerance& tol = {}) {
  RootResult r;
  if (detail::start_bracket(a, f_a, b, f_b, tol, r)) return r;
  int side = 0;  // which end was kept last: -1 a, +1 b
  for (r.iterations = 0; r.iterations < tol.max_iterations; ++r.iterations) {
    if (detail::bracket_closed(a, b, tol)) {
      r.status = RootStatus::converged;
      break;
    }
    double x = b - f_b * (b - a) / (f_b - f_a);
    // Safeguard: a secant step onto (or outside) an end is replaced by bisection.
    if (!(x > std::min(a, b) && x < std::max(a, b))) x = 0.5 * (a + b);
    const double f_x = f(x);
    if (!std::isfinite(f_x)) {
      r.x = x, r.f = f_x, r.status = RootStatus::non_finite;
      r.lo = std::min(a, b), r.hi = std::max(a, b);
      return r;
    }
    if (std::abs(f_x) <= std::abs(r.f)) r.x = x, r.f = f_x;
    if (std::abs(f_x) <= tol.absolute_f || f_x == 0.0) {
      r.x = x, r.f = f_x, r.status = RootStatus::converged;
      r.lo = r.hi = x;
      return r;
    }
    if (detail::opposite_signs(f_x, f_b)) {
      a = b, f_a = f_b;  // the sign change is between x and the old b
      side = 0;
    } else {
      if (side == -1) f_a *= 0.5;  // a kept twice in a row: Illinois
      side = -1;
    }
    b = x, f_b = f_x;
  }
  if (r.iterations >= tol.max_iterations) r.status = RootStatus::max_iterations;
  r.lo = std::min(a, b), r.hi = std::max(a, b);
  return r;
}

template <class F>
RootResult illinois(F&& f, double lo, double hi, const RootTolerance& tol = {}) {
  const double f_lo = f(lo), f_hi = f(hi);
  return illinois(f, lo, f_lo, hi, f_hi, tol);
}

/// Safeguarded Newton on [lo, hi] (a sign-change bracket) from x0: f_and_derivative(x)
/// returns std::pair{f(x), f'(x)}. A Newton step that leaves the bracket, or does not at
/// least halve |f| every second step, is replaced by bisection; quadratic near a simple root.
template <class FD>
RootResult safeguarded_newton(FD&& f_and_derivative, double lo, double hi, double x0, const RootTolerance& tol = {}) {
  RootResult r;
  const double f_lo = f_and_derivative(lo).first, f_hi = f_and_derivative(hi).first;
  if (detail::start_bracket(lo, f_lo, hi, f_hi, tol, r)) return r;
  // The bracket as the points where f < 0 and f > 0: its orientation never matters.
  double x_neg = f_lo < 0.0 ? lo : hi, x_pos = f_lo < 0.0 ? hi : lo;
  double x = std::clamp(x0, std::min(lo, hi), std::max(lo, hi));
  double step = std::abs(hi - lo), step_before = step;
  for (r.iterations = 0; r.iterations < tol.max_iterations; ++r.iterations) {
    const auto [fx, dfx] = f_and_derivative(x);
    if (!std::isfinite(fx)) {
      r.x = x, r.f = fx, r.status = RootStatus::non_finite;
      break;
    }
    if (std::abs(fx) <= std::abs(r.f)) r.x = x, r.f = fx;
    if (std::abs(fx) <= tol.absolute_f || fx == 0.0) {
      r.x = x, r.f = fx, r.status = RootStatus::converged;
      x_neg = x_pos = x;
      break;
    }
    (fx < 0.0 ? x_neg : x_pos) = x;
    const double a = std::min(x_neg, x_pos), b = std::max(x_neg, x_pos);
    if (detail::bracket_closed(a, b, tol)) {
      r.status = RootStatus::converged;
      break;
    }
    double next = std::isfinite(dfx) && dfx != 0.0 ? x - fx / dfx : std::numeric_limits<double>::quiet_NaN();
    // Bisect when Newton leaves the bracket or does not shrink fast enough: the step must
    // be below half the step before last (the rule of Numerical Recipes' rtsafe).
    if (!(next > a && next < b) || !(2.0 * std::abs(next - x) < step_before)) next = 0.5 * (a + b);
    step_before = step;
    step = std::abs(next - x);
    x = next;
    if (step <= tol.x_tolerance(x)) {
      const double fn = f_and_derivative(x).first;
      if (std::isfinite(fn) && std::abs(fn) <= std::abs(r.f)) r.x = x, r.f = fn;
      r.status = RootStatus::converged;
      break;
    }
  }
  if (r.iterations >= tol.max_iterations) r.status = RootStatus::max_iterations;
  r.lo = std::min(x_neg, x_pos), r.hi = std::max(x_neg, x_pos);
  return r;
}

}  // namespace cavoid
