#pragma once
/// @file pc_dilution.hpp
/// Covariance dilution (Alfano 2005; Hejduk & Snow, "The effect of covariance dilution on
/// Pc", 2019): the 2-D Pc as a function of a scale factor s on the encounter-plane covariance,
/// C -> s C, its maximum over s, the scale where it is reached, and whether the conjunction is in
/// the dilution region (s_max < 1: a larger covariance than the one given would give a lower
/// Pc, so a small Pc there may only mean a poor covariance, not a safe conjunction).
///
/// Method: ln Pc(s) is evaluated (pc_2d) on a grid of ln s over [ln s_lo, ln s_hi] (20 points
/// per decade), and the best grid point is refined by golden-section search on ln s over its
/// two neighbouring intervals. Pc(s) rises from 0 (s -> 0, the disk outside the shrinking
/// density) and falls as R^2 / (2 s sqrt(det C)) (s -> inf); for an isotropic covariance
/// sigma^2 I and R << |m| it is ~ R^2 / (2 s sigma^2) exp(-|m|^2 / (2 s sigma^2)), maximal at
/// s sigma^2 = |m|^2 / 2 with Pc_max = R^2 / (e |m|^2) (the closed form of the tests).

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/pc_2d.hpp"

namespace cavoid {

struct PcDilutionOptions {
  /// Scale range searched (factors on the covariance, not on the sigmas).
  double scale_min = 1e-6;
  double scale_max = 1e6;
};

struct PcDilution {
  double pc_at_one = 0.0;     ///< Pc(1), the 2-D Pc as given
  double pc_max = 0.0;        ///< max over s of Pc(s)
  double scale_at_max = 1.0;  ///< the s reaching it
  bool diluted = false;       ///< scale_at_max < 1: the dilution region
  bool at_range_end = false;  ///< the maximum sits on an end of [scale_min, scale_max]
};

/// Dilution analysis of the 2-D Pc for miss vector miss_m [m], encounter-plane covariance
/// covariance_m2 [m^2] and hard-body radius hbr_m [m]. Throws what pc_2d throws, and
/// cavoid::invalid_argument for a scale range not satisfying 0 < scale_min < 1 < scale_max.
PcDilution pc_dilution(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m,
                       const PcDilutionOptions& options = {});

/// The same for a conjunction (encounter_geometry's miss vector and covariance).
PcDilution pc_dilution(const Conjunction& conjunction, double hbr_m, const PcDilutionOptions& options = {});

}  // namespace cavoid
