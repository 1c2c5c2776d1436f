// Hall's collision rate: equinoctial Gaussians, the peak-overlap linearisation and the
// unit-sphere flux integral; see collision_rate.hpp.
#include "cavoid/conjunction/collision_rate.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/core/constants.hpp"
#include "cavoid/numerics/quadrature.hpp"
#include "sphere_azimuth.hpp"

namespace cavoid {
namespace {

constexpr double two_pi = 2.0 * constants::pi;

Matrix6d symmetrised(const Matrix6d& m) { return 0.5 * (m + m.transpose()); }

/// Inverse and determinant of a symmetric 3x3 matrix with its eigenvalues raised to floor.
struct ClippedInverse {
  Matrix3d inverse;
  double determinant;
  double min_eigenvalue;
};

ClippedInverse clipped_inverse(const Matrix3d& a, double floor) {
  Eigen::SelfAdjointEigenSolver<Matrix3d> es(0.5 * (a + a.transpose()));
  Vector3d l = es.eigenvalues().cwiseMax(floor);
  const Matrix3d& v = es.eigenvectors();
  return {v * l.cwiseInverse().asDiagonal() * v.transpose(), l.prod(), l.minCoeff()};
}

/// Difference of two angles reduced to (-pi, pi] [rad].
double angle_difference(double a, double b) { return std::remainder(a - b, two_pi); }

double wrap_two_pi(double a) {
  a = std::fmod(a, two_pi);
  return a < 0.0 ? a + two_pi : a;
}

/// H(s) = exp(-s^2) - sqrt(pi) s erfc(s) >= 0 (Coppola 2012a's flux factor).
double flux_factor(double s) {
  const double h = std::exp(-s * s) - std::sqrt(constants::pi) * s * std::erfc(s);
  return h > 0.0 ? h : 0.0;  // rounding for large s, where H ~ exp(-s^2) / (2 s^2)
}

/// The fixed-point iteration's state for both objects (H21 Sec. IV): the expansion centres
/// (epoch elements), the state at t and dX(t)/dE0 there, and the linearised mean state and
/// covariance at t about them.
struct Expansion {
  const EquinoctialGaussian* objects[2];
  EquinoctialElements centre[2];
  Vector6d xs[2];
  Matrix6d js[2];
  Vector6d xu[2];
  Matrix6d ps[2];
};

/// Step 1: the expansion centres at the means.
Expansion mean_expansion(const EquinoctialGaussian& object1, const EquinoctialGaussian& object2, double t_s,
                         double mu_m3ps2) {
  Expansion x{{&object1, &object2}, {}, {}, {}, {}, {}};
  for (int i = 0; i < 2; ++i) {
    x.centre[i] = x.objects[i]->mean;
    const EquinoctialPropagation p = propagate_equinoctial(x.centre[i], t_s, mu_m3ps2);
    x.xs[i] = p.state;
    x.js[i] = p.jacobian;
  }
  return x;
}

/// The mean state and covariance of each object at t, linearised about its centre:
/// x_u = x_s + J_s (E_mean - E_s), P_s = J_s Q J_s^T.
void linearise(Expansion& x) {
  for (int i = 0; i < 2; ++i) {
    Vector6d de = x.objects[i]->mean - x.centre[i];
    de(5) = angle_difference(x.objects[i]->mean(5), x.centre[i](5));
    x.xu[i] = x.xs[i] + x.js[i] * de;
    x.ps[i] = symmetrised(x.js[i] * x.objects[i]->covariance * x.js[i].transpose());
  }
}

/// The peak of the product of the two position PDFs (H21 Sec. IV), its covariance, and each
/// object's conditional mean velocity there.
struct OverlapPeak {
  Matrix3d overlap;
  Vector3d peak;
  Vector3d vp[2];
};

/// Step 2: the peak, averaged with the previous one when damped, and the conditional mean
/// velocities v_u + B A^-1 (r_p - r_u).
OverlapPeak overlap_peak(const Expansion& x, double floor, bool damped, const Vector3d& previous) {
  ClippedInverse ai[2];
  for (int i = 0; i < 2; ++i) ai[i] = clipped_inverse(x.ps[i].topLeftCorner<3, 3>(), floor);
  OverlapPeak op;
  op.overlap = (ai[0].inverse + ai[1].inverse).inverse();
  op.peak = op.overlap * (ai[0].inverse * x.xu[0].head<3>() + ai[1].inverse * x.xu[1].head<3>());
  if (damped) op.peak = 0.5 * (op.peak + previous);
  for (int i = 0; i < 2; ++i)
    op.vp[i] = x.xu[i].tail<3>() + x.ps[i].bottomLeftCorner<3, 3>() * ai[i].inverse * (op.peak - x.xu[i].head<3>());
  return op;
}

/// Both conditional states at the peak have negative two-body energy.
bool bound(const OverlapPeak& op, double mu_m3ps2) {
  for (int i = 0; i < 2; ++i)
    if (!(0.5 * op.vp[i].squaredNorm() - mu_m3ps2 / op.peak.norm() < 0.0)) return false;
  return true;
}

/// Step 3 (from the second iteration): the peak's step, in the metric of the overlap
/// covariance widened by R^2 I, is below the tolerance, or a two-cycle has closed.
bool peak_settled(const OverlapPeak& op, const Matrix3d& widen, const Vector3d& previous,
                  const Vector3d& before_previous, int iteration, const PeakOverlapOptions& options) {
  const Matrix3d metric = (op.overlap + widen).inverse();
  const Vector3d step = op.peak - previous;
  const double md2 = step.dot(metric * step);
  // The tolerance relaxes from md2_tolerance to 1e-3 between 25 and 35 iterations, so a
  // slowly creeping fixed point ends with a point good to a fraction of the HBR sphere.
  double tol = options.md2_tolerance;
  if (iteration > 25)
    tol = std::exp(std::log(options.md2_tolerance) +
                   std::min(1.0, (iteration - 25) / 10.0) * (std::log(1e-3) - std::log(options.md2_tolerance)));
  if (md2 <= tol) return true;
  if (iteration > 15) {
    const Vector3d cycle = op.peak - before_previous;  // a two-cycle: take the point
    if (cycle.dot(metric * cycle) <= options.md2_tolerance) return true;
  }
  return false;
}

/// Step 4: new expansion centres, the peak with each object's conditional velocity, mapped
/// to epoch elements (lambda_M moved back by n t). False for an unbound state.
bool recentre(Expansion& x, const OverlapPeak& op, double t_s, double mu_m3ps2) {
  for (int i = 0; i < 2; ++i) {
    const auto e = equinoctial_from_cartesian(op.peak, op.vp[i], mu_m3ps2);
    if (!e) return false;
    x.centre[i] = *e;
    x.centre[i](5) = wrap_two_pi((*e)(5) - (*e)(0) * t_s);
    x.xs[i] << op.peak, op.vp[i];
    x.js[i] = propagate_equinoctial(x.centre[i], t_s, mu_m3ps2).jacobian;
  }
  return true;
}

LinearisedEncounter& failed(LinearisedEncounter& out, const char* why, int iteration) {
  out.failure = why;
  out.iterations = iteration;
  return out;
}

/// The relative Gaussian's pieces in the flux integral (H21 Eqs. 14-20): r_u, v_u, the
/// clipped A^-1, B A^-1, the conditional velocity covariance C - B A^-1 B^T and
/// ln N3's normalisation.
struct FluxTerms {
  double r_hbr;
  Vector3d ru, vu;
  ClippedInverse ai;
  Matrix3d bs, csp;
  double log_norm;
};

FluxTerms flux_terms(const Vector6d& mean, const Matrix6d& covariance, double r_hbr, double clip_factor) {
  const Matrix6d p = symmetrised(covariance);
  const ClippedInverse ai = clipped_inverse(p.topLeftCorner<3, 3>(), std::pow(clip_factor * r_hbr, 2));
  const Matrix3d b = p.bottomLeftCorner<3, 3>();  // cov(v, r)
  const Matrix3d bs = b * ai.inverse;
  Matrix3d csp = p.bottomRightCorner<3, 3>() - bs * b.transpose();
  csp = 0.5 * (csp + csp.transpose());
  const double log_norm = -0.5 * std::log(std::pow(two_pi, 3) * ai.determinant);
  return {r_hbr, mean.head<3>(), mean.tail<3>(), ai, bs, csp, log_norm};
}

/// A lower bound of the Mahalanobis distance over the sphere (triangle inequality in the
/// metric A^-1), squared: the exponent is referred to it so that the integrand stays O(1).
double md2_lower_bound(const FluxTerms& f, double md2) {
  const double md = std::sqrt(md2), reach = f.r_hbr / std::sqrt(f.ai.min_eigenvalue);
  return md > reach ? (md - reach) * (md - reach) : 0.0;
}

/// nu(r_hat) N3(R r_hat - r_u; A) without N3's normalisation, times exp(md2_floor / 2).
struct FluxIntegrand {
  const FluxTerms& f;
  double md2_floor;
  int& evaluations;

