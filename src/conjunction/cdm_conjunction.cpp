// From the CDM as written to the inertial, SI conjunction record.

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/core/errors.hpp"
#include "cdm_values.hpp"

namespace cavoid {
namespace {

enum class FrameKind { inertial, earth_fixed };

FrameKind frame_kind(const Cdm& cdm, const CdmObject& o, cdm_detail::Reporter& rep) {
  std::string f;
  for (char c : o.ref_frame) f += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (f == "EME2000" || f == "GCRF" || f == "ICRF") return FrameKind::inertial;
  // ITRF in CDM 1.0; the 2.0 draft's SANA frames name realisations (ITRF-93, ITRF2000, ...).
  // Only those names: ITRF, then optionally '-' and a two- or four-digit year.
  if (f.rfind("ITRF", 0) == 0) {
    std::string_view year = std::string_view(f).substr(4);
    if (!year.empty() && year[0] == '-') year.remove_prefix(1);
    const bool digits = std::all_of(year.begin(), year.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if ((f.size() == 4) || (digits && (year.size() == 2 || year.size() == 4))) return FrameKind::earth_fixed;
  }
  (void)cdm;
  rep.fail(o.ref_frame_line, "REF_FRAME",
           "'" + o.ref_frame.substr(0, 40) + "' (" + o.object +
               ") is not supported: cavoid reads EME2000, GCRF, ICRF (inertial) and ITRF (Earth-fixed)");
}

/// Rows: the R, T, N unit vectors of the object's RTN frame (r x v != 0 checked before).
Matrix3d inertial_to_rtn(const ConjunctionObject& o) {
  const Vector3d r_hat = o.r_m.normalized();
  const Vector3d n_hat = o.r_m.cross(o.v_mps).normalized();
  Matrix3d m;
  m.row(0) = r_hat.transpose();
  m.row(1) = n_hat.cross(r_hat).transpose();
  m.row(2) = n_hat.transpose();
  return m;
}

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}

ConjunctionObject convert(const Cdm& cdm, const CdmObject& o, FrameKind kind, cdm_detail::Reporter& rep) {
  constexpr double m_per_km = 1000.0;
  ConjunctionObject out;
  out.designator = o.object_designator;
  out.name = o.object_name;
  out.r_m = o.position_km * m_per_km;
  out.v_mps = o.velocity_kmps * m_per_km;
  if (kind == FrameKind::earth_fixed) {
    // The state is in a frame spinning with the Earth: at the common instant it differs
    // from an inertial frame by a rotation (harmless: Pc is invariant under it) and by the
    // transport velocity omega x r (not harmless: it changes the relative velocity).
    const Vector3d omega(0.0, 0.0, earth_rotation_rate_radps);
    out.v_mps += omega.cross(out.r_m);
  }
  out.covariance_rtn = o.covariance_rtn_6x6();
  out.hbr_m = o.hbr_m;
  // Finite in the file is not enough: 1e308 km overflows in metres, and what Pc does with
  // the states (cross products, squares) overflows far sooner. Bounds no geocentric
  // conjunction comes near: 1e10 m is 26 lunar distances, 1e6 m/s 90 times escape speed.
  constexpr double max_position_m = 1e10, max_speed_mps = 1e6, max_covariance_si = 1e30;
  if (!(out.r_m.norm() <= max_position_m)) {
    rep.fail(o.object_line, "X", o.object + " position |r| = " + fmt(out.r_m.norm()) + " m: beyond 1e10 m");
  }
  if (!(out.v_mps.norm() <= max_speed_mps)) {
    rep.fail(o.object_line, "X_DOT", o.object + " velocity |v| = " + fmt(out.v_mps.norm()) + " m/s: beyond 1e6 m/s");
  }
  if (!(out.covariance_rtn.cwiseAbs().maxCoeff() <= max_covariance_si)) {
    rep.fail(o.object_line, "CR_R", o.object + " covariance has an element beyond 1e30 (SI units)");
  }
  const double h = out.r_m.cross(out.v_mps).norm();
  if (!(h > 0.0) || !(out.r_m.norm() > 0.0)) {
    rep.fail(o.object_line, "X", o.object + " state has r x v = 0: its RTN frame (of the covariance) is undefined");
  }
  (void)cdm;
  return out;
}

/// The states are geocentric: cavoid's frames and mu are the Earth's (CDM 2.0 ORBIT_CENTER).
void check_orbit_centres(const Cdm& cdm, cdm_detail::Reporter& rep) {
  for (const CdmObject* o : {&cdm.object1, &cdm.object2}) {
    if (const CdmEntry* centre = o->metadata.find("ORBIT_CENTER");
        centre && !cdm_detail::iequal(centre->value, "EARTH"))
      rep.fail(
          centre->line, "ORBIT_CENTER",
          "'" + centre->value.substr(0, 40) + "' (" + o->object + "): cavoid reads geocentric states only (EARTH)");
  }
}

/// The message's RELATIVE_POSITION/VELOCITY_R/T/N (object 2 relative to object 1, in object
/// 1's RTN, `to_rtn`) against the states' `inertial` difference: a warning beyond abs + 1e-3
/// relative, naming the opposite sign when that is what it is.
void check_relative_rtn(const Cdm& cdm, const Matrix3d& to_rtn, const std::optional<Vector3d>& given,
                        const Vector3d& inertial, double abs, double rel, const char* key, const char* unit,
                        cdm_detail::Reporter& rep) {
  if (!given) return;
  const Vector3d computed = to_rtn * inertial;
  const double tol = abs + rel * computed.norm();
  if ((*given - computed).norm() <= tol) return;
  std::string what = "(" + fmt((*given)[0]) + ", " + fmt((*given)[1]) + ", " + fmt((*given)[2]) + ") " + unit +
                     ", but the states give (" + fmt(computed[0]) + ", " + fmt(computed[1]) + ", " + fmt(computed[2]) +
                     ")";
  if ((*given + computed).norm() <= tol) what += ": the opposite sign (object 1 relative to object 2)";
  rep.warn(cdm.tca_line, key, what + "; the states are used");
}

/// The message's own relative data against the states: a disagreement means a frame or unit
/// problem somewhere. The message rounds MISS_DISTANCE (CARA: to the metre) and the states;
/// 1 m (0.5 m/s) + 1e-3 relative covers that, not a wrong unit or sign.
void check_relative_data(const Cdm& cdm, const Conjunction& c, cdm_detail::Reporter& rep) {
  constexpr double miss_abs_m = 1.0, speed_abs_mps = 0.5, consistency_rel = 1e-3;
  const double miss = (c.object2.r_m - c.object1.r_m).norm();
  const double speed = (c.object2.v_mps - c.object1.v_mps).norm();
  if (cdm.miss_distance_m && std::abs(miss - *cdm.miss_distance_m) > miss_abs_m + consistency_rel * miss) {
    rep.warn(cdm.tca_line, "MISS_DISTANCE",
             fmt(*cdm.miss_distance_m) + " m, but the states give " + fmt(miss) + " m: the states are used");
  }
  if (cdm.relative_speed_mps && std::abs(speed - *cdm.relative_speed_mps) > speed_abs_mps + consistency_rel * speed) {
    rep.warn(cdm.tca_line, "RELATIVE_SPEED",
             fmt(*cdm.relative_speed_mps) + " m/s, but the states give " + fmt(speed) + " m/s: the states are used");
  }
  const Matrix3d to_rtn = inertial_to_rtn(c.object1);
  check_relative_rtn(cdm, to_rtn, cdm.relative_position_rtn_m, c.object2.r_m - c.object1.r_m, miss_abs_m,
                     consistency_rel, "RELATIVE_POSITION_R/T/N", "m", rep);
  constexpr double rtn_velocity_abs_mps = 0.1;  // CARA prints the components to 0.1 m/s
  check_relative_rtn(cdm, to_rtn, cdm.relative_velocity_rtn_mps, c.object2.v_mps - c.object1.v_mps,
                     rtn_velocity_abs_mps, consistency_rel, "RELATIVE_VELOCITY_R/T/N", "m/s", rep);
}

}  // namespace

Conjunction conjunction_from_cdm(const Cdm& cdm) {
  cdm_detail::Reporter rep(cdm.source);
  check_orbit_centres(cdm, rep);
  const FrameKind k1 = frame_kind(cdm, cdm.object1, rep);
  const FrameKind k2 = frame_kind(cdm, cdm.object2, rep);
  // Frame names compare without case (eme2000 is EME2000: the standard's values are
  // upper case, and nothing distinguishes the spellings).
  if (!cdm_detail::iequal(cdm.object1.ref_frame, cdm.object2.ref_frame)) {
    rep.fail(cdm.object2.ref_frame_line, "REF_FRAME",
             "OBJECT2 is in " + cdm.object2.ref_frame + ", OBJECT1 in " + cdm.object1.ref_frame +
                 ": cavoid does not transform between frames");
  }
  Conjunction c;
  c.source = cdm.source;
  c.message_id = cdm.message_id;
  c.tca_utc = cdm.tca;
  c.ref_frame = cdm.object1.ref_frame;
  c.object1 = convert(cdm, cdm.object1, k1, rep);
  c.object2 = convert(cdm, cdm.object2, k2, rep);
  c.hbr_comment_m = cdm.hbr_comment_m;
  c.warnings = cdm.warnings;
  check_relative_data(cdm, c, rep);
  for (auto& w : rep.take_warnings()) c.warnings.push_back(std::move(w));
  return c;
}

Conjunction read_conjunction(const std::string& path) { return conjunction_from_cdm(read_cdm_file(path)); }

void recompute_relative_state(Cdm& cdm) {
  const Conjunction c = conjunction_from_cdm(cdm);
  const Matrix3d to_rtn = inertial_to_rtn(c.object1);
  const Vector3d dr = c.object2.r_m - c.object1.r_m, dv = c.object2.v_mps - c.object1.v_mps;
  cdm.miss_distance_m = dr.norm();
  cdm.relative_speed_mps = dv.norm();
  cdm.relative_position_rtn_m = to_rtn * dr;
  cdm.relative_velocity_rtn_mps = to_rtn * dv;
}

}  // namespace cavoid
