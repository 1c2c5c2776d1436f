#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <vector>

#include "cavoid/conjunction/utc_time.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/synthetic_conjunction.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// A synthetic conjunction of object 1 (synthetic_conjunction.hpp) and its TCA offset [s].
struct Geometry {
  Vector3d offset_rtn_m, sigma1_m, sigma2_m;
  double crossing_deg, tca_offset_s;
};

/// The problems of a set of geometries, all with object 1 manoeuvring, HBR 10 m.
struct Case {
  std::vector<Conjunction> conjunctions;
  std::vector<AvoidanceProblem> problems;
  std::vector<double> offsets;
  Case(const std::vector<Geometry>& gs, const AvoidanceRequirement& req) {
    for (const Geometry& g : gs) {
      conjunctions.push_back(test::synthetic_conjunction(g.offset_rtn_m, g.sigma1_m, g.sigma2_m, g.crossing_deg));
      offsets.push_back(g.tca_offset_s);
    }
    problems.reserve(gs.size());
    for (const Conjunction& c : conjunctions) problems.emplace_back(c, 10.0, req, 1);
  }
  std::vector<const AvoidanceProblem*> pointers() const {
    std::vector<const AvoidanceProblem*> p;
    for (const auto& q : problems) p.push_back(&q);
    return p;
  }
  /// Largest violation over the conjunctions of a burn t seconds before the first TCA.
  double worst(double t, const Vector3d& dv) const {
    double w = -1e300;
    for (std::size_t j = 0; j < problems.size(); ++j) {
      const AvoidanceProblem& p = problems[j];
      w = std::max(w, p.violation(p.miss_before_m() + p.miss_from_impulse(t + offsets[j]) * dv));
    }
    return w;
  }
};

/// Independent check 1: rays from dv = 0 in `directions` directions on the sphere (Fibonacci
/// lattice), each scanned in steps of `step` [m/s] for the first feasible point (every v <= 0),
/// bisected to 1e-10 relative, then the best direction refined by five nested 9 x 9 patches
/// of directions around it (each 0.3 times the last). Knows nothing of cylinders or boundaries. A feasible gap narrower
/// than `step` can be missed, so it can only overestimate the minimum.
double brute_force_sphere(const Case& cs, double t, int directions, double step) {
  auto first_feasible = [&](const Vector3d& u) {
    double lo = 0.0, hi = step;
    for (int k = 0; k < 4000 && cs.worst(t, hi * u) > 0.0; ++k) lo = hi, hi += step;
    for (int k = 0; k < 60 && hi - lo > 1e-10 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (cs.worst(t, mid * u) > 0.0 ? lo : hi) = mid;
    }
    return hi;
  };
  double best = 1e300;
  Vector3d best_u = Vector3d::UnitX();
  const double golden = constants::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < directions; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / directions, r = std::sqrt(1.0 - z * z);
    const Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
    const double s = first_feasible(u);
    if (s < best) best = s, best_u = u;
  }
  double spacing = std::sqrt(4.0 * constants::pi / directions);
  for (int level = 0; level < 5; ++level) {
    const Vector3d e1 = best_u.unitOrthogonal(), e2 = best_u.cross(e1);
    const Vector3d centre = best_u;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j) {
        const Vector3d u = (centre + spacing * (0.4 * i * e1 + 0.4 * j * e2)).normalized();
        const double s = first_feasible(u);
        if (s < best) best = s, best_u = u;
      }
    spacing *= 0.3;
  }
  return best;
}

