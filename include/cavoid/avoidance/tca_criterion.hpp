#pragma once
/// @file tca_criterion.hpp
/// What a manoeuvre must achieve at the time of closest approach (TCA), as a pluggable
/// constraint on the relative position r_tca [m] (CW frame: radial / in-track / cross-track).
///
/// The feasible set is a union of "branches", each a smooth inequality g_k(r) <= 0. The
/// memo's box exit (Eq. 4) is a disjunction of six half-spaces; a future criterion (say a
/// collision-probability threshold) may have a single branch. The optimiser in
/// nlopt_planner.hpp solves every branch from several starts and keeps the best.

#include <cstddef>
#include <optional>
#include <string>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

class TcaCriterion {
 public:
  virtual ~TcaCriterion() = default;

  /// Short identifier, e.g. "box_exit".
  virtual std::string name() const = 0;

  /// Number of smooth branches whose union is the feasible set.
  virtual std::size_t branch_count() const = 0;

  /// Human-readable branch label, e.g. "+intrack".
  virtual std::string branch_label(std::size_t branch) const = 0;

  /// g_k(r): dimensionless, <= 0 where branch k is satisfied. If grad is non-null it
  /// receives dg_k/dr [1/m].
  virtual double branch_constraint(std::size_t branch, const Vector3d& r_tca_m, Vector3d* grad) const = 0;

  /// True when g_k is affine in r. The optimiser then decides exactly, before solving,
  /// whether the branch can be reached within the impulse bounds at a fixed burn time.
  virtual bool branch_is_affine(std::size_t /*branch*/) const { return false; }

  /// If branch k is branch j seen through r -> -r (g_k(r) = g_j(-r)), returns j < k.
  /// Because the position at TCA of any linear model is odd in the impulse (r = B(t) dv;
  /// CW: B = Phi_rv), the optimiser
  /// then solves only j: the minimum on k is the negated impulse at the same cost.
  virtual std::optional<std::size_t> mirror_of(std::size_t /*branch*/) const { return std::nullopt; }

  /// True when some branch is satisfied to within tolerance (g_k <= tolerance).
  bool is_satisfied(const Vector3d& r_tca_m, double tolerance) const {
    for (std::size_t k = 0; k < branch_count(); ++k)
      if (branch_constraint(k, r_tca_m, nullptr) <= tolerance) return true;
    return false;
  }
};

}  // namespace cavoid
