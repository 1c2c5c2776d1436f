#pragma once
// The refinement loop the verifiers share (burn_verification.cpp, execution_error_verification.cpp,
// several_verification.cpp): the planned burn scaled, dv = s dv_plan, and s moved by secant steps
// on the verified violation v(s) until |v| <= ln(1 + relative_tolerance), that is
// |ratio - 1| <= tol on the ratio Pc / max_pc (or min_miss / miss).
#include <algorithm>
#include <cmath>
#include <limits>

#include "cavoid/avoidance/burn_verification.hpp"

namespace cavoid::detail {

/// |v| <= ln(1 + relative_tolerance).
inline bool violation_within(double v, double relative_tolerance) {
  const double tol = std::log1p(relative_tolerance);
  return v <= tol && v >= -tol;
}

/// The secant iteration on the scale from s = 1, where the violation is v: each step the root of
/// the secant through the last two scales (the first with `slope`, the linear model's; without a
/// usable slope a 10 % step, the secant taken next time), clamped to [s / f, s f] with f =
/// max_step_factor, counted in `iterations`, then at(s, v) verifies the burn at s (setting v and
/// keeping the encounter) and returns false on a failure, which ends the loop. Stops at
/// max_iterations. Returns false when at() failed; v is then the last successful violation.
template <class At>
bool secant_on_scale(double& v, double slope, const VerificationOptions& options, int& iterations, At&& at) {
  double s = 1.0, s_prev = std::numeric_limits<double>::quiet_NaN(), v_prev = s_prev;
  while (!violation_within(v, options.relative_tolerance) && iterations < options.max_iterations) {
    if (std::isfinite(s_prev) && s != s_prev) slope = (v - v_prev) / (s - s_prev);
    double next = std::isfinite(slope) && slope < 0.0 ? s - v / slope : (v > 0.0 ? 1.1 * s : 0.9 * s);
    next = std::clamp(next, s / options.max_step_factor, s * options.max_step_factor);
    s_prev = s, v_prev = v;
    s = next;
    ++iterations;
    if (!at(s, v)) return false;
  }
  return true;
}

/// secant_on_scale for one encounter: evaluate(s) is the verified encounter at s dv_plan (found
/// false, with its message, on a failure; it may throw, to the caller); the last found one is
/// kept in `out` with its burn, a failure's message in out.message.
template <class Evaluate>
bool secant_on_encounter(RefinedBurn& out, double& v, double slope, const Vector3d& dv_plan,
                         const VerificationOptions& options, Evaluate&& evaluate) {
  return secant_on_scale(v, slope, options, out.iterations, [&](double s, double& v_s) {
    const VerifiedEncounter e = evaluate(s);
    if (!e.found) {
      out.message = e.message;
      return false;
    }
    out.encounter = e;
    out.dv_rtn_mps = s * dv_plan;
    v_s = e.violation;
    return true;
  });
}

}  // namespace cavoid::detail
