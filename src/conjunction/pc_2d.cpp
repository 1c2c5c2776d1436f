// 2-D probability of collision by a one-dimensional integral (periodic trapezoid, or Gauss-Kronrod
// around the integrand's peak); see pc_2d.hpp.
#include "cavoid/conjunction/pc_2d.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/quadrature.hpp"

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

/// The outer integrand g(theta) = h (Phi(b) - Phi(a)) phi_x at one node, as its logarithm
/// (which never underflows) and the derivatives of ln g with respect to the eigenframe miss
/// components (mx, my) [1/m].
struct Node {
  double log_g;
  double dmx, dmy;
};

struct Frame {
  double r, log_r, sx, sy, mx, my, log_norm_x;
  Node at(double theta) const { return at_unit(std::sin(theta), std::cos(theta)); }
  /// The integrand at the node with sin(theta) = s, cos(theta) = c (c >= 0).
  Node at_unit(double s, double c) const {
    constexpr double minus_inf = -std::numeric_limits<double>::infinity();
    if (!(c > 0.0)) return {minus_inf, 0.0, 0.0};  // the chord has shrunk to a point
    const double x = r * s, h = r * c;
    const double zx = (x - mx) / sx;
    const NormalInterval inner = normal_interval(-my / sy, h / sy);
    if (!(inner.mass > 0.0)) return {minus_inf, 0.0, 0.0};
    // ln h = ln R + ln cos(theta): h itself underflows for R near the smallest double.
    const double log_g = -0.5 * zx * zx - log_norm_x + inner.log_scale + std::log(inner.mass) + log_r + std::log(c);
    return {log_g, zx / sx, inner.slope / (inner.mass * sy)};
  }
};

/// The relative accuracy Pc can have from double inputs, to which a requested tolerance is
/// raised (else no quadrature settles). Pc depends on the miss and HBR through ln g, whose
/// gradient with respect to the miss is `gradient` [1/m]: rounding the miss or R (or the
/// chord h = R cos(theta) against m_y) by eps (R + |m|) moves ln Pc by eps (R + |m|) |gradient|,
/// and ln g itself is rounded to eps |ln g|. Both are far below 1e-12 for ordinary geometries;
/// they dominate only far in the tail (a density 5000 sigma_y from the edge of a 200 km disk:
/// 1e-4, where Pc is below 1e-300000 anyway) and for HBR >> sigma (R / sigma_y = 1e8: 4e-7,
/// where Pc = 1 to that).
double conditioning_floor(const Frame& frame, double log_scale, double gradient_per_m) {
  // Across the density's bump |d ln g / dm| is at least ~1 / sigma_y even where it is 0 at the peak.
  const double lengths_m = frame.r + std::hypot(frame.mx, frame.my);
  return 16.0 * std::numeric_limits<double>::epsilon() *
         (1.0 + std::abs(log_scale) + lengths_m * (std::abs(gradient_per_m) + 1.0 / frame.sy));
}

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

/// The narrowest feature of ln g in theta [rad], from the curvature of the log-density along
/// the disk's edge R u(theta), u = (sin, cos): |d^2/dtheta^2 (R u - m)^T C^-1 (R u - m) / 2| <=
/// R^2 / sigma_y^2 + R |C^-1 m|. The first term also covers the chord's edges (their
/// argument (h -+ m_y) / sigma_y moves by R / sigma_y per radian) and the x-Gaussian.
double narrowest_feature(const Frame& frame) {
  const double ratio = frame.r / frame.sy;
  const double curvature =
      ratio * ratio + frame.r * std::hypot(frame.mx / (frame.sx * frame.sx), frame.my / (frame.sy * frame.sy));
  return 1.0 / std::sqrt(curvature);
}

