#include "cavoid/conjunction/cdm.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "cavoid/core/errors.hpp"
#include "conjunction/cdm_fixture.hpp"

using namespace cavoid;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

const char* const fixture_name = "fixture.cdm";

/// The real and reference CDMs of data/cdm (CARA's and Alfano's; not the fixtures).
std::vector<fs::path> shared_cdm_files() {
  std::vector<fs::path> files;
  const fs::path root(CAVOID_CDM_DATA_DIR);
  for (const char* set : {"cara-pc", "alfano-2009"}) {
    for (const auto& e : fs::directory_iterator(root / set)) {
      if (e.is_regular_file() && e.path().extension() == ".cdm") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The value text of the `occurrence`-th `KEY = value [unit]` line.
std::string value_text(const std::string& text, const std::string& key, int occurrence = 1) {
  const int n = test::line_number(text, key, occurrence);
  REQUIRE(n > 0);
  std::string line = test::lines_of(text)[static_cast<std::size_t>(n - 1)];
  line = line.substr(line.find('=') + 1);
  if (const auto open = line.find('['); open != std::string::npos) line = line.substr(0, open);
  const auto b = line.find_first_not_of(" \t\r");
  const auto e = line.find_last_not_of(" \t\r");
  return line.substr(b, e - b + 1);
}

/// Half a unit in the last printed digit of a number as written ("148" -> 0.5,
/// "-6.481656828009565743e+02" -> 0.5e-16).
double half_last_digit(const std::string& number) {
  const auto e = number.find_first_of("eE");
  const std::string mantissa = number.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(number.substr(e + 1));
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

bool is_finite(const Conjunction& c) {
  for (const auto* o : {&c.object1, &c.object2}) {
    if (!o->r_m.allFinite() || !o->v_mps.allFinite() || !o->covariance_rtn.allFinite()) return false;
    if (o->hbr_m && !std::isfinite(*o->hbr_m)) return false;
  }
  return !c.hbr_comment_m || std::isfinite(*c.hbr_comment_m);
}

bool is_finite(const Cdm& c) {
  for (const auto* o : {&c.object1, &c.object2}) {
    if (!o->position_km.allFinite() || !o->velocity_kmps.allFinite() || !o->covariance.allFinite()) return false;
  }
  for (const auto& x : {c.miss_distance_m, c.relative_speed_mps, c.collision_probability, c.hbr_comment_m}) {
    if (x && !std::isfinite(*x)) return false;
  }
  for (const auto& v : {c.relative_position_rtn_m, c.relative_velocity_rtn_mps}) {
    if (v && !v->allFinite()) return false;
  }
  return true;
}

/// Object 2 relative to object 1 in object 1's RTN frame: position [m], velocity [m/s].
std::pair<Vector3d, Vector3d> relative_rtn(const Conjunction& c) {
  const Vector3d r = c.object1.r_m.normalized();
  const Vector3d n = c.object1.r_m.cross(c.object1.v_mps).normalized();
  Matrix3d m;
  m.row(0) = r.transpose();
  m.row(1) = n.cross(r).transpose();
  m.row(2) = n.transpose();
  return {m * (c.object2.r_m - c.object1.r_m), m * (c.object2.v_mps - c.object1.v_mps)};
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& fragment) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
}

Conjunction read_text(const std::string& text) { return conjunction_from_cdm(parse_cdm(text, fixture_name)); }

/// The message must name the source, the line and the key: "fixture.cdm:<line>: <KEY>".
void require_rejected(const std::string& text, const std::string& where, const std::string& what) {
  INFO("expected: " << where << " ... " << what);
  try {
    (void)read_text(text);
    FAIL("accepted");
  } catch (const cavoid::invalid_argument& e) {
    const std::string msg = e.what();
    INFO("message: " << msg);
    CHECK(msg.rfind(where, 0) == 0);
    CHECK(msg.find(what) != std::string::npos);
  }
}

std::string at(const std::string& text, const std::string& key, int occurrence = 1) {
  return std::string(fixture_name) + ":" + std::to_string(test::line_number(text, key, occurrence)) + ": " + key + ": ";
}

}  // namespace

// ---- The real files ------------------------------------------------------------------

TEST_CASE("every CDM in the shared data reads, and its states give its MISS_DISTANCE", "[cdm]") {
  const auto files = shared_cdm_files();
  REQUIRE(!files.empty());
  CHECK(files.size() == 22);  // 11 Alfano + 11 CARA
  for (const auto& f : files) {
    INFO(f.string());
    const std::string text = slurp(f);
    const Cdm cdm = read_cdm_file(f.string());
    const Conjunction c = conjunction_from_cdm(cdm);
    CHECK(c.ref_frame == "EME2000");
    CHECK(c.source == f.string());
    CHECK(is_finite(c));
    // MISS_DISTANCE and the positions are rounded where printed: the recomputed distance
    // may differ by half the last digit of MISS_DISTANCE plus the rounding of the two
    // positions (half a last digit per component and object, sqrt(3) over the norm).
    double position_rounding_m = 0;
    for (const char* key : {"X", "Y", "Z"}) {
      for (int occurrence : {1, 2}) {
        position_rounding_m = std::max(position_rounding_m, 1000 * half_last_digit(value_text(text, key, occurrence)));
      }
    }
    const double miss_tolerance_m =
        half_last_digit(value_text(text, "MISS_DISTANCE")) + std::sqrt(3.0) * 2 * position_rounding_m;
    const double miss_m = (c.object2.r_m - c.object1.r_m).norm();
    CHECK_THAT(miss_m, WithinAbs(*cdm.miss_distance_m, miss_tolerance_m));
    CHECK(c.hbr_comment_m.has_value());
  }
}

TEST_CASE("CARA's CDMs: the RTN relative state in the file is the states' (frames and units agree)", "[cdm]") {
  const auto files = shared_cdm_files();
  REQUIRE(!files.empty());
  int checked = 0;
  for (const auto& f : files) {
    if (f.parent_path().filename() != "cara-pc") continue;
    INFO(f.string());
    const std::string text = slurp(f);
    const Cdm cdm = read_cdm_file(f.string());
    const Conjunction c = conjunction_from_cdm(cdm);
    const auto [dr, dv] = relative_rtn(c);
    // Printed to 0.1 m and 0.1 m/s: half a digit, the state rounding is 1e-13 km.
    for (int i = 0; i < 3; ++i) {
      const char* axis[] = {"R", "T", "N"};
      CHECK_THAT(dr[i], WithinAbs((*cdm.relative_position_rtn_m)[i],
                                  half_last_digit(value_text(text, std::string("RELATIVE_POSITION_") + axis[i]))));
      CHECK_THAT(dv[i], WithinAbs((*cdm.relative_velocity_rtn_mps)[i],
                                  half_last_digit(value_text(text, std::string("RELATIVE_VELOCITY_") + axis[i]))));
    }
    ++checked;
  }
  CHECK(checked == 11);
}

TEST_CASE("CARA's CDMs: HBR, miss distance and relative speed are CARA's (expected.csv)", "[cdm]") {
  const fs::path csv = fs::path(CAVOID_CDM_DATA_DIR) / "cara-pc/expected.csv";
  REQUIRE(fs::exists(csv));
  std::istringstream in(slurp(csv));
  std::string row;
  std::getline(in, row);
  REQUIRE(row.rfind("file,HBR_m,MissDist_m,Vrel_mps,", 0) == 0);
  int checked = 0;
  while (std::getline(in, row)) {
    std::vector<std::string> cells;
    std::istringstream cols(row);
    for (std::string cell; std::getline(cols, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() >= 4);
    INFO(cells[0]);
    const Conjunction c = read_conjunction((csv.parent_path() / cells[0]).string());
    CHECK(*c.hbr_comment_m == std::stod(cells[1]));
    // CARA computed these from the same states in double precision and printed 15 digits;
    // the difference of two 7e6 m positions carries a few ulps of |r| (two orders of
    // operations: km then m, or m then difference).
    constexpr double cara_printed_rel = 1e-13, eps = 2.220446049250313e-16, ulps = 4;
    const double miss = std::stod(cells[2]), speed = std::stod(cells[3]);
    CHECK_THAT((c.object2.r_m - c.object1.r_m).norm(),
               WithinAbs(miss, cara_printed_rel * miss + ulps * eps * c.object1.r_m.norm()));
    CHECK_THAT((c.object2.v_mps - c.object1.v_mps).norm(),
               WithinAbs(speed, cara_printed_rel * speed + ulps * eps * c.object1.v_mps.norm()));
    ++checked;
  }
  CHECK(checked == 11);
}

TEST_CASE("spot values of two real CDMs, read by eye from the files", "[cdm]") {
  const fs::path root(CAVOID_CDM_DATA_DIR);
  REQUIRE(fs::is_directory(root));
  SECTION("CARA, METOP-B against FENGYUN 1C DEB") {
    const Cdm cdm =
        read_cdm_file((root / "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm").string());
    CHECK(cdm.version == "1.0");
    CHECK(cdm.originator == "CARA");
    CHECK(cdm.message_for == "METOP-B");
    CHECK(cdm.message_id == "000038771_conj_000030802_20201216_182131_20201215_171306");
    CHECK(cdm.tca == "2020-12-16T18:21:31.413");
    CHECK(*cdm.miss_distance_m == 148.0);
    CHECK(*cdm.relative_speed_mps == 1390.0);
    CHECK((*cdm.relative_position_rtn_m)[0] == 36.3);
    CHECK((*cdm.relative_velocity_rtn_mps)[2] == 1384.8);
    CHECK(*cdm.collision_probability == 1.559e-03);
    CHECK(cdm.collision_probability_method == "FOSTER-1992");
    CHECK(*cdm.hbr_comment_m == 10.0);
    CHECK(cdm.object1.object_designator == "000038771");
    CHECK(cdm.object1.object_name == "METOP-B");
    CHECK(cdm.object1.international_designator == "2012-049A");
    CHECK(cdm.object1.maneuverable == "N/A");
    CHECK(cdm.object2.object_name == "FENGYUN 1C DEB");
    CHECK(cdm.object1.position_km[0] == -6.481656828009565743e+02);
    CHECK(cdm.object2.velocity_kmps[1] == 4.499120561210834701e+00);
    CHECK(cdm.object1.covariance(0, 0) == 7.683243528714081449e+00);
    CHECK(cdm.object1.covariance(1, 0) == 1.476660904279487063e+01);
    CHECK(cdm.object1.covariance(0, 1) == 1.476660904279487063e+01);
    CHECK(cdm.object1.covariance(5, 5) == 5.451033902700000245e-06);
    CHECK_FALSE(cdm.object1.has_drag_row);
    CHECK(cdm.object1.od_parameters.find("OBS_USED")->value == "1535");
    CHECK(cdm.object1.od_parameters.find("RESIDUALS_ACCEPTED")->unit == "%");
    CHECK(cdm.object1.additional_parameters.find("SEDR")->value == "0.000017");
    CHECK(cdm.object1.metadata.find("GRAVITY_MODEL")->value == "EGM-96: 36D 36O");
    // Comments kept in their blocks, as written.
    CHECK(cdm.relative.comments == std::vector<std::string>{"SCREENING_OPTION = Covariance"});
    CHECK(cdm.object1.metadata.comments == std::vector<std::string>{"HBR = 10 [m]"});
    CHECK(cdm.object1.state_vector.comments.size() == 3);
    const Conjunction c = conjunction_from_cdm(cdm);
    CHECK(c.object1.r_m[0] == -6.481656828009565743e+02 * 1000);
    CHECK(c.object1.v_mps[0] == 4.982512113448007263e+00 * 1000);
    CHECK(c.object1.designator == "000038771");
    CHECK(c.object2.name == "FENGYUN 1C DEB");
    CHECK(c.warnings.empty());
    // CARA's MissDist_m for this case, expected.csv: 147.814904018254.
    constexpr double cara_printed_rel = 1e-13;  // 15 significant digits in expected.csv
    CHECK_THAT((c.object2.r_m - c.object1.r_m).norm(), WithinRel(147.814904018254, cara_printed_rel));
  }
  SECTION("Alfano case 01: drag and SRP rows, NaN OD parameters, velocities labelled [m]") {
    const Cdm cdm = read_cdm_file((root / "alfano-2009/AlfanoTestCase01.cdm").string());
    CHECK(cdm.message_id == "A09_case_01");
    CHECK(*cdm.miss_distance_m == 5.049717);
    CHECK(*cdm.hbr_comment_m == 15.0);
    CHECK(cdm.object1.position_km[1] == 41874.155870);
    CHECK(cdm.object2.position_km[2] == 0.005);
    CHECK(cdm.object1.covariance(1, 1) == 6.496749385722737e+03);
    CHECK(cdm.object1.covariance(5, 5) == 3.390390010767800e-09);
    CHECK(cdm.object1.has_drag_row);
    CHECK(cdm.object1.has_srp_row);
    CHECK_FALSE(cdm.object1.has_thrust_row);
    CHECK(cdm.object1.covariance(6, 6) == 1e-12);
    CHECK(cdm.object2.covariance(7, 7) == 1e-12);
    CHECK(cdm.object1.od_parameters.find("OBS_USED")->value == "NaN");
    CHECK((*cdm.relative_velocity_rtn_mps)[0] == -0.009963);
    CHECK(has_warning(cdm.warnings, "AlfanoTestCase01.cdm:11: RELATIVE_VELOCITY_R: unit [m] for a velocity"));
    CHECK(has_warning(cdm.warnings, "AlfanoTestCase01.cdm:14: COMMENT HBR: no unit"));
    CHECK(has_warning(cdm.warnings, "RECOMMENDED_OD_SPAN (line 32)"));
    // Its relative position is object 1 relative to object 2: the opposite of the standard.
    const Conjunction c = conjunction_from_cdm(cdm);
    CHECK(has_warning(c.warnings, "RELATIVE_POSITION_R/T/N"));
    CHECK(has_warning(c.warnings, "the opposite sign"));
    const auto [dr, dv] = relative_rtn(c);
    constexpr double alfano_state_rounding_m = 2e-3;  // positions printed to 1e-6 km, two objects, 3 axes
    CHECK_THAT(dr[2], WithinAbs(-(*cdm.relative_position_rtn_m)[2], alfano_state_rounding_m));
  }
}

TEST_CASE("the XML twin of a CARA CDM reads exactly as the KVN", "[cdm]") {
  const fs::path kvn =
      fs::path(CAVOID_CDM_DATA_DIR) / "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm";
  const fs::path xml =
      fs::path(CAVOID_CDM_DATA_DIR) / "fixtures/xml/000038771_conj_000030802_20201216_182131_20201215_171306.xml";
  const Cdm from_xml = read_cdm_file(xml.string());
  CHECK(from_xml.object1.object_name == "METOP-B");
  CHECK(from_xml.object2.covariance(5, 5) > 0);
  CHECK(*from_xml.hbr_comment_m == 10.0);
  CHECK(from_xml.warnings.empty());
  const Cdm from_kvn = read_cdm_file(kvn.string());
  CHECK(from_xml == from_kvn);
  const Conjunction a = conjunction_from_cdm(from_xml), b = conjunction_from_cdm(from_kvn);
  CHECK(a.object1.r_m == b.object1.r_m);
  CHECK(a.object2.covariance_rtn == b.object2.covariance_rtn);
  // And an XML edit shows up: the comparison can fail.
  std::string text = slurp(xml);
  const std::string cr_r = "<CR_R units=\"m**2\">7.683243528714081449e+00";
  REQUIRE(text.find(cr_r) != std::string::npos);
  text.replace(text.find(cr_r), cr_r.size(), "<CR_R units=\"m**2\">7.683243528714091449e+00");
  CHECK_FALSE(parse_cdm(text, "edited.xml") == from_kvn);
}

TEST_CASE("XML CDM 2.0 inside an <ndm>, with HBR keywords, reads as its KVN", "[cdm]") {
  // The fixture as a 2.0 message with HBR keywords, then each KVN line as an XML element
  // (`KEY = value [unit]` -> `<KEY units="unit">value</KEY>`) in the NDM/XML nesting.
  std::string kvn = test::with_line(test::cdm_fixture_kvn(), "CCSDS_CDM_VERS", "CCSDS_CDM_VERS = 2.0");
  kvn = test::with_line(kvn, "MASS", "MASS = 250 [kg]\nHBR = 5.0 [m]");
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ndm>\n<cdm id=\"CCSDS_CDM_VERS\" version=\"2.0\">\n";
  xml += "<header>\n";
  bool in_segment = false;
  for (const std::string& line : test::lines_of(kvn)) {
    if (test::line_has_key(line, "CCSDS_CDM_VERS")) continue;
    if (test::line_has_key(line, "COMMENT")) {
      xml += "<COMMENT>" + line.substr(8) + "</COMMENT>\n";
      continue;
    }
    std::string key = line.substr(0, line.find_first_of(" ="));
    std::string rest = line.substr(line.find('=') + 1);
    std::string unit;
    if (const auto open = rest.find('['); open != std::string::npos) {
      unit = rest.substr(open + 1, rest.find(']') - open - 1);
      rest = rest.substr(0, open);
    }
    if (key == "TCA") xml += "</header>\n<body>\n<relativeMetadataData>\n";
    if (key == "OBJECT") {
      xml += in_segment ? "</data></segment>\n" : "</relativeMetadataData>\n";
      xml += "<segment><metadata>\n";
      in_segment = true;
    }
    if (key == "TIME_LASTOB_START") xml += "</metadata><data>\n";
    xml += "<" + key + (unit.empty() ? "" : " units=\"" + unit + "\"") + ">" + rest + "</" + key + ">\n";
  }
  xml += "</data></segment>\n</body>\n</cdm>\n</ndm>\n";
  const Cdm from_xml = parse_cdm(xml, "v2.xml");
  const Cdm from_kvn = parse_cdm(kvn, "v2.cdm");
  CHECK(from_xml.version == "2.0");
  CHECK(*from_xml.object1.hbr_m == 5.0);
  CHECK(from_xml.warnings.empty());
  CHECK(from_xml == from_kvn);
  // Line numbers in messages are the XML's.
  const std::string bad = xml.replace(xml.find("<CT_T units=\"m**2\"> 2500.0"), 26, "<CT_T units=\"m**2\"> -2500.");
  const int line =
      static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(bad.find("-2500.")), '\n')) +
      1;
  CHECK_THROWS_WITH(parse_cdm(bad, "v2.xml"), Contains("v2.xml:" + std::to_string(line) + ": CT_T: negative variance"));
}

// ---- Writing -------------------------------------------------------------------------

TEST_CASE("write_cdm_kvn round-trips: parse(write(x)) == x", "[cdm]") {
  std::vector<Cdm> messages{parse_cdm(test::cdm_fixture_kvn(), fixture_name)};
  for (const auto& f : shared_cdm_files()) messages.push_back(read_cdm_file(f.string()));
  for (const Cdm& x : messages) {
    INFO(x.source);
    const std::string text = write_cdm_kvn(x);
    const Cdm back = parse_cdm(text, "written.cdm");
    CHECK(back == x);
    CHECK(write_cdm_kvn(back) == text);
    CHECK(back.hbr_comment_m == x.hbr_comment_m);
  }
  SECTION("a predicted post-manoeuvre message: new state, new relative data") {
    Cdm x = messages.front();
    x.message_id += "_post_manoeuvre";
    x.object1.position_km += Vector3d(0.0123456789012345, -1.0 / 3.0, 2e-17);
    x.miss_distance_m = 1234.5678901234567;
    x.collision_probability = 3.2e-7;
    x.object1.hbr_m = 5.0;
    x.object2.hbr_m = 2.5;
    x.version = "2.0";  // HBR is a 2.0 keyword
    x.header.comments.push_back("predicted by cavoid after a planned manoeuvre");
    const Cdm back = parse_cdm(write_cdm_kvn(x), "post.cdm");
    CHECK(back == x);
    CHECK(back.object1.position_km == x.object1.position_km);
    CHECK(back.miss_distance_m == x.miss_distance_m);
  }
  SECTION("header comments stay in the header when the header has no other keyword") {
    Cdm x = messages.front();
    x.creation_date = x.originator = x.message_for = x.message_id = "";
    x.header.comments = {"only a comment after CCSDS_CDM_VERS"};
    const Cdm back = parse_cdm(write_cdm_kvn(x), "bare.cdm");
    CHECK(back.header.comments == x.header.comments);
    CHECK(back == x);
  }
  SECTION("a non-finite number or a line break is refused, not written") {
    Cdm x = messages.front();
    x.object2.velocity_kmps[1] = std::nan("");
    CHECK_THROWS_AS(write_cdm_kvn(x), cavoid::invalid_argument);
    x = messages.front();
    x.object1.object_name = "two\nlines";
    CHECK_THROWS_AS(write_cdm_kvn(x), cavoid::invalid_argument);
    x = messages.front();
    x.object2.object = "OBJECT3";
    CHECK_THROWS_AS(write_cdm_kvn(x), cavoid::invalid_argument);
  }
}

// ---- Quirks accepted -----------------------------------------------------------------

TEST_CASE("the fixture reads cleanly and its relative data agree with its states", "[cdm]") {
  const Cdm cdm = parse_cdm(test::cdm_fixture_kvn(), fixture_name);
  CHECK(cdm.warnings.empty());
  const Conjunction c = conjunction_from_cdm(cdm);
  for (const auto& w : c.warnings) UNSCOPED_INFO(w);
  CHECK(c.warnings.empty());
  constexpr double python_rel = 1e-12;  // the fixture's relative data, computed in double precision
  CHECK_THAT((c.object2.r_m - c.object1.r_m).norm(), WithinRel(152.6433752246517, python_rel));
  CHECK_THAT((c.object2.v_mps - c.object1.v_mps).norm(), WithinRel(10606.606431842372, python_rel));
  const auto [dr, dv] = relative_rtn(c);
  constexpr double rtn_abs_m = 1e-9;  // rounding of differences of 6.8e6 m positions
  CHECK_THAT(dr[1], WithinAbs(34.0, rtn_abs_m));
  CHECK_THAT(dv[1], WithinAbs(-7500.0, 1e-9));
  CHECK(c.object1.covariance_rtn(1, 0) == -20.0);
  CHECK(c.object1.covariance_rtn(0, 1) == -20.0);
  CHECK(cdm.object1.covariance(6, 1) == -0.2);
  CHECK(cdm.object1.has_drag_row);
  CHECK_FALSE(cdm.object2.has_drag_row);
  CHECK(cdm.header.comments == std::vector<std::string>{"a synthetic LEO conjunction made for cavoid's tests"});
  CHECK(cdm.object1.od_parameters.comments == std::vector<std::string>{"OD of object 1"});
  CHECK(cdm.object2.state_vector.comments == std::vector<std::string>{"state of object 2"});
}

TEST_CASE("recompute_relative_state gives the fixture's relative data from its states", "[cdm]") {
  Cdm cdm = parse_cdm(test::cdm_fixture_kvn(), fixture_name);
  cdm.miss_distance_m = cdm.relative_speed_mps = 0.0;
  cdm.relative_position_rtn_m.reset();
  cdm.relative_velocity_rtn_mps = Vector3d::Zero();
  recompute_relative_state(cdm);
  constexpr double python_rel = 1e-12;  // the fixture's relative data, computed in double precision
  constexpr double rtn_abs = 1e-9;      // differences of 6.8e6 m positions
  CHECK_THAT(*cdm.miss_distance_m, WithinRel(152.6433752246517, python_rel));
  CHECK_THAT(*cdm.relative_speed_mps, WithinRel(10606.606431842372, python_rel));
  CHECK_THAT(((*cdm.relative_position_rtn_m) - Vector3d(120, 34, 88)).norm(), WithinAbs(0.0, rtn_abs));
  CHECK_THAT(((*cdm.relative_velocity_rtn_mps) - Vector3d(10, -7500, 7500)).norm(), WithinAbs(0.0, rtn_abs));
  CHECK(conjunction_from_cdm(parse_cdm(write_cdm_kvn(cdm), "again.cdm")).warnings.empty());
}

TEST_CASE("quirks of real files are accepted with a warning", "[cdm]") {
  const std::string base = test::cdm_fixture_kvn();
  const Cdm reference = parse_cdm(base, fixture_name);
  SECTION("any line ending: LF, CRLF, CR, mixed") {
    std::string crlf, cr, mixed;
    int n = 0;
    for (char ch : base) {
      if (ch == '\n') {
        crlf += "\r\n";
        cr += "\r";
        mixed += (++n % 3 == 0) ? "\r\n" : (n % 3 == 1 ? "\r" : "\n");
      } else {
        crlf += ch;
        cr += ch;
        mixed += ch;
      }
    }
    CHECK(parse_cdm(crlf, "crlf.cdm") == reference);
    CHECK(parse_cdm(crlf, "crlf.cdm").warnings.empty());
    CHECK(parse_cdm(cr, "cr.cdm") == reference);
    const Cdm m = parse_cdm(mixed, "mixed.cdm");
    CHECK(m == reference);
    CHECK(has_warning(m.warnings, "mixed line endings"));
    // Line numbers count CR-only lines too.
    const std::string bad = test::with_line(base, "CT_T", "CT_T = -1 [m**2]");
    std::string bad_cr = bad;
    std::replace(bad_cr.begin(), bad_cr.end(), '\n', '\r');
    CHECK_THROWS_WITH(parse_cdm(bad_cr, "cr.cdm"),
                      Contains("cr.cdm:" + std::to_string(test::line_number(bad, "CT_T")) + ": CT_T"));
  }
  SECTION("day-of-year dates") {
    const Cdm doy = parse_cdm(test::with_line(base, "TCA", "TCA = 2023-164T00:19:23.000"), fixture_name);
    CHECK(doy.tca == "2023-164T00:19:23.000");
    CHECK(doy.warnings.empty());
    CHECK(read_text(test::with_line(base, "TCA", "TCA = 2024-366T23:59:60.5Z")).tca_utc == "2024-366T23:59:60.5Z");
  }
  SECTION("unitless COMMENT HBR = 52.8") {
    const std::string text = test::with_line(base, "MESSAGE_ID", "MESSAGE_ID = x\nCOMMENT HBR = 52.8");
    const Conjunction c = read_text(text);
    CHECK(*c.hbr_comment_m == 52.8);
    CHECK(has_warning(c.warnings, "fixture.cdm:7: COMMENT HBR: no unit: taken as metres"));
    CHECK(*read_text(test::with_line(base, "MESSAGE_ID", "MESSAGE_ID = x\nCOMMENT HBR = 10 [m]")).hbr_comment_m ==
          10.0);
  }
  SECTION("COMMENT =CDM_ID:...") {
    const Cdm cdm =
        parse_cdm(test::with_line(base, "TCA", "COMMENT =CDM_ID:123456789\nTCA = 2023-164T00:19:23.000"), fixture_name);
    CHECK(cdm.relative.comments == std::vector<std::string>{"=CDM_ID:123456789"});
    CHECK(has_warning(cdm.warnings, "fixture.cdm:7: COMMENT: written as 'COMMENT = text'"));
  }
  SECTION("no blank before the [unit]") {
    const Cdm cdm = parse_cdm(test::with_line(base, "MISS_DISTANCE", "MISS_DISTANCE = 152.643[m]"), fixture_name);
    CHECK(*cdm.miss_distance_m == 152.643);
    CHECK(has_warning(cdm.warnings, "fixture.cdm:8: MISS_DISTANCE: no blank between the value and its [unit]"));
  }
  SECTION("relative velocity labelled [m]") {
    const Cdm cdm =
        parse_cdm(test::with_line(base, "RELATIVE_VELOCITY_T", "RELATIVE_VELOCITY_T = -7500.0 [m]"), fixture_name);
    CHECK((*cdm.relative_velocity_rtn_mps)[1] == -7500.0);
    CHECK(has_warning(cdm.warnings, "RELATIVE_VELOCITY_T: unit [m] for a velocity"));
  }
  SECTION("NaN in an OD parameter cavoid does not use") {
    const Cdm cdm = parse_cdm(test::with_line(base, "OBS_USED", "OBS_USED = NaN"), fixture_name);
    CHECK(cdm.object1.od_parameters.find("OBS_USED")->value == "NaN");
    CHECK(has_warning(cdm.warnings, "OBS_USED (line 39)"));
  }
  SECTION("a UTF-8 byte-order mark, blank lines, blanks around everything") {
    const Cdm cdm =
        parse_cdm("\xEF\xBB\xBF\n\n" + test::with_line(base, "X", "\t  X =   6778.137   [ km ]  \n"), fixture_name);
    CHECK(cdm.object1.position_km[0] == 6778.137);
    CHECK(has_warning(cdm.warnings, "byte-order mark"));
  }
  SECTION("CDM 2.0: HBR keywords, 2.0 keywords, unknown keywords kept with a warning") {
    std::string text = test::with_line(base, "CCSDS_CDM_VERS", "CCSDS_CDM_VERS = 2.0");
    text = test::with_line(text, "TCA", "CONJUNCTION_ID = 20230613T001923 99001 99002\nTCA = 2023-06-13T00:19:23.000");
    text = test::with_line(text, "MASS", "MASS = 250 [kg]\nHBR = 5.0 [m]");
    text = test::with_line(text, "SEDR", "SEDR = 0.0002 [W/kg]\nHBR = 2.5 [m]\nSHINY_NEW_KEYWORD = 42", 2);
    const Cdm cdm = parse_cdm(text, fixture_name);
    CHECK(*cdm.object1.hbr_m == 5.0);
    CHECK(*cdm.object2.hbr_m == 2.5);
    CHECK(cdm.relative.find("CONJUNCTION_ID")->value == "20230613T001923 99001 99002");
    CHECK(cdm.object2.additional_parameters.find("SHINY_NEW_KEYWORD")->value == "42");
    CHECK(has_warning(cdm.warnings, "SHINY_NEW_KEYWORD: not a keyword cavoid knows in CDM 2.0"));
    const Conjunction c = conjunction_from_cdm(cdm);
    CHECK(*c.object1.hbr_m == 5.0);
    CHECK(*c.object2.hbr_m == 2.5);
    CHECK(parse_cdm(write_cdm_kvn(cdm), "2.0.cdm") == cdm);
    // In a 1.0 message a 2.0 keyword is read with a warning; an unknown one is an error.
    const Cdm v1 = parse_cdm(test::with_line(base, "MASS", "MASS = 250 [kg]\nHBR = 5.0 [m]"), fixture_name);
    CHECK(*v1.object1.hbr_m == 5.0);
    CHECK(has_warning(v1.warnings, "HBR: a CDM 2.0 keyword in a version 1.0 message"));
    require_rejected(test::with_line(base, "MASS", "MASS = 250 [kg]\nSHINY_NEW_KEYWORD = 42"),
                     "fixture.cdm:46: SHINY_NEW_KEYWORD: ", "not a CDM 1.0 keyword");
  }
}

TEST_CASE("an ITRF state is made inertial in velocity: v + omega_E x r", "[cdm]") {
  // The fixture's EME2000 states seen from a frame turned by theta about z and spinning
  // with the Earth: r' = Rz(theta)^T r, v' = Rz(theta)^T v - omega x r'.
  const Cdm eme = parse_cdm(test::cdm_fixture_kvn(), fixture_name);
  const Conjunction reference = conjunction_from_cdm(eme);
  constexpr double theta_rad = 1.234;
  const Matrix3d rt = Eigen::AngleAxisd(theta_rad, Vector3d::UnitZ()).toRotationMatrix().transpose();
  const Vector3d omega(0, 0, earth_rotation_rate_radps);
  Cdm itrf = eme;
  for (CdmObject* o : {&itrf.object1, &itrf.object2}) {
    o->ref_frame = "ITRF";
    const Vector3d r = rt * o->position_km;
    o->velocity_kmps = rt * o->velocity_kmps - omega.cross(r);
    o->position_km = r;
  }
  const Conjunction c = conjunction_from_cdm(parse_cdm(write_cdm_kvn(itrf), "itrf.cdm"));
  CHECK(c.ref_frame == "ITRF");
  constexpr double rotation_rel = 1e-13;  // a rotation and back, 17-digit text in between
  for (const auto& [a, b] : {std::pair{&c.object1, &reference.object1}, std::pair{&c.object2, &reference.object2}}) {
    CHECK_THAT((a->v_mps - rt * b->v_mps).norm(), WithinAbs(0.0, rotation_rel * b->v_mps.norm()));
    CHECK_THAT((a->r_m - rt * b->r_m).norm(), WithinAbs(0.0, rotation_rel * b->r_m.norm()));
  }
  // The encounter seen in object 1's RTN frame, what Pc depends on, is the EME2000 one.
  const auto [dr, dv] = relative_rtn(c);
  const auto [dr_ref, dv_ref] = relative_rtn(reference);
  constexpr double rtn_abs_m = 1e-6;  // differences of 6.8e6 m positions after a rotation
  CHECK_THAT((dr - dr_ref).norm(), WithinAbs(0.0, rtn_abs_m));
  CHECK_THAT((dv - dv_ref).norm(), WithinAbs(0.0, 1e-6));
  // Without the correction (the same numbers taken as inertial) the RTN frame turns by
  // |omega x r| / |v| ~ 3.7 deg and the relative position moves by metres.
  Cdm not_corrected = itrf;
  not_corrected.object1.ref_frame = not_corrected.object2.ref_frame = "GCRF";
  const auto [dr_wrong, dv_wrong] = relative_rtn(conjunction_from_cdm(not_corrected));
  CHECK((dr_wrong - dr_ref).norm() > 1.0);
}

// ---- What is rejected ----------------------------------------------------------------

TEST_CASE("bad CDMs are rejected with the file, the line and the key", "[cdm]") {
  const std::string base = test::cdm_fixture_kvn();
  SECTION("empty, blank, binary") {
    CHECK_THROWS_WITH(parse_cdm("", "empty.cdm"), Contains("empty.cdm:1: empty file"));
    CHECK_THROWS_WITH(parse_cdm(" \n\r\n\t\n", "blank.cdm"), Contains("blank.cdm:1: empty file"));
    std::string binary = base;
    binary.insert(binary.find("CT_T"), std::string("\x00\x01\x02", 3));
    require_rejected(binary, "fixture.cdm:" + std::to_string(test::line_number(base, "CT_T")) + ": ", "binary data");
    CHECK_THROWS_AS(parse_cdm(std::string("\x7F"
                                          "ELF\x02\x01\x01",
                                          7),
                              "a.out"),
                    cavoid::invalid_argument);
  }
  SECTION("truncated: inside OBJECT2's covariance, before OBJECT2, inside a line") {
    const std::string cut = base.substr(0, base.rfind("CN_N"));
    require_rejected(cut, "fixture.cdm:" + std::to_string(test::line_number(cut, "CN_T", 2) + 1) + ": CN_N: ",
                     "OBJECT2 has no CN_N");
    const std::string no_object2 = base.substr(0, base.find("OBJECT                         = OBJECT2"));
    require_rejected(no_object2, "fixture.cdm:", "OBJECT: no OBJECT2 block");
    require_rejected(base.substr(0, base.rfind("[m**2/s**2]") + 4), "fixture.cdm:", "'[' without a closing ']'");
  }
  SECTION("missing TCA, OBJECT1, state, REF_FRAME, version") {
    require_rejected(test::with_line(base, "TCA", ""), "fixture.cdm:", "TCA: missing");
    const auto first_object = base.find("OBJECT                         = OBJECT1");
    const auto second_object = base.find("OBJECT                         = OBJECT2");
    const std::string only_object2 = base.substr(0, first_object) + base.substr(second_object);
    require_rejected(only_object2, "fixture.cdm:18: OBJECT: ", "OBJECT2 before OBJECT1");
    const std::string no_z_dot = test::with_line(base, "Z_DOT", "");
    require_rejected(no_z_dot, "fixture.cdm:" + std::to_string(test::line_number(no_z_dot, "OBJECT", 2)) + ": Z_DOT: ",
                     "OBJECT1 has no Z_DOT");
    require_rejected(test::with_line(base, "REF_FRAME", ""), "fixture.cdm:", "OBJECT1 has no REF_FRAME");
    require_rejected(test::with_line(base, "CCSDS_CDM_VERS", ""),
                     "fixture.cdm:2: CREATION_DATE: ", "the first keyword of a CDM must be CCSDS_CDM_VERS");
  }
  SECTION("two OBJECT1 blocks") {
    require_rejected(test::with_line(base, "OBJECT", "OBJECT = OBJECT1", 2), at(base, "OBJECT", 2),
                     "a second OBJECT1 block (the first starts at line 18)");
    require_rejected(test::with_line(base, "OBJECT", "OBJECT = OBJECT3", 2), at(base, "OBJECT", 2),
                     "expected OBJECT1 or OBJECT2");
  }
  SECTION("non-numeric, NaN, infinite values") {
    require_rejected(test::with_line(base, "X", "X = abc [km]"), at(base, "X"), "not a number: 'abc'");
    require_rejected(test::with_line(base, "Y", "Y = 1.5.2 [km]", 2), at(base, "Y", 2), "not a number");
    require_rejected(test::with_line(base, "CR_R", "CR_R = NaN [m**2]"), at(base, "CR_R"), "NaN");
    require_rejected(test::with_line(base, "Z_DOT", "Z_DOT = 1e999 [km/s]"), at(base, "Z_DOT"), "out of range");
    require_rejected(test::with_line(base, "MISS_DISTANCE", "MISS_DISTANCE = inf [m]"), at(base, "MISS_DISTANCE"),
                     "infinite");
    require_rejected(test::with_line(base, "RELATIVE_SPEED", "RELATIVE_SPEED = 0x1p3 [m/s]"),
                     at(base, "RELATIVE_SPEED"), "not a number");
    require_rejected(test::with_line(base, "X", "X = [km]"), at(base, "X"), "no value");
  }
  SECTION("negative variance, negative HBR, probability above 1") {
    require_rejected(test::with_line(base, "CT_T", "CT_T = -2500.0 [m**2]", 2), at(base, "CT_T", 2),
                     "negative variance -2500.0");
    require_rejected(test::with_line(base, "CNDOT_NDOT", "CNDOT_NDOT = -1e-5 [m**2/s**2]"), at(base, "CNDOT_NDOT"),
                     "negative variance");
    require_rejected(test::with_line(base, "MESSAGE_ID", "MESSAGE_ID = x\nCOMMENT HBR = -3 [m]"),
                     "fixture.cdm:7: COMMENT HBR: ", "negative hard-body radius");
    require_rejected(test::with_line(base, "MESSAGE_ID", "MESSAGE_ID = x\nCOMMENT HBR = 3 [km]"),
                     "fixture.cdm:7: COMMENT HBR: ", "expected [m]");
    require_rejected(test::with_line(base, "COLLISION_PROBABILITY", "COLLISION_PROBABILITY = 1.5"),
                     at(base, "COLLISION_PROBABILITY"), "outside [0, 1]");
  }
  SECTION("unknown REF_FRAME, or two different frames") {
    require_rejected(test::with_line(base, "REF_FRAME", "REF_FRAME = TEME", 2), at(base, "REF_FRAME", 2),
                     "'TEME' (OBJECT2) is not supported");
    require_rejected(test::with_line(base, "REF_FRAME", "REF_FRAME = GCRF", 2), at(base, "REF_FRAME", 2),
                     "OBJECT2 is in GCRF, OBJECT1 in EME2000");
  }
  SECTION("wrong unit for a key") {
    require_rejected(test::with_line(base, "X", "X = 6778137 [m]"), at(base, "X"), "unit [m], expected [km]");
    require_rejected(test::with_line(base, "CRDOT_T", "CRDOT_T = -0.5 [m**2]"), at(base, "CRDOT_T"),
                     "expected [m**2/s]");
    require_rejected(test::with_line(base, "MISS_DISTANCE", "MISS_DISTANCE = 0.152643 [km]"), at(base, "MISS_DISTANCE"),
                     "expected [m]");
  }
  SECTION("structure: repeated keys, keys out of their block, lines without '=', bad dates") {
    const std::string repeated = test::with_line(base, "CN_N", "CN_N = 50.0 [m**2]\nCN_N = 51.0 [m**2]");
    require_rejected(repeated, at(repeated, "CN_N", 2),
                     "repeated (first at line " + std::to_string(test::line_number(repeated, "CN_N")) + ")");
    const std::string misplaced = test::with_line(base, "X", "TCA = 2023-06-13T00:19:23.000\nX = 6778.137 [km]");
    require_rejected(misplaced, at(misplaced, "TCA", 2), "relative-data keyword inside the OBJECT1 block");
    require_rejected(test::with_line(base, "TCA", "X = 1 [km]"), "fixture.cdm:7: X: ", "before the first OBJECT");
    require_rejected(test::with_line(base, "TCA", "TCA 2023-06-13T00:19:23.000"), "fixture.cdm:7: TCA: ", "no '='");
    require_rejected(test::with_line(base, "TCA", "TCA = 2023-02-29T00:19:23.000"),
                     "fixture.cdm:7: TCA: ", "day out of range");
    require_rejected(test::with_line(base, "TCA", "TCA = 2023-366T00:19:23.000"),
                     "fixture.cdm:7: TCA: ", "day of year out of range");
    require_rejected(test::with_line(base, "TCA", "TCA = 2023-06-13 00:19:23"),
                     "fixture.cdm:7: TCA: ", "not a CCSDS date");
    require_rejected(test::with_line(base, "CCSDS_CDM_VERS", "CCSDS_CDM_VERS = 3.0"),
                     "fixture.cdm:1: CCSDS_CDM_VERS: ", "unsupported version");
    require_rejected(test::with_line(base, "CDRG_NDOT", ""), "fixture.cdm:", "no CDRG_NDOT");
    // Non-ASCII: an error in a number (free text is a warning: cdm_small_gaps.test.cpp).
    require_rejected(test::with_line(base, "MASS",
                                     "MASS = 2\xC3\xA9"
                                     "50 [kg]"),
                     at(base, "MASS"), "non-ASCII");
    require_rejected(test::with_line(base, "OBJECT_NAME", "OBJECT_NAME = A]B"), at(base, "OBJECT_NAME"), "bracket");
  }
  SECTION("XML that is not a CDM") {
    CHECK_THROWS_WITH(parse_cdm("<cdm version=\"1.0\"><header>", "t.xml"), Contains("t.xml:1: not well-formed XML"));
    CHECK_THROWS_WITH(parse_cdm("<?xml version=\"1.0\"?>\n<opm/>", "t.xml"), Contains("t.xml:2: opm: the XML root"));
    CHECK_THROWS_WITH(parse_cdm("<cdm version=\"1.0\">\n<header>\n<TCA>x</TCA></header></cdm>", "t.xml"),
                      Contains("t.xml:3: TCA: not a CCSDS date"));
  }
  SECTION("a missing file is an io_error") {
    CHECK_THROWS_AS(read_cdm_file("/nonexistent/dir/x.cdm"), cavoid::io_error);
    CHECK_THROWS_AS(read_cdm_file(CAVOID_CDM_DATA_DIR), cavoid::io_error);
  }
}

// ---- Mutation fuzzing ----------------------------------------------------------------

namespace {

/// Mutations of a CDM's text, AFL-style but aimed at what a CDM parser meets: bytes
/// flipped, files cut, lines deleted/duplicated/swapped, numbers replaced by NaN, 1e999 or
/// garbage, line endings changed, bytes inserted.
class CdmMutator {
 public:
  explicit CdmMutator(unsigned seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    const int rounds = pick(1, 3);
    for (int i = 0; i < rounds && !text.empty(); ++i) text = once(std::move(text));
    return text;
  }

 private:
  std::mt19937 rng_;

  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  std::size_t pos(const std::string& s) { return std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng_); }

  std::string once(std::string s) {
    switch (pick(0, 8)) {
      case 0: {  // flip a bit
        s[pos(s)] ^= static_cast<char>(1 << pick(0, 7));
        return s;
      }
      case 1:  // truncate
        return s.substr(0, pos(s));
      case 2:
      case 3:
      case 4: {  // delete, duplicate or swap lines
        auto lines = test::lines_of(s);
        if (lines.size() < 2) return s;
        const auto i = std::uniform_int_distribution<std::size_t>(0, lines.size() - 1)(rng_);
        const auto j = std::uniform_int_distribution<std::size_t>(0, lines.size() - 1)(rng_);
        if (s.size() % 3 == 0 || pick(0, 2) == 0) {
          lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
        } else if (pick(0, 1) == 0) {
          lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(j), lines[i]);
        } else {
          std::swap(lines[i], lines[j]);
        }
        return test::join_lines(lines);
      }
      case 5:
      case 6: {  // replace a number
        static const char* const replacements[] = {"nan",       "NaN",
                                                   "-nan",      "1e999",
                                                   "-1e999",    "inf",
                                                   "-Infinity", "garbage",
                                                   "",          "1e-400",
                                                   "0x1p3",     "--1",
                                                   "1e",        ".",
                                                   "+",         "1,5",
                                                   "1.5.5",     "-0",
                                                   "1e308",     "-1",
                                                   "0",         "99999999999999999999",
                                                   "4.9e-324",  "[",
                                                   "]",         "=",
                                                   "\t"};
        std::size_t start = pos(s);
        while (start < s.size() && !std::isdigit(static_cast<unsigned char>(s[start]))) ++start;
        if (start >= s.size()) return s;
        std::size_t end = start;
        while (end < s.size() && std::string_view("0123456789.eE+-").find(s[end]) != std::string_view::npos) ++end;
        while (start > 0 && std::string_view("0123456789.-+").find(s[start - 1]) != std::string_view::npos) --start;
        const auto r = std::uniform_int_distribution<std::size_t>(0, std::size(replacements) - 1)(rng_);
        s.replace(start, end - start, replacements[r]);
        return s;
      }
      case 7: {  // line endings
        std::string out;
        const int style = pick(0, 2);
        for (char c : s) {
          if (c == '\n') {
            out += style == 0 ? "\r\n" : style == 1 ? "\r" : (pick(0, 1) ? "\n" : "\r");
          } else {
            out += c;
          }
        }
        return out;
      }
      default: {  // insert random bytes
        std::string bytes;
        for (int k = pick(1, 4); k > 0; --k) bytes += static_cast<char>(pick(0, 255));
        s.insert(pos(s), bytes);
        return s;
      }
    }
  }
};

}  // namespace

