// Small gaps of the CDM reader (library part): leap seconds only at 23:59:60, frame names without case,
// non-ASCII in free text a warning and in a number an error (Orekit's CDMExample1 has a
// Unicode minus in INTERNATIONAL_DESIGNATOR), ORBIT_CENTER and ITRF names checked, an
// asymmetric covariance refused beyond rounding.
#include <catch2/catch.hpp>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/cdm_fixture.hpp"

using namespace cavoid;
using Catch::Matchers::Contains;

namespace {

Conjunction read(const std::string& text) { return conjunction_from_cdm(parse_cdm(text, "gap.cdm")); }

bool warned(const Conjunction& c, const std::string& what) {
  for (const auto& w : c.warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("a leap second is accepted only at 23:59:60", "[cdm][gaps]") {
  const std::string base = test::cdm_fixture_kvn();
  CHECK_NOTHROW(read(test::with_line(base, "TCA", "TCA = 2016-12-31T23:59:60.500")));
  CHECK_THROWS_WITH(read(test::with_line(base, "TCA", "TCA = 2020-12-16T18:21:60.5")), Contains("leap second"));
  CHECK_THROWS_WITH(read(test::with_line(base, "TCA", "TCA = 2020-12-16T23:58:60")), Contains("leap second"));
}

TEST_CASE("frame names compare without case; unknown ITRF names and centres are refused", "[cdm][gaps]") {
  const std::string base = test::cdm_fixture_kvn();
  // OBJECT1 in eme2000, OBJECT2 in EME2000: the same frame.
  const Conjunction c = read(test::with_line(base, "REF_FRAME", "REF_FRAME = eme2000"));
  CHECK(c.object1.r_m.allFinite());
  CHECK_THROWS_WITH(read(test::with_line(base, "REF_FRAME", "REF_FRAME = ITRFGARBAGE")), Contains("not supported"));
  for (const char* itrf : {"ITRF", "ITRF-93", "ITRF2000", "itrf-2014"}) {
    INFO(itrf);
    std::string both = test::with_line(base, "REF_FRAME", std::string("REF_FRAME = ") + itrf);
    both = test::with_line(both, "REF_FRAME", std::string("REF_FRAME = ") + itrf, 2);
    CHECK_NOTHROW(read(both));
  }
  std::string v2 = test::with_line(base, "CCSDS_CDM_VERS", "CCSDS_CDM_VERS = 2.0");
  CHECK_NOTHROW(read(test::with_line(v2, "REF_FRAME", "REF_FRAME = EME2000\nORBIT_CENTER = EARTH")));
  CHECK_THROWS_WITH(read(test::with_line(v2, "REF_FRAME", "REF_FRAME = EME2000\nORBIT_CENTER = MOON")),
                    Contains("ORBIT_CENTER"));
}

TEST_CASE("a non-ASCII byte is a warning in free text, an error in a number", "[cdm][gaps]") {
  const std::string base = test::cdm_fixture_kvn();
  // Orekit's CDMExample1.txt (from the CCSDS standard): a Unicode minus (U+2212) in the
  // international designator. Our own fixture with the same edit.
  const Conjunction c = read(test::with_line(base, "INTERNATIONAL_DESIGNATOR",
                                             "INTERNATIONAL_DESIGNATOR = 2099\xE2\x88\x92"
                                             "001A"));
  CHECK(warned(c, "non-ASCII byte 0xE2"));
  // It writes and reads back as it was.
  const Cdm cdm = parse_cdm(test::with_line(base, "OBJECT_NAME", "OBJECT_NAME = caf\xC3\xA9"), "gap.cdm");
  CHECK(parse_cdm(write_cdm_kvn(cdm), "back.cdm") == cdm);
  // In a number: rejected (a Unicode minus is not '-').
  CHECK_THROWS_WITH(read(test::with_line(base, "MISS_DISTANCE",
                                         "MISS_DISTANCE = \xE2\x88\x92"
                                         "152.643 [m]")),
                    Contains("non-ASCII"));
  CHECK_THROWS_WITH(read(test::with_line(base, "TCA",
                                         "TCA = 2023\xE2\x88\x92"
                                         "06-13T00:19:23.000")),
                    Contains("non-ASCII"));
  CHECK_THROWS_AS(read(test::with_line(base, "REF_FRAME", "REF_FRAME = EME2000\xC3\xA9")), cavoid::invalid_argument);
}

TEST_CASE("an asymmetric RTN covariance is refused with the size of the asymmetry", "[cdm][gaps]") {
  Conjunction c = read(test::cdm_fixture_kvn());
  c.object1.covariance_rtn(0, 1) *= 1.01;
  CHECK_THROWS_WITH(encounter_geometry(c), Contains("asymmetry"));
  c.object1.covariance_rtn(0, 1) = c.object1.covariance_rtn(1, 0) * (1 + 1e-15);  // rounding
  CHECK_NOTHROW(encounter_geometry(c));
}

TEST_CASE("physical limits of a conjunction: inside the Earth, faster than light, no relative speed",
          "[cdm][gaps][limits]") {
  const Conjunction base = read(test::cdm_fixture_kvn());
  Conjunction c = base;
  c.object2.r_m *= 6.3e6 / c.object2.r_m.norm();  // below the polar radius
  CHECK_THROWS_WITH(encounter_geometry(c), Contains("gap.cdm: object 2 distance from the Earth's centre"));
  c = base;
  c.object1.v_mps *= 3e8 / c.object1.v_mps.norm();
  CHECK_THROWS_WITH(encounter_geometry(c), Contains("speed of light"));
  // A 1e-9 m/s encounter: the plane's direction is rounding.
  c = base;
  c.object2.v_mps = c.object1.v_mps + Vector3d(1e-9, 0, 0);
  CHECK_THROWS_WITH(encounter_geometry(c), Contains("gap.cdm: relative speed"));
  // Alfano's slow encounters (14 mm/s) stay readable.
  c.object2.v_mps = c.object1.v_mps + Vector3d(0.014, 0, 0);
  CHECK_NOTHROW(encounter_geometry(c));
}

TEST_CASE("a message quotes at most a bounded part of a hostile file", "[cdm][gaps]") {
  // A 200 kB keyword: the message names the file and line, cuts the keyword and stays short
  // (the reader's limit is 1000 characters plus the note of the length).
  constexpr std::size_t longest_message = 1100;
  const std::string text = test::cdm_fixture_kvn() + std::string(200000, 'A') + " = 3\n";
  try {
    parse_cdm(text, "huge.cdm");
    FAIL("a 200 kB unknown keyword was accepted");
  } catch (const cavoid::invalid_argument& e) {
    const std::string what = e.what();
    INFO(what.substr(0, 200));
    CHECK(what.size() <= longest_message);
    CHECK(what.rfind("huge.cdm:", 0) == 0);
  }
}
