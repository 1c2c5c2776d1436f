// Validation of planned burns against an independent truth (docs/dynamics.md): for each
// CDM (the 11 bundled CARA CDMs, HBR from their COMMENT HBR, plus 4 constructed eccentric /
// GEO conjunctions) and each lead time, cavoid plans the burn with --dynamics cw and j2 (j2:
// linear plan, then verification and refinement); the truth below propagates both objects
// with its own fixed-step RK4 of point mass + J2 (constants of the issue, typed again here),
// finds the new TCA by Newton on the range rate, recomputes Pc with its own quadrature in
// the new encounter plane (each CDM covariance carried as the same RTN matrix in the object's
// own RTN frame at the new TCA), and finds the factor k on the planned dv that gives exactly
// the threshold. Prints the median / 90th percentile / max of |k - 1| by lead time, and of
// |Pc_truth / threshold - 1| at the reported burn.
//   cavoid-validate-dynamics [--quick] [DATA_DIR]
// The threshold is 1e-4, or Pc_before / 10 where a CDM is already below 1e-4 (so that every
// case needs a burn). Not a test: it takes about a minute.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"

using namespace cavoid;

namespace {

// ---------------------------------------------------------------- independent truth
constexpr double kMu = 3.986004418e14, kJ2 = 1.08262668e-3, kRe = 6378137.0;
/// RK4 step [s]: the global position error over 72 h of LEO is ~ (n h)^4 n t r ~ 3 mm at 1 s
/// (halving the step moved |k - 1| by < 1e-5 on a 72 h case).
constexpr double kRk4Step = 1.0;

struct S6 {
  Eigen::Vector3d r, v;
};

Eigen::Vector3d accel(const Eigen::Vector3d& r) {
  const double rn = r.norm(), z2 = r(2) * r(2) / (rn * rn);
  const double f = -1.5 * kJ2 * kMu * kRe * kRe / std::pow(rn, 5);
  return -kMu / std::pow(rn, 3) * r +
         f * Eigen::Vector3d(r(0) * (1 - 5 * z2), r(1) * (1 - 5 * z2), r(2) * (3 - 5 * z2));
}

S6 rk4(S6 s, double dt) {
  if (dt == 0.0) return s;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / kRk4Step)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d k1r = s.v, k1v = accel(s.r);
    const Eigen::Vector3d k2r = s.v + 0.5 * h * k1v, k2v = accel(s.r + 0.5 * h * k1r);
    const Eigen::Vector3d k3r = s.v + 0.5 * h * k2v, k3v = accel(s.r + 0.5 * h * k2r);
    const Eigen::Vector3d k4r = s.v + h * k3v, k4v = accel(s.r + h * k3r);
    s.r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    s.v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return s;
}

Eigen::Matrix3d rtn(const S6& s) {
  Eigen::Matrix3d m;
  m.col(0) = s.r.normalized();
  m.col(2) = s.r.cross(s.v).normalized();
  m.col(1) = m.col(2).cross(m.col(0));
  return m;
}

/// Pc of N(m, C) over the disk of radius R at the origin: polar Gauss-Legendre (radius, 24
/// nodes) x trapezoid (angle, 96 nodes), exact to ~1e-10 for sigma >= R / 10.
double pc_disk(const Eigen::Vector2d& m, const Eigen::Matrix2d& c, double hbr) {
  static std::vector<double> x, w;
  if (x.empty()) {  // Gauss-Legendre nodes on [-1, 1] by Newton on P_24
    const int n = 24;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(3.141592653589793 * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x.push_back(z), w.push_back(2 / ((1 - z * z) * dp * dp));
    }
  }
  const Eigen::Matrix2d ci = c.inverse();
  const double norm = 1 / (2 * 3.141592653589793 * std::sqrt(c.determinant()));
  const int na = 96;
  double sum = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double rho = 0.5 * hbr * (x[i] + 1);
    double ring = 0;
    for (int j = 0; j < na; ++j) {
      const double th = 2 * 3.141592653589793 * j / na;
      const Eigen::Vector2d d = Eigen::Vector2d(rho * std::cos(th), rho * std::sin(th)) - m;
      ring += std::exp(-0.5 * d.dot(ci * d));
    }
    sum += w[i] * 0.5 * hbr * rho * ring * 2 * 3.141592653589793 / na;
  }
  return norm * sum;
}

struct Truth {
  const Conjunction* c;
  double hbr;
  S6 burn_ref;  // primary (object 1) at the burn, unmanoeuvred
  double lead;

