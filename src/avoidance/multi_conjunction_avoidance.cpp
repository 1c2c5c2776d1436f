// One burn avoiding several conjunctions of the same object; see multi_conjunction_avoidance.hpp.
// GCC 12 at -O3 flags the singular values of Eigen's fixed-size JacobiSVD as maybe used
// uninitialised (JacobiSVD::compute leaves them unset on its early exit for non-finite input;
// the miss maps here are finite). The warning is emitted inside Eigen's headers, so it is
// silenced for this file, before they are included.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"
#include "cavoid/numerics/roots.hpp"

namespace cavoid {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

Vector2d unit(double alpha) { return Vector2d(std::cos(alpha), std::sin(alpha)); }

/// A conjunction's map from dv to its miss vector at one burn time, with its SVD.
struct BurnMap {
  Matrix23d a;
  Vector2d s;
  Eigen::Matrix2d u;
  Eigen::Matrix3d v;
  bool moves = false;  // s(0) > 0
  bool rank1 = false;
};

BurnMap burn_map(const AvoidanceProblem& p, double t) {
  BurnMap m;
  m.a = p.miss_from_impulse(t);
  const Eigen::JacobiSVD<Matrix23d> svd(m.a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  m.s = svd.singularValues();
  m.u = svd.matrixU();
  m.v = svd.matrixV();
  m.moves = m.s(0) > 0.0;
  m.rank1 = m.s(1) <= 1e-10 * m.s(0);
  return m;
}

}  // namespace

double MultiAvoidanceBurn::pc_before_max() const {
  double r = 0.0;
  for (const auto& c : conjunctions) {
    if (std::isnan(c.pc_before)) return c.pc_before;  // one not known: the largest is not known
    r = std::max(r, c.pc_before);
  }
  return r;
}
double MultiAvoidanceBurn::pc_after_max() const {
  double r = 0.0;
  for (const auto& c : conjunctions) r = std::max(r, c.pc_after);
  return r;
}
double MultiAvoidanceBurn::miss_before_min_m() const {
  double r = inf;
  for (const auto& c : conjunctions) r = std::min(r, c.miss_before_m.norm());
  return r;
}
double MultiAvoidanceBurn::miss_after_min_m() const {
  double r = inf;
  for (const auto& c : conjunctions) r = std::min(r, c.miss_after_m.norm());
  return r;
}

/// Per-conjunction data fixed at construction: the boundary of S_i on a grid of whitened
/// angles, and the single-conjunction planner of the lower bound.
struct MultiConjunctionPlanner::Impl {
  struct Conj {
    const AvoidanceProblem* p = nullptr;
    bool by_pc = true;
    bool empty = false;  // S_i empty: Pc can never exceed the threshold
    Eigen::Matrix2d l, l_inv;
    double margin = 0.0;            // the problem's boundary margin
    std::vector<double> rho;        // over [0, pi), K angles (the problem's AvoidanceBoundary)
    std::vector<Vector2d> polygon;  // whitened boundary points over [0, 2 pi)
    double rho_max = 0.0;
    // Upper bound on ln Pc at whitened distance d from 0 (see covered_interval).
    double log_area_term = 0.0, hbr_whitened = 0.0;
    std::unique_ptr<ExactAvoidancePlanner> single;
  };
  std::vector<Conj> conj;
  MultiAvoidanceOptions opt;

  /// v_i + margin: > 0 where the conjunction is violated (C_i / S_i).
  double phi(const Conj& c, const Vector2d& m, Vector2d* grad) const { return c.p->violation(m, grad) + c.margin; }

  /// A converged root x of f (f > 0 inside S) moved outward (direction `dir`) by a few ulps
  /// at a time until f(x) <= 0, so the point is feasible despite rounding.
  template <class FD>
  static double to_feasible_side(FD&& fd, double x, double dir) {
    for (int k = 0; k < 60 && fd(x).first > 0.0; ++k)
      x += dir * 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(x), 1e-300) * (1 << (k / 6));
    return x;
  }

  /// Whitened radius of the boundary of S at angle alpha (v = -margin); NaN on failure: the
  /// problem's AvoidanceBoundary, the one boundary root find.
  static double rho_exact(const Conj& c, double alpha, double guess) {
    return c.p->boundary().radius(*c.p, alpha, guess);
  }

  static double rho_guess(const Conj& c, double alpha) { return c.p->boundary().radius_guess(alpha); }

  enum class Polygon { done, exact };

