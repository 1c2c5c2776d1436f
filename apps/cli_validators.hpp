#pragma once
// CLI11 validators shared by the cavoid command-line tools.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace cavoid::cli {

/// A finite number (CLI11's checks let "nan" and "inf" through).
inline bool parse_finite(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

/// Finite and > 0 (CLI::PositiveNumber accepts "nan": NaN <= 0 is false).
inline const CLI::Validator finite_positive(
    [](std::string& text) -> std::string {
      double value = 0.0;
      return parse_finite(text, value) && value > 0.0 ? std::string() : "value " + text + " is not a finite number > 0";
    },
    "POSITIVE");

/// Any finite number.
inline const CLI::Validator finite_number(
    [](std::string& text) -> std::string {
      double value = 0.0;
      return parse_finite(text, value) ? std::string() : "value " + text + " is not a finite number";
    },
    "NUMBER");

}  // namespace cavoid::cli
