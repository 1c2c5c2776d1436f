// Usage checks of the 2-D Pc; see pc_usage.hpp.
#include "cavoid/conjunction/pc_usage.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/astro/equinoctial_state.hpp"
#include "cavoid/conjunction/encounter_duration.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {
namespace {

bool not_positive_definite(const Matrix3d& a) {
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(0.5 * (a + a.transpose()));
  return eig.eigenvalues().minCoeff() <= 0.0;
}

/// A^-1 and ln det A with eigenvalues clipped to `clip` (CARA's remediation, Hall et al. 2017).
void clipped_inverse(const Matrix3d& a, double clip, Matrix3d& inverse, double& log_det) {
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(0.5 * (a + a.transpose()));
  const Vector3d lam = eig.eigenvalues().cwiseMax(clip);
  inverse = eig.eigenvectors() * lam.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  log_det = std::log(lam(0)) + std::log(lam(1)) + std::log(lam(2));
}

/// One object's curvilinear model: mean elements, their covariance, the retrograde factor.
struct ElementModel {
  Vector6d mean;
  Matrix6d covariance;
  double fr = 1.0, mu = 0.0;
  /// Position, velocity and position covariance at t [s from TCA].
  void at(double t, Vector3d& r, Vector3d& v, Matrix3d& a) const {
    Vector6d el = mean;
    const double n = std::sqrt(mu / (mean(0) * mean(0) * mean(0)));
    el(5) += n * t;
    // d lambda(t) / d a(0) = t dn/da = -1.5 n t / a.
    Matrix6d phi = Matrix6d::Identity();
    phi(5, 0) = -1.5 * n * t / mean(0);
    r.setZero();
    v.setZero();
    cartesian_from_equinoctial(el, mu, fr, r, v);
    const Eigen::Matrix<double, 3, 6> g = position_jacobian_equinoctial(el, mu, fr) * phi;
    a = g * covariance * g.transpose();
  }
};

ElementModel element_model(const ConjunctionObject& o, double mu) {
  const Matrix3d m = rtn_to_inertial(o.r_m, o.v_mps);
  Matrix6d rot = Matrix6d::Zero();
  rot.topLeftCorner<3, 3>() = m;
  rot.bottomRightCorner<3, 3>() = m;
  const Matrix6d c = rot * (0.5 * (o.covariance_rtn + o.covariance_rtn.transpose())) * rot.transpose();
  ElementModel e;
  e.mu = mu;
  e.fr = o.r_m.cross(o.v_mps).z() >= 0.0 ? 1.0 : -1.0;
  e.mean = equinoctial_from_cartesian(o.r_m, o.v_mps, mu, e.fr);
  const Matrix6d j = equinoctial_jacobian(o.r_m, o.v_mps, mu, e.fr);
  e.covariance = j * c * j.transpose();
  return e;
}

struct QPoint {
  double t, q, speed;
};

}  // namespace

std::vector<std::string> Pc2dUsage::flags() const {
  std::vector<std::string> out;
  if (npd_object1) out.emplace_back("npd_object1");
  if (npd_object2) out.emplace_back("npd_object2");
  if (npd_relative) out.emplace_back("npd_relative");
  if (extended_flag) out.emplace_back("extended");
  if (offset_flag) out.emplace_back("offset");
  if (inaccurate_flag) out.emplace_back("inaccurate");
  if (!curvilinear_converged) out.emplace_back("curvilinear_unconverged");
  return out;
}

std::string Pc2dUsage::flag_list() const {
  std::string out;
  for (const auto& f : flags()) out += (out.empty() ? "" : ";") + f;
  return out;
}