  /// Newton from `z` towards the root of the concave phi on the side where phi' has sign
  /// `side` (+1: phi increasing, the left end; -1: the right end). From a point inside, the
  /// first step overshoots to the outside (the tangent lies above a concave function) and
  /// later steps approach the root monotonically from outside, so every iterate after the
  /// first is feasible. Returns NaN if the slope has the wrong sign or it does not settle.
  template <class FD>
  static double newton_end(FD&& fd, double z, double side) {
    for (int k = 0; k < 30; ++k) {
      const auto [f, g] = fd(z);
      if (!std::isfinite(f) || !(g * side > 0.0)) return nan_value;
      const double next = z - f / g;
      if (k > 0 && f <= 0.0 && std::abs(next - z) <= 1e-14 * std::max(1.0, std::abs(z))) return z;
      z = next;
    }
    return nan_value;
  }

  /// Interval of the line qw + zeta dw (whitened) in S from the boundary polygon (inscribed:
  /// its chord is inside S) polished by newton_end; `exact` when the line passes near the
  /// polygon without crossing it, or a polish fails (the caller then runs the exact search).
  template <class FD>
  Polygon polygon_interval(const Conj& c, const Vector2d& qw, const Vector2d& dw, FD&& fd, double& lo,
                           double& hi) const {
    const std::size_t n = c.polygon.size();
    if (n == 0) return Polygon::exact;
    const Vector2d normal = Vector2d(-dw(1), dw(0)).normalized();
    const double offset = normal.dot(qw);
    const double dw2 = dw.squaredNorm();
    double zs[2];
    int found = 0;
    double closest = inf;
    double s_prev = normal.dot(c.polygon[n - 1]) - offset;
    for (std::size_t k = 0; k < n; ++k) {
      const double s_k = normal.dot(c.polygon[k]) - offset;
      closest = std::min(closest, std::abs(s_k));
      if ((s_prev < 0.0) != (s_k < 0.0) && found < 2) {
        const Vector2d& a = c.polygon[(k + n - 1) % n];
        const double t = s_prev / (s_prev - s_k);
        const Vector2d x = a + t * (c.polygon[k] - a);
        zs[found++] = (x - qw).dot(dw) / dw2;
      }
      s_prev = s_k;
    }
    if (found < 2) {
      // Missing the polygon by more than 5 % of its largest radius: taken as missing S. A
      // heuristic, not a bound: S is convex and its boundary lies beyond the chords by their
      // sagitta, about rho (pi / K)^2 / 8 = 1.3e-4 rho for K = 96 on a circle; 5 % leaves a
      // factor ~400 for curvature. Nearer lines get the exact search.
      if (closest > 0.05 * c.rho_max) {
        lo = hi = 0.0;  // empty
        return Polygon::done;
      }
      return Polygon::exact;
    }
    const double za = std::min(zs[0], zs[1]), zb = std::max(zs[0], zs[1]);
    const double end_lo = newton_end(fd, za, 1.0), end_hi = newton_end(fd, zb, -1.0);
    if (!std::isfinite(end_lo) || !std::isfinite(end_hi)) return Polygon::exact;
    lo = end_lo, hi = end_hi;
    return Polygon::done;
  }

  /// The open interval of zeta where q + zeta d is in S_j, as its two ends on the feasible
  /// side (v_j <= -margin there). Returns false when the line misses S_j. Ends are +-inf when
  /// the whole line is inside (d = 0 and q inside).
  bool covered_interval(const Conj& c, const Vector2d& q, const Vector2d& d, double& lo, double& hi) const {
    if (c.empty) return false;
    const double d2 = d.squaredNorm();
    const double scale = std::max(q.norm(), 1.0);
    if (!(d2 > 1e-28 * scale * scale)) {
      if (phi(c, q, nullptr) > 0.0) {
        lo = -inf, hi = inf;
        return true;
      }
      return false;
    }
    if (!c.by_pc) return disk_interval(c, q, d, d2, lo, hi);
    const Vector2d qw = c.l_inv * q, dw = c.l_inv * d;
    const double dw2 = dw.squaredNorm();
    const double zc = -qw.dot(dw) / dw2;
    if (pc_rejected(c, qw, dw, zc)) return false;
    auto fd = [&](double z) {
      Vector2d g;
      const double f = phi(c, q + z * d, &g);
      return std::pair<double, double>(f, g.dot(d));
    };
    const double h = 1.0 / std::sqrt(dw2);  // one whitened sigma along the line
    if (polygon_interval(c, qw, dw, fd, lo, hi) == Polygon::done) return lo < hi;
    double zmax = zc;
    if (!line_peak(fd, zc, h, zmax)) return false;
    const double fmax = fd(zmax).first;
    if (!(fmax > 0.0)) return false;
    interval_ends(fd, zmax, h, lo, hi);
    return true;
  }

