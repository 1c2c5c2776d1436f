#pragma once
// The impulse maps of the Kepler and J2 models from the state transition matrix back from TCA
// (kepler_transition_model.cpp, j2_transition_model.cpp).
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/relative/kepler_transition_model.hpp"

namespace cavoid::detail {

/// B, dB/dt and D in the RTN axes at TCA (rtn_tca) of an impulse in the RTN axes at the burn
/// (rtn_b), from phi_b_tca = Phi(b, TCA) = [A B; C D]: Phi(TCA, b) is its symplectic inverse
/// [D^T -B^T; -C^T A^T], so B(t) = -B^T and D(t) = A^T; dB/dt = Phi_rr M_b - Phi_rv [w x] M_b
/// with w the RTN frame's angular velocity at the burn.
ImpulseMaps impulse_maps_of_stm(const Matrix6d& phi_b_tca, const Matrix3d& rtn_tca, const Matrix3d& rtn_b,
                                const Vector3d& w);

}  // namespace cavoid::detail
