#pragma once
/// @file errors.hpp
/// Exceptions thrown at cavoid's API edge, and the precondition checks that throw them.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cavoid {

/// Thrown when a caller passes a value outside a function's documented domain.
/// The message names the parameter and the offending value.
class invalid_argument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Valid input for which the requested kind of solution does not exist (e.g. no
/// periapsis-branch charge schedule for this mu_I). Sweeps and optimisers skip such
/// values; every other invalid_argument is a caller error and propagates.
class no_solution : public invalid_argument {
 public:
  using invalid_argument::invalid_argument;
};

namespace detail {

/// Formats a double with enough digits to be reproduced exactly.
inline std::string format_value(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

[[noreturn]] inline void throw_invalid(const std::string& name, double value, const std::string& requirement) {
  throw invalid_argument(name + " = " + format_value(value) + " is invalid: " + requirement);
}

inline void require_finite(const char* name, double value) {
  if (!std::isfinite(value)) throw_invalid(name, value, "must be finite");
}

inline void require_positive(const char* name, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) throw_invalid(name, value, "must be finite and > 0");
}

inline void require_non_negative(const char* name, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) throw_invalid(name, value, "must be finite and >= 0");
}

}  // namespace detail
}  // namespace cavoid
