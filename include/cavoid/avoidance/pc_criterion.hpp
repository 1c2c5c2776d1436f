#pragma once
/// @file pc_criterion.hpp
/// A conjunction's avoidance requirement (Pc <= max_pc, or miss >= min_miss) as a TcaCriterion,
/// so that cavoid's NLopt planner solves the same problem as ExactAvoidancePlanner: the two
/// are checked against each other in the tests, as the box criterion is against its closed form.

#include <cstddef>
#include <string>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"

namespace cavoid {

/// One smooth branch: g(r) = v(m0 + P r) (avoidance.hpp), r the manoeuvring object's CW
/// displacement at TCA [m]; g <= 0 where the conjunction is avoided. g is ln(Pc / max_pc)
/// (or ln(min_miss / |m|)), so a constraint tolerance of 1e-9 is 1e-9 relative in Pc.
class PcCriterion final : public TcaCriterion {
 public:
  /// `problem` is not owned and must outlive the criterion.
  explicit PcCriterion(const AvoidanceProblem& problem) : problem_(problem) {}

  std::string name() const override {
    return problem_.requirement().kind == AvoidanceRequirement::Kind::max_pc ? "max_pc" : "min_miss";
  }
  std::size_t branch_count() const override { return 1; }
  std::string branch_label(std::size_t /*branch*/) const override { return name(); }
  double branch_constraint(std::size_t /*branch*/, const Vector3d& r_tca_m, Vector3d* grad) const override {
    const Vector2d miss = problem_.miss_before_m() + problem_.plane_from_cw() * r_tca_m;
    Vector2d g2;
    const double g = problem_.violation(miss, grad ? &g2 : nullptr);
    if (grad) *grad = problem_.plane_from_cw().transpose() * g2;
    return g;
  }

 private:
  const AvoidanceProblem& problem_;
};

}  // namespace cavoid
