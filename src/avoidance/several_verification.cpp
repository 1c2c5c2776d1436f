// Verification and refinement of one burn for several conjunctions; see several_verification.hpp.
#include "cavoid/avoidance/several_verification.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "cavoid/avoidance/aggregate_pc.hpp"
#include "cavoid/avoidance/execution_error_verification.hpp"
#include "cavoid/core/errors.hpp"
#include "scale_secant.hpp"

namespace cavoid {

double RefinedSeveralBurn::pc_max() const {
  double r = 0.0;
  for (const auto& e : encounters) r = std::max(r, e.pc);
  return r;
}

double RefinedSeveralBurn::miss_min_m() const {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& e : encounters) r = std::min(r, e.miss_m.norm());
  return r;
}

const VerifiedEncounter& RefinedSeveralBurn::binding() const {
  if (encounters.empty()) throw invalid_argument("RefinedSeveralBurn: no encounters");
  return *std::max_element(
      encounters.begin(), encounters.end(),
      [](const VerifiedEncounter& a, const VerifiedEncounter& b) { return a.violation < b.violation; });
}

SeveralBurnVerifier::SeveralBurnVerifier(Dynamics dynamics, const std::vector<Conjunction>& conjunctions,
                                         const std::vector<double>& hbr_m, const AvoidanceRequirement& requirement,
                                         int object, const SeveralConjunctions& several, double t_max,
                                         const VerificationOptions& options)
    : problems_(several.problems), offsets_(several.tca_offsets_s), options_(options) {
  const std::size_t n = conjunctions.size();
  if (hbr_m.size() != n || several.problems.size() != n || several.tca_offsets_s.size() != n)
    throw invalid_argument("SeveralBurnVerifier: " + std::to_string(n) +
                           " conjunctions but mismatched hard-body radii, problems or offsets");
  detail::require_positive("t_max_before_first_tca_s", t_max);
  for (std::size_t i = 0; i < n; ++i)
    verifiers_.push_back(make_verifier(dynamics, conjunctions[i], hbr_m[i], requirement, object, t_max + offsets_[i],
                                       problems_[i].shared_model(), options));
}

RefinedSeveralBurn SeveralBurnVerifier::refine(double t, const Vector3d& dv_plan) const {
  return refine_with_execution_error(t, dv_plan, ExecutionError{});
}

RefinedSeveralBurn SeveralBurnVerifier::refine_aggregate(double t, const Vector3d& dv_plan, double max_pc) const {
  return refine_aggregate_with_execution_error(t, dv_plan, max_pc, ExecutionError{});
}

RefinedSeveralBurn SeveralBurnVerifier::refine_with_execution_error(double t, const Vector3d& dv_plan,
                                                                    const ExecutionError& error) const {
  return refine_on(t, dv_plan, error, [](const std::vector<VerifiedEncounter>& encounters) {
    double worst = -std::numeric_limits<double>::infinity();
    for (const auto& e : encounters) worst = std::max(worst, e.violation);
    return worst;
  });
}

RefinedSeveralBurn SeveralBurnVerifier::refine_aggregate_with_execution_error(double t, const Vector3d& dv_plan,
                                                                              double max_pc,
                                                                              const ExecutionError& error) const {
  detail::require_positive("max_pc", max_pc);
  const double log_max = std::log(max_pc);
  return refine_on(t, dv_plan, error, [log_max](const std::vector<VerifiedEncounter>& encounters) {
    std::vector<double> pc;
    for (const auto& e : encounters) pc.push_back(e.pc);
    return std::log(aggregate_pc(pc)) - log_max;  // ln(Pc_agg / max_pc), aggregate_pc.hpp
  });
}

void SeveralBurnVerifier::require_pc_for(const ExecutionError& error) const {
  if (error.none()) return;
  for (const auto& p : problems_)
    if (p.requirement().kind != AvoidanceRequirement::Kind::max_pc)
      throw invalid_argument("SeveralBurnVerifier: the execution error needs a Pc requirement (max_pc)");
}

bool SeveralBurnVerifier::evaluate_all(double t, double s, const Vector3d& dv_plan, const ExecutionError& error,
                                       std::vector<VerifiedEncounter>& encounters, std::string& failure) const {
  encounters.clear();
  for (std::size_t i = 0; i < verifiers_.size(); ++i) {
    try {
      encounters.push_back(verifiers_[i]->evaluate(t + offsets_[i], s * dv_plan));
      // With the error: Pc_i with the burn's covariance, the one-FILE step.
      if (encounters.back().found && !error.none())
        include_execution_error(encounters.back(), problems_[i], t + offsets_[i], s * dv_plan, error);
    } catch (const std::exception& e) {
      failure = "conjunction " + std::to_string(i + 1) + ": verification failed: " + e.what();
      return false;
    }
    if (!encounters.back().found) {
      failure = "conjunction " + std::to_string(i + 1) + ": " + encounters.back().message;
      return false;
    }
  }
  return true;
}

double SeveralBurnVerifier::binding_slope(double t, const Vector3d& dv_plan,
                                          const std::vector<VerifiedEncounter>& encounters) const {
  std::size_t bind = 0;
  for (std::size_t i = 1; i < encounters.size(); ++i)
    if (encounters[i].violation > encounters[bind].violation) bind = i;
  return linear_violation_slope(problems_[bind], t + offsets_[bind], dv_plan);
}

RefinedSeveralBurn SeveralBurnVerifier::refine_on(
    double t, const Vector3d& dv_plan, const ExecutionError& error,
    const std::function<double(const std::vector<VerifiedEncounter>&)>& combined_violation) const {
  require_pc_for(error);
  RefinedSeveralBurn out;
  out.dv_rtn_mps = dv_plan;
  if (!evaluate_all(t, 1.0, dv_plan, error, out.encounters, out.message)) {
    out.encounters.clear();  // no complete verified set
    return out;
  }
  double v = combined_violation(out.encounters);
  if (dv_plan.squaredNorm() == 0.0) {
    out.converged = v <= std::log1p(options_.relative_tolerance);
    if (!out.converged) out.message = "no burn was planned but a verified encounter violates the requirement";
    return out;
  }
  // The combined violation at dv = s dv_plan, the encounters kept; false on a failure.
  std::vector<VerifiedEncounter> encounters;
  const auto at = [&](double s, double& v_s) {
    if (!evaluate_all(t, s, dv_plan, error, encounters, out.message)) return false;
    out.encounters = encounters;
    out.dv_rtn_mps = s * dv_plan;
    v_s = combined_violation(encounters);
    return true;
  };
  // First slope: the linear model's, of the conjunction with the largest verified violation.
  if (!detail::secant_on_scale(v, binding_slope(t, dv_plan, out.encounters), options_, out.iterations, at)) return out;
  out.converged = detail::violation_within(v, options_.relative_tolerance);
  if (!out.converged)
    out.message = "refinement did not reach |ratio - 1| <= " + detail::format_value(options_.relative_tolerance) +
                  " in " + std::to_string(out.iterations) + " iterations (largest violation " +
                  detail::format_value(v) + ")";
  return out;
}

}  // namespace cavoid