  double pc(const Eigen::Vector3d& dv_rtn) const {
    S6 b = burn_ref;
    b.v += rtn(burn_ref) * dv_rtn;
    S6 p = rk4(b, lead), q{c->object2.r_m, c->object2.v_mps};
    // New TCA: Newton on g = dr . dv, g' = |dv|^2 + dr . da.
    double shift = 0;
    for (int it = 0; it < 30; ++it) {
      const Eigen::Vector3d dr = p.r - q.r, dvv = p.v - q.v;
      const double g = dr.dot(dvv), gp = dvv.squaredNorm() + dr.dot(accel(p.r) - accel(q.r));
      double s = -g / gp;
      s = std::clamp(s, -600.0, 600.0);
      p = rk4(p, s), q = rk4(q, s), shift += s;
      if (std::abs(s) < 1e-9) break;
    }
    const Eigen::Matrix3d m1 = rtn(p), m2 = rtn(q);
    const Eigen::Matrix3d c1 = c->object1.covariance_rtn.topLeftCorner<3, 3>();
    const Eigen::Matrix3d c2 = c->object2.covariance_rtn.topLeftCorner<3, 3>();
    const Eigen::Matrix3d cov =
        m1 * 0.5 * (c1 + c1.transpose()) * m1.transpose() + m2 * 0.5 * (c2 + c2.transpose()) * m2.transpose();
    const Eigen::Vector3d dr = p.r - q.r, u = (p.v - q.v).normalized();
    Eigen::Vector3d e1 = dr - dr.dot(u) * u;
    if (e1.norm() < 1e-9) e1 = m1.col(0) - m1.col(0).dot(u) * u;
    e1.normalize();
    Eigen::Matrix<double, 3, 2> e;
    e.col(0) = e1, e.col(1) = u.cross(e1);
    return pc_disk(e.transpose() * dr, e.transpose() * cov * e, hbr);
  }
};

/// k with Pc_truth(k dv) = threshold: secant on ln Pc from k = 1 and 1.02.
double solve_k(const Truth& t, const Eigen::Vector3d& dv, double thr) {
  auto f = [&](double k) { return std::log(t.pc(k * dv)) - std::log(thr); };
  double k0 = 1.0, f0 = f(k0);
  if (std::abs(f0) <= 1e-7) return k0;  // already at the threshold (and the secant needs a slope)
  double k1 = 1.02, f1 = f(k1);
  for (int it = 0; it < 30 && std::abs(f1) > 1e-7; ++it) {
    double k2 = k1 - f1 * (k1 - k0) / (f1 - f0);
    k2 = std::clamp(k2, 0.2 * k1, 5.0 * k1);
    k0 = k1, f0 = f1, k1 = k2, f1 = f(k1);
  }
  return k1;
}

