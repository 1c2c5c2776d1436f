#include "cavoid/avoidance/pc_manoeuvre.hpp"

#include <catch2/catch.hpp>

#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// The feasible set {v <= 0} is not convex (the complement of a convex set): at a fixed burn
/// time there are usually two local minima (two sides of the Pc contour), and NLopt's
/// default 2 random starts end in the worse one in about a third of these cases. 16 starts
/// find the global one in every case here; the exact planner needs no starts.
NloptOptions with_starts(int fixed, int per_burn_time) {
  NloptOptions o;
  o.starts_per_branch = fixed;
  o.starts_per_burn_time = per_burn_time;
  return o;
}
const NloptOptions many_starts = with_starts(16, 4);
}  // namespace

TEST_CASE("exact Pc-sized burn agrees with NLopt on the PcCriterion", "[impulsive][avoidance][nlopt]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  for (auto req : {AvoidanceRequirement::pc_at_most(1e-4), AvoidanceRequirement::pc_at_most(1e-7),
                   AvoidanceRequirement::miss_at_least(800.0)}) {
    for (int object : {1, 2}) {
      const AvoidanceProblem p(c, 10.0, req, object);
      const ExactAvoidancePlanner exact(p);
      for (double t : {300.0, 2000.0, 3 * 3600.0, 30 * 3600.0}) {
        const AvoidanceBurn e = exact.plan_at(t);
        const NloptResult n = solve_avoidance_nlopt(p, BurnWindow::at(t), 100.0, many_starts);
        INFO("object " << object << ", t = " << t << ": exact " << e.dv_norm_mps << " (" << e.message << "), nlopt "
                       << n.dv_norm_mps << " (" << n.message << ")");
        REQUIRE(e.status == AvoidanceStatus::ok);
        REQUIRE(n.status == SolveStatus::ok);
        CHECK(test::close(n.dv_norm_mps, e.dv_norm_mps, test::nlopt_vs_exact_rel));
        // Same direction too (the minimum is unique here).
        CHECK((n.dv_mps - e.dv_rtn_mps).norm() <= 1e-3 * e.dv_norm_mps);
      }
    }
  }
}

TEST_CASE("exact best burn time in a window agrees with NLopt over the window", "[impulsive][avoidance][nlopt]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const BurnWindow w{1800, 3 * 3600};
  const AvoidanceBurn e = ExactAvoidancePlanner(p).best_in(w, 60);
  const NloptResult n = solve_avoidance_nlopt(p, w, 100.0, many_starts);
  INFO("exact " << e.dv_norm_mps << " at " << e.t_before_tca_s << " s; nlopt " << n.dv_norm_mps << " at "
                << n.t_before_tca_s << " s (" << n.message << ")");
  REQUIRE(n.status == SolveStatus::ok);
  CHECK(test::close(n.dv_norm_mps, e.dv_norm_mps, test::nlopt_vs_exact_rel));
}

TEST_CASE("sweep rows go from the earliest burn to the latest, with propellant", "[impulsive][avoidance]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(20, 0, 15), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const AvoidanceProblem p(c, 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const ExactAvoidancePlanner planner(p);
  std::vector<AvoidanceSweepRow> rows;
  const PropellantModel prop{find_thruster("monopropellant"), 100.0};
  sweep_avoidance(planner, BurnWindow{3600, 7200}, 1000, prop, [&](const AvoidanceSweepRow& r) { rows.push_back(r); });
  REQUIRE(rows.size() == 5);  // 7200, 6200, 5200, 4200, 3600
  CHECK(rows.front().burn.t_before_tca_s == 7200);
  CHECK(rows.back().burn.t_before_tca_s == 3600);
  REQUIRE(rows[0].propellant_kg);
  CHECK(test::close(*rows[0].propellant_kg, prop.propellant_kg(rows[0].burn.dv_norm_mps), 1e-15));
  rows.clear();
  sweep_avoidance(planner, BurnWindow::at(6 * 3600.0), 60, std::nullopt,
                  [&](const AvoidanceSweepRow& r) { rows.push_back(r); });
  CHECK(rows.size() == 1);
}