/// Independent check 2: NLopt SLSQP (min |dv|^2 / 2 subject to every v_j(dv) <= 0, analytic
/// gradients) from `starts` seeded random starts in a ball of radius `radius` [m/s]; the least
/// |dv| of the starts that end feasible (max v <= 1e-9).
double nlopt_multistart(const Case& cs, double t, int starts, double radius) {
  struct Ctx {
    const Case* cs;
    double t;
    std::size_t j;
  };
  std::vector<Ctx> ctx;
  for (std::size_t j = 0; j < cs.problems.size(); ++j) ctx.push_back({&cs, t, j});
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double best = 1e300;
  for (int s = 0; s < starts; ++s) {
    nlopt::opt opt(nlopt::LD_SLSQP, 3);
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>& grad, void*) {
          if (!grad.empty()) grad = x;
          return 0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        },
        nullptr);
    for (Ctx& conj : ctx)
      opt.add_inequality_constraint(
          [](const std::vector<double>& x, std::vector<double>& grad, void* data) {
            const Ctx& c = *static_cast<const Ctx*>(data);
            const AvoidanceProblem& p = c.cs->problems[c.j];
            const Matrix23d a = p.miss_from_impulse(c.t + c.cs->offsets[c.j]);
            Vector2d g;
            const double v = p.violation(p.miss_before_m() + a * Vector3d(x[0], x[1], x[2]), &g);
            if (!grad.empty()) {
              const Vector3d gd = a.transpose() * g;
              grad = {gd(0), gd(1), gd(2)};
            }
            return v;
          },
          &conj, 1e-12);
    opt.set_xtol_rel(1e-12);
    opt.set_maxeval(500);
    std::vector<double> x(3);
    do {
      x = {u(rng) * radius, u(rng) * radius, u(rng) * radius};
    } while (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] > radius * radius);
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      continue;  // a failed start: the others still count
    }
    const Vector3d dv(x[0], x[1], x[2]);
    if (cs.worst(t, dv) <= 1e-9) best = std::min(best, dv.norm());
  }
  return best;
}

/// The result is feasible: every conjunction within its requirement (v <= 0), as recomputed here.
void require_feasible(const Case& cs, double t, const MultiAvoidanceBurn& b) {
  INFO("worst violation " << cs.worst(t, b.dv_rtn_mps));
  REQUIRE(cs.worst(t, b.dv_rtn_mps) <= 0.0);
  for (const auto& o : b.conjunctions) CHECK(o.violation_after <= 0.0);
}

// Tolerances.
/// The multi planner must not be worse than an independent feasible point by more than
/// rounding (it is the minimum; the brute force and NLopt points are feasible).
constexpr double not_worse_rel = 1e-9;
/// Brute force over 800 directions plus five patch refinements (final direction step
/// 0.125 rad x 0.4 x 0.3^4 = 4e-4 rad) against the planner: at an optimum where two
/// conjunctions are active F has an edge, and the brute force's direction error enters the
/// cost at first order there (second order at a one-active optimum); measured agreement
/// 2e-9..1e-5 (docs/conjunction.md).
constexpr double brute_agreement_rel = 1e-4;
/// NLopt's best of 50 starts against the planner: SLSQP converges to 1e-12 in x at a
/// KKT point; its best start reaches the global minimum in every geometry here.
constexpr double nlopt_agreement_rel = 1e-7;
/// One conjunction, grid search forced (lower_bound_shortcut off) against the certified
/// single planner: the golden section's 1e-8 x grid-step bracket on a quadratic minimum
/// (cost error ~1e-18) and the boundary root finds (1e-14 relative): rounding.
constexpr double grid_vs_single_rel = 1e-12;

// Two conjunctions whose single-conjunction optima conflict (found by a seeded search; the
// test checks the conflict: the result is above the lower bound), one active at the optimum
// and two active, and a compatible pair.
const std::vector<Geometry> conflict_one_active{
    {{8.7, 0, 19.0}, {29, 433, 31}, {56, 796, 37}, 62, 0},
    {{-19.2, 0, -27.3}, {56, 543, 29}, {45, 678, 36}, 64, 4503},
};
const std::vector<Geometry> conflict_two_active{
    {{-24.3, 0, -7.9}, {50, 286, 26}, {55, 712, 45}, 140, 0},
    {{17.6, 0, -26.0}, {28, 472, 37}, {52, 953, 48}, 139, 3456},
};
const std::vector<Geometry> compatible_pair{
    {{27.0, 0, 15.3}, {26, 557, 22}, {76, 900, 31}, 51, 0},
    {{15.3, 0, 13.1}, {32, 359, 32}, {80, 582, 47}, 169, 5199},
};
const std::vector<Geometry> three_conflicting{
    {{29.6, 0, -23.2}, {54, 463, 21}, {69, 527, 33}, 64, 0},
    {{-23.9, 0, 15.4}, {32, 216, 38}, {45, 750, 38}, 47, 5800},
    {{-13.5, 0, 22.2}, {27, 371, 25}, {47, 478, 35}, 51, 3313},
};

}  // namespace

