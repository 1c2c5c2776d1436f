// The curvilinear 2-D collision expectation; see nc2d.hpp.
#include "cavoid/conjunction/nc2d.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/quadrature.hpp"
#include "orbit_pair_inputs.hpp"
#include "sphere_azimuth.hpp"

namespace cavoid {
namespace {

constexpr double two_pi = 2.0 * constants::pi;

/// H(s) = exp(-s^2) - sqrt(pi) s erfc(s) >= 0 (Coppola 2012a's flux factor).
double flux_factor(double s) {
  const double h = std::exp(-s * s) - std::sqrt(constants::pi) * s * std::erfc(s);
  return h > 0.0 ? h : 0.0;
}

/// The linearised relative state at one time, with the clipped inverse of its position
/// covariance and Q = r_u^T A^-1 r_u + ln det A.
struct QSample {
  bool ok = false;
  Vector3d ru = Vector3d::Zero(), vu = Vector3d::Zero();
  Matrix3d ainv = Matrix3d::Zero();
  Matrix6d p = Matrix6d::Zero();
  double log_det = 0.0, q = 0.0;
};

}  // namespace

Nc2dResult nc2d(const Conjunction& conjunction, double hbr_m, const Nc2dOptions& options) {
  return detail::on_inertial_pair(conjunction,
                                  [&](const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2) {
                                    return nc2d(x1, p1, x2, p2, hbr_m, options);
                                  });
}

namespace {

/// The preconditions of nc2d (see its header).
void check_nc2d_inputs(const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2, double hbr_m,
                       const Nc2dOptions& options) {
  detail::require_orbit_pair_inputs(x1, p1, x2, p2, hbr_m, options.mu_m3ps2);
  detail::require_positive("relative_tolerance", options.relative_tolerance);
  detail::require_positive("time_tolerance", options.time_tolerance);
  if (options.max_iterations < 2) detail::throw_invalid("max_iterations", options.max_iterations, "must be >= 2");
}

/// Q(t) of the peak-overlap linearisation (collision_rate.hpp) of the two Gaussians, counted
/// in `count`.
struct QSampler {
  const EquinoctialGaussian& g1;
  const EquinoctialGaussian& g2;
  double r_hbr, mu, floor;
  const PeakOverlapOptions& overlap;
  int& count;

