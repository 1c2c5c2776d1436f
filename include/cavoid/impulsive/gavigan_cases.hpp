#pragma once
/// @file gavigan_cases.hpp
/// The memo's two orbital regimes (Section 4 and Table 1) as named presets.

#include <string>
#include <vector>

#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct RegimePreset {
  /// "leo" or "geo".
  std::string name;
  /// Altitude above the Earth's equatorial radius [m].
  double altitude_m;
  /// Proximity box half sizes [m], Table 1.
  ProximityBox box;

  /// The circular orbit at this altitude with the memo's mu and the WGS-84 radius.
  CircularOrbit orbit() const;
};

/// A circular Earth orbit at `altitude_m` [m] with the memo's mu (Annex A,
/// constants::gavigan_memo_earth_mu_m3ps2) and the WGS-84 equatorial radius: the orbits
/// the memo's numbers were computed on.
CircularOrbit memo_orbit_from_altitude(double altitude_m);

/// LEO: 800 km altitude, box 0.2 / 1 / 1 km. GEO: 35 786 km altitude, box 10 / 10 / 10 km.
const std::vector<RegimePreset>& regime_presets();

/// The preset called `name`; throws cavoid::invalid_argument listing the known names.
const RegimePreset& find_regime(const std::string& name);

}  // namespace cavoid
