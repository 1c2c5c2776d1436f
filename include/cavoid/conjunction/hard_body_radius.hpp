#pragma once
/// @file hard_body_radius.hpp
/// Which combined hard-body radius (HBR) a conjunction's Pc uses.

#include <optional>
#include <string>
#include <vector>

#include "cavoid/conjunction/conjunction.hpp"

namespace cavoid {

struct HardBodyRadius {
  double hbr_m = 0.0;
  /// "user" (given explicitly), "cdm" (CDM 2.0 HBR keywords of the objects, summed) or
  /// "comment" (a `COMMENT HBR = ...` line, CARA's style).
  std::string source;
  std::vector<std::string> warnings;
};

/// The user's value if given; else the objects' CDM 2.0 HBRs summed (a missing one counts 0,
/// with a warning); else the conjunction's `COMMENT HBR`; else cavoid::invalid_argument naming
/// the conjunction and the ways to give one. A given value must be finite and > 0.
HardBodyRadius resolve_hard_body_radius(const Conjunction& conjunction, std::optional<double> user_hbr_m = {});

}  // namespace cavoid