TEST_CASE("CCSDS UTC dates as seconds since 2000", "[conjunction][multi]") {
  // Reference values from Python's datetime (proleptic Gregorian, no leap seconds).
  CHECK(utc_seconds_since_2000("2000-01-01T00:00:00") == 0.0);
  CHECK(utc_seconds_since_2000("2023-06-13T00:19:23.000") == 739930763.0);
  CHECK(utc_seconds_since_2000("2023-164T00:19:23.000Z") == 739930763.0);
  CHECK(utc_seconds_since_2000("1999-12-31T23:59:59") == -1.0);
  CHECK(utc_seconds_since_2000("2024-061T00:00:00") == 762566400.0);  // 2024-03-01, a leap year
  CHECK_THAT(utc_seconds_since_2000(" 2024-03-01T00:00:00.25 "), WithinAbs(762566400.25, 1e-6));
  CHECK(utc_seconds_since_2000("2024-02-29T12:00:00") == 762566400.0 - 43200.0);
  CHECK(utc_seconds_since_2000("2024-366T00:00:00") == 788918400.0);  // 2024-12-31
  CHECK_THROWS_AS(utc_seconds_since_2000("2023-02-29T00:00:00"), invalid_argument);
  CHECK_THROWS_AS(utc_seconds_since_2000("2023-06-13 00:19:23"), invalid_argument);
  CHECK_THROWS_WITH(utc_seconds_since_2000("2023-366T00:00:00"), Catch::Contains("2023-366T00:00:00"));
}

TEST_CASE("several conjunctions: one conjunction is the single-conjunction planner", "[conjunction][multi]") {
  const Case cs({{{20, 0, 15}, {50, 400, 20}, {80, 900, 40}, 60, 0}}, AvoidanceRequirement::pc_at_most(1e-4));
  const ExactAvoidancePlanner single(cs.problems[0]);
  MultiAvoidanceOptions forced;
  forced.lower_bound_shortcut = false;
  const MultiConjunctionPlanner shortcut(cs.pointers(), cs.offsets), grid(cs.pointers(), cs.offsets, forced);
  for (double t : {300.0, 3000.0, 6.0 * 3600}) {
    const AvoidanceBurn s = single.plan_at(t);
    REQUIRE(s.status == AvoidanceStatus::ok);
    const MultiAvoidanceBurn a = shortcut.plan_at(t), b = grid.plan_at(t);
    INFO("t = " << t << ": single " << s.dv_norm_mps << ", shortcut " << a.dv_norm_mps << ", grid " << b.dv_norm_mps
                << " (" << b.message << ")");
    CHECK(a.status == AvoidanceStatus::ok);
    CHECK(a.certified_global);
    CHECK(a.dv_norm_mps == s.dv_norm_mps);
    CHECK(b.status == AvoidanceStatus::ok);
    CHECK_THAT(b.dv_norm_mps, WithinRel(s.dv_norm_mps, grid_vs_single_rel));
    CHECK(b.dv_norm_mps >= s.dv_norm_mps * (1 - 1e-12));  // the single minimum is certified
    CHECK_THAT(b.conjunctions[0].pc_after, WithinRel(1e-4, 1e-9));
  }
}

