// Encounter-plane geometry of a conjunction; see encounter_geometry.hpp.
#include "cavoid/conjunction/encounter_geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {
namespace {

/// The smallest relative speed, in units of the velocities' rounding eps max |v|.
constexpr double min_relative_speed_rounding_multiple = 1e4;

/// The largest |P_ij - P_ji| / sqrt(P_ii P_jj) of the position block (0 for a symmetric one).
double position_covariance_asymmetry(const Matrix6d& p) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) {
      const double d = std::abs(p(i, j) - p(j, i));
      if (d == 0.0) continue;
      const double scale = std::sqrt(std::abs(p(i, i))) * std::sqrt(std::abs(p(j, j)));
      worst = std::max(worst, scale > 0.0 ? d / scale : std::numeric_limits<double>::infinity());
    }
  return worst;
}

void check_object(const ConjunctionObject& o, const char* which_name) {
  // The messages are built only on failure: this runs once per Pc.
  const double asymmetry = position_covariance_asymmetry(o.covariance_rtn);
  const double r = o.r_m.norm(), v = o.v_mps.norm();
  if (o.r_m.allFinite() && o.v_mps.allFinite() && o.covariance_rtn.allFinite() &&
      (o.covariance_rtn.diagonal().head<3>().array() >= 0.0).all() && asymmetry <= pc_covariance_asymmetry_tolerance &&
      r >= constants::earth_polar_radius_m && v < constants::speed_of_light_mps)
    return;
  const std::string which(which_name);
  for (int i = 0; i < 3; ++i) {
    detail::require_finite((which + " position [m]").c_str(), o.r_m(i));
    detail::require_finite((which + " velocity [m/s]").c_str(), o.v_mps(i));
  }
  for (int i = 0; i < 36; ++i) detail::require_finite((which + " RTN covariance element").c_str(), o.covariance_rtn(i));
  // Physical limits: a state inside the Earth (below its polar radius, at any latitude) or
  // faster than light is not an orbiting object (such states were once planned).
  if (!(r >= constants::earth_polar_radius_m))
    detail::throw_invalid(which + " distance from the Earth's centre |r| [m]", r,
                          "must be >= the Earth's polar radius 6356752 m (the object would be inside the Earth)");
  if (!(v < constants::speed_of_light_mps))
    detail::throw_invalid(which + " speed |v| [m/s]", v, "must be below the speed of light");
  static const char* names[3] = {"CR_R", "CT_T", "CN_N"};
  for (int i = 0; i < 3; ++i)
    if (o.covariance_rtn(i, i) < 0.0)
      detail::throw_invalid(which + " variance " + names[i] + " [m^2]", o.covariance_rtn(i, i), "must be >= 0");
  // A covariance is symmetric: rounding (a few ulps) is averaged below, more is an input error.
  detail::throw_invalid(which + " RTN position covariance asymmetry max |P_ij - P_ji| / sqrt(P_ii P_jj)", asymmetry,
                        "must be <= 1e-9 (a covariance is symmetric)");
}

}  // namespace

Matrix3d rtn_to_inertial(const Vector3d& r_m, const Vector3d& v_mps) {
  const double r = r_m.norm();
  const Vector3d h = r_m.cross(v_mps);
  const double hn = h.norm();
  if (!(r > 0.0) || !(hn > 1e-12 * r * v_mps.norm()))
    detail::throw_invalid("|r x v| [m^2/s]", hn, "must be > 0 (position zero or parallel to velocity: no RTN frame)");
  Matrix3d m;
  m.col(0) = r_m / r;
  m.col(2) = h / hn;
  m.col(1) = m.col(2).cross(m.col(0));
  return m;
}

EncounterGeometry encounter_geometry(const Conjunction& c) {
  // Messages name the file (one of several in a several-file plan).
  const std::string prefix = c.source.empty() ? std::string() : c.source + ": ";
  check_object(c.object1, (prefix + "object 1").c_str());
  check_object(c.object2, (prefix + "object 2").c_str());
  EncounterGeometry g;
  g.relative_position_m = c.object1.r_m - c.object2.r_m;
  g.relative_velocity_mps = c.object1.v_mps - c.object2.v_mps;
  g.miss_distance_m = g.relative_position_m.norm();
  g.relative_speed_mps = g.relative_velocity_mps.norm();
  // The encounter plane is perpendicular to v1 - v2, which carries the rounding of the two
  // velocities, eps max(|v1|, |v2|): below 1e4 times that its direction is not known to 1e-4
  // rad (1.7e-8 m/s at 7.5 km/s; without the floor a 1e-9 m/s encounter was accepted).
  const double speed_floor = min_relative_speed_rounding_multiple * std::numeric_limits<double>::epsilon() *
                             std::max(c.object1.v_mps.norm(), c.object2.v_mps.norm());
  if (!(g.relative_speed_mps > speed_floor))
    detail::throw_invalid(prefix + "relative speed |v1 - v2| [m/s]", g.relative_speed_mps,
                          "must be > " + detail::format_value(speed_floor) +
                              " (1e4 times the rounding of the velocities): the encounter plane is undefined");
  const Matrix3d m1 = rtn_to_inertial(c.object1.r_m, c.object1.v_mps);
  const Matrix3d m2 = rtn_to_inertial(c.object2.r_m, c.object2.v_mps);
  const Matrix3d p1 = c.object1.covariance_rtn.topLeftCorner<3, 3>();
  const Matrix3d p2 = c.object2.covariance_rtn.topLeftCorner<3, 3>();
  // Symmetrise: a CDM gives the lower triangle, and Matrix6d may carry both.
  g.combined_covariance_m2 =
      m1 * (0.5 * (p1 + p1.transpose())) * m1.transpose() + m2 * (0.5 * (p2 + p2.transpose())) * m2.transpose();

  const Vector3d along = g.relative_velocity_mps / g.relative_speed_mps;
  Vector3d e1 = g.relative_position_m - g.relative_position_m.dot(along) * along;
  if (!(e1.norm() > 1e-12 * std::max(1.0, g.miss_distance_m))) {
    // Zero miss in the plane: any in-plane axis will do; take the one closest to object 1's radial.
    e1 = m1.col(0) - m1.col(0).dot(along) * along;
    if (e1.norm() < 1e-6) e1 = m1.col(2) - m1.col(2).dot(along) * along;
  }
  e1.normalize();
  g.plane_axes.col(0) = e1;
  g.plane_axes.col(1) = along.cross(e1);
  g.miss_m = g.plane_axes.transpose() * g.relative_position_m;
  g.covariance_m2 = g.plane_axes.transpose() * g.combined_covariance_m2 * g.plane_axes;
  return g;
}

}  // namespace cavoid
