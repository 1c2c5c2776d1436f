// Monte Carlo Pc from TCA with two-body motion; see pc_monte_carlo.hpp.
#include "cavoid/conjunction/pc_monte_carlo.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "cavoid/astro/equinoctial.hpp"
#include "cavoid/astro/universal_kepler.hpp"
#include "cavoid/conjunction/collision_rate.hpp"
#include "cavoid/conjunction/encounter_duration.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/binomial_interval.hpp"

namespace cavoid {

namespace detail {
std::uint64_t block_seed(std::uint64_t seed, std::uint64_t index) {
  // splitmix64 of the seed, then of the block index mixed into it: distinct blocks get
  // decorrelated generator states for any seed.
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(seed) ^ (index * 0xd1b54a32d192ed03ULL + 0x8cb92ba72f3d8dd7ULL));
}
}  // namespace detail

namespace {

/// xoshiro256** (Blackman & Vigna 2018), state filled by splitmix64 from one 64-bit seed.
class Xoshiro256 {
 public:
  explicit Xoshiro256(std::uint64_t seed) {
    for (auto& word : s_) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform on (-1, 1) with 53 random bits.
  double symmetric_uniform() { return static_cast<double>(next() >> 11) * (2.0 / 9007199254740992.0) - 1.0; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// Standard normals by Marsaglia's polar method (exact; one log and one sqrt per pair).
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : rng_(seed) {}
  void fill(double* out, int n) {
    int i = 0;
    while (i < n) {
      double u, v, s;
      do {
        u = rng_.symmetric_uniform();
        v = rng_.symmetric_uniform();
        s = u * u + v * v;
      } while (s >= 1.0 || s == 0.0);
      const double f = std::sqrt(-2.0 * std::log(s) / s);
      out[i++] = u * f;
      if (i < n) out[i++] = v * f;
    }
  }

 private:
  Xoshiro256 rng_;
};

/// One object's sampling data: the inertial mean state and a factor F with F F^T = the
/// covariance, in Cartesian coordinates or (equinoctial) in Hall's elements (n, af, ag, chi,
/// psi, lambda_M) about their mean, in the frame `turn` maps the inertial one to.
struct ObjectSampler {
  Vector6d mean;
  Matrix6d factor;
  bool equinoctial = false;
  double mu = 0.0;
  Vector6d element_mean;
  Matrix6d turn = Matrix6d::Identity();

  /// The state for standard normals z; false if the elements drawn are not an ellipse.
  bool draw(const double* z, Vector6d& x) const {
    const Vector6d d = factor * Eigen::Map<const Vector6d>(z);
    if (!equinoctial) {
      x = mean + d;
      return true;
    }
    const Vector6d e = element_mean + d;
    if (!(e(0) > 0.0 && e(1) * e(1) + e(2) * e(2) < 1.0)) return false;
    x = turn.transpose() * cartesian_from_equinoctial<double>(e, mu);
    return x.allFinite();
  }
};

Matrix6d symmetric_factor(const Matrix6d& c) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (c + c.transpose()));
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

/// The frame turn (x, y, z) -> (y, z, x) of nc3d.cpp, applied when either orbit is within 1e-6
/// of retrograde-equatorial (1 + h_z / |h|), where Hall's prograde elements are singular (as
/// CARA's RetrogradeReorientation); identity otherwise.
Matrix6d retrograde_turn(const Conjunction& c) {
  auto measure = [](const ConjunctionObject& o) {
    const Vector3d h = o.r_m.cross(o.v_mps);
    return 1.0 + h.z() / h.norm();
  };
  if (!(measure(c.object1) < 1e-6 || measure(c.object2) < 1e-6)) return Matrix6d::Identity();
  Matrix3d m3;
  m3 << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  Matrix6d t = Matrix6d::Zero();
  t.topLeftCorner<3, 3>() = m3;
  t.bottomRightCorner<3, 3>() = m3;
  return t;
}

/// Equinoctial sampling uses the Gaussian of Nc2D and Nc3D (collision_rate.hpp's
/// equinoctial_gaussian: Hall's elements with the mean motion, in the turned frame), so that the
/// Monte Carlo checks the PDF those methods integrate, as CARA's does. (An earlier version used
/// the semi-major-axis set of astro/equinoctial_state.hpp; its Gaussian differs at second order
/// and gave 4.01e-3 +-3 % for Alfano 6 against 4.30e-3 with this one and CARA's 4.32e-3.)
ObjectSampler make_sampler(const ConjunctionObject& o, double mu, bool equinoctial, const Matrix6d& turn) {
  const Matrix3d m = rtn_to_inertial(o.r_m, o.v_mps);
  Matrix6d rot = Matrix6d::Zero();
  rot.topLeftCorner<3, 3>() = m;
  rot.bottomRightCorner<3, 3>() = m;
  const Matrix6d c_rtn = 0.5 * (o.covariance_rtn + o.covariance_rtn.transpose());
  const Matrix6d c = rot * c_rtn * rot.transpose();
  ObjectSampler s;
  s.mean << o.r_m, o.v_mps;
  s.mu = mu;
  const auto g = equinoctial ? equinoctial_gaussian(turn * s.mean, turn * c * turn.transpose(), mu)
                             : std::optional<EquinoctialGaussian>();
  s.equinoctial = g.has_value();
  if (!s.equinoctial) {
    s.factor = symmetric_factor(c);
    return s;
  }
  s.turn = turn;
  s.element_mean = g->mean;
  s.factor = symmetric_factor(g->covariance);
  return s;
}

/// Everything a worker needs, fixed per conjunction.
struct Setup {
  ObjectSampler s1, s2;
  double hbr = 0.0, mu = 0.0;
  double ta = 0.0, tb = 0.0;
  bool from_nc3d = false;  // [ta, tb] is Nc3D's integration window
  // Core window (where the straight-line test applies; has_core false: none) and the outer
  // test's nominal distance floor over window minus core, with its deviation factors.
  bool has_core = false;
  double core_a = 0.0, core_b = 0.0;
  // Outside the core: pieces of the window, each with the nominal distance floor over it and
  // the deviation factors cosh(k T), sinh(k T) / k at its far end T.
  struct OuterPiece {
    double distance, dev_c, dev_s;
  };
  std::vector<OuterPiece> outer;
  double dev_ceiling = 0.0;
  // Rejection test (pc_monte_carlo.hpp): cosh(kT) - 1, sinh(kT)/k - T, cosh(kT), sinh(kT)/k,
  // the ceiling R on |rho| and the periapsis floor; enabled only when R < 2 r_p,floor.
  bool rejection = false;
  double k = 0.0, ch = 1.0, sh = 0.0, rho_ceiling = 0.0, periapsis_floor = 0.0;
  // cosh(k T) - 1 and (sinh(k T) - k T) / k at the window's ends T = tb and T = -ta.
  double c1_end[2] = {0.0, 0.0}, s1_end[2] = {0.0, 0.0};
  // Bracketing grid of the exact step.
  int grid_intervals = 1;
};

double periapsis_radius(const Vector3d& r, const Vector3d& v, double mu) {
  const double p = r.cross(v).squaredNorm() / mu;
  const double alpha = 2.0 / r.norm() - v.squaredNorm() / mu;
  return p / (1.0 + std::sqrt(std::max(0.0, 1.0 - p * alpha)));
}

/// The relative state rho = r1 - r2 at t and the range-rate function g = rho . rhodot with its
/// derivative, from both objects' Kepler propagators.
struct RelativeEval {
  double distance, g, dg;
  bool ok;
};

RelativeEval eval_relative(UniversalKepler& k1, UniversalKepler& k2, double t, double mu) {
  Vector3d r1, v1, r2, v2;
  const bool ok1 = k1.state_at(t, r1, v1);
  const bool ok2 = k2.state_at(t, r2, v2);
  const Vector3d rho = r1 - r2, rhodot = v1 - v2;
  const double n1 = r1.norm(), n2 = r2.norm();
  const Vector3d drel = -mu * (r1 / (n1 * n1 * n1) - r2 / (n2 * n2 * n2));
  return {rho.norm(), rho.dot(rhodot), rhodot.squaredNorm() + rho.dot(drel), ok1 && ok2};
}

/// Exact closest approach in [ta, tb] of the two sampled states (pc_monte_carlo.hpp, step 3):
/// returns the smallest distance found [m]; sets `converged` false when a solve failed.
double exact_closest_approach(const Setup& s, const Vector6d& x1, const Vector6d& x2, bool& converged) {
  UniversalKepler k1(x1.head<3>(), x1.tail<3>(), s.mu), k2(x2.head<3>(), x2.tail<3>(), s.mu);
  converged = true;
  double best = std::numeric_limits<double>::infinity();
  const int n = s.grid_intervals;
  const double h = (s.tb - s.ta) / n;
  RelativeEval left = eval_relative(k1, k2, s.ta, s.mu);
  converged = converged && left.ok;
  best = std::min(best, left.distance);
  for (int i = 1; i <= n; ++i) {
    const double t_left = s.ta + (i - 1) * h, t_right = (i == n) ? s.tb : s.ta + i * h;
    const RelativeEval right = eval_relative(k1, k2, t_right, s.mu);
    converged = converged && right.ok;
    best = std::min(best, right.distance);
    if (left.g < 0.0 && right.g > 0.0) {
      // A minimum of the distance inside: safeguarded Newton on g within the bracket.
      double lo = t_left, hi = t_right;
      double t = lo - left.g * (hi - lo) / (right.g - left.g);  // secant start
      bool settled = false;
      for (int it = 0; it < 60; ++it) {
        const RelativeEval e = eval_relative(k1, k2, t, s.mu);
        converged = converged && e.ok;
        best = std::min(best, e.distance);
        if (e.g < 0.0)
          lo = t;
        else
          hi = t;
        double next = (e.dg > 0.0) ? t - e.g / e.dg : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        // 1e-9 s: at 15 km/s the distance at the minimum moves by v^2 dt^2 / (2 d) << 1 nm.
        if (std::abs(next - t) <= 1e-9 || hi - lo <= 1e-9) {
          settled = true;
          const RelativeEval f = eval_relative(k1, k2, next, s.mu);
          converged = converged && f.ok;
          best = std::min(best, f.distance);
          break;
        }
        t = next;
      }
      converged = converged && settled;
    }
    left = right;
  }
  return best;
}

/// Upper bounds of cosh(x) - 1 and sinh(x) - x for x >= 0: the series' leading terms times a
/// factor bounding the rest for x <= 0.5 (cosh x - 1 = x^2/2 (1 + x^2/12 + x^4/360 + ...) <=
/// x^2/2 (1 + x^2/11); sinh x - x = x^3/6 (1 + x^2/20 + x^4/840 + ...) <= x^3/6 (1 + x^2/19)),
/// the library functions beyond.
inline double cosh_minus_one_upper(double x) {
  const double x2 = x * x;
  return x <= 0.5 ? 0.5 * x2 * (1.0 + x2 / 11.0) : std::cosh(x) - 1.0;
}
inline double sinh_minus_x_upper(double x) {
  const double x2 = x * x;
  return x <= 0.5 ? x2 * x / 6.0 * (1.0 + x2 / 19.0) : std::sinh(x) - x;
}

/// The bound E(tau) on |rho(t) - rho0 - rhodot0 t| at |t| = tau (pc_monte_carlo.hpp).
inline double deviation_bound(const Setup& s, double rn, double vn, double tau) {
  const double x = s.k * tau;
  return rn * cosh_minus_one_upper(x) + vn * sinh_minus_x_upper(x) / s.k;
}

/// True when the straight-line test proves the trial cannot hit in [ta, tb]. With t* the time
/// and d* the distance of the line's closest approach and tau_m = |t*| + delta: on |t| <= tau_m
/// the line stays >= d*, so d* > HBR + E(tau_m) excludes a hit there; on tau_m <= |t| <= T the
/// line's distance is >= v (|t| - |t*|), and v (tau - |t*|) - HBR - E(tau) is concave in tau
/// (E is convex), so it is positive on the whole interval when it is at both ends.
inline bool cannot_hit(const Setup& s, const Vector3d& rho, const Vector3d& rhodot, double rn, double vn) {
  const double t_star = -rho.dot(rhodot) / (vn * vn);
  const double d_star = (rho + t_star * rhodot).norm();
  const double at = std::abs(t_star);
  // delta: the line needs about (HBR + E) / v to move HBR + E; twice that, from E one second out.
  const double delta = 2.0 * (s.hbr + deviation_bound(s, rn, vn, at + 1.0)) / vn + 1e-3;
  const double tau_m = at + delta;
  const double e_m = deviation_bound(s, rn, vn, tau_m);
  if (!(d_star > s.hbr + e_m)) return false;
  if (!(vn * delta > s.hbr + e_m)) return false;
  const double ends[2] = {s.core_b, -s.core_a};
  for (int e = 0; e < 2; ++e) {
    if (ends[e] <= tau_m) continue;
    if (!(vn * (ends[e] - at) > s.hbr + rn * s.c1_end[e] + vn * s.s1_end[e])) return false;
  }
  return true;
}

/// True when the trial provably cannot hit anywhere in the window: the straight-line test on
/// the core window, the nominal-distance test on the rest (pc_monte_carlo.hpp), and the
/// trial's own checks of the assumptions behind k (periapsis radii, |rho| and deviation ceilings).
inline bool rejected(const Setup& s, const Vector6d& x1, const Vector6d& x2) {
  const Vector3d rho = x1.head<3>() - x2.head<3>(), rhodot = x1.tail<3>() - x2.tail<3>();
  const double rn = rho.norm(), vn = rhodot.norm();
  if (s.has_core && !(vn > 0.0 && rn * s.ch + vn * s.sh <= s.rho_ceiling && cannot_hit(s, rho, rhodot, rn, vn)))
    return false;
  if (!s.outer.empty()) {
    const Vector6d d1 = x1 - s.s1.mean, d2 = x2 - s.s2.mean;
    const double p1 = d1.head<3>().norm(), q1 = d1.tail<3>().norm();
    const double p2 = d2.head<3>().norm(), q2 = d2.tail<3>().norm();
    for (const auto& piece : s.outer) {
      const double dev1 = p1 * piece.dev_c + q1 * piece.dev_s, dev2 = p2 * piece.dev_c + q2 * piece.dev_s;
      if (!(dev1 <= s.dev_ceiling && dev2 <= s.dev_ceiling && piece.distance > s.hbr + dev1 + dev2)) return false;
    }
  }
  return periapsis_radius(x1.head<3>(), x1.tail<3>(), s.mu) >= s.periapsis_floor &&
         periapsis_radius(x2.head<3>(), x2.tail<3>(), s.mu) >= s.periapsis_floor;
}

/// Hits among trials [begin, end) of one block (one generator per block).
struct BlockResult {
  std::uint64_t hits = 0, exact = 0, unconverged = 0;
};

BlockResult run_block(const Setup& s, std::uint64_t seed, std::uint64_t block, std::uint64_t count) {
  NormalSource normals(detail::block_seed(seed, block));
  BlockResult out;
  const double hbr = s.hbr;
  double z[12];
  for (std::uint64_t i = 0; i < count; ++i) {
    normals.fill(z, 12);
    Vector6d x1, x2;
    if (!s.s1.draw(z, x1) || !s.s2.draw(z + 6, x2)) {
      // Elements drawn beyond an ellipse: no two-body path to test; counted, not a hit.
      ++out.unconverged;
      continue;
    }
    bool need_exact = true;
    if (s.rejection) need_exact = !rejected(s, x1, x2);
    if (!need_exact) continue;
    ++out.exact;
    bool converged = true;
    const double d = exact_closest_approach(s, x1, x2, converged);
    if (!converged) ++out.unconverged;
    if (d < hbr) ++out.hits;
  }
  return out;
}

/// The nominal relative range-rate g(t) = rho . rhodot at t.
double nominal_range_rate(const Conjunction& c, double mu, double t) {
  UniversalKepler k1(c.object1.r_m, c.object1.v_mps, mu), k2(c.object2.r_m, c.object2.v_mps, mu);
  Vector3d r1, v1, r2, v2;
  k1.state_at(t, r1, v1);
  k2.state_at(t, r2, v2);
  return (r1 - r2).dot(v1 - v2);
}

double shorter_period(const Conjunction& c, double mu) {
  const double p = std::min(orbital_period_s(c.object1.r_m, c.object1.v_mps, mu),
                            orbital_period_s(c.object2.r_m, c.object2.v_mps, mu));
  // Unbound orbits: a day bounds any encounter the two-body window could mean.
  return std::isfinite(p) ? p : 86400.0;
}

}  // namespace

namespace {

/// The nominal encounter segment [seg_a, seg_b] (the maxima of the relative distance on either
/// side of the closest approach nearest TCA, where rho . rhodot changes sign from + to - after
/// it or from - to + before it, searched in steps of P/400 within half the shorter period P)
/// and the core window (Coppola's bounds about their midpoint widened to 3x, at least 180 s,
/// within the segment; core false if empty).
void monte_carlo_windows(const Conjunction& c, double hbr_m, double mu, double& seg_a, double& seg_b, bool& core,
                         double& core_a, double& core_b) {
  const EncounterGeometry g = encounter_geometry(c);
  const EncounterTimeBounds b =
      encounter_time_bounds(g.relative_position_m, g.relative_velocity_mps, g.combined_covariance_m2, hbr_m);
  const double period = shorter_period(c, mu);
  const double step = period / 400.0, reach = 0.5 * period;
  seg_b = reach;
  seg_a = -reach;
  // The states need not be at the nominal closest approach (e.g. after a burn, whose TCA
  // moves): a maximum counts only once the search has passed the closest approach, i.e. seen
  // the separation fall towards it (rho . rhodot < 0 before it, > 0 after it).
  bool past_approach = nominal_range_rate(c, mu, 0.0) > 0.0;
  for (double t = step; t <= reach; t += step) {
    const double rate = nominal_range_rate(c, mu, t);
    if (rate > 0.0) {
      past_approach = true;
    } else if (past_approach) {
      seg_b = t;
      break;
    }
  }
  past_approach = nominal_range_rate(c, mu, 0.0) < 0.0;
  for (double t = -step; t >= -reach; t -= step) {
    const double rate = nominal_range_rate(c, mu, t);
    if (rate < 0.0) {
      past_approach = true;
    } else if (past_approach) {
      seg_a = t;
      break;
    }
  }
  core = false;
  if (std::isfinite(b.tau0_s) && std::isfinite(b.tau1_s)) {
    const double mid = 0.5 * (b.tau0_s + b.tau1_s);
    const double half = 0.5 * std::max(3.0 * (b.tau1_s - b.tau0_s), 180.0);
    core_a = std::max(seg_a, mid - half);
    core_b = std::min(seg_b, mid + half);
    core = core_a < core_b;
  }
}

/// Smallest nominal relative distance over [a, b] [m], less the most it can change between
/// grid nodes: |d|rho|/dt| <= |v1| + |v2| <= the sum of the periapsis speeds (the largest
/// speed on a conic), so node spacing dt costs at most v_max dt / 2.
double nominal_distance_floor(const Conjunction& c, double mu, double a, double b) {
  auto periapsis_speed = [mu](const Vector3d& r, const Vector3d& v) {
    const double rp = periapsis_radius(r, v, mu), alpha = 2.0 / r.norm() - v.squaredNorm() / mu;
    return std::sqrt(mu * (2.0 / rp - alpha));
  };
  const double v_max =
      periapsis_speed(c.object1.r_m, c.object1.v_mps) + periapsis_speed(c.object2.r_m, c.object2.v_mps);
  // Nodes at most 1e6 and spaced for a 1 km margin where that allows.
  const double spacing = std::max(2000.0 / v_max, (b - a) / 1e6);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / spacing)));
  const double h = (b - a) / n;
  UniversalKepler k1(c.object1.r_m, c.object1.v_mps, mu), k2(c.object2.r_m, c.object2.v_mps, mu);
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    Vector3d r1, v1, r2, v2;
    k1.state_at(a + i * h, r1, v1);
    k2.state_at(a + i * h, r2, v2);
    least = std::min(least, (r1 - r2).norm());
  }
  return least - 0.5 * v_max * h;
}

}  // namespace

