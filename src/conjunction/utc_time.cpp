// CCSDS UTC dates as seconds; see utc_time.hpp.
#include "cavoid/conjunction/utc_time.hpp"

#include <cctype>
#include <cmath>
#include <string>

#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace {

bool read_digits(std::string_view s, std::size_t& i, int count, int& out) {
  out = 0;
  for (int k = 0; k < count; ++k, ++i) {
    if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    out = out * 10 + (s[i] - '0');
  }
  return true;
}

bool leap(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

/// Days from 1970-01-01 to the civil date (proleptic Gregorian; H. Hinnant's algorithm).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

}  // namespace

double utc_seconds_since_2000(std::string_view text) {
  std::string_view s = text;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  const auto bad = [&](const char* why) {
    throw invalid_argument("not a CCSDS UTC date: '" + std::string(text) + "' (" + why +
                           "; expected 2023-06-13T00:19:23.000 or 2023-164T00:19:23.000)");
  };
  std::size_t i = 0;
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!read_digits(s, i, 4, year) || i >= s.size() || s[i] != '-') bad("year");
  ++i;
  const std::size_t t_pos = s.find('T', i);
  if (t_pos == std::string_view::npos) bad("no 'T' between date and time");
  long days = 0;
  if (t_pos - i == 3) {
    int doy = 0;
    if (!read_digits(s, i, 3, doy) || doy < 1 || doy > (leap(year) ? 366 : 365)) bad("day of year");
    days = days_from_civil(year, 1, 1) + doy - 1;
  } else {
    if (!read_digits(s, i, 2, month) || i >= s.size() || s[i] != '-') bad("month");
    ++i;
    if (!read_digits(s, i, 2, day)) bad("day");
    static constexpr int month_days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month < 1 || month > 12) bad("month out of range");
    if (day < 1 || day > month_days[month - 1] + (month == 2 && leap(year) ? 1 : 0)) bad("day out of range");
    days = days_from_civil(year, month, day);
  }
  if (i != t_pos) bad("date part");
  ++i;
  if (!read_digits(s, i, 2, hour) || i >= s.size() || s[i] != ':') bad("hour");
  ++i;
  if (!read_digits(s, i, 2, minute) || i >= s.size() || s[i] != ':') bad("minute");
  ++i;
  if (!read_digits(s, i, 2, second)) bad("second");
  if (hour > 23 || minute > 59 || second > 60) bad("time out of range");
  // A leap second is inserted (UTC) only as 23:59:60, at the end of a day.
  if (second == 60 && !(hour == 23 && minute == 59)) bad("second 60 other than at 23:59:60 (a leap second)");
  double fraction = 0.0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    double scale = 0.1;
    const std::size_t start = i;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i, scale *= 0.1)
      fraction += (s[i] - '0') * scale;
    if (i == start) bad("no digits after '.'");
  }
  if (i < s.size() && s[i] == 'Z') ++i;
  if (i != s.size()) bad("trailing characters");
  const long days_2000 = days - days_from_civil(2000, 1, 1);
  return static_cast<double>(days_2000) * 86400.0 + hour * 3600.0 + minute * 60.0 + second + fraction;
}

}  // namespace cavoid
