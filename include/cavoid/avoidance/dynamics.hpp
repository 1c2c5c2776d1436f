#pragma once
/// @file dynamics.hpp
/// Which dynamics a conjunction's burn is planned and verified with, and the objects that
/// implement them for one conjunction:
///  * cw: Clohessy-Wiltshire about the circle of the manoeuvring object's vis-viva semi-major
///    axis (the memo's model; no verification);
///  * kepler: the exact linearised two-body map about the object's actual orbit
///    (relative/kepler_transition_model.hpp), verified by nonlinear two-body propagation;
///  * j2: the linearised point-mass + J2 map (relative/j2_transition_model.hpp), verified by
///    nonlinear point-mass + J2 propagation (avoidance/burn_verification.hpp).
/// Constants: mu = 3.986004418e14 m^3/s^2, J2 = 1.08262668e-3, R = 6378137 m, pole = the
/// frame's z axis (EME2000).

#include <memory>
#include <string>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/burn_verification.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

enum class Dynamics { cw, kepler, j2 };

/// "cw", "kepler", "j2".
const char* dynamics_name(Dynamics d);
/// Inverse of dynamics_name; throws cavoid::invalid_argument naming the value otherwise.
Dynamics parse_dynamics(const std::string& name);

/// The gravity of the verification: point mass for kepler, point mass + J2 for j2 (and cw).
GravityModel dynamics_gravity(Dynamics d);

/// The linear model of the manoeuvring object (1 or 2) for burns up to t_max_before_tca_s
/// before TCA. Throws cavoid::invalid_argument for an unbound or sub-surface orbit (kepler,
/// j2) or a bad object.
std::shared_ptr<const LinearTransitionModel> make_transition_model(Dynamics d, const Conjunction& conjunction,
                                                                   int manoeuvring_object, double t_max_before_tca_s);

/// The verifier of `d`'s burns (for cw: verification under J2). When `model` is the J2 model
/// of the same object, its reference trajectory is shared rather than integrated again.
std::unique_ptr<BurnVerifier> make_verifier(Dynamics d, const Conjunction& conjunction, double hbr_m,
                                            const AvoidanceRequirement& requirement, int manoeuvring_object,
                                            double t_max_before_tca_s,
                                            const std::shared_ptr<const LinearTransitionModel>& model = nullptr,
                                            const VerificationOptions& options = {});

/// d v / d s at s = 1 of the linear model for dv(s) = s dv_rtn_mps: grad v(m) . A(t) dv, the
/// refinement's first Jacobian (NaN for a zero burn).
double linear_violation_slope(const AvoidanceProblem& problem, double t_before_tca_s, const Vector3d& dv_rtn_mps);

}  // namespace cavoid