  QSample operator()(double t) const {
    ++count;
    QSample s;
    const LinearisedEncounter lin = linearise_encounter(t, g1, g2, r_hbr, mu, overlap);
    if (!lin.converged) return s;
    s.p = 0.5 * (lin.relative_covariance + lin.relative_covariance.transpose());
    Eigen::SelfAdjointEigenSolver<Matrix3d> es(s.p.topLeftCorner<3, 3>());
    const Vector3d l = es.eigenvalues().cwiseMax(floor);
    s.ainv = es.eigenvectors() * l.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
    s.log_det = std::log(l(0)) + std::log(l(1)) + std::log(l(2));
    s.ru = lin.relative_mean.head<3>();
    s.vu = lin.relative_mean.tail<3>();
    s.q = s.ru.dot(s.ainv * s.ru) + s.log_det;
    s.ok = std::isfinite(s.q);
    return s;
  }
};

/// Step 1a: steps to the rectilinear closest approach of the linearised relative motion at t
/// (exact when Q is the rectilinear quadratic). Returns whether they settled (then t is the
/// minimum's estimate and sigma its sigma_T).
bool rectilinear_steps(const QSampler& sample, int max_iterations, double& t, double& sigma) {
  for (int it = 1; it <= max_iterations; ++it) {
    const QSample s = sample(t);
    if (!s.ok) return false;
    const double a = s.vu.dot(s.ainv * s.vu);
    if (!(a > 0.0)) return false;
    const double dt = -s.vu.dot(s.ainv * s.ru) / a;
    sigma = 1.0 / std::sqrt(a);
    if (std::abs(dt) < 0.1 * sigma && it >= 2) return true;
    t += dt;
  }
  return false;
}

/// Step 1b, where the steps do not settle (a minimum many sigma from TCA, a curved Q): a
/// bracketing search on the scale of the nominal rectilinear encounter at TCA (its sigma_T and
/// the time of its closest approach in the metric of A), then golden section. Sets t, sigma.
Nc2dStatus bracketed_minimum(const QSampler& sample, const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2,
                             const Matrix6d& p2, double& t, double& sigma) {
  const Vector3d r0 = x2.head<3>() - x1.head<3>(), v0 = x2.tail<3>() - x1.tail<3>();
  Eigen::SelfAdjointEigenSolver<Matrix3d> es((p1 + p2).topLeftCorner<3, 3>());
  const Vector3d l = es.eigenvalues().cwiseMax(sample.floor);
  const Matrix3d a0inv = es.eigenvectors() * l.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  const double a0 = v0.dot(a0inv * v0);
  if (!(a0 > 0.0)) return Nc2dStatus::minimum_not_found;
  const double sigma0 = 1.0 / std::sqrt(a0), t0 = -v0.dot(a0inv * r0) / a0;
  const double width = std::clamp(std::abs(t0) / sigma0, 1.0, 10.0) * sigma0;
  bool failed = false;
  auto q_of = [&](double tt) {
    const QSample s = sample(tt);
    if (!s.ok) failed = true;
    return s.ok ? s.q : std::numeric_limits<double>::infinity();
  };
  // Walk a three-point stencil downhill until it brackets a minimum.
  double ta = -width, tb = 0.0, tc = width;
  double qa = q_of(ta), qb = q_of(tb), qc = q_of(tc);
  for (int shift = 0; shift < 200 && !failed && !(qb <= qa && qb <= qc); ++shift) {
    if (qa < qc) {
      tc = tb, qc = qb, tb = ta, qb = qa, ta -= width, qa = q_of(ta);
    } else {
      ta = tb, qa = qb, tb = tc, qb = qc, tc += width, qc = q_of(tc);
    }
  }
  if (failed || !(qb <= qa && qb <= qc))
    return failed ? Nc2dStatus::overlap_not_converged : Nc2dStatus::minimum_not_found;
  MinimiseTolerance mt;
  mt.relative_x = 0.0;
  mt.absolute_x = 1e-2 * sigma0;
  t = golden_section_minimise(q_of, ta, tc, mt).x;
  if (failed) return Nc2dStatus::overlap_not_converged;
  sigma = sigma0;
  return Nc2dStatus::converged;
}

/// Q sampled at T - delta, T, T + delta.
struct Stencil {
  QSample lo, mid, hi;
  double t = 0.0, delta = 0.0;
};

/// Half-width of the slope stencil of newton_refine, as a fraction of sigma_T.
constexpr double slope_stencil_fraction = 0.05;

/// Step 2: Newton on Q, the curvature by central differences at +- sigma_T (measured over the
/// encounter's own time scale, not locally), from (t, sigma). The slope comes from a narrower
/// stencil, +- 0.05 sigma_T: the wide one's slope is Q' + Q''' sigma_T^2 / 6, whose zero is
/// not the minimum of Q where Q is not quadratic (000048901..., Q(T) = 773: 1.6 s = 0.055
/// sigma_T from it, which changed Nc2D by 3.2e-3); the narrow one's bias is 0.05^2 of that.
Nc2dStatus newton_refine(const QSampler& sample, const Nc2dOptions& options, double t, double sigma, Stencil& st) {
  double delta = sigma;
  for (int it = 0; it < options.max_iterations; ++it) {
    st.lo = sample(t - delta), st.mid = sample(t), st.hi = sample(t + delta);
    const double eps = slope_stencil_fraction * delta;
    const QSample slo = sample(t - eps), shi = sample(t + eps);
    if (!st.lo.ok || !st.mid.ok || !st.hi.ok || !slo.ok || !shi.ok) return Nc2dStatus::overlap_not_converged;
    const double qdot = (shi.q - slo.q) / (2.0 * eps);
    const double qddot = (st.hi.q - 2.0 * st.mid.q + st.lo.q) / (delta * delta);
    if (!(qddot > 0.0)) break;
    const double step = -qdot / qddot;
    const double sigma_new = std::sqrt(2.0 / qddot);
    if (std::abs(step) <= options.time_tolerance * sigma_new &&
        std::abs(delta - sigma_new) <= options.time_tolerance * sigma_new) {
      st.t = t, st.delta = delta;
      return Nc2dStatus::converged;
    }
    if (std::abs(step) > options.time_tolerance * sigma_new) t += step;
    delta = sigma_new;
  }
  return Nc2dStatus::minimum_not_found;
}

/// Steps 1 and 2: the minimum T of Q(t) near TCA and the stencil about it.
Nc2dStatus minimum_of_q(const QSampler& sample, const Nc2dOptions& options, const Vector6d& x1, const Matrix6d& p1,
                        const Vector6d& x2, const Matrix6d& p2, Stencil& st) {
  double t = 0.0, sigma = 0.0;
  if (!rectilinear_steps(sample, options.max_iterations, t, sigma)) {
    const Nc2dStatus s = bracketed_minimum(sample, x1, p1, x2, p2, t, sigma);
    if (s != Nc2dStatus::converged) return s;
  }
  return newton_refine(sample, options, t, sigma, st);
}

/// Step 3: the second-order expansion about T (nc2d.hpp) of r_u, A^-1 and Q by central
/// differences, and the conditional velocity at T: v | r ~ N(v_u + B A^-1 (r - r_u),
/// C - B A^-1 B^T).
struct TimeExpansion {
  explicit TimeExpansion(const Stencil& st);
  double delta, d2;
  Vector3d ru, vu, rudot, rudd;
  Matrix3d ainv, ainv_dot, ainv_dd;
  double q0, q0dot, q0dd, log_det;
  Matrix3d b, bs, csp;
};
TimeExpansion::TimeExpansion(const Stencil& st)
    : delta(st.delta),
      d2(delta * delta),
      ru(st.mid.ru),
      vu(st.mid.vu),
      rudot((st.hi.ru - st.lo.ru) / (2.0 * delta)),
      rudd((st.hi.ru - 2.0 * ru + st.lo.ru) / d2),
      ainv(st.mid.ainv),
      ainv_dot((st.hi.ainv - st.lo.ainv) / (2.0 * delta)),
      ainv_dd((st.hi.ainv - 2.0 * ainv + st.lo.ainv) / d2),
      q0(st.mid.q),
      q0dot((st.hi.q - st.lo.q) / (2.0 * delta)),
      q0dd((st.hi.q - 2.0 * st.mid.q + st.lo.q) / d2),
      log_det(st.mid.log_det),
      b(st.mid.p.bottomLeftCorner<3, 3>()),
      bs(b * ainv),
      csp(st.mid.p.bottomRightCorner<3, 3>() - bs * b.transpose()) {
  csp = 0.5 * (csp + csp.transpose());
}

/// The integrand of the sphere integral (nc2d.hpp): nu(r_hat) sqrt(2 pi) sigma_R
/// exp(-(Q_R* - q_ref) / 2), referred to Q* of the centre (an O(1) integrand for small R).
struct SphereIntegrand {
  const TimeExpansion& e;
  double r_hbr, q_ref;
  Vector3d a_ru, a_dot_term, a_dd_term;
  Nc2dResult& out;