  double operator()(const Vector3d& rh) const {
    ++evaluations;
    const Vector3d dr = f.r_hbr * rh - f.ru;
    const double m = dr.dot(f.ai.inverse * dr);
    const double sig2 = rh.dot(f.csp * rh);
    const double nu0 = rh.dot(f.vu + f.bs * dr);
    double nu;
    if (sig2 > 0.0) {
      const double sig = std::sqrt(sig2);
      nu = sig / std::sqrt(two_pi) * flux_factor(nu0 / (sig * std::sqrt(2.0)));
    } else {
      nu = std::max(0.0, -nu0);  // the sigma -> 0 limit (Coppola 2012a Eq. 39)
    }
    return nu * std::exp(-0.5 * (m - md2_floor));
  }
};

struct SphereIntegral {
  double value;
  bool converged;
};

/// The integral over the unit sphere: Gauss-Kronrod in u = cos(theta), the trapezoid rule in
/// the azimuth. Two pieces: for the kink pole the inward half first (u < 0: r_hat against the
/// relative velocity), then the other with an absolute tolerance from the first; for the
/// peak pole the peak's cap first.
SphereIntegral sphere_integral(const FluxIntegrand& integrand, const detail::SpherePole& pole,
                               double relative_tolerance) {
  const double inner_tol = 0.1 * relative_tolerance;
  bool inner_converged = true;
  auto azimuth_integral = [&](double u) {
    return detail::azimuth_trapezoid(integrand, pole, u, inner_tol, inner_converged);
  };
  QuadratureTolerance tol;
  tol.relative = relative_tolerance;
  tol.max_subintervals = 200;
  const bool at_peak = pole.at_peak;
  const double split = at_peak ? std::max(-1.0, 1.0 - 20.0 / pole.kappa) : 0.0;
  const double first_lo = at_peak ? split : -1.0, first_hi = at_peak ? 1.0 : split;
  const double second_lo = at_peak ? -1.0 : split, second_hi = at_peak ? split : 1.0;
  const auto inward = integrate_adaptive<detail::GaussKronrod21>(azimuth_integral, first_lo, first_hi, tol);
  tol.absolute = relative_tolerance * std::abs(inward.value);
  const auto outward = second_lo < second_hi
                           ? integrate_adaptive<detail::GaussKronrod21>(azimuth_integral, second_lo, second_hi, tol)
                           : QuadratureResult<double>{0.0, 0.0, 0, 0, QuadratureStatus::converged};
  return {inward.value + outward.value, inward.converged() && outward.converged() && inner_converged};
}

}  // namespace

std::optional<EquinoctialGaussian> equinoctial_gaussian(const Vector6d& state, const Matrix6d& covariance_inertial,
                                                        double mu_m3ps2) {
  const auto e = equinoctial_from_cartesian(state.head<3>(), state.tail<3>(), mu_m3ps2);
  if (!e) return std::nullopt;
  const EquinoctialPropagation p = propagate_equinoctial(*e, 0.0, mu_m3ps2);
  const Matrix6d k = p.jacobian.inverse();
  EquinoctialGaussian g;
  g.mean = *e;
  g.covariance = symmetrised(k * symmetrised(covariance_inertial) * k.transpose());
  g.state = state;
  return g;
}

LinearisedEncounter linearise_encounter(double t_s, const EquinoctialGaussian& object1,
                                        const EquinoctialGaussian& object2, double hbr_m, double mu_m3ps2,
                                        const PeakOverlapOptions& options) {
  Expansion x = mean_expansion(object1, object2, t_s, mu_m3ps2);
  const double floor = std::pow(options.clip_factor * hbr_m, 2);
  const Matrix3d widen = hbr_m * hbr_m * Matrix3d::Identity();
  LinearisedEncounter out;
  Vector3d previous = Vector3d::Zero(), before_previous = Vector3d::Zero();
  for (int iteration = 0;; ++iteration) {
    linearise(x);
    const OverlapPeak op = overlap_peak(x, floor, iteration > options.damping_after, previous);
    if (!bound(op, mu_m3ps2)) return failed(out, "unbound orbit", iteration);
    const bool converged = iteration > 0 && peak_settled(op, widen, previous, before_previous, iteration, options);
    if (iteration > 0 && !converged && iteration >= options.max_iterations)
      return failed(out, "no convergence", iteration);
    if (!recentre(x, op, t_s, mu_m3ps2)) return failed(out, "unbound orbit", iteration);
    if (converged) {
      linearise(x);
      out.converged = true;
      out.iterations = iteration;
      out.overlap_point_m = op.peak;
      out.relative_mean = x.xu[1] - x.xu[0];
      out.relative_covariance = x.ps[0] + x.ps[1];
      return out;
    }
    before_previous = previous;
    previous = op.peak;
  }
}

CollisionRate collision_rate(const Vector6d& mean, const Matrix6d& covariance, double hbr_m,
                             const CollisionRateOptions& options) {
  const FluxTerms f = flux_terms(mean, covariance, hbr_m, options.clip_factor);
  CollisionRate out;
  out.md2 = f.ru.dot(f.ai.inverse * f.ru);
  out.small_hbr_rate_per_s = constants::pi * f.r_hbr * f.r_hbr * std::exp(f.log_norm - 0.5 * out.md2) * f.vu.norm();
  const double md2_floor = md2_lower_bound(f, out.md2);
  // exp(-md2 / 2) underflows for md2 > 1491 (CARA's cut): no rate is representable.
  if (0.5 * md2_floor - f.log_norm > 750.0) return out;
  const detail::SpherePole pole = detail::sphere_pole(f.vu - f.bs * f.ru, f.ai.inverse * f.ru, f.r_hbr, f.csp);
  int evaluations = 0;
  const FluxIntegrand integrand{f, md2_floor, evaluations};
  const SphereIntegral s = sphere_integral(integrand, pole, options.relative_tolerance);
  out.converged = s.converged;
  out.evaluations = evaluations;
  out.rate_per_s = f.r_hbr * f.r_hbr * s.value * std::exp(f.log_norm - 0.5 * md2_floor);
  return out;
}

}  // namespace cavoid