namespace {

enum class Expect { conflict, compatible, either };

/// The planner at time t against both independent methods (the tolerances above); `forced`
/// runs the grid search even when the lower bound is attained.
void check_against_independent(const char* name, const Case& cs, double t, Expect expect, bool forced = false) {
  MultiAvoidanceOptions options;
  options.lower_bound_shortcut = !forced;
  const MultiConjunctionPlanner planner(cs.pointers(), cs.offsets, options);
  const MultiAvoidanceBurn b = planner.plan_at(t);
  const double brute = brute_force_sphere(cs, t, 800, 4e-3);
  const double nl = nlopt_multistart(cs, t, 50, 0.3);
  INFO(name << ": dv " << b.dv_norm_mps << ", lower bound " << b.lower_bound_mps << ", brute " << brute << ", nlopt "
            << nl << "; " << b.message);
  REQUIRE(b.status == AvoidanceStatus::ok);
  require_feasible(cs, t, b);
  if (expect != Expect::either) CHECK(b.certified_global == (expect == Expect::compatible));
  if (expect == Expect::conflict) CHECK(b.dv_norm_mps > b.lower_bound_mps * (1 + 1e-6));
  CHECK(b.dv_norm_mps >= b.lower_bound_mps * (1 - 1e-12));
  CHECK(b.dv_norm_mps <= brute * (1 + not_worse_rel));
  CHECK(b.dv_norm_mps <= nl * (1 + not_worse_rel));
  CHECK_THAT(b.dv_norm_mps, WithinRel(brute, brute_agreement_rel));
  CHECK_THAT(b.dv_norm_mps, WithinRel(nl, nlopt_agreement_rel));
  if (cs.problems[0].requirement().kind == AvoidanceRequirement::Kind::max_pc) CHECK(b.pc_after_max() <= 1e-4);
  WARN(name << ": planner/brute - 1 = " << b.dv_norm_mps / brute - 1
            << ", planner/nlopt - 1 = " << b.dv_norm_mps / nl - 1);
}

}  // namespace

TEST_CASE("several conjunctions: conflicting optima, one active at the minimum", "[conjunction][multi]") {
  check_against_independent("conflict, one active", Case(conflict_one_active, AvoidanceRequirement::pc_at_most(1e-4)),
                            3600, Expect::conflict);
}

TEST_CASE("several conjunctions: conflicting optima, two active at the minimum", "[conjunction][multi]") {
  check_against_independent("conflict, two active", Case(conflict_two_active, AvoidanceRequirement::pc_at_most(1e-4)),
                            3600, Expect::conflict);
}

TEST_CASE("several conjunctions: compatible optima are the certified lower bound", "[conjunction][multi]") {
  check_against_independent("compatible", Case(compatible_pair, AvoidanceRequirement::pc_at_most(1e-4)), 3600,
                            Expect::compatible);
  check_against_independent("compatible, grid forced", Case(compatible_pair, AvoidanceRequirement::pc_at_most(1e-4)),
                            3600, Expect::compatible, true);
}

TEST_CASE("several conjunctions: three conjunctions", "[conjunction][multi]") {
  check_against_independent("three", Case(three_conflicting, AvoidanceRequirement::pc_at_most(1e-4)), 3600,
                            Expect::conflict);
}

TEST_CASE("several conjunctions: a minimum miss distance", "[conjunction][multi]") {
  check_against_independent("min miss", Case(conflict_two_active, AvoidanceRequirement::miss_at_least(400.0)), 3600,
                            Expect::either, true);
}

TEST_CASE("several conjunctions: a rank-1 burn time (a whole period before a TCA)", "[conjunction][multi]") {
  const Case probe(conflict_two_active, AvoidanceRequirement::pc_at_most(1e-4));
  const double period = 2 * constants::pi * probe.problems[0].model().time_scale_s();
  // Conjunction 1's lead time is exactly one period: its A has rank 1, C_1 is a slab.
  const Matrix23d a = probe.problems[0].miss_from_impulse(period);
  const Eigen::JacobiSVD<Matrix23d> svd(a);
  REQUIRE(svd.singularValues()(1) <= 1e-10 * svd.singularValues()(0));
  check_against_independent("rank 1", probe, period, Expect::either, true);
}

