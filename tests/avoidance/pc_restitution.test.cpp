#include "cavoid/avoidance/pc_restitution.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>
#include <random>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/numerics/roots.hpp"
#include "impulsive/cw_burns_cvode.hpp"

using namespace cavoid;

namespace {
/// The required target: the state after the return, integrated by CVODE from the reported
/// burns, is zero to this fraction of the drift scale (CwReturn::drift_scale_m).
constexpr double cvode_arrival_rel = 1e-9;
/// Pc at TCA from CVODE's position may exceed the threshold by this fraction: the burn lands
/// on the boundary (v = -1e-12) and CVODE's ~1e-9 relative position error moves v by about
/// rho^2 1e-9 for a whitened miss rho of a few.
constexpr double pc_cvode_rel = 1e-6;
/// An independent brute force (random directions on the sphere, ray exit by bisection, the
/// library's return search) cannot beat the joint optimum by more than rounding.
constexpr double brute_force_slack_rel = 1e-9;
/// ... and must come within this of it: 1500 random directions are about 5 degrees apart,
/// and the total is quadratic about its minimum (measured: within 0.2 %).
constexpr double brute_force_reaches_rel = 1e-2;
/// Random directions of the brute force.
constexpr int brute_force_directions = 1500;

const char* const cdm_name = "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
constexpr double max_pc = 1e-4;
const ReturnWindow window = ReturnWindow::after_within(0.5 * 3600, 12 * 3600.0);

/// The real CDM's problem and planner (data/cdm/cara-pc).
struct RealConjunction {
  Conjunction conjunction;
  std::unique_ptr<AvoidanceProblem> problem;
  std::unique_ptr<ExactAvoidancePlanner> planner;
};

std::unique_ptr<RealConjunction> real_conjunction(double threshold = max_pc) {
  const std::filesystem::path path = std::filesystem::path(CAVOID_CDM_DATA_DIR) / cdm_name;
  REQUIRE(std::filesystem::exists(path));
  auto r = std::make_unique<RealConjunction>();
  r->conjunction = read_conjunction(path.string());
  const double hbr = resolve_hard_body_radius(r->conjunction, std::nullopt).hbr_m;
  r->problem = std::make_unique<AvoidanceProblem>(r->conjunction, hbr, AvoidanceRequirement::pc_at_most(threshold), 1);
  r->planner = std::make_unique<ExactAvoidancePlanner>(*r->problem);
  return r;
}

/// CVODE through the avoidance burn and the two return burns: zero state after, Pc at TCA.
void check_by_cvode(const AvoidanceProblem& problem, const PcRestitutionPlan& plan) {
  const double n = problem.reference_orbit().mean_motion_radps();
  const CwReturn& r = plan.return_optimum.manoeuvre;
  const auto [at_tca, after] = test::integrate_burns(n, {{-plan.burn.t_before_tca_s, plan.burn.dv_rtn_mps},
                                                         {r.t_1_after_tca_s, r.dv_1_mps},
                                                         {r.t_2_after_tca_s, r.dv_2_mps}});
  const double arrival = after.head<3>().norm() + after.tail<3>().norm() / n;
  const double pc = problem.pc(problem.miss_before_m() + problem.plane_from_tca_rtn() * at_tca.head<3>()).pc;
  INFO("t = " << plan.burn.t_before_tca_s << " s, dv " << plan.burn.dv_rtn_mps.transpose() << ", return at "
              << r.t_1_after_tca_s << ", " << r.t_2_after_tca_s << " s, drift scale " << r.drift_scale_m
              << " m, arrival |r| + |v|/n = " << arrival << " m, Pc at TCA by CVODE " << pc);
  CHECK(arrival <= cvode_arrival_rel * r.drift_scale_m);
  CHECK(pc <= max_pc * (1.0 + pc_cvode_rel));
}

/// Brute force of the joint optimum: random unit directions u, the ray's exit from the
/// infeasible set by bisection on v(m0 + A lambda u), its total with optimise_return.
double brute_force_total(const AvoidanceProblem& p, double t, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  const Matrix23d a = p.miss_from_impulse(t);
  const double n = p.reference_orbit().mean_motion_radps();
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < brute_force_directions; ++s) {
    Vector3d u(gauss(rng), gauss(rng), gauss(rng));
    u.normalize();
    const auto v = [&](double lambda) { return p.violation(p.miss_before_m() + a * (lambda * u)); };
    double hi = 1e-6;
    while (v(hi) > 0.0) hi *= 2.0;
    RootTolerance tol;
    tol.relative_x = 1e-13;
    const RootResult r = bisect(v, 0.0, hi, tol);
    REQUIRE(r.converged());
    const Vector3d dv = r.hi * u;  // the bracket's feasible end (v decreases through the exit)
    REQUIRE(p.violation(p.miss_before_m() + a * dv) <= 0.0);
    const ReturnOptimum ret = optimise_return(p.reference_orbit(), cw_state_at_tca_after_impulse(n, dv, t), window);
    best = std::min(best, dv.norm() + ret.manoeuvre.dv_total_mps);
  }
  return best;
}
}  // namespace

TEST_CASE("Pc restitution plans bring the state to zero under CVODE and keep Pc at TCA below the threshold",
          "[impulsive][restitution][avoidance][cvode]") {
  const auto real = real_conjunction();
  for (double lead_h : {24.0, 1.0}) {
    const PcRestitutionPlan alone = plan_pc_avoidance_then_return(*real->planner, lead_h * 3600, window);
    const PcRestitutionPlan joint = plan_pc_minimum_total(*real->planner, lead_h * 3600, window);
    INFO(lead_h << " h: " << alone.message << " / " << joint.message);
    REQUIRE(alone.status == SolveStatus::ok);
    REQUIRE(joint.status == SolveStatus::ok);
    check_by_cvode(*real->problem, alone);
    check_by_cvode(*real->problem, joint);
  }
}

