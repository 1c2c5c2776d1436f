#pragma once
// Strict parsing of numbers, whole numbers and 3-vectors for the cavoid command-line tools.
// CLI11's own conversions accept "nan", "inf", hexadecimal ("0x10"), drop empty list
// fields ("-16,,3,0" read as three numbers) and wrap negative unsigned values; these do not.
// Every message quotes the value exactly as the user typed it.
#include <CLI/CLI.hpp>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "cavoid/core/format.hpp"

namespace cavoid::cli {

/// Why `text` is not a finite decimal number, or nothing if it is one (stored in value).
/// Accepts what std::strtod accepts in decimal form, including numbers too small to be
/// normal doubles (1e-308); rejects hexadecimal, nan, inf, overflow, empty text and junk.
inline std::optional<std::string> parse_decimal(const std::string& text, double& value) {
  const std::string quoted = "'" + text + "'";
  if (text.empty()) return "an empty value is not a number";
  if (text.find_first_of("xXpP") != std::string::npos) return quoted + " is not a decimal number";
  const char* begin = text.c_str();
  if (std::isspace(static_cast<unsigned char>(*begin))) return quoted + " is not a number (leading blank)";
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return quoted + " is not a number";
  if (!std::isfinite(value)) return quoted + (errno == ERANGE ? " is too large for a double" : " is not finite");
  return std::nullopt;  // ERANGE with a finite result is an underflow: the value is tiny, not wrong
}

/// A CLI11 check from a predicate on the parsed number.
template <class Predicate>
CLI::Validator number_validator(Predicate accept, const std::string& requirement, const std::string& type_name) {
  return CLI::Validator(
      [accept, requirement](std::string& text) -> std::string {
        double value = 0.0;
        if (auto why = parse_decimal(text, value)) return *why;
        return accept(value) ? std::string() : "'" + text + "' is not " + requirement;
      },
      type_name);
}

/// An existing regular file or device (CLI::ExistingFile), whose message says what a number
/// in a FILE's place usually is: an option's value after the files, or a missing option name.
inline const CLI::Validator existing_input_file(
    [](std::string& path) -> std::string {
      const std::string why = CLI::ExistingFile(path);
      if (why.empty()) return why;
      double value = 0.0;
      if (!parse_decimal(path, value))
        return "no file '" + path + "': it is a number (an option's value in the wrong place, or its option missing?)";
      return why;
    },
    "FILE");

/// A directory (walked for CDMs, cdm_inputs.hpp) or, as existing_input_file, a file.
inline const CLI::Validator file_or_directory(
    [](std::string& path) -> std::string {
      std::error_code ec;
      if (std::filesystem::is_directory(path, ec)) return "";
      return existing_input_file(path);
    },
    "FILE|DIR");

/// A list file of paths: "-" (standard input) or an existing file.
inline const CLI::Validator list_file(
    [](std::string& path) { return path == "-" ? std::string() : existing_input_file(path); }, "");

/// Any finite decimal number.
inline const CLI::Validator finite_number = number_validator([](double) { return true; }, "a finite number", "NUMBER");
/// Finite and > 0.
inline const CLI::Validator finite_positive = number_validator([](double v) { return v > 0.0; }, "> 0", "POSITIVE");
/// Finite and >= 0.
inline const CLI::Validator finite_non_negative =
    number_validator([](double v) { return v >= 0.0; }, ">= 0", "NON-NEGATIVE");
/// Finite and in [lo, hi].
inline CLI::Validator number_in_range(double lo, double hi) {
  return number_validator([lo, hi](double v) { return v >= lo && v <= hi; },
                          "in the range [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]",
                          "NUMBER");
}

/// A whole number in [lo, hi], written in decimal digits with an optional sign ("1.5",
/// "1e3", "0x10" and "-1" for an unsigned option are rejected, naming the text).
inline CLI::Validator whole_number_in_range(long long lo, unsigned long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const std::string quoted = "'" + text + "'";
        std::size_t i = text.size() > 0 && (text[0] == '-' || text[0] == '+') ? 1 : 0;
        if (i == text.size()) return quoted + " is not a whole number";
        for (std::size_t k = i; k < text.size(); ++k)
          if (text[k] < '0' || text[k] > '9') return quoted + " is not a whole number";
        const bool negative = text[0] == '-';
        errno = 0;
        const unsigned long long magnitude = std::strtoull(text.c_str() + i, nullptr, 10);
        const std::string range = "in the range " + std::to_string(lo) + " to " + std::to_string(hi);
        if (errno == ERANGE) return quoted + " is not " + range;
        if (negative ? (lo >= 0 || magnitude > static_cast<unsigned long long>(-(lo + 1)) + 1ULL)
                     : (magnitude > hi || (lo > 0 && magnitude < static_cast<unsigned long long>(lo))))
          return quoted + " is not " + range;
        return std::string();
      },
      "INTEGER");
}

/// Why `text` is not exactly three comma-separated finite numbers, or nothing (stored in out).
inline std::optional<std::string> parse_vector3(const std::string& text, std::array<double, 3>& out) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    fields.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const std::string quoted = "'" + text + "'";
  if (fields.size() != 3)
    return quoted + " has " + std::to_string(fields.size()) + " fields; expected 3 numbers x,y,z separated by commas";
  for (std::size_t k = 0; k < 3; ++k) {
    if (fields[k].empty()) return quoted + ": field " + std::to_string(k + 1) + " is empty";
    if (auto why = parse_decimal(fields[k], out[k])) return quoted + ": field " + std::to_string(k + 1) + ": " + *why;
  }
  return std::nullopt;
}

/// Registers `name` as one argument "x,y,z" parsed strictly into target (3 elements).
/// `positive` additionally requires every component > 0.
inline CLI::Option* add_vector3_option(CLI::App& app, const std::string& name, std::vector<double>& target,
                                       const std::string& help, bool positive = false) {
  auto* option = app.add_option_function<std::string>(
      name,
      [&target, name, positive](const std::string& text) {
        std::array<double, 3> v{};
        if (auto why = parse_vector3(text, v)) throw CLI::ValidationError(name, *why);
        for (std::size_t k = 0; positive && k < 3; ++k)
          if (!(v[k] > 0.0))
            throw CLI::ValidationError(name, "'" + text + "': field " + std::to_string(k + 1) + " is not > 0");
        target.assign(v.begin(), v.end());
      },
      help);
  option->type_name("X,Y,Z");
  if (target.size() == 3)
    option->default_str(CLI::detail::to_string(target[0]) + "," + CLI::detail::to_string(target[1]) + "," +
                        CLI::detail::to_string(target[2]));
  return option;
}

/// What the user typed for an option (its last occurrence), or the value followed by
/// " (the default)" when the option was not given: messages quote the input as typed.
inline std::string typed_value(const CLI::Option* option, double value) {
  if (option->count() > 0 && !option->results().empty()) return option->results().back();
  return format_shortest(value) + " (the default)";
}

}  // namespace cavoid::cli