  /// covered_interval for a miss-distance requirement: the line through the disk of radius
  /// min_miss e^margin, in closed form.
  static bool disk_interval(const Conj& c, const Vector2d& q, const Vector2d& d, double d2, double& lo, double& hi) {
    const double r = c.p->requirement().min_miss_m * std::exp(c.margin);
    const double zc = -q.dot(d) / d2;
    const double dist2 = (q + zc * d).squaredNorm();
    if (!(dist2 < r * r)) return false;
    const double half = std::sqrt((r * r - dist2) / d2);
    // Widen by a few ulps so the ends are outside the disk after rounding.
    const double pad = 8.0 * std::numeric_limits<double>::epsilon() * (std::abs(zc) + half);
    lo = zc - half - pad, hi = zc + half + pad;
    return true;
  }

  /// Rejection: Pc(m) <= (disk area) x (largest density on the disk), and in whitened
  /// coordinates the disk lies within hbr / sigma_min of m, so
  /// ln Pc <= ln(R^2 / (2 sigma_x sigma_y)) - max(0, |w| - R / sigma_min)^2 / 2.
  /// True when that bound shows the whitened line qw + zeta dw misses S_j.
  static bool pc_rejected(const Conj& c, const Vector2d& qw, const Vector2d& dw, double zc) {
    const double dist_w = (qw + zc * dw).norm();
    const double gap = std::max(0.0, dist_w - c.hbr_whitened);
    const double log_max_pc = std::min(0.0, c.log_area_term) - 0.5 * gap * gap;
    return log_max_pc - std::log(c.p->requirement().max_pc) + c.margin <= 0.0;
  }

  /// phi is concave along the line (ln Pc is concave): its maximum is where phi' = 0, found
  /// from zc (bracket by doubling steps of h, then Illinois), into zmax. False if phi(zc) is
  /// not finite.
  template <class FD>
  static bool line_peak(FD&& fd, double zc, double h, double& zmax) {
    const auto [f0, g0] = fd(zc);
    if (!std::isfinite(f0)) return false;
    if (g0 != 0.0) {
      const double dir = g0 > 0.0 ? 1.0 : -1.0;
      double a = zc, step = h, b = zc + dir * h, gb = fd(b).second;
      for (int k = 0; k < 80 && gb * g0 > 0.0; ++k) a = b, step *= 2.0, b = zc + dir * step, gb = fd(b).second;
      RootTolerance tol;
      tol.relative_x = 0.0;
      tol.absolute_x = 1e-6 * h;  // only an interior point of the interval is needed
      const RootResult r = illinois([&](double z) { return fd(z).second; }, a, g0, b, gb, tol);
      zmax = r.x;
    }
    return true;
  }

  /// The two ends of the interval around the peak zmax (phi(zmax) > 0): bracket by doubling
  /// steps of h, safeguarded Newton to 1e-14, then moved to the feasible side.
  template <class FD>
  static void interval_ends(FD&& fd, double zmax, double h, double& lo, double& hi) {
    RootTolerance tol;
    tol.relative_x = 1e-14;
    tol.absolute_x = 1e-14 * h;
    for (double dir : {1.0, -1.0}) {
      double inner = zmax, step = h, outer = zmax + dir * h;
      for (int k = 0; k < 200 && fd(outer).first > 0.0; ++k) inner = outer, step *= 2.0, outer = zmax + dir * step;
      const RootResult r = safeguarded_newton(fd, inner, outer, 0.5 * (inner + outer), tol);
      if (r.status != RootStatus::converged) {
        // Fall back to the outer end (feasible), a slightly pessimistic interval.
        (dir > 0 ? hi : lo) = outer;
        continue;
      }
      (dir > 0 ? hi : lo) = to_feasible_side(fd, r.x, dir);
    }
  }

  /// A point of the boundary of C_i of each conjunction: the several-conjunction candidates
  /// of one burn time (see the file comment), on lines outside every other C_j.
  struct Candidate {
    double f;
    std::size_t i;
    int plane;  // -1: rank-2 boundary angle; 0/1: rank-1 boundary plane
    double param, h;
  };

  /// The search at one burn time: the conjunctions' miss maps and outcomes.
  struct Search {
    const Impl& im;
    const std::vector<BurnMap>& maps;
    std::vector<MultiConjunctionOutcome>& outcomes;
    std::size_t count;
    int refinements;
    int lines = 0;