namespace {

/// The rectilinear encounter: rho = r0 + v t, A = A0; its time T_RL and spread sigma_RL, and
/// its bounds as the fallback when the curvilinear analysis does not converge. Returns Q at T_RL.
double rectilinear_usage(const EncounterGeometry& g, double clip, double spread, Pc2dUsage& u) {
  Matrix3d a0_inv;
  double a0_log_det = 0.0;
  clipped_inverse(g.combined_covariance_m2, clip, a0_inv, a0_log_det);
  const Vector3d r0 = g.relative_position_m, v0 = g.relative_velocity_mps;
  const double vav = v0.dot(a0_inv * v0);
  u.t_rectilinear_s = -r0.dot(a0_inv * v0) / vav;
  u.sigma_rectilinear_s = 1.0 / std::sqrt(vav);
  const Vector3d at_peak = r0 + v0 * u.t_rectilinear_s;
  const double q_rl = at_peak.dot(a0_inv * at_peak) + a0_log_det;
  u.t_start_s = u.t_rectilinear_s - spread * u.sigma_rectilinear_s;
  u.t_end_s = u.t_rectilinear_s + spread * u.sigma_rectilinear_s;
  return q_rl;
}

/// Q(t) of the two curvilinear models (clipped), with the relative speed at t.
struct QOfTime {
  const ElementModel& e1;
  const ElementModel& e2;
  double clip;
  QPoint operator()(double t) const {
    Vector3d r1, v1, r2, v2;
    Matrix3d a1, a2, inv;
    e1.at(t, r1, v1, a1);
    e2.at(t, r2, v2, a2);
    double log_det = 0.0;
    clipped_inverse(a1 + a2, clip, inv, log_det);
    const Vector3d rho = r1 - r2;
    return QPoint{t, rho.dot(inv * rho) + log_det, (v1 - v2).norm()};
  }
};

/// Bracket the minimum of Q on a grid of 17 points spaced sigma_RL about T_RL, moving to the
/// smallest end and doubling the spacing while the smallest value sits at an end (an offset
/// peak), within half a period. Returns whether it bracketed; best and h are the grid's.
bool bracket_q_minimum(const QOfTime& q_at, const Pc2dUsage& u, QPoint& best, double& h) {
  double centre = u.t_rectilinear_s;
  h = u.sigma_rectilinear_s;
  best = QPoint{centre, std::numeric_limits<double>::infinity(), 0.0};
  for (int pass = 0; pass < 40; ++pass) {
    int best_k = 0;
    best.q = std::numeric_limits<double>::infinity();
    for (int k = -8; k <= 8; ++k) {
      const QPoint p = q_at(centre + k * h);
      if (p.q < best.q) best = p, best_k = k;
    }
    if (best_k > -8 && best_k < 8) return true;
    centre = best.t;
    h *= 2.0;
    if (std::abs(centre) > 0.5 * u.period_min_s) break;
  }
  return false;
}

/// Refine: the vertex of the parabola through best -+ h, with h brought down to the
/// curvilinear sigma (never below it: Q then changes by about 1 between the points, far
/// above the rounding of the element conversions), until the vertex moves < 1 % of h.
/// Returns Q'' at the minimum (<= 0: not convex).
double refine_q_minimum(const QOfTime& q_at, QPoint& best, double h) {
  double qdd = 0.0;
  for (int it = 0; it < 20; ++it) {
    const QPoint lo = q_at(best.t - h), hi = q_at(best.t + h);
    qdd = (lo.q - 2.0 * best.q + hi.q) / (h * h);
    if (!(qdd > 0.0)) break;
    const double shift = std::clamp(-(hi.q - lo.q) / (2.0 * h) / qdd, -h, h);
    const double sigma = std::sqrt(2.0 / qdd);
    best = q_at(best.t + shift);
    const bool settled = std::abs(shift) <= 0.01 * h && h <= 1.01 * sigma;
    h = std::min(h, sigma);
    if (settled) break;
  }
  return qdd;
}

/// The curvilinear encounter (bound orbits): its minimum of Q, spread and bounds, and the
/// log correction against the rectilinear one (q_rl its Q at T_RL).
void curvilinear_usage(const Conjunction& c, double mu, double clip, double spread, const EncounterGeometry& g,
                       double q_rl, Pc2dUsage& u) {
  const ElementModel e1 = element_model(c.object1, mu), e2 = element_model(c.object2, mu);
  const QOfTime q_at{e1, e2, clip};
  QPoint best{};
  double h = 0.0;
  const bool bracketed = bracket_q_minimum(q_at, u, best, h);
  const double qdd = bracketed ? refine_q_minimum(q_at, best, h) : 0.0;
  if (bracketed && qdd > 0.0) {
    u.curvilinear_converged = true;
    u.t_curvilinear_s = best.t;
    u.sigma_curvilinear_s = std::sqrt(2.0 / qdd);
    u.log_correction = std::log(u.sigma_curvilinear_s / u.sigma_rectilinear_s) +
                       std::log(best.speed / g.relative_speed_mps) + 0.5 * (q_rl - best.q);
    u.t_start_s = u.t_curvilinear_s - spread * u.sigma_curvilinear_s;
    u.t_end_s = u.t_curvilinear_s + spread * u.sigma_curvilinear_s;
    u.inaccurate = 1.0 - std::exp(-std::abs(u.log_correction));
  } else if (bracketed) {
    u.extended = 1.0;  // Q not convex at its minimum: an extended encounter (CARA's rule)
  }
}

}  // namespace

Pc2dUsage pc_2d_usage(const Conjunction& c, double hbr_m, const Pc2dUsageOptions& options) {
  detail::require_positive("hard-body radius [m]", hbr_m);
  detail::require_positive("usage extended_cutoff", options.extended_cutoff);
  detail::require_positive("usage offset_cutoff", options.offset_cutoff);
  detail::require_positive("usage inaccurate_cutoff", options.inaccurate_cutoff);
  const EncounterGeometry g = encounter_geometry(c);
  const double mu = options.mu_m3ps2;
  Pc2dUsage u;
  const Matrix3d m1 = rtn_to_inertial(c.object1.r_m, c.object1.v_mps);
  const Matrix3d m2 = rtn_to_inertial(c.object2.r_m, c.object2.v_mps);
  u.npd_object1 = not_positive_definite(m1 * c.object1.covariance_rtn.topLeftCorner<3, 3>() * m1.transpose());
  u.npd_object2 = not_positive_definite(m2 * c.object2.covariance_rtn.topLeftCorner<3, 3>() * m2.transpose());
  u.npd_relative = not_positive_definite(g.combined_covariance_m2);
  u.period_min_s = std::min(orbital_period_s(c.object1.r_m, c.object1.v_mps, mu),
                            orbital_period_s(c.object2.r_m, c.object2.v_mps, mu));
  const double clip = (1e-4 * hbr_m) * (1e-4 * hbr_m);
  const double spread = std::sqrt(2.0) * erfc_inverse(options.gamma);
  const double q_rl = rectilinear_usage(g, clip, spread, u);
  const bool bound = std::isfinite(u.period_min_s);
  if (bound) {
    curvilinear_usage(c, mu, clip, spread, g, q_rl, u);
    if (u.extended < 1.0) u.extended = std::min(1.0, (u.t_end_s - u.t_start_s) / u.period_min_s);
    u.offset = std::min(1.0, std::max(std::abs(u.t_start_s), std::abs(u.t_end_s)) / u.period_min_s);
  }
  u.extended_flag = u.extended > options.extended_cutoff;
  u.offset_flag = u.offset > options.offset_cutoff;
  u.inaccurate_flag = u.inaccurate > options.inaccurate_cutoff;
  return u;
}

}  // namespace cavoid
