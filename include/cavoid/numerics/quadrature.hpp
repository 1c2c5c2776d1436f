#pragma once
/// @file quadrature.hpp
/// Gauss-Kronrod quadrature of smooth integrands on a finite interval: the single-interval
/// rules G3-K7, G7-K15 and G10-K21 (the last two QUADPACK's qk15 / qk21 nodes and weights) and a globally
/// adaptive driver (QUADPACK's QAG strategy: bisect the sub-interval with the largest error
/// estimate). The integrand may be scalar or a fixed-size Eigen vector (several integrals
/// over the same nodes, e.g. time and angle); the error control is then component-wise.
///
/// The error estimate is QUADPACK's: with resasc = K(|f - K(f)/L|) the estimate is
/// resasc min(1, (200 |K - G| / resasc)^1.5), floored at 50 eps K(|f|). The 1.5 power
/// credits the Kronrod result with more accuracy than |K - G| (the error of the Gauss
/// part alone); the floor is the rounding of the sum itself. A relative tolerance below
/// quadrature_rounding_floor can therefore never be met and is rejected.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "cavoid/core/errors.hpp"

namespace cavoid {

enum class QuadratureStatus {
  converged,         ///< every component's error estimate is within its tolerance
  max_subintervals,  ///< the sub-interval budget is spent: value is the best estimate, not certified
  non_finite,        ///< the integrand returned NaN or infinity at a node
};

inline const char* quadrature_status_name(QuadratureStatus status) {
  switch (status) {
    case QuadratureStatus::converged:
      return "converged";
    case QuadratureStatus::max_subintervals:
      return "max_subintervals";
    case QuadratureStatus::non_finite:
      return "non_finite";
  }
  return "unknown";
}

/// 50 eps: the rounding floor of QUADPACK's error estimate (relative to the integral of |f|).
inline constexpr double quadrature_rounding_floor = 50.0 * std::numeric_limits<double>::epsilon();

struct QuadratureTolerance {
  /// Accept when error <= max(absolute, relative |I|) for every component.
  double relative = 1e-13;
  double absolute = 0.0;
  /// Sub-intervals the adaptive driver may create (each costs one rule application).
  int max_subintervals = 64;

