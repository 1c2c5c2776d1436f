// Hall's 3-D collision expectation; see nc3d.hpp.
#include "cavoid/conjunction/nc3d.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/quadrature.hpp"
#include "nc3d_passages.hpp"
#include "orbit_pair_inputs.hpp"

namespace cavoid {
namespace {

constexpr double two_pi = 2.0 * constants::pi;

/// erfc^-1(y) for y in (0, 2) by Newton on erfc (the slope -2/sqrt(pi) exp(-x^2)), from
/// the asymptotic start sqrt(-ln y) for small y.
double erfc_inverse(double y) {
  double x = y < 1.0 ? std::sqrt(-std::log(y)) : 0.0;
  if (y >= 1.0) return -erfc_inverse(2.0 - y);
  for (int it = 0; it < 100; ++it) {
    const double f = std::erfc(x) - y;
    const double step = f / (-2.0 / std::sqrt(constants::pi) * std::exp(-x * x));
    x -= step;
    if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(x))) break;
  }
  return x;
}

}  // namespace

CoppolaBounds coppola_bounds(const Vector3d& r_m, const Vector3d& v_mps, const Matrix3d& covariance_m2, double hbr_m,
                             double gamma) {
  CoppolaBounds out;
  const double speed = v_mps.norm();
  if (!(speed > 0.0)) {
    out.tau0_s = -std::numeric_limits<double>::infinity();
    out.tau1_s = std::numeric_limits<double>::infinity();
    return out;
  }
  // Encounter frame: x along v, y along the miss's part perpendicular to v, z = x cross y.
  const Vector3d x = v_mps / speed;
  Vector3d y = r_m - x * x.dot(r_m);
  if (!(y.norm() > 0.0)) y = (std::abs(x.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY()) - x * x.x();
  y.normalize();
  const Vector3d z = x.cross(y);
  Matrix3d rot;
  rot.row(0) = x;
  rot.row(1) = y;
  rot.row(2) = z;
  const Matrix3d a = rot * covariance_m2 * rot.transpose();
  const Vector3d re = rot * r_m;
  // Coppola 2012b Eqs. (5)-(16): the along-track error conditioned on the cross-track one
  // has mean b . rho and variance eta^2 - b . w; the sphere of radius R at the origin is
  // crossed while the along-track offset is within [-R sqrt(1 + b.b), R |b|] of it.
  const double eta2 = a(0, 0);
  const Vector2d w = a.block<2, 1>(1, 0);
  const Matrix2d pc = a.block<2, 2>(1, 1);
  const Vector2d b = pc.ldlt().solve(w);
  const double sv2 = std::sqrt(std::max(0.0, 2.0 * (eta2 - b.dot(w))));
  const double q0 = b.dot(re.tail<2>());
  const double dmin = -hbr_m * b.norm();
  const double dmax = hbr_m * std::sqrt(1.0 + b.squaredNorm());
  const double ac = erfc_inverse(gamma);
  out.tau0_s = (-ac * sv2 + q0 - dmax) / speed;
  out.tau1_s = (ac * sv2 + q0 - dmin) / speed;
  return out;
}

Vector6d inertial_state(const ConjunctionObject& object) {
  Vector6d x;
  x << object.r_m, object.v_mps;
  return x;
}

Matrix6d covariance_rtn_to_inertial(const ConjunctionObject& object) {
  const Matrix3d m = rtn_to_inertial(object.r_m, object.v_mps);
  Matrix6d big = Matrix6d::Zero();
  big.topLeftCorner<3, 3>() = m;
  big.bottomRightCorner<3, 3>() = m;
  const Matrix6d p = 0.5 * (object.covariance_rtn + object.covariance_rtn.transpose());
  return big * p * big.transpose();
}

Nc3dResult nc3d(const Conjunction& conjunction, double hbr_m, const Nc3dOptions& options) {
  return detail::on_inertial_pair(conjunction,
                                  [&](const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2) {
                                    return nc3d(x1, p1, x2, p2, hbr_m, options);
                                  });
}

namespace {

/// The preconditions of nc3d (see its header).
void check_nc3d_inputs(const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2, const Matrix6d& p2, double hbr_m,
                       const Nc3dOptions& options) {
  detail::require_orbit_pair_inputs(x1, p1, x2, p2, hbr_m, options.mu_m3ps2);
  if (!(options.gamma > 0.0 && options.gamma < 1.0)) detail::throw_invalid("gamma", options.gamma, "must be in (0, 1)");
  if (options.samples < 5) detail::throw_invalid("samples", options.samples, "must be >= 5");
  detail::require_positive("relative_tolerance", options.relative_tolerance);
}

/// Step 2, the encounter segment: the maxima of the mean separation bracketing TCA (and
/// Coppola's mid-time taum), else +-half the shorter period; sets out.segment_*_s.
void encounter_segment(const EquinoctialGaussian& g1, const EquinoctialGaussian& g2, double mu, double taum,
                       Nc3dResult& out) {
  const double period1 = two_pi / g1.mean(0), period2 = two_pi / g2.mean(0);
  const double period_min = std::min(period1, period2), period_max = std::max(period1, period2);
  auto separation2 = [&](double t) {
    EquinoctialElements e1 = g1.mean, e2 = g2.mean;
    e1(5) += e1(0) * t;
    e2(5) += e2(0) * t;
    return (cartesian_from_equinoctial<double>(e2, mu).head<3>() - cartesian_from_equinoctial<double>(e1, mu).head<3>())
        .squaredNorm();
  };
  constexpr int ns = 51;
  const double ts = std::min(1.1 * period_max, 2.2 * period_min);
  std::vector<double> t(ns), d(ns);
  for (int i = 0; i < ns; ++i) {
    t[i] = -ts + 2.0 * ts * i / (ns - 1);
    d[i] = separation2(t[i]);
  }
  int ia = -1, ib = -1;
  for (int i = 1; i + 1 < ns; ++i) {
    if (!(d[i] > d[i - 1] && d[i] >= d[i + 1])) continue;
    if (t[i] < std::min(0.0, taum)) ia = i;
    if (t[i] > std::max(0.0, taum) && ib < 0) ib = i;
  }
  out.segment_begin_s = -0.5 * period_min;
  out.segment_end_s = 0.5 * period_min;
  if (ia > 0 && ib > 0) {
    MinimiseTolerance mt;
    mt.relative_x = 0.0;
    mt.absolute_x = 1e-3;  // [s]
    auto neg = [&](double tt) { return -separation2(tt); };
    out.segment_begin_s = golden_section_minimise(neg, t[ia - 1], t[ia + 1], mt).x;
    out.segment_end_s = golden_section_minimise(neg, t[ib - 1], t[ib + 1], mt).x;
  }
}

/// The collision rate [1/s] at time t from TCA, counting failed linearisations as zero
/// (and remembering where they were); counts evaluations and failures in `out`, keeps the
/// peak.
struct RateOfTime {
  const EquinoctialGaussian& g1;
  const EquinoctialGaussian& g2;
  double hbr_m, mu;
  const Nc3dOptions& options;
  Nc3dResult& out;
  std::vector<double> failed_times;
  double peak_rate = 0.0, peak_time = 0.0;

  double operator()(double t) {
    ++out.rate_evaluations;
    const LinearisedEncounter lin = linearise_encounter(t, g1, g2, hbr_m, mu, options.overlap);
    if (!lin.converged) {
      ++out.overlap_failures;
      failed_times.push_back(t);
      return 0.0;
    }
    const double value = collision_rate(lin.relative_mean, lin.relative_covariance, hbr_m, options.rate).rate_per_s;
    if (value > peak_rate) peak_rate = value, peak_time = t;
    return value;
  }
};

/// The rate sampled at times ts (ascending): rs[i] at ts[i].
struct RateSamples {
  std::vector<double> ts, rs;
};

/// n steps from a0 to a1 (the end included or not).
RateSamples sample_range(RateOfTime& rate, double a0, double a1, int n, bool include_end) {
  RateSamples s;
  for (int i = 0; i < n + (include_end ? 1 : 0); ++i) {
    const double t = a0 + (a1 - a0) * i / n;
    s.ts.push_back(t);
    s.rs.push_back(rate(t));
  }
  return s;
}

/// The times [a, b] the window must cover beyond [lo, hi], the largest rate found, and the
/// rate samples taken there. The segment is scanned for passages of the mean relative
/// position through the combined position uncertainty (nc3d_passages.hpp: the widened
/// Mahalanobis distance md2 within 2 ln(1 / edge_fraction) + 20 of its minimum, i.e. where
/// the widened Gaussian density is within edge_fraction e^-10 of its largest value); the
/// rate is evaluated at the scan points of each passage outside [lo, hi], and those that
/// carry rate are covered. A passage that runs into an end of the segment is the tail of
/// the neighbouring close approach, cut by the separation maximum, and is left out (Alfano
/// cases 6 and 7: passages half an orbit from TCA, ~1e-4/s like TCA's own; CARA's Nc3D
/// counts only TCA's). A passage inside the segment is part of this encounter: Alfano cases
/// 1 and 2 (GEO, 0.014 m/s) have a second one 9500-12500 s after TCA that carries 31 % and
/// 60 % of Nc; a 101-point rate scan (1430 s spacing) missed it; 000048901...'s peak 1500 s
/// before TCA is another. The scan spacing (segment / 2000, 72 s for Alfano 2) resolves md2,
/// which varies by ~10 over 200 s near those peaks, well within the reach of 61.
struct ScanCover {
  double a = std::numeric_limits<double>::infinity(), b = -std::numeric_limits<double>::infinity();
  double peak = 0.0;
  RateSamples samples;
};
ScanCover scan_segment(RateOfTime& rate, const Nc3dOptions& options, const Nc3dResult& out, double lo, double hi,
                       double window_peak) {
  constexpr int scan_points = 2001;
  const double reach = 2.0 * std::log(1.0 / options.edge_fraction) + 20.0;
  const auto passages = nc3d_detail::scan_passages(rate.g1, rate.g2, rate.hbr_m, rate.mu, out.segment_begin_s,
                                                   out.segment_end_s, scan_points, reach);
  ScanCover c;
  c.peak = window_peak;
  for (const auto& p : passages) {
    if (p.touches_segment_end) continue;
    for (const double t : p.times_s) {
      if (t >= lo && t <= hi) continue;
      const double r = rate(t);
      c.samples.ts.push_back(t);
      c.samples.rs.push_back(r);
      if (!(r > 0.0)) continue;
      c.peak = std::max(c.peak, r);
      c.a = std::min(c.a, t);
      c.b = std::max(c.b, t);
    }
  }
  return c;
}

/// The samples of b merged into a (both ascending; equal times once).
void merge_samples(RateSamples& a, const RateSamples& b) {
  std::vector<std::pair<double, double>> all;
  for (std::size_t i = 0; i < a.ts.size(); ++i) all.emplace_back(a.ts[i], a.rs[i]);
  for (std::size_t i = 0; i < b.ts.size(); ++i) all.emplace_back(b.ts[i], b.rs[i]);
  std::sort(all.begin(), all.end());
  a.ts.clear();
  a.rs.clear();
  for (const auto& [t, r] : all) {
    if (!a.ts.empty() && t == a.ts.back()) continue;
    a.ts.push_back(t);
    a.rs.push_back(r);
  }
}

/// Step 3: sample [lo, hi] with options.samples points, and widen while an end carries a
/// rate that is not negligible, or does not yet cover the part of the segment where the
/// segment's scan (scan_segment) found rate (up to the encounter segment).
RateSamples sample_and_widen(RateOfTime& rate, double lo, double hi, const Nc3dOptions& options,
                             const Nc3dResult& out) {
  RateSamples s = sample_range(rate, lo, hi, options.samples - 1, true);
  std::vector<double>& ts = s.ts;
  std::vector<double>& rs = s.rs;
  const ScanCover cover = scan_segment(rate, options, out, lo, hi, *std::max_element(rs.begin(), rs.end()));
  // Each widening samples its new stretch at the initial spacing, but with at most half the
  // initial number of samples (the stretches double: a long tail is not sampled finely).
  const double spacing0 = (hi - lo) / (options.samples - 1);
  auto extension_samples = [&](double length) {
    return std::clamp(static_cast<int>(std::ceil(length / spacing0)), 2, std::max(2, options.samples / 2));
  };
  for (int round = 0; round < 200; ++round) {
    const double peak = std::max(cover.peak, *std::max_element(rs.begin(), rs.end()));
    const double cut = options.edge_fraction * peak;
    const bool at_lo = ts.front() > out.segment_begin_s;
    const bool at_hi = ts.back() < out.segment_end_s;
    const bool widen_lo = at_lo && (peak == 0.0 || rs.front() > cut || ts.front() > cover.a);
    const bool widen_hi = at_hi && (peak == 0.0 || rs.back() > cut || ts.back() < cover.b);
    if (!widen_lo && !widen_hi) break;
    const double width = ts.back() - ts.front();
    if (widen_lo) {
      const double new_lo = std::max(out.segment_begin_s, ts.front() - 0.5 * width);
      const RateSamples n = sample_range(rate, new_lo, ts.front(), extension_samples(ts.front() - new_lo), false);
      ts.insert(ts.begin(), n.ts.begin(), n.ts.end());
      rs.insert(rs.begin(), n.rs.begin(), n.rs.end());
    }
    if (widen_hi) {
      const double new_hi = std::min(out.segment_end_s, ts.back() + 0.5 * width);
      const RateSamples n = sample_range(rate, ts.back(), new_hi, extension_samples(new_hi - ts.back()), true);
      ts.insert(ts.end(), n.ts.begin() + 1, n.ts.end());
      rs.insert(rs.end(), n.rs.begin() + 1, n.rs.end());
    }
  }
  merge_samples(s, cover.samples);
  return s;
}

/// A failed linearisation next to a sample with a rate above `cut` (or any, when the peak
/// is 0) makes the result uncertified; failures where the rate is negligible (far wings)
/// do not matter.
bool failure_matters(const RateSamples& s, const std::vector<double>& failed_times, double cut, double peak) {
  bool matters = false;
  for (std::size_t i = 0; i < s.ts.size(); ++i) {
    if (std::find(failed_times.begin(), failed_times.end(), s.ts[i]) == failed_times.end()) continue;
    const bool left = i > 0 && s.rs[i - 1] > cut, right = i + 1 < s.ts.size() && s.rs[i + 1] > cut;
    if (peak == 0.0 || left || right) matters = true;
  }
  return matters;
}

/// Step 4: the panels of the grid (4 intervals each) that carry a rate above `cut`,
/// integrated by adaptive Gauss-Kronrod into out.nc and out.error_estimate, to a relative
/// tolerance and an absolute one from the trapezoid rule's total. Returns whether every
/// panel converged.
bool integrate_panels(RateOfTime& rate, const RateSamples& s, double cut, const Nc3dOptions& options, Nc3dResult& out) {
  const std::vector<double>& ts = s.ts;
  const std::vector<double>& rs = s.rs;
  double trapezoid = 0.0;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) trapezoid += 0.5 * (rs[i] + rs[i + 1]) * (ts[i + 1] - ts[i]);
  constexpr std::size_t panel = 4;  // grid intervals per panel
  std::vector<std::pair<double, double>> panels;
  for (std::size_t i = 0; i + 1 < ts.size(); i += panel) {
    const std::size_t j = std::min(i + panel, ts.size() - 1);
    bool carries = false;
    for (std::size_t k = i; k <= j; ++k) carries = carries || rs[k] > cut;
    if (carries) panels.emplace_back(ts[i], ts[j]);
  }
  QuadratureTolerance tol;
  tol.relative = options.relative_tolerance;
  tol.absolute = options.relative_tolerance * trapezoid / static_cast<double>(panels.size());
  tol.max_subintervals = 100;
  bool quadrature_ok = true;
  for (const auto& [a0, a1] : panels) {
    const auto q = integrate_adaptive<detail::GaussKronrod21>(rate, a0, a1, tol);
    out.nc += q.value;
    out.error_estimate += q.error;
    quadrature_ok = quadrature_ok && q.converged();
  }
  return quadrature_ok;
}

}  // namespace

