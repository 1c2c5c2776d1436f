#include "cavoid/electrostatic/encounter_flight.hpp"

#include <catch2/catch.hpp>

#include "cavoid/electrostatic/wang_schaub_cases.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;

namespace {
/// Positions rebuilt from the barycentre: rounding of sums of metre-sized terms [m].
constexpr double rebuild_abs_m = 1e-12;
}  // namespace

TEST_CASE("the encounter: drift, three phases, coast, with both craft about a uniform barycentre",
          "[charge][encounter]") {
  TwoCraftState initial = wang_schaub::eq65_state();
  initial.r1_m = Vector3d(1, -2, 0.5);  // an arbitrary offset and barycentre velocity
  initial.v1_mps = Vector3d(0.001, 0.002, 0);
  initial.r2_m += initial.r1_m;
  initial.v2_mps += initial.v1_mps;
  const ChargedPair pair{40, 70};
  const ChargeSchedule s = plan_three_phase(initial, pair, wang_schaub::eq64_request(-0.01));
  const Barycentre cm = barycentre_of(initial, pair);
  const double dt = 7.0;
  double count = 0;
  int last_phase = 0;
  double last_t = -1.0;
  fly_encounter(initial, pair, s, 50.0, dt, [&](const EncounterSample& x) {
    count += 1;
    INFO("sample " << count << " t = " << x.t_s << " phase " << x.phase);
    CHECK(x.t_s >= last_t);  // time order
    CHECK(x.phase >= last_phase);
    last_t = x.t_s, last_phase = x.phase;
    // r2 - r1 is the relative state; the mass-weighted mean moves uniformly.
    CHECK(((x.r2_m - x.r1_m) - x.relative.r_m).norm() <= rebuild_abs_m);
    const Vector3d mean = (pair.m1_kg * x.r1_m + pair.m2_kg * x.r2_m) / (pair.m1_kg + pair.m2_kg);
    CHECK((mean - (cm.r0_m + cm.v_mps * x.t_s)).norm() <= rebuild_abs_m);
    if (x.phase == 0) {
      CHECK(((x.relative.r_m - initial.relative().r_m) - x.t_s * initial.relative().v_mps).norm() <= rebuild_abs_m);
    }
  });
  CHECK(last_phase == 4);
  // The documented count is an upper bound within a few samples.
  const double predicted = encounter_sample_count(s, dt);
  INFO("samples " << count << ", predicted " << predicted);
  CHECK(count <= predicted);
  CHECK(count >= predicted - 12);
  CHECK_THROWS_AS(fly_encounter(initial, pair, s, 50.0, 0.0, [](const EncounterSample&) {}), cavoid::invalid_argument);
}
