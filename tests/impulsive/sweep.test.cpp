#include "cavoid/impulsive/sweep.hpp"

#include <catch2/catch.hpp>
#include <sstream>

#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/io/sweep_csv.hpp"

using namespace cavoid;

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
  const auto rows = run_sweep(c, settings, [&](std::size_t, std::size_t) { ++progress_calls; });
  REQUIRE(rows.size() == 7);
  CHECK(progress_calls == 7);
  for (const auto& row : rows) {
    REQUIRE(row.nlopt);
    CHECK(row.nlopt->status == SolveStatus::ok);
    CHECK(*row.propellant_kg == Approx(propellant_from_initial_mass_kg(row.exact.dv_norm_mps, 716.13, 100)));
  }
  std::ostringstream csv;
  write_sweep_csv_rows(csv, settings, rows);
  std::string first;
  std::getline(std::istringstream(csv.str()), first);
  CHECK(first.rfind("leo,7200,", 0) == 0);
  CHECK(first.find(",ok,") != std::string::npos);
}

TEST_CASE("sweep settings are validated - naming the value", "[sweep][errors]") {
  using Catch::Matchers::Contains;
  SweepSettings s;
  s.step_s = 0;
  CHECK_THROWS_WITH(s.validate(), Contains("step_s = 0"));
  s = SweepSettings{};
  s.window.t_min_before_tca_s = 1e6;
  CHECK_THROWS_WITH(s.validate(), Contains("t_min_before_tca_s = 1000000"));
  s = SweepSettings{};
  s.mass_kg = -2;
  CHECK_THROWS_WITH(s.validate(), Contains("mass_kg = -2"));
}
