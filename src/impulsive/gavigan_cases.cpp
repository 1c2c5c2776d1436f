#include "cavoid/impulsive/gavigan_cases.hpp"

#include "cavoid/core/errors.hpp"

namespace cavoid {

CircularOrbit memo_orbit_from_altitude(double altitude_m) {
  return CircularOrbit::from_altitude(altitude_m, constants::earth_equatorial_radius_m,
                                      constants::gavigan_memo_earth_mu_m3ps2);
}

CircularOrbit RegimePreset::orbit() const { return memo_orbit_from_altitude(altitude_m); }

const std::vector<RegimePreset>& regime_presets() {
  static const std::vector<RegimePreset> presets{
      {"leo", 800.0e3, ProximityBox{Vector3d(0.2e3, 1.0e3, 1.0e3)}},
      {"geo", 35786.0e3, ProximityBox{Vector3d(10.0e3, 10.0e3, 10.0e3)}},
  };
  return presets;
}

const RegimePreset& find_regime(const std::string& name) {
  for (const auto& preset : regime_presets())
    if (preset.name == name) return preset;
  throw invalid_argument("unknown regime '" + name + "'; known regimes: leo, geo");
}

}  // namespace cavoid