    /// The largest v_j after dv, filling the outcomes' after-burn fields.
    double evaluate(const Vector3d& dv) {
      double worst = -inf;
      for (std::size_t j = 0; j < count; ++j) {
        auto& o = outcomes[j];
        const AvoidanceProblem& p = *im.conj[j].p;
        o.miss_after_m = o.miss_before_m + maps[j].a * dv;
        const Pc2dResult pc = p.pc(o.miss_after_m);
        o.pc_after = pc.pc;
        o.log_pc_after = pc.log_pc;
        o.violation_after = p.violation(o.miss_after_m);
        worst = std::max(worst, o.violation_after);
      }
      return worst;
    }
    bool feasible(const Vector3d& dv) const {
      for (std::size_t j = 0; j < count; ++j)
        if (!(im.conj[j].p->violation(outcomes[j].miss_before_m + maps[j].a * dv) <= 0.0)) return false;
      return true;
    }
    /// |dv|^2 of the best point on the line base + zeta dir (dir unit, base orthogonal to it)
    /// outside every C_j, j != i; zeta_out receives zeta. inf if the line is covered.
    double best_on_line(std::size_t i, const Vector3d& base, const Vector3d& dir, double& zeta_out) {
      ++lines;
      double los[8], his[8];
      std::vector<double> lo_v, hi_v;
      double* lo = los;
      double* hi = his;
      if (count > 9) {
        lo_v.resize(count), hi_v.resize(count);
        lo = lo_v.data(), hi = hi_v.data();
      }
      int k = 0;
      for (std::size_t j = 0; j < count; ++j) {
        if (j == i) continue;
        const Vector2d q = outcomes[j].miss_before_m + maps[j].a * base;
        const Vector2d d = maps[j].a * dir;
        if (im.covered_interval(im.conj[j], q, d, lo[k], hi[k])) ++k;
      }
      auto uncovered = [&](double z) {
        for (int m = 0; m < k; ++m)
          if (lo[m] < z && z < hi[m]) return false;
        return true;
      };
      double zeta = uncovered(0.0) ? 0.0 : inf;
      for (int m = 0; m < k; ++m)
        for (double z : {lo[m], hi[m]})
          if (std::isfinite(z) && std::abs(z) < std::abs(zeta) && uncovered(z)) zeta = z;
      zeta_out = zeta;
      return std::isfinite(zeta) ? base.squaredNorm() + zeta * zeta : inf;
    }
    /// A point of the boundary of C_i as a line: rank-2 angle alpha (exact rho), or rank-1
    /// plane `plane` and direction theta.
    bool line_of(std::size_t i, int plane, double param, double rho_hint, Vector3d& base, Vector3d& dir,
                 bool exact) const {
      const Conj& c = im.conj[i];
      const BurnMap& mp = maps[i];
      const Vector2d m0 = outcomes[i].miss_before_m;
      if (plane < 0) {
        const double rho = exact ? im.rho_exact(c, param, rho_hint) : rho_hint;
        if (!std::isfinite(rho)) return false;
        const Vector2d b = c.l * (rho * unit(param));
        const Vector2d z = mp.s.cwiseInverse().asDiagonal() * (mp.u.transpose() * (b - m0));
        base = mp.v.leftCols<2>() * z;
        dir = mp.v.col(2);
        return true;
      }
      // Rank 1: plane end x (passed as rho_hint) along V col 0; lines through it.
      base = mp.v.col(0) * (rho_hint / mp.s(0));
      dir = std::cos(param) * mp.v.col(1) + std::sin(param) * mp.v.col(2);
      return true;
    }
    /// The grid over the boundary of every C_i: its local minima, the candidates.
    std::vector<Candidate> boundary_candidates() {
      std::vector<Candidate> candidates;
      std::vector<double> f;
      for (std::size_t i = 0; i < count; ++i) {
        const Conj& c = im.conj[i];
        const BurnMap& mp = maps[i];
        if (c.empty || !mp.moves) continue;
        const int n = static_cast<int>(c.rho.size());
        if (!mp.rank1) {
          const int total = 2 * n;
          const double h = constants::pi / n;
          f.assign(total, inf);
          for (int j = 0; j < total; ++j) {
            Vector3d base, dir;
            double zeta = 0.0;
            if (line_of(i, -1, h * j, c.rho[j % n], base, dir, false)) f[j] = best_on_line(i, base, dir, zeta);
          }
          for (int j = 0; j < total; ++j)
            if (std::isfinite(f[j]) && f[j] <= f[(j + total - 1) % total] && f[j] <= f[(j + 1) % total])
              candidates.push_back({f[j], i, -1, h * j, h});
        } else {
          double x_lo = 0.0, x_hi = 0.0;
          if (!im.covered_interval(c, outcomes[i].miss_before_m, mp.u.col(0), x_lo, x_hi)) continue;
          const double h = constants::pi / n;
          int plane = 0;
          for (double x : {x_lo, x_hi}) {
            if (std::isfinite(x)) {
              f.assign(n, inf);
              for (int j = 0; j < n; ++j) {
                Vector3d base, dir;
                double zeta = 0.0;
                line_of(i, plane, h * j, x, base, dir, false);
                f[j] = best_on_line(i, base, dir, zeta);
              }
              for (int j = 0; j < n; ++j)
                if (std::isfinite(f[j]) && f[j] <= f[(j + n - 1) % n] && f[j] <= f[(j + 1) % n])
                  candidates.push_back({f[j], i, plane, h * j, h});
            }
            ++plane;
          }
        }
      }
      return candidates;
    }
    /// The candidates refined (the best `refinements` by golden section) into the best
    /// feasible burn, starting from `best` (|dv|) and best_dv.
    void refine(std::vector<Candidate>& candidates, double& best, Vector3d& best_dv) {
      std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.f < b.f; });
      const std::size_t refine = std::min(candidates.size(), static_cast<std::size_t>(refinements));
      for (std::size_t r = 0; r < candidates.size(); ++r) {
        const Candidate& cd = candidates[r];
        std::size_t i = cd.i;
        double x_end = 0.0;
        if (cd.plane >= 0) {
          double x_lo = 0.0, x_hi = 0.0;
          im.covered_interval(im.conj[i], outcomes[i].miss_before_m, maps[i].u.col(0), x_lo, x_hi);
          x_end = cd.plane == 0 ? x_lo : x_hi;
        }
        auto point_at = [&](double param, Vector3d& dv) {
          Vector3d base, dir;
          const double hint = cd.plane < 0 ? im.rho_guess(im.conj[i], param) : x_end;
          if (!line_of(i, cd.plane, param, hint, base, dir, cd.plane < 0)) return inf;
          double zeta = 0.0;
          const double val = best_on_line(i, base, dir, zeta);
          if (std::isfinite(val)) dv = base + zeta * dir;
          return val;
        };
        // Points to try: the grid point, or the golden-section minimum of f_i over the two grid
        // cells around it and, because f_i need not be unimodal there (another conjunction can
        // cover part of the cell), that of |dv_p|^2 alone (where no other conjunction binds).
        double params[2] = {cd.param, nan_value};
        if (r < refine) {
          MinimiseTolerance tol;
          tol.relative_x = 0.0;
          tol.absolute_x = 1e-8 * cd.h;
          Vector3d scratch;
          const MinimiseResult m = golden_section_minimise(
              [&](double a) {
                const double val = point_at(a, scratch);
                return std::isfinite(val) ? val : 1e300;
              },
              cd.param - cd.h, cd.param + cd.h, tol);
          if (m.f < cd.f) params[0] = m.x;
          if (cd.plane < 0) {
            const MinimiseResult mc = golden_section_minimise(
                [&](double a) {
                  Vector3d base, dir;
                  if (!line_of(i, -1, a, im.rho_guess(im.conj[i], a), base, dir, true)) return 1e300;
                  return base.squaredNorm();
                },
                cd.param - cd.h, cd.param + cd.h, tol);
            params[1] = mc.x;
          }
        } else if (cd.f >= best * best) {
          break;  // sorted: no later grid point beats the best
        }
        for (double param : params) {
          if (!std::isfinite(param)) continue;
          Vector3d dv;
          const double val = point_at(param, dv);
          if (std::isfinite(val) && std::sqrt(val) < best && feasible(dv)) best = std::sqrt(val), best_dv = dv;
        }
      }
    }
  };

  /// The single-conjunction minima at one burn time: their largest norm is a lower bound on
  /// the several-conjunction minimum (certified when every one is ok), and the shortest of
  /// them that meets every requirement is a first candidate (with lower_bound_shortcut).
  struct LowerBound {
    double lower = 0.0;
    bool certified = true;
    double best = inf;
    Vector3d best_dv = Vector3d::Zero();
  };
  static bool start_burn(const MultiConjunctionPlanner& pl, double t0, MultiAvoidanceBurn& burn,
                         std::vector<BurnMap>& maps);
  static LowerBound lower_bound(const MultiConjunctionPlanner& pl, double t0, const Search& search);
  static bool refuse_beyond_escape(const MultiConjunctionPlanner& pl, MultiAvoidanceBurn& burn, Search& search);
};

