#include "cavoid/avoidance/sweep.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/io/sweep_csv.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("CSV columns are the documented ones - in order", "[sweep][csv]") {
  SweepSettings settings;
  std::ostringstream header;
  write_sweep_csv_header(header, settings);
  CHECK(header.str() ==
        "regime,t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,dv_crosstrack_mps,exit_axis,"
        "dv_intrack_theory_mps,ddv_dt_mps_per_h\n");
  settings.method = SweepMethod::both;
  settings.thruster = find_thruster("solid");
  const auto columns = sweep_csv_columns(settings);
  CHECK(columns.size() == 13);
  CHECK(columns[9] == "dv_nlopt_mps");
  CHECK(columns[10] == "nlopt_rel_gap");
  CHECK(columns[11] == "nlopt_status");
  CHECK(columns[12] == "propellant_kg");
}

TEST_CASE("sweep burn times run from the far end down to the near end", "[sweep]") {
  SweepSettings settings;
  const auto times = sweep_burn_times_s(settings);
  CHECK(times.front() == 72 * 3600.0);
  CHECK(times.back() == 180.0);
  CHECK(times.size() == 4318);
  settings.window = BurnWindow::at(100.0);
  CHECK(sweep_burn_times_s(settings).size() == 1);
}

TEST_CASE("sweep rows carry the closed form - NLopt and propellant", "[sweep]") {
  SweepSettings settings;
  settings.window = {3600, 7200};
  settings.step_s = 600;
  settings.method = SweepMethod::both;
  settings.thruster = find_thruster("cold-gas");
  settings.mass_kg = 100;
  const auto& leo = find_regime("leo");
  const SweepCase c{"leo", leo.orbit(), leo.box};
  std::size_t progress_calls = 0;
  std::vector<SweepRow> rows;
  const std::size_t count = run_sweep(
      c, settings, [&](const SweepRow& row) { rows.push_back(row); },
      [&](std::size_t, std::size_t) { ++progress_calls; });
  CHECK(count == 7);
  REQUIRE(rows.size() == 7);
  CHECK(progress_calls == 7);
  for (const auto& row : rows) {
    REQUIRE(row.nlopt);
    CHECK(row.nlopt->status == SolveStatus::ok);
    // 716.13 m/s = 73 s x 9.81 m/s^2, the cold-gas row of Table 2: the same formula, rounding only.
    CHECK_THAT(*row.propellant_kg,
               WithinRel(propellant_from_initial_mass_kg(row.exact.dv_norm_mps, 716.13, 100), test::closed_form_rel));
  }
  std::ostringstream csv;
  write_sweep_csv_rows(csv, settings, rows);
  std::string first;
  std::getline(std::istringstream(csv.str()), first);
  CHECK(first.rfind("leo,7200,", 0) == 0);
  CHECK(first.find(",ok,") != std::string::npos);
}

TEST_CASE("sweep settings are validated - naming the value", "[sweep][errors]") {
  SweepSettings s;
  s.step_s = 0;
  CHECK_THROWS_WITH(s.validate(), Contains("step_s = 0"));
  s = SweepSettings{};
  s.window.t_min_before_tca_s = 1e6;
  CHECK_THROWS_WITH(s.validate(), Contains("t_min_before_tca_s = 1e+06"));
  s = SweepSettings{};
  s.mass_kg = -2;
  CHECK_THROWS_WITH(s.validate(), Contains("mass_kg = -2"));
}

TEST_CASE("run_sweep streams - each row reaches the sink before the next is computed", "[sweep][stream]") {
  SweepSettings settings;  // 4318 burn times
  const auto& leo = find_regime("leo");
  const SweepCase c{"leo", leo.orbit(), leo.box};
  struct Stop {};
  std::size_t rows_seen = 0, progress_calls = 0;
  // A sink that stops the sweep at its third row: a sweep that collected its rows first
  // would have computed (and reported progress for) all 4318 before the sink saw any.
  CHECK_THROWS_AS(run_sweep(
                      c, settings,
                      [&](const SweepRow&) {
                        if (++rows_seen == 3) throw Stop{};
                      },
                      [&](std::size_t, std::size_t) { ++progress_calls; }),
                  Stop);
  CHECK(rows_seen == 3);
  CHECK(progress_calls == 2);
  // Rows arrive in burn-time order, the same as sweep_burn_times_s.
  settings.window = {3600, 7200};
  settings.step_s = 900;
  std::vector<double> streamed;
  run_sweep(c, settings, [&](const SweepRow& row) { streamed.push_back(row.t_before_tca_s); });
  CHECK(streamed == sweep_burn_times_s(settings));
}

