#include "cavoid/conjunction/encounter_geometry.hpp"

#include <catch2/catch.hpp>

#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/core/errors.hpp"
#include "conjunction/synthetic_conjunction.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("encounter geometry: plane perpendicular to v_rel, covariance rotated from each object's RTN",
          "[conjunction][geometry]") {
  const Conjunction c = test::synthetic_conjunction(Vector3d(40, 0, 30), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const EncounterGeometry g = encounter_geometry(c);
  CHECK_THAT(g.plane_axes.col(0).dot(g.relative_velocity_mps), WithinAbs(0.0, 1e-9));
  CHECK_THAT(g.plane_axes.col(1).dot(g.relative_velocity_mps), WithinAbs(0.0, 1e-9));
  CHECK_THAT(g.plane_axes.col(0).dot(g.plane_axes.col(1)), WithinAbs(0.0, 1e-15));
  // The offset (40, 0, 30) is perpendicular to v_rel here? v_rel = (0, v(1 - cos), -v sin): no,
  // its in-track part is 0 and v_rel has no radial part, so the radial 40 m is in the plane.
  CHECK_THAT(g.miss_m.norm(),
             WithinRel((g.relative_position_m - g.relative_position_m.dot(g.relative_velocity_mps.normalized()) *
                                                    g.relative_velocity_mps.normalized())
                           .norm(),
                       1e-14));
  // Object 1's RTN is the inertial frame here: its covariance enters unrotated. Object 2's
  // RTN differs by the crossing rotation about the radial.
  const Matrix3d m2 = rtn_to_inertial(c.object2.r_m, c.object2.v_mps);
  CHECK_THAT((m2.transpose() * m2 - Matrix3d::Identity()).norm(), WithinAbs(0.0, 1e-15));
  const Matrix3d expected = c.object1.covariance_rtn.topLeftCorner<3, 3>() +
                            m2 * c.object2.covariance_rtn.topLeftCorner<3, 3>() * m2.transpose();
  CHECK_THAT((g.combined_covariance_m2 - expected).norm(), WithinAbs(0.0, 1e-9));
}

TEST_CASE("Pc does not depend on which object is called 1", "[conjunction][geometry]") {
  Conjunction c = test::synthetic_conjunction(Vector3d(40, 0, 30), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  const double pc = conjunction_pc(c, 10.0).pc.pc;
  std::swap(c.object1, c.object2);
  CHECK_THAT(conjunction_pc(c, 10.0).pc.pc, WithinRel(pc, 1e-12));
}

TEST_CASE("bad states and covariances are rejected with the quantity named", "[conjunction][geometry]") {
  Conjunction c = test::synthetic_conjunction(Vector3d(40, 0, 30), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  Conjunction negative = c;
  negative.object2.covariance_rtn(1, 1) = -1.0;
  CHECK_THROWS_WITH(encounter_geometry(negative), Catch::Contains("object 2 variance CT_T"));
  Conjunction nan = c;
  nan.object1.r_m(0) = std::nan("");
  CHECK_THROWS_WITH(encounter_geometry(nan), Catch::Contains("object 1 position"));
  Conjunction same_velocity = c;
  same_velocity.object2.v_mps = same_velocity.object1.v_mps;
  CHECK_THROWS_AS(encounter_geometry(same_velocity), cavoid::invalid_argument);
}

TEST_CASE("hard-body radius: user, then CDM 2.0 HBRs summed, then COMMENT HBR, else an error", "[conjunction][hbr]") {
  Conjunction c = test::synthetic_conjunction(Vector3d(40, 0, 30), Vector3d(50, 400, 20), Vector3d(80, 900, 40));
  c.source = "x.cdm";
  CHECK_THROWS_WITH(resolve_hard_body_radius(c), Catch::Contains("x.cdm: no hard-body radius"));
  c.hbr_comment_m = 12.0;
  CHECK(resolve_hard_body_radius(c).hbr_m == 12.0);
  CHECK(resolve_hard_body_radius(c).source == "comment");
  c.object1.hbr_m = 3.0;
  const HardBodyRadius one = resolve_hard_body_radius(c);
  CHECK(one.hbr_m == 3.0);
  CHECK(one.source == "cdm");
  REQUIRE(one.warnings.size() == 1);
  CHECK_THAT(one.warnings[0], Catch::Contains("OBJECT2 has no HBR"));
  c.object2.hbr_m = 2.5;
  CHECK(resolve_hard_body_radius(c).hbr_m == 5.5);
  CHECK(resolve_hard_body_radius(c).warnings.empty());
  CHECK(resolve_hard_body_radius(c, 7.0).hbr_m == 7.0);
  CHECK_THROWS_WITH(resolve_hard_body_radius(c, -1.0), Catch::Contains("hbr_m"));
}