namespace {

std::vector<std::shared_ptr<const AvoidanceProblem>> shared_copies(
    const std::vector<const AvoidanceProblem*>& problems) {
  std::vector<std::shared_ptr<const AvoidanceProblem>> out;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (!problems[i]) throw invalid_argument("several-conjunction plan: problem " + std::to_string(i) + " is null");
    out.push_back(std::make_shared<const AvoidanceProblem>(*problems[i]));
  }
  return out;
}

std::vector<std::shared_ptr<const AvoidanceProblem>> shared_values(std::vector<AvoidanceProblem> problems) {
  std::vector<std::shared_ptr<const AvoidanceProblem>> out;
  for (auto& p : problems) out.push_back(std::make_shared<const AvoidanceProblem>(std::move(p)));
  return out;
}

}  // namespace

MultiConjunctionPlanner::MultiConjunctionPlanner(std::vector<const AvoidanceProblem*> problems,
                                                 std::vector<double> tca_offsets_s,
                                                 const MultiAvoidanceOptions& options)
    : MultiConjunctionPlanner(Shared{}, shared_copies(problems), std::move(tca_offsets_s), options) {}

MultiConjunctionPlanner MultiConjunctionPlanner::shared(std::vector<std::shared_ptr<const AvoidanceProblem>> problems,
                                                        std::vector<double> tca_offsets_s,
                                                        const MultiAvoidanceOptions& options) {
  return MultiConjunctionPlanner(Shared{}, std::move(problems), std::move(tca_offsets_s), options);
}

