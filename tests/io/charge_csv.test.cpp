#include "cavoid/io/charge_csv.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/electrostatic/wang_schaub_cases.hpp"

using namespace cavoid;

namespace {
std::size_t fields_in(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
}  // namespace

TEST_CASE("cavoid-charge CSV: every row has as many fields as its header", "[io][charge]") {
  const ChargeSchedule s =
      plan_three_phase(wang_schaub::eq65_state(), wang_schaub::eq64_pair(), wang_schaub::eq64_request());
  std::ostringstream plan;
  CsvWriter csv(plan);
  write_charge_plan_header(csv);
  ChargePlanRow row;
  row.schedule = &s, row.kind = "ideal";
  write_charge_plan_row(csv, row);
  row.sphere_radius_m = 1.0, row.optimum_on_edge = "no", row.debye_length_m = 50.0;
  write_charge_plan_row(csv, row);
  const auto lines = lines_of(plan.str());
  REQUIRE(lines.size() == 3);
  CHECK(fields_in(lines[0]) == charge_plan_columns().size());
  CHECK(fields_in(lines[1]) == charge_plan_columns().size());
  CHECK(fields_in(lines[2]) == charge_plan_columns().size());
  CHECK(lines[0].rfind("t_A_s,t_B_s,t_II_s,t_III_s,mu_I_m3ps2", 0) == 0);

  std::ostringstream trajectory;
  CsvWriter t(trajectory);
  write_charge_trajectory_header(t);
  write_charge_trajectory_row(t, EncounterSample{1.0, 2, s.at_A, Vector3d(1, 2, 3), Vector3d(4, 5, 6)});
  const auto tl = lines_of(trajectory.str());
  REQUIRE(tl.size() == 2);
  CHECK(fields_in(tl[1]) == charge_trajectory_columns().size());

  std::ostringstream d, mu;
  CsvWriter dc(d), mc(mu);
  write_impact_parameter_sweep_header(dc);
  write_impact_parameter_sweep_row(dc, ImpactParameterPoint{1.0, true, 1e-12, -2e-12, SweepPointStatus::ok, "", 1.0});
  write_mu_I_sweep_header(mc);
  write_mu_I_sweep_row(mc, MuIPoint{0.01, s, SweepPointStatus::ok, ""});
  CHECK(fields_in(lines_of(d.str())[1]) == impact_parameter_sweep_columns().size());
  CHECK(fields_in(lines_of(mu.str())[1]) == mu_I_sweep_columns().size());
}