TEST_CASE("mutated CDMs: the reader returns a finite record or throws invalid_argument", "[cdm][fuzz]") {
  std::vector<std::pair<std::string, std::string>> corpus{{"fixture.cdm", test::cdm_fixture_kvn()}};
  const fs::path xml =
      fs::path(CAVOID_CDM_DATA_DIR) / "fixtures/xml/000038771_conj_000030802_20201216_182131_20201215_171306.xml";
  corpus.emplace_back("twin.xml", slurp(xml));
  for (const auto& f : shared_cdm_files()) corpus.emplace_back(f.filename().string(), slurp(f));
  // A few thousand cases keep this to seconds under the sanitizers too.
  constexpr int cases = 3000;
  constexpr unsigned seed = 20240613;
  CdmMutator mutator(seed);
  int accepted = 0, rejected = 0, round_trips = 0;
  for (int i = 0; i < cases; ++i) {
    const auto& [name, original] = corpus[static_cast<std::size_t>(i) % corpus.size()];
    const std::string text = mutator.mutate(original);
    INFO("case " << i << " from " << name);
    try {
      const Cdm cdm = parse_cdm(text, name);
      REQUIRE(is_finite(cdm));
      // Whatever reads must write and read back identically.
      const Cdm back = parse_cdm(write_cdm_kvn(cdm), "rewritten.cdm");
      REQUIRE(back == cdm);
      ++round_trips;
      const Conjunction c = conjunction_from_cdm(cdm);
      REQUIRE(is_finite(c));
      ++accepted;
    } catch (const cavoid::invalid_argument& e) {
      const std::string msg = e.what();
      // Every message says where: source and line (the line may be 0 only for whole-file
      // facts, which name no line).
      if (msg.rfind(name + ":", 0) != 0 && msg.rfind("rewritten.cdm:", 0) != 0)
        FAIL("message without a place: " << msg);
      ++rejected;
    } catch (const std::exception& e) {
      FAIL("case " << i << " from " << name << ": " << typeid(e).name() << ": " << e.what() << "\n---\n" << text);
    }
  }
  INFO("accepted " << accepted << ", rejected " << rejected);
  CHECK(accepted + rejected == cases);
  // The mutations must exercise both outcomes, or the property says little.
  CHECK(accepted > cases / 10);
  CHECK(rejected > cases / 10);
  CHECK(round_trips >= accepted);
}