TEST_CASE("a sweep beyond max_sweep_points is refused up front - with the count and the limit",
          "[sweep][errors][limits]") {
  SweepSettings s;
  s.step_s = 0.0026;  // 72 h in 2.6 ms steps, 99.6 million rows per regime (t_min included)
  CHECK_THROWS_AS(s.validate(), cavoid::invalid_argument);
  CHECK_THROWS_WITH(s.validate(),
                    Contains("step_s = 0.0026") && Contains("99623078") && Contains("more than the limit of 10000000"));
  // Exactly at the limit is allowed: 1e7 points, the first and the last included.
  s.window = {1.0, 1.0 + (static_cast<double>(max_sweep_points) - 1.0)};
  s.step_s = 1.0;
  CHECK(s.point_count() == max_sweep_points);
  s.window.t_max_before_tca_s += 1.0;
  CHECK_THROWS_WITH(s.validate(), Contains("10000001"));
  // A step below the rounding of the burn times would write the same time again and again.
  s = SweepSettings{};
  s.window = {1e12, 1e12 + 1.0};
  s.step_s = 1e-5;
  CHECK_THROWS_WITH(s.validate(), Contains("too small to separate burn times"));
}

TEST_CASE("run_sweep fails clearly on inputs that overflow inside - before any row", "[sweep][errors][finite]") {
  const auto& leo = find_regime("leo");
  SweepSettings settings;
  settings.window = {3600, 7200};
  settings.step_s = 600;
  std::size_t rows = 0;
  const auto count = [&](const SweepRow&) { ++rows; };
  // cavoid-sweep --earth-radius-km 1e100: a^3 overflows, n = 0; once every row was inf/nan.
  const SweepCase huge{"leo", CircularOrbit::from_altitude(800e3, 1e103, leo.orbit().mu_m3ps2), leo.box};
  CHECK_THROWS_WITH(run_sweep(huge, settings, count), Contains("mean motion"));
  // The box must be smaller than the orbit.
  const SweepCase wide{"leo", leo.orbit(), ProximityBox{Vector3d(1e7, 1e3, 1e3)}};
  CHECK_THROWS_WITH(run_sweep(wide, settings, count), Contains("not smaller than the orbit radius"));
  const SweepCase c{"leo", leo.orbit(), leo.box};
  // --from-h 1e151: n t = 3.7e151 rad has no correct digit (once dv_min = 0 was written).
  settings.window = {3600, 1e151 * 3600};
  settings.step_s = 1e160;
  CHECK_THROWS_WITH(run_sweep(c, settings, count), Contains("orbit phase n t") && Contains("sweep leo"));
  // --from-h 1e-300 --to-h 1e-300: dv ~ p / t is far beyond the speed of light.
  settings.window = BurnWindow::at(1e-300 * 3600);
  CHECK_THROWS_WITH(run_sweep(c, settings, count), Contains("speed of light"));
  CHECK(rows == 0);
}

TEST_CASE("every number of a sweep row is finite - over seeded random orbits, boxes and burn times",
          "[sweep][finite][property]") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  int refused = 0, finite = 0;
  for (int i = 0; i < 2000; ++i) {
    const CircularOrbit orbit{log_uniform(1e3, 4e8), log_uniform(1e-3, 1.4e20)};
    const ProximityBox box{Vector3d(log_uniform(1e-6, 1e6), log_uniform(1e-6, 1e6), log_uniform(1e-6, 1e6))};
    const double t = log_uniform(1e-12, 1e12);
    try {
      const auto m = box_exit_min_dv(orbit, t, box);
      INFO("a = " << orbit.semi_major_axis_m << " mu = " << orbit.mu_m3ps2 << " t = " << t);
      CHECK(m.dv_mps.allFinite());
      CHECK(std::isfinite(m.ddv_dt_mps_per_s));
      CHECK(m.dv_norm_mps < speed_of_light_mps);
      ++finite;
    } catch (const cavoid::invalid_argument&) {
      ++refused;  // a box wider than the orbit, a phase beyond 1e9 rad, dv >= c, or an overflow
    }
  }
  INFO(finite << " finite, " << refused << " refused");
  CHECK(finite > 100);   // the family is not all refusals
  CHECK(refused > 100);  // ... nor all accepted: the checks are exercised
}

TEST_CASE("the CSV writer refuses a non-finite number - naming the column", "[sweep][csv][finite]") {
  const SweepSettings settings;
  SweepRow row{"leo", 3600.0, {}, 1.0, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  row.exact.dv_mps = Vector3d(0.1, 0.2, 0.0);
  row.exact.dv_norm_mps = std::numeric_limits<double>::quiet_NaN();
  row.exact.exit_axis = Axis::intrack;
  row.exact.ddv_dt_mps_per_s = 0.0;
  std::ostringstream csv;
  CHECK_THROWS_AS(write_sweep_csv_row(csv, settings, row), cavoid::io_error);
  CHECK_THROWS_WITH(write_sweep_csv_row(csv, settings, row), Contains("dv_min_mps") && Contains("nan"));
  // Eq. (6)'s +inf (in-track thrust cannot reach the face) is an empty cell, not "inf".
  row.exact.dv_norm_mps = 0.3;
  row.dv_intrack_theory_mps = std::numeric_limits<double>::infinity();
  std::ostringstream ok;
  write_sweep_csv_row(ok, settings, row);
  CHECK(ok.str().find("inf") == std::string::npos);
  CHECK(ok.str().find("intrack,,") != std::string::npos);
}