TEST_CASE("several conjunctions: one already within its requirement still constrains the burn",
          "[conjunction][multi]") {
  // Conjunction B is placed where conjunction A's own minimum burn would put object 1 at B's
  // TCA: B is far (not needed) before the burn and head-on after it.
  const Geometry ga{{20, 0, 15}, {50, 400, 20}, {80, 900, 40}, 60, 0};
  const Case only_a({ga}, AvoidanceRequirement::pc_at_most(1e-4));
  const double t = 3600, offset_b = 2000;
  const AvoidanceBurn burn_a = ExactAvoidancePlanner(only_a.problems[0]).plan_at(t);
  REQUIRE(burn_a.status == AvoidanceStatus::ok);
  const Vector3d displaced = only_a.problems[0].model().position_from_impulse(t + offset_b) * burn_a.dv_rtn_mps;
  const Geometry gb{displaced, {10, 40, 10}, {10, 60, 10}, 120, offset_b};
  const Case both({ga, gb}, AvoidanceRequirement::pc_at_most(1e-4));
  REQUIRE(!both.problems[1].burn_needed());
  INFO("B before: Pc " << both.problems[1].pc(both.problems[1].miss_before_m()).pc
                       << "; after A's own burn: v = " << both.worst(t, burn_a.dv_rtn_mps));
  REQUIRE(both.worst(t, burn_a.dv_rtn_mps) > 0.0);
  check_against_independent("not needed but constraining", both, t, Expect::conflict);
}

TEST_CASE("several conjunctions: nothing needed, and bad input", "[conjunction][multi]") {
  const Case far({{{3000, 0, 2000}, {50, 400, 20}, {80, 900, 40}, 60, 0},
                  {{-2500, 0, 1500}, {50, 400, 20}, {80, 900, 40}, 100, 600}},
                 AvoidanceRequirement::pc_at_most(1e-4));
  const MultiConjunctionPlanner quiet(far.pointers(), far.offsets);
  const MultiAvoidanceBurn none = quiet.plan_at(1800);
  CHECK(none.status == AvoidanceStatus::not_needed);
  CHECK(none.dv_norm_mps == 0.0);
  REQUIRE(none.conjunctions.size() == 2);
  CHECK(none.conjunctions[1].t_before_tca_s == 2400.0);
  CHECK(none.pc_after_max() < 1e-4);
  CHECK_THROWS_WITH(quiet.plan_at(0.0), Catch::Contains("earliest TCA"));
  CHECK_THROWS_WITH(quiet.plan_at(-60.0), Catch::Contains("-60"));

  const Case cs(compatible_pair, AvoidanceRequirement::pc_at_most(1e-4));
  CHECK_THROWS_AS(MultiConjunctionPlanner(cs.pointers(), {0.0}), invalid_argument);
  CHECK_THROWS_WITH(MultiConjunctionPlanner(cs.pointers(), {0.0, -5.0}), Catch::Contains("-5"));
  CHECK_THROWS_WITH(MultiConjunctionPlanner(cs.pointers(), {10.0, 20.0}), Catch::Contains("earliest TCA"));
  CHECK_THROWS_AS(MultiConjunctionPlanner({}, {}), invalid_argument);
  const AvoidanceProblem other_object(cs.conjunctions[1], 10.0, AvoidanceRequirement::pc_at_most(1e-4), 2);
  CHECK_THROWS_WITH(MultiConjunctionPlanner({&cs.problems[0], &other_object}, {0.0, 100.0}),
                    Catch::Contains("object 2"));
}

TEST_CASE("several conjunctions: the best burn time of a window", "[conjunction][multi]") {
  const Case cs(conflict_one_active, AvoidanceRequirement::pc_at_most(1e-4));
  const MultiConjunctionPlanner planner(cs.pointers(), cs.offsets);
  const BurnWindow window{1800.0, 5400.0};
  const MultiAvoidanceBurn best = planner.best_in(window, 600.0);
  INFO(best.message);
  REQUIRE(best.status == AvoidanceStatus::ok);
  CHECK(window.contains(best.t_before_tca_s));
  require_feasible(cs, best.t_before_tca_s, best);
  // No grid time of the window is better (the scan's own grid is 1/32 orbit, ~180 s).
  for (double t = 1800.0; t <= 5400.0; t += 450.0) CHECK(best.dv_norm_mps <= planner.plan_at(t).dv_norm_mps);
}
