#include "cdm_keywords.hpp"

#include <algorithm>

namespace cavoid::cdm_detail {
namespace {

constexpr Block H = Block::header;
constexpr Block R = Block::relative;
constexpr Block M = Block::metadata;
constexpr Block O = Block::od_parameters;
constexpr Block A = Block::additional_parameters;
constexpr Block S = Block::state_vector;
constexpr Block X = Block::covariance_extra;
constexpr Kind T = Kind::text;
constexpr Kind D = Kind::date;
constexpr Kind N = Kind::number;
constexpr Kind L = Kind::number_or_nan;

// CDM 1.0 (CCSDS 508.0-B-1, tables 3-1 to 3-5) and the 2.0 draft's additions (last column).
constexpr KeywordSpec table[] = {
    {"CCSDS_CDM_VERS", H, T, "", false},
    {"CREATION_DATE", H, D, "", false},
    {"ORIGINATOR", H, T, "", false},
    {"MESSAGE_FOR", H, T, "", false},
    {"MESSAGE_ID", H, T, "", false},
    {"CLASSIFICATION", H, T, "", true},

    {"CONJUNCTION_ID", R, T, "", true},
    {"TCA", R, D, "", false},
    {"MISS_DISTANCE", R, N, "m", false},
    {"MAHALANOBIS_DISTANCE", R, N, "*", true},
    {"RELATIVE_SPEED", R, N, "m/s", false},
    {"RELATIVE_POSITION_R", R, N, "m", false},
    {"RELATIVE_POSITION_T", R, N, "m", false},
    {"RELATIVE_POSITION_N", R, N, "m", false},
    {"RELATIVE_VELOCITY_R", R, N, "m/s", false},
    {"RELATIVE_VELOCITY_T", R, N, "m/s", false},
    {"RELATIVE_VELOCITY_N", R, N, "m/s", false},
    {"APPROACH_ANGLE", R, N, "deg", true},
    {"START_SCREEN_PERIOD", R, D, "", false},
    {"STOP_SCREEN_PERIOD", R, D, "", false},
    {"SCREEN_TYPE", R, T, "", true},
    {"SCREEN_VOLUME_FRAME", R, T, "", false},
    {"SCREEN_VOLUME_SHAPE", R, T, "", false},
    {"SCREEN_VOLUME_RADIUS", R, N, "m", true},
    {"SCREEN_VOLUME_X", R, N, "m", false},
    {"SCREEN_VOLUME_Y", R, N, "m", false},
    {"SCREEN_VOLUME_Z", R, N, "m", false},
    {"SCREEN_ENTRY_TIME", R, D, "", false},
    {"SCREEN_EXIT_TIME", R, D, "", false},
    {"SCREEN_PC_THRESHOLD", R, N, "*", true},
    {"COLLISION_PERCENTILE", R, T, "", true},
    {"COLLISION_PROBABILITY", R, N, "", false},
    {"COLLISION_PROBABILITY_METHOD", R, T, "", false},
    {"COLLISION_MAX_PROBABILITY", R, N, "*", true},
    {"COLLISION_MAX_PC_METHOD", R, T, "", true},
    {"SEFI_COLLISION_PROBABILITY", R, N, "*", true},
    {"SEFI_COLLISION_PROBABILITY_METHOD", R, T, "", true},
    {"SEFI_FRAGMENTATION_MODEL", R, T, "", true},
    {"PREVIOUS_MESSAGE_ID", R, T, "", true},
    {"PREVIOUS_MESSAGE_EPOCH", R, D, "", true},
    {"NEXT_MESSAGE_EPOCH", R, D, "", true},

    {"OBJECT", M, T, "", false},
    {"OBJECT_DESIGNATOR", M, T, "", false},
    {"CATALOG_NAME", M, T, "", false},
    {"OBJECT_NAME", M, T, "", false},
    {"INTERNATIONAL_DESIGNATOR", M, T, "", false},
    {"OBJECT_TYPE", M, T, "", true},
    {"OPERATOR_CONTACT_POSITION", M, T, "", true},
    {"OPERATOR_ORGANIZATION", M, T, "", true},
    {"OPERATOR_PHONE", M, T, "", true},
    {"OPERATOR_EMAIL", M, T, "", true},
    {"ODM_MSG_LINK", M, T, "", true},
    {"ADM_MSG_LINK", M, T, "", true},
    {"EPHEMERIS_NAME", M, T, "", false},
    {"OBS_BEFORE_NEXT_MESSAGE", M, T, "", true},
    {"COVARIANCE_METHOD", M, T, "", false},
    {"COVARIANCE_SOURCE", M, T, "", true},
    {"MANEUVERABLE", M, T, "", false},
    {"ORBIT_CENTER", M, T, "", true},
    {"REF_FRAME", M, T, "", false},
    {"ALT_COV_TYPE", M, T, "", true},
    {"ALT_COV_REF_FRAME", M, T, "", true},
    {"GRAVITY_MODEL", M, T, "", false},
    {"ATMOSPHERIC_MODEL", M, T, "", false},
    {"N_BODY_PERTURBATIONS", M, T, "", false},
    {"SOLAR_RAD_PRESSURE", M, T, "", false},
    {"EARTH_TIDES", M, T, "", false},
    {"INTRACK_THRUST", M, T, "", false},

    {"TIME_LASTOB_START", O, D, "", false},
    {"TIME_LASTOB_END", O, D, "", false},
    {"RECOMMENDED_OD_SPAN", O, L, "d", false},
    {"ACTUAL_OD_SPAN", O, L, "d", false},
    {"OBS_AVAILABLE", O, L, "", false},
    {"OBS_USED", O, L, "", false},
    {"TRACKS_AVAILABLE", O, L, "", false},
    {"TRACKS_USED", O, L, "", false},
    {"RESIDUALS_ACCEPTED", O, L, "%", false},
    {"WEIGHTED_RMS", O, L, "", false},
    {"OD_EPOCH", O, D, "", true},

    {"AREA_PC", A, L, "m**2", false},
    {"AREA_PC_MIN", A, L, "m**2", true},
    {"AREA_PC_MAX", A, L, "m**2", true},
    {"AREA_DRG", A, L, "m**2", false},
    {"AREA_SRP", A, L, "m**2", false},
    {"OEB_PARENT_FRAME", A, T, "", true},
    {"OEB_PARENT_FRAME_EPOCH", A, D, "", true},
    {"OEB_Q1", A, L, "*", true},
    {"OEB_Q2", A, L, "*", true},
    {"OEB_Q3", A, L, "*", true},
    {"OEB_QC", A, L, "*", true},
    {"OEB_MAX", A, L, "m", true},
    {"OEB_INT", A, L, "m", true},
    {"OEB_MIN", A, L, "m", true},
    {"AREA_ALONG_OEB_MAX", A, L, "m**2", true},
    {"AREA_ALONG_OEB_INT", A, L, "m**2", true},
    {"AREA_ALONG_OEB_MIN", A, L, "m**2", true},
    {"RCS", A, L, "m**2", true},
    {"RCS_MIN", A, L, "m**2", true},
    {"RCS_MAX", A, L, "m**2", true},
    {"VM_ABSOLUTE", A, L, "*", true},
    {"VM_APPARENT_MIN", A, L, "*", true},
    {"VM_APPARENT", A, L, "*", true},
    {"VM_APPARENT_MAX", A, L, "*", true},
    {"REFLECTANCE", A, L, "*", true},
    {"MASS", A, L, "kg", false},
    {"HBR", A, N, "m", true},
    {"CD_AREA_OVER_MASS", A, L, "m**2/kg", false},
    {"CR_AREA_OVER_MASS", A, L, "m**2/kg", false},
    {"THRUST_ACCELERATION", A, L, "m/s**2", false},
    {"SEDR", A, L, "W/kg", false},
    {"MIN_DV", A, L, "*", true},
    {"MAX_DV", A, L, "*", true},
    {"LEAD_TIME_REQD_BEFORE_TCA", A, L, "*", true},
    {"APOAPSIS_ALTITUDE", A, L, "km", true},
    {"PERIAPSIS_ALTITUDE", A, L, "km", true},
    {"INCLINATION", A, L, "deg", true},
    {"COV_CONFIDENCE", A, L, "*", true},
    {"COV_CONFIDENCE_METHOD", A, T, "", true},

    {"X", S, N, "km", false},
    {"Y", S, N, "km", false},
    {"Z", S, N, "km", false},
    {"X_DOT", S, N, "km/s", false},
    {"Y_DOT", S, N, "km/s", false},
    {"Z_DOT", S, N, "km/s", false},

    {"DENSITY_FORECAST_UNCERTAINTY", X, L, "*", true},
    {"CSCALE_FACTOR_MIN", X, L, "*", true},
    {"CSCALE_FACTOR", X, L, "*", true},
    {"CSCALE_FACTOR_MAX", X, L, "*", true},
    {"SCREENING_DATA_SOURCE", X, T, "", true},
    {"DCP_SENSITIVITY_VECTOR_POSITION", X, T, "*", true},
    {"DCP_SENSITIVITY_VECTOR_VELOCITY", X, T, "*", true},
    {"CSIG3EIGVEC3", X, T, "*", true},
};

// The 2.0 draft's alternate covariance in REF_FRAME axes: CX_X, CY_X, ..., CZ_DOT_Z_DOT,
// and the DRG/SRP/THR rows against X...Z_DOT.
constexpr std::array<std::string_view, 9> xyz_axes = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT", "DRG", "SRP", "THR"};

struct CovarianceSpecs {
  std::array<std::string, 45> keys;
  std::array<KeywordSpec, 45> rtn;
  std::array<std::string, 45> xyz_keys;
  std::array<KeywordSpec, 45> xyz;
  CovarianceSpecs() {
    int k = 0;
    for (int row = 0; row < 9; ++row) {
      for (int col = 0; col <= row; ++col, ++k) {
        keys[k] = covariance_key(row, col);
        rtn[k] = KeywordSpec{keys[k], Block::covariance, Kind::number, covariance_unit(row, col), false};
        xyz_keys[k] = "C" + std::string(xyz_axes[row]) + "_" + std::string(xyz_axes[col]);
        xyz[k] = KeywordSpec{xyz_keys[k], Block::covariance_extra, Kind::number, "*", true};
      }
    }
  }
};

const CovarianceSpecs& covariance_specs() {
  static const CovarianceSpecs specs;
  return specs;
}

}  // namespace

std::string covariance_key(int row, int col) {
  return "C" + std::string(covariance_axes[row]) + "_" + std::string(covariance_axes[col]);
}

std::string_view covariance_unit(int row, int col) {
  const int r = row < 3 ? 0 : row < 6 ? 1 : row;  // 0 position, 1 velocity, 6..8 as is
  const int c = col < 3 ? 0 : col < 6 ? 1 : col;
  switch (r) {
    case 0:
      return "m**2";
    case 1:
      return c == 0 ? "m**2/s" : "m**2/s**2";
    case 6:
    case 7:
      return c == 0 ? "m**3/kg" : c == 1 ? "m**3/(kg*s)" : "m**4/kg**2";
    default:  // THR
      return c == 0 ? "m**2/s**2" : c == 1 ? "m**2/s**3" : c == 8 ? "m**2/s**4" : "m**3/(kg*s**2)";
  }
}

bool parse_covariance_key(std::string_view key, int& row, int& col) {
  const auto& specs = covariance_specs();
  int k = 0;
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c <= r; ++c, ++k) {
      if (specs.keys[k] == key) {
        row = r;
        col = c;
        return true;
      }
    }
  }
  return false;
}

const KeywordSpec* find_keyword(std::string_view key) {
  for (const auto& spec : table) {
    if (spec.key == key) return &spec;
  }
  const auto& specs = covariance_specs();
  for (std::size_t k = 0; k < specs.rtn.size(); ++k) {
    if (specs.keys[k] == key) return &specs.rtn[k];
    if (specs.xyz_keys[k] == key) return &specs.xyz[k];
  }
  return nullptr;
}

}  // namespace cavoid::cdm_detail
