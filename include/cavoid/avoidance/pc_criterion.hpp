#pragma once
/// @file pc_criterion.hpp
/// A conjunction's avoidance requirement (Pc <= max_pc, or miss >= min_miss) as a TcaCriterion,
/// so that cavoid's NLopt planner solves the same problem as ExactAvoidancePlanner: the two
/// are checked against each other in the tests, as the box criterion is against its closed form.

#include <cstddef>
#include <memory>
#include <string>
#include <utility>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// One smooth branch: g(r) = v(m0 + P r) (avoidance_problem.hpp), r the manoeuvring object's
/// displacement at TCA [m] on its RTN axes at TCA; g <= 0 where the conjunction is avoided. g is ln(Pc / max_pc)
/// (or ln(min_miss / |m|)), so a constraint tolerance of 1e-9 is 1e-9 relative in Pc.
class PcCriterion final : public TcaCriterion {
 public:
  /// Holds a copy of `problem` (a value; nothing must outlive the criterion).
  explicit PcCriterion(const AvoidanceProblem& problem) : problem_(std::make_shared<const AvoidanceProblem>(problem)) {}
  /// Shares `problem`; throws cavoid::invalid_argument when it is null.
  explicit PcCriterion(std::shared_ptr<const AvoidanceProblem> problem) : problem_(std::move(problem)) {
    if (!problem_) throw invalid_argument("PcCriterion: problem is null");
  }

  const AvoidanceProblem& problem() const { return *problem_; }

  std::string name() const override {
    return problem_->requirement().kind == AvoidanceRequirement::Kind::max_pc ? "max_pc" : "min_miss";
  }
  std::size_t branch_count() const override { return 1; }
  std::string branch_label(std::size_t /*branch*/) const override { return name(); }
  double branch_constraint(std::size_t /*branch*/, const Vector3d& r_tca_m, Vector3d* grad) const override {
    const Vector2d miss = problem_->miss_before_m() + problem_->plane_from_tca_rtn() * r_tca_m;
    Vector2d g2;
    const double g = problem_->violation(miss, grad ? &g2 : nullptr);
    if (grad) *grad = problem_->plane_from_tca_rtn().transpose() * g2;
    return g;
  }

 private:
  std::shared_ptr<const AvoidanceProblem> problem_;
};

}  // namespace cavoid