namespace {

/// Nc3D's integration window [a, b] [s from TCA]; false (a, b untouched) where Nc3D did not
/// converge.
bool nc3d_integration_window(const Conjunction& c, double hbr_m, double mu, double& a, double& b) {
  Nc3dOptions o;
  o.mu_m3ps2 = mu;
  const Nc3dResult n = nc3d(c, hbr_m, o);
  if (!n.converged() || !(n.t_begin_s < n.t_end_s)) return false;
  a = n.t_begin_s;
  b = n.t_end_s;
  return true;
}

}  // namespace

void default_monte_carlo_window(const Conjunction& c, double hbr_m, double mu, double& start_s, double& end_s) {
  bool core = false;
  double core_a = 0.0, core_b = 0.0;
  monte_carlo_windows(c, hbr_m, mu, start_s, end_s, core, core_a, core_b);
  nc3d_integration_window(c, hbr_m, mu, start_s, end_s);
}

namespace {

/// The preconditions of pc_monte_carlo (see its header).
void check_monte_carlo_inputs(const Conjunction& c, double hbr_m, const PcMonteCarloOptions& options) {
  detail::require_positive("hard-body radius [m]", hbr_m);
  detail::require_positive("Monte Carlo relative_accuracy", options.relative_accuracy);
  detail::require_positive("gravitational parameter [m^3/s^2]", options.mu_m3ps2);
  detail::require_positive("Monte Carlo bracket_step_s", options.bracket_step_s);
  if (options.max_trials == 0) detail::throw_invalid("Monte Carlo max_trials", 0.0, "must be > 0");
  if (options.block_trials == 0) detail::throw_invalid("Monte Carlo block_trials", 0.0, "must be > 0");
  if (options.blocks_per_round == 0) detail::throw_invalid("Monte Carlo blocks_per_round", 0.0, "must be > 0");
  if (options.window_start_s.has_value() != options.window_end_s.has_value())
    throw invalid_argument("Monte Carlo window: give both window_start_s and window_end_s, or neither");
  (void)encounter_geometry(c);  // validates both objects' states and covariances
}

/// The samplers, the window [ta, tb] (options', else the encounter segment), the core
/// window within it, and the grid of the window.
Setup window_setup(const Conjunction& c, double hbr_m, const PcMonteCarloOptions& options) {
  Setup s;
  s.hbr = hbr_m;
  s.mu = options.mu_m3ps2;
  const Matrix6d turn = retrograde_turn(c);
  s.s1 = make_sampler(c.object1, s.mu, options.sample_equinoctial, turn);
  s.s2 = make_sampler(c.object2, s.mu, options.sample_equinoctial, turn);
  double seg_a = 0.0, seg_b = 0.0;
  monte_carlo_windows(c, hbr_m, s.mu, seg_a, seg_b, s.has_core, s.core_a, s.core_b);
  if (options.window_start_s) {
    detail::require_finite("Monte Carlo window_start_s", *options.window_start_s);
    detail::require_finite("Monte Carlo window_end_s", *options.window_end_s);
    s.ta = *options.window_start_s;
    s.tb = *options.window_end_s;
    if (!(s.ta < s.tb)) detail::throw_invalid("Monte Carlo window_end_s", s.tb, "must be > window_start_s");
  } else {
    s.ta = seg_a;
    s.tb = seg_b;
    if (options.nc3d_window) s.from_nc3d = nc3d_integration_window(c, hbr_m, s.mu, s.ta, s.tb);
  }
  if (s.has_core) {
    s.core_a = std::max(s.core_a, s.ta);
    s.core_b = std::min(s.core_b, s.tb);
    s.has_core = s.core_a < s.core_b;
  }
  const double period = shorter_period(c, s.mu);
  const double h = std::min(options.bracket_step_s, period / 32.0);
  s.grid_intervals = std::max(1, static_cast<int>(std::ceil((s.tb - s.ta) / h)));
  return s;
}

/// Outside the core: each object within |delta0| cosh(k T) + |deltadot0| sinh(k T) / k of
/// its nominal path up to |t| = T (the same comparison argument applied to r_i - r_i,nom),
/// checked on pieces whose far ends double in |t| from the core's edge. from, to: the same
/// sign; |from| < |to|.
void add_outer_pieces(Setup& s, const Conjunction& c, double from, double to) {
  double near = from;
  while (std::abs(near) < std::abs(to)) {
    double far = std::abs(near) < 1.0 ? (to > 0 ? 1.0 : -1.0) : 2.0 * near;
    if (std::abs(far) > std::abs(to)) far = to;
    const double tf = std::abs(far);
    s.outer.push_back({nominal_distance_floor(c, s.mu, std::min(near, far), std::max(near, far)), std::cosh(s.k * tf),
                       std::sinh(s.k * tf) / s.k});
    near = far;
  }
}

/// Rejection constants (pc_monte_carlo.hpp): the periapsis floor 5 % below the lower of the
/// nominal periapses (a trial below it is decided exactly); the ceiling R on |rho| over the
/// core window from the nominal relative state with a 2x + 100 km margin; the ceiling on
/// each object's deviation from its nominal path (1000 km); k from the chord bound for the
/// longer of the two chords.
void set_rejection_constants(Setup& s, const Conjunction& c, const PcMonteCarloOptions& options) {
  const double t_core = s.has_core ? std::max(std::abs(s.core_a), std::abs(s.core_b)) : 0.0;
  const double rp = std::min(periapsis_radius(c.object1.r_m, c.object1.v_mps, s.mu),
                             periapsis_radius(c.object2.r_m, c.object2.v_mps, s.mu));
  s.periapsis_floor = 0.95 * rp;
  const double rho0 = (c.object1.r_m - c.object2.r_m).norm(), rhodot0 = (c.object1.v_mps - c.object2.v_mps).norm();
  const double k0 = std::sqrt(2.0 * s.mu / std::pow(s.periapsis_floor, 3));
  const double u0 = rho0 * std::cosh(k0 * t_core) + rhodot0 * std::sinh(k0 * t_core) / k0;
  s.rho_ceiling = s.has_core ? 2.0 * u0 + 1e5 : 0.0;
  s.dev_ceiling = 1e6;
  const double longest = std::max(s.rho_ceiling, s.dev_ceiling);
  const double chord = s.periapsis_floor * s.periapsis_floor - 0.25 * longest * longest;
  if (!(chord > 0.0 && std::isfinite(chord))) return;
  const double r_seg = std::sqrt(chord);
  s.k = std::sqrt(2.0 * s.mu / (r_seg * r_seg * r_seg));
  const double kt = s.k * t_core;
  s.ch = std::cosh(kt);
  s.sh = std::sinh(kt) / s.k;
  const double ends[2] = {s.core_b, -s.core_a};
  for (int e = 0; e < 2; ++e) {
    const double x = s.k * std::max(0.0, ends[e]);
    s.c1_end[e] = cosh_minus_one_upper(x);
    s.s1_end[e] = sinh_minus_x_upper(x) / s.k;
  }
  const double in_a = s.has_core ? s.core_a : 0.0, in_b = s.has_core ? s.core_b : 0.0;
  if (in_b < s.tb) add_outer_pieces(s, c, std::max(in_b, 0.0), s.tb);
  if (s.ta < in_a) add_outer_pieces(s, c, std::min(in_a, 0.0), s.ta);
  bool finite = true;
  for (const auto& piece : s.outer) finite = finite && std::isfinite(piece.dev_c) && std::isfinite(piece.dev_s);
  s.rejection = std::isfinite(s.ch) && std::isfinite(s.sh) && finite && options.rejection_test;
}

/// Blocks [first_block, end_block) run on `threads` threads (each block's trials from its
/// own stream of the seed, so the result does not depend on the threads).
std::vector<BlockResult> run_blocks(const Setup& s, const PcMonteCarloOptions& options, std::uint64_t first_block,
                                    std::uint64_t end_block, unsigned threads) {
  std::vector<BlockResult> blocks(static_cast<std::size_t>(end_block - first_block));
  std::atomic<std::uint64_t> cursor{first_block};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&]() {
    try {
      for (std::uint64_t j; (j = cursor.fetch_add(1)) < end_block;) {
        const std::uint64_t first = j * options.block_trials;
        const std::uint64_t count = std::min(options.block_trials, options.max_trials - first);
        blocks[static_cast<std::size_t>(j - first_block)] = run_block(s, options.seed, j, count);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      failure = std::current_exception();
    }
  };
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  return blocks;
}

}  // namespace

