#include "cdm_values.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "cavoid/core/errors.hpp"

namespace cavoid::cdm_detail {

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

namespace {

/// A message quotes what the file says; a hostile file can say megabytes. Beyond this many
/// characters the rest is cut, saying how long it was (real messages are under 300).
constexpr std::size_t max_message_chars = 1000;
/// A keyword in "file:line: KEY: ..." longer than this is cut (CCSDS keywords are under 40).
constexpr std::size_t max_key_chars = 64;

std::string bounded(std::string message) {
  if (message.size() <= max_message_chars) return message;
  const std::size_t total = message.size();
  message.resize(max_message_chars);
  return message + "... (" + std::to_string(total) + " characters in all)";
}

}  // namespace

void Reporter::fail(int line, std::string_view key, const std::string& what) const {
  throw invalid_argument(bounded(where(line, key) + what));
}

void Reporter::warn(int line, std::string_view key, const std::string& what) {
  warnings_.push_back(bounded(where(line, key) + what));
}

std::string Reporter::where(int line, std::string_view key) const {
  std::string s = source_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
  if (!key.empty()) {
    s += std::string(key.substr(0, max_key_chars));
    if (key.size() > max_key_chars) s += "...";
    s += ": ";
  }
  return s;
}

namespace {

std::string shown(std::string_view text) {
  constexpr std::size_t max_shown = 40;
  std::string s(text.substr(0, max_shown));
  if (text.size() > max_shown) s += "...";
  return "'" + s + "'";
}

bool is_decimal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == s.size();
}

}  // namespace

std::optional<double> parse_number(std::string_view text, int line, std::string_view key, Reporter& rep,
                                   bool allow_nan) {
  const std::string_view s = trim(text);
  if (s.empty()) rep.fail(line, key, "no value (a number is required)");
  if (iequal(s, "nan") || iequal(s, "+nan") || iequal(s, "-nan")) {
    if (allow_nan) return std::nullopt;
    rep.fail(line, key, "NaN: a finite number is required");
  }
  if (iequal(s, "inf") || iequal(s, "+inf") || iequal(s, "-inf") || iequal(s, "infinity") || iequal(s, "+infinity") ||
      iequal(s, "-infinity")) {
    rep.fail(line, key, "infinite value " + shown(s) + ": a finite number is required");
  }
  if (!is_decimal(s)) rep.fail(line, key, "not a number: " + shown(s));
  const std::string_view digits = s[0] == '+' ? s.substr(1) : s;
  double value = 0.0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    // Overflow is an error; underflow (|x| < 2.2e-308) reads as the nearest subnormal or 0.
    const std::string copy(digits);
    value = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(value) || std::abs(value) >= 1.0) {
      rep.fail(line, key, "out of range " + shown(s) + ": beyond double precision (infinite)");
    }
  } else if (result.ec != std::errc() || result.ptr != digits.data() + digits.size()) {
    rep.fail(line, key, "not a number: " + shown(s));
  }
  if (!std::isfinite(value)) rep.fail(line, key, "not finite: " + shown(s));
  return value;
}

namespace {

bool read_int(std::string_view s, std::size_t& i, int width, int& out) {
  if (i + static_cast<std::size_t>(width) > s.size()) return false;
  out = 0;
  for (int k = 0; k < width; ++k, ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    out = out * 10 + (s[i] - '0');
  }
  return true;
}

bool leap(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

}  // namespace

void check_date(std::string_view text, int line, std::string_view key, Reporter& rep) {
  const std::string_view s = trim(text);
  const auto bad = [&](const std::string& why) {
    rep.fail(line, key,
             "not a CCSDS date " + shown(s) + " (" + why + "; expected 2023-06-13T00:19:23.000 or " +
                 "2023-164T00:19:23.000)");
  };
  std::size_t i = 0;
  int year = 0, month = 0, day = 0, doy = 0, hour = 0, minute = 0, second = 0;
  if (!read_int(s, i, 4, year) || i >= s.size() || s[i] != '-') bad("year");
  ++i;
  const std::size_t t_pos = s.find('T', i);
  if (t_pos == std::string_view::npos) bad("no 'T' between date and time");
  if (t_pos - i == 3) {
    if (!read_int(s, i, 3, doy)) bad("day of year");
    if (doy < 1 || doy > (leap(year) ? 366 : 365)) bad("day of year out of range");
  } else {
    if (!read_int(s, i, 2, month) || i >= s.size() || s[i] != '-') bad("month");
    ++i;
    if (!read_int(s, i, 2, day)) bad("day");
    static constexpr int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month < 1 || month > 12) bad("month out of range");
    const int max_day = days[month - 1] + (month == 2 && leap(year) ? 1 : 0);
    if (day < 1 || day > max_day) bad("day out of range");
  }
  if (i != t_pos) bad("date part");
  ++i;
  if (!read_int(s, i, 2, hour) || i >= s.size() || s[i] != ':') bad("hour");
  ++i;
  if (!read_int(s, i, 2, minute) || i >= s.size() || s[i] != ':') bad("minute");
  ++i;
  if (!read_int(s, i, 2, second)) bad("second");
  if (hour > 23 || minute > 59 || second > 60) bad("time out of range");
  // A leap second is inserted (UTC) only as 23:59:60, at the end of a day.
  if (second == 60 && !(hour == 23 && minute == 59)) bad("second 60 other than at 23:59:60 (a leap second)");
  if (i < s.size() && s[i] == '.') {
    ++i;
    const std::size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == start) bad("no digits after '.'");
  }
  if (i < s.size() && s[i] == 'Z') ++i;
  if (i != s.size()) bad("trailing characters");
}

}  // namespace cavoid::cdm_detail