MultiConjunctionPlanner MultiConjunctionPlanner::of(std::vector<AvoidanceProblem> problems,
                                                    std::vector<double> tca_offsets_s,
                                                    const MultiAvoidanceOptions& options) {
  return MultiConjunctionPlanner(Shared{}, shared_values(std::move(problems)), std::move(tca_offsets_s), options);
}

MultiConjunctionPlanner::MultiConjunctionPlanner(MultiConjunctionPlanner&&) noexcept = default;
MultiConjunctionPlanner& MultiConjunctionPlanner::operator=(MultiConjunctionPlanner&&) noexcept = default;

MultiConjunctionPlanner::MultiConjunctionPlanner(Shared, std::vector<std::shared_ptr<const AvoidanceProblem>> problems,
                                                 std::vector<double> tca_offsets_s,
                                                 const MultiAvoidanceOptions& options)
    : problems_(std::move(problems)), offsets_(std::move(tca_offsets_s)), options_(options), impl_(new Impl) {
  if (problems_.empty()) throw invalid_argument("several-conjunction plan: no conjunction given");
  if (problems_.size() != offsets_.size())
    throw invalid_argument("several-conjunction plan: " + std::to_string(problems_.size()) + " problems but " +
                           std::to_string(offsets_.size()) + " TCA offsets");
  if (options.refinements < 0) detail::throw_invalid("refinements", options.refinements, "must be >= 0");
  detail::require_non_negative("certificate_gap", options.certificate_gap);
  detail::require_positive("active_tolerance", options.active_tolerance);
  detail::require_positive("kkt_tolerance", options.kkt_tolerance);
  double first = inf;
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    if (!problems_[i]) throw invalid_argument("several-conjunction plan: problem " + std::to_string(i) + " is null");
    if (!std::isfinite(offsets_[i]) || offsets_[i] < 0.0)
      detail::throw_invalid(("TCA offset of conjunction " + std::to_string(i + 1) + " [s]").c_str(), offsets_[i],
                            "must be finite and >= 0 (TCA minus the earliest TCA)");
    first = std::min(first, offsets_[i]);
    if (problems_[i]->manoeuvring_object() != problems_[0]->manoeuvring_object())
      throw invalid_argument("several-conjunction plan: conjunction 1 manoeuvres object " +
                             std::to_string(problems_[0]->manoeuvring_object()) + " but conjunction " +
                             std::to_string(i + 1) + " object " + std::to_string(problems_[i]->manoeuvring_object()));
  }
  if (first != 0.0)
    detail::throw_invalid("smallest TCA offset [s]", first, "must be 0 (offsets are from the earliest TCA)");
  Impl& im = *impl_;
  im.opt = options;
  for (const auto& shared : problems_) {
    const AvoidanceProblem* p = shared.get();
    const AvoidanceBoundary& boundary = p->boundary();
    Impl::Conj c;
    c.p = p;
    c.by_pc = p->requirement().kind == AvoidanceRequirement::Kind::max_pc;
    c.margin = boundary.margin();
    c.l = boundary.whitening();
    c.l_inv = c.l.inverse();
    if (c.by_pc) {
      const Vector2d sig = p->pc_kernel().sigma_m();
      const double r = p->pc_kernel().hbr_m();
      c.log_area_term = std::log(r * r / (2.0 * sig(0) * sig(1)));
      c.hbr_whitened = r / sig(1);
    }
    c.empty = boundary.empty();
    if (!c.empty) {
      c.rho = boundary.radii();
      const int n = static_cast<int>(c.rho.size());
      if (boundary.complete() && c.by_pc) {
        for (int j = 0; j < 2 * n; ++j) c.polygon.push_back(c.rho[j % n] * unit(constants::pi * j / n));
        c.rho_max = *std::max_element(c.rho.begin(), c.rho.end());
      }
    }
    c.single = std::make_unique<ExactAvoidancePlanner>(shared, options.single);
    im.conj.push_back(std::move(c));
  }
}

