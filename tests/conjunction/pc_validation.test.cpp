// 2-D Pc on the shared CDMs against the published values: Alfano (2009) via CARA's unit test,
// and CARA's own Pc for 11 real conjunctions (data/cdm, see its READMEs).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"

using namespace cavoid;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

/// CARA's Pc2D_Foster unit test checks the Alfano cases to 1e-3 relative (README).
constexpr double alfano_rel = 1e-3;
/// CARA: "its own values vary by about 1e-8 relative between MATLAB versions and math
/// libraries" (cara-pc/README); our integral is exact to ~1e-12, so the comparison is at 1e-8.
constexpr double cara_rel = 1e-8;
/// MissDist_m and Vrel_mps of expected.csv are printed to 15 significant digits.
constexpr double cara_printed_rel = 1e-12;

const fs::path data_dir(CAVOID_CDM_DATA_DIR);

struct CaraRow {
  std::string file;
  double hbr_m, miss_m, vrel_mps, pc_noadj, pc_tca;
};

std::vector<CaraRow> cara_rows() {
  std::ifstream in(data_dir / "cara-pc" / "expected.csv");
  std::vector<CaraRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream s(line);
    CaraRow r;
    std::string cell[6];
    for (auto& c : cell) std::getline(s, c, ',');
    r.file = cell[0];
    r.hbr_m = std::stod(cell[1]);
    r.miss_m = std::stod(cell[2]);
    r.vrel_mps = std::stod(cell[3]);
    r.pc_noadj = std::stod(cell[4]);
    r.pc_tca = std::stod(cell[5]);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("Alfano (2009) test cases: 2-D Pc to CARA's 1e-3", "[conjunction][pc][validation]") {
  REQUIRE(fs::is_directory(data_dir / "alfano-2009"));
  // HBR [m] and expected Pc from alfano-2009/README.md (CARA's Pc2D_Foster unit test).
  const std::vector<std::pair<double, double>> cases = {{15, 1.46749549e-1}, {4, 6.222267e-3},   {15, 1.00351176e-1},
                                                        {15, 4.9323406e-2},  {10, 4.4487386e-2}, {10, 4.335455e-3},
                                                        {10, 1.58147e-4},    {4, 3.6948008e-2},  {6, 2.90146291e-1},
                                                        {6, 2.90146291e-1},  {4, 2.672026e-3}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "AlfanoTestCase%02zu.cdm", i + 1);
    const Conjunction c = read_conjunction((data_dir / "alfano-2009" / name).string());
    for (MissConvention convention : {MissConvention::projected, MissConvention::cara_pc_circle}) {
      const ConjunctionPc r = conjunction_pc(c, cases[i].first, convention);
      INFO(name << (convention == MissConvention::projected ? " projected" : " PcCircle") << ": Pc " << r.pc.pc
                << ", expected " << cases[i].second);
      REQUIRE(r.pc.converged);
      CHECK_THAT(r.pc.pc, WithinRel(cases[i].second, alfano_rel));
    }
  }
}

TEST_CASE("CARA's real CDMs: Pc2D_NoAdj with PcCircle's miss, Pc2D with the projected miss",
          "[conjunction][pc][validation]") {
  REQUIRE(fs::is_regular_file(data_dir / "cara-pc" / "expected.csv"));
  const auto rows = cara_rows();
  REQUIRE(rows.size() == 11);
  for (const CaraRow& row : rows) {
    const Conjunction c = read_conjunction((data_dir / "cara-pc" / row.file).string());
    const HardBodyRadius hbr = resolve_hard_body_radius(c);
    INFO(row.file);
    CHECK(hbr.source == "comment");
    CHECK(hbr.hbr_m == row.hbr_m);
    const ConjunctionPc cara = conjunction_pc(c, hbr.hbr_m, MissConvention::cara_pc_circle);
    const ConjunctionPc projected = conjunction_pc(c, hbr.hbr_m, MissConvention::projected);
    INFO("PcCircle-style " << cara.pc.pc << " vs Pc2D_NoAdj " << row.pc_noadj << "; projected " << projected.pc.pc
                           << " vs Pc2D " << row.pc_tca);
    REQUIRE(cara.pc.converged);
    REQUIRE(projected.pc.converged);
    CHECK_THAT(cara.geometry.miss_distance_m, WithinRel(row.miss_m, cara_printed_rel));
    CHECK_THAT(cara.geometry.relative_speed_mps, WithinRel(row.vrel_mps, cara_printed_rel));
    CHECK_THAT(cara.pc.pc, WithinRel(row.pc_noadj, cara_rel));
    CHECK_THAT(projected.pc.pc, WithinRel(row.pc_tca, cara_rel));
    CHECK_FALSE(cara.pc.covariance_remediated);
  }
}