Nc3dResult nc3d(const Vector6d& x1_in, const Matrix6d& p1_in, const Vector6d& x2_in, const Matrix6d& p2_in,
                double hbr_m, const Nc3dOptions& options) {
  check_nc3d_inputs(x1_in, p1_in, x2_in, p2_in, hbr_m, options);
  Nc3dResult out;
  Vector6d x1 = x1_in, x2 = x2_in;
  Matrix6d p1 = p1_in, p2 = p2_in;
  if (detail::rotate_off_retrograde(x1, p1, x2, p2)) out.frame_rotated = true;
  const double mu = options.mu_m3ps2;
  const auto g1 = equinoctial_gaussian(x1, p1, mu);
  const auto g2 = equinoctial_gaussian(x2, p2, mu);
  if (!g1 || !g2) {
    out.status = Nc3dStatus::unbound_orbit;
    return out;
  }

  // 1. Coppola's linear-motion window.
  const Vector3d r = x2.head<3>() - x1.head<3>(), v = x2.tail<3>() - x1.tail<3>();
  const Matrix3d a = 0.5 * (p1 + p1.transpose() + p2 + p2.transpose()).topLeftCorner<3, 3>();
  out.coppola = coppola_bounds(r, v, a, hbr_m, options.gamma);
  const double taum = 0.5 * (out.coppola.tau0_s + out.coppola.tau1_s);
  // 2. The encounter segment, and the window within both.
  encounter_segment(*g1, *g2, mu, taum, out);
  double lo = std::max(out.coppola.tau0_s, out.segment_begin_s);
  double hi = std::min(out.coppola.tau1_s, out.segment_end_s);
  if (!(lo < hi)) lo = out.segment_begin_s, hi = out.segment_end_s;
  // 3. Sample and widen.
  RateOfTime rate{*g1, *g2, hbr_m, mu, options, out, {}};
  const RateSamples s = sample_and_widen(rate, lo, hi, options, out);
  out.t_begin_s = s.ts.front();
  out.t_end_s = s.ts.back();
  const double peak = *std::max_element(s.rs.begin(), s.rs.end());
  out.window_limited =
      peak > 0.0 && (s.rs.front() > options.edge_fraction * peak || s.rs.back() > options.edge_fraction * peak);
  const double cut = options.edge_fraction * peak;
  bool matters = failure_matters(s, rate.failed_times, cut, peak);
  if (peak == 0.0) {
    out.nc = 0.0;
    out.status = matters ? Nc3dStatus::overlap_not_converged : Nc3dStatus::converged;
    return out;
  }
  // 4. Integrate the panels that carry rate.
  const std::size_t failures_before = rate.failed_times.size();
  const bool quadrature_ok = integrate_panels(rate, s, cut, options, out);
  if (rate.failed_times.size() > failures_before) matters = true;
  out.t_peak_s = rate.peak_time;
  out.peak_rate_per_s = rate.peak_rate;
  if (matters) {
    out.status = Nc3dStatus::overlap_not_converged;
  } else if (!quadrature_ok) {
    out.status = Nc3dStatus::quadrature_not_converged;
  }
  return out;
}

}  // namespace cavoid