PcMonteCarloResult pc_monte_carlo(const Conjunction& c, double hbr_m, const PcMonteCarloOptions& options) {
  check_monte_carlo_inputs(c, hbr_m, options);
  Setup s = window_setup(c, hbr_m, options);
  set_rejection_constants(s, c, options);

  unsigned threads = options.threads != 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  PcMonteCarloResult result;
  result.window_start_s = s.ta;
  result.window_end_s = s.tb;
  result.window_from_nc3d = s.from_nc3d;
  const std::uint64_t blocks_in_run = (options.max_trials + options.block_trials - 1) / options.block_trials;
  // A part of the run (block_count > 0): its blocks in one round, no stopping rule.
  const bool part = options.block_count > 0;
  if (part && options.first_block >= blocks_in_run)
    detail::throw_invalid("Monte Carlo first_block", static_cast<double>(options.first_block),
                          "must be below the run's " + std::to_string(blocks_in_run) + " blocks");
  const std::uint64_t total_blocks =
      part ? std::min(blocks_in_run, options.first_block + std::min(options.block_count, blocks_in_run))
           : blocks_in_run;
  threads =
      static_cast<unsigned>(std::min<std::uint64_t>(threads, part ? options.block_count : options.blocks_per_round));
  result.threads = threads;
  std::uint64_t next_block = part ? options.first_block : 0, round_blocks = 1;
  while (next_block < total_blocks) {
    // Rounds of 1, 2, 4, ... blocks up to blocks_per_round: a high Pc stops after few trials.
    const std::uint64_t round_end =
        part ? total_blocks : std::min<std::uint64_t>(total_blocks, next_block + round_blocks);
    round_blocks = std::min<std::uint64_t>(2 * round_blocks, options.blocks_per_round);
    for (const BlockResult& b : run_blocks(s, options, next_block, round_end, threads)) {
      result.hits += b.hits;
      result.exact_trials += b.exact;
      result.unconverged_trials += b.unconverged;
    }
    if (part) {
      result.trials =
          std::min(options.max_trials, round_end * options.block_trials) - options.first_block * options.block_trials;
      break;
    }
    result.trials = std::min(options.max_trials, round_end * options.block_trials);
    next_block = round_end;
    if (result.hits > 0) {
      const BinomialInterval ci = clopper_pearson_interval(result.hits, result.trials);
      if (0.5 * (ci.upper - ci.lower) <= options.relative_accuracy * ci.estimate) {
        result.accuracy_reached = true;
        break;
      }
    }
  }
  const BinomialInterval ci = clopper_pearson_interval(result.hits, result.trials);
  result.pc = ci.estimate;
  result.lower95 = ci.lower;
  result.upper95 = ci.upper;
  return result;
}

}  // namespace cavoid
