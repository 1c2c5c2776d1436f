#pragma once
/// @file proximity_box.hpp
/// The memo's proximity region (Section 2.2, Table 1): a box centred on the spacecraft's
/// un-manoeuvred position, with half dimensions along the CW radial / in-track / cross-track axes.

#include <cmath>
#include <string>

#include "cavoid/core/eigen_types.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// CW frame axes, in state order (see cw.hpp).
enum class Axis { radial = 0, intrack = 1, crosstrack = 2 };

/// "radial", "intrack" or "crosstrack": the spelling used in CSV output.
inline const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::radial:
      return "radial";
    case Axis::intrack:
      return "intrack";
    case Axis::crosstrack:
      return "crosstrack";
  }
  return "unknown";
}

/// Half dimensions [m] of the proximity box: x_p (radial), y_p (in-track), z_p (cross-track).
struct ProximityBox {
  Vector3d half_size_m;

  double half_size(Axis axis) const { return half_size_m(static_cast<int>(axis)); }

  /// Throws cavoid::invalid_argument unless every half size is finite and > 0.
  void validate() const {
    static const char* names[3] = {"box half size (radial) [m]", "box half size (in-track) [m]",
                                   "box half size (cross-track) [m]"};
    for (int i = 0; i < 3; ++i) detail::require_positive(names[i], half_size_m(i));
  }

  /// The memo's condition C, Eq. (4): outside the box when any |r_i| >= half size.
  bool is_outside(const Vector3d& r_m, double relative_tolerance = 0.0) const {
    for (int i = 0; i < 3; ++i)
      if (std::abs(r_m(i)) >= half_size_m(i) * (1.0 - relative_tolerance)) return true;
    return false;
  }
};

}  // namespace cavoid