  SphereIntegrand(const TimeExpansion& expansion, double r, double q, Nc2dResult& result)
      : e(expansion),
        r_hbr(r),
        q_ref(q),
        a_ru(e.ainv * e.ru),
        a_dot_term(e.ainv_dot * e.ru + e.ainv * e.rudot),
        a_dd_term(e.ainv_dd * e.ru + 2.0 * e.ainv_dot * e.rudot + e.ainv * e.rudd),
        out(result) {}

  double operator()(const Vector3d& rh) const {
    ++out.sphere_evaluations;
    const double qr = e.q0 - 2.0 * r_hbr * rh.dot(a_ru) + r_hbr * r_hbr * rh.dot(e.ainv * rh);
    const double qr_dot = e.q0dot - 2.0 * r_hbr * rh.dot(a_dot_term) + r_hbr * r_hbr * rh.dot(e.ainv_dot * rh);
    const double qr_dd = e.q0dd - 2.0 * r_hbr * rh.dot(a_dd_term) + r_hbr * r_hbr * rh.dot(e.ainv_dd * rh);
    if (!(qr_dd > 0.0)) {
      ++out.negative_curvature_directions;
      return 0.0;
    }
    // A squared Mahalanobis distance cannot be negative: Q* is at least ln det A.
    const double q_star = std::max(qr - 0.5 * qr_dot * qr_dot / qr_dd, e.log_det);
    const double sigma_r = std::sqrt(2.0 / qr_dd);
    const double sig2 = rh.dot(e.csp * rh);
    const double nu0 = rh.dot(e.vu + e.bs * (r_hbr * rh - e.ru));
    double nu;
    if (sig2 > 0.0) {
      const double sig = std::sqrt(sig2);
      nu = sig / std::sqrt(two_pi) * flux_factor(nu0 / (sig * std::sqrt(2.0)));
    } else {
      nu = std::max(0.0, -nu0);
    }
    return nu * std::sqrt(two_pi) * sigma_r * std::exp(-0.5 * (q_star - q_ref));
  }
};

/// The pole of the sphere's coordinates, as collision_rate chooses it (sphere_azimuth.hpp).
detail::SpherePole sphere_pole(const SphereIntegrand& f) {
  const TimeExpansion& e = f.e;
  return detail::sphere_pole(e.vu - e.bs * e.ru, f.a_ru, f.r_hbr, e.csp);
}

/// Step 4: the sphere integral, Gauss-Kronrod in cos(theta) split at the peak's cap (or the
/// equator), into out.nc and out.status.
void sphere_integral(const SphereIntegrand& f, const Nc2dOptions& options, Nc2dResult& out) {
  const detail::SpherePole p = sphere_pole(f);
  const double inner_tol = 0.1 * options.relative_tolerance;
  bool inner_converged = true;
  auto in_azimuth = [&](double u) { return detail::azimuth_trapezoid(f, p, u, inner_tol, inner_converged); };
  QuadratureTolerance tol;
  tol.relative = options.relative_tolerance;
  tol.max_subintervals = 200;
  const double split = p.at_peak ? std::max(-1.0, 1.0 - 20.0 / p.kappa) : 0.0;
  const double first_lo = p.at_peak ? split : -1.0, first_hi = p.at_peak ? 1.0 : split;
  const double second_lo = p.at_peak ? -1.0 : split, second_hi = p.at_peak ? split : 1.0;
  const auto first = integrate_adaptive<detail::GaussKronrod21>(in_azimuth, first_lo, first_hi, tol);
  tol.absolute = options.relative_tolerance * std::abs(first.value);
  const auto second = second_lo < second_hi
                          ? integrate_adaptive<detail::GaussKronrod21>(in_azimuth, second_lo, second_hi, tol)
                          : QuadratureResult<double>{0.0, 0.0, 0, 0, QuadratureStatus::converged};
  const double r_hbr = f.r_hbr;
  out.nc = r_hbr * r_hbr * std::pow(two_pi, -1.5) * (first.value + second.value) * std::exp(-0.5 * f.q_ref);
  if (out.negative_curvature_directions > 0) {
    out.status = Nc2dStatus::negative_curvature;
  } else if (!(first.converged() && second.converged() && inner_converged)) {
    out.status = Nc2dStatus::quadrature_not_converged;
  }
}

/// exp(-Q/2) underflows over the whole sphere (md2 > ~1490): no expectation is representable.
bool underflows(const TimeExpansion& e, double r_hbr, double q_min) {
  const double reach = r_hbr * std::sqrt(e.ainv.eigenvalues().real().maxCoeff());
  const double md_star = std::sqrt(std::max(0.0, q_min - e.log_det));
  return md_star > reach && 0.5 * std::pow(md_star - reach, 2) + 0.5 * e.log_det > 750.0;
}

}  // namespace

Nc2dResult nc2d(const Vector6d& x1_in, const Matrix6d& p1_in, const Vector6d& x2_in, const Matrix6d& p2_in,
                double hbr_m, const Nc2dOptions& options) {
  check_nc2d_inputs(x1_in, p1_in, x2_in, p2_in, hbr_m, options);
  Nc2dResult out;
  Vector6d x1 = x1_in, x2 = x2_in;
  Matrix6d p1 = p1_in, p2 = p2_in;
  out.frame_rotated = detail::rotate_off_retrograde(x1, p1, x2, p2);  // as nc3d
  const double mu = options.mu_m3ps2;
  const auto g1 = equinoctial_gaussian(x1, p1, mu);
  const auto g2 = equinoctial_gaussian(x2, p2, mu);
  if (!g1 || !g2) {
    out.status = Nc2dStatus::unbound_orbit;
    return out;
  }
  const double floor = std::pow(options.overlap.clip_factor * hbr_m, 2);
  const QSampler sample{*g1, *g2, hbr_m, mu, floor, options.overlap, out.linearisations};
  Stencil st;
  out.status = minimum_of_q(sample, options, x1, p1, x2, p2, st);
  if (out.status != Nc2dStatus::converged) return out;
  const TimeExpansion e(st);
  out.t_min_s = st.t;
  out.sigma_t_s = std::sqrt(2.0 / e.q0dd);
  out.q_min = e.q0 - 0.5 * e.q0dot * e.q0dot / e.q0dd;
  if (underflows(e, hbr_m, out.q_min)) return out;
  sphere_integral(SphereIntegrand(e, hbr_m, out.q_min, out), options, out);
  return out;
}

}  // namespace cavoid