/// Pc by the periodic trapezoid rule (pc_2d.hpp): false when the geometry needs more than
/// max_nodes nodes or the sums do not settle, leaving `result` for Gauss-Kronrod.
bool integrate_periodic_trapezoid(const Frame& frame, double tolerance, int max_nodes, const Matrix2d& axes,
                                  Pc2dResult& result) {
  max_nodes = std::min(max_nodes, trapezoid_table_nodes);
  const double needed = constants::pi / narrowest_feature(frame);  // nodes for a spacing pi / M <= feature
  if (!(needed <= 0.5 * max_nodes)) return false;                  // room for at least one doubling
  int nodes = 8;
  while (nodes < needed) nodes *= 2;

  const TrapezoidTable& table = trapezoid_table();
  double log_scale = -std::numeric_limits<double>::infinity();
  double sum = 0.0, sum_x = 0.0, sum_y = 0.0, previous = 0.0;
  double peak_gradient = 0.0;  // |d ln g / dm| at the largest node, for conditioning_floor
  auto add = [&](int index) {
    const Node n = frame.at_unit(table.sin_theta[index], table.cos_theta[index]);
    ++result.evaluations;
    if (n.log_g == -std::numeric_limits<double>::infinity()) return;
    double weight = 1.0;
    if (n.log_g > log_scale) {  // a new largest node: everything so far is rescaled to it
      const double factor = std::exp(log_scale - n.log_g);
      sum *= factor, sum_x *= factor, sum_y *= factor, previous *= factor;
      log_scale = n.log_g;
      peak_gradient = std::abs(n.dmx) + std::abs(n.dmy);
    } else {
      weight = std::exp(n.log_g - log_scale);
    }
    sum += weight, sum_x += weight * n.dmx, sum_y += weight * n.dmy;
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
    if (!(current > 0.0) || !std::isfinite(log_scale)) return false;
    const double change = std::abs(current - previous);
    const double floor = conditioning_floor(frame, log_scale, peak_gradient);
    if (change <= std::max(tolerance, floor) * current) {
      // Geometric convergence: the error of `current` is far below the change from `previous`,
      // which is reported as the estimate.
      result.log_pc = log_scale + std::log(current);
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

/// The theta of the largest integrand value, by golden-section search on ln g over
/// [-pi/2, pi/2]. ln g is unimodal in theta: the x-marginal f(x) of the density restricted
/// to the disk is log-concave (Prekopa: a Gaussian times a convex set's indicator), so
/// d/dtheta ln g = R cos(theta) (ln f)'(x) - tan(theta) changes sign at most once (with
/// u = sin(theta), (ln f)'(R u) R (1 - u^2) = u has at most one root: the left side
/// decreases wherever a root is possible). The search ends when the bracket is below the
/// resolution of theta (a few ulps of pi/2).
double integrand_mode(const Frame& frame, int& evaluations) {
  constexpr double inv_phi = 0.61803398874989484820;
  double lo = -constants::pi / 2, hi = constants::pi / 2;
  double a = hi - inv_phi * (hi - lo), b = lo + inv_phi * (hi - lo);
  double fa = frame.at(a).log_g, fb = frame.at(b).log_g;
  evaluations += 2;
  while (hi - lo > 1e-15) {
    if (fa < fb) {
      lo = a, a = b, fa = fb;
      b = lo + inv_phi * (hi - lo);
      fb = frame.at(b).log_g;
    } else {
      hi = b, b = a, fb = fa;
      a = hi - inv_phi * (hi - lo);
      fa = frame.at(a).log_g;
    }
    ++evaluations;
  }
  return fa > fb ? a : b;
}

/// The integrand of integrate_around_peak, scaled by exp(-log_scale): (g, g dmx, g dmy).
struct ScaledIntegrand {
  const Frame& frame;
  double log_scale;
  Eigen::Vector3d operator()(double theta) const {
    const Node n = frame.at(theta);
    const double v = std::exp(n.log_g - log_scale);
    return Eigen::Vector3d(v, v > 0.0 ? v * n.dmx : 0.0, v > 0.0 ? v * n.dmy : 0.0);
  }
};

/// One G10-K21 piece of [-pi/2, pi/2].
struct Piece {
  double lo, hi;
  QuadratureResult<Eigen::Vector3d> q;
};

/// The pieces of integrate_around_peak, counting evaluations.
struct PeakPieces {
  const ScaledIntegrand& integrand;
  int& evaluations;
  std::vector<Piece> pieces;
  double tail_bound = 0.0;  ///< the neglected tails, bounded by g(edge) * (distance to the end)

  Piece integrate_piece(double lo, double hi) {
    Piece p{lo, hi, gauss_kronrod<detail::GaussKronrod21>(integrand, lo, hi)};
    evaluations += p.q.evaluations;
    return p;
  }
  void sums(Eigen::Vector3d& value, double& error) const {
    value.setZero();
    error = tail_bound;
    for (const Piece& p : pieces) value += p.q.value, error += p.q.error(0);
  }
  bool non_finite() const {
    bool any = false;
    for (const Piece& p : pieces) any = any || p.q.status == QuadratureStatus::non_finite;
    return any;
  }
};

/// Break points at peak -+ width (2^k - 1) on each side out to -+pi/2, stopping early where
/// the remaining tail is bounded far below the tolerance.
void place_pieces(PeakPieces& pp, double peak, double width, double tolerance) {
  constexpr double half_pi = constants::pi / 2;
  double total = 0.0;
  for (const double side : {-1.0, 1.0}) {
    const double end = side * half_pi;
    double edge = peak;
    for (int k = 0; edge != end; ++k) {
      double next = peak + side * width * (std::ldexp(1.0, k + 1) - 1.0);
      if (side * (next - end) >= 0.0 || k > 1100) next = end;
      pp.pieces.push_back(side < 0 ? pp.integrate_piece(next, edge) : pp.integrate_piece(edge, next));
      total += pp.pieces.back().q.value(0);
      edge = next;
      if (edge == end) break;
      // Beyond edge, g decreases monotonically to the end: the remainder is at most
      // g(edge) |end - edge|. Stop when that is far below the tolerance.
      const double bound = pp.integrand(edge)(0) * std::abs(end - edge);
      ++pp.evaluations;
      if (bound <= 1e-3 * tolerance * total) {
        pp.tail_bound += bound;
        break;
      }
    }
  }
}

/// Global adaptive bisection of the piece with the largest error until the error meets the
/// tolerance, the pieces run out, a piece is not finite (returns true) or no double is left.
bool bisect_worst(PeakPieces& pp, double tolerance, int max_intervals, Eigen::Vector3d& value, double& error) {
  pp.sums(value, error);
  bool non_finite = pp.non_finite();
  std::vector<Piece>& pieces = pp.pieces;
  while (!non_finite && !(error <= tolerance * value(0)) && static_cast<int>(pieces.size()) < max_intervals) {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < pieces.size(); ++i)
      if (pieces[i].q.error(0) > pieces[worst].q.error(0)) worst = i;
    const Piece old = pieces[worst];
    const double mid = 0.5 * (old.lo + old.hi);
    if (!(mid > old.lo && mid < old.hi)) break;  // no double left inside: the best there is
    pieces[worst] = pp.integrate_piece(old.lo, mid);
    pieces.push_back(pp.integrate_piece(mid, old.hi));
    non_finite = pieces[worst].q.status == QuadratureStatus::non_finite ||
                 pieces.back().q.status == QuadratureStatus::non_finite;
    pp.sums(value, error);
  }
  return non_finite;
}

/// Pc by Gauss-Kronrod (numerics/quadrature.hpp's G10-K21 rule) on pieces placed around the
/// integrand's peak: break points at theta* -+ w (2^k - 1), w the narrowest feature, so
/// that a peak narrower than the disk (HBR >> sigma: width sigma / R) is always resolved
/// whatever its position; then global adaptive bisection of the piece with the largest error.
/// The tails beyond the last piece on each side are bounded (g is monotone there) and
/// counted in the error estimate rather than integrated when negligible.
void integrate_around_peak(const Frame& frame, const Pc2dOptions& options, const Matrix2d& axes, Pc2dResult& result) {
  const double peak = integrand_mode(frame, result.evaluations);
  const Node peak_node = frame.at(peak);
  const double log_scale = peak_node.log_g;
  ++result.evaluations;
  const double tolerance =
      std::max(options.relative_tolerance,
               conditioning_floor(frame, log_scale, std::abs(peak_node.dmx) + std::abs(peak_node.dmy)));
  if (!std::isfinite(log_scale)) {  // every node underflowed even in log: cannot happen for finite input
    result.converged = false;
    result.relative_error_estimate = std::numeric_limits<double>::infinity();
    return;
  }
  const ScaledIntegrand integrand{frame, log_scale};
  PeakPieces pp{integrand, result.evaluations, {}};
  place_pieces(pp, peak, std::max(narrowest_feature(frame), 1e-14), tolerance);
  Eigen::Vector3d value;
  double error = 0.0;
  const bool non_finite = bisect_worst(pp, tolerance, options.max_intervals, value, error);
  if (non_finite || !(value(0) > 0.0)) {
    result.converged = false;
    result.relative_error_estimate = std::numeric_limits<double>::infinity();
    return;
  }
  result.log_pc = log_scale + std::log(value(0));
  result.relative_error_estimate = error / value(0);
  result.converged = result.relative_error_estimate <= tolerance;
  result.grad_log_pc = axes * Vector2d(value(1) / value(0), value(2) / value(0));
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
  // A covariance is symmetric; rounding in a projection leaves a few ulps of asymmetry,
  // which is averaged. More than pc_covariance_asymmetry_tolerance of the geometric mean of
  // the variances is an input error, not rounding: rejected with its size.
  const double asymmetry = std::abs(covariance_m2(0, 1) - covariance_m2(1, 0));
  const double scale = std::sqrt(std::abs(covariance_m2(0, 0))) * std::sqrt(std::abs(covariance_m2(1, 1)));
  if (asymmetry > pc_covariance_asymmetry_tolerance * scale)
    detail::throw_invalid("encounter-plane covariance asymmetry |C_xy - C_yx| / sqrt(C_xx C_yy)",
                          scale > 0.0 ? asymmetry / scale : std::numeric_limits<double>::infinity(),
                          "must be <= 1e-9 (a covariance is symmetric)");
  Matrix2d c = covariance_m2;
  c(0, 1) = c(1, 0) = 0.5 * (covariance_m2(0, 1) + covariance_m2(1, 0));
  const Eigen::SelfAdjointEigenSolver<Matrix2d> eig(c);
  const double big = eig.eigenvalues()(1), small = eig.eigenvalues()(0);
  if (!(big > 0.0))
    detail::throw_invalid("largest eigenvalue of the encounter-plane covariance [m^2]", big,
                          "must be > 0 (the covariance has no positive variance to clip to)");
  // Clipped as standard deviations (clip_factor HBR): its square underflows for an HBR
  // below 1e-150 m, the standard deviation does not.
  const double clip_sigma = options.clip_factor * hbr_m;
  double sigma_big = std::sqrt(big), sigma_small = std::sqrt(std::max(small, 0.0));
  if (sigma_big < clip_sigma) sigma_big = clip_sigma, remediated_ = true;
  if (sigma_small < clip_sigma) sigma_small = clip_sigma, remediated_ = true;
  if (!(sigma_small > 0.0))
    detail::throw_invalid("smallest eigenvalue of the encounter-plane covariance [m^2]", small,
                          "must be > 0 when clip_factor is 0");
  axes_.col(0) = eig.eigenvectors().col(1);
  axes_.col(1) = eig.eigenvectors().col(0);
  sigma_ = Vector2d(sigma_big, sigma_small);
  covariance_ = axes_ * sigma_.cwiseAbs2().asDiagonal() * axes_.transpose();
}

Pc2dResult Pc2dKernel::operator()(const Vector2d& miss_m) const {
  detail::require_finite("encounter-plane miss x [m]", miss_m(0));
  detail::require_finite("encounter-plane miss y [m]", miss_m(1));
  const Vector2d m = axes_.transpose() * miss_m;
  const Frame frame{hbr_m_, std::log(hbr_m_), sigma_(0), sigma_(1), m(0), m(1), std::log(sigma_(0)) + log_sqrt_2pi};

  Pc2dResult result;
  result.covariance_remediated = remediated_;
  if (!(options_.max_trapezoid_nodes > 0 &&
        integrate_periodic_trapezoid(frame, options_.relative_tolerance, options_.max_trapezoid_nodes, axes_, result)))
    integrate_around_peak(frame, options_, axes_, result);
  if (result.converged) {
    // A probability: the quadrature's last digits may exceed 1 by rounding when the density
    // lies inside the disk (Pc = 1 to the tolerance).
    result.log_pc = std::min(result.log_pc, 0.0);
    result.pc = std::exp(result.log_pc);
  }
  return result;
}

Pc2dResult pc_2d(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m, const Pc2dOptions& options) {
  return Pc2dKernel(covariance_m2, hbr_m, options)(miss_m);
}

}  // namespace cavoid
