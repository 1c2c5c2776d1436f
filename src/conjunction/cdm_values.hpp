#pragma once
// Internal to the CDM reader and writer: messages that name source, line and keyword, and
// the checks of numbers and dates.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cavoid::cdm_detail {

std::string_view trim(std::string_view s);
bool iequal(std::string_view a, std::string_view b);

/// Errors and warnings of one message, as "<source>:<line>: <KEY>: <what>".
class Reporter {
 public:
  explicit Reporter(std::string source) : source_(std::move(source)) {}
  /// Throws cavoid::invalid_argument.
  [[noreturn]] void fail(int line, std::string_view key, const std::string& what) const;
  void warn(int line, std::string_view key, const std::string& what);
  std::string where(int line, std::string_view key) const;
  std::vector<std::string> take_warnings() { return std::move(warnings_); }

 private:
  std::string source_;
  std::vector<std::string> warnings_;
};

/// A decimal number (sign, digits, optional fraction and exponent; no hex, no inf/nan),
/// finite in double precision. With allow_nan, the literal NaN (any case) gives nullopt;
/// otherwise NaN, infinities, out-of-range and malformed values are errors naming the key.
std::optional<double> parse_number(std::string_view text, int line, std::string_view key, Reporter& rep,
                                   bool allow_nan);

/// Checks a CCSDS date: YYYY-MM-DDThh:mm:ss[.d...][Z] or YYYY-DDDThh:mm:ss[.d...][Z].
void check_date(std::string_view text, int line, std::string_view key, Reporter& rep);

}  // namespace cavoid::cdm_detail
