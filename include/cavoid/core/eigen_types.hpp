#pragma once
/// @file eigen_types.hpp
/// Fixed-size Eigen aliases used throughout cavoid.

#include <Eigen/Core>

namespace cavoid {

template <class Scalar>
using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <class Scalar>
using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

using Vector2d = Vector2<double>;
using Vector3d = Vector3<double>;
using Vector6d = Vector6<double>;
using Matrix3d = Matrix3<double>;
using Matrix6d = Matrix6<double>;
using Matrix2d = Eigen::Matrix2d;
/// A map from a 3-vector to a 2-vector, e.g. encounter-plane miss [m] per impulse [m/s].
using Matrix23d = Eigen::Matrix<double, 2, 3>;
/// A map from a 2-vector to a 3-vector, e.g. a pseudo-inverse of a Matrix23d.
using Matrix32d = Eigen::Matrix<double, 3, 2>;

}  // namespace cavoid
