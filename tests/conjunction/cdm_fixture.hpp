#pragma once
// A synthetic CDM 1.0 (KVN) made for cavoid's tests, and text edits of it. Its relative
// data were computed from its states (python, double precision): miss 152.6433752 m,
// relative speed 10606.6064318 m/s, RTN relative position (120, 34, 88) m, velocity
// (10, -7500, 7500) m/s.

#include <sstream>
#include <string>
#include <vector>

namespace cavoid::test {

inline std::string cdm_fixture_kvn() {
  return R"(CCSDS_CDM_VERS                 = 1.0
COMMENT a synthetic LEO conjunction made for cavoid's tests
CREATION_DATE                  = 2023-06-12T08:00:00.000
ORIGINATOR                     = CAVOID-TEST
MESSAGE_FOR                    = SAT-A
MESSAGE_ID                     = cavoid_fixture_001
TCA                            = 2023-06-13T00:19:23.000
MISS_DISTANCE                  = 152.643 [m]
RELATIVE_SPEED                 = 10606.606 [m/s]
RELATIVE_POSITION_R            = 120.0 [m]
RELATIVE_POSITION_T            = 34.0 [m]
RELATIVE_POSITION_N            = 88.0 [m]
RELATIVE_VELOCITY_R            = 10.0 [m/s]
RELATIVE_VELOCITY_T            = -7500.0 [m/s]
RELATIVE_VELOCITY_N            = 7500.0 [m/s]
COLLISION_PROBABILITY          = 1.2e-04
COLLISION_PROBABILITY_METHOD   = FOSTER-1992
OBJECT                         = OBJECT1
OBJECT_DESIGNATOR              = 99001
CATALOG_NAME                   = SATCAT
OBJECT_NAME                    = SAT-A
INTERNATIONAL_DESIGNATOR       = 2099-001A
EPHEMERIS_NAME                 = NONE
COVARIANCE_METHOD              = CALCULATED
MANEUVERABLE                   = YES
REF_FRAME                      = EME2000
GRAVITY_MODEL                  = EGM-96: 36D 36O
ATMOSPHERIC_MODEL              = JBH09
N_BODY_PERTURBATIONS           = MOON,SUN
SOLAR_RAD_PRESSURE             = YES
EARTH_TIDES                    = YES
INTRACK_THRUST                 = NO
COMMENT OD of object 1
TIME_LASTOB_START              = 2023-06-11T00:00:00.000
TIME_LASTOB_END                = 2023-06-12T00:00:00.000
RECOMMENDED_OD_SPAN            = 3.5 [d]
ACTUAL_OD_SPAN                 = 3.5 [d]
OBS_AVAILABLE                  = 100
OBS_USED                       = 99
TRACKS_AVAILABLE               = 20
TRACKS_USED                    = 20
RESIDUALS_ACCEPTED             = 99.0 [%]
WEIGHTED_RMS                   = 1.1
AREA_PC                        = 5.2 [m**2]
MASS                           = 250 [kg]
CD_AREA_OVER_MASS              = 0.02 [m**2/kg]
CR_AREA_OVER_MASS              = 0.01 [m**2/kg]
SEDR                           = 0.00002 [W/kg]
X                              = 6778.137 [km]
Y                              = 0.0 [km]
Z                              = 0.0 [km]
X_DOT                          = 0.0 [km/s]
Y_DOT                          = 4.5 [km/s]
Z_DOT                          = 6.0 [km/s]
CR_R                           = 100.0 [m**2]
CT_R                           = -20.0 [m**2]
CT_T                           = 2500.0 [m**2]
CN_R                           = 1.0 [m**2]
CN_T                           = 2.0 [m**2]
CN_N                           = 50.0 [m**2]
CRDOT_R                        = 0.01 [m**2/s]
CRDOT_T                        = -0.5 [m**2/s]
CRDOT_N                        = 0.001 [m**2/s]
CRDOT_RDOT                     = 1.0e-04 [m**2/s**2]
CTDOT_R                        = -0.02 [m**2/s]
CTDOT_T                        = 0.01 [m**2/s]
CTDOT_N                        = 0.0001 [m**2/s]
CTDOT_RDOT                     = 1.0e-06 [m**2/s**2]
CTDOT_TDOT                     = 4.0e-06 [m**2/s**2]
CNDOT_R                        = 0.0002 [m**2/s]
CNDOT_T                        = 0.0003 [m**2/s]
CNDOT_N                        = 0.004 [m**2/s]
CNDOT_RDOT                     = 1.0e-08 [m**2/s**2]
CNDOT_TDOT                     = 2.0e-08 [m**2/s**2]
CNDOT_NDOT                     = 1.0e-05 [m**2/s**2]
CDRG_R                         = 0.1 [m**3/kg]
CDRG_T                         = -0.2 [m**3/kg]
CDRG_N                         = 0.003 [m**3/kg]
CDRG_RDOT                      = 1.0e-05 [m**3/(kg*s)]
CDRG_TDOT                      = 2.0e-05 [m**3/(kg*s)]
CDRG_NDOT                      = 3.0e-06 [m**3/(kg*s)]
CDRG_DRG                       = 0.0004 [m**4/kg**2]
OBJECT                         = OBJECT2
OBJECT_DESIGNATOR              = 99002
CATALOG_NAME                   = SATCAT
OBJECT_NAME                    = DEBRIS-B
INTERNATIONAL_DESIGNATOR       = 2099-002B
EPHEMERIS_NAME                 = NONE
COVARIANCE_METHOD              = CALCULATED
MANEUVERABLE                   = NO
REF_FRAME                      = EME2000
GRAVITY_MODEL                  = EGM-96: 36D 36O
ATMOSPHERIC_MODEL              = JBH09
N_BODY_PERTURBATIONS           = MOON,SUN
SOLAR_RAD_PRESSURE             = YES
EARTH_TIDES                    = YES
INTRACK_THRUST                 = NO
TIME_LASTOB_START              = 2023-06-10T00:00:00.000
TIME_LASTOB_END                = 2023-06-12T00:00:00.000
RECOMMENDED_OD_SPAN            = 7.0 [d]
ACTUAL_OD_SPAN                 = 7.0 [d]
OBS_AVAILABLE                  = 40
OBS_USED                       = 40
TRACKS_AVAILABLE               = 9
TRACKS_USED                    = 9
RESIDUALS_ACCEPTED             = 97.5 [%]
WEIGHTED_RMS                   = 1.9
CD_AREA_OVER_MASS              = 0.3 [m**2/kg]
CR_AREA_OVER_MASS              = 0.15 [m**2/kg]
SEDR                           = 0.0002 [W/kg]
COMMENT state of object 2
X                              = 6778.257 [km]
Y                              = -0.05 [km]
Z                              = 0.08 [km]
X_DOT                          = 0.01 [km/s]
Y_DOT                          = -6.0 [km/s]
Z_DOT                          = 4.5 [km/s]
CR_R                           = 400.0 [m**2]
CT_R                           = 30.0 [m**2]
CT_T                           = 90000.0 [m**2]
CN_R                           = -3.0 [m**2]
CN_T                           = 10.0 [m**2]
CN_N                           = 250.0 [m**2]
CRDOT_R                        = -0.05 [m**2/s]
CRDOT_T                        = -10.0 [m**2/s]
CRDOT_N                        = 0.002 [m**2/s]
CRDOT_RDOT                     = 0.0012 [m**2/s**2]
CTDOT_R                        = -0.1 [m**2/s]
CTDOT_T                        = 0.3 [m**2/s]
CTDOT_N                        = 0.0005 [m**2/s]
CTDOT_RDOT                     = 1.0e-05 [m**2/s**2]
CTDOT_TDOT                     = 4.0e-05 [m**2/s**2]
CNDOT_R                        = 0.001 [m**2/s]
CNDOT_T                        = 0.002 [m**2/s]
CNDOT_N                        = 0.02 [m**2/s]
CNDOT_RDOT                     = 1.0e-07 [m**2/s**2]
CNDOT_TDOT                     = 2.0e-07 [m**2/s**2]
CNDOT_NDOT                     = 1.0e-04 [m**2/s**2]
)";
}

