#pragma once
/// @file conjunction.hpp
/// A conjunction between two objects at the time of closest approach (TCA), as a CDM
/// gives it, in SI units and an inertial frame: what the collision-probability and
/// Pc-sized-manoeuvre code consumes, independent of how it was read.

#include <optional>
#include <string>
#include <vector>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// One object of a conjunction at TCA.
struct ConjunctionObject {
  /// OBJECT_DESIGNATOR and OBJECT_NAME as given (may be empty).
  std::string designator;
  std::string name;
  /// Position [m] and velocity [m/s] at TCA in an inertial frame common to both objects
  /// (EME2000/GCRF/ICRF as given; an ITRF state has had omega_E x r added to its velocity).
  Vector3d r_m = Vector3d::Zero();
  Vector3d v_mps = Vector3d::Zero();
  /// Position-velocity covariance in the object's own RTN frame at TCA (radial, transverse,
  /// normal, built from r_m and v_mps): [m^2], [m^2/s], [m^2/s^2].
  Matrix6d covariance_rtn = Matrix6d::Zero();
  /// Hard-body radius of this object [m], when the message gives one (CDM 2.0 HBR keyword).
  std::optional<double> hbr_m;
};

struct Conjunction {
  /// Where it came from (a file path as given by the user, or empty).
  std::string source;
  std::string message_id;
  /// TCA as written in the message (UTC, ISO 8601 or day-of-year form).
  std::string tca_utc;
  /// REF_FRAME of the states as written (EME2000, GCRF, ICRF or ITRF).
  std::string ref_frame;
  ConjunctionObject object1, object2;
  /// A combined hard-body radius [m] found in a `COMMENT HBR = ...` line (CARA's style).
  std::optional<double> hbr_comment_m;
  /// Notes for the user about what was accepted although the standard does not allow it.
  std::vector<std::string> warnings;
};

}  // namespace cavoid