  /// Throws cavoid::invalid_argument for a tolerance that cannot be met.
  void validate() const {
    detail::require_non_negative("quadrature relative tolerance", relative);
    detail::require_non_negative("quadrature absolute tolerance", absolute);
    if (!(relative >= quadrature_rounding_floor) && !(absolute > 0.0))
      detail::throw_invalid("quadrature relative tolerance", relative,
                            "must be >= 50 eps (1.1e-14) unless an absolute tolerance is given");
    if (max_subintervals < 1 || max_subintervals > 1000)
      detail::throw_invalid("quadrature max_subintervals", max_subintervals, "must be in [1, 1000]");
  }
};

template <class Value>
struct QuadratureResult {
  Value value;
  Value error;  ///< error estimate, component-wise, >= 0
  int evaluations = 0;
  int subintervals = 0;
  QuadratureStatus status = QuadratureStatus::converged;
  bool converged() const { return status == QuadratureStatus::converged; }
};

namespace detail {

template <class Value>
Value quadrature_zero(const Value& like) {
  if constexpr (std::is_arithmetic_v<Value>) {
    (void)like;
    return Value(0);
  } else {
    return Value::Zero(like.rows(), like.cols());
  }
}

template <class Value>
Value quadrature_abs(const Value& v) {
  if constexpr (std::is_arithmetic_v<Value>) {
    return std::abs(v);
  } else {
    return v.cwiseAbs();
  }
}

template <class Value>
bool quadrature_finite(const Value& v) {
  if constexpr (std::is_arithmetic_v<Value>) {
    return std::isfinite(v);
  } else {
    return v.allFinite();
  }
}

/// True when err_i <= max(absolute, relative |value_i|) for every component.
template <class Value>
bool quadrature_within(const Value& value, const Value& error, const QuadratureTolerance& tol) {
  if constexpr (std::is_arithmetic_v<Value>) {
    return error <= std::max(tol.absolute, tol.relative * std::abs(value));
  } else {
    for (Eigen::Index i = 0; i < value.size(); ++i)
      if (!(error(i) <= std::max(tol.absolute, tol.relative * std::abs(value(i))))) return false;
    return true;
  }
}

/// The largest error component in units of its tolerance (for choosing what to bisect).
template <class Value>
double quadrature_excess(const Value& value, const Value& error, const QuadratureTolerance& tol) {
  const double tiny = std::numeric_limits<double>::min();
  if constexpr (std::is_arithmetic_v<Value>) {
    return error / std::max({tol.absolute, tol.relative * std::abs(value), tiny});
  } else {
    double worst = 0.0;
    for (Eigen::Index i = 0; i < value.size(); ++i)
      worst = std::max(worst, error(i) / std::max({tol.absolute, tol.relative * std::abs(value(i)), tiny}));
    return worst;
  }
}

inline double quadpack_error(double kronrod_minus_gauss, double resasc, double resabs) {
  double err = std::abs(kronrod_minus_gauss);
  if (resasc != 0.0 && err != 0.0) {
    const double ratio = 200.0 * err / resasc;
    err = resasc * std::min(1.0, ratio * std::sqrt(ratio));  // ratio^1.5
  }
  if (resabs > std::numeric_limits<double>::min() / quadrature_rounding_floor)
    err = std::max(quadrature_rounding_floor * resabs, err);
  return err;
}

/// Nodes (abscissae in [0, 1), descending, the last one 0) and weights of a Kronrod
/// extension of an n-point Gauss rule, n odd (G7-K15) or even (G10-K21); Gauss nodes are
/// the odd-indexed Kronrod nodes.
struct GaussKronrod7 {
  static constexpr int kronrod_half = 4;
  static constexpr std::array<double, 4> x{0.960491268708020283423507092629080, 0.774596669241483377035853079956480,
                                           0.434243749346802558002071502844628, 0.0};
  static constexpr std::array<double, 4> wk{0.104656226026467265193823857192073, 0.268488089868333440728569280666710,
                                            0.401397414775962222905051818618432, 0.450916538658474142345110087045571};
  /// Gauss weights of x[1], x[3] (n = 3: sqrt(3/5) with 5/9, and the centre with 8/9).
  static constexpr std::array<double, 2> wg{0.555555555555555555555555555555556, 0.888888888888888888888888888888889};
  static constexpr bool centre_is_gauss = true;
};

struct GaussKronrod15 {
  static constexpr int kronrod_half = 8;  // nodes in [0, 1), including 0
  static constexpr std::array<double, 8> x{0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                           0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                           0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                           0.207784955007898467600689403773245, 0.0};
  static constexpr std::array<double, 8> wk{0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  /// Gauss weights of x[1], x[3], x[5], x[7] (the centre is a Gauss node: n = 7 odd).
  static constexpr std::array<double, 4> wg{0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                            0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
  static constexpr bool centre_is_gauss = true;
};

struct GaussKronrod21 {
  static constexpr int kronrod_half = 11;
  static constexpr std::array<double, 11> x{0.995657163025808080735527280689003,
                                            0.973906528517171720077964012084452,
                                            0.930157491355708226001207180059508,
                                            0.865063366688984510732096688423493,
                                            0.780817726586416897063717578345042,
                                            0.679409568299024406234327365114874,
                                            0.562757134668604683339000099272694,
                                            0.433395394129247190799265943165784,
                                            0.294392862701460198131126603103866,
                                            0.148874338981631210884826001129720,
                                            0.0};
  static constexpr std::array<double, 11> wk{
      0.011694638867371874278064396062192, 0.032558162307964727478818972459390, 0.054755896574351996031381300244580,
      0.075039674810919952767043140916190, 0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
      0.123491976262065851077600525420390, 0.134709217311473325928054001771707, 0.142775938577060080797094273138717,
      0.147739104901338491374841515972068, 0.149445554002916905664936468389821};
  /// Gauss weights of x[1], x[3], x[5], x[7], x[9] (n = 10 even: the centre is Kronrod only).
  static constexpr std::array<double, 5> wg{0.066671344308688137593568809893332, 0.149451349150580593145776339657697,
                                            0.219086362515982043995534934228163, 0.269266719309996355091226921569469,
                                            0.295524224714752870173892994651748};
  static constexpr bool centre_is_gauss = false;
};

}  // namespace detail

/// One application of a Gauss-Kronrod rule on [a, b] (a > b allowed: the integral changes
/// sign). Rule: detail::GaussKronrod15 or detail::GaussKronrod21.
template <class Rule, class F>
auto gauss_kronrod(F&& f, double a, double b) -> QuadratureResult<std::decay_t<decltype(f(a))>> {
  using Value = std::decay_t<decltype(f(a))>;
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a), abs_half = std::abs(half);
  constexpr int n = Rule::kronrod_half;
  // Values at the nodes, kept to form resasc after the mean is known.
  std::array<Value, 2 * n - 1> fv;
  const Value fc = f(centre);
  fv[0] = fc;
  Value kronrod = Rule::wk[n - 1] * fc;
  Value gauss = detail::quadrature_zero(fc);
  Value resabs = Rule::wk[n - 1] * detail::quadrature_abs(fc);
  if constexpr (Rule::centre_is_gauss) gauss = Rule::wg[(n - 1) / 2] * fc;
  bool finite = detail::quadrature_finite(fc);
  for (int j = 0; j < n - 1; ++j) {
    const double dx = half * Rule::x[j];
    const Value f1 = f(centre - dx), f2 = f(centre + dx);
    finite = finite && detail::quadrature_finite(f1) && detail::quadrature_finite(f2);
    fv[1 + 2 * j] = f1;
    fv[2 + 2 * j] = f2;
    const Value sum = f1 + f2;
    kronrod += Rule::wk[j] * sum;
    resabs += Rule::wk[j] * (detail::quadrature_abs(f1) + detail::quadrature_abs(f2));
    if (j % 2 == 1) gauss += Rule::wg[j / 2] * sum;
  }
  QuadratureResult<Value> r{kronrod * half, detail::quadrature_zero(fc), 2 * n - 1, 1, QuadratureStatus::converged};
  if (!finite) {
    r.status = QuadratureStatus::non_finite;
    r.error = detail::quadrature_abs(r.value);
    return r;
  }
  const Value mean = 0.5 * kronrod;  // K(f) / L on the reference interval [-1, 1]
  Value resasc = Rule::wk[n - 1] * detail::quadrature_abs(Value(fv[0] - mean));
  for (int j = 0; j < n - 1; ++j)
    resasc += Rule::wk[j] * (detail::quadrature_abs(Value(fv[1 + 2 * j] - mean)) +
                             detail::quadrature_abs(Value(fv[2 + 2 * j] - mean)));
  if constexpr (std::is_arithmetic_v<Value>) {
    r.error = detail::quadpack_error((kronrod - gauss) * abs_half, resasc * abs_half, resabs * abs_half);
  } else {
    for (Eigen::Index i = 0; i < r.value.size(); ++i)
      r.error(i) =
          detail::quadpack_error((kronrod(i) - gauss(i)) * abs_half, resasc(i) * abs_half, resabs(i) * abs_half);
  }
  return r;
}

/// Globally adaptive Gauss-Kronrod integration of f over [a, b] (QUADPACK QAG): the rule on
/// the whole interval, then repeated bisection of the sub-interval whose error estimate is
/// largest against its share of the tolerance, until the summed error meets `tol` or
/// tol.max_subintervals is spent (status max_subintervals: value is the best estimate).
/// Never throws for non-convergence; throws cavoid::invalid_argument for a bad tolerance or
/// non-finite limits.
template <class Rule = detail::GaussKronrod21, class F>
auto integrate_adaptive(F&& f, double a, double b, const QuadratureTolerance& tol = {})
    -> QuadratureResult<std::decay_t<decltype(f(a))>> {
  using Value = std::decay_t<decltype(f(a))>;
  tol.validate();
  detail::require_finite("quadrature lower limit", a);
  detail::require_finite("quadrature upper limit", b);
  struct Piece {
    double a, b;
    QuadratureResult<Value> r;
  };
  // Small fixed storage first (most smooth integrands need a few pieces), then the heap.
  std::array<Piece, 16> small;
  std::vector<Piece> large;
  Piece* pieces = small.data();
  int count = 1;
  pieces[0] = {a, b, gauss_kronrod<Rule>(f, a, b)};
  QuadratureResult<Value> total = pieces[0].r;
  if (total.status == QuadratureStatus::non_finite || detail::quadrature_within(total.value, total.error, tol) ||
      a == b)
    return total;
  while (true) {
    if (count >= tol.max_subintervals) {
      total.status = QuadratureStatus::max_subintervals;
      return total;
    }
    // The piece with the largest error relative to the tolerance of the total.
    int worst = 0;
    double worst_excess = -1.0;
    for (int i = 0; i < count; ++i) {
      const double e = detail::quadrature_excess(total.value, pieces[i].r.error, tol);
      if (e > worst_excess) worst_excess = e, worst = i;
    }
    const Piece old = pieces[worst];
    const double mid = 0.5 * (old.a + old.b);
    if (!(mid != old.a && mid != old.b)) {  // no double left inside: the best we can do
      total.status = QuadratureStatus::max_subintervals;
      return total;
    }
    if (count + 1 > static_cast<int>(small.size())) {
      if (large.empty()) large.assign(small.begin(), small.end());
      large.resize(static_cast<std::size_t>(count + 1));
      pieces = large.data();
    }
    const Piece left{old.a, mid, gauss_kronrod<Rule>(f, old.a, mid)};
    const Piece right{mid, old.b, gauss_kronrod<Rule>(f, mid, old.b)};
    pieces[worst] = left;
    pieces[count++] = right;
    total.evaluations += left.r.evaluations + right.r.evaluations;
    total.subintervals = count;
    if (left.r.status == QuadratureStatus::non_finite || right.r.status == QuadratureStatus::non_finite) {
      total.status = QuadratureStatus::non_finite;
      return total;
    }
    // Re-sum (rather than update) so that rounding does not accumulate.
    total.value = pieces[0].r.value;
    total.error = pieces[0].r.error;
    for (int i = 1; i < count; ++i) total.value += pieces[i].r.value, total.error += pieces[i].r.error;
    if (detail::quadrature_within(total.value, total.error, tol)) {
      total.status = QuadratureStatus::converged;
      return total;
    }
  }
}

}  // namespace cavoid