MultiConjunctionPlanner::~MultiConjunctionPlanner() = default;

double MultiConjunctionPlanner::shortest_period_s() const {
  double r = inf;
  for (const auto& p : problems_) r = std::min(r, 2.0 * constants::pi * p->model().time_scale_s());
  return r;
}

namespace {

/// The first-order (KKT) check of a feasible several-conjunction burn and its message:
/// dv = -sum lambda_j grad_dv v_j with lambda_j >= 0 over the active conjunctions.
void certify(MultiAvoidanceBurn& burn, const std::vector<BurnMap>& maps,
             const std::vector<std::shared_ptr<const AvoidanceProblem>>& problems, const MultiAvoidanceOptions& options,
             double lower, int lines) {
  const std::size_t count = problems.size();
  const Vector3d best_dv = burn.dv_rtn_mps;
  std::ostringstream msg;
  // First-order check: dv = -sum lambda_j grad_dv v_j, lambda_j >= 0, over the active ones.
  std::vector<Vector3d> grads;
  for (std::size_t j = 0; j < count; ++j) {
    const auto& o = burn.conjunctions[j];
    if (!(o.violation_after >= -options.active_tolerance)) continue;
    Vector2d g;
    problems[j]->violation(o.miss_after_m, &g);
    grads.emplace_back(maps[j].a.transpose() * g);
  }
  double best_residual = inf;
  const std::size_t k = std::min<std::size_t>(grads.size(), 4);
  for (unsigned mask = 1; mask < (1u << k); ++mask) {
    std::vector<Vector3d> cols;
    for (std::size_t j = 0; j < k; ++j)
      if (mask & (1u << j)) cols.push_back(grads[j]);
    if (cols.size() > 3) continue;
    Eigen::Matrix<double, 3, Eigen::Dynamic> g(3, static_cast<Eigen::Index>(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j) g.col(static_cast<Eigen::Index>(j)) = cols[j];
    const Eigen::VectorXd lambda = g.colPivHouseholderQr().solve(Eigen::Vector3d(-best_dv));
    if ((lambda.array() < 0.0).any()) continue;
    best_residual = std::min(best_residual, (g * lambda + best_dv).norm() / burn.dv_norm_mps);
  }
  msg << (burn.certified_global ? "certified global minimum (attains the lower bound max_i single minimum "
                                : "best over the boundary grids (global to their resolution; lower bound ")
      << lower << " m/s); " << grads.size() << " active conjunction(s); KKT residual " << best_residual << "; " << lines
      << " lines searched";
  burn.message = msg.str();
  burn.status = AvoidanceStatus::ok;
  if (!(best_residual <= options.kkt_tolerance)) {
    burn.status = AvoidanceStatus::uncertified;
    burn.message = "first-order check failed: " + burn.message;
  }
}

}  // namespace

/// Fills the before-burn fields and the miss maps of every conjunction at burn time t0;
/// whether any conjunction needs a burn.
bool MultiConjunctionPlanner::Impl::start_burn(const MultiConjunctionPlanner& pl, double t0, MultiAvoidanceBurn& burn,
                                               std::vector<BurnMap>& maps) {
  bool any_needed = false;
  for (std::size_t i = 0; i < pl.problems_.size(); ++i) {
    const AvoidanceProblem& p = *pl.problems_[i];
    auto& o = burn.conjunctions[i];
    o.t_before_tca_s = t0 + pl.offsets_[i];
    o.miss_before_m = p.miss_before_m();
    o.pc_before = p.pc(o.miss_before_m).pc;
    maps[i] = burn_map(p, o.t_before_tca_s);
    any_needed = any_needed || p.burn_needed();
  }
  return any_needed;
}

MultiConjunctionPlanner::Impl::LowerBound MultiConjunctionPlanner::Impl::lower_bound(const MultiConjunctionPlanner& pl,
                                                                                     double t0, const Search& search) {
  LowerBound lb;
  for (std::size_t i = 0; i < pl.problems_.size(); ++i) {
    if (!pl.problems_[i]->burn_needed()) continue;
    const AvoidanceBurn b = pl.impl_->conj[i].single->plan_at(t0 + pl.offsets_[i]);
    if (b.status != AvoidanceStatus::ok) {
      lb.certified = false;
      if (b.status == AvoidanceStatus::failed) continue;
    }
    lb.lower = std::max(lb.lower, b.dv_norm_mps);
    if (pl.options_.lower_bound_shortcut && b.dv_norm_mps < lb.best && search.feasible(b.dv_rtn_mps))
      lb.best = b.dv_norm_mps, lb.best_dv = b.dv_rtn_mps;
  }
  return lb;
}

/// The same physical limit as the single-conjunction planner: below the escape margin of
/// every conjunction's reference orbit of the burning object. True (burn set to failed) when
/// the burn is at or beyond it.
bool MultiConjunctionPlanner::Impl::refuse_beyond_escape(const MultiConjunctionPlanner& pl, MultiAvoidanceBurn& burn,
                                                         Search& search) {
  double escape_margin = inf;
  for (const auto& p : pl.problems_) escape_margin = std::min(escape_margin, p->escape_margin_mps());
  if (burn.dv_norm_mps < escape_margin) return false;
  std::ostringstream why;
  why << "the burn needs dv = " << burn.dv_norm_mps << " m/s, at or beyond the escape margin " << escape_margin
      << " m/s of the orbit ((sqrt 2 - 1) n a): no burn within the model meets every requirement at this time";
  burn.status = AvoidanceStatus::failed;
  burn.message = why.str();
  burn.dv_rtn_mps = Vector3d::Zero();
  burn.dv_norm_mps = 0.0;
  burn.certified_global = false;
  search.evaluate(Vector3d::Zero());
  return true;
}

MultiAvoidanceBurn MultiConjunctionPlanner::plan_at(double t_before_first_tca_s) const {
  if (!std::isfinite(t_before_first_tca_s) || !(t_before_first_tca_s > 0.0))
    detail::throw_invalid("burn time before the earliest TCA [s]", t_before_first_tca_s,
                          "must be > 0: a burn at or after the earliest TCA would come after that conjunction");
  const Impl& im = *impl_;
  const std::size_t count = problems_.size();
  const double t0 = t_before_first_tca_s;
  MultiAvoidanceBurn burn;
  burn.t_before_tca_s = t0;
  burn.conjunctions.resize(count);
  std::vector<BurnMap> maps(count);
  const bool any_needed = Impl::start_burn(*this, t0, burn, maps);
  Impl::Search search{im, maps, burn.conjunctions, count, options_.refinements};
  if (!any_needed) {
    search.evaluate(Vector3d::Zero());
    burn.status = AvoidanceStatus::not_needed;
    burn.certified_global = true;
    burn.message = "every conjunction already meets the requirement";
    return burn;
  }
  // Lower bound and first candidates: the single-conjunction minima.
  Impl::LowerBound lb = Impl::lower_bound(*this, t0, search);
  burn.lower_bound_mps = lb.lower;
  const bool attained =
      options_.lower_bound_shortcut && lb.certified && lb.best <= lb.lower * (1.0 + options_.certificate_gap);
  if (!attained) {
    std::vector<Impl::Candidate> candidates = search.boundary_candidates();
    search.refine(candidates, lb.best, lb.best_dv);
  }
  if (!std::isfinite(lb.best)) {
    burn.status = AvoidanceStatus::failed;
    burn.message = "no burn at this time keeps every conjunction within its requirement";
    search.evaluate(Vector3d::Zero());
    return burn;
  }
  burn.dv_rtn_mps = lb.best_dv;
  burn.dv_norm_mps = lb.best_dv.norm();
  if (Impl::refuse_beyond_escape(*this, burn, search)) return burn;
  const double worst = search.evaluate(lb.best_dv);
  burn.certified_global = lb.certified && burn.dv_norm_mps <= lb.lower * (1.0 + options_.certificate_gap);
  if (!(worst <= 0.0)) {
    std::ostringstream msg;
    msg << "the burn leaves a requirement violated (v = " << worst << ")";
    burn.status = AvoidanceStatus::uncertified;
    burn.message = msg.str();
    return burn;
  }
  certify(burn, maps, problems_, options_, lb.lower, search.lines);
  return burn;
}

MultiAvoidanceBurn MultiConjunctionPlanner::best_in(const BurnWindow& window, double step_s) const {
  return best_burn_in(*this, window, step_s, shortest_period_s());
}

}  // namespace cavoid
