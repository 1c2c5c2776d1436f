#pragma once
/// @file minimise_1d.hpp
/// Golden-section search for the minimum of a unimodal function on an interval.

#include <cmath>
#include <limits>

namespace cavoid {

enum class MinimiseStatus {
  converged,       ///< interval below the x tolerance
  max_iterations,  ///< budget spent: x is the best point seen, not certified
  non_finite,      ///< f returned NaN or infinity
};

struct MinimiseTolerance {
  /// sqrt(eps): a smooth minimum cannot be located more finely from f values alone.
  static constexpr double sqrt_eps = 1.4901161193847656e-08;
  double relative_x = sqrt_eps;
  /// Absolute floor on the x tolerance, in the units of x.
  double absolute_x = 0.0;
  int max_iterations = 200;
  double x_tolerance(double x) const { return std::fmax(absolute_x, relative_x * std::abs(x)); }
};

struct MinimiseResult {
  double x = std::numeric_limits<double>::quiet_NaN();
  double f = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  MinimiseStatus status = MinimiseStatus::max_iterations;
  bool converged() const { return status == MinimiseStatus::converged; }
};

/// Golden-section search on [lo, hi] (lo < hi). For a unimodal f the result is within the
/// tolerance of the minimiser; for any f it is the best of the points evaluated, which
/// include neither end (compare the ends yourself when the minimum may sit on one).
template <class F>
MinimiseResult golden_section_minimise(F&& f, double lo, double hi, const MinimiseTolerance& tol = {}) {
  constexpr double inv_phi = 0.6180339887498949;  // (sqrt 5 - 1) / 2
  MinimiseResult r;
  double a = lo, b = hi;
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = f(c), fd = f(d);
  for (r.iterations = 0; r.iterations < tol.max_iterations; ++r.iterations) {
    if (!std::isfinite(fc) || !std::isfinite(fd)) {
      r.status = MinimiseStatus::non_finite;
      r.x = std::isfinite(fc) ? d : c;
      r.f = std::isfinite(fc) ? fd : fc;
      return r;
    }
    if (std::abs(b - a) <= tol.x_tolerance(0.5 * (a + b))) {
      r.status = MinimiseStatus::converged;
      break;
    }
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - inv_phi * (b - a);
      fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + inv_phi * (b - a);
      fd = f(d);
    }
  }
  if (fc < fd) {
    r.x = c, r.f = fc;
  } else {
    r.x = d, r.f = fd;
  }
  return r;
}

}  // namespace cavoid
