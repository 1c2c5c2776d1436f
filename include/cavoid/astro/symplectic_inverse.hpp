#pragma once
/// @file symplectic_inverse.hpp
/// The inverse of a state-transition matrix of a Hamiltonian system without inverting it.
///
/// A transition matrix Phi of (r, v) under a conservative force is symplectic,
/// Phi^T J Phi = J with J = [0, I; -I, 0], so Phi^-1 = -J Phi^T J. For Phi = [A, B; C, D]
/// (3x3 blocks) that is [D^T, -B^T; -C^T, A^T]: exact, and as accurate as Phi is symplectic
/// (to rounding for kepler_stm.hpp; to the integrator's tolerance for a propagated Phi).

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// Phi^-1 = [D^T, -B^T; -C^T, A^T] of a symplectic Phi = [A, B; C, D] (see the file comment).
inline Matrix6d symplectic_inverse(const Matrix6d& phi) {
  Matrix6d inv;
  inv.topLeftCorner<3, 3>() = phi.bottomRightCorner<3, 3>().transpose();
  inv.topRightCorner<3, 3>() = -phi.topRightCorner<3, 3>().transpose();
  inv.bottomLeftCorner<3, 3>() = -phi.bottomLeftCorner<3, 3>().transpose();
  inv.bottomRightCorner<3, 3>() = phi.topLeftCorner<3, 3>().transpose();
  return inv;
}

}  // namespace cavoid
