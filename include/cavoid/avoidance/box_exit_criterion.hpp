#pragma once
/// @file box_exit_criterion.hpp
/// The memo's proximity-box exit (Eq. 4) as a TcaCriterion: one pluggable criterion among others.

#include <cstddef>
#include <optional>
#include <string>

#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"

namespace cavoid {

/// The memo's box-exit criterion, Eq. (4): |r_i| >= p_i for some axis i.
/// Branch 2i is the + face of axis i (g = 1 - r_i / p_i), branch 2i+1 the - face.
class BoxExitCriterion final : public TcaCriterion {
 public:
  explicit BoxExitCriterion(const ProximityBox& box) : box_(box) { box_.validate(); }

  const ProximityBox& box() const { return box_; }

  std::string name() const override { return "box_exit"; }
  std::size_t branch_count() const override { return 6; }
  std::string branch_label(std::size_t branch) const override {
    return std::string(branch % 2 == 0 ? "+" : "-") + axis_name(static_cast<Axis>(branch / 2));
  }
  double branch_constraint(std::size_t branch, const Vector3d& r_tca_m, Vector3d* grad) const override {
    const int axis = static_cast<int>(branch / 2);
    const double sign = branch % 2 == 0 ? 1.0 : -1.0;
    const double half = box_.half_size_m(axis);
    if (grad) {
      grad->setZero();
      (*grad)(axis) = -sign / half;
    }
    return 1.0 - sign * r_tca_m(axis) / half;
  }
  bool branch_is_affine(std::size_t /*branch*/) const override { return true; }
  /// The - face of an axis mirrors its + face.
  std::optional<std::size_t> mirror_of(std::size_t branch) const override {
    return branch % 2 == 1 ? std::optional<std::size_t>(branch - 1) : std::nullopt;
  }

 private:
  ProximityBox box_;
};

}  // namespace cavoid
