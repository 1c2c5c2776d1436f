// Clopper-Pearson binomial interval; see binomial_interval.hpp.
#include "cavoid/numerics/binomial_interval.hpp"

#include <cmath>
#include <limits>

#include "cavoid/core/errors.hpp"

namespace cavoid {
namespace {

/// Continued fraction of I_x(a, b) (without the prefactor), modified Lentz: converges
/// quickly for x < (a + 1) / (a + b + 2); the caller uses the symmetry otherwise.
double beta_continued_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-15;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  // The number of terms needed grows as sqrt(max(a, b)); the limit is far above that.
  const long max_terms = 1000 + static_cast<long>(100.0 * std::sqrt(std::max(a, b)));
  for (long term = 1; term <= max_terms; ++term) {
    const double m = static_cast<double>(term), m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));  // even step d_2m
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));  // odd step d_2m+1
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) <= eps) return h;
  }
  throw convergence_error("regularized_incomplete_beta: continued fraction did not converge for a = " +
                          detail::format_value(a) + ", b = " + detail::format_value(b));
}

/// ln of x^a (1-x)^b / B(a, b).
double log_prefactor(double x, double a, double b) {
  return a * std::log(x) + b * std::log1p(-x) - (std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
}

/// The p in (0, 1) with I_p(a, b) = target (increasing in p), by bisection: on log p while
/// the bracket spans more than a factor 2 (p may be ~1e-12), then on p.
double inverse_incomplete_beta(double target, double a, double b) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 400; ++it) {
    const double mid = (lo > 0.0 && hi / lo > 2.0) ? std::sqrt(lo * hi) : (lo == 0.0 ? hi * 0.5 : 0.5 * (lo + hi));
    if (!(mid > lo && mid < hi)) break;
    if (regularized_incomplete_beta(mid, a, b) < target) {
      lo = mid;
    } else {
      hi = mid;
    }
    if (lo > 0.0 && hi - lo <= 1e-15 * hi) break;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  if (!(a > 0.0) || !std::isfinite(a)) detail::throw_invalid("incomplete beta a", a, "must be finite and > 0");
  if (!(b > 0.0) || !std::isfinite(b)) detail::throw_invalid("incomplete beta b", b, "must be finite and > 0");
  if (!(x >= 0.0 && x <= 1.0)) detail::throw_invalid("incomplete beta x", x, "must be in [0, 1]");
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(log_prefactor(x, a, b)) * beta_continued_fraction(x, a, b) / a;
  return 1.0 - std::exp(log_prefactor(x, a, b)) * beta_continued_fraction(1.0 - x, b, a) / b;
}

BinomialInterval clopper_pearson_interval(std::uint64_t hits, std::uint64_t trials, double confidence) {
  if (trials == 0) detail::throw_invalid("Monte Carlo trials", 0.0, "must be > 0");
  if (hits > trials) detail::throw_invalid("Monte Carlo hits", static_cast<double>(hits), "must be <= trials");
  if (!(confidence > 0.0 && confidence < 1.0)) detail::throw_invalid("confidence", confidence, "must be in (0, 1)");
  const double x = static_cast<double>(hits), n = static_cast<double>(trials);
  const double tail = 0.5 * (1.0 - confidence);
  BinomialInterval r;
  r.estimate = x / n;
  r.lower = hits == 0 ? 0.0 : inverse_incomplete_beta(tail, x, n - x + 1.0);
  r.upper = hits == trials ? 1.0 : inverse_incomplete_beta(1.0 - tail, x + 1.0, n - x);
  return r;
}

}  // namespace cavoid
