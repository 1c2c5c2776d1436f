#pragma once
/// @file collision_probability.hpp
/// A conjunction's 2-D Pc from the states and covariances at the message's TCA:
/// encounter geometry (encounter_geometry.hpp) + the disk integral (pc_2d.hpp).

#include <string>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/pc_2d.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// Which miss vector the disk integral is centred on.
enum class MissConvention {
  /// The relative position projected onto the encounter plane (its component perpendicular
  /// to the relative velocity): the rectilinear-motion miss at the true TCA. cavoid's default,
  /// and what the manoeuvre planner uses. Reproduces CARA's `Pc2D` (states moved to the true TCA).
  projected,
  /// CARA PcCircle's: the full |r| placed along the in-plane direction of r. Equal to
  /// `projected` when r is exactly perpendicular to v; reproduces CARA's `Pc2D_NoAdj`.
  cara_pc_circle,
};

struct ConjunctionPc {
  EncounterGeometry geometry;
  double hbr_m = 0.0;
  /// The miss vector integrated over (geometry.miss_m, or (|r|, 0) for cara_pc_circle).
  Vector2d miss_used_m = Vector2d::Zero();
  Pc2dResult pc;
};

/// Throws cavoid::invalid_argument for a bad state, covariance or HBR (see encounter_geometry,
/// pc_2d), and cavoid::convergence_error naming conjunction.source if the integral did not
/// reach its tolerance (out.pc.converged is therefore always true).
inline ConjunctionPc conjunction_pc(const Conjunction& conjunction, double hbr_m,
                                    MissConvention convention = MissConvention::projected,
                                    const Pc2dOptions& options = {}) {
  ConjunctionPc out;
  out.geometry = encounter_geometry(conjunction);
  out.hbr_m = hbr_m;
  out.miss_used_m =
      convention == MissConvention::projected ? out.geometry.miss_m : Vector2d(out.geometry.miss_distance_m, 0.0);
  out.pc = pc_2d(out.miss_used_m, out.geometry.covariance_m2, hbr_m, options);
  if (!out.pc.converged)
    throw convergence_error((conjunction.source.empty() ? std::string("conjunction") : conjunction.source) +
                            ": the Pc integral did not reach its tolerance (relative error estimate " +
                            detail::format_value(out.pc.relative_error_estimate) + ")");
  return out;
}

}  // namespace cavoid
