// 2-D probability of collision by a one-dimensional adaptive Gauss-Kronrod integral; see pc_2d.hpp.
#include "cavoid/conjunction/pc_2d.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {
namespace {

constexpr double log_sqrt_2pi = 0.91893853320467274178;
constexpr double inv_sqrt_2pi = 0.39894228040143267794;
constexpr double sqrt_half = 0.70710678118654752440;
constexpr double inv_sqrt_pi = 0.56418958354775628695;

/// erfcx(x) = exp(x^2) erfc(x) for x >= 21 by its asymptotic series: the terms fall by
/// (2k - 1) / (2 x^2) <= 1 / 44 each, so ten of them reach 1e-18 relative.
double erfcx_large(double x) {
  const double inv_2x2 = 1.0 / (2.0 * x * x);
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 12; ++k) {
    term *= -(2.0 * k - 1.0) * inv_2x2;
    sum += term;
  }
  return inv_sqrt_pi * sum / x;
}

/// Phi(b) - Phi(a) and phi(a) - phi(b) for the standard normal, on [a, b] = [mu - w, mu + w],
/// both as exp(log_scale) * mantissa with the mantissa of order one or more (never underflowing
/// where the product is representable).
struct NormalInterval {
  double log_scale;
  double mass;   ///< (Phi(b) - Phi(a)) / exp(log_scale)
  double slope;  ///< (phi(a) - phi(b)) / exp(log_scale)
};

/// Q(a) - Q(b) with 0 <= a < b, Q the upper tail; wide enough ((b - a)(1 + a) > 1) that the
/// difference loses at most a factor e^-1/2 to cancellation.
NormalInterval upper_tail(double a, double b) {
  if (a <= 30.0) {  // Q(30) ~ 5e-198: the mantissa stays far from underflow
    const double qa = 0.5 * std::erfc(a * sqrt_half), qb = 0.5 * std::erfc(b * sqrt_half);
    return {0.0, qa - qb, inv_sqrt_2pi * (std::exp(-0.5 * a * a) - std::exp(-0.5 * b * b))};
  }
  const double ratio = std::exp(-0.5 * (b - a) * (b + a));  // phi(b) / phi(a)
  return {-0.5 * a * a, 0.5 * (erfcx_large(a * sqrt_half) - ratio * erfcx_large(b * sqrt_half)),
          inv_sqrt_2pi * (1.0 - ratio)};
}

NormalInterval normal_interval(double mu, double w) {
  const double a = mu - w, b = mu + w;
  if (w * (1.0 + std::abs(mu)) <= 1.0) {
    // Short interval: phi(mu + s) = phi(mu) exp(-mu s - s^2 / 2) = phi(mu) sum_n He_n(mu) (-s)^n / n!
    // (the Hermite generating function); integrated over [-w, w] the odd terms vanish:
    // Phi(b) - Phi(a) = phi(mu) 2 w sum_k He_2k(mu) w^2k / ((2k + 1) (2k)!). With
    // e_n = He_n(mu) w^n / n!, e_{n+1} = (mu w e_n - w^2 e_{n-1}) / (n + 1); |e_n| <= (|mu| w + w)^n / n!.
    const double muw = mu * w, w2 = w * w;
    double e_prev = 1.0, e = muw, sum = 1.0;
    for (int n = 1; n < 60; ++n) {
      const double e_next = (muw * e - w2 * e_prev) / (n + 1);
      e_prev = e;
      e = e_next;
      if ((n + 1) % 2 == 0) sum += e / (n + 2);
      if (std::abs(e) + std::abs(e_prev) <= 1e-18 * std::abs(sum)) break;
    }
    // phi(a) - phi(b) = phi(mu) e^{-w^2/2} (e^{mu w} - e^{-mu w}).
    return {-0.5 * mu * mu - log_sqrt_2pi, 2.0 * w * sum, std::exp(-0.5 * w2) * 2.0 * std::sinh(muw)};
  }
  if (a >= 0.0) return upper_tail(a, b);
  if (b <= 0.0) {
    const NormalInterval m = upper_tail(-b, -a);  // Phi(b) - Phi(a) = Q(-b) - Q(-a)
    return {m.log_scale, m.mass, -m.slope};
  }
  return {0.0, 0.5 * (std::erf(b * sqrt_half) + std::erf(-a * sqrt_half)),
          inv_sqrt_2pi * (std::exp(-0.5 * a * a) - std::exp(-0.5 * b * b))};
}