/// The text's lines (split on '\n').
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// True if the line holds `key` as its keyword ("KEY = ..." or "COMMENT ...").
inline bool line_has_key(const std::string& line, const std::string& key) {
  const auto b = line.find_first_not_of(" \t");
  if (b == std::string::npos || line.compare(b, key.size(), key) != 0) return false;
  const auto after = b + key.size();
  return after == line.size() || line[after] == ' ' || line[after] == '=' || line[after] == '\t';
}

/// 1-based number of the `occurrence`-th line with keyword `key` (0 if none).
inline int line_number(const std::string& text, const std::string& key, int occurrence = 1) {
  const auto lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (line_has_key(lines[i], key) && --occurrence == 0) return static_cast<int>(i + 1);
  }
  return 0;
}

/// The text with the `occurrence`-th line of keyword `key` replaced (or removed if
/// `replacement` is empty).
inline std::string with_line(const std::string& text, const std::string& key, const std::string& replacement,
                             int occurrence = 1) {
  auto lines = lines_of(text);
  const int n = line_number(text, key, occurrence);
  if (n == 0) return text;
  if (replacement.empty()) {
    lines.erase(lines.begin() + (n - 1));
  } else {
    lines[static_cast<std::size_t>(n - 1)] = replacement;
  }
  return join_lines(lines);
}

}  // namespace cavoid::test
