#pragma once
// Internal to the CDM reader and writer: the keyword table of CCSDS 508.0-B-1 (CDM 1.0)
// and of the CDM 2.0 draft (keyword names as the draft and Orekit's CDM 2.0 support spell
// them), with each keyword's block, kind of value and standard unit.

#include <array>
#include <string>
#include <string_view>

namespace cavoid::cdm_detail {

enum class Block {
  header,
  relative,
  metadata,
  od_parameters,
  additional_parameters,
  state_vector,
  covariance,
  covariance_extra
};

enum class Kind {
  text,
  date,
  /// A finite number; NaN, infinities and out-of-range values are errors.
  number,
  /// As number, but the literal NaN is accepted with a warning (real files put NaN in OD
  /// and additional parameters, which cavoid does not use).
  number_or_nan,
};

struct KeywordSpec {
  std::string_view key;
  Block block;
  Kind kind;
  /// The standard's unit; "" for a unitless value; "*" when cavoid does not check it.
  std::string_view unit;
  /// Introduced by the CDM 2.0 draft.
  bool version2;
};

/// The spec of a keyword, or nullptr. Covariance keywords (CR_R ... CTHR_THR) included.
const KeywordSpec* find_keyword(std::string_view key);

/// Names of the 9 covariance rows/columns: R, T, N, RDOT, TDOT, NDOT, DRG, SRP, THR.
inline constexpr std::array<std::string_view, 9> covariance_axes = {"R",    "T",   "N",   "RDOT", "TDOT",
                                                                    "NDOT", "DRG", "SRP", "THR"};
/// "C<row>_<col>" for col <= row, e.g. CT_R, CNDOT_TDOT.
std::string covariance_key(int row, int col);
/// The standard unit of covariance element (row, col), col <= row.
std::string_view covariance_unit(int row, int col);
/// Row and column of a covariance keyword, or false.
bool parse_covariance_key(std::string_view key, int& row, int& col);

}  // namespace cavoid::cdm_detail