// Gauss-Kronrod 7/15 (QUADPACK qk15): Kronrod abscissae, Kronrod weights, Gauss weights of
// the odd-indexed abscissae.
constexpr double gk_x[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.0};
constexpr double gk_w[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double g_w[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

/// The outer integrand at theta: Pc = int exp(log_value) * (f, fx, fy) dtheta, with
/// f = h (Phi(b) - Phi(a)) phi_x-scale, fx the mx-derivative and fy the my-derivative.
struct Node {
  double log_value;
  double f, fx, fy;
};

struct Frame {
  double r, sx, sy, mx, my, log_norm_x;
  Node at(double theta) const { return at_unit(std::sin(theta), std::cos(theta)); }
  /// The integrand at the node with sin(theta) = s, cos(theta) = c (c >= 0).
  Node at_unit(double s, double c) const {
    const double x = r * s, h = r * c;
    const double zx = (x - mx) / sx;
    const NormalInterval inner = normal_interval(-my / sy, h / sy);
    const double f = h * inner.mass;
    return {-0.5 * zx * zx - log_norm_x + inner.log_scale, f, f * zx / sx, h * inner.slope / sy};
  }
};

struct Interval {
  double lo, hi;
  double k, kx, ky, err;
  bool operator<(const Interval& o) const { return err < o.err; }
};

/// sin and cos of theta_k = -pi/2 + pi k / trapezoid_table_nodes, k = 0..nodes: every
/// trapezoid level (a power of two up to the table's size) takes every stride-th entry.
constexpr int trapezoid_table_nodes = 1024;
struct TrapezoidTable {
  double sin_theta[trapezoid_table_nodes + 1];
  double cos_theta[trapezoid_table_nodes + 1];
  TrapezoidTable() {
    for (int k = 0; k <= trapezoid_table_nodes; ++k) {
      // theta_k + pi/2 = pi k / N: sin(theta_k) = -cos(pi k / N), cos(theta_k) = sin(pi k / N).
      const double phi = constants::pi * k / trapezoid_table_nodes;
      sin_theta[k] = -std::cos(phi);
      cos_theta[k] = std::max(0.0, std::sin(phi));
    }
  }
};
const TrapezoidTable& trapezoid_table() {
  static const TrapezoidTable table;
  return table;
}

/// Pc by the periodic trapezoid rule (pc_2d.hpp): false when the geometry needs more than
/// max_nodes nodes or the sums do not settle, leaving `result` for Gauss-Kronrod.
bool integrate_periodic_trapezoid(const Frame& frame, double tolerance, int max_nodes, const Matrix2d& axes,
                                  Pc2dResult& result) {
  max_nodes = std::min(max_nodes, trapezoid_table_nodes);
  // The narrowest feature in theta, from the curvature of the log-density along the disk's
  // edge R u(theta), u = (sin, cos): |d^2/dtheta^2 (R u - m)^T C^-1 (R u - m) / 2| <=
  // R^2 / sigma_y^2 + R |C^-1 m|. The first term also covers the chord's edges (their
  // argument (h -+ m_y) / sigma_y moves by R / sigma_y per radian) and the x-Gaussian.
  const double curvature = frame.r * frame.r / (frame.sy * frame.sy) +
                           frame.r * std::hypot(frame.mx / (frame.sx * frame.sx), frame.my / (frame.sy * frame.sy));
  const double feature = 1.0 / std::sqrt(curvature);
  const double needed = constants::pi / feature;   // nodes for a spacing pi / M <= feature
  if (!(needed <= 0.5 * max_nodes)) return false;  // room for at least one doubling
  int nodes = 8;
  while (nodes < needed) nodes *= 2;

  const TrapezoidTable& table = trapezoid_table();
  double log_scale = -std::numeric_limits<double>::infinity();
  double sum = 0.0, sum_x = 0.0, sum_y = 0.0, previous = 0.0;
  auto add = [&](int index) {
    const Node n = frame.at_unit(table.sin_theta[index], table.cos_theta[index]);
    ++result.evaluations;
    if (!(n.f > 0.0) || n.log_value == -std::numeric_limits<double>::infinity()) return;
    double weight = 1.0;
    if (n.log_value > log_scale) {  // a new largest node: everything so far is rescaled to it
      const double factor = std::exp(log_scale - n.log_value);
      sum *= factor, sum_x *= factor, sum_y *= factor, previous *= factor;
      log_scale = n.log_value;
    } else {
      weight = std::exp(n.log_value - log_scale);
    }
    sum += weight * n.f, sum_x += weight * n.fx, sum_y += weight * n.fy;
  };
  // The first level: interior nodes k = 1 .. nodes - 1 (the ends are zero: h = 0).
  int stride = trapezoid_table_nodes / nodes;
  for (int k = 1; k < nodes; ++k) add(k * stride);
  previous = sum * (constants::pi / nodes);
  while (2 * nodes <= max_nodes) {
    // Doubling: the new nodes are the odd multiples of the halved stride.
    nodes *= 2;
    stride /= 2;
    for (int k = 1; k < nodes; k += 2) add(k * stride);
    const double current = sum * (constants::pi / nodes);
    if (!(current > 0.0)) return false;
    const double change = std::abs(current - previous);
    if (change <= tolerance * current) {
      // Geometric convergence: the error of `current` is far below the change from `previous`,
      // which is reported as the estimate.
      result.log_pc = log_scale + std::log(current);
      result.pc = std::exp(result.log_pc);
      result.relative_error_estimate = change / current;
      result.converged = true;
      result.periodic_trapezoid = true;
      result.grad_log_pc = axes * Vector2d(sum_x / sum, sum_y / sum);
      return true;
    }
    previous = current;
  }
  return false;
}

}  // namespace

namespace detail {
double log_normal_interval(double a, double b) {
  if (!(a <= b)) throw_invalid("log_normal_interval: b - a", b - a, "must be >= 0");
  if (a == b) return -std::numeric_limits<double>::infinity();
  if (std::isinf(a) || std::isinf(b)) {
    if (a == -INFINITY && b == INFINITY) return 0.0;
    if (a == -INFINITY) return std::log(0.5 * std::erfc(-b * sqrt_half));  // Phi(b), usable for moderate b
    return std::log(0.5 * std::erfc(a * sqrt_half));
  }
  const NormalInterval m = normal_interval(0.5 * (a + b), 0.5 * (b - a));
  return m.log_scale + std::log(m.mass);
}
}  // namespace detail

Pc2dKernel::Pc2dKernel(const Matrix2d& covariance_m2, double hbr_m, const Pc2dOptions& options)
    : hbr_m_(hbr_m), options_(options) {
  detail::require_positive("hard-body radius [m]", hbr_m);
  detail::require_positive("Pc relative_tolerance", options.relative_tolerance);
  detail::require_non_negative("Pc clip_factor", options.clip_factor);
  if (options.max_intervals < 1) detail::throw_invalid("Pc max_intervals", options.max_intervals, "must be >= 1");
  if (options.max_trapezoid_nodes < 0)
    detail::throw_invalid("Pc max_trapezoid_nodes", options.max_trapezoid_nodes, "must be >= 0");
  for (int i = 0; i < 4; ++i) detail::require_finite("encounter-plane covariance element [m^2]", covariance_m2(i));
  Matrix2d c = covariance_m2;
  c(0, 1) = c(1, 0) = 0.5 * (covariance_m2(0, 1) + covariance_m2(1, 0));
  const Eigen::SelfAdjointEigenSolver<Matrix2d> eig(c);
  double big = eig.eigenvalues()(1), small = eig.eigenvalues()(0);
  if (!(big > 0.0))
    detail::throw_invalid("largest eigenvalue of the encounter-plane covariance [m^2]", big,
                          "must be > 0 (the covariance has no positive variance to clip to)");
  const double clip = (options.clip_factor * hbr_m) * (options.clip_factor * hbr_m);
  if (big < clip) big = clip, remediated_ = true;
  if (small < clip) small = clip, remediated_ = true;
  if (!(small > 0.0))
    detail::throw_invalid("smallest eigenvalue of the encounter-plane covariance [m^2]", eig.eigenvalues()(0),
                          "must be > 0 when clip_factor is 0");
  axes_.col(0) = eig.eigenvectors().col(1);
  axes_.col(1) = eig.eigenvectors().col(0);
  sigma_ = Vector2d(std::sqrt(big), std::sqrt(small));
  covariance_ = axes_ * sigma_.cwiseAbs2().asDiagonal() * axes_.transpose();
}

Pc2dResult Pc2dKernel::operator()(const Vector2d& miss_m) const {
  detail::require_finite("encounter-plane miss x [m]", miss_m(0));
  detail::require_finite("encounter-plane miss y [m]", miss_m(1));
  const Vector2d m = axes_.transpose() * miss_m;
  const Frame frame{hbr_m_, sigma_(0), sigma_(1), m(0), m(1), std::log(sigma_(0)) + log_sqrt_2pi};
  constexpr double half_pi = constants::pi / 2;

  Pc2dResult result;
  result.covariance_remediated = remediated_;
  if (options_.max_trapezoid_nodes > 0 &&
      integrate_periodic_trapezoid(frame, options_.relative_tolerance, options_.max_trapezoid_nodes, axes_, result))
    return result;

  // Break points: only where the density has features narrower than the disk (a sigma below
  // the HBR); otherwise the integrand is one smooth bump across it.
  std::vector<double> cuts{-half_pi, half_pi};
  if (std::abs(m(0)) < hbr_m_ && sigma_(0) < hbr_m_) cuts.push_back(std::asin(m(0) / hbr_m_));
  if (std::abs(m(1)) < hbr_m_ && sigma_(1) < hbr_m_) {
    const double c = std::acos(std::abs(m(1)) / hbr_m_);
    cuts.push_back(c);
    cuts.push_back(-c);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(), [](double a, double b) { return b - a < 1e-9; }), cuts.end());
  if (cuts.back() < half_pi) cuts.back() = half_pi;

  double log_scale = std::numeric_limits<double>::quiet_NaN();  // set from the first nodes
  std::vector<Interval> heap;
  heap.reserve(32);
  double total = 0.0, total_x = 0.0, total_y = 0.0, total_err = 0.0;

  Node nodes[15];
  auto evaluate_nodes = [&](double lo, double hi) {
    const double c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int j = 0; j < 7; ++j) {
      nodes[2 * j] = frame.at(c - half * gk_x[j]);
      nodes[2 * j + 1] = frame.at(c + half * gk_x[j]);
    }
    nodes[14] = frame.at(c);
    result.evaluations += 15;
  };
  // Rescales everything accumulated so far when a node exceeds the current scale by much
  // (the sums would otherwise risk overflow).
  auto rescale = [&](double new_scale) {
    const double factor = std::exp(log_scale - new_scale);
    for (auto& iv : heap) iv.k *= factor, iv.kx *= factor, iv.ky *= factor, iv.err *= factor;
    total *= factor, total_x *= factor, total_y *= factor, total_err *= factor;
    log_scale = new_scale;
  };
  auto integrate_nodes = [&](double lo, double hi) {
    // The mantissas are bounded (f <= HBR (1 + 2 e w)), so the scale is set from the first
    // nodes with a logarithm each, and later only a node far above the scale costs one.
    double top = -std::numeric_limits<double>::infinity();
    for (const Node& n : nodes) top = std::max(top, n.log_value);
    if (std::isnan(log_scale) || top > log_scale + 300.0) {
      double peak = -std::numeric_limits<double>::infinity();
      for (const Node& n : nodes)
        if (n.f > 0.0) peak = std::max(peak, n.log_value + std::log(n.f));
      if (std::isnan(log_scale)) {
        if (std::isfinite(peak)) log_scale = peak;
      } else if (peak > log_scale + 300.0) {
        rescale(peak);
      }
    }
    const double half = 0.5 * (hi - lo);
    Interval iv{lo, hi, 0, 0, 0, 0};
    if (std::isnan(log_scale)) return iv;  // every node exactly zero so far
    double scaled[15];
    for (int i = 0; i < 15; ++i) scaled[i] = std::exp(nodes[i].log_value - log_scale);
    double g = 0.0;
    for (int j = 0; j < 8; ++j) {
      const int count = j < 7 ? 2 : 1;
      for (int s = 0; s < count; ++s) {
        const int i = j < 7 ? 2 * j + s : 14;
        const Node& n = nodes[i];
        iv.k += gk_w[j] * scaled[i] * n.f;
        iv.kx += gk_w[j] * scaled[i] * n.fx;
        iv.ky += gk_w[j] * scaled[i] * n.fy;
        if (j % 2 == 1) g += g_w[j / 2] * scaled[i] * n.f;
      }
    }
    iv.k *= half, iv.kx *= half, iv.ky *= half;
    // QUADPACK's (qk15) error estimate: |K15 - G7| scaled by the integrand's variation
    // (resasc), err = resasc min(1, (200 |K - G| / resasc)^1.5), which reflects that K15
    // converges much faster than G7 on analytic integrands.
    const double mean = iv.k / (2.0 * half);
    double resasc = 0.0;
    for (int j = 0; j < 8; ++j) {
      const int count = j < 7 ? 2 : 1;
      for (int s = 0; s < count; ++s) {
        const int i = j < 7 ? 2 * j + s : 14;
        resasc += gk_w[j] * std::abs(scaled[i] * nodes[i].f - mean);
      }
    }
    resasc *= half;
    const double raw = std::abs(iv.k - g * half);
    iv.err = resasc > 0.0 && raw > 0.0 ? resasc * std::min(1.0, std::pow(200.0 * raw / resasc, 1.5)) : raw;
    return iv;
  };
  auto add = [&](const Interval& iv) {
    heap.push_back(iv);
    std::push_heap(heap.begin(), heap.end());
    total += iv.k, total_x += iv.kx, total_y += iv.ky, total_err += iv.err;
  };

  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    evaluate_nodes(cuts[i], cuts[i + 1]);
    add(integrate_nodes(cuts[i], cuts[i + 1]));
  }
  while (!(total_err <= options_.relative_tolerance * total) &&
         static_cast<int>(heap.size()) < options_.max_intervals) {
    std::pop_heap(heap.begin(), heap.end());
    const Interval worst = heap.back();
    heap.pop_back();
    total -= worst.k, total_x -= worst.kx, total_y -= worst.ky, total_err -= worst.err;
    const double mid = 0.5 * (worst.lo + worst.hi);
    if (!(mid > worst.lo && mid < worst.hi)) {  // cannot split further: keep it and stop
      add(worst);
      break;
    }
    evaluate_nodes(worst.lo, mid);
    const Interval left = integrate_nodes(worst.lo, mid);
    evaluate_nodes(mid, worst.hi);
    const Interval right = integrate_nodes(mid, worst.hi);
    add(left);
    add(right);
    // Re-sum now and then: the running totals lose digits to the subtractions.
    if (heap.size() % 32 == 0) {
      total = total_x = total_y = total_err = 0.0;
      for (const auto& iv : heap) total += iv.k, total_x += iv.kx, total_y += iv.ky, total_err += iv.err;
    }
  }
  total = total_x = total_y = total_err = 0.0;
  for (const auto& iv : heap) total += iv.k, total_x += iv.kx, total_y += iv.ky, total_err += iv.err;

  if (!(total > 0.0) || std::isnan(log_scale)) {
    result.converged = false;
    result.relative_error_estimate = std::numeric_limits<double>::infinity();
    return result;
  }
  result.log_pc = log_scale + std::log(total);
  result.pc = std::exp(result.log_pc);
  result.relative_error_estimate = total_err / total;
  result.converged = result.relative_error_estimate <= options_.relative_tolerance;
  result.grad_log_pc = axes_ * Vector2d(total_x / total, total_y / total);
  return result;
}

Pc2dResult pc_2d(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m, const Pc2dOptions& options) {
  return Pc2dKernel(covariance_m2, hbr_m, options)(miss_m);
}

}  // namespace cavoid
