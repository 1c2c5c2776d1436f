#pragma once
/// @file manoeuvred_ephemeris.hpp
/// The manoeuvring object's trajectory after a burn, sampled for an ephemeris (io/oem.hpp):
/// from the burn (the post-burn state) to t_after_tca_s after the CDM's TCA, every step_s
/// seconds (the last step may be shorter), propagated with the verifier's gravity (point mass
/// + J2 for --dynamics j2) by CVODE from step to step at rtol 1e-13.

#include <vector>

#include "cavoid/astro/conic.hpp"
#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct EphemerisPoint {
  double t_from_tca_s = 0.0;  ///< seconds from the CDM's TCA (negative before it)
  KeplerState state;          ///< inertial (the CDM's frame) [m], [m/s]
};

/// Throws cavoid::invalid_argument for t_before_tca_s outside the verifier's window, step_s
/// <= 0, t_after_tca_s < 0 or more than max_ephemeris_points points.
std::vector<EphemerisPoint> manoeuvred_ephemeris(const BurnVerifier& verifier, double t_before_tca_s,
                                                 const Vector3d& dv_rtn_mps, double step_s, double t_after_tca_s);

inline constexpr int max_ephemeris_points = 1000000;

}  // namespace cavoid
