#include "cavoid/io/oem.hpp"

#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/conjunction/utc_time.hpp"

using namespace cavoid;

namespace {

/// Independent truth: RK4 (0.5 s steps) of point mass + J2 typed again here (the
/// library's constants), its own RTN frame for the burn.
Vector3d accel_here(const Vector3d& r) {
  const double mu = 3.986004418e14, j2 = 1.08262668e-3, re = 6378137.0;
  const double rn = r.norm(), z2 = r(2) * r(2) / (rn * rn), f = -1.5 * j2 * mu * re * re / std::pow(rn, 5);
  return -mu * r / std::pow(rn, 3) + f * Vector3d(r(0) * (1 - 5 * z2), r(1) * (1 - 5 * z2), r(2) * (3 - 5 * z2));
}
KeplerState rk4_here(KeplerState s, double dt) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / 0.5)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const Vector3d k1r = s.v_mps, k1v = accel_here(s.r_m);
    const Vector3d k2r = s.v_mps + 0.5 * h * k1v, k2v = accel_here(s.r_m + 0.5 * h * k1r);
    const Vector3d k3r = s.v_mps + 0.5 * h * k2v, k3v = accel_here(s.r_m + 0.5 * h * k2r);
    const Vector3d k4r = s.v_mps + h * k3v, k4v = accel_here(s.r_m + h * k3r);
    s.r_m += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    s.v_mps += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return s;
}

/// The OEM against RK4 over 2 h + one orbit: RK4 at 0.5 s is good to ~1e-6 m, CVODE at rtol
/// 1e-13 chained over 60 s steps to ~1e-3 m, the file prints micrometres: 1 cm and 1e-5 m/s.
constexpr double oem_position_m = 1e-2, oem_velocity_mps = 1e-5;

}  // namespace

TEST_CASE("OEM: UTC epochs round-trip through the CDM time parser", "[oem]") {
  for (double s : {0.0, 86399.9999996, 7.393656e8 + 0.25, -3600.5, 1e9}) {
    const std::string text = format_utc_since_2000(s);
    INFO(s << " -> " << text);
    CHECK(std::abs(utc_seconds_since_2000(text) - s) <= 1e-6);
  }
  CHECK(format_utc_since_2000(0.0) == "2000-01-01T00:00:00.000000");
  CHECK(format_utc_since_2000(59.9999996) == "2000-01-01T00:01:00.000000");
}

TEST_CASE("OEM: the manoeuvred ephemeris matches an independent RK4 propagation of the burn", "[oem]") {
  const Conjunction c = read_conjunction(std::string(CAVOID_CDM_DATA_DIR) +
                                         "/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  const double hbr = resolve_hard_body_radius(c).hbr_m;
  const auto req = AvoidanceRequirement::pc_at_most(1e-4);
  const double t = 2 * 3600.0;
  const auto model = make_transition_model(Dynamics::j2, c, 1, t);
  const AvoidanceProblem problem(c, hbr, req, 1, model);
  const AvoidanceBurn b = ExactAvoidancePlanner(problem).plan_at(t);
  REQUIRE(b.status == AvoidanceStatus::ok);
  const auto verifier = make_verifier(Dynamics::j2, c, hbr, req, 1, t, model);
  const double period = 2 * constants::pi * model->time_scale_s();
  const auto points = manoeuvred_ephemeris(*verifier, t, b.dv_rtn_mps, 60.0, period);
  OemHeader header;
  header.object_name = "METOP-B";
  header.object_id = "38771";
  header.tca_utc = c.tca_utc;
  header.comments = {"test"};
  std::ostringstream out;
  write_oem_kvn(out, header, points);
  const std::string text = out.str();
  CHECK(text.rfind("CCSDS_OEM_VERS = 2.0\n", 0) == 0);
  CHECK(text.find("REF_FRAME = EME2000\nTIME_SYSTEM = UTC\n") != std::string::npos);
  // Read the data lines back with the stream, not with cavoid.
  std::istringstream in(text.substr(text.find("META_STOP\n") + 10));
  KeplerState truth = rk4_here({c.object1.r_m, c.object1.v_mps}, -t);
  Matrix3d m;
  m.col(0) = truth.r_m.normalized();
  m.col(2) = truth.r_m.cross(truth.v_mps).normalized();
  m.col(1) = m.col(2).cross(m.col(0));
  truth.v_mps += m * b.dv_rtn_mps;
  const double tca = utc_seconds_since_2000(c.tca_utc);
  double previous = -t;
  int lines = 0;
  std::string epoch;
  double x, y, z, vx, vy, vz;
  while (in >> epoch >> x >> y >> z >> vx >> vy >> vz) {
    const double tau = utc_seconds_since_2000(epoch) - tca;
    truth = rk4_here(truth, tau - previous);
    previous = tau;
    const Vector3d r = 1e3 * Vector3d(x, y, z), v = 1e3 * Vector3d(vx, vy, vz);
    INFO("epoch " << epoch << ": " << (r - truth.r_m).norm() << " m, " << (v - truth.v_mps).norm() << " m/s");
    CHECK((r - truth.r_m).norm() <= oem_position_m);
    CHECK((v - truth.v_mps).norm() <= oem_velocity_mps);
    ++lines;
  }
  CHECK(lines == static_cast<int>(points.size()));
  CHECK(std::abs(previous - period) < 1e-3);
}