// ---------------------------------------------------------------- constructed cases
Conjunction constructed(const char* name, double a, double e, double inc, double f, double crossing_rad) {
  const double p = a * (1 - e * e), r = p / (1 + e * std::cos(f)), h = std::sqrt(kMu * p);
  const Eigen::AngleAxisd rot(inc, Eigen::Vector3d(1, 0, 0));
  Conjunction c;
  c.source = name;
  c.object1.r_m = rot * Eigen::Vector3d(r * std::cos(f), r * std::sin(f), 0);
  c.object1.v_mps = rot * Eigen::Vector3d(-kMu / h * std::sin(f), kMu / h * (e + std::cos(f)), 0);
  const Eigen::Matrix3d m = rtn({c.object1.r_m, c.object1.v_mps});
  // Object 2: 40 m radial, 15 m cross-track away, its velocity turned about the radial axis.
  c.object2.r_m = c.object1.r_m + m * Eigen::Vector3d(40, 0, 15);
  c.object2.v_mps = Eigen::AngleAxisd(crossing_rad, m.col(0)) * c.object1.v_mps;
  Matrix6d p1 = Matrix6d::Zero(), p2 = Matrix6d::Zero();
  p1.diagonal() << 30 * 30, 150 * 150, 20 * 20, 1e-2, 1e-4, 1e-4;
  p2.diagonal() << 40 * 40, 300 * 300, 30 * 30, 1e-2, 1e-4, 1e-4;
  c.object1.covariance_rtn = p1, c.object2.covariance_rtn = p2;
  c.hbr_comment_m = 15.0;
  return c;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return NAN;
  const double i = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(i)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (i - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string dir = CAVOID_CDM_DATA_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else {
      dir = a;
    }
  }
  std::vector<Conjunction> cases;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/cara-pc"))
    if (entry.path().extension() == ".cdm") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) cases.push_back(read_conjunction(f));
  cases.push_back(constructed("constructed e=0.05", (6378137.0 + 600e3) / 0.95, 0.05, 1.2, 1.0, 0.5));
  cases.push_back(constructed("constructed e=0.3", (6378137.0 + 600e3) / 0.7, 0.3, 1.0, 1.0, 0.4));
  cases.push_back(constructed("constructed e=0.7", (6378137.0 + 800e3) / 0.3, 0.7, 1.1, 1.5, 0.3));
  cases.push_back(constructed("constructed GEO", 42164e3, 2e-4, 0.001, 0.5, 0.1));
  if (quick) cases.resize(3);
  const std::vector<double> leads_h =
      quick ? std::vector<double>{1, 24} : std::vector<double>{0.5, 1, 3, 6, 12, 24, 48, 72};
  const char* dyn_names[] = {"cw", "j2"};
  // |k - 1| and |Pc / thr - 1| per dynamics and lead.
  std::vector<std::vector<std::vector<double>>> k_err(2, std::vector<std::vector<double>>(leads_h.size()));
  auto pc_err = k_err;
  std::vector<double> plan_seconds;
  int not_converged = 0;
  for (const Conjunction& c : cases) {
    const double hbr = resolve_hard_body_radius(c).hbr_m;
    // Pc before the burn does not depend on the model (the CW one refuses e > 0.048).
    const AvoidanceProblem before(c, hbr, AvoidanceRequirement::pc_at_most(1e-4), 1,
                                  make_transition_model(Dynamics::kepler, c, 1, 3600.0));
    const double pc0 = before.pc(before.miss_before_m()).pc;
    const double thr = std::min(1e-4, pc0 / 10);
    const auto req = AvoidanceRequirement::pc_at_most(thr);
    const double t_max = leads_h.back() * 3600.0;
    for (int d = 0; d < 2; ++d) {
      const Dynamics dyn = d == 0 ? Dynamics::cw : Dynamics::j2;
      std::shared_ptr<const LinearTransitionModel> model;
      std::optional<AvoidanceProblem> maybe;
      try {
        model = make_transition_model(dyn, c, 1, t_max);
        maybe.emplace(c, hbr, req, 1, model);
      } catch (const invalid_argument& e) {  // CW on an eccentric orbit: refused, as by cavoid-cdm
        std::printf("%-40.40s %s refused: %.80s\n", std::filesystem::path(c.source).filename().string().c_str(),
                    dyn_names[d], e.what());
        continue;
      }
      const AvoidanceProblem& problem = *maybe;
      const ExactAvoidancePlanner planner(problem);
      std::unique_ptr<BurnVerifier> verifier;
      if (dyn != Dynamics::cw) verifier = make_verifier(dyn, c, hbr, req, 1, t_max, model);
      for (size_t l = 0; l < leads_h.size(); ++l) {
        const double lead = leads_h[l] * 3600.0;
        const std::clock_t t0 = std::clock();
        const AvoidanceBurn b = planner.plan_at(lead);
        Eigen::Vector3d dv = b.dv_rtn_mps;
        if (verifier) {
          const RefinedBurn r = verifier->refine(lead, dv, linear_violation_slope(problem, lead, dv));
          if (!r.converged) ++not_converged;
          dv = r.dv_rtn_mps;
        }
        if (verifier) plan_seconds.push_back(double(std::clock() - t0) / CLOCKS_PER_SEC);
        const S6 tca{c.object1.r_m, c.object1.v_mps};
        const Truth truth{&c, hbr, rk4(tca, -lead), lead};
        const double pc_truth = truth.pc(dv);
        const double k = solve_k(truth, dv, thr);
        k_err[d][l].push_back(std::abs(k - 1));
        pc_err[d][l].push_back(std::abs(pc_truth / thr - 1));
        std::printf("%-40.40s %s lead %5.1f h dv %.6f m/s Pc_truth/thr %.6f k %.6f\n",
                    std::filesystem::path(c.source).filename().string().c_str(), dyn_names[d], leads_h[l], dv.norm(),
                    pc_truth / thr, k);
        std::fflush(stdout);
      }
    }
  }
  std::printf("\n|k - 1| (median / 90th / max) over %zu cases, J2 truth (RK4, h = %g s)\n", cases.size(), kRk4Step);
  std::printf("| dynamics |");
  for (double h : leads_h) std::printf(" %g h |", h);
  std::printf("\n");
  for (int d = 0; d < 2; ++d) {
    std::printf("| %s k |", dyn_names[d]);
    for (size_t l = 0; l < leads_h.size(); ++l)
      std::printf(" %.1e / %.1e / %.1e |", percentile(k_err[d][l], 0.5), percentile(k_err[d][l], 0.9),
                  percentile(k_err[d][l], 1.0));
    std::printf("\n| %s Pc |", dyn_names[d]);
    for (size_t l = 0; l < leads_h.size(); ++l)
      std::printf(" %.1e / %.1e / %.1e |", percentile(pc_err[d][l], 0.5), percentile(pc_err[d][l], 0.9),
                  percentile(pc_err[d][l], 1.0));
    std::printf("\n");
  }
  std::printf("refinements not converged: %d; plan + verification CPU time per burn: median %.3g ms, max %.3g ms\n",
              not_converged, 1e3 * percentile(plan_seconds, 0.5), 1e3 * percentile(plan_seconds, 1.0));
  return 0;
}