TEST_CASE("the Pc joint optimum meets the threshold and never costs more than avoidance-only plus its return",
          "[impulsive][restitution][avoidance]") {
  const auto real = real_conjunction();
  for (double lead_h : {72.0, 24.0, 6.0, 1.0}) {
    const double t = lead_h * 3600;
    const PcRestitutionPlan alone = plan_pc_avoidance_then_return(*real->planner, t, window);
    const PcRestitutionPlan joint = plan_pc_minimum_total(*real->planner, t, window);
    INFO(lead_h << " h: alone " << alone.dv_total_mps << " (" << alone.message << "), joint " << joint.dv_total_mps
                << " (" << joint.message << ")");
    REQUIRE(joint.status == SolveStatus::ok);
    CHECK(joint.dv_total_mps <= alone.dv_total_mps);
    // Its avoidance burn costs at least the minimum |dv| (it meets the same requirement).
    CHECK(joint.burn.dv_norm_mps >= alone.burn.dv_norm_mps * (1.0 - 1e-12));
    // Pc re-evaluated from the reported burn with the kernel, independently of the plan's record.
    const Vector2d miss = real->problem->miss_before_m() + real->problem->miss_from_impulse(t) * joint.burn.dv_rtn_mps;
    CHECK(real->problem->violation(miss) <= 0.0);
    CHECK(real->problem->pc(miss).pc <= max_pc);
    CHECK(joint.burn.pc_after <= max_pc);
    // The reported total is the sum of the reported parts.
    CHECK_THAT(joint.dv_total_mps, Catch::Matchers::WithinRel(joint.burn.dv_rtn_mps.norm() +
                                                                  joint.return_optimum.manoeuvre.dv_1_mps.norm() +
                                                                  joint.return_optimum.manoeuvre.dv_2_mps.norm(),
                                                              1e-12));
  }
}

TEST_CASE("the Pc joint optimum matches an independent brute force over directions", "[impulsive][restitution]") {
  const auto real = real_conjunction();
  std::uint64_t seed = 20261214;
  for (double lead_h : {24.0, 1.0}) {
    const double t = lead_h * 3600;
    const PcRestitutionPlan joint = plan_pc_minimum_total(*real->planner, t, window);
    const double brute = brute_force_total(*real->problem, t, seed++);
    INFO(lead_h << " h: joint " << joint.dv_total_mps << ", brute force " << brute << " (" << joint.message << ")");
    REQUIRE(joint.status == SolveStatus::ok);
    CHECK(joint.dv_total_mps <= brute * (1.0 + brute_force_slack_rel));
    CHECK(brute <= joint.dv_total_mps * (1.0 + brute_force_reaches_rel));
  }
}

TEST_CASE("Pc restitution when no burn is needed, and bad input", "[impulsive][restitution][errors]") {
  const auto real = real_conjunction(1e-2);  // Pc 1.6e-3 is already below 1e-2
  const PcRestitutionPlan p = plan_pc_minimum_total(*real->planner, 3600.0, window);
  CHECK(p.status == SolveStatus::ok);
  CHECK(p.burn.status == AvoidanceStatus::not_needed);
  CHECK(p.dv_total_mps == 0.0);
  CHECK(p.return_optimum.manoeuvre.dv_total_mps == 0.0);
  CHECK_THROWS_AS(plan_pc_minimum_total(*real->planner, 0.0, window), invalid_argument);
  CHECK_THROWS_AS(plan_pc_avoidance_then_return(*real->planner, -1.0, window), invalid_argument);
  CHECK_THROWS_AS(plan_pc_minimum_total(*real->planner, 3600.0, ReturnWindow{-1.0, 3600.0}), invalid_argument);
  CHECK_THROWS_AS(plan_pc_minimum_total(*real->planner, 3600.0, ReturnWindow{3600.0, 3600.0}), invalid_argument);
  PcRestitutionOptions even;
  even.null_points = 32;
  CHECK_THROWS_AS(plan_pc_minimum_total(*real->planner, 3600.0, window, even), invalid_argument);
  PcRestitutionOptions few;
  few.boundary_angles = 8;
  CHECK_THROWS_AS(plan_pc_minimum_total(*real->planner, 3600.0, window, few), invalid_argument);
}

TEST_CASE("the burn time of least total is no dearer than any time of its scan", "[impulsive][restitution]") {
  const auto real = real_conjunction();
  const BurnWindow burns{2 * 3600.0, 6 * 3600.0};  // the total swings by 2x with the orbit phase here
  const PcRestitutionPlan best = plan_pc_best_time_by_total(*real->planner, burns, 60.0, window);
  REQUIRE(best.status == SolveStatus::ok);
  CHECK(burns.contains(best.burn.t_before_tca_s));
  // The same grid, recomputed: every time's total is at least the chosen one's.
  const BurnTimeScan scan = burn_time_scan(burns, 60.0, real->problem->reference_orbit().period_s());
  for (long i = 0; i <= scan.count; ++i) {
    const PcRestitutionPlan p = plan_pc_avoidance_then_return(*real->planner, scan.time_s(i), window);
    INFO("t = " << scan.time_s(i) << " s: " << p.dv_total_mps << " against " << best.dv_total_mps << " at "
                << best.burn.t_before_tca_s << " s");
    CHECK(best.dv_total_mps <= p.dv_total_mps);
  }
}
