// Reliability of the planning layer: several-file plans refuse unidentifiable or far-apart
// conjunctions, burn times beyond the phase limit are refused (also when no burn is needed),
// and a minimum burn beyond the orbit's escape margin is a failed row, never a number.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/several_conjunctions.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/core/errors.hpp"

using namespace cavoid;
using Catch::Matchers::Contains;

namespace {

Conjunction cara(const char* name) {
  Conjunction c = read_conjunction((std::filesystem::path(CAVOID_CDM_DATA_DIR) / "cara-pc" / name).string());
  c.source = name;
  return c;
}

const char* const metop = "000038771_conj_000030802_20201216_182131_20201215_171306.cdm";

}  // namespace

TEST_CASE("several conjunctions: identity by designator, else name, else refused; TCAs within 10 days",
          "[avoidance][reliability]") {
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  Conjunction a = cara(metop), b = cara(metop);
  b.source = "second.cdm";
  CHECK_NOTHROW(several_conjunctions({a, b}, {10.0, 10.0}, req, 1));
  // Empty designators: compared by name (warned), different names refused, no names refused.
  a.object1.designator.clear(), b.object1.designator.clear();
  const SeveralConjunctions by_name = several_conjunctions({a, b}, {10.0, 10.0}, req, 1);
  CHECK(by_name.warnings.size() == 1);
  b.object1.name = "SOMETHING-ELSE";
  CHECK_THROWS_WITH(several_conjunctions({a, b}, {10.0, 10.0}, req, 1), Contains("OBJECT_NAME"));
  a.object1.name.clear(), b.object1.name.clear();
  CHECK_THROWS_WITH(several_conjunctions({a, b}, {10.0, 10.0}, req, 1),
                    Contains("neither an OBJECT_DESIGNATOR nor an OBJECT_NAME"));
  // TCAs 1000 years apart (accepted before).
  Conjunction far = cara(metop);
  far.source = "far.cdm";
  far.tca_utc = "3020-12-16T18:21:31.413";
  CHECK_THROWS_WITH(several_conjunctions({cara(metop), far}, {10.0, 10.0}, req, 1), Contains("days apart"));
}

TEST_CASE("burn times beyond the phase limit are refused, also when no burn is needed", "[avoidance][reliability]") {
  const AvoidanceProblem needed(cara(metop), 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const ExactAvoidancePlanner planner(needed);
  CHECK_THROWS_WITH(planner.plan_at(1e300), Contains("orbit phase"));
  // A requirement already met: plan_at(1e300) was "not_needed, dv 0".
  const AvoidanceProblem met(cara(metop), 10.0, AvoidanceRequirement::pc_at_most(0.5), 1);
  CHECK_THROWS_AS(ExactAvoidancePlanner(met).plan_at(1e300), cavoid::invalid_argument);
  CHECK(ExactAvoidancePlanner(met).plan_at(3600.0).status == PlanStatus::not_needed);
}

TEST_CASE("a minimum burn beyond the escape margin is a failed row", "[avoidance][reliability]") {
  // HBR 1e150 m: the burn would be 1.5e145 m/s (printed before, with status uncertified).
  const AvoidanceProblem huge(cara(metop), 1e150, AvoidanceRequirement::pc_at_most(1e-4), 1);
  const AvoidanceBurn b = ExactAvoidancePlanner(huge).plan_at(6 * 3600.0);
  CHECK(b.status == PlanStatus::failed);
  CHECK_THAT(b.message, Contains("escape margin"));
  // An ordinary one is untouched.
  const AvoidanceProblem normal(cara(metop), 10.0, AvoidanceRequirement::pc_at_most(1e-4), 1);
  CHECK(ExactAvoidancePlanner(normal).plan_at(6 * 3600.0).status == PlanStatus::ok);
}
