#pragma once
/// @file format.hpp
/// cavoid's one number formatter: the shortest decimal text that reads back as exactly the
/// same double. CSV cells and messages use it, so a value the user typed (0.0026) appears as
/// typed, and no digit of a result is lost.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace cavoid {

/// Shortest round-trip decimal text of `value` ("nan", "inf", "-inf" for non-finite). Never throws.
inline std::string format_shortest(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // The longest shortest-round-trip double is 24 characters ("-2.2250738585072014e-308"),
  // so to_chars cannot run out of room here; %.17g (which also round-trips) is the fallback
  // that cannot fail at all.
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec == std::errc()) return std::string(buffer, end);
  const int length = std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return std::string(buffer, static_cast<std::size_t>(length > 0 ? length : 0));
}

}  // namespace cavoid
