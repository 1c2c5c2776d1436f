#pragma once
/// @file encounter_geometry.hpp
/// The short-term encounter frame of a conjunction at TCA: combined position covariance,
/// the encounter plane perpendicular to the relative velocity, the miss vector in it and the
/// projected 2x2 covariance (Foster 1992; Chan 2008; CARA's PcCircle does the same).

#include <Eigen/Core>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// Columns R, T, N of an object's RTN frame in the inertial frame of (r, v): R = r / |r|,
/// N = r x v / |r x v|, T = N x R. Throws cavoid::invalid_argument for r = 0 or r parallel to v.
Matrix3d rtn_to_inertial(const Vector3d& r_m, const Vector3d& v_mps);

struct EncounterGeometry {
  /// Relative state object1 - object2, inertial [m], [m/s].
  Vector3d relative_position_m = Vector3d::Zero();
  Vector3d relative_velocity_mps = Vector3d::Zero();
  /// Sum of both objects' position covariances, each rotated from its own RTN frame [m^2].
  Matrix3d combined_covariance_m2 = Matrix3d::Zero();
  /// Inertial unit vectors spanning the encounter plane (perpendicular to the relative
  /// velocity): column 0 along the relative position's component in the plane, column 1 =
  /// v_rel / |v_rel| x column 0.
  Eigen::Matrix<double, 3, 2> plane_axes = Eigen::Matrix<double, 3, 2>::Zero();
  /// Miss vector (plane_axes^T relative_position) [m] and projected covariance [m^2].
  Vector2d miss_m = Vector2d::Zero();
  Matrix2d covariance_m2 = Matrix2d::Zero();
  /// |relative_position| [m] (the CDM's MISS_DISTANCE) and |relative_velocity| [m/s].
  double miss_distance_m = 0.0;
  double relative_speed_mps = 0.0;
};

/// Throws cavoid::invalid_argument naming the object and quantity for a non-finite state or
/// covariance, a negative variance, zero relative velocity, or a degenerate RTN frame.
EncounterGeometry encounter_geometry(const Conjunction& conjunction);

}  // namespace cavoid
